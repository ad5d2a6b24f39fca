#pragma once
/// @file redraw_budget.hpp
/// How often the window redraws while the solver runs (docs/engineering/gui.md, "Redraw
/// budget"): frames from the worker are coalesced for a short time; while a
/// run goes at most kMaxRunningRate redraws a second, and where the solver
/// leaves no core free also at most a share of the wall time (two fifths
/// unpaced, a half paced), so that a slow display (software OpenGL) never
/// slows the solver much. Also counts the redraws and their rate. Call on
/// the GUI thread.

#include <QElapsedTimer>

#include "indentlab/scene.hpp"

namespace indentlab::gui {

class RedrawBudget {
public:
  /// The shortest coalescing wait, ms (from the start of the last redraw).
  static constexpr int kCoalesceMs = 16;
  /// The most redraws a second while a run goes, paced or not.
  static constexpr double kMaxRunningRate = 34.0;

  RedrawBudget();
  /// The wait before the next frame is taken, ms in [0, 1000]: kCoalesceMs
  /// from the start of the last redraw; while `running` also 1 / kMaxRunningRate
  /// s from it and, where no core is free, the duty cycle of the measured
  /// redraw cost.
  int wait_ms(bool running, bool paced, const Scene& scene);
  /// Cores busy outside the GUI thread (solver, output) over the last window
  /// of at least 250 ms; -1 before the first window.
  double others_busy_cores();

  /// A redraw starts now (its cost is measured up to rendered()).
  void redraw_started();
  /// The redraw begun at redraw_started() was handed to the views: counted.
  void redraw_drawn();
  /// The field view finished the redraw begun at redraw_started().
  void rendered();
  /// Smoothed wall time of one redraw (field image, plots), ms.
  double cost_ms() const { return cost_ms_; }
  long redraws() const { return redraws_; }
  /// Redraws a second over the last second or more.
  double rate() const { return fps_; }

private:
  QElapsedTimer clock_;
  qint64 started_ns_ = -1, last_redraw_ms_ = 0;
  double cost_ms_ = 20;
  qint64 cpu_sample_ms_ = -1;      ///< wall time of the last CPU sample (clock_), ms
  double cpu_sample_others_s_ = 0; ///< process CPU outside the GUI thread then, s
  double others_cores_ = -1;       ///< cores busy outside the GUI thread, last window; -1: none yet
  long redraws_ = 0;
  double fps_ = 0;
  long fps_count_ = 0;
  QElapsedTimer fps_clock_;
};

} // namespace indentlab::gui
