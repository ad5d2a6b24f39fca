// The bar over the field view (see field_bar.hpp).

#include "indentlab/gui/field_bar.hpp"

#include <utility>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>

#include "flow_layout.hpp"
#include "indentlab/geometry_words.hpp"

namespace indentlab::gui {

FieldBar::FieldBar(Geometry geometry, QWidget* parent) : QWidget(parent) {
  setObjectName("field_bar");
  auto* flow = new FlowLayout(this, 10);
  flow->setContentsMargins(4, 0, 4, 0);
  auto group = [&] {
    auto* g = new QWidget(this);
    auto* gl = new QHBoxLayout(g);
    gl->setContentsMargins(0, 0, 0, 0);
    flow->addWidget(g);
    return std::pair{g, gl};
  };
  auto [field_group, fg] = group();
  field_ = new QComboBox(field_group);
  field_->setObjectName("field");
  loadFields(geometry);
  field_->setCurrentIndex(field_->findData(static_cast<int>(FieldKind::SigmaYY)));
  fg->addWidget(new QLabel(tr("Field"), field_group));
  fg->addWidget(field_);
  auto [range_group, rg] = group();
  follow_ = new QCheckBox(tr("range follows data"), range_group);
  follow_->setChecked(true);
  range_lo_ = new QLineEdit(range_group);
  range_hi_ = new QLineEdit(range_group);
  for (auto* e : {range_lo_, range_hi_}) {
    e->setMaximumWidth(80);
    e->setEnabled(false);
  }
  rg->addWidget(follow_);
  rg->addWidget(range_lo_);
  rg->addWidget(new QLabel(QStringLiteral("…"), range_group));
  rg->addWidget(range_hi_);
  auto [overlay_group, og] = group();
  mirror_ = new QCheckBox(tr("mirror"), overlay_group);
  punch_ = new QCheckBox(tr("punch"), overlay_group);
  contact_ = new QCheckBox(tr("contact"), overlay_group);
  fronts_ = new QCheckBox(tr("P/S fronts"), overlay_group);
  rayleigh_ = new QCheckBox(tr("Rayleigh point"), overlay_group);
  mach_ = new QCheckBox(tr("Mach lines"), overlay_group);
  mach_->setToolTip(tr("A punch sliding faster than c2 (S) or c1 (P): its Mach fronts, "
                       "at asin(c/U) to the surface"));
  for (auto* c : {mirror_, punch_, contact_, fronts_, rayleigh_, mach_}) {
    c->setChecked(true);
    og->addWidget(c);
    connect(c, &QCheckBox::toggled, this, &FieldBar::optionsChanged);
  }
  follow_punch_ = new QCheckBox(tr("follow punch"), this);
  follow_punch_->setObjectName("follow_punch");
  follow_punch_->setToolTip(tr("A sliding punch: the view shows a window centred on the punch and "
                               "moves with it (on by default for a sliding run)"));
  follow_punch_->setEnabled(false);
  flow->addWidget(follow_punch_); // wraps on its own
  connect(follow_punch_, &QCheckBox::toggled, this, &FieldBar::optionsChanged);
  revolved_ = new QCheckBox(tr("3-D revolved"), this);
  revolved_->setObjectName("revolved");
  revolved_->setToolTip(
      tr("Axisymmetric scenes: the solid revolved about the axis with a quarter cut away "
         "(drag: orbit, wheel: zoom, double click: reset); off: the (r, z) section, mirrored"));
  revolved_->setEnabled(false);
  flow->addWidget(revolved_);
  connect(revolved_, &QCheckBox::toggled, this, &FieldBar::revolvedToggled);
  difference_ = new QCheckBox(tr("difference to reference"), this);
  difference_->setObjectName("difference");
  difference_->setToolTip(tr("Show this run's field minus the pinned reference run's, at the same time "
                             "(the grids must agree)"));
  difference_->setEnabled(false);
  flow->addWidget(difference_);
  connect(difference_, &QCheckBox::toggled, this, &FieldBar::differenceToggled);
  connect(follow_, &QCheckBox::toggled, this, [this](bool on) {
    range_lo_->setEnabled(!on);
    range_hi_->setEnabled(!on);
    emit optionsChanged();
  });
  for (auto* e : {range_lo_, range_hi_})
    connect(e, &QLineEdit::editingFinished, this, &FieldBar::optionsChanged);
  connect(field_, &QComboBox::activated, this, [this](int) { emit fieldChosen(field()); });
}

void FieldBar::loadFields(Geometry geometry) {
  const FieldKind current = field_->count() > 0 ? field() : FieldKind::SigmaYY;
  field_->clear();
  for (const auto& f : geometry_words(geometry).fields)
    field_->addItem(QString::fromUtf8(f.label), static_cast<int>(f.kind));
  const int idx = field_->findData(static_cast<int>(current));
  field_->setCurrentIndex(idx >= 0 ? idx : field_->findData(static_cast<int>(FieldKind::SigmaYY)));
  geometry_ = geometry;
}

void FieldBar::setSliding(bool sliding) {
  if (sliding == sliding_) return;
  sliding_ = sliding;
  follow_punch_->setEnabled(sliding);
  follow_punch_->setChecked(sliding);
}

FieldKind FieldBar::field() const {
  return static_cast<FieldKind>(field_->currentData().toInt());
}

bool FieldBar::selectField(FieldKind field) {
  const int idx = field_->findData(static_cast<int>(field));
  if (idx < 0) return false;
  if (idx != field_->currentIndex()) field_->setCurrentIndex(idx);
  return true;
}

void FieldBar::showRange(double lo, double hi) {
  if (!follow_->isChecked()) return;
  range_lo_->setText(QString::number(lo, 'g', 4));
  range_hi_->setText(QString::number(hi, 'g', 4));
}

bool FieldBar::applyTo(ui::ViewOptions& o) const {
  o.mirror = mirror_->isChecked();
  o.show_punch = punch_->isChecked();
  o.show_contact = contact_->isChecked();
  o.show_wavefronts = fronts_->isChecked();
  o.show_rayleigh = rayleigh_->isChecked();
  o.show_mach_lines = mach_->isChecked();
  o.follow_punch = follow_punch_->isChecked();
  o.follow_range = follow_->isChecked();
  if (o.follow_range) return true;
  bool ok1 = false, ok2 = false;
  const double lo = QLocale::c().toDouble(range_lo_->text(), &ok1);
  const double hi = QLocale::c().toDouble(range_hi_->text(), &ok2);
  if (!(ok1 && ok2 && lo < hi)) return false;
  o.range_min = lo;
  o.range_max = hi;
  return true;
}

} // namespace indentlab::gui
