// The main window: composes its parts (see main_window.hpp) and runs the
// frames from the worker through them.

#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/quit_on_signals.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QScrollArea>
#include <QScrollBar>
#include <QShowEvent>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QVBoxLayout>

#include "indentlab/gui/field_bar.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/lesson_panel.hpp"
#include "indentlab/gui/paper_figure_action.hpp"
#include "indentlab/gui/plots.hpp"
#include "indentlab/gui/regime_tab.hpp"
#include "indentlab/gui/run_toolbar.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "indentlab/gui/speed_gauge.hpp"
#include "indentlab/gui/teach_tools.hpp"
#include "time_readout.hpp"
#include "window_icon.hpp"
#include "window_settings.hpp"

namespace indentlab::gui {

MainWindow::MainWindow(const Scene& scene, MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent), options_(options), scene_(scene) {
  setWindowTitle(tr("IndentLab"));
  setWindowIcon(make_window_icon());
  setCentralWidget(build_centre());
  build_parameters_dock();
  build_actions();
  add_paper_figure_action(this, [this] { return panel_->scene().name; });
  teach_ = new TeachTools(this, toolbar_, &controller_, view_);
  connect(teach_, &TeachTools::sceneRequested, this, &MainWindow::setScene);
  connect(view_, &FieldView::clicked, teach_, &TeachTools::addReceiver);
  // The Lesson dock's material and d: SI values beside the parameters, and units on input.
  connect(teach_->lessonPanel(), &LessonPanel::unitsChanged, this,
          [this] { panel_->setUnits(teach_->lessonPanel()->units()); });
  regime_ = new RegimeTab(this);
  status_ = std::make_unique<StatusReadouts>(statusBar());
  connect_parts();

  if (options_.use_settings) load_settings();
  apply_view_options();
  panel_->setScene(scene_);
  plots_->setScene(scene_);
  speedGauge()->setMaterial(scene_.material.kappa);
  field_ = field_bar_->field(); // the list's default, or the field the settings kept
  start_run(!options_.autostart);
  wall_.start();
  resize(1400, 900);
  if (options_.use_settings) restoreGeometry(WindowSettings::load().geometry);
  update_status();
  qApp->installEventFilter(this);
}

MainWindow::~MainWindow() {
  controller_.stop();
}

SpeedGauge* MainWindow::speedGauge() const {
  return speed_row_->gauge();
}

QWidget* MainWindow::build_centre() {
  // Field view over the plots.
  auto* splitter = new QSplitter(Qt::Vertical, this);
  auto* field_host = new QWidget(splitter);
  auto* fl = new QVBoxLayout(field_host);
  fl->setContentsMargins(0, 0, 0, 0);
  fl->setSpacing(2);
  banner_ = new QLabel(field_host);
  banner_->setObjectName("banner");
  banner_->setWordWrap(true);
  banner_->setStyleSheet("QLabel { background: #fbe3e4; color: #8a1f24; padding: 4px; }");
  banner_->hide();
  fl->addWidget(banner_);
  field_bar_ = new FieldBar(scene_.geometry, field_host);
  fl->addWidget(field_bar_);
  view_ = new FieldView(field_host, options_.painter_view);
  view_->setMinimumHeight(140);
  fl->addWidget(view_, 1);
  // Time slider, then the speed readout, under the view.
  fl->addWidget(build_time_slider(field_host));
  speed_row_ = new EdgeSpeedRow(field_host);
  fl->addWidget(speed_row_);
  plots_ = new PlotPanel(splitter);
  splitter->addWidget(field_host);
  splitter->addWidget(plots_);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);
  return splitter;
}

QWidget* MainWindow::build_time_slider(QWidget* parent) {
  auto* under = new QWidget(parent);
  auto* ul = new QHBoxLayout(under);
  ul->setContentsMargins(4, 0, 4, 0);
  slider_ = new QSlider(Qt::Horizontal, under);
  slider_->setObjectName("time_slider");
  slider_->setRange(0, 0);
  slider_->setToolTip(tr("Scrub back through the frames of this run (Left/Right, Home/End)"));
  slider_label_ = new TimeReadout(under);
  ul->addWidget(new QLabel(tr("Time"), under));
  ul->addWidget(slider_, 1);
  ul->addWidget(slider_label_);
  return under;
}

