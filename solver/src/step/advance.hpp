#pragma once
/// @file advance.hpp
/// One step (advance) and the row sweep of a step (advance_rows, sweep_rows). Included by
/// the engine's instantiations.

#include <chrono>
#include <utility>

#include "grid/active_region.hpp"
#include "grid/flush_denormals.hpp"
#include "step/engine.hpp"

namespace indentlab {

template <typename Real, typename Geometry> void Engine<Real, Geometry>::advance() {
  const bool timed = path_timed;
  const double start = timed ? path_seconds() : 0.0;
  advance_step();
  if (timed)
    path_selector.record(PathSelector::Path::StepByStep, static_cast<double>(ia) * static_cast<double>(ja),
                         path_seconds() - start);
}

template <typename Real, typename Geometry> void Engine<Real, Geometry>::advance_step() {
  const double t_new = (step + 1) * dt;
  const bool sbp = scene.scheme.surface == SurfaceScheme::Sbp;
  // Impact: free flight bounds p^{n+1} (the load only holds the punch back);
  // the paper's closure takes the explicit centred step with P^n at t_n.
  const double p_bound = impact ? dyn.predict() : punch.penetration(t_new);
  if (sliding) place_punch(t_new);
  if (impact) check_impact_domain(p_bound, t_new);
  grow_active_region(step * dt, p_bound);
  fill_symmetry_ghosts();
  const bool track = track_energy && sbp;
  if (track) save_old_levels();
  // SBP: the surface row is one more row of the same parallel sweep.
  advance_rows(sbp ? 0 : 1, ja);
  double p_next = impact ? dyn.next(load) : p_bound; // the paper's closure: P^n = P(t_n)
  if (sbp) {
    if (contact_enabled) p_next = contact_nodal(p_bound);
    solves = 1;
  } else if constexpr (Geometry::paper_closure) {
    contact_paper(p_next); // (validation refuses it where the geometry has none)
  }
  if (track) account_energy(p_next, StepLevels{*this});
  // SBP: contact_nodal has set load to P^n, the reaction of this step.
  if (impact) dyn.advance(p_next, load);
  levels.swap_levels();
  ++step;
  // Surface nodes i >= ia are at rest (zero): only the active ones change.
  for (int i = 0; i < ia; ++i) {
    surface.u[i] = static_cast<double>(levels.u_now[levels.at(i, 0)]);
    surface.v[i] = static_cast<double>(levels.v_now[levels.at(i, 0)]);
  }
  finish_step(p_next, field_check_due(step));
}

// The end of a step, the same for advance() and each level of the blocked
// pass (step/blocked.hpp), once the new level's surface state is in place:
// p^{n+1} becomes the current penetration, the divergence check (the whole
// field when check_field), the contact edge and the load, the work count.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::finish_step(double p_next, bool check_field) {
  p_before = p_now;
  p_now = p_next;
  check_finite(check_field);
  if (sliding)
    update_sliding_edges();
  else
    update_edge();
  update_load();
  updates += static_cast<double>(ia) * static_cast<double>(ja);
}

// Rows [j0, j1) of the interior scheme (section 3.1) over the active
// columns [0, ia), from level n (u_now, v_now) over level n-1 (u_prev, v_prev).
template <typename Real, typename Geometry> void Engine<Real, Geometry>::advance_rows(int j0, int j1) {
  sweep_rows(levels.u_now.data(), levels.v_now.data(), levels.u_prev.data(), levels.v_prev.data(), j0, j1, ia,
             damping);
}

// Rows [j0, j1), columns [0, i_end), of the level in (pu, pv) over the older
// level in (qu, qv), with the damping layer or without; row 0, when asked
// for, is the SBP surface row. Reads and writes only the arrays it is given.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::sweep_rows(const Real* pu, const Real* pv, Real* qu, Real* qv, int j0, int j1,
                                        int i_end, const damping::Layer<Real>& d) const {
  const Real C2 = static_cast<Real>((dt / h) * (dt / h));
  const Real cu_y = static_cast<Real>(kappa) * C2;
  const Real cxy = static_cast<Real>(0.25 * (1.0 - kappa)) * C2;
  const int i_undamped = std::min(i_end, nx - d.cells);
  const int bottom = d.first_bottom_row;
  // Threads only pay off above a few hundred microseconds of work a step;
  // below, the fork/join (and spinning workers on a busy machine) cost more.
  const bool parallel = threads > 1 && static_cast<double>(i_end) * (j1 - j0) >= grid::kParallelCells;
  auto advance_row = [&](int j) {
    if (j == 0) {
      surface_row_sbp(pu, pv, qu, qv, 0, i_end, d);
      return;
    }
    const size_t row = levels.at(0, j);
    // The damping layer's left end (the whole-width plane only), the
    // undamped part (no branches, contiguous), then the damping layer.
    const int left = j >= bottom ? 0 : std::min(d.left_cells, i_undamped);
    if (left > 0)
      geometry_row(pu + row, pv + row, qu + row, qv + row, d.keep_x.data(), d.scale_x.data(), 0, left, C2,
                   cu_y, cxy);
    const int split = j >= bottom ? 0 : i_undamped;
    geometry_row(pu + row, pv + row, qu + row, qv + row, nullptr, nullptr, left, split, C2, cu_y, cxy);
    if (split < i_end) {
      const Real* keep = j >= bottom ? &d.keep_bottom[static_cast<size_t>(j - bottom) * nx] : d.keep_x.data();
      const Real* scale =
          j >= bottom ? &d.scale_bottom[static_cast<size_t>(j - bottom) * nx] : d.scale_x.data();
      geometry_row(pu + row, pv + row, qu + row, qv + row, keep, scale, split, i_end, C2, cu_y, cxy);
    }
  };
  // Rows in pairs where the geometry sweeps two at once (r-z: the undamped
  // part of two interior rows in one sweep, geometry_row_pair); each row's
  // values unchanged.
  constexpr int R = Geometry::rows_per_sweep;
  auto advance_group = [&](int j) {
    if constexpr (R == 2) {
      if (j >= 1 && j + 1 < j1 && j + 1 < bottom) {
        const size_t row = levels.at(0, j);
        geometry_row_pair(pu + row, pv + row, qu + row, qv + row, 0, i_undamped, C2, cu_y);
        if (i_undamped < i_end)
          for (int k = 0; k < 2; ++k)
            geometry_row(pu + row + k * levels.stride, pv + row + k * levels.stride,
                         qu + row + k * levels.stride, qv + row + k * levels.stride, d.keep_x.data(),
                         d.scale_x.data(), i_undamped, i_end, C2, cu_y, cxy);
        return;
      }
      advance_row(j);
      if (j + 1 < j1) advance_row(j + 1);
    } else {
      advance_row(j);
    }
  };
  const int groups = (j1 - j0 + R - 1) / R;
  // No OpenMP region when serial (see sweep_waves): the same rows in the same order.
  // Denormals flushed in the rows of both geometries (as in advance_block).
  if (parallel) {
#pragma omp parallel num_threads(threads)
    {
      const grid::FlushDenormals flush(true);
#pragma omp for schedule(static)
      for (int g = 0; g < groups; ++g)
        advance_group(j0 + R * g);
    }
  } else {
    const grid::FlushDenormals flush(true);
    for (int g = 0; g < groups; ++g)
      advance_group(j0 + R * g);
  }
}

} // namespace indentlab
