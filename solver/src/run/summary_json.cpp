/// @file summary_json.cpp
/// A run's summary as JSON (runner.hpp): the batch runner's --summary and
/// the run file's summary attribute.

#include <optional>

#include <nlohmann/json.hpp>

#include "indentlab/events.hpp"
#include "indentlab/runner.hpp"

namespace indentlab {

namespace {

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

} // namespace

nlohmann::json summary_to_json(const RunSummary& s) {
  nlohmann::json j;
  j["contact_speed"] = s.contact_speed;
  j["contact_speed_reference"] = optional_json(s.contact_speed_reference);
  j["contact_speed_reference_source"] =
      s.reference_source.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.reference_source);
  j["contact_speed_error"] =
      s.contact_speed_reference
          ? nlohmann::json((s.contact_speed - *s.contact_speed_reference) / *s.contact_speed_reference)
          : nlohmann::json(nullptr);
  j["contact_speed_grid"] = s.contact_speed_grid;
  j["contact_speed_load"] = optional_json(s.contact_speed_load);
  j["regime"] = s.regime;
  j["regime_detail"] = s.regime_detail;
  j["rayleigh_speed"] = s.cR;
  j["shear_speed"] = s.c2;
  j["edge"] = s.edge;
  j["edge_subgrid"] = s.edge_subgrid;
  j["load"] = s.load;
  j["t_end"] = s.t_end;
  j["steps"] = s.steps;
  j["nx"] = s.nx;
  j["ny"] = s.ny;
  j["dx"] = s.dx;
  j["dt"] = s.dt;
  j["wall_seconds"] = s.wall_seconds;
  j["setup_seconds"] = s.setup_seconds;
  j["cell_updates_per_second"] = s.cell_updates_per_second;
  j["complete"] = s.complete;
  j["scheme"] = s.scheme;
  j["precision"] = s.precision;
  if (!s.precision_choice.empty()) j["precision_choice"] = s.precision_choice;
  j["warnings"] = s.warnings;
  j["output"] = s.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.output);
  nlohmann::json rec = nlohmann::json::array();
  for (std::size_t k = 0; k < s.receivers.size(); ++k) {
    nlohmann::json r;
    r["x"] = s.receivers[k].first;
    r["y"] = s.receivers[k].second;
    if (k < s.arrivals.size()) {
      r["arrival_P"] = s.arrivals[k].p;
      r["arrival_S"] = s.arrivals[k].s;
      r["arrival_R"] = s.arrivals[k].rayleigh;
    }
    rec.push_back(r);
  }
  j["receivers"] = rec;
  nlohmann::json ev = nlohmann::json::array();
  for (const Event& e : s.events)
    ev.push_back({{"kind", to_string(e.kind)}, {"t", e.t}, {"label", e.label}});
  j["events"] = ev;
  j["max_load"] = s.max_load;
  j["max_penetration"] = s.max_penetration;
  j["contact_time"] = optional_json(s.contact_time);
  j["rebound_speed"] = optional_json(s.rebound_speed);
  j["restitution"] = optional_json(s.restitution);
  j["energy_radiated_fraction"] = optional_json(s.energy_radiated_fraction);
  j["energy_balance_error"] = optional_json(s.energy_balance_error);
  j["energy_contact_loss"] = optional_json(s.energy_contact_loss);
  j["energy_absorbed"] = optional_json(s.energy_absorbed);
  // Only a sliding run has these keys (docs/sliding.md).
  if (s.sliding_speed) {
    j["sliding_speed"] = *s.sliding_speed;
    j["sliding_regime"] = s.sliding_regime;
    j["sliding_regime_detail"] = s.sliding_regime_detail;
    j["punch_position"] = s.punch_position;
    j["contact_left"] = s.contact_left;
    j["contact_right"] = s.contact_right;
    if (s.sliding_friction) {
      j["stick_left"] = optional_json(s.stick_left);
      j["stick_right"] = optional_json(s.stick_right);
    }
  }
  return j;
}

} // namespace indentlab