void MainWindow::build_parameters_dock() {
  panel_ = new ScenePanel;
  auto* scroll = new QScrollArea;
  scroll->setWidget(panel_);
  scroll->setWidgetResizable(true);
  // Wide enough for the panel beside its vertical scroll bar: narrower (300 px,
  // a fifth of a 1500 px window) it scrolled sideways and cut every value.
  scroll->setMinimumWidth(std::max(300, panel_->minimumSizeHint().width() +
                                            scroll->verticalScrollBar()->sizeHint().width() +
                                            2 * scroll->frameWidth()));
  auto* dock = new QDockWidget(tr("Parameters"), this);
  dock->setObjectName("parameters");
  dock->setWidget(scroll);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
}

void MainWindow::connect_parts() {
  // Worker signals arrive queued (they are emitted on the worker thread).
  coalesce_.setSingleShot(true);
  coalesce_.setInterval(RedrawBudget::kCoalesceMs);
  connect(&coalesce_, &QTimer::timeout, this, &MainWindow::take_frame);
  connect(&controller_, &RunController::frameReady, this, &MainWindow::on_frame_ready);
  connect(&controller_, &RunController::stateChanged, this, &MainWindow::on_state);
  connect(&controller_, &RunController::failed, this,
          [this](const QString& m) { show_banner(tr("Run failed: %1").arg(m)); });
  connect(panel_, &ScenePanel::sceneChanged, this, &MainWindow::setScene);
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    live_ = v >= slider_->maximum();
    show_index(v);
  });
  connect(field_bar_, &FieldBar::fieldChosen, this, &MainWindow::setField);
  connect(field_bar_, &FieldBar::optionsChanged, this, &MainWindow::apply_view_options);
  connect(field_bar_, &FieldBar::revolvedToggled, this, [this](bool on) { setRevolvedView(on); });
  connect(field_bar_, &FieldBar::differenceToggled, this, [this](bool on) { setDifference(on); });
  connect(view_, &FieldView::colourRangeChanged, field_bar_, &FieldBar::showRange);
  connect(view_, &FieldView::rendered, this, [this] { budget_.rendered(); });
}

void MainWindow::build_actions() {
  RunToolbarCallbacks c;
  c.run_or_pause = [this] { runOrPause(); };
  c.step = [this] { stepOnce(); };
  c.reset = [this] { reset(); };
  c.open_run = [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open a saved run"), dialog_dir(),
                                                   tr("IndentLab runs (*.h5);;All files (*)"));
    if (!p.isEmpty()) openRun(p);
  };
  c.save_run = [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Save the run (HDF5)"), dialog_dir(),
                                                   tr("IndentLab runs (*.h5)"));
    if (!p.isEmpty()) saveRun(p);
  };
  c.export_view = [this] {
    const QString p =
        QFileDialog::getSaveFileName(this, tr("Export the view"), dialog_dir(), tr("PNG (*.png)"));
    if (p.isEmpty()) return;
    const auto sizes = exportSizes(view_->size());
    QStringList names;
    for (const auto& s : sizes)
      names << s.first;
    bool ok = false;
    const QString chosen =
        QInputDialog::getItem(this, tr("Export the view"), tr("Size of the picture"), names, 0, false, &ok);
    if (ok) exportView(p, sizes[static_cast<size_t>(names.indexOf(chosen))].second);
  };
  c.export_plot_data = [this] {
    const QString p =
        QFileDialog::getSaveFileName(this, tr("Export the plot data"), dialog_dir(), tr("CSV (*.csv)"));
    if (!p.isEmpty()) exportPlotData(p);
  };
  c.pin_reference = [this] { pinReference(); };
  c.clear_reference = [this] { clearReference(); };
  toolbar_ = new RunToolbar(this, controller_, c);
  // Keyboard-only actions.
  auto key = [this](const QKeySequence& k, auto slot) {
    auto* a = new QAction(this);
    a->setShortcut(k);
    connect(a, &QAction::triggered, this, slot);
    addAction(a);
  };
  key(QKeySequence(Qt::Key_Left), [this] { slider_->setValue(slider_->value() - 1); });
  key(QKeySequence(Qt::Key_Right), [this] { slider_->setValue(slider_->value() + 1); });
  key(QKeySequence(Qt::Key_Home), [this] { slider_->setValue(0); });
  key(QKeySequence(Qt::Key_End), [this] { slider_->setValue(slider_->maximum()); });
  key(QKeySequence(Qt::Key_F), [this] { view_->resetCamera(); });
  key(QKeySequence::Quit, [this] { close(); });
}

