#include "indentlab/gui/lesson_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <optional>
#include <string>

#include "indentlab/analytic.hpp"
#include "indentlab/geometry_words.hpp"

namespace indentlab::gui {

LessonPanel::LessonPanel(QWidget* parent) : QWidget(parent) {
  qRegisterMetaType<indentlab::Event>();
  auto* l = new QVBoxLayout(this);
  text_ = new QLabel(this);
  text_->setObjectName("lesson_text");
  text_->setWordWrap(true);
  text_->setTextFormat(Qt::PlainText);
  text_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  l->addWidget(text_);
  claims_ = new QLabel(this);
  claims_->setObjectName("lesson_claims");
  claims_->setWordWrap(true);
  claims_->setTextFormat(Qt::PlainText);
  claims_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  claims_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  l->addWidget(claims_);

  auto* ev = new QGroupBox(tr("Events (time axis)"), this);
  auto* el = new QVBoxLayout(ev);
  list_ = new QListWidget(ev);
  list_->setObjectName("lesson_events");
  list_->setMaximumHeight(120);
  el->addWidget(list_);
  pause_ = new QCheckBox(tr("Pause the run at each event"), ev);
  pause_->setObjectName("pause_at_events");
  el->addWidget(pause_);
  speed_note_ = new QLabel(ev);
  speed_note_->setObjectName("lesson_speed_note");
  speed_note_->setWordWrap(true);
  el->addWidget(speed_note_);
  set_speed_note(Geometry::Plane);
  l->addWidget(ev);

  auto* un = new QGroupBox(tr("Physical units"), this);
  auto* fl = new QFormLayout(un);
  material_ = new QComboBox(un);
  material_->setObjectName("units_material");
  material_->addItem(tr("dimensionless only"), QString());
  for (const auto& m : materials())
    material_->addItem(QString::fromStdString(m.label), QString::fromStdString(m.name));
  fl->addRow(tr("Material"), material_);
  d_mm_ = new QDoubleSpinBox(un);
  d_mm_->setObjectName("units_d");
  d_mm_->setDecimals(3);
  d_mm_->setRange(0.001, 1e6);
  d_mm_->setValue(10.0);
  d_mm_->setSuffix(tr(" mm"));
  fl->addRow(tr("Length scale d"), d_mm_);
  units_text_ = new QLabel(un);
  units_text_->setObjectName("units_text");
  units_text_->setWordWrap(true);
  fl->addRow(units_text_);
  apply_kappa_ = new QPushButton(tr("Simulate this material (set κ)"), un);
  fl->addRow(apply_kappa_);
  l->addWidget(un);
  l->addStretch(1);

  connect(material_, &QComboBox::currentIndexChanged, this, [this] {
    update_units_text();
    emit unitsChanged();
  });
  connect(d_mm_, &QDoubleSpinBox::valueChanged, this, [this] {
    update_units_text();
    emit unitsChanged();
  });
  connect(apply_kappa_, &QPushButton::clicked, this, [this] {
    const QString name = material_->currentData().toString();
    if (!name.isEmpty()) emit applyMaterialKappa(material(name.toStdString()).kappa());
  });
  update_units_text();
}

void LessonPanel::set_speed_note(Geometry geometry) {
  const GeometryWords& w = geometry_words(geometry);
  speed_note_->setText(tr("%1: least-squares slope of %2(t) over ±%3 d/c1.")
                           .arg(QString::fromUtf8(w.edge_speed_name), QString::fromUtf8(w.edge))
                           .arg(kEdgeSpeedWindow));
}

namespace {

std::string join_keys(const std::vector<std::string>& keys) {
  std::string out;
  for (const auto& k : keys)
    out += (out.empty() ? "" : ", ") + k;
  return out;
}

/// The preset a scene was made from: its name, less the scene panel's " (edited)".
std::optional<Scene> preset_of(const Scene& scene) {
  std::string name = scene.name;
  const std::string edited = " (edited)";
  if (name.size() > edited.size() && name.compare(name.size() - edited.size(), edited.size(), edited) == 0)
    name.resize(name.size() - edited.size());
  const auto names = preset_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) return std::nullopt;
  return scene_from_preset(name);
}

} // namespace

void LessonPanel::setScene(const Scene& scene) {
  scene_ = scene;
  set_speed_note(scene.geometry);
  const auto preset = preset_of(scene);
  preset_ = preset ? preset->name : std::string();
  changed_ = preset ? changed_keys(scene, *preset) : std::vector<std::string>{};
  if (scene.lesson.empty())
    text_->setText(tr("No lesson for this scene. The presets (fig2 ... fig7) carry one."));
  else if (!changed_.empty())
    text_->setText(
        tr("Custom scene: changed from the preset %1 in %2. The preset's lesson was written for %1 "
           "and does not describe this scene; which of its claims still hold is listed below.")
            .arg(QString::fromStdString(preset_), QString::fromStdString(join_keys(changed_))));
  else
    text_->setText(QString::fromStdString(scene.lesson));
  verdicts_ = check_claims(scene);
  show_claims();
  events_.clear();
  live_.reset(scene);
  list_->clear();
  if (!scene.units.material.empty() || material_->currentIndex() == 0)
    setUnits(scene.units.material, scene.units.d);
  update_units_text();
}

