#include "indentlab/gui/regime_tab.hpp"

#include "elided_label.hpp"

#include "indentlab/gui/readouts.hpp"
#include "indentlab/gui/scene_panel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <thread>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QMetaObject>
#include <QMouseEvent>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>

#include "flow_layout.hpp"
#include "indentlab/accuracy.hpp"
#include "indentlab/error.hpp"
#include "indentlab/files.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/ui/regime_map.hpp"
#include "regime_tab_rows.hpp"

namespace indentlab::gui {

namespace {

using regime::fmt;
using regime::one_per_case;

constexpr int kCoalesceMs = 50;

/// Keys offered in the axis boxes (any dotted key of the scene may be typed).
const char* const kKeys[] = {"motion.V",  "punch.tan_theta", "material.kappa", "motion.a", "punch.b",
                             "motion.V0", "motion.mass",     "time.t_end",     "grid.dx"};

/// The value of a dotted key in a scene (nullopt when absent or not a number).
std::optional<double> scene_number(const Scene& s, const std::string& key) {
  nlohmann::json j = scene_to_json(s);
  const nlohmann::json* at = &j;
  std::size_t start = 0;
  while (start <= key.size()) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!at->is_object() || !at->contains(part)) return std::nullopt;
    at = &(*at)[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (!at->is_number()) return std::nullopt;
  return at->get<double>();
}

} // namespace

// --- RegimeTab -----------------------------------------------------------------

RegimeTab::RegimeTab(MainWindow* window) : QWidget(nullptr), window_(window) {
  setObjectName("regime_tab");
  build();
  dock_ = new QDockWidget(tr("Regime"), window);
  dock_->setObjectName("regime");
  // In a scroll area, as the Lesson panel: the dock may be narrower than
  // the sweep form (a 1280 px screen), which then scrolls.
  auto* scroll = new QScrollArea;
  scroll->setWidget(this);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(280);
  dock_->setWidget(scroll);
  dock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                     QDockWidget::DockWidgetClosable);
  window->addDockWidget(Qt::RightDockWidgetArea, dock_);
  if (auto* lesson = window->findChild<QDockWidget*>("lesson")) {
    window->tabifyDockWidget(lesson, dock_);
    lesson->raise();
  }
  coalesce_.setSingleShot(true);
  coalesce_.setInterval(kCoalesceMs);
  connect(&coalesce_, &QTimer::timeout, this, &RegimeTab::take_rows);
  connect(&controller_, &SweepController::rowsReady, this, [this] {
    if (!coalesce_.isActive()) coalesce_.start();
  });
  connect(&controller_, &SweepController::stateChanged, this, &RegimeTab::on_state);
  connect(window_->scenePanel(), &ScenePanel::sceneChanged, this, [this] { update_base(); });
  suggest_range(0);
  suggest_range(1);
  update_buttons();
  update_base();
  redraw();
}

QString RegimeTab::opened_case_in_view() const {
  if (opened_ < 0 || opened_scene_ != scene_to_json_text(window_->scenePanel()->scene())) return {};
  return tr("case %1 of the last sweep (%2)").arg(opened_).arg(opened_what_);
}

void RegimeTab::update_base() {
  const QString opened = opened_case_in_view();
  const Scene& s = window_->scenePanel()->scene();
  if (!opened.isEmpty())
    base_->setText(tr("Base of the next sweep: none. The main view shows %1, not a base; pick a preset or "
                      "change a value in the Parameters panel to sweep around a scene.")
                       .arg(opened));
  else
    base_->setText(tr("Base of the next sweep: the scene in the main view, %1.")
                       .arg(QString::fromStdString(s.name.empty() ? std::string("scene") : s.name)));
}

RegimeTab::~RegimeTab() {
  disconnect(&controller_, nullptr, this, nullptr);
  controller_.stop(); // the cases stop at their next step
}

void RegimeTab::build() {
  auto* top = new QVBoxLayout(this);
  top->setContentsMargins(4, 4, 4, 4);
  base_ = new QLabel;
  base_->setObjectName("regime_base");
  base_->setWordWrap(true);
  top->addWidget(base_);
  build_axes(top);
  build_options(top);
  build_buttons(top);
  status_ = new ElidedLabel;
  status_->setObjectName("regime_status");
  top->addWidget(status_);
  plot_ = new Plot(tr("contact-edge speed and regime"), tr("axis"), tr("alpha / c1"));
  plot_->setObjectName("regime_plot");
  plot_->setMinimumSize(240, 200);
  plot_->setToolTip(tr("Click a point to open that case in the main view"));
  plot_->installEventFilter(this);
  top->addWidget(plot_, 1);
  notes_ = new QLabel;
  notes_->setObjectName("regime_notes");
  notes_->setWordWrap(true);
  notes_->setStyleSheet("QLabel { color: #555; }");
  notes_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum);
  top->addWidget(notes_);
}

