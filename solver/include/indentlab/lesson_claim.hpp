#pragma once
/// @file lesson_claim.hpp
/// One claim of a preset's lesson as data (docs/lessons.md): the regime it
/// names, a number it quotes with its tolerance, or an event it promises.
/// The scene reader checks the form (scene.hpp: the "claims" key); lesson.hpp
/// checks a claim against a scene and its run.

#include <optional>
#include <string>
#include <vector>

namespace indentlab {

enum class ClaimKind {
  Regime, ///< the regime of the run's contact-edge speed (RunSummary::contact_speed)
  Value,  ///< a number of the run or of the scene's analytic reference
  Event   ///< an event of the run (events.hpp), present or absent, at a time
};

/// A claim. In a scene file, one object with exactly one of the keys
/// "regime", "quantity", "event":
///   {"regime": "transonic (c2..c1)"}
///   {"quantity": "contact_speed", "value": 0.7265, "tolerance": 0.0005}
///   {"event": "edge_crosses_cR", "value": 0.537, "tolerance": 0.005}
///   {"event": "edge_crosses_c1", "absent": true}
struct LessonClaim {
  ClaimKind kind = ClaimKind::Value;
  /// Regime: "sub-Rayleigh", "transonic", "transonic (cR..c2)",
  /// "transonic (c2..c1)" or "supersonic" (diagnostics.hpp's names).
  std::string regime;
  /// Value: one of claim_quantities() (lesson.hpp).
  std::string quantity;
  /// Event: an EventKind's name (to_string(EventKind): "edge_crosses_cR").
  std::string event;
  /// Value: the number quoted (in the quantity's units, section 2). Event:
  /// its time (d/c1), or none when only its presence is claimed.
  std::optional<double> value;
  /// Absolute tolerance of value (same units); > 0 whenever value is given.
  double tolerance = 0;
  /// Event: the lesson promises that it does not happen before t_end.
  bool absent = false;
};

/// The quantities a Value claim may name, in order: contact_speed (alpha/c1
/// over the run's second half), contact_speed_reference ((19), (P) or
/// alpha0, from the scene alone), edge_end (sub-grid X at t_end), max_edge
/// and max_edge_time (the largest sub-grid X and its time), load_end,
/// max_load, max_penetration, contact_time, restitution,
/// energy_radiated_fraction (runner.hpp's RunSummary).
const std::vector<std::string>& claim_quantity_names();
/// The regimes a Regime claim may name.
const std::vector<std::string>& claim_regime_names();
/// The events an Event claim may name (to_string(EventKind) of each kind).
const std::vector<std::string>& claim_event_names();

} // namespace indentlab
