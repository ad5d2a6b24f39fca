#include "indentlab/gui/teach_tools.hpp"

#include <cmath>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QScrollArea>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>

#include "indentlab/error.hpp"
#include "indentlab/geometry_words.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/lesson_panel.hpp"
#include "indentlab/gui/run_controller.hpp"
#include "indentlab/gui/trace_plot.hpp"
#include "indentlab/units.hpp"

namespace indentlab::gui {

TeachTools::TeachTools(QMainWindow* window, QToolBar* toolbar, RunController* controller, FieldView* view)
    : QObject(window), window_(window), controller_(controller), view_(view) {
  lesson_ = new LessonPanel;
  auto* scroll = new QScrollArea;
  scroll->setWidget(lesson_);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(280);
  lesson_dock_ = new QDockWidget(tr("Lesson"), window);
  lesson_dock_->setObjectName("lesson");
  lesson_dock_->setWidget(scroll);
  lesson_dock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                            QDockWidget::DockWidgetClosable);
  window->addDockWidget(Qt::RightDockWidgetArea, lesson_dock_);

  traces_ = new TracePlot;
  trace_dock_ = new QDockWidget(tr("Receivers"), window);
  trace_dock_->setObjectName("receivers");
  trace_dock_->setWidget(traces_);
  trace_dock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                           QDockWidget::DockWidgetClosable);
  window->addDockWidget(Qt::RightDockWidgetArea, trace_dock_);

  toolbar->addSeparator();
  paper_grid_ = new QAction(tr("Paper grid (d/50)"), window);
  paper_grid_->setObjectName("paper_grid");
  paper_grid_->setCheckable(true);
  paper_grid_->setToolTip(tr("Run on the paper's own grid h = d/50 (grid.dx = 0.02) instead of the preset's "
                             "default, the coarsest grid that reaches 0.1 % on its reference"));
  toolbar->addAction(paper_grid_);
  connect(paper_grid_, &QAction::triggered, this,
          [this](bool on) { emit sceneRequested(withPaperGrid(scene_, on)); });

  presenter_action_ = new QAction(tr("Presenter mode"), window);
  presenter_action_->setObjectName("presenter_mode");
  presenter_action_->setCheckable(true);
  presenter_action_->setShortcut(QKeySequence(Qt::Key_F11));
  presenter_action_->setToolTip(tr("Presenter mode (F11): larger fonts, panels hidden, the field and the "
                                   "plots full screen"));
  toolbar->addAction(presenter_action_);
  window->addAction(presenter_action_); // F11 also while the toolbar is hidden
  connect(presenter_action_, &QAction::toggled, this, [this](bool on) { setPresenterMode(on); });

  si_label_ = new QLabel;
  si_label_->setObjectName("si_readout");
  window->statusBar()->addWidget(si_label_, 1);

  connect(traces_, &TracePlot::removeRequested, this, &TeachTools::removeReceiver);
  connect(lesson_, &LessonPanel::unitsChanged, this, [this] { traces_->setUnits(lesson_->units()); });
  connect(controller_, &RunController::resultsReady, this, [this] {
    if (const RunController::Results* r = controller_->results())
      lesson_->setRunResults(r->summary, r->t, r->X);
  });
  connect(lesson_, &LessonPanel::applyMaterialKappa, this, [this](double kappa) {
    Scene s = scene_;
    s.material.kappa = kappa;
    if (const auto u = lesson_->units()) s.units.d = u->d;
    emit sceneRequested(s);
  });
  connect(lesson_, &LessonPanel::eventReached, this, [this](const Event& e) {
    window_->statusBar()->showMessage(
        tr("Event at t = %1: %2").arg(e.t, 0, 'f', 4).arg(QString::fromStdString(e.label)), 8000);
    if (lesson_->pauseAtEvents() && controller_->state() == RunState::Running) controller_->pause();
  });
}

Scene TeachTools::withPaperGrid(const Scene& scene, bool on) {
  Scene s = scene;
  if (on) {
    s.grid.dx = paper_dx;
    return s;
  }
  // Off: the preset's default grid when the scene is a preset, else d/100.
  try {
    s.grid.dx = scene_from_preset(scene.name).grid.dx;
  } catch (const InputError&) {
    s.grid.dx = 0.01;
  }
  return s;
}

void TeachTools::setScene(const Scene& scene) {
  scene_ = scene;
  punch_ = ContactHistory{};
  lesson_->setScene(scene);
  traces_->setScene(scene);
  traces_->setUnits(lesson_->units());
  paper_grid_->blockSignals(true);
  paper_grid_->setChecked(std::abs(scene.grid.dx - paper_dx) < 1e-12);
  paper_grid_->blockSignals(false);
  si_label_->clear();
  std::vector<FieldMarker> markers;
  for (std::size_t r = 0; r < scene.receivers.size(); ++r)
    markers.push_back(
        {scene.receivers[r].first, scene.receivers[r].second, receiver_name(r), QColor(255, 255, 255)});
  if (view_) view_->setMarkers(std::move(markers));
}

