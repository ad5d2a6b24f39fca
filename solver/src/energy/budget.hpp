#pragma once
/// @file budget.hpp
/// The energy budget of the SBP closure (docs/impact.md). Included by the
/// engine's instantiations.

#include <algorithm>

#include "step/engine.hpp"

namespace indentlab {

// Energy budget of the SBP closure (docs/impact.md). The leapfrog energy
// E^{n+1/2} = 1/2 |(w^{n+1}-w^n)/dt|_M^2 + 1/2 a(w^{n+1}, w^n) changes by
// the work of the nodal forces R^n over (w^{n+1} - w^{n-1})/2, and the
// damping layer's force -M g (w^{n+1}-w^{n-1})/(2 dt) takes
// M gamma (w^{n+1}-w^{n-1})^2 / (2 dt^2), gamma = g dt/2. Needs w^{n-1} in
// the layer and on the surface row, which the sweep overwrites: saved here.
template <typename Real, typename Geometry> void Engine<Real, Geometry>::save_old_levels() {
  old_surface_u.resize(static_cast<size_t>(ia));
  old_surface_v.resize(static_cast<size_t>(ia));
  for (int i = 0; i < ia; ++i) {
    old_surface_u[i] = levels.u_prev[levels.at(i, 0)];
    old_surface_v[i] = levels.v_prev[levels.at(i, 0)];
  }
  old_layer.clear();
  for_layer_cells([&](int i, int j) {
    old_layer.push_back(levels.u_prev[levels.at(i, j)]);
    old_layer.push_back(levels.v_prev[levels.at(i, j)]);
  });
}

// Cells of the active region inside the damping layer, in a fixed order
// (a row's left end first: the whole-width plane has one).
template <typename Real, typename Geometry>
template <typename Fn>
void Engine<Real, Geometry>::for_layer_cells(Fn&& fn) const {
  const int i_layer = nx - damping.cells;
  for (int j = 0; j < ja; ++j) {
    const bool bottom = j >= damping.first_bottom_row;
    const int left = bottom ? 0 : std::min(damping.left_cells, std::max(0, i_layer));
    for (int i = 0; i < std::min(left, ia); ++i)
      fn(i, j);
    for (int i = bottom ? 0 : std::max(left, i_layer); i < ia; ++i)
      fn(i, j);
  }
}

// Step by step (advance()): level n+1 in u_prev (the sweep and the contact
// done), n in u_now, n-1 as save_old_levels kept it. Cell k of
// for_layer_cells, at (i, j).
template <typename Real, typename Geometry> struct Engine<Real, Geometry>::StepLevels {
  const Engine& e;
  void layer_change(size_t k, int i, int j, double* du, double* dv) const {
    *du = static_cast<double>(e.levels.u_prev[e.levels.at(i, j)]) - e.old_layer[2 * k];
    *dv = static_cast<double>(e.levels.v_prev[e.levels.at(i, j)]) - e.old_layer[2 * k + 1];
  }
  double u_next(int i) const { return e.levels.u_prev[e.levels.at(i, 0)]; }
  double v_next(int i) const { return e.levels.v_prev[e.levels.at(i, 0)]; }
  double u_now(int i) const { return e.levels.u_now[e.levels.at(i, 0)]; }
  double u_old(int i) const { return e.old_surface_u[i]; }
  double v_old(int i) const { return e.old_surface_v[i]; }
};

// The step n -> n+1's terms, in one order whatever reads the levels: the
// layer's cells in for_layer_cells order, then the nodes in contact from
// i = 0 (the reactions react_u, react_v and in_contact of level n+1 set).
template <typename Real, typename Geometry>
template <typename Levels>
void Engine<Real, Geometry>::account_energy(double p_next, const Levels& at) {
  const double inv_dt2 = 1.0 / (dt * dt);
  // The layer's cells (none without a layer: absorbed gains +0).
  size_t k = 0;
  double sum = 0;
  for_layer_cells([&](int i, int j) {
    const double g = damping.gx[i] + (j >= damping.first_bottom_row ? damping.gy[j] : 0.0);
    const double w = mass_weight(i, j);
    double du = 0, dv = 0;
    at.layer_change(k++, i, j, &du, &dv);
    sum += w * g * (du * du + dv * dv);
  });
  absorbed += 0.5 * cell_volume * inv_dt2 * sum;
  if (!contact_enabled) return;
  // Work of the reactions on the solid, and of the punch's motion against
  // them: the face at node i moves by f_i^{n+1} - f_i^{n-1}, which is
  // p^{n+1} - p^{n-1} unless the punch slides (sliding_face_change).
  // A sliding punch also does the tangential work R_t (x_p^{n+1} - x_p^{n-1}) / 2
  // (sliding_shift): under friction it goes with the shear's work on the
  // solid into friction_loss (account_friction), otherwise into the balance
  // of the contact constraint.
  const double dp = p_next - p_before;
  double on_solid = 0, by_punch = 0, tangential_by_punch = 0;
  for (int i = 0; i < ia; ++i) {
    if (!in_contact[i]) continue;
    if (friction) {
      account_friction(i, at);
      on_solid += 0.5 * react_v[i] * (at.v_next(i) - at.v_old(i));
    } else {
      on_solid +=
          0.5 * (react_v[i] * (at.v_next(i) - at.v_old(i)) + react_u[i] * (at.u_next(i) - at.u_old(i)));
    }
    if (!sliding) {
      by_punch += 0.5 * react_v[i] * dp;
    } else {
      const double face = 0.5 * react_v[i] * sliding_face_change(i, dp),
                   shift = 0.5 * react_u[i] * sliding_shift();
      by_punch += friction ? face : face + shift;
      if (friction) tangential_by_punch += shift;
      sliding_work += face - 0.5 * react_v[i] * dp + shift;
    }
  }
  punch_work += by_punch + tangential_by_punch;
  contact_loss += by_punch - on_solid;
}

// Friction (docs/friction.md): the shear's work on the solid over the
// leapfrog's centred displacement, R_t (u^{n+1} - u^{n-1}) / 2, is taken
// from it, and a sliding punch's tangential work, R_t (x_p^{n+1} - x_p^{n-1}) / 2,
// added (so that friction_loss stays what the shear takes between punch and
// solid, which tends to the dissipation); the rule's own dissipation is
// -R_t (u^{n+1} - u^n - (x_p^{n+1} - x_p^n)) = mu R_n |slip| at a slipping
// node and 0 at a sticking one (its slip is exactly zero).
template <typename Real, typename Geometry>
template <typename Levels>
void Engine<Real, Geometry>::account_friction(int i, const Levels& at) {
  const double u_next = at.u_next(i), u_now = at.u_now(i);
  friction_loss -= 0.5 * react_u[i] * (u_next - at.u_old(i));
  if (sliding) friction_loss += 0.5 * react_u[i] * sliding_shift();
  friction_dissipation -= react_u[i] * ((u_next - u_now) - sliding_step());
}

} // namespace indentlab
