#pragma once
/// @file main_window.hpp
/// The IndentLab main window (issue 3): field view, live plots, speed
/// readout, parameter panels, run controls, time slider, save/open/export,
/// status bar. The solver runs in the RunController's worker; this window
/// only takes frames (coalesced by a short timer) and draws them.

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>

#include "indentlab/frame.hpp"
#include "indentlab/gui/run_controller.hpp"
#include "indentlab/output.hpp"
#include "indentlab/scene.hpp"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QSlider;
class QSpinBox;

namespace indentlab::gui {

class FieldView;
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
  void setField(FieldKind field);
  /// Axisymmetric scenes: the revolved 3-D view (true) or the mirrored (r, z)
  /// section (false). False, with a status message, where refused.
  bool setRevolvedView(bool on);
  bool saveRun(const QString& path);
  bool openRun(const QString& path);
  bool exportView(const QString& path);
  bool exportPlotData(const QString& path);

  /// Run exactly `steps` more steps (pausing the run first) and wait, with
  /// events processed, until the frame of that step is shown. False on
  /// timeout or failure. For tests and the --screenshot path.
  bool runSteps(int steps, int timeout_ms = 30000);
  /// The headless screenshot path (--screenshot): run `steps` steps, let the
  /// window settle, grab it and write a PNG. False on failure.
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
  SpeedGauge* speedGauge() const { return gauge_; }
  QSlider* timeSlider() const { return slider_; }
  /// The frame shown (nullopt before the first).
  const Frame* shownFrame() const;
  size_t historySize() const { return history_.size(); }
  /// Frames the time slider keeps, from the next frame on (tests: a history
  /// that wraps on a small grid); 0, the default: the memory budget (from the
  /// next start on).
  void setHistoryCapacity(size_t frames) {
    history_capacity_override_ = frames;
    if (frames > 0) history_capacity_ = frames;
  }
  bool replaying() const { return replay_.has_value(); }
  QString bannerText() const;
  /// The status bar's contact status (impact, load-unload table): "punch
  /// separated at t = ...", "punch landed again at t = ...", or "".
  QString contactStatusText() const;
  /// Redraws so far and the redraw rate over the last second.
  long redraws() const { return redraws_; }
  double redrawRate() const { return fps_; }
  /// Smoothed wall time of one redraw (field image, plots), ms.
  double redrawCost() const { return redraw_cost_ms_; }
  /// Cores busy outside the GUI thread over the last window of at least
  /// 250 ms (the redraw budget's measure); -1 before the first window. Call
  /// on the GUI thread.
  double busyCoresOutsideGui() { return others_busy_cores(); }

  // Compare runs (issue 11, item 3; docs/gui.md).
  /// Pin the current run as the reference: its curves stay in all plots
  /// (dashed) while the next runs draw over them.
  void pinReference();
  void clearReference();
  bool hasReference() const { return reference_.has_value(); }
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
  /// First show: the docks' widths follow the window's (a 1280 px screen
  /// leaves the field and plots most of it), unless a saved state was restored.
  void showEvent(QShowEvent* event) override;

private:
  void build_actions();
  void build_field_bar(QWidget* host);
  void load_field_choices(); // the field list of scene_'s geometry
  void on_frame_ready();
  void take_frame();
  /// Cores busy outside the GUI thread (solver, output) over the last 250 ms or more; -1 before the first
  /// window.
  double others_busy_cores();
  void on_state(RunState state);
  void show_index(int index);
  /// Moves `frame` into the history; `frame` is left with the buffers of the
  /// entry that left the history (replaced or dropped), else empty.
  void push_history(Frame& frame);
  void update_status();
  void update_speed(size_t samples);
  void show_banner(const QString& text);
  void apply_view_options();
  void load_settings();
  void save_settings();
  void start_run(bool paused);
  QString dialog_dir() const;

  MainWindowOptions options_;
  RunController controller_;
  Scene scene_;

  FieldView* view_ = nullptr;
  PlotPanel* plots_ = nullptr;
  ScenePanel* panel_ = nullptr;
  TeachTools* teach_ = nullptr;
  RegimeTab* regime_ = nullptr;
  SpeedGauge* gauge_ = nullptr;
  QLabel *speed_label_ = nullptr, *banner_ = nullptr;
  QLabel* speed_caption_ = nullptr; // the gauge's caption: contact edge or radius
  QSlider* slider_ = nullptr;
  QLabel* slider_label_ = nullptr;
  QSpinBox* steps_per_frame_ = nullptr;
  QCheckBox* paced_ = nullptr;
  QComboBox* field_ = nullptr;
  Geometry field_geometry_ = Geometry::Plane; // the geometry field_ lists the fields of
  QCheckBox *follow_ = nullptr, *mirror_ = nullptr, *punch_ = nullptr, *contact_ = nullptr,
            *fronts_ = nullptr, *rayleigh_ = nullptr;
  QLineEdit *range_lo_ = nullptr, *range_hi_ = nullptr;
  QLabel *status_state_ = nullptr, *status_step_ = nullptr, *status_rate_ = nullptr, *status_fps_ = nullptr;
  QLabel* status_contact_ = nullptr;
  QAction *act_run_ = nullptr, *act_step_ = nullptr, *act_reset_ = nullptr;

  QTimer coalesce_;
  FramePacket packet_;
  std::deque<Frame> history_;
  size_t history_capacity_ = 256;
  size_t history_capacity_override_ = 0;
  int shown_ = -1;   // index into history_
  bool live_ = true; // follow the newest frame
  bool state_restored_ = false, docks_sized_ = false;
  std::vector<double> edge_t_, edge_X_; // X(t) of the whole run
  double steps_per_second_ = 0, cells_per_second_ = 0;
  int total_steps_ = 0;

  // Replay of a saved run.
  struct Replay {
    std::string path;
    RunFile file;
    std::vector<size_t> rows; // stored step of each history frame
  };
  std::optional<Replay> replay_;
  void replay_fill_field(Frame& frame, size_t row);

  // Compare runs: the pinned run's frames (as kept for its slider) and X(t).
  struct Reference {
    Scene scene;
    QString label;
    std::deque<Frame> frames;
    std::vector<double> t, X;
  };
  std::optional<Reference> reference_;
  bool difference_ = false, difference_shown_ = false;
  const Frame* reference_shown_ = nullptr;
  Frame difference_frame_;
  QCheckBox* difference_box_ = nullptr;
  QCheckBox* revolved_box_ = nullptr;
  QAction *act_pin_ = nullptr, *act_unpin_ = nullptr;
  const Frame* reference_frame_at(double t) const;
  void show_field(const Frame& frame);

  // Redraw budget: redraws may take most of the GUI thread's time where the
  // solver leaves a core free, else a share of the wall time (a fifth while
  // the solver runs flat out, a half paced): the GUI must not slow the solver.
  QElapsedTimer redraw_clock_;
  qint64 redraw_started_ns_ = -1, last_redraw_ms_ = 0;
  double redraw_cost_ms_ = 20;
  qint64 cpu_sample_ms_ = -1;      ///< wall time of the last CPU sample (redraw_clock_), ms
  double cpu_sample_others_s_ = 0; ///< process CPU outside the GUI thread then, s
  double others_cores_ = -1;       ///< cores busy outside the GUI thread, last window; -1: none yet
  long redraws_ = 0;
  double fps_ = 0;
  long fps_count_ = 0;
  QElapsedTimer fps_clock_;
};

} // namespace indentlab::gui