// --- run control -----------------------------------------------------------

void MainWindow::start_run(bool paused) {
  replay_.reset();
  history_.restart(scene_);
  shown_ = -1;
  live_ = true;
  slider_->blockSignals(true);
  slider_->setRange(0, 0);
  slider_->blockSignals(false);
  banner_->hide();
  show_scene_geometry();
  plots_->setScene(scene_);
  teach_->setScene(scene_);
  panel_->setUnits(teach_->lessonPanel()->units());
  speed_row_->setScene(scene_);
  setWindowTitle(tr("IndentLab — %1").arg(QString::fromStdString(scene_.name)));
  controller_.setStepsPerFrame(toolbar_->stepsPerFrame()->value());
  controller_.setPaced(toolbar_->paced()->isChecked());
  controller_.setField(field_);
  advance_.clear();
  controller_.start(scene_, paused);
}

void MainWindow::runOrPause() {
  switch (controller_.state()) {
  case RunState::Running: controller_.pause(); break;
  case RunState::Paused: controller_.resume(); break;
  default:
    if (replay_) scene_ = panel_->scene();
    start_run(false);
  }
}

void MainWindow::stepOnce() {
  if (controller_.state() == RunState::Running)
    controller_.pause();
  else if (controller_.state() != RunState::Paused)
    start_run(true);
  live_ = true;
  controller_.step(1);
}

void MainWindow::reset() {
  if (replay_) scene_ = panel_->scene();
  start_run(true);
}

void MainWindow::setScene(const Scene& scene) {
  const RunState before = controller_.state();
  scene_ = scene;
  if (panel_->scene().name != scene.name || scene_to_json_text(panel_->scene()) != scene_to_json_text(scene))
    panel_->setScene(scene);
  // Restart cleanly; keep running if it ran (or had run to the end).
  const bool run = before == RunState::Running || before == RunState::Finished;
  start_run(!run);
}

bool MainWindow::setRevolvedView(bool on) {
  const bool ok = view_->setRevolved(on);
  QCheckBox* box = field_bar_->revolvedBox();
  if (box->isChecked() != view_->revolved()) {
    box->blockSignals(true);
    box->setChecked(view_->revolved());
    box->blockSignals(false);
  }
  if (!ok)
    statusBar()->showMessage(view_->painterMode()
                                 ? tr("The 3-D view needs OpenGL or OSMesa (neither works here)")
                                 : tr("The 3-D view is for axisymmetric scenes"),
                             5000);
  return ok;
}

bool MainWindow::runSteps(int steps, int timeout_ms) {
  if (controller_.state() == RunState::Running) controller_.pause();
  if (controller_.state() != RunState::Paused) return false;
  live_ = true;
  const int target = std::min(controller_.step(steps), scene_.steps());
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < timeout_ms) {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
    const Frame* f = shownFrame();
    if (f && f->step == target && !coalesce_.isActive()) return true;
    if (controller_.state() == RunState::Failed || quit_signal() != 0) return false; // failed, or quitting
  }
  return false;
}

bool MainWindow::screenshot(const QString& path, int steps) {
  if (controller_.state() != RunState::Paused) start_run(true);
  // Let the window be laid out and the first frame (step 0) be shown.
  auto settle = [](int ms) {
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < ms && quit_signal() == 0)
      QApplication::processEvents(QEventLoop::AllEvents, 20);
  };
  settle(300);
  if (steps > 0 && !runSteps(steps)) return false;
  settle(300);
  if (quit_signal() != 0) return false; // closed by a quit signal meanwhile: no picture
  const QPixmap shot = grab();
  return !shot.isNull() && shot.save(path, "PNG");
}

bool MainWindow::waitUntilStopped(int timeout_ms) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < timeout_ms) {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
    if (controller_.state() != RunState::Running && !coalesce_.isActive()) return true;
  }
  return false;
}

