/// @file number_field.cpp
/// A numeric field of the Scene panel bound to one scene value, and the
/// reason a value was refused in the field's own units (scene_panel.hpp).

#include <cmath>

#include <QLabel>
#include <QLocale>
#include <QRegularExpression>

#include "indentlab/error.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "indentlab/unit_input.hpp"

namespace indentlab::gui {

namespace {

QString num(double v, int digits = 6) {
  return QString::number(v, 'g', digits);
}

} // namespace

// --- NumberField ---------------------------------------------------------

NumberField::NumberField(QString key, Getter get, Setter set, QWidget* parent)
    : QLineEdit(parent), key_(std::move(key)), get_(std::move(get)), set_(std::move(set)) {
  setObjectName(key_);
  setAlignment(Qt::AlignRight);
}

void NumberField::load(const Scene& scene, const std::optional<UnitScale>& units) {
  const double v = get_(scene);
  setText(clear_ && std::isnan(v) ? QString() : num(v));
  setInvalid({});
  if (!si_) return;
  const auto q = key_quantity(key_.toStdString());
  // A blank optional value (NaN from its getter) has no SI reading.
  si_->setText(units && q && !std::isnan(v)
                   ? QStringLiteral("= %1").arg(QString::fromStdString(format_si(units->to_si(*q, v), *q)))
                   : QString());
  si_->setToolTip(units && q ? QObject::tr("Also takes a value with a unit: %1")
                                   .arg(QString::fromStdString(allowed_units(key_.toStdString())))
                             : QString());
}

void NumberField::setBlankClears(std::function<void(Scene&)> clear, const QString& placeholder) {
  clear_ = std::move(clear);
  setPlaceholderText(placeholder);
}

Scene NumberField::candidate(const Scene& scene, const std::optional<UnitScale>& units) const {
  if (clear_ && text().trimmed().isEmpty()) {
    Scene c = scene;
    clear_(c);
    validate(c);
    return c;
  }
  bool ok = false;
  double v = QLocale::c().toDouble(text().trimmed(), &ok);
  if (!ok) {
    const auto with_unit = value_with_unit(units, key_.toStdString(), text().toStdString());
    ok = with_unit.has_value();
    v = with_unit.value_or(v);
  }
  if (!ok || !std::isfinite(v))
    throw InputError(key_.toStdString(), "'" + text().toStdString() + "' is not a number");
  Scene c = scene;
  set_(c, v);
  validate(c);
  return c;
}

void NumberField::setInvalid(const QString& message) {
  setStyleSheet(message.isEmpty() ? QString() : QStringLiteral("QLineEdit { border: 2px solid #c8282e; }"));
  setToolTip(message);
  if (!reason_) return;
  reason_->setText(message);
  reason_->setVisible(!message.isEmpty());
}

void NumberField::setDerived(QString scene_key, QString name, QString unit,
                             std::function<double(double)> from_scene) {
  derived_key_ = std::move(scene_key);
  derived_name_ = std::move(name);
  derived_unit_ = std::move(unit);
  from_scene_ = std::move(from_scene);
}

QString NumberField::reason(const Error& e) const {
  const QString what = QString::fromStdString(e.what());
  const auto* input = dynamic_cast<const InputError*>(&e);
  if (!from_scene_ || !input || input->key() != derived_key_.toStdString()) return what;
  // "punch.tan_theta = 1.6e16: allowed range (0, 10]": the range through from_scene.
  static const QRegularExpression range(R"(allowed range ([\(\[])\s*([^,\s]+),\s*([^\]\)\s]+)([\]\)]))");
  QString text = QStringLiteral("%1 = %2%3").arg(derived_name_, this->text().trimmed(), derived_unit_);
  const auto m = range.match(what);
  bool lo_ok = false, hi_ok = false;
  const double lo = m.hasMatch() ? QLocale::c().toDouble(m.captured(2), &lo_ok) : 0.0;
  const double hi = m.hasMatch() ? QLocale::c().toDouble(m.captured(3), &hi_ok) : 0.0;
  if (lo_ok && hi_ok)
    text += QObject::tr(": allowed range %1%2%3, %4%3%5")
                .arg(m.captured(1), num(from_scene_(lo)), derived_unit_, num(from_scene_(hi)), m.captured(4));
  return text + QStringLiteral(" (%1)").arg(what);
}

} // namespace indentlab::gui
