// The measured choice of path (indentlab/path_selector.hpp) on a simulated
// machine whose two rates are known and change during the run: the selector
// is held against the oracle that knows them (the faster path's time), and a
// Simulation on two threads that lets it choose gives every step bit for bit
// what step by step gives.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "indentlab/path_selector.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/testing/simulation_access.hpp"

using namespace indentlab;
using Path = PathSelector::Path;

namespace {

// A run of `chunks` chunks of `cells` cell updates on a machine whose rates
// (cell updates per second) of the two paths are rate(chunk): the seconds the
// selector's run takes, the oracle's (each chunk on the faster path), the
// slower path's, and the chunks spent on each path.
struct Outcome {
  double seconds = 0, oracle = 0, worse = 0;
  int blocked = 0, stepped = 0;
};

template <typename Rates> Outcome simulate(PathSelector& sel, int chunks, double cells, Rates rate) {
  Outcome o;
  for (int c = 0; c < chunks; ++c) {
    const auto [blocked, stepped] = rate(c);
    const Path p = sel.path();
    const double s = cells / (p == Path::Blocked ? blocked : stepped);
    (p == Path::Blocked ? o.blocked : o.stepped) += 1;
    o.seconds += s;
    o.oracle += cells / std::max(blocked, stepped);
    o.worse += cells / std::min(blocked, stepped);
    sel.record(p, cells, s);
  }
  return o;
}

// Windows 500 to 599 of a run whose rates change at window 500: the first
// window after which the selector stays on `target` (taken, counted from the
// change; -1 if never) and the windows on it from then on.
struct AfterChange {
  int taken = -1, on_target = 0;
};

template <typename Rates> AfterChange run_after_change(PathSelector& sel, Rates rate, Path target) {
  AfterChange a;
  for (int c = 500; c < 600; ++c) {
    const auto [blocked, stepped] = rate(c);
    const Path p = sel.path();
    sel.record(p, 1e6, 1e6 / (p == Path::Blocked ? blocked : stepped));
    if (a.taken < 0 && sel.path() == target && p == target) a.taken = c - 500;
    if (a.taken >= 0 && p == target) ++a.on_target;
  }
  return a;
}

PathSelector::Settings small_windows() {
  PathSelector::Settings s;
  s.window_cells = 1e6; // one chunk a window
  s.exploit_windows = 24;
  s.margin = 0.03;
  s.warmup_windows = 0;
  return s;
}

} // namespace

// Each path is measured once, then the faster one is taken: blocked 1.75e9
// against 1.2e9 step by step (the fast end measured on two threads at
// 1000 x 500), and the reverse (1.1e9 against 1.2e9, the slow end).
TEST(PathSelector, TakesTheFasterAfterMeasuringBoth) {
  for (const auto& [blocked, stepped] : {std::pair{1.75e9, 1.2e9}, std::pair{1.1e9, 1.2e9}}) {
    PathSelector sel(small_windows());
    EXPECT_EQ(sel.path(), Path::Blocked) << "the first window is blocked";
    sel.record(Path::Blocked, 1e6, 1e6 / blocked);
    EXPECT_EQ(sel.path(), Path::StepByStep) << "the second steps";
    sel.record(Path::StepByStep, 1e6, 1e6 / stepped);
    EXPECT_EQ(sel.path(), blocked > stepped ? Path::Blocked : Path::StepByStep);
    EXPECT_DOUBLE_EQ(sel.rate(Path::Blocked), blocked);
    EXPECT_DOUBLE_EQ(sel.rate(Path::StepByStep), stepped);
  }
}

// The first window of a run is slow on whichever path it takes (the arrays'
// first touch, the threads' start): it is not measured, so a first blocked
// window at a third of the rate does not send the run to step by step.
TEST(PathSelector, TheWarmUpWindowIsNotMeasured) {
  PathSelector::Settings s = small_windows();
  s.warmup_windows = 1;
  PathSelector sel(s);
  sel.record(Path::Blocked, 1e6, 1e6 / 5.3e8);
  EXPECT_EQ(sel.path(), Path::Blocked) << "still blocked after the warm-up";
  EXPECT_EQ(sel.rate(Path::Blocked), 0.0);
  sel.record(Path::Blocked, 1e6, 1e6 / 1.7e9);
  EXPECT_EQ(sel.path(), Path::StepByStep);
  sel.record(Path::StepByStep, 1e6, 1e6 / 1.1e9);
  EXPECT_EQ(sel.path(), Path::Blocked);
  EXPECT_DOUBLE_EQ(sel.rate(Path::Blocked), 1.7e9);
}