void RegimeTab::build_axes(QVBoxLayout* top) {
  // Each axis on two rows (its key, then from, to, steps and scale): on one
  // row the form was 384 px wide and scrolled sideways in a 280 px dock.
  auto* grid = new QGridLayout;
  grid->addWidget(new QLabel(tr("from")), 0, 1);
  grid->addWidget(new QLabel(tr("to")), 0, 2);
  grid->addWidget(new QLabel(tr("steps")), 0, 3);
  grid->addWidget(new QLabel(tr("scale")), 0, 4);
  for (int a = 0; a < 2; ++a) {
    AxisControls& c = axis_[a];
    if (a == 0) {
      grid->addWidget(new QLabel(tr("Axis 1")), 1, 0);
    } else {
      second_ = new QCheckBox(tr("Axis 2"));
      second_->setObjectName("regime_second_axis");
      second_->setToolTip(tr("Sweep a second key: the map of the two axes, coloured by regime"));
      grid->addWidget(second_, 3, 0);
    }
    c.key = new QComboBox;
    c.key->setEditable(true);
    c.key->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    c.key->setMinimumContentsLength(8);
    for (const char* k : kKeys)
      c.key->addItem(QString::fromLatin1(k));
    c.key->setCurrentText(a == 0 ? QStringLiteral("motion.V") : QStringLiteral("material.kappa"));
    c.key->setObjectName(QStringLiteral("regime_key_%1").arg(a + 1));
    c.key->setToolTip(tr("A dotted scene key (as indentlab-batch --set)"));
    c.from = new QLineEdit;
    c.to = new QLineEdit;
    c.from->setObjectName(QStringLiteral("regime_from_%1").arg(a + 1));
    c.to->setObjectName(QStringLiteral("regime_to_%1").arg(a + 1));
    for (auto* e : {c.from, c.to})
      e->setMaximumWidth(90);
    c.steps = new QSpinBox;
    c.steps->setRange(1, 400);
    c.steps->setValue(a == 0 ? 8 : 3);
    c.steps->setObjectName(QStringLiteral("regime_steps_%1").arg(a + 1));
    c.scale = new QComboBox;
    c.scale->addItems({QStringLiteral("linear"), QStringLiteral("log")});
    c.scale->setObjectName(QStringLiteral("regime_scale_%1").arg(a + 1));
    const int row = 1 + 2 * a;
    grid->addWidget(c.key, row, 1, 1, 4);
    grid->addWidget(c.from, row + 1, 1);
    grid->addWidget(c.to, row + 1, 2);
    grid->addWidget(c.steps, row + 1, 3);
    grid->addWidget(c.scale, row + 1, 4);
    connect(c.key, &QComboBox::activated, this, [this, a](int) { suggest_range(a); });
    connect(c.key->lineEdit(), &QLineEdit::editingFinished, this, [this, a] { suggest_range(a); });
  }
  grid->setColumnStretch(1, 1);
  grid->setColumnStretch(2, 1);
  top->addLayout(grid);
}

// The options and the buttons flow in rows (FlowLayout): the panel fits a
// dock of 280 px (a 1280 px screen) without scrolling sideways.
void RegimeTab::build_options(QVBoxLayout* top) {
  auto* row = new QWidget;
  auto* opts = new FlowLayout(row);
  opts->setContentsMargins(0, 0, 0, 0);
  use_accuracy_ = new QCheckBox(tr("accuracy"));
  use_accuracy_->setObjectName("regime_use_accuracy");
  use_accuracy_->setChecked(true);
  use_accuracy_->setToolTip(tr("Each case gets the grid and domain that reach this relative error on alpha "
                               "(the rule of docs/sweeps.md); off: the scene's own grid"));
  accuracy_ = new QDoubleSpinBox;
  accuracy_->setObjectName("regime_accuracy");
  accuracy_->setDecimals(4);
  accuracy_->setRange(kAccuracyMin, kAccuracyMax);
  accuracy_->setSingleStep(0.001);
  accuracy_->setValue(0.01);
  jobs_ = new QSpinBox;
  jobs_->setObjectName("regime_jobs");
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs_->setRange(1, 256);
  jobs_->setValue(std::max(1, hw - 1)); // leave a core to the main view's run
  jobs_->setToolTip(tr("Cases run at once (threads)"));
  opts->addWidget(use_accuracy_);
  opts->addWidget(accuracy_);
  opts->addWidget(new QLabel(tr("jobs")));
  opts->addWidget(jobs_);
  connect(use_accuracy_, &QCheckBox::toggled, accuracy_, &QWidget::setEnabled);
  top->addWidget(row);
}

