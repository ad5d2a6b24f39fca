#pragma once
/// @file field_bar.hpp
/// The bar over the field view: the field list of the scene's geometry
/// (geometry_words), the colour range (follows the data, or two numbers),
/// the overlays (mirror, punch, contact, P/S fronts, Rayleigh point, a
/// sliding punch's Mach lines, following the punch), the 3-D
/// revolved view and the difference to a pinned reference. Its groups wrap
/// as a whole (FlowLayout): a narrow window gets a second row instead of
/// growing wider.

#include <QWidget>

#include "indentlab/frame.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/ui/field_scene.hpp"

class QCheckBox;
class QComboBox;
class QLineEdit;

namespace indentlab::gui {

class FieldBar : public QWidget {
  Q_OBJECT
public:
  /// The bar with the field list of `geometry`, sigma_yy chosen.
  FieldBar(Geometry geometry, QWidget* parent);
  QComboBox* fieldBox() const { return field_; }
  QCheckBox* revolvedBox() const { return revolved_; }
  QCheckBox* differenceBox() const { return difference_; }
  QCheckBox* mirror() const { return mirror_; }
  QCheckBox* wavefronts() const { return fronts_; }
  QCheckBox* rayleigh() const { return rayleigh_; }
  QCheckBox* machLines() const { return mach_; }
  QCheckBox* followPunch() const { return follow_punch_; }
  /// The scene's punch slides (or not): "follow punch" is enabled and
  /// checked when that changes to sliding, unchecked and disabled when it
  /// changes back; otherwise the user's choice stays.
  void setSliding(bool sliding);
  /// Lists the fields of `geometry` (object name "field"); the field shown
  /// stays where the new list has it, else sigma_yy (sigma_zz in r-z).
  void loadFields(Geometry geometry);
  Geometry fieldsGeometry() const { return geometry_; }
  FieldKind field() const;
  /// Selects `field` if listed (no signal); false if not.
  bool selectField(FieldKind field);
  /// The colour range the view chose, shown while the range follows the data.
  void showRange(double lo, double hi);
  /// The overlays and range into `o`. False (range unchanged) if the typed
  /// range is refused: not two numbers with min < max.
  bool applyTo(ui::ViewOptions& o) const;

signals:
  /// The user chose a field from the list.
  void fieldChosen(indentlab::FieldKind field);
  /// An overlay or the range changed.
  void optionsChanged();
  void revolvedToggled(bool on);
  void differenceToggled(bool on);

private:
  QComboBox* field_ = nullptr;
  Geometry geometry_ = Geometry::Plane; // the geometry field_ lists the fields of
  bool sliding_ = false;                // the scene's punch slides (setSliding)
  QCheckBox *follow_ = nullptr, *mirror_ = nullptr, *punch_ = nullptr, *contact_ = nullptr,
            *fronts_ = nullptr, *rayleigh_ = nullptr, *mach_ = nullptr, *follow_punch_ = nullptr,
            *revolved_ = nullptr, *difference_ = nullptr;
  QLineEdit *range_lo_ = nullptr, *range_hi_ = nullptr;
};

} // namespace indentlab::gui
