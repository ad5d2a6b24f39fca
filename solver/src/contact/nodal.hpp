#pragma once
/// @file nodal.hpp
/// Nodal contact of the SBP closure (docs/method.md section 4), with the
/// impacting punch (docs/impact.md). Included by the engine's instantiations.

#include <sstream>

#include "contact/impact.hpp"
#include "indentlab/error.hpp"
#include "step/engine.hpp"

namespace indentlab {

// Nodal contact (section 4): where the free update would put the surface
// above the punch face, v0 = f and the reaction gives
// sigma_yy = -(h/2)(f - v_free)/dt^2 <= 0; conditions (a) and (b) hold
// node by node, whether the contact grows or recedes. Adhesive contact
// also freezes u0 while the node is in contact; friction holds it by
// Coulomb's law (contact/friction_node.hpp); a node whose reaction would
// be tensile is released (docs/impact.md).
// p_in: the prescribed p^{n+1}, or for an impact the free flight q_free:
// then the punch and the nodes are solved together (impact.hpp),
//   p^{n+1} = q_free - dt^2 P^n / M,  P^n = sum of the nodal reactions,
// and p^{n+1} is returned (the prescribed p otherwise).
template <typename Real, typename Geometry> double Engine<Real, Geometry>::contact_nodal(double p_in) {
  double p = p_in;
  if (impact) {
    cand_s.clear();
    cand_c.clear();
    for (int i = 0; i < ia; ++i) {
      const double si = profile[i] + static_cast<double>(levels.v_prev[levels.at(i, 0)]);
      if (si < p_in) {
        cand_s.push_back(si);
        cand_c.push_back(surface_area[i] / h); // m_i / (h^2/2), m_i = area_i h/2
      }
    }
    p = detail::solve_coupled_contact(p_in, 0.5 * h * h / dyn.mass(), cand_s, cand_c);
  }
  // Nodes i >= ia are at rest, out of contact, with zero stress (ia only grows).
  const PunchLevel at{profile.data(), x_punch, sliding_step()};
  contact_columns(p, at, 0, ia, levels.u_prev.data() + levels.at(0, 0),
                  levels.v_prev.data() + levels.at(0, 0), levels.u_now.data() + levels.at(0, 0));
  if (!impact) return p;
  update_load();
  return dyn.next(load);
}

// The nodal contact of nodes [i0, i1) at penetration p, the punch placed
// at `at`: u0, v0 point at row 0 (column 0) of the new level (the free
// update, overwritten where the node touches), u_old at row 0 of the level
// before (friction's u^n). Local per node: the blocked pass (step/blocked.hpp)
// calls it on each tile's columns, with the same operations on the same
// values as contact_nodal.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::contact_columns(double p, const PunchLevel& at, int i0, int i1, Real* u0,
                                             Real* v0, const Real* u_old) {
  const double inv_dt2 = 1.0 / (dt * dt);
  const double react = -0.5 * h * inv_dt2;
  const bool adhesive = scene.contact == ContactKind::Adhesive;
  for (int i = i0; i < i1; ++i) {
    const double f = p - at.profile[i];
    const double v_free = v0[i];
    if (v_free < f) {
      surface.sigma_yy[i] = react * (f - v_free);
      v0[i] = static_cast<Real>(f);
      double u_free = u0[i];
      if (adhesive) {
        // u - x_p is frozen: the node moves with the punch (x_p = 0 unless it slides).
        if (!in_contact[i]) u_frozen[i] = static_cast<double>(u0[i]) - at.x_punch;
        u0[i] = static_cast<Real>(u_frozen[i] + at.x_punch);
      } else if (friction) {
        friction_node(i, u0[i], u_old[i], f - v_free, at.shift);
      }
      if (track_energy) {
        // Nodal forces with the mass m_i of the energy's weights (row 0: 1/2).
        const double m = cell_volume * mass_weight(i, 0);
        react_v[i] = m * (static_cast<double>(v0[i]) - v_free) * inv_dt2;
        react_u[i] = m * (static_cast<double>(u0[i]) - u_free) * inv_dt2;
      }
      in_contact[i] = 1;
    } else {
      surface.sigma_yy[i] = 0.0;
      if (friction) {
        surface.sigma_xy[i] = 0.0;
        surface.stick[i] = 0;
      }
      in_contact[i] = 0;
      if (track_energy) react_v[i] = react_u[i] = 0.0;
    }
  }
}

// The impacting punch's contact region must stay clear of the damping layer
// (validation cannot know p(t) in advance; free flight bounds it).
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::check_impact_domain(double p_bound, double t_new) const {
  const double layer_width =
      scene.boundary.far == FarBoundary::Absorbing ? scene.boundary.layer_cells * h : 0.0;
  const double room = scene.grid.width - layer_width - 4.0 * h;
  if (scene.punch.shape == PunchShape::Sphere && !(p_bound < scene.punch.radius)) {
    std::ostringstream os;
    os << "punch.radius = " << scene.punch.radius << ": at t = " << t_new
       << " the impacting sphere can reach the penetration p = " << p_bound
       << ", beyond its radius; enlarge punch.radius or lower motion.V0";
    throw RunError(os.str());
  }
  const double x0 = punch.edge_at(p_bound) + punch.position(t_new); // sliding: carried to x_p
  if (!(x0 <= room)) {
    std::ostringstream os;
    os << "grid.width = " << scene.grid.width << ": at t = " << t_new
       << " the impacting punch's contact region can reach x = " << x0
       << " (where h(x) = p), beyond the domain less the damping layer and 4 cells (x = " << room
       << "); enlarge grid.width";
    throw RunError(os.str());
  }
}

} // namespace indentlab