void RegimeTab::build_buttons(QVBoxLayout* top) {
  auto* row = new QWidget;
  auto* buttons = new FlowLayout(row);
  buttons->setContentsMargins(0, 0, 0, 0);
  run_button_ = new QPushButton(tr("Run sweep"));
  run_button_->setObjectName("regime_run");
  cancel_button_ = new QPushButton(tr("Cancel"));
  cancel_button_->setObjectName("regime_cancel");
  continue_button_ = new QPushButton(tr("Continue"));
  continue_button_->setObjectName("regime_continue");
  continue_button_->setToolTip(tr("Run the cases that have no ok row yet (as indentlab-sweep --resume)"));
  save_button_ = new QPushButton(tr("Save…"));
  save_button_->setObjectName("regime_save");
  load_button_ = new QPushButton(tr("Load…"));
  load_button_->setObjectName("regime_load");
  for (auto* b : {run_button_, cancel_button_, continue_button_, save_button_, load_button_})
    buttons->addWidget(b);
  top->addWidget(row);
  connect(run_button_, &QPushButton::clicked, this, [this] { run(); });
  connect(cancel_button_, &QPushButton::clicked, this, &RegimeTab::cancel);
  connect(continue_button_, &QPushButton::clicked, this, [this] { continueSweep(); });
  connect(save_button_, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Save the sweep into a directory"));
    if (d.isEmpty()) return;
    if (QFileInfo::exists(QDir(d).filePath("results.csv")) &&
        QMessageBox::question(this, tr("Replace?"),
                              tr("%1 holds a sweep already; replace its sweep.json and results?").arg(d)) !=
            QMessageBox::Yes)
      return;
    save(d);
  });
  connect(load_button_, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Load a sweep (its sweep.json or SPEC file)"),
                                                   QString(), tr("Sweep SPEC (*.json);;All files (*)"));
    if (!p.isEmpty()) load(p);
  });
}

void RegimeTab::suggest_range(int a) {
  const Scene s = window_->controller().scene();
  const std::string key = axis_[a].key->currentText().trimmed().toStdString();
  double lo = 0, hi = 1;
  const auto v = scene_number(s, key);
  if (key == "motion.V" && s.punch.shape == PunchShape::Wedge) {
    lo = 0.2 * s.punch.tan_theta; // sub-Rayleigh ... supersonic (V = c1 tan(theta) at 1)
    hi = 1.5 * s.punch.tan_theta;
  } else if (key == "material.kappa") {
    lo = 0.2;
    hi = 0.45;
  } else if (v && *v != 0) {
    lo = 0.5 * *v;
    hi = 1.5 * *v;
  } else if (!v) {
    return; // not a number of the scene: leave the range as typed
  }
  axis_[a].from->setText(fmt(std::min(lo, hi)));
  axis_[a].to->setText(fmt(std::max(lo, hi)));
}

SweepSpec RegimeTab::specFromControls() const {
  Scene s = window_->controller().scene();
  s.receivers.clear(); // the table needs none of these
  s.output.snapshot_interval = 0;
  s.lesson.clear();
  s.claims.clear();
  nlohmann::ordered_json doc;
  doc["name"] = (s.name.empty() ? std::string("scene") : s.name) + " regime";
  doc["base"] = nlohmann::ordered_json::parse(scene_to_json(s).dump());
  doc["axes"] = nlohmann::ordered_json::object();
  const int n = second_->isChecked() ? 2 : 1;
  for (int a = 0; a < n; ++a) {
    const AxisControls& c = axis_[a];
    const std::string key = c.key->currentText().trimmed().toStdString();
    if (key.empty()) throw InputError("axes", "axis " + std::to_string(a + 1) + ": give a dotted scene key");
    if (doc["axes"].contains(key)) throw InputError("axes." + key, "swept twice; give two different keys");
    nlohmann::ordered_json ax;
    for (auto [field, edit] : {std::pair{"from", c.from}, std::pair{"to", c.to}}) {
      bool ok = false;
      const double v = QLocale::c().toDouble(edit->text().trimmed(), &ok);
      if (!ok || !std::isfinite(v))
        throw InputError("axes." + key + "." + field,
                         "'" + edit->text().toStdString() + "': expected a number");
      ax[field] = v;
    }
    ax["steps"] = c.steps->value();
    ax["scale"] = c.scale->currentText().toStdString();
    doc["axes"][key] = ax;
  }
  if (use_accuracy_->isChecked()) doc["accuracy"] = accuracy_->value();
  return sweep_spec_from_json_text(doc.dump(), "Regime tab");
}

