#include "indentlab/gui/scene_panel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QStackedWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include "indentlab/analytic.hpp"
#include "indentlab/error.hpp"
#include "indentlab/geometry_words.hpp"
#include "indentlab/unit_input.hpp"

namespace indentlab::gui {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

QString num(double v, int digits = 6) {
  return QString::number(v, 'g', digits);
}

} // namespace

// --- ScenePanel ----------------------------------------------------------

ScenePanel::ScenePanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);
  top->setContentsMargins(4, 4, 4, 4);
  build_scene_section(top);
  build_punch_section(top);
  build_motion_section(top);
  build_material_section(top);
  build_grid_section(top);
  error_label_ = new QLabel;
  error_label_->setObjectName("scene_error");
  error_label_->setWordWrap(true);
  error_label_->setStyleSheet("QLabel { color: #c8282e; }");
  top->addWidget(error_label_);
  top->addStretch(1);
  connect_choices();
  setScene(scene_from_preset(preset_names().front()));
}

QFormLayout* ScenePanel::add_group(QVBoxLayout* top, const QString& title) {
  auto* g = new QGroupBox(title, this);
  auto* form = new QFormLayout(g);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  top->addWidget(g);
  return form;
}

NumberField* ScenePanel::make_field(const char* key, NumberField::Getter get, NumberField::Setter set) {
  auto* f = new NumberField(QString::fromLatin1(key), std::move(get), std::move(set), this);
  fields_.push_back(f);
  connect(f, &QLineEdit::editingFinished, this, [this, f] { on_field_edited(f); });
  return f;
}

namespace {
/// A page of a stacked widget: a form without margins.
QFormLayout* add_form_page(QStackedWidget* stack) {
  auto* w = new QWidget;
  auto* f = new QFormLayout(w);
  f->setContentsMargins(0, 0, 0, 0);
  stack->addWidget(w);
  return f;
}
} // namespace

void ScenePanel::build_scene_section(QVBoxLayout* top) {
  QFormLayout* pf = add_group(top, tr("Scene"));
  preset_ = new QComboBox(this);
  preset_->setObjectName("preset");
  for (const auto& n : preset_names())
    preset_->addItem(QString::fromStdString(n));
  preset_->addItem(tr("custom"));
  pf->addRow(tr("Preset"), preset_);
  connect(preset_, &QComboBox::activated, this, &ScenePanel::on_preset);
  geometry_ = new QComboBox(this);
  geometry_->setObjectName("geometry");
  for (const Geometry g : {Geometry::Plane, Geometry::Axisymmetric})
    geometry_->addItem(QString::fromUtf8(geometry_words(g).name), static_cast<int>(g));
  geometry_->setToolTip(tr("Plane strain: a wedge or cylinder, infinitely long. Axisymmetric: a cone, "
                           "sphere or paraboloid on its axis (docs/axisymmetric.md)."));
  pf->addRow(tr("Geometry"), geometry_);
}

void ScenePanel::build_punch_section(QVBoxLayout* top) {
  QFormLayout* punch = add_group(top, tr("Punch"));
  shape_ = new QComboBox(this);
  shape_->setObjectName("punch.shape");
  punch->addRow(tr("Shape"), shape_);
  shape_stack_ = new QStackedWidget(this);
  // Pages in the order of load_all's shape_page: angle, parabola, power law, table, radius.
  QFormLayout* f = add_form_page(shape_stack_);
  add_field(f, tr("θ (degrees)"),
            make_field(
                "punch.theta_deg", [](const Scene& s) { return std::atan(s.punch.tan_theta) / kDeg; },
                [](Scene& s, double deg) { s.punch.tan_theta = std::tan(deg * kDeg); }));
  field("punch.theta_deg")->setDerived("punch.tan_theta", tr("θ"), QStringLiteral("°"), [](double tan_theta) {
    return std::atan(tan_theta) / kDeg;
  });
  tan_label_ = new QLabel;
  f->addRow(tr("tan θ"), tan_label_);
  f = add_form_page(shape_stack_);
  add_field(
      f, tr("b d"),
      make_field(
          "punch.b", [](const Scene& s) { return s.punch.b; }, [](Scene& s, double v) { s.punch.b = v; }),
      tr("f = p − b x²"));
  f = add_form_page(shape_stack_);
  add_field(
      f, tr("k"),
      make_field(
          "punch.k", [](const Scene& s) { return s.punch.k; }, [](Scene& s, double v) { s.punch.k = v; }));
  add_field(
      f, tr("n"),
      make_field(
          "punch.n", [](const Scene& s) { return s.punch.n; }, [](Scene& s, double v) { s.punch.n = v; }));
  shape_stack_->addWidget(new QLabel(tr("table from the scene file")));
  f = add_form_page(shape_stack_);
  add_field(f, tr("R (d)"),
            make_field(
                "punch.radius", [](const Scene& s) { return s.punch.radius; },
                [](Scene& s, double v) { s.punch.radius = v; }),
            tr("h = R − √(R² − r²)"));
  punch->addRow(shape_stack_);
}