// Steps taken one at a time for another reason (a pass too short to block)
// do not count as the step-by-step path's measurement, and work below a
// window does not end it.
TEST(PathSelector, OnlyThePathInUseIsMeasured) {
  PathSelector sel(small_windows());
  sel.record(Path::StepByStep, 5e6, 1e-3);
  EXPECT_EQ(sel.windows(), 0);
  EXPECT_EQ(sel.rate(Path::StepByStep), 0.0);
  sel.record(Path::Blocked, 4e5, 1e-4);
  sel.record(Path::Blocked, 4e5, 1e-4);
  EXPECT_EQ(sel.windows(), 0) << "8e5 of 1e6 cells";
  sel.record(Path::Blocked, 4e5, 1e-4);
  EXPECT_EQ(sel.windows(), 1);
  EXPECT_DOUBLE_EQ(sel.rate(Path::Blocked), 1.2e6 / 3e-4);
}

// The other path's window (its measurement) is probe_share of a window:
// after one blocked window of 1e6 cells, 2.5e5 cells step by step end the
// step-by-step window; back on the faster path, a window is 1e6 again.
TEST(PathSelector, TheOtherPathsWindowIsShorter) {
  PathSelector::Settings s = small_windows();
  s.probe_share = 0.25;
  PathSelector sel(s);
  sel.record(Path::Blocked, 1e6, 1e6 / 1.75e9);
  ASSERT_EQ(sel.path(), Path::StepByStep);
  sel.record(Path::StepByStep, 2e5, 2e5 / 1.2e9);
  EXPECT_EQ(sel.windows(), 1) << "2e5 of 2.5e5 cells";
  sel.record(Path::StepByStep, 5e4, 5e4 / 1.2e9);
  EXPECT_EQ(sel.windows(), 2);
  EXPECT_DOUBLE_EQ(sel.rate(Path::StepByStep), 1.2e9);
  ASSERT_EQ(sel.path(), Path::Blocked);
  sel.record(Path::Blocked, 9e5, 9e5 / 1.75e9);
  EXPECT_EQ(sel.windows(), 2) << "the faster path's window is whole";
  sel.record(Path::Blocked, 1e5, 1e5 / 1.75e9);
  EXPECT_EQ(sel.windows(), 3);
}

// Against the oracle over a run of 2000 windows: with fixed rates the
// selector's time exceeds the faster path's by at most the share of its
// probes (one window in exploit_windows + 1 on the slower path, and the two
// first windows); a path 2 % faster than the one in use (under the 3 %
// margin) is not taken.
TEST(PathSelector, WithinItsProbesOfTheOracle) {
  for (const auto& rates : {std::pair{1.75e9, 1.2e9}, std::pair{1.1e9, 1.2e9}}) {
    const auto [blocked, stepped] = rates; // not captured below: clang 14 cannot capture a binding
    PathSelector sel(small_windows());
    const Outcome o = simulate(sel, 2000, 1e6, [&](int) { return rates; });
    const double slow = std::max(blocked, stepped) / std::min(blocked, stepped);
    const double probes = 2.0 + 2000.0 / 25.0;
    const double bound = o.oracle * (1.0 + (slow - 1.0) * probes / 2000.0) * (1.0 + 1e-12);
    EXPECT_LE(o.seconds, bound) << "oracle " << o.oracle << " s";
    EXPECT_LT(o.seconds, o.worse);
  }
  // Twice as fast (the pass at 4000 x 2000 on two threads): the slower path
  // measured every (2 - 1) / 0.01 = 100 windows, so its windows cost 1 %.
  PathSelector twice(small_windows());
  const Outcome far = simulate(twice, 2000, 1e6, [](int) { return std::pair{1.8e9, 0.9e9}; });
  EXPECT_LE(far.stepped, 1 + 2000 / 101 + 1);
  EXPECT_GE(far.stepped, 1 + 2000 / 101 - 1);
  EXPECT_LE(far.seconds, far.oracle * 1.011);
  PathSelector near(small_windows());
  const Outcome o = simulate(near, 100, 1e6, [](int) { return std::pair{1.0e9, 1.02e9}; });
  EXPECT_EQ(o.stepped, 1 + 3) << "one first window and one probe every 25 windows (100 windows): "
                              << o.blocked << " blocked";
}

// The machine changes mid-run (the cores' round trip moved between 140 and
// 560 ns on the VM measured): blocked faster for the first 500 windows, step
// by step faster after. The selector follows within one round of
// exploit_windows + 1 windows, and stays within its probes of the oracle.
TEST(PathSelector, FollowsAChangeOfTheMachine) {
  PathSelector sel(small_windows());
  auto rate = [](int c) { return c < 500 ? std::pair{1.8e9, 1.2e9} : std::pair{1.1e9, 1.2e9}; };
  Outcome first = simulate(sel, 500, 1e6, rate);
  // The change: within 26 windows the selector is on step by step.
  const AfterChange after = run_after_change(sel, rate, Path::StepByStep);
  EXPECT_GE(after.taken, 0);
  EXPECT_LE(after.taken, 26) << "windows after the change";
  EXPECT_GE(after.on_target, (100 - after.taken) * 24 / 25 - 1) << "on step by step but for its probes";
  EXPECT_GT(first.blocked, 450);
}