void MainWindow::on_state(RunState state) {
  const bool running = state == RunState::Running;
  // Out of the redraw budget's long waits: show the last frame at once.
  if (!running && coalesce_.isActive() && coalesce_.remainingTime() > RedrawBudget::kCoalesceMs)
    coalesce_.start(RedrawBudget::kCoalesceMs);
  toolbar_->showState(state);
  if (state == RunState::Failed) show_banner(tr("Run failed: %1").arg(controller_.errorMessage()));
  update_status();
}

// --- frames ------------------------------------------------------------------

void MainWindow::on_frame_ready() {
  if (coalesce_.isActive()) return;
  // The first frame of a run at once; while the solver runs, the budget's share.
  const bool running = controller_.state() == RunState::Running && shown_ >= 0;
  coalesce_.start(budget_.wait_ms(running, controller_.paced(), scene_));
}

void MainWindow::take_frame() {
  if (replay_ || !controller_.takeFrame(packet_)) return;
  history_.edge_t.insert(history_.edge_t.end(), packet_.t.begin(), packet_.t.end());
  history_.edge_X.insert(history_.edge_X.end(), packet_.X.begin(), packet_.X.end());
  plots_->appendPunch(packet_.t, packet_.p, packet_.t_P, packet_.P);
  steps_per_second_ = packet_.steps_per_second;
  cells_per_second_ = packet_.cell_updates_per_second;
  total_steps_ = packet_.total_steps;
  advance_.sample(1e-3 * static_cast<double>(wall_.elapsed()), packet_.frame.step);
  teach_->onPacket(packet_, history_.edge_t, history_.edge_X);
  plots_->setEvents(teach_->lessonPanel()->events());
  // No copy: the frame moves into the history and packet_.frame takes the
  // buffers of the entry it retires (or none while the history grows), which
  // go back to the worker to be refilled (fill_frame assigns, keeping them).
  push_history(packet_.frame);
}

void MainWindow::push_history(Frame& frame) {
  const bool dropped = history_.push(frame, !replay_);
  set_slider_to_history(dropped);
}

void MainWindow::set_slider_to_history(bool dropped) {
  const int last = static_cast<int>(history_.size()) - 1;
  slider_->blockSignals(true);
  slider_->setRange(0, last);
  if (live_)
    slider_->setValue(last);
  else if (dropped)
    slider_->setValue(std::max(0, shown_ - 1));
  slider_->blockSignals(false);
  if (live_)
    show_index(last);
  else if (dropped)
    shown_ = slider_->value();
}

const Frame* MainWindow::shownFrame() const {
  return shown_ >= 0 && shown_ < static_cast<int>(history_.size()) ? &history_[static_cast<size_t>(shown_)]
                                                                   : nullptr;
}

void MainWindow::show_index(int index) {
  if (index < 0 || index >= static_cast<int>(history_.size())) return;
  shown_ = index;
  const Frame& f = history_[static_cast<size_t>(index)];
  budget_.redraw_started();
  show_field(f);
  plots_->showFrame(f);
  teach_->onFrame(f);
  // X(t) up to the frame shown.
  const auto& edge_t = history_.edge_t;
  const auto upto =
      static_cast<size_t>(std::upper_bound(edge_t.begin(), edge_t.end(), f.t + 1e-12) - edge_t.begin());
  plots_->setEdgeHistory(edge_t, history_.edge_X, upto);
  plots_->showStickHistory(history_, static_cast<size_t>(index));
  plots_->showPunchUpTo(f.t);
  speed_row_->showSpeed(edge_t, history_.edge_X, upto);
  slider_label_->setText(tr("t = %1  (step %2)").arg(f.t, 0, 'f', 4).arg(f.step));
  budget_.redraw_drawn();
  update_status();
}

