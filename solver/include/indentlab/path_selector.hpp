#pragma once
/// @file path_selector.hpp
/// Step by step or blocked, chosen by measuring both while a run goes
/// (indentlab/pass_choice.hpp, path_measured). Both paths give the same bits
/// (the pass does the same operations on the same values), so the choice only
/// moves the run time.
///
/// On two threads the tiled pass waits for the tile to its right and reads its
/// edge from the other core's cache; how much that costs depends on how far
/// apart the machine's two cores are. On the 2-core VM where it was measured,
/// the round trip of a cache line between the two threads moved between 90
/// and 560 ns from one quarter of an hour to the next, and the pass at
/// 1000 x 500 (double) ran at 1.3-1.5 times step by step at both ends (it ran
/// at 0.9-1.0 times in the slow one before its tiles kept behind their
/// neighbours: step/blocked.hpp); on one thread the pass gains nothing on
/// small grids (docs/engineering/performance.md, "Which path"). A rule fixed
/// from one machine's figures can be wrong on the next, so the run measures.
#include <cstdint>

namespace indentlab {

/// Which path the next steps take, from the rates measured so far.
///
/// Work is measured in windows of at least window_cells cell updates (a
/// quarter of that for the slower path's: probe_share). After
/// warmup_windows blocked windows that are not measured, the run takes one
/// window blocked and one step by step, then takes the faster
/// (by at least `margin`, else it keeps the one it has) for between
/// exploit_windows and max_exploit_windows windows (fewer the closer the two
/// rates: see probe_cost), then measures the other one again for one window,
/// and so on. A slowdown of the path in use is seen at the next window; a
/// speed-up of the other one at its next measurement.
class PathSelector {
public:
  enum class Path : std::uint8_t { Blocked, StepByStep };

  struct Settings {
    double window_cells = 2e7; ///< cell updates in one measuring window (about 20 ms here)
    int exploit_windows = 24;  ///< fewest windows on the faster path before the other is measured again
    /// The share of the time the measuring of the slower path may cost: the
    /// faster path runs (ratio - 1) / probe_cost windows between two
    /// measurements of the other (ratio: faster over slower rate), at least
    /// exploit_windows and at most max_exploit_windows. At 4000 x 2000 on two
    /// threads, where the pass runs at twice step by step, a probe every 24
    /// windows cost 4 %; every 100, 1 %.
    double probe_cost = 0.01;
    int max_exploit_windows = 400; ///< most windows between two measurements of the slower path
    double margin = 0.03;          ///< the other path must be this much faster to be taken
    /// Windows at the start not measured: the first touch of the field arrays
    /// (their pages are mapped as they are first written) and the threads'
    /// start make the first window of a run slow on whichever path it is
    /// (fig2 at 1000 x 500, two threads: 5.3e8 blocked, against 1.7e9 after).
    int warmup_windows = 1;
    /// A window of the path other than the faster one (its measurement) is
    /// this share of window_cells: measuring it costs a quarter as much. On
    /// one thread at 1000 x 500, where the pass runs at 1.4 times step by
    /// step, full windows cost the 400-step run of bench_paths.sh 2-5 %.
    double probe_share = 0.25;
  };

  PathSelector() = default;
  explicit PathSelector(Settings s) : settings_(s) {}

  /// The path of the next steps.
  Path path() const { return current_; }

  /// Work done on path p: cells updated in `seconds` of wall-clock time
  /// (ignored unless p is path(): steps taken one at a time for another
  /// reason do not measure the step-by-step path).
  void record(Path p, double cells, double seconds);

  /// Cell updates per second of each path's last finished window (0: none yet).
  double rate(Path p) const { return rate_[index(p)]; }

  /// Windows finished so far.
  std::int64_t windows() const { return windows_; }

private:
  static int index(Path p) { return p == Path::Blocked ? 0 : 1; }
  static Path other(Path p) { return p == Path::Blocked ? Path::StepByStep : Path::Blocked; }
  void finish_window();
  int exploit_windows() const;

  Settings settings_{};
  Path current_ = Path::Blocked;
  Path best_ = Path::Blocked;
  double cells_ = 0, seconds_ = 0; // of the window being measured
  double rate_[2] = {0, 0};
  int on_best_ = 0; // windows on the best path since the other was measured
  std::int64_t windows_ = 0;
};

} // namespace indentlab