void ScenePanel::build_motion_section(QVBoxLayout* top) {
  QFormLayout* motion = add_group(top, tr("Motion and contact"));
  motion_ = new QComboBox(this);
  motion_->setObjectName("motion.kind");
  motion_->addItem(tr("constant speed, p = V t"), static_cast<int>(MotionKind::Velocity));
  motion_->addItem(tr("constant acceleration, p = a t²/2"), static_cast<int>(MotionKind::Acceleration));
  motion_->addItem(tr("table (t, p), may go down"), static_cast<int>(MotionKind::Table));
  motion_->addItem(tr("impact: mass M at speed V0"), static_cast<int>(MotionKind::Impact));
  motion->addRow(tr("Motion"), motion_);
  // Pages in MotionKind's order: speed, acceleration, table, impact.
  motion_stack_ = new QStackedWidget(this);
  add_field(
      add_form_page(motion_stack_), tr("V / c1"),
      make_field(
          "motion.V", [](const Scene& s) { return s.motion.V; }, [](Scene& s, double v) { s.motion.V = v; }));
  add_field(
      add_form_page(motion_stack_), tr("a d / c1²"),
      make_field(
          "motion.a", [](const Scene& s) { return s.motion.a; }, [](Scene& s, double v) { s.motion.a = v; }));
  motion_stack_->addWidget(build_table_editor());
  build_impact_page(add_form_page(motion_stack_));
  motion->addRow(motion_stack_);
  // With any motion: the punch slides at U (docs/sliding.md), blank: pressed in place.
  add_field(motion, tr("slide U / c1"),
            make_field(
                "motion.U", [](const Scene& s) { return s.motion.U.value_or(std::nan("")); },
                [](Scene& s, double v) { s.motion.U = v; }));
  field("motion.U")->setBlankClears([](Scene& s) { s.motion.U.reset(); }, tr("none (0 to 3, plane strain)"));
  contact_ = new QComboBox(this);
  contact_->setObjectName("contact");
  contact_->addItem(tr("smooth (σyx = 0)"), static_cast<int>(ContactKind::Smooth));
  contact_->addItem(tr("adhesive (no slip)"), static_cast<int>(ContactKind::Adhesive));
  contact_->addItem(tr("Coulomb friction (stick or slip)"), static_cast<int>(ContactKind::Friction));
  motion->addRow(tr("Contact"), contact_);
  // Friction contact only (docs/friction.md): blank restores the default.
  add_field(motion, tr("friction μ"),
            make_field(
                "friction.mu", [](const Scene& s) { return s.friction.mu; },
                [](Scene& s, double v) { s.friction.mu = v; }));
  field("friction.mu")
      ->setBlankClears([](Scene& s) { s.friction.mu = FrictionSpec{}.mu; },
                       tr("%1 (default; 0 to ∞)").arg(FrictionSpec{}.mu));
}

