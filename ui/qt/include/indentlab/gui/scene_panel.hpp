#pragma once
/// @file scene_panel.hpp
/// Parameter panels: preset, geometry (plane strain or
/// axisymmetric r-z: the punch shapes offered follow it),
/// punch shape, motion (constant
/// speed, acceleration, a (t, p) table edited in place, or an impact with
/// mass M, speed V0 and force F), contact,
/// material, grid and time, scheme. Every edit is checked by
/// indentlab::validate on a candidate scene: a value that does not validate
/// is refused at its field (marked, with the InputError message naming the
/// allowed range) and the scene is left unchanged. The stability bound
/// (Scene::courant_limit) is shown with the grid. With a material chosen
/// (setUnits), a velocity, length or time field shows its SI value beside it
/// and takes a value with a unit ("120m/s", unit_input.hpp).

#include <functional>
#include <optional>
#include <vector>

#include <QLineEdit>
#include <QWidget>

#include "indentlab/error.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/units.hpp"

class QComboBox;
class QFormLayout;
class QLabel;
class QStackedWidget;
class QTableWidget;
class QVBoxLayout;

namespace indentlab::gui {

/// A numeric field bound to one scene value.
class NumberField : public QLineEdit {
  Q_OBJECT
public:
  using Getter = std::function<double(const Scene&)>;
  using Setter = std::function<void(Scene&, double)>;
  NumberField(QString key, Getter get, Setter set, QWidget* parent = nullptr);
  const QString& key() const { return key_; }
  /// The scene's value, and its SI value beside the field when `units` is set.
  void load(const Scene& scene, const std::optional<UnitScale>& units);
  /// Try the text on a copy of `scene`: the candidate on success, else throws
  /// InputError (unparsable text, a unit that does not fit or no `units`
  /// to convert it with, or a range the scene refuses).
  Scene candidate(const Scene& scene, const std::optional<UnitScale>& units) const;
  /// Marks the field refused (message non-empty) or not: a red frame, and the
  /// message in the label under the field (shown only while refused) and
  /// in the tooltip. The text typed stays for editing.
  void setInvalid(const QString& message);
  /// The reason `e` refused the text, in the field's own units: for a field
  /// derived from a scene value (setDerived) whose key the error names, the
  /// typed value and the allowed range converted to the field ("θ = 90°:
  /// allowed range (0°, 84.2894°]"), followed by the scene's message.
  QString reason(const Error& e) const;
  /// The field shows scene value `scene_key` through `from_scene` (θ in
  /// degrees from punch.tan_theta), named `name` with unit suffix `unit`.
  void setDerived(QString scene_key, QString name, QString unit, std::function<double(double)> from_scene);
  /// An optional scene value (motion.U): a blank field runs `clear` on the
  /// candidate (the value absent), and a getter's NaN (absent) loads as blank,
  /// with `placeholder` shown in it.
  void setBlankClears(std::function<void(Scene&)> clear, const QString& placeholder);
  /// The label beside the field that shows the SI value (none: not shown).
  void setSiLabel(QLabel* label) { si_ = label; }
  /// The label under the field that shows why a value was refused.
  void setReasonLabel(QLabel* label) { reason_ = label; }
  QLabel* reasonLabel() const { return reason_; }

private:
  QString key_;
  Getter get_;
  Setter set_;
  QLabel* si_ = nullptr;
  QLabel* reason_ = nullptr;
  QString derived_key_, derived_name_, derived_unit_;
  std::function<double(double)> from_scene_;
  std::function<void(Scene&)> clear_;
};

class ScenePanel : public QWidget {
  Q_OBJECT
public:
  explicit ScenePanel(QWidget* parent = nullptr);

  const Scene& scene() const { return scene_; }
  /// Show a scene (preset, file, replayed run) without emitting sceneChanged.
  void setScene(const Scene& scene);
  /// Enter a value in a field as the user would (tests): returns false and
  /// shows the message if refused.
  bool enter(const QString& key, const QString& text);
  /// The message of the last refused value ("" if the last edit was accepted).
  QString lastError() const;
  NumberField* field(const QString& key) const;
  /// The material and length scale the fields show SI values in and convert
  /// values with units by (the Lesson dock's choice); std::nullopt: none.
  void setUnits(const std::optional<UnitScale>& units);
  /// The motion table editor (two columns t, p; one row a point).
  QTableWidget* motionTable() const { return table_; }
  /// Put `points` into the table editor and apply it as the user's "Apply"
  /// would (tests): false and the message shown if refused.
  bool enterTable(const PointTable& points);

signals:
  void sceneChanged(const indentlab::Scene& scene);

private:
  // The panel, built section by section (each a group box of `top`).
  void build_scene_section(QVBoxLayout* top);    // preset, geometry
  void build_punch_section(QVBoxLayout* top);    // shape and its parameters
  void build_motion_section(QVBoxLayout* top);   // motion kind and its parameters, contact
  QWidget* build_table_editor();                 // the (t, p) table with + row, - row, Apply
  void build_impact_page(QFormLayout* form);     // M, V0, F
  void build_material_section(QVBoxLayout* top); // c2/c1
  void build_grid_section(QVBoxLayout* top);     // grid, time, surface scheme
  void connect_choices();                        // the combo boxes: a candidate scene each
  QFormLayout* add_group(QVBoxLayout* top, const QString& title);
  /// A field bound to a scene value, edited through on_field_edited.
  NumberField* make_field(const char* key, NumberField::Getter get, NumberField::Setter set);
  void add_field(QFormLayout* form, const QString& label, NumberField* f, const QString& unit = {});
  /// The field's row: the field, with its SI value beside it for a quantity with units.
  void add_value_row(QFormLayout* form, const QString& label, NumberField* f);
  bool try_apply(const Scene& candidate, QWidget* origin);
  void on_field_edited(NumberField* f);
  void on_preset(int index);
  void refresh_labels();
  void load_all();
  void load_table();
  void load_shapes(); // the shapes that apply to the scene's geometry
  QWidget* field_widget(const QString& key) const;
  void apply_table();

  Scene scene_;
  std::optional<UnitScale> units_;
  std::vector<NumberField*> fields_;
  QComboBox *preset_ = nullptr, *geometry_ = nullptr, *shape_, *motion_, *contact_, *scheme_;
  QLabel *mass_label_ = nullptr, *force_label_ = nullptr, *width_label_ = nullptr;
  QStackedWidget *shape_stack_, *motion_stack_;
  QTableWidget* table_ = nullptr;
  QLabel *tan_label_, *material_label_, *grid_label_, *error_label_;
  bool loading_ = false;
};

} // namespace indentlab::gui
