#pragma once
/// @file friction_node.hpp
/// Coulomb friction at one node of the nodal contact (contact/nodal.hpp,
/// the law in contact/friction.hpp, docs/friction.md). Included by the
/// engine's instantiations.

#include "contact/friction.hpp"
#include "step/engine.hpp"

namespace indentlab {

// Node i is in contact at level n+1, its normal reaction applied (v0 = f,
// normal_gap = f - v_free >= 0); u0 holds its free update u_free, u_now
// is its u^n. A node that was in contact at level n sticks or slips by
// contact::coulomb_step (trial stick: u^{n+1} = u^n plus the punch's
// tangential displacement over the step, x_p^{n+1} - x_p^n, zero unless it
// slides: docs/sliding.md); one that
// enters contact in this step carries no shear in it, as under adhesive
// contact (the adhesive law freezes u0 from that level on). The shear
// traction sigma_xy = -(h/2) (u^{n+1} - u_free) / dt^2, at the time of sigma_yy.
// punch_step: x_p^{n+1} - x_p^n.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::friction_node(int i, Real& u0, double u_now, double normal_gap,
                                           double punch_step) {
  const double u_free = u0;
  if (!in_contact[i]) {
    surface.sigma_xy[i] = 0.0;
    surface.stick[i] = 0;
    return;
  }
  const contact::CoulombStep c =
      contact::coulomb_step((u_free - u_now) - punch_step, normal_gap, scene.friction.mu);
  const bool stick = c.state == contact::Tangential::Stick;
  u0 = stick ? static_cast<Real>(u_now + punch_step) : static_cast<Real>(u_free + c.correction);
  surface.stick[i] = stick ? 1 : 0;
  surface.sigma_xy[i] = -0.5 * h / (dt * dt) * (static_cast<double>(u0) - u_free);
}

} // namespace indentlab
