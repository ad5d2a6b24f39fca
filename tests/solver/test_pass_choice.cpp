// The one choice of stepping path (indentlab/pass_choice.hpp) against the
// measurements it was drawn from (docs/engineering/performance.md, "Which
// path"): step by step where the two-thread pass ran at half its rate,
// blocked where the pass ran faster, the L2 model's steps per pass as
// documented, and every caller's runs equal to step by step.

#include <gtest/gtest.h>

#include "indentlab/pass_choice.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"

using namespace indentlab;

namespace {

PassInputs whole_grid(int nx, int ny, int threads, std::size_t real_bytes) {
  PassInputs in;
  in.columns = nx;
  in.active_columns = nx;
  in.active_rows = ny;
  in.threads = threads;
  in.real_bytes = real_bytes;
  in.l2_bytes = 2L * 1024 * 1024; // the measuring machine's L2 per core
  return in;
}

} // namespace

// 2T + 1 rows of four double arrays over 1000 columns in half of 2 MiB:
// (2^20 / 32000 - 1) / 2 = 15.9 -> 15 (the figure the documentation gives).
TEST(PassChoice, CacheModel) {
  EXPECT_EQ(cache_steps_per_pass(whole_grid(1000, 500, 1, 8)), 15);
  EXPECT_EQ(cache_steps_per_pass(whole_grid(4000, 2000, 2, 8)), 7);
  EXPECT_EQ(cache_steps_per_pass(whole_grid(100, 50, 1, 4)), 16) << "at most 16";
  EXPECT_EQ(cache_steps_per_pass(whole_grid(100000, 50, 1, 8)), 1) << "at least 1";
}

// 1000 x 500 on two threads (blocked measured at 0.54 of step by step): step
// by step, double and float; one thread there and 4000 x 2000 on two: blocked.
TEST(PassChoice, MeasuredCases) {
  for (std::size_t bytes : {std::size_t{8}, std::size_t{4}}) {
    SCOPED_TRACE(bytes);
    EXPECT_EQ(choose_steps_per_pass(whole_grid(1000, 500, 2, bytes)), 1);
    EXPECT_EQ(choose_steps_per_pass(whole_grid(1000, 500, 1, bytes)),
              cache_steps_per_pass(whole_grid(1000, 500, 1, bytes)));
    EXPECT_GT(choose_steps_per_pass(whole_grid(1000, 500, 1, bytes)), 1);
    EXPECT_GT(choose_steps_per_pass(whole_grid(4000, 2000, 2, bytes)), 1);
  }
}

// Two threads: the arrays' size decides, on either side of the threshold;
// an active region below the parallel size is swept on one thread: blocked.
TEST(PassChoice, ThreadsAgainstCache) {
  const double cells_at_threshold = kThreadedBlockingMinBytes / (4.0 * 8);
  const int ny = 1000, below = static_cast<int>(cells_at_threshold / ny) - 1;
  EXPECT_EQ(choose_steps_per_pass(whole_grid(below, ny, 2, 8)), 1);
  EXPECT_GT(choose_steps_per_pass(whole_grid(below + 2, ny, 2, 8)), 1);
  PassInputs small = whole_grid(4000, 2000, 2, 8);
  small.active_columns = 200;
  small.active_rows = 100; // 2e4 cells: one thread
  EXPECT_GT(choose_steps_per_pass(small), 1);
}

// What is asked for, and what cannot be blocked.
TEST(PassChoice, RequestsAndUnblockable) {
  PassInputs in = whole_grid(1000, 500, 2, 8);
  in.requested = 6;
  EXPECT_EQ(choose_steps_per_pass(in), 6) << "a forced T is kept (tests and benchmarks)";
  in = whole_grid(1000, 500, 1, 8);
  in.requested = 1;
  EXPECT_EQ(choose_steps_per_pass(in), 1);
  in.requested = 0;
  in.blockable = false;
  EXPECT_EQ(choose_steps_per_pass(in), 1);
}

// Simulation::time_block() is the choice: a 301 x 401 whole grid (1.2e5
// cells, 3.9 MB) goes step by step on two threads, blocked on one (T >= 6
// with an L2 of 256 KiB or more); the paper's closure never.
TEST(PassChoice, SimulationTakesIt) {
  Scene s;
  s.grid.dx = 0.002;
  s.grid.width = 0.6;
  s.grid.depth = 0.8;
  s.scheme.active_region = false;
  s.output.snapshot_interval = 0;
  s.scheme.threads = 2;
  EXPECT_EQ(Simulation(s).time_block(), 1);
  s.scheme.threads = 1;
  EXPECT_GT(Simulation(s).time_block(), 1);
  s.scheme.surface = SurfaceScheme::Paper;
  EXPECT_EQ(Simulation(s).time_block(), 1);
}