QWidget* ScenePanel::build_table_editor() {
  // The table (t, p): p may go down as well as up (receding contact).
  auto* w = new QWidget;
  auto* v = new QVBoxLayout(w);
  v->setContentsMargins(0, 0, 0, 0);
  table_ = new QTableWidget(0, 2, w);
  table_->setObjectName("motion.points");
  table_->setHorizontalHeaderLabels({tr("t (d/c1)"), tr("p (d)")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setVisible(false);
  table_->setMinimumHeight(120);
  table_->setToolTip(tr("Times increasing from t = 0 (p = 0) to at least the end time; p may go down. "
                        "Apply checks the table."));
  v->addWidget(table_);
  auto* buttons = new QHBoxLayout;
  auto* add_row = new QPushButton(tr("+ row"), w);
  auto* remove_row = new QPushButton(tr("− row"), w);
  auto* apply = new QPushButton(tr("Apply"), w);
  apply->setObjectName("motion.points.apply");
  for (auto* b : {add_row, remove_row, apply})
    buttons->addWidget(b);
  v->addLayout(buttons);
  connect(add_row, &QPushButton::clicked, this, [this] {
    const int r = table_->currentRow() >= 0 ? table_->currentRow() + 1 : table_->rowCount();
    table_->insertRow(r);
  });
  connect(remove_row, &QPushButton::clicked, this, [this] {
    const int r = table_->currentRow() >= 0 ? table_->currentRow() : table_->rowCount() - 1;
    if (r >= 0) table_->removeRow(r);
  });
  connect(apply, &QPushButton::clicked, this, &ScenePanel::apply_table);
  return w;
}

void ScenePanel::build_impact_page(QFormLayout* f) {
  add_field(f, tr("M / (ρ d²)"),
            make_field(
                "motion.mass", [](const Scene& s) { return s.motion.mass; },
                [](Scene& s, double v) { s.motion.mass = v; }),
            tr("mass per unit length"));
  mass_label_ = qobject_cast<QLabel*>(f->labelForField(field_widget("motion.mass")));
  add_field(f, tr("V0 / c1"),
            make_field(
                "motion.V0", [](const Scene& s) { return s.motion.V0; },
                [](Scene& s, double v) { s.motion.V0 = v; }),
            tr("speed at first touch"));
  add_field(f, tr("F / ((λ+2μ) d)"),
            make_field(
                "motion.force", [](const Scene& s) { return s.motion.force; },
                [](Scene& s, double v) { s.motion.force = v; }),
            tr("constant push, 0: none"));
  force_label_ = qobject_cast<QLabel*>(f->labelForField(field_widget("motion.force")));
}

void ScenePanel::build_material_section(QVBoxLayout* top) {
  QFormLayout* mat = add_group(top, tr("Material"));
  add_field(mat, tr("c2 / c1"),
            make_field(
                "material.c2_over_c1", [](const Scene& s) { return std::sqrt(s.material.kappa); },
                [](Scene& s, double r) { s.material.kappa = r * r; }));
  field("material.c2_over_c1")->setDerived("material.kappa", tr("c2/c1"), QString(), [](double kappa) {
    return std::sqrt(kappa);
  });
  material_label_ = new QLabel;
  material_label_->setWordWrap(true);
  mat->addRow(material_label_);
}

void ScenePanel::build_grid_section(QVBoxLayout* top) {
  QFormLayout* grid = add_group(top, tr("Grid and time"));
  add_field(
      grid, tr("dx = dy (d)"),
      make_field(
          "grid.dx", [](const Scene& s) { return s.grid.dx; }, [](Scene& s, double v) { s.grid.dx = v; }));
  add_field(grid, tr("c1 dt / h"),
            make_field(
                "grid.courant", [](const Scene& s) { return s.grid.courant; },
                [](Scene& s, double v) { s.grid.courant = v; }));
  add_field(grid, tr("half-width (d)"),
            make_field(
                "grid.width", [](const Scene& s) { return s.grid.width; },
                [](Scene& s, double v) { s.grid.width = v; }));
  width_label_ = qobject_cast<QLabel*>(grid->labelForField(field_widget("grid.width")));
  add_field(grid, tr("depth (d)"),
            make_field(
                "grid.depth", [](const Scene& s) { return s.grid.depth; },
                [](Scene& s, double v) { s.grid.depth = v; }));
  add_field(grid, tr("end time (d/c1)"),
            make_field(
                "time.t_end", [](const Scene& s) { return s.time.t_end; },
                [](Scene& s, double v) { s.time.t_end = v; }));
  scheme_ = new QComboBox(this);
  scheme_->setObjectName("scheme.surface");
  scheme_->addItem(tr("sbp (second order)"), static_cast<int>(SurfaceScheme::Sbp));
  scheme_->addItem(tr("paper (Aboudi 1977)"), static_cast<int>(SurfaceScheme::Paper));
  grid->addRow(tr("Surface scheme"), scheme_);
  grid_label_ = new QLabel;
  grid_label_->setWordWrap(true);
  grid->addRow(grid_label_);
}

void ScenePanel::connect_choices() {
  auto combo = [this](QComboBox* box, std::function<void(Scene&, int)> set) {
    connect(box, &QComboBox::activated, this, [this, box, set](int) {
      if (loading_) return;
      Scene c = scene_;
      set(c, box->currentData().toInt());
      try_apply(c, box);
    });
  };
  combo(shape_, [](Scene& s, int v) { s.punch.shape = static_cast<PunchShape>(v); });
  // The same profile read in the other geometry: a wedge is a cone's section,
  // a parabola a paraboloid's, the exact cap a cylinder's or a sphere's. A
  // combination the axisymmetric engine refuses (the paper's closure) is
  // refused here with validate()'s message, and the switch goes back.
  combo(geometry_, [](Scene& s, int v) {
    s.geometry = static_cast<Geometry>(v);
    if (s.geometry == Geometry::Axisymmetric && s.punch.shape == PunchShape::Wedge)
      s.punch.shape = PunchShape::Cone;
    if (s.geometry == Geometry::Plane && s.punch.shape == PunchShape::Cone) s.punch.shape = PunchShape::Wedge;
  });
  combo(motion_, [](Scene& s, int v) {
    s.motion.kind = static_cast<MotionKind>(v);
    // A table to start from: press to p = 0.02 d at half time, withdraw to 0.
    if (s.motion.kind == MotionKind::Table && s.motion.points.empty())
      s.motion.points = {{0.0, 0.0}, {0.5 * s.time.t_end, 0.02}, {s.time.t_end, 0.0}};
  });
  combo(contact_, [](Scene& s, int v) { s.contact = static_cast<ContactKind>(v); });
  combo(scheme_, [](Scene& s, int v) { s.scheme.surface = static_cast<SurfaceScheme>(v); });
}

void ScenePanel::add_field(QFormLayout* form, const QString& label, NumberField* f, const QString& unit) {
  if (!unit.isEmpty()) f->setPlaceholderText(unit);
  // Why a value was refused, under the field (hidden until one is).
  auto* reason = new QLabel;
  reason->setObjectName(f->key() + ".reason");
  reason->setWordWrap(true);
  reason->setStyleSheet("QLabel { color: #c8282e; }");
  reason->setVisible(false);
  f->setReasonLabel(reason);
  add_value_row(form, label, f);
  form->addRow(reason);
}

void ScenePanel::add_value_row(QFormLayout* form, const QString& label, NumberField* f) {
  if (!key_quantity(f->key().toStdString())) {
    form->addRow(label, f);
    return;
  }
  // A quantity with SI units: its SI value beside it (when a material is chosen).
  auto* row = new QWidget;
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  h->addWidget(f, 1);
  auto* si = new QLabel;
  si->setObjectName(f->key() + ".si");
  h->addWidget(si);
  f->setSiLabel(si);
  form->addRow(label, row);
}

void ScenePanel::setUnits(const std::optional<UnitScale>& units) {
  units_ = units;
  load_all();
}

QWidget* ScenePanel::field_widget(const QString& key) const {
  return field(key);
}

NumberField* ScenePanel::field(const QString& key) const {
  for (auto* f : fields_)
    if (f->key() == key) return f;
  return nullptr;
}

void ScenePanel::setScene(const Scene& scene) {
  scene_ = scene;
  load_all();
  error_label_->clear();
}

void ScenePanel::load_all() {
  loading_ = true;
  for (auto* f : fields_)
    f->load(scene_, units_);
  const int p = preset_->findText(QString::fromStdString(scene_.name));
  preset_->setCurrentIndex(p >= 0 ? p : preset_->count() - 1);
  auto select = [](QComboBox* box, int v) { box->setCurrentIndex(std::max(0, box->findData(v))); };
  select(geometry_, static_cast<int>(scene_.geometry));
  load_shapes();
  select(shape_, static_cast<int>(scene_.punch.shape));
  select(motion_, static_cast<int>(scene_.motion.kind));
  select(contact_, static_cast<int>(scene_.contact));
  field("friction.mu")->setEnabled(scene_.contact == ContactKind::Friction);
  select(scheme_, static_cast<int>(scene_.scheme.surface));
  const int shape_page[] = {0, 1, 3, 2, 0, 4}; // Wedge, Parabola, Profile, Power, Cone (θ), Sphere
  shape_stack_->setCurrentIndex(shape_page[static_cast<int>(scene_.punch.shape)]);
  motion_stack_->setCurrentIndex(static_cast<int>(scene_.motion.kind));
  load_table();
  loading_ = false;
  refresh_labels();
}

void ScenePanel::load_shapes() {
  const GeometryWords& w = geometry_words(scene_.geometry);
  struct Choice {
    PunchShape shape;
    QString label;
  };
  std::vector<Choice> choices;
  for (const ShapeChoice& c : w.shapes)
    choices.push_back({c.shape, QString::fromUtf8(c.label)});
  // A scene file may hold a shape of the other list (a cone in plane strain
  // is the wedge): it stays selectable.
  const auto listed = [&](PunchShape p) {
    return std::any_of(choices.begin(), choices.end(), [p](const Choice& c) { return c.shape == p; });
  };
  if (!listed(scene_.punch.shape))
    choices.push_back({scene_.punch.shape, QString::fromLatin1(to_string(scene_.punch.shape))});
  shape_->clear();
  for (const auto& c : choices)
    shape_->addItem(c.label, static_cast<int>(c.shape));
  if (mass_label_) mass_label_->setText(tr("M / (%1)").arg(QString::fromUtf8(w.mass_unit)));
  if (force_label_) force_label_->setText(tr("F / (%1)").arg(QString::fromUtf8(w.load_unit)));
  if (width_label_) width_label_->setText(tr("%1 (d)").arg(QString::fromUtf8(w.width_noun)));
  if (contact_) contact_->setItemText(0, tr("smooth (%1 = 0)").arg(QString::fromUtf8(w.surface_shear)));
  if (NumberField* m = field("motion.mass")) m->setPlaceholderText(QString::fromUtf8(w.mass_noun));
}

void ScenePanel::refresh_labels() {
  const double kappa = scene_.material.kappa;
  const double nu = (1 - 2 * kappa) / (2 * (1 - kappa));
  tan_label_->setText(num(scene_.punch.tan_theta, 6));
  material_label_->setText(tr("κ = (c2/c1)² = %1,  Poisson's ratio ν = %2,  cR/c1 = %3\n"
                              "allowed: 0 < c2/c1 ≤ 1/√2 (κ ≤ 1/2, λ ≥ 0)")
                               .arg(num(kappa, 5), num(nu, 4), num(analytic::rayleigh_speed(kappa), 5)));
  const double limit = scene_.courant_limit();
  grid_label_->setText(
      tr("%1 × %2 nodes, %3 steps of dt = %4;  c1 dt/h = %5, stable up to %6 (%7).  "
         "Memory %8 MB.")
          .arg(scene_.nx())
          .arg(scene_.ny())
          .arg(scene_.steps())
          .arg(num(scene_.dt(), 4), num(scene_.grid.courant, 4), num(limit, 4),
               scene_.scheme.surface == SurfaceScheme::Paper ? tr("bound (7)") : tr("SBP closure"))
          .arg(scene_.memory_bytes() / 1e6, 0, 'f', 1));
}

bool ScenePanel::try_apply(const Scene& candidate, QWidget* origin) {
  try {
    validate(candidate);
  } catch (const Error& e) {
    error_label_->setText(QString::fromStdString(e.what()));
    auto* f = qobject_cast<NumberField*>(origin);
    const QString why = f ? f->reason(e) : QString();
    const QString typed = f ? f->text() : QString();
    // A combo box goes back to the scene's value; a field keeps the text, marked.
    load_all();
    if (f) {
      f->setText(typed);
      f->setInvalid(why);
    }
    return false;
  }
  scene_ = candidate;
  if (preset_->currentIndex() != preset_->count() - 1 && scene_.name.find(" (edited)") == std::string::npos)
    scene_.name += " (edited)";
  error_label_->clear();
  load_all();
  emit sceneChanged(scene_);
  return true;
}

void ScenePanel::on_field_edited(NumberField* f) {
  if (loading_) return;
  Scene c;
  try {
    c = f->candidate(scene_, units_);
  } catch (const Error& e) {
    error_label_->setText(QString::fromStdString(e.what()));
    f->setInvalid(f->reason(e));
    return; // refused: the scene is unchanged, the field keeps what was typed
  }
  // Unchanged value (e.g. focus left the field): nothing to do.
  if (scene_to_json_text(c) == scene_to_json_text(scene_)) {
    f->setInvalid({});
    error_label_->clear();
    return;
  }
  try_apply(c, f);
}

void ScenePanel::on_preset(int index) {
  if (loading_ || index < 0 || index >= preset_->count() - 1) return;
  Scene s = scene_from_preset(preset_->itemText(index).toStdString());
  setScene(s);
  emit sceneChanged(scene_);
}

void ScenePanel::load_table() {
  const auto& pts = scene_.motion.points;
  table_->setRowCount(static_cast<int>(pts.size()));
  for (int r = 0; r < static_cast<int>(pts.size()); ++r) {
    table_->setItem(
        r, 0, new QTableWidgetItem(num(pts[static_cast<size_t>(r)].first, QLocale::FloatingPointShortest)));
    table_->setItem(
        r, 1, new QTableWidgetItem(num(pts[static_cast<size_t>(r)].second, QLocale::FloatingPointShortest)));
  }
}

void ScenePanel::apply_table() {
  PointTable pts;
  for (int r = 0; r < table_->rowCount(); ++r) {
    double v[2] = {0, 0};
    for (int c = 0; c < 2; ++c) {
      const QTableWidgetItem* item = table_->item(r, c);
      const QString text = item ? item->text().trimmed() : QString();
      bool ok = false;
      v[c] = QLocale::c().toDouble(text, &ok);
      if (!ok || !std::isfinite(v[c])) {
        error_label_->setText(
            tr("motion.points: row %1, %2: '%3' is not a number").arg(r + 1).arg(c == 0 ? "t" : "p", text));
        return;
      }
    }
    pts.emplace_back(v[0], v[1]);
  }
  Scene c = scene_;
  c.motion.points = pts;
  if (scene_to_json_text(c) == scene_to_json_text(scene_)) {
    error_label_->clear();
    return;
  }
  try {
    validate(c);
  } catch (const Error& e) { // refused: the table keeps what was typed
    error_label_->setText(QString::fromStdString(e.what()));
    return;
  }
  try_apply(c, table_);
}

bool ScenePanel::enterTable(const PointTable& points) {
  table_->setRowCount(static_cast<int>(points.size()));
  for (int r = 0; r < static_cast<int>(points.size()); ++r) {
    table_->setItem(
        r, 0,
        new QTableWidgetItem(num(points[static_cast<size_t>(r)].first, QLocale::FloatingPointShortest)));
    table_->setItem(
        r, 1,
        new QTableWidgetItem(num(points[static_cast<size_t>(r)].second, QLocale::FloatingPointShortest)));
  }
  apply_table();
  return error_label_->text().isEmpty();
}

bool ScenePanel::enter(const QString& key, const QString& text) {
  NumberField* f = field(key);
  if (!f) return false;
  f->setText(text);
  on_field_edited(f);
  return error_label_->text().isEmpty();
}

QString ScenePanel::lastError() const {
  return error_label_->text();
}

} // namespace indentlab::gui