bool RegimeTab::run() {
  update_base();
  if (const QString opened = opened_case_in_view(); !opened.isEmpty()) {
    set_status(tr("Not started: the main view shows %1, which would become the base of the new sweep; "
                  "pick a preset or change a value in the Parameters panel first (the last sweep's base: %2)")
                   .arg(opened, QString::fromStdString(spec_ ? spec_->base.name : std::string())));
    return false;
  }
  try {
    return start(specFromControls(), false);
  } catch (const std::exception& e) {
    set_status(tr("Not started: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

bool RegimeTab::runSpec(const SweepSpec& spec) {
  return start(spec, false);
}

bool RegimeTab::continueSweep() {
  if (!spec_ || controller_.active()) return false;
  return start(*spec_, true);
}

bool RegimeTab::start(const SweepSpec& spec, bool resume) {
  if (spec.axes.empty() || spec.axes.size() > 2) {
    set_status(tr("Not started: the Regime tab runs sweeps of one or two axes"));
    return false;
  }
  controller_.stop();
  coalesce_.stop();
  std::vector<SweepRow> keep;
  if (resume)
    for (const auto& r : rows_)
      if (r.status == "ok") keep.push_back(r);
  try {
    auto dir = std::make_unique<QTemporaryDir>(QDir(QDir::tempPath()).filePath("indentlab-regime-XXXXXX"));
    if (!dir->isValid())
      throw IoError("cannot create a working directory: " + dir->errorString().toStdString());
    if (resume) {
      // The directory indentlab-sweep --resume expects: this SPEC and the kept rows.
      write_file_atomically(QDir(dir->path()).filePath("sweep.json").toStdString(), sweep_spec_text(spec));
      write_sweep_csv(QDir(dir->path()).filePath("results.csv").toStdString(), sweep_columns(spec), keep);
    }
    work_ = std::move(dir);
  } catch (const std::exception& e) {
    set_status(tr("Not started: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  spec_ = spec;
  rows_ = keep;
  opened_ = -1;
  progress_.clear();
  plot_->resetAutoRanges();
  controller_.start(spec, work_->path().toStdString(), jobs_->value(), resume);
  set_status(tr("Running %1 on %2…")
                 .arg(count_noun(spec.case_count(), tr("case"), tr("cases")),
                      count_noun(jobs_->value(), tr("thread"), tr("threads"))));
  redraw();
  return true;
}

void RegimeTab::cancel() {
  controller_.cancel();
}

void RegimeTab::take_rows() {
  std::vector<SweepRow> fresh;
  QString progress;
  const bool any = controller_.takeRows(fresh, &progress);
  if (!progress.isEmpty()) progress_ = progress;
  if (!any) return;
  rows_.insert(rows_.end(), fresh.begin(), fresh.end());
  rows_ = one_per_case(rows_);
  if (controller_.active() && !progress_.isEmpty()) set_status(progress_);
  redraw();
}

void RegimeTab::on_state(SweepState state) {
  if (state != SweepState::Running && state != SweepState::Cancelling) {
    coalesce_.stop();
    take_rows();
  }
  const long total = spec_ ? spec_->case_count() : 0;
  long bad = 0;
  for (const auto& r : rows_)
    if (r.status != "ok") ++bad;
  switch (state) {
  case SweepState::Cancelling:
    set_status(tr("Cancelling: the cases in progress stop at their next step…"));
    break;
  case SweepState::Cancelled:
    set_status(tr("Cancelled: %1 of %2 cases finished and kept (Continue runs the rest)")
                   .arg(rows_.size())
                   .arg(total));
    break;
  case SweepState::Finished:
    set_status(tr("Done: %1 cases, %2 failed or refused%3")
                   .arg(rows_.size())
                   .arg(bad)
                   .arg(progress_.isEmpty() ? QString() : QStringLiteral(" (") + progress_ + ")"));
    break;
  case SweepState::Failed: set_status(tr("Sweep failed: %1").arg(controller_.errorMessage())); break;
  default: break;
  }
  update_buttons();
}

void RegimeTab::update_buttons() {
  const bool busy = controller_.active();
  run_button_->setEnabled(!busy);
  cancel_button_->setEnabled(controller_.state() == SweepState::Running);
  long ok = 0;
  for (const auto& r : rows_)
    if (r.status == "ok") ++ok;
  continue_button_->setEnabled(!busy && spec_ && ok < spec_->case_count());
  save_button_->setEnabled(spec_.has_value());
  load_button_->setEnabled(!busy);
}

void RegimeTab::set_status(const QString& text) {
  status_->setFullText(text);
}

QString RegimeTab::statusText() const {
  return status_->fullText();
}

QString RegimeTab::workingDirectory() const {
  return work_ ? work_->path() : QString();
}

void RegimeTab::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (suggested_ || spec_) return;
  suggested_ = true;
  suggest_range(0);
  suggest_range(1);
}

bool RegimeTab::waitUntilDone(int timeout_ms) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < timeout_ms) {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
    if (!controller_.active()) {
      QApplication::processEvents(QEventLoop::AllEvents, 10);
      return true;
    }
  }
  return false;
}

} // namespace indentlab::gui
