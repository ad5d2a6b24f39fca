#pragma once
/// @file readouts.hpp
/// The window's readouts: the contact edge's speed under the field view
/// (caption, gauge against cR, c2, c1, and the number with its regime) and
/// the status bar (run state, step and time, solver rate, redraw rate,
/// contact status).

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include <QCoreApplication>
#include <QString>
#include <QWidget>

#include "indentlab/frame.hpp"
#include "indentlab/scene.hpp"

class QLabel;
class QStatusBar;

namespace indentlab::gui {

class SpeedGauge;
class SpeedTextBox;
class StatusTextBox;

/// Caption ("speed_caption"), gauge, the speed's line ("speed_readout") and
/// under it the speeds it is read against ("speed_levels") in a row
/// ("speed_row"); the text's changes do not relay out the window.
class EdgeSpeedRow : public QWidget {
  Q_OBJECT
public:
  explicit EdgeSpeedRow(QWidget* parent);
  SpeedGauge* gauge() const { return gauge_; }
  /// A new run of `scene` (a live one or a replay): the material, the
  /// geometry's words, the reference speed (computed here, once a scene);
  /// no speed yet.
  void setScene(const Scene& scene);
  /// alpha = dX/dt (da/dt in r-z) at sample n - 1 of X(t) of a run of the
  /// last setScene's scene (live_edge_speed over the window that fits the motion).
  void showSpeed(const std::vector<double>& t, const std::vector<double>& X, size_t n);

private:
  // What showSpeed needs of the scene, taken by setScene.
  bool changing_ = false; ///< impact or table: the edge's speed changes through the run
  double dt_ = 0, dx_ = 0, kappa_ = 0.3;
  std::optional<double> reference_;
  SpeedGauge* gauge_ = nullptr;
  QLabel *caption_ = nullptr, *text_ = nullptr;
  SpeedTextBox* text_box_ = nullptr; ///< holds text_ (readouts.cpp)
};

/// "1 thread", "2 threads": n and the noun in the number n takes.
QString count_noun(long n, const QString& one, const QString& many);

/// The rate at which the run shown advances, steps per second of wall time:
/// the steps between the oldest and the newest of the samples (wall time
/// s, step shown) taken over the last `window` seconds. A paced run advances
/// at most 30 frames of steps/frame steps a second, whatever the solver
/// could do. No Qt, no clock of its own (the caller's times).
class AdvanceRate {
public:
  explicit AdvanceRate(double window = 1.0) : window_(window) {}
  /// A frame of step `step` shown at wall time `wall` (s, non-decreasing).
  void sample(double wall, int step);
  /// Steps per second over the window; 0 with fewer than two samples in it.
  double rate() const;
  void clear() { samples_.clear(); }

private:
  double window_;
  std::vector<std::pair<double, int>> samples_;
};

/// What the status bar shows.
struct StatusLine {
  QString state;      ///< "Running", "replay: run.h5", ...
  const Frame* frame; ///< the frame shown, or nullptr
  int total_steps;    ///< of the run (the stored steps of a replay)
  double t_end;       ///< the run's end time (a replay's last stored time)
  bool replay;        ///< no solver rate for a replay
  double steps_per_second, cells_per_second, redraw_rate; ///< the solver's capacity (stepping time only)
  double advance_rate; ///< steps per second the run shown advances (AdvanceRate); 0 when not running
  QString contact;     ///< the contact status (impacts, tables), or ""
};

/// The status bar's labels; those that change every frame (step and time,
/// rates) at the fixed width of their widest text in the run, in boxes whose
/// size their texts do not change (no relayout of the window per frame).
class StatusReadouts {
  Q_DECLARE_TR_FUNCTIONS(StatusReadouts)
public:
  explicit StatusReadouts(QStatusBar* bar);
  void show(const StatusLine& line);
  QString contact() const;

private:
  QLabel *state_, *step_, *rate_, *fps_, *contact_;
  StatusTextBox *step_box_, *rate_box_, *fps_box_; ///< hold step_, rate_, fps_ (readouts.cpp)
};

} // namespace indentlab::gui
