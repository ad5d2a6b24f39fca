#pragma once
/// @file regime_tab.hpp
/// The Regime tab of the main window (docs/sweeps.md, "The
/// Regime tab"): sweep one or two keys of the current scene (range, steps,
/// scale, optional accuracy target), run the sweep in the background on a
/// pool of threads while the main view stays usable, and draw the cases as
/// they finish: alpha/c1 against the axis with the reference curve and the
/// cR, c2, c1 lines (one axis) or the regime-coloured plane of the two axes
/// with the analytic boundaries (two axes). A click on a point opens that
/// case in the main view. Save writes a sweep directory exactly as
/// indentlab-sweep leaves it (sweep.json, results.csv, results.h5); Load
/// reads one (or a SPEC file with its results.csv beside it).
///
/// The sweep is the solver library's (run_sweep of sweep.hpp, the engine of
/// indentlab-sweep), run by a SweepController on its own thread into a
/// working directory; the figure is ui/render's regime_map_figure, drawn with
/// gui::Plot. The SweepController (sweep_controller.hpp) hands the rows over
/// as the RunController hands over frames (worker_hand_off.hpp); the tab
/// takes them on a short coalescing timer and redraws once.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QString>
#include <QTimer>
#include <QWidget>

#include "indentlab/gui/sweep_controller.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/sweep.hpp"

class QCheckBox;
class QComboBox;
class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTemporaryDir;
class QVBoxLayout;

namespace indentlab::gui {

class ElidedLabel;
class MainWindow;
class Plot;

/// The Regime tab: a dock of the main window, tabified with the Lesson dock.
class RegimeTab : public QWidget {
  Q_OBJECT
public:
  /// Adds the "Regime" dock to `window`; cases open through window->setScene.
  explicit RegimeTab(MainWindow* window);
  ~RegimeTab() override;

  /// The SPEC the controls describe, over the main window's current scene
  /// (base: that scene; axes: the keys with their ranges; accuracy if
  /// checked). Throws InputError naming the key (as indentlab-sweep does).
  SweepSpec specFromControls() const;
  /// Start a sweep of the controls' SPEC. False (and the reason in the
  /// status line) on bad input.
  bool run();
  /// Start `spec` (tests, Load + Continue).
  bool runSpec(const SweepSpec& spec);
  /// Run the cases of the current sweep that have no ok row yet.
  bool continueSweep();
  void cancel();
  /// Write dir/sweep.json, dir/results.csv and dir/results.h5 (the format of
  /// indentlab-sweep's DIR). False, with the reason in the status line, on failure.
  bool save(const QString& dir);
  /// Read a sweep directory (or a SPEC file; its results.csv is looked for
  /// beside it). False, with the reason in the status line, on failure.
  bool load(const QString& path);
  /// Open case `index` of the current sweep in the main view. False when
  /// there is no such case or its scene is refused.
  bool openCase(long index);
  /// The case drawn nearest to `pos` (plot widget pixels), within `radius`
  /// pixels; -1 when none.
  long caseAt(const QPointF& pos, double radius = 10) const;

  const std::optional<SweepSpec>& spec() const { return spec_; }
  /// Rows of the current sweep, one per case, sorted by case.
  const std::vector<SweepRow>& rows() const { return rows_; }
  SweepController& controller() { return controller_; }
  /// Where the current sweep writes its table (a temporary directory that
  /// indentlab-sweep would accept with --resume); empty after a load.
  QString workingDirectory() const;
  /// Wait (events processed) until the sweep has left Running/Cancelling. Tests.
  bool waitUntilDone(int timeout_ms);

  Plot* plot() const { return plot_; }
  /// The status line's whole text (shown on one line, elided in the
  /// middle to the tab's width; whole in its tooltip).
  QString statusText() const;
  QDockWidget* dock() const { return dock_; }
  QComboBox* keyBox(int axis) const { return axis_[axis].key; }
  QLineEdit* fromEdit(int axis) const { return axis_[axis].from; }
  QLineEdit* toEdit(int axis) const { return axis_[axis].to; }
  QSpinBox* stepsBox(int axis) const { return axis_[axis].steps; }
  QComboBox* scaleBox(int axis) const { return axis_[axis].scale; }
  QCheckBox* secondAxisBox() const { return second_; }
  QCheckBox* accuracyBox() const { return use_accuracy_; }
  QDoubleSpinBox* accuracyValue() const { return accuracy_; }
  QSpinBox* jobsBox() const { return jobs_; }
  QPushButton* runButton() const { return run_button_; }
  /// The line that names the next sweep's base (the scene in the main view).
  QLabel* baseLabel() const { return base_; }
  QPushButton* cancelButton() const { return cancel_button_; }

signals:
  /// A case was opened in the main view.
  void caseOpened(long index);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  /// First shown: ranges suggested from the scene then in the main view.
  void showEvent(QShowEvent* event) override;

private:
  struct AxisControls {
    QComboBox* key = nullptr;
    QLineEdit *from = nullptr, *to = nullptr;
    QSpinBox* steps = nullptr;
    QComboBox* scale = nullptr;
  };
  void build();
  void build_axes(QVBoxLayout* top);    // key, range, steps and scale of each axis
  void build_options(QVBoxLayout* top); // accuracy target, jobs
  void build_buttons(QVBoxLayout* top); // run, cancel, continue, save, load
  void suggest_range(int axis);
  void take_rows();
  void on_state(SweepState state);
  void redraw();
  void update_buttons();
  void set_status(const QString& text);
  bool start(const SweepSpec& spec, bool resume);
  void show_spec_in_controls(const SweepSpec& spec);
  /// Names the next sweep's base in base_; says so when it is an opened case.
  void update_base();
  /// The opened case's words ("case 3 of the last sweep (motion.V = 0.05)")
  /// when the main view still shows it unchanged; "" otherwise.
  QString opened_case_in_view() const;

  MainWindow* window_;
  QDockWidget* dock_ = nullptr;
  SweepController controller_;
  QTimer coalesce_;
  std::unique_ptr<QTemporaryDir> work_; // the running sweep's directory
  std::optional<SweepSpec> spec_;
  std::vector<SweepRow> rows_;
  long opened_ = -1;         // case shown in the main view
  std::string opened_scene_; // its scene (JSON text), to tell whether the view still shows it
  QString opened_what_;      // its axis values, in words
  QLabel* base_ = nullptr;
  bool suggested_ = false;
  QString progress_;

  AxisControls axis_[2];
  QCheckBox *second_ = nullptr, *use_accuracy_ = nullptr;
  QDoubleSpinBox* accuracy_ = nullptr;
  QSpinBox* jobs_ = nullptr;
  QPushButton *run_button_ = nullptr, *cancel_button_ = nullptr, *continue_button_ = nullptr,
              *save_button_ = nullptr, *load_button_ = nullptr;
  ElidedLabel* status_ = nullptr; // one line, elided in the middle, whole in its tooltip
  QLabel* notes_ = nullptr;
  Plot* plot_ = nullptr;
};

} // namespace indentlab::gui