// The other way round: step by step faster for the first 500 windows, then
// the blocked pass faster (the round trip back to its fast end) while the
// run steps. The path in use keeps its rate, so only the probe of the other
// one finds the change: the selector is on the blocked pass within one round
// of exploit_windows + 1 windows, and stays there but for its probes.
TEST(PathSelector, FindsTheOtherPathGrownFaster) {
  PathSelector sel(small_windows());
  auto rate = [](int c) { return c < 500 ? std::pair{1.1e9, 1.2e9} : std::pair{1.8e9, 1.2e9}; };
  const Outcome first = simulate(sel, 500, 1e6, rate);
  EXPECT_GT(first.stepped, 450);
  const AfterChange after = run_after_change(sel, rate, Path::Blocked);
  EXPECT_GE(after.taken, 0);
  EXPECT_LE(after.taken, 26) << "windows after the change";
  EXPECT_GE(after.on_target, (100 - after.taken) * 24 / 25 - 1) << "on the blocked pass but for its probes";
}

namespace {

// The Simulations' scene: `steps` steps on `threads` threads, 401 x 251
// nodes (two threads go parallel), the whole grid active, no snapshots.
Scene selector_scene(int steps, int threads) {
  Scene s;
  s.grid.dx = 0.005;
  s.grid.width = 2.0;
  s.grid.depth = 1.25;
  s.time.t_end = steps * s.grid.courant * s.grid.dx;
  s.scheme.active_region = false;
  s.scheme.threads = threads;
  s.output.snapshot_interval = 0;
  s.motion.V = 0.02;
  return s;
}

// Windows of two steps on that grid, three of them on the faster path
// between measurements of the other: a Simulation switches often.
PathSelector::Settings two_step_windows() {
  PathSelector::Settings small;
  small.window_cells = 2e5;
  small.exploit_windows = 3;
  small.warmup_windows = 0;
  small.max_exploit_windows = 3;
  return small;
}

// A Simulation on `threads` threads lets the selector choose (small
// windows, so that it switches often): every step's surface, edge and load
// equal step by step's, and both paths were taken.
void expect_switches_with_the_same_bits(int threads) {
  const Scene s = selector_scene(400, threads);
  Simulation ref(s), chosen(s);
  SimulationTestAccess::set_path_selector(chosen, two_step_windows());
  ASSERT_GT(chosen.time_block(), 1) << "starts blocked";
  int blocked_passes = 0, single_steps = 0, mismatches = 0;
  auto compare = [&] {
    ref.step();
    const auto& a = ref.surface();
    const auto& b = chosen.surface();
    for (int i = 0; i < ref.nx(); ++i)
      if (a.u[i] != b.u[i] || a.v[i] != b.v[i] || a.sigma_yy[i] != b.sigma_yy[i]) ++mismatches;
    if (ref.edge_subgrid() != chosen.edge_subgrid() || ref.load() != chosen.load()) ++mismatches;
  };
  while (!chosen.finished()) {
    const int T = chosen.time_block();
    if (T > 1) {
      ++blocked_passes;
      chosen.advance(T, compare);
    } else {
      ++single_steps;
      chosen.step();
      compare();
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(blocked_passes, 2);
  EXPECT_GT(single_steps, 2);
  EXPECT_GT(SimulationTestAccess::path_windows(chosen), 4);
  EXPECT_EQ(ref.energy(), chosen.energy());
}

} // namespace

// On one thread and on two.
TEST(PathSelector, SimulationSwitchesPathsWithTheSameBits) {
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    expect_switches_with_the_same_bits(threads);
  }
}

// The time the caller spends after each step (on_step: the recording, a
// snapshot's fields) is not charged to the path that stepped: a clock that
// moves only inside on_step (a second each call) leaves every window of
// both paths at zero seconds, so neither finishes a window, however many
// steps go by, and the run stays on the blocked pass it starts on. Charging
// the callbacks to the blocked pass, as the pass did before, finishes its
// windows at 1/T of the step path's rate, and the selector then leaves it.
TEST(PathSelector, TheCallersTimeAfterEachStepIsNotThePaths) {
  Simulation sim(selector_scene(200, 2));
  SimulationTestAccess::set_path_selector(sim, two_step_windows());
  double now = 0;
  SimulationTestAccess::set_path_clock(sim, [&now] { return now; });
  auto caller = [&now] { now += 1.0; };
  int blocked_passes = 0, single_steps = 0;
  while (!sim.finished()) {
    const int T = sim.time_block();
    if (T > 1) {
      ++blocked_passes;
      sim.advance(T, caller);
    } else {
      ++single_steps;
      sim.step();
      caller();
    }
  }
  EXPECT_GT(blocked_passes, 10);
  EXPECT_EQ(single_steps, 0);
  EXPECT_EQ(SimulationTestAccess::path_windows(sim), 0);
  EXPECT_EQ(SimulationTestAccess::path_rate(sim, PathSelector::Path::Blocked), 0.0);
}
