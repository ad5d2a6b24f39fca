#pragma once
/// @file teach_tools.hpp
/// The teaching tools of the main window (7;
/// docs/lessons.md): the Lesson dock (lesson text, events, physical units), the
/// Receivers dock (traces with predicted arrivals), presenter mode (F11:
/// larger fonts, panels hidden, full screen), the "Paper grid (d/50)" toggle
/// and the SI readout in the status bar. The main window forwards its scene,
/// its frames and Ctrl+clicks on the field; everything else lives here.

#include <optional>
#include <vector>

#include <QByteArray>
#include <QFont>
#include <QObject>

#include "indentlab/events.hpp"
#include "indentlab/frame.hpp"
#include "indentlab/gui/run_controller.hpp"
#include "indentlab/scene.hpp"

class QAction;
class QDockWidget;
class QLabel;
class QMainWindow;
class QToolBar;

namespace indentlab::gui {

class FieldView;
class LessonPanel;
class TracePlot;

class TeachTools : public QObject {
  Q_OBJECT
public:
  /// Adds the docks, the actions (to `toolbar`) and a status-bar label to
  /// `window`; marks the receivers on `view`.
  TeachTools(QMainWindow* window, QToolBar* toolbar, RunController* controller, FieldView* view);

  /// A new run on `scene` (lesson, receivers, units, paper-grid state).
  void setScene(const Scene& scene);
  /// A packet taken by the window; (t, X): the whole edge history so far.
  void onPacket(const FramePacket& packet, const std::vector<double>& t, const std::vector<double>& X);
  /// The frame shown (SI readout).
  void onFrame(const Frame& frame);

  /// The grid spacing of the paper's figures (docs/method.md section 3): d/50.
  static constexpr double paper_dx = 0.02;
  /// The scene with the paper's grid (on) or its preset's default grid (off).
  static Scene withPaperGrid(const Scene& scene, bool on);

  void setPresenterMode(bool on);
  bool presenterMode() const { return presenter_; }

  LessonPanel* lessonPanel() const { return lesson_; }
  TracePlot* tracePlot() const { return traces_; }
  QAction* paperGridAction() const { return paper_grid_; }
  QAction* presenterAction() const { return presenter_action_; }
  QLabel* siLabel() const { return si_label_; }

signals:
  /// The scene should change (paper grid, a receiver placed, the material's kappa).
  void sceneRequested(const indentlab::Scene& scene);

public:
  /// A receiver at (x, y) (d; from a click on the field, x folded to >= 0):
  /// added to the scene, and the run restarted to record it from t = 0.
  void addReceiver(double x, double y);
  /// Receiver r (0-based) removed from the scene, the run restarted without it.
  void removeReceiver(std::size_t r);

private:
  QMainWindow* window_;
  RunController* controller_;
  FieldView* view_;
  Scene scene_;
  ContactHistory punch_; // the run's punch history so far (contact events)
  LessonPanel* lesson_ = nullptr;
  TracePlot* traces_ = nullptr;
  QDockWidget *lesson_dock_ = nullptr, *trace_dock_ = nullptr;
  QAction *paper_grid_ = nullptr, *presenter_action_ = nullptr;
  QLabel* si_label_ = nullptr;
  bool presenter_ = false;
  std::vector<QWidget*> hidden_; // what presenter mode hid
  QFont normal_font_;
  QByteArray normal_state_, normal_geometry_; // the window before presenter mode (saveState, saveGeometry)
  bool was_maximized_ = false;
};

} // namespace indentlab::gui
