#pragma once
/// @file engine_setup.hpp
/// The engine's construction: storage, surface state, the geometry's column
/// coefficients, threads and the first active region. Included by the
/// engine's instantiations (step/engine_plane.cpp, step/engine_axisym.cpp).

#include <algorithm>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "grid/active_region.hpp"
#include "step/engine.hpp"

namespace indentlab {

template <typename Real, typename Geometry>
Engine<Real, Geometry>::Engine(const Scene& s) : Simulation::Impl(s) {
  nx = s.nx();
  ny = s.ny();
  h = s.grid.dx;
  steps = s.steps();
  dt = s.dt();
  kappa = s.material.kappa;
  lambda = 1.0 - 2.0 * kappa;
  levels = grid::FieldLevels<Real>(nx, ny); // rows on cache lines (grid/field_levels.hpp)
  surface.sigma_yy.assign(nx, 0.0);
  surface.v.assign(nx, 0.0);
  surface.u.assign(nx, 0.0);
  surface.sigma_xy.assign(nx, 0.0);
  surface.stick.assign(nx, 0);
  profile.resize(nx);
  for (int i = 0; i < nx; ++i)
    profile[i] = punch.profile((i + i_origin) * h);
  in_contact.assign(nx, 0);
  u_frozen.assign(nx, 0.0);
  react_v.assign(nx, 0.0);
  react_u.assign(nx, 0.0);
  damping = scene.boundary.far == FarBoundary::Absorbing
                ? damping::Layer<Real>::absorbing(nx, ny, scene.boundary.layer_cells, dt, h, sliding)
                : damping::Layer<Real>::none(nx, ny);
  undamped = damping::Layer<Real>::none(nx, ny);
  // The geometry's weights: the load's surface areas, the columns' mass
  // weights, the cell volume, and its per-column coefficients.
  surface_area.resize(nx);
  column_weight.resize(nx);
  for (int i = 0; i < nx; ++i) {
    column_weight[i] = Geometry::column_weight(i);
    surface_area[i] = Geometry::surface_area(i, h);
  }
  cell_volume = Geometry::cell_volume(h);
  mirror = Geometry::mirror;
  columns = typename Geometry::template Columns<Real>(nx, levels.stride, dt, h, kappa);
#ifdef _OPENMP
  threads = s.scheme.threads > 0 ? s.scheme.threads : omp_get_max_threads();
#else
  threads = 1;
#endif
  ia = ja = 0;
  grow_active_region(-dt, 0.0);
  if (ia == 0) ia = std::min(nx, grid::kActiveMargin);
  if (ja == 0) ja = std::min(ny, grid::kActiveMargin);
}

} // namespace indentlab