void TeachTools::onPacket(const FramePacket& packet, const std::vector<double>& t,
                          const std::vector<double>& X) {
  traces_->append(packet.receiver_t, packet.receiver_u, packet.receiver_v);
  punch_.t.insert(punch_.t.end(), packet.t.begin(), packet.t.end());
  punch_.p.insert(punch_.p.end(), packet.p.begin(), packet.p.end());
  punch_.t_P.insert(punch_.t_P.end(), packet.t_P.begin(), packet.t_P.end());
  punch_.P.insert(punch_.P.end(), packet.P.begin(), packet.P.end());
  lesson_->setEdgeHistory(t, X, &punch_);
  traces_->setEvents(lesson_->events());
}

void TeachTools::onFrame(const Frame& f) {
  const auto u = lesson_->units();
  if (!u) {
    // QLabel::clear() asks for a relayout of the status bar (and so of the
    // window) even when the label is empty already.
    if (!si_label_->text().isEmpty()) si_label_->clear();
    return;
  }
  auto si = [&](Quantity q, double v) { return QString::fromStdString(format_si(u->to_si(q, v), q)); };
  // r-z: the contact radius a and the total force F (N); plane: X and P per length (N/m).
  const GeometryWords& w = geometry_words(f.geometry);
  QString text =
      tr("SI: t = %1 · %2 = %3 · p = %4 · %5 = %6")
          .arg(si(Quantity::Time, f.t), QString::fromUtf8(w.edge),
               si(Quantity::Length, std::max(0.0, f.edge_subgrid)), si(Quantity::Length, f.penetration),
               QString::fromUtf8(w.load), si(w.load_quantity, f.load));
  if (scene_.motion.kind == MotionKind::Velocity)
    text += tr(" · V = %1").arg(si(Quantity::Velocity, scene_.motion.V));
  if (scene_.motion.kind == MotionKind::Acceleration)
    text += tr(" · a = %1").arg(si(Quantity::Acceleration, scene_.motion.a));
  si_label_->setText(text);
}

void TeachTools::addReceiver(double x, double y) {
  Scene s = scene_;
  s.receivers.emplace_back(std::abs(x), y);
  try {
    validate(s);
  } catch (const InputError& e) {
    window_->statusBar()->showMessage(tr("Receiver refused: %1").arg(QString::fromStdString(e.what())), 8000);
    return;
  }
  trace_dock_->show();
  trace_dock_->raise();
  emit sceneRequested(s);
}

void TeachTools::removeReceiver(std::size_t r) {
  if (r >= scene_.receivers.size()) return;
  Scene s = scene_;
  s.receivers.erase(s.receivers.begin() + static_cast<std::ptrdiff_t>(r));
  emit sceneRequested(s);
}

void TeachTools::setPresenterMode(bool on) {
  if (on == presenter_) return;
  presenter_ = on;
  if (presenter_action_->isChecked() != on) presenter_action_->setChecked(on);
  if (on) {
    // Leaving presenter mode gives back the window and its docks exactly as they were.
    normal_state_ = window_->saveState();
    normal_geometry_ = window_->saveGeometry();
    hidden_.clear();
    auto hide = [this](QWidget* w) {
      if (w && w->isVisible()) {
        w->hide();
        hidden_.push_back(w);
      }
    };
    for (auto* d : window_->findChildren<QDockWidget*>())
      if (d != trace_dock_ || traces_->count() == 0) hide(d);
    for (auto* t : window_->findChildren<QToolBar*>())
      hide(t);
    hide(window_->statusBar());
    hide(window_->findChild<QWidget*>("field_bar"));
    normal_font_ = window_->font();
    QFont big = normal_font_;
    big.setPointSizeF(normal_font_.pointSizeF() * 1.6);
    window_->setFont(big);
    was_maximized_ = window_->isMaximized();
    window_->showFullScreen();
  } else {
    // The font first: the status bar sizes its rows for its font when shown.
    window_->setFont(normal_font_);
    for (QWidget* w : hidden_)
      w->show();
    hidden_.clear();
    if (was_maximized_)
      window_->showMaximized();
    else
      window_->showNormal();
    window_->restoreGeometry(normal_geometry_);
    // A tab bar the window made for its docks in presenter mode keeps the
    // larger font (QMainWindow sets the font it had then); restored over
    // its taller tabs, the docks' split came back 3 px off.
    window_->restoreState(normal_state_);
    QTimer::singleShot(0, window_, [w = window_, state = normal_state_] { w->restoreState(state); });
  }
}

} // namespace indentlab::gui
