#pragma once
/// @file friction.hpp
/// Coulomb friction at one contact node of the SBP closure: the trial-stick
/// predictor and the return to the friction cone (docs/friction.md, the rule
/// and its energy argument). Internal header; no state, no geometry.
///
/// At a surface node of mass m the free update (no traction) gives u_free,
/// v_free at level n+1; the punch face is at f. The normal reaction moves
/// the node by g_n = f - v_free >= 0 (sigma_yy = -(h/2) g_n / dt^2, the
/// pressure p = (h/2) g_n / dt^2); a shear traction tau (on the solid, along
/// +x) moves it by g_t = (2/h) tau dt^2, with the same factor, since the
/// node's mass over its surface area is h/2 in both geometries. So the cone
/// |tau| <= mu p is |g_t| <= mu g_n, in displacements, whatever the mass.

#include <cmath>

namespace indentlab::contact {

/// A contact node's tangential state after the step.
enum class Tangential : unsigned char { Stick, Slip };

/// The tangential correction of one node in contact.
struct CoulombStep {
  Tangential state = Tangential::Stick;
  /// Slip: u^{n+1} - u_free (the shear's displacement, |.| = mu g_n).
  /// Stick: unused; u^{n+1} = u^n + (the punch's tangential displacement),
  /// set exactly by the caller.
  double correction = 0.0;
};

/// Coulomb's law at a node that was in contact at level n.
/// @param slip_free  the relative tangential motion of surface and punch over
///                   the step without shear: (u_free - u^n) - U dt, in d,
///                   i.e. dt times the relative tangential velocity the free
///                   update would give (U: the punch's tangential speed).
/// @param normal_gap g_n = f - v_free >= 0 (d), the normal reaction's displacement.
/// @param mu         the friction coefficient, >= 0.
/// Trial stick needs the correction -slip_free (no relative motion). If
/// |slip_free| <= mu g_n the node sticks; otherwise the shear is held on the
/// cone, correction = -mu g_n sign(slip_free), and the node slips by
/// slip_free + correction, of the sign of slip_free: against the shear.
/// Work of the shear over the slip: -mu g_n |slip| (m / dt^2) <= 0, the
/// dissipation mu p |slip velocity| per unit area.
inline CoulombStep coulomb_step(double slip_free, double normal_gap, double mu) {
  const double bound = mu * normal_gap;
  if (std::abs(slip_free) <= bound) return {Tangential::Stick, -slip_free};
  return {Tangential::Slip, slip_free > 0.0 ? -bound : bound};
}

} // namespace indentlab::contact
