#pragma once
/// @file lesson_panel.hpp
/// The lesson side panel (docs/lessons.md): the preset's text (what is shown,
/// what to watch, the number to compare with) and its claims with their
/// verdicts (lesson.hpp) for the scene shown and, once it has finished, its
/// run; for a scene changed from its preset, no preset text but which of its
/// claims still hold; the run's events as the
/// solver library reports them (events.hpp), an option to pause at each,
/// and the physical units (material preset and length scale d, units.hpp).

#include <optional>
#include <vector>

#include <QWidget>

#include "indentlab/events.hpp"
#include "indentlab/lesson.hpp"
#include "indentlab/live_events.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/units.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace indentlab::gui {

class LessonPanel : public QWidget {
  Q_OBJECT
public:
  explicit LessonPanel(QWidget* parent = nullptr);

  /// A new run: the lesson text (or, for a scene changed from its preset,
  /// the keys changed), the claims decided from the scene alone, units from
  /// scene.units, events cleared.
  void setScene(const Scene& scene);
  /// The run of the scene finished: every claim decided from its results.
  void setRunResults(const RunSummary& summary, const std::vector<double>& t, const std::vector<double>& X);
  /// The claims' verdicts as shown (in the order of scene.claims).
  const std::vector<ClaimVerdict>& verdicts() const { return verdicts_; }
  /// The keys in which the scene differs from its preset (empty: the
  /// preset's lesson applies, or the scene is no preset's).
  const std::vector<std::string>& changedKeys() const { return changed_; }
  QLabel* claimsLabel() const { return claims_; }
  /// The events of the run's edge history so far (t, sub-grid X) and, if
  /// given, its punch history (contact events of impacts and load tables):
  /// run_events of them, the edge's crossings kept up to date from the new
  /// samples alone while the history grows (LiveRunEvents). Emits
  /// eventReached for each event that is new since the last call.
  void setEdgeHistory(const std::vector<double>& t, const std::vector<double>& X,
                      const ContactHistory* punch = nullptr);

  const std::vector<Event>& events() const { return events_; }
  bool pauseAtEvents() const;
  void setPauseAtEvents(bool on);
  /// The unit scale chosen (nullopt: dimensionless only).
  std::optional<UnitScale> units() const;
  /// Choose a material preset by name ("" for none) and the length scale d (m).
  void setUnits(const std::string& material, double d);
  QLabel* lessonLabel() const { return text_; }
  /// How the events' edge speed is measured (X(t) or, in r-z, a(t)).
  QLabel* speedNote() const { return speed_note_; }
  QListWidget* eventList() const { return list_; }

signals:
  void eventReached(const indentlab::Event& event);
  /// The units changed (material or d).
  void unitsChanged();
  /// The user asked to simulate the chosen material: set material.kappa.
  void applyMaterialKappa(double kappa);

private:
  void update_units_text();
  void set_speed_note(Geometry geometry);
  void show_claims();

  Scene scene_;
  std::vector<std::string> changed_;
  std::string preset_; // the preset the scene was made from, "" if none
  std::vector<ClaimVerdict> verdicts_;
  QLabel* claims_ = nullptr;
  std::vector<Event> events_;
  LiveRunEvents live_; // reset with the scene
  QLabel *text_ = nullptr, *units_text_ = nullptr;
  QLabel* speed_note_ = nullptr; // how the edge (plane) or radius (r-z) speed is measured
  QListWidget* list_ = nullptr;
  QCheckBox* pause_ = nullptr;
  QComboBox* material_ = nullptr;
  QDoubleSpinBox* d_mm_ = nullptr;
  QPushButton* apply_kappa_ = nullptr;
};

} // namespace indentlab::gui

Q_DECLARE_METATYPE(indentlab::Event)
