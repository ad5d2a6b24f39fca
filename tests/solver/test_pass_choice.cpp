// The one choice of stepping path (indentlab/pass_choice.hpp) against the
// measurements it was drawn from (docs/engineering/performance.md, "Which
// path"): measured against step by step on any number of threads, the
// L2 model's steps per pass as documented, and every caller's runs equal to
// step by step.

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

// 2T + 1 rows of four double arrays over a tile in half of the L2: 1000
// columns on one thread are cut into tiles of at most 512 (16 KiB a row),
// (2^20 / 16384 - 1) / 2 = 31.5 -> at most 16 with 2 MiB. 4000 columns on
// two threads: tiles of at most 512 columns in double, 1024
// in float (kTileRowBytes, 16 KiB a row), (2^20 / 16384 - 1) / 2 = 31.5 ->
// at most 16; with this machine's 1 MiB L2, (2^19 / 16384 - 1) / 2 = 15.5 -> 15.
TEST(PassChoice, CacheModel) {
  EXPECT_EQ(cache_steps_per_pass(whole_grid(1000, 500, 1, 8)), 16);
  EXPECT_EQ(cache_steps_per_pass(whole_grid(4000, 2000, 2, 8)), 16);
  EXPECT_EQ(cache_steps_per_pass(whole_grid(4000, 2000, 2, 4)), 16);
  PassInputs small_l2 = whole_grid(4000, 2000, 2, 8);
  small_l2.l2_bytes = 1024L * 1024;
  EXPECT_EQ(cache_steps_per_pass(small_l2), 15);
  small_l2.real_bytes = 4;
  EXPECT_EQ(cache_steps_per_pass(small_l2), 15);
  EXPECT_EQ(cache_steps_per_pass(whole_grid(100, 50, 1, 4)), 16) << "at most 16";
  PassInputs tiny_l2 = whole_grid(100000, 50, 1, 8);
  tiny_l2.l2_bytes = 64L * 1024;
  EXPECT_EQ(cache_steps_per_pass(tiny_l2), 1) << "at least 1";
}

// On any number of threads: the pass's T, measured against step by step
// while the run goes (path_measured, indentlab/path_selector.hpp), unless T
// is asked for or the cores are shared (the GUI's worker: blocked). One
// thread is measured too: the pass gains nothing on small grids there.
TEST(PassChoice, MeasuredOnEveryThreadCount) {
  for (std::size_t bytes : {std::size_t{8}, std::size_t{4}}) {
    SCOPED_TRACE(bytes);
    for (auto [nx, ny] : {std::pair{300, 300}, std::pair{1000, 500}, std::pair{4000, 2000}}) {
      for (int threads : {1, 2}) {
        const PassInputs in = whole_grid(nx, ny, threads, bytes);
        EXPECT_EQ(choose_steps_per_pass(in), cache_steps_per_pass(in));
        EXPECT_GT(choose_steps_per_pass(in), 1);
        EXPECT_TRUE(path_measured(in, choose_steps_per_pass(in))) << nx << " x " << ny << ", " << threads;
      }
    }
  }
  PassInputs shared = whole_grid(1000, 500, 2, 8);
  shared.cores_shared = true;
  EXPECT_GT(choose_steps_per_pass(shared), 1);
  EXPECT_FALSE(path_measured(shared, choose_steps_per_pass(shared))) << "the GUI's worker: blocked";
  PassInputs forced = whole_grid(1000, 500, 2, 8);
  forced.requested = 6;
  EXPECT_FALSE(path_measured(forced, choose_steps_per_pass(forced)));
  PassInputs paper = whole_grid(1000, 500, 2, 8);
  paper.blockable = false;
  EXPECT_EQ(choose_steps_per_pass(paper), 1);
  EXPECT_FALSE(path_measured(paper, 1));
}

// Threads and tiles of a pass: two threads from 1e5 cells and 2 x 32
// columns (T <= 16), one below; tiles a multiple of the threads, each
// within half the L2 with its 2T + 1 rows, none narrower than 32 columns.
TEST(PassChoice, ThreadsAndTiles) {
  PassInputs in = whole_grid(4000, 2000, 2, 8);
  EXPECT_EQ(pass_threads(in, 7), 2);
  // 2^20 / (32 x 15) = 2184 columns a tile: 2 tiles, one a thread.
  EXPECT_EQ(pass_tiles(in, 7, 2), 2);
  in.l2_bytes = 1024L * 1024; // 1092 columns a tile: 4
  EXPECT_EQ(pass_tiles(in, 7, 2), 4);
  EXPECT_EQ(pass_tiles(in, 7, 1), 4);
  in.requested_tile_columns = 37;
  EXPECT_EQ(pass_tiles(in, 7, 2), 108) << "ceil(4000 / 37) = 109, down to a multiple of 2";
  in.requested_tile_columns = 1;
  EXPECT_EQ(pass_tiles(in, 16, 2), 124) << "4000 / 32, down to a multiple of 2";
  PassInputs small = whole_grid(4000, 2000, 2, 8);
  small.active_columns = 200;
  small.active_rows = 100; // 2e4 cells: one thread
  EXPECT_EQ(pass_threads(small, 7), 1);
  small.active_rows = 1000;
  EXPECT_EQ(pass_threads(small, 7), 2);
  small.active_columns = 63; // 63 x 1600 cells, under 2 x 32 columns
  small.active_rows = 1600;
  EXPECT_EQ(pass_threads(small, 7), 1);
  EXPECT_EQ(min_tile_columns(16), 32);
  EXPECT_EQ(min_tile_columns(20), 40);
}