void MainWindow::update_status() {
  const Frame* f = shownFrame();
  StatusLine line{};
  line.state = replay_ ? tr("replay: %1").arg(QFileInfo(QString::fromStdString(replay_->path())).fileName())
                       : QString::fromLatin1(to_string(controller_.state()));
  line.frame = f;
  line.replay = replay_.has_value();
  line.total_steps = replay_ ? static_cast<int>(replay_->file().steps_done) : scene_.steps();
  line.t_end = replay_ ? (history_.edge_t.empty() ? 0.0 : history_.edge_t.back()) : scene_.time.t_end;
  line.steps_per_second = steps_per_second_;
  line.cells_per_second = cells_per_second_;
  line.redraw_rate = budget_.rate();
  line.advance_rate = controller_.state() == RunState::Running ? advance_.rate() : 0.0;
  line.contact = plots_->contactStatus(f ? f->t : 0.0);
  status_->show(line);
}

QString MainWindow::contactStatusText() const {
  return status_->contact();
}

void MainWindow::show_banner(const QString& text) {
  banner_->setText(text);
  banner_->setVisible(!text.isEmpty());
  if (!text.isEmpty()) statusBar()->showMessage(text, 10000);
}

QString MainWindow::bannerText() const {
  return banner_->isVisible() ? banner_->text() : QString();
}

void MainWindow::apply_view_options() {
  auto& o = view_->options();
  if (!field_bar_->applyTo(o))
    statusBar()->showMessage(tr("Colour range refused: give two numbers, min < max"), 5000);
  else if (!o.follow_range)
    statusBar()->clearMessage();
  view_->refresh();
}

// --- compare runs --------------------------------------------------------------

void MainWindow::pinReference() {
  if (history_.empty()) {
    statusBar()->showMessage(tr("Nothing to pin yet: run first"), 5000);
    return;
  }
  reference_.pin(scene_, history_);
  plots_->setReference(reference_.label(), reference_.edge_t(), reference_.edge_X());
  field_bar_->differenceBox()->setEnabled(true);
  toolbar_->setReferencePinned(true);
  statusBar()->showMessage(tr("Pinned: %1").arg(reference_.label()), 5000);
  if (shown_ >= 0) show_index(shown_);
}

bool MainWindow::pinReferenceRun(const Scene& reference, const Scene& scene, int steps) {
  controller_.stop();
  scene_ = reference;
  panel_->setScene(scene_);
  start_run(true);
  if (!runSteps(steps < 0 ? reference.steps() : std::min(steps, reference.steps()), 600000)) return false;
  pinReference();
  controller_.stop();
  scene_ = scene;
  panel_->setScene(scene_);
  start_run(true);
  return true;
}

void MainWindow::clearReference() {
  reference_.clear();
  reference_shown_ = nullptr;
  plots_->clearReference();
  field_bar_->differenceBox()->setChecked(false);
  field_bar_->differenceBox()->setEnabled(false);
  toolbar_->setReferencePinned(false);
  if (shown_ >= 0) show_index(shown_);
}

void MainWindow::setDifference(bool on) {
  difference_ = on;
  if (field_bar_->differenceBox()->isChecked() != on) field_bar_->differenceBox()->setChecked(on);
  if (shown_ >= 0) show_index(shown_);
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (docks_sized_) return;
  docks_sized_ = true;
  if (state_restored_) return;
  QList<QDockWidget*> docks;
  QList<int> widths;
  const int w = width();
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    if (d->isFloating() || !d->isVisible()) continue;
    const Qt::DockWidgetArea area = dockWidgetArea(d);
    if (area == Qt::LeftDockWidgetArea) {
      docks << d;
      widths << std::clamp(w / 5, 280, 340);
    } else if (area == Qt::RightDockWidgetArea) {
      docks << d;
      widths << std::clamp(w / 4, 280, 440);
    }
  }
  resizeDocks(docks, widths, Qt::Horizontal);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::KeyPress) {
    const int key = static_cast<QKeyEvent*>(event)->key();
    auto* edit = qobject_cast<QLineEdit*>(watched);
    if (edit && edit->window() == this &&
        (key == Qt::Key_Return || key == Qt::Key_Enter || key == Qt::Key_Escape))
      // After the field has taken the key (its value committed).
      QMetaObject::invokeMethod(
          view_, [v = view_] { v->setFocus(Qt::OtherFocusReason); }, Qt::QueuedConnection);
  }
  return QMainWindow::eventFilter(watched, event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  coalesce_.stop();
  controller_.stop(); // cancel flag: the worker ends within one step
  if (options_.use_settings) save_settings();
  event->accept();
}

} // namespace indentlab::gui
