/// @file summary.cpp
/// A run's final figures from its recorded series (RunRecorder::summary,
/// runner.hpp): contact speed and its reference, regime, events, and the
/// receding contact and impact figures.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "indentlab/analytic.hpp"
#include "indentlab/diagnostics.hpp"
#include "indentlab/punch.hpp"
#include "indentlab/runner.hpp"

namespace indentlab {

// Receding contact and impact figures (docs/impact.md).
void RunRecorder::impact_summary(const Simulation& sim, RunSummary& r) const {
  const Scene& s = sim.scene();
  for (size_t k = 0; k < P_.size(); ++k) {
    r.max_load = std::max(r.max_load, P_[k]);
    r.max_penetration = std::max(r.max_penetration, p_[k]);
  }
  // Contact ends at the first load of zero after a positive one.
  std::optional<size_t> sep;
  bool touched = false;
  for (size_t k = 0; k < P_.size() && !sep; ++k) {
    if (P_[k] > 0.0)
      touched = true;
    else if (touched)
      sep = k;
  }
  if (sep) r.contact_time = t_[*sep] - load_lag_;
  if (s.motion.kind != MotionKind::Impact) return;
  const double M = s.motion.mass, V0 = s.motion.V0, F = s.motion.force;
  if (sep) {
    const double V = V_[*sep];
    r.rebound_speed = -V;
    r.restitution = -V / V0;
    const double put_in = 0.5 * M * V0 * V0 + F * p_[*sep];
    r.energy_radiated_fraction = 1.0 - 0.5 * M * V * V / put_in;
  }
  const Simulation::EnergyBudget b = sim.energy_budget();
  if (b.available) {
    const double put_in = b.initial_kinetic + b.force_work + b.sliding_work;
    r.energy_balance_error =
        (b.elastic + b.absorbed + b.contact_loss + b.friction_loss + b.punch_kinetic - put_in) / put_in;
    r.energy_contact_loss = b.contact_loss / put_in;
    r.energy_absorbed = b.absorbed / put_in;
  }
}

RunSummary RunRecorder::summary(const Simulation& sim, double wall_seconds) const {
  const Scene& s = sim.scene();
  RunSummary r;
  const double t_from = 0.5 * sim.time();
  r.contact_speed = fit_slope(t_, X_, t_from);
  r.contact_speed_grid = fit_slope(t_, Xg_, t_from);
  if (load_fit_applies(s)) {
    // Subsonic wedge: P = pi A alpha t (docs/method.md section 4.2).
    const double A = analytic::wedge_stress_amplitude(s.material.kappa, s.punch.tan_theta);
    r.contact_speed_load = fit_slope(t_, P_, t_from) / (std::numbers::pi * A);
  }
  r.contact_speed_reference = reference_contact_speed(s);
  r.reference_source = reference_contact_speed_source(s);
  const Regime regime =
      classify_speed(std::isfinite(r.contact_speed) ? r.contact_speed : 0.0, s.material.kappa);
  r.regime = regime_name(regime);
  r.regime_detail = regime_detail(regime);
  r.cR = analytic::rayleigh_speed(s.material.kappa);
  r.c2 = std::sqrt(s.material.kappa);
  r.edge = sim.edge_grid();
  r.edge_subgrid = sim.edge_subgrid();
  r.load = sim.load();
  r.t_end = sim.time();
  r.steps = sim.step_index();
  r.nx = sim.nx();
  r.ny = sim.ny();
  r.dx = sim.h();
  r.dt = sim.dt();
  r.wall_seconds = wall_seconds;
  r.cell_updates_per_second = wall_seconds > 0 ? sim.cell_updates() / wall_seconds : 0.0;
  r.complete = sim.finished();
  r.scheme = to_string(s.scheme.surface);
  r.precision = to_string(s.scheme.precision);
  r.output = writer_ ? path_ : "";
  r.receivers = receivers_.positions();
  r.arrivals = receivers_.arrivals();
  ContactHistory punch{t_, p_, {}, P_};
  punch.t_P.reserve(t_.size());
  for (const double t : t_)
    punch.t_P.push_back(t - load_lag_);
  for (const Event& e : run_events(s, t_, X_, &punch, friction_ ? &C_ : nullptr))
    if (e.t <= sim.time()) r.events.push_back(e);
  impact_summary(sim, r);
  if (s.sliding()) sliding_summary(sim, r);
  return r;
}

// The sliding punch (docs/sliding.md): its speed's regime, where it is and
// its contact; the energy identity of the budget, elastic + absorbed +
// contact_loss + friction_loss = punch_work (no punch kinetic energy: the
// motion is prescribed, or for an impact the identity above).
void RunRecorder::sliding_summary(const Simulation& sim, RunSummary& r) const {
  const Scene& s = sim.scene();
  // A table of U(t): the speed it ends at.
  r.sliding_speed = Punch(s).sliding_speed(s.time.t_end);
  const Regime regime = classify_speed(*r.sliding_speed, s.material.kappa);
  r.sliding_regime = regime_name(regime);
  r.sliding_regime_detail = regime_detail(regime);
  r.punch_position = sim.punch_position();
  r.contact_left = sim.contact_left();
  r.contact_right = sim.contact_right();
  if (s.contact == ContactKind::Friction) {
    r.sliding_friction = true;
    if (std::isfinite(sim.stick_left())) {
      r.stick_left = sim.stick_left();
      r.stick_right = sim.stick_right();
    }
  }
  const Simulation::EnergyBudget b = sim.energy_budget();
  if (b.available && s.motion.kind != MotionKind::Impact && b.punch_work != 0.0) {
    // friction_loss: the shear's work on the solid (0 for smooth contact).
    r.energy_balance_error =
        (b.elastic + b.absorbed + b.contact_loss + b.friction_loss - b.punch_work) / b.punch_work;
    r.energy_contact_loss = b.contact_loss / b.punch_work;
    r.energy_absorbed = b.absorbed / b.punch_work;
  }
}

} // namespace indentlab