void LessonPanel::setEdgeHistory(const std::vector<double>& t, const std::vector<double>& X,
                                 const ContactHistory* punch) {
  std::vector<Event> now = live_.update(t, X, punch);
  // Boundary events are analytic: show them once their time has come.
  const double t_last = t.empty() ? 0.0 : t.back();
  std::vector<Event> reached;
  for (const Event& e : now)
    if (e.t <= t_last) reached.push_back(e);
  // New events: kinds not reported before (each kind is reported once; a
  // maximum force is reported at separation with its earlier time, so a new
  // event need not come last).
  std::vector<Event> fresh;
  for (const Event& e : reached)
    if (std::none_of(events_.begin(), events_.end(), [&](const Event& o) { return o.kind == e.kind; }))
      fresh.push_back(e);
  const bool changed = reached.size() != events_.size();
  events_ = reached;
  if (!changed) return;
  list_->clear();
  const auto units = this->units();
  for (const Event& e : events_) {
    QString s =
        QStringLiteral("t = %1   %2").arg(QString::number(e.t, 'f', 4), QString::fromStdString(e.label));
    if (units)
      s += QStringLiteral("   (%1)").arg(
          QString::fromStdString(format_si(units->to_si(Quantity::Time, e.t), Quantity::Time)));
    list_->addItem(s);
  }
  for (const Event& e : fresh)
    emit eventReached(e);
}

void LessonPanel::setRunResults(const RunSummary& summary, const std::vector<double>& t,
                                const std::vector<double>& X) {
  const LessonRun run{summary, t, X};
  verdicts_ = check_claims(scene_, &run);
  show_claims();
}

void LessonPanel::show_claims() {
  claims_->setVisible(!verdicts_.empty());
  if (verdicts_.empty()) {
    claims_->clear();
    return;
  }
  QString text = changed_.empty()
                     ? tr("The lesson's claims:")
                     : tr("The preset %1's claims, for this scene:").arg(QString::fromStdString(preset_));
  for (const ClaimVerdict& v : verdicts_) {
    const QString mark = v.state == ClaimState::Holds   ? tr("✓ holds")
                         : v.state == ClaimState::Fails ? tr("✗ does not hold")
                                                        : tr("… open");
    text += QStringLiteral("\n%1: %2 (%3)")
                .arg(mark, QString::fromStdString(v.claim), QString::fromStdString(v.found));
  }
  claims_->setText(text);
}

bool LessonPanel::pauseAtEvents() const {
  return pause_->isChecked();
}
void LessonPanel::setPauseAtEvents(bool on) {
  pause_->setChecked(on);
}

std::optional<UnitScale> LessonPanel::units() const {
  const QString name = material_->currentData().toString();
  if (name.isEmpty()) return std::nullopt;
  return UnitScale(material(name.toStdString()), d_mm_->value() * 1e-3);
}

void LessonPanel::setUnits(const std::string& name, double d) {
  const int idx = material_->findData(QString::fromStdString(name));
  material_->setCurrentIndex(idx < 0 ? 0 : idx);
  d_mm_->setValue(d * 1e3);
  update_units_text();
}

void LessonPanel::update_units_text() {
  const auto u = units();
  apply_kappa_->setEnabled(u.has_value());
  if (!u) {
    units_text_->setText(tr("Lengths in d, time in d/c1, speeds over c1, stresses in λ + 2μ."));
    return;
  }
  const MaterialData& m = material(material_->currentData().toString().toStdString());
  auto si = [&](Quantity q) { return QString::fromStdString(format_si(u->factor(q), q)); };
  units_text_->setText(tr("c1 = %1 m/s, c2 = %2 m/s, ρ = %3 kg/m³ (κ = %4; the scene's κ = %5)\n"
                          "1 d = %6 · 1 d/c1 = %7 · λ + 2μ = %8\nSource: %9")
                           .arg(m.c1)
                           .arg(m.c2)
                           .arg(m.rho)
                           .arg(QString::number(m.kappa(), 'g', 4))
                           .arg(QString::number(scene_.material.kappa, 'g', 4))
                           .arg(si(Quantity::Length), si(Quantity::Time), si(Quantity::Stress),
                                QString::fromStdString(m.source)));
}

} // namespace indentlab::gui