// The tiles' cuts (cut_tiles), checked against the conditions of the pass
// (step/blocked.hpp) computed here from the edges: every tile but the last at
// least lean + 1 columns wide (a level reads that far into its right
// neighbour), the last at least lean (T - 1) at level 1 (it loses lean
// columns a level), edges on cache lines where the lean is a line.
TEST(PassChoice, TileCuts) {
  struct Want {
    int columns, tiles, T;
    std::size_t bytes;
    int lean;
  };
  // 1000 columns, 2 tiles, T = 15, double: shift 8 x 7 = 56, cut at 500 - 56 = 444 -> 440.
  // 4000, 8 tiles of 500, T = 15, double, and 4000, 4 tiles, T = 16, float.
  // 201 columns in tiles of 37 at T = 16 (shift 56 > 37): one column a level.
  // 401 in 4 at T = 9 in float (shift 64): 32, 96, 96, 177 >= 16 x 8.
  for (const Want& w : {Want{1000, 2, 15, 8, 8}, Want{4000, 8, 15, 8, 8}, Want{4000, 4, 16, 4, 16},
                        Want{201, 6, 16, 8, 1}, Want{401, 4, 9, 4, 16}, Want{401, 4, 16, 4, 1}}) {
    SCOPED_TRACE(::testing::Message() << w.columns << " columns, " << w.tiles << " tiles, T = " << w.T);
    const TileCuts cuts = cut_tiles(w.columns, w.tiles, w.T, w.bytes);
    ASSERT_EQ(cuts.edge.size(), static_cast<size_t>(w.tiles) + 1);
    EXPECT_EQ(cuts.lean, w.lean);
    EXPECT_EQ(cuts.edge.front(), 0);
    EXPECT_EQ(cuts.edge.back(), w.columns);
    const int line = static_cast<int>(64 / w.bytes);
    for (int m = 0; m < w.tiles; ++m) {
      const int width = cuts.edge[m + 1] - cuts.edge[m];
      if (m + 1 < w.tiles) {
        EXPECT_GE(width, cuts.lean + 1) << "tile " << m;
      } else {
        EXPECT_GE(width, cuts.lean * (w.T - 1)) << "the last tile";
      }
      if (cuts.lean == line && m > 0) {
        EXPECT_EQ(cuts.edge[m] % line, 0) << "edge " << m << " on a cache line";
      }
    }
  }
  const TileCuts two = cut_tiles(1000, 2, 15, 8);
  EXPECT_EQ(two.edge[1], 440) << "500 - 8 x 7, down to a cache line";
  // Averaged over the 15 levels, the first tile holds 440 + 8 x 7 = 496
  // columns and the last 560 - 56 = 504: as wide as each other within a line.
  // The first tile's width at its edge: 48 columns in 2 tiles at T = 3
  // (shift 8) cut at 24 - 8 = 16 >= 8 + 1, a line's lean; 47 at 23 - 8 = 15 -> 8,
  // under 9: one column a level.
  EXPECT_EQ(cut_tiles(48, 2, 3, 8).lean, 8);
  EXPECT_EQ(cut_tiles(48, 2, 3, 8).edge[1], 16);
  EXPECT_EQ(cut_tiles(47, 2, 3, 8).lean, 1);
  const TileCuts narrow = cut_tiles(201, 6, 16, 8);
  EXPECT_EQ(narrow.edge[1], 33) << "even cuts where a line's lean does not fit: 201 / 6";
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
// cells) starts blocked on one and two threads (the first window the path
// selector measures; T >= 6 with an L2 of 256 KiB or more); the paper's
// closure never.
TEST(PassChoice, SimulationTakesIt) {
  Scene s;
  s.grid.dx = 0.002;
  s.grid.width = 0.6;
  s.grid.depth = 0.8;
  s.scheme.active_region = false;
  s.output.snapshot_interval = 0;
  s.scheme.threads = 2;
  EXPECT_GT(Simulation(s).time_block(), 1) << "measured, starting blocked";
  s.scheme.threads = 1;
  EXPECT_GT(Simulation(s).time_block(), 1);
  s.scheme.surface = SurfaceScheme::Paper;
  EXPECT_EQ(Simulation(s).time_block(), 1);
}

// Friction and the sliding punch are blocked (their energy budget keeps
// what it reads of the levels a pass overwrites: energy/block_budget.hpp),
// in the plane, in r-z and over the whole width of a slider, on one thread;
// an impact never (its punch moves by each step's load), sliding or not.
TEST(PassChoice, FrictionAndSlidingAreBlocked) {
  Scene s;
  s.grid.dx = 0.01;
  s.output.snapshot_interval = 0;
  s.scheme.threads = 1;
  s.contact = ContactKind::Friction;
  EXPECT_GT(Simulation(s).time_block(), 1) << "plane friction";
  Scene cone = s;
  cone.geometry = Geometry::Axisymmetric;
  cone.punch.shape = PunchShape::Cone;
  cone.punch.tan_theta = 0.2;
  EXPECT_GT(Simulation(cone).time_block(), 1) << "r-z friction";
  Scene slider = s;
  slider.punch.shape = PunchShape::Parabola;
  slider.motion.U = 0.3;
  EXPECT_GT(Simulation(slider).time_block(), 1) << "sliding, friction";
  slider.contact = ContactKind::Smooth;
  EXPECT_GT(Simulation(slider).time_block(), 1) << "sliding, smooth";
  slider.motion.kind = MotionKind::Impact;
  slider.motion.mass = 0.02;
  EXPECT_EQ(Simulation(slider).time_block(), 1) << "a sliding impact";
  s.motion.kind = MotionKind::Impact;
  s.motion.mass = 0.2;
  EXPECT_EQ(Simulation(s).time_block(), 1) << "an impact with friction";
}
