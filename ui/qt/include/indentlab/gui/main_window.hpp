#pragma once
/// @file main_window.hpp
/// The IndentLab main window: field view, live plots, speed
/// readout, parameter panels, run controls, time slider, save/open/export,
/// status bar. The solver runs in the RunController's worker; this window
/// only takes frames (coalesced by a short timer) and draws them.

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <QElapsedTimer>
#include <QMainWindow>
#include <QSize>
#include <QString>
#include <QTimer>

#include "indentlab/frame.hpp"
#include "indentlab/gui/frame_history.hpp"
#include "indentlab/gui/readouts.hpp"
#include "indentlab/gui/redraw_budget.hpp"
#include "indentlab/gui/reference_pin.hpp"
#include "indentlab/gui/run_controller.hpp"
#include "indentlab/gui/run_replay.hpp"
#include "indentlab/scene.hpp"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QSlider;
class QSpinBox;

namespace indentlab::gui {

class FieldBar;
class FieldView;
class RunToolbar;
class PlotPanel;
class RegimeTab;
class ScenePanel;
class TeachTools;
class SpeedGauge;

struct MainWindowOptions {
  bool use_settings = true;  ///< read and write QSettings (off in tests)
  bool autostart = true;     ///< start running the scene at once
  bool painter_view = false; ///< no OpenGL: the field view drawn with QPainter only (--painter-view; the
                             ///< section is painted anyway under a software renderer)
};

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(const Scene& scene, MainWindowOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Actions (also bound to the toolbar and shortcuts).
  void runOrPause();
  void stepOnce();
  void reset();
  /// A new scene: restart the run cleanly (keeps running if it was).
  void setScene(const Scene& scene);
  /// Show `field`: the list, the worker's next frames (and those of every
  /// later run), a replay's frames and the exports follow. A replay shows
  /// only fields its snapshots hold (else the first stored, with a status
  /// message); a field the geometry does not list is ignored.
  void setField(FieldKind field);
  /// The field shown (the one owner of that state; main_window_field.cpp).
  FieldKind field() const { return field_; }
  /// Axisymmetric scenes: the revolved 3-D view (true) or the mirrored (r, z)
  /// section (false). False, with a status message, where refused.
  bool setRevolvedView(bool on);
  /// Save the run (HDF5) to `path`, with ".h5" appended to a name without a
  /// suffix (Open lists *.h5). False, with a banner, on failure.
  bool saveRun(const QString& path);
  bool openRun(const QString& path);
  /// The field view as a PNG at `size` pixels (empty: as shown), laid out
  /// at that size for the picture (the labels follow it) and then back,
  /// nothing shown on screen in between.
  bool exportView(const QString& path, QSize size = {});
  /// The sizes Export view as PNG… offers for a view of `shown` pixels:
  /// as shown, twice, three times, 1920 x 1080 and 3840 x 2160.
  static std::vector<std::pair<QString, QSize>> exportSizes(QSize shown);
  bool exportPlotData(const QString& path);

  /// Run exactly `steps` more steps (pausing the run first) and wait, with
  /// events processed, until the frame of that step is shown. False on
  /// timeout, failure or a quit signal (quit_on_signals.hpp). For tests and
  /// the --screenshot path.
  bool runSteps(int steps, int timeout_ms = 30000);
  /// The headless screenshot path (--screenshot): run `steps` steps, let the
  /// window settle, grab it and write a PNG. False on failure or a quit
  /// signal (then no PNG is written).
  bool screenshot(const QString& path, int steps);
  /// Wait (events processed) until the run has left Running. For tests.
  bool waitUntilStopped(int timeout_ms);

  RunController& controller() { return controller_; }
  FieldView* fieldView() const { return view_; }
  PlotPanel* plots() const { return plots_; }
  ScenePanel* scenePanel() const { return panel_; }
  /// Lesson, receivers, units, presenter mode, paper grid (teach_tools.hpp).
  TeachTools* teachTools() const { return teach_; }
  /// The Regime tab: sweeps of the current scene (regime_tab.hpp).
  RegimeTab* regimeTab() const { return regime_; }
  SpeedGauge* speedGauge() const;
  QSlider* timeSlider() const { return slider_; }
  /// The frame shown (nullopt before the first).
  const Frame* shownFrame() const;
  size_t historySize() const { return history_.size(); }
  /// Frames the time slider keeps, from the next frame on (tests: a history
  /// that wraps on a small grid); 0, the default: the memory budget (from the
  /// next start on).
  void setHistoryCapacity(size_t frames) { history_.set_capacity_override(frames); }
  bool replaying() const { return replay_.has_value(); }
  QString bannerText() const;
  /// The status bar's contact status (impact, load-unload table): "punch
  /// separated at t = ...", "punch landed again at t = ...", or "".
  QString contactStatusText() const;
  /// Redraws so far and the redraw rate over the last second.
  long redraws() const { return budget_.redraws(); }
  double redrawRate() const { return budget_.rate(); }
  /// Smoothed wall time of one redraw (field image, plots), ms.
  double redrawCost() const { return budget_.cost_ms(); }
  /// Cores busy outside the GUI thread over the last window of at least
  /// 250 ms (the redraw budget's measure); -1 before the first window. Call
  /// on the GUI thread.
  double busyCoresOutsideGui() { return budget_.others_busy_cores(); }

  // Compare runs (docs/engineering/gui.md).
  /// Pin the current run as the reference: its curves stay in all plots
  /// (dashed) while the next runs draw over them.
  void pinReference();
  void clearReference();
  bool hasReference() const { return reference_.pinned(); }
  /// Show field(this run) - field(reference) at the same time where the
  /// grids, the field and the time agree (else the field, and the caption
  /// says why).
  void setDifference(bool on);
  /// The difference is what the field view shows now.
  bool differenceShown() const { return difference_shown_; }
  /// Run `reference` for `steps` steps (all of it if < 0), pin it, then
  /// start `scene` paused (the --reference-set path). False on failure.
  bool pinReferenceRun(const Scene& reference, const Scene& scene, int steps);
  /// The reference frame matched to the frame shown (nullptr: none).
  const Frame* referenceFrameShown() const { return reference_shown_; }

protected:
  void closeEvent(QCloseEvent* event) override;
  /// Enter or Escape in a text field of the window (a parameter, a sweep
  /// range) ends its editing: the focus goes to the field view, and Space,
  /// the arrows, Home, End and "." run, step and scrub again (while a text
  /// field has the focus they edit it).
  bool eventFilter(QObject* watched, QEvent* event) override;
  /// First show: the docks' widths follow the window's (a 1280 px screen
  /// leaves the field and plots most of it), unless a saved state was restored.
  void showEvent(QShowEvent* event) override;

private:
  // The window's parts, built in the constructor.
  QWidget* build_centre(); // banner, field bar, view, time slider, speed row over the plots
  QWidget* build_time_slider(QWidget* parent);
  void build_parameters_dock(); // the Scene panel in a scrolling dock
  void build_actions();         // the Run toolbar and the keyboard-only actions
  void connect_parts();         // worker, panel, slider and view signals
  void on_frame_ready();
  void take_frame();
  void on_state(RunState state);
  void show_index(int index);
  /// Moves `frame` into the history; `frame` is left with the buffers of the
  /// entry that left the history (replaced or dropped), else empty.
  void push_history(Frame& frame);
  void set_slider_to_history(bool dropped);
  void update_status();
  void show_banner(const QString& text);
  void apply_view_options();
  void load_settings();
  void save_settings();
  void start_run(bool paused);
  void show_scene_geometry(); // field list, revolved view and words of scene_'s geometry
  void replay_fill_fields();  // the replay's frames' field from the snapshots
  QString dialog_dir() const;
  void show_field(const Frame& frame);
  void adopt_field(FieldKind field); // field_, the list and the worker

  MainWindowOptions options_;
  RunController controller_;
  Scene scene_;
  FieldKind field_ = FieldKind::SigmaYY; // the field shown

  FieldView* view_ = nullptr;
  PlotPanel* plots_ = nullptr;
  ScenePanel* panel_ = nullptr;
  TeachTools* teach_ = nullptr;
  RegimeTab* regime_ = nullptr;
  FieldBar* field_bar_ = nullptr;
  EdgeSpeedRow* speed_row_ = nullptr;
  std::unique_ptr<StatusReadouts> status_;
  QLabel* banner_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* slider_label_ = nullptr;
  RunToolbar* toolbar_ = nullptr;

  QTimer coalesce_;
  FramePacket packet_;
  FrameHistory history_;
  int shown_ = -1;   // index into history_
  bool live_ = true; // follow the newest frame
  bool state_restored_ = false, docks_sized_ = false;
  double steps_per_second_ = 0, cells_per_second_ = 0;
  int total_steps_ = 0;

  std::optional<RunReplay> replay_; // a saved run replayed (Open run…)

  // Compare runs: the pinned run and the difference view.
  ReferencePin reference_;
  bool difference_ = false, difference_shown_ = false;
  const Frame* reference_shown_ = nullptr;
  Frame difference_frame_;

  RedrawBudget budget_;
  AdvanceRate advance_; // the steps shown per second of wall time
  QElapsedTimer wall_;
};

} // namespace indentlab::gui
