#pragma once
/// @file axisym_slow_scene.hpp
/// The slow-limit press of a cone or an exact spherical cap in r-z, shared by
/// tests/test_axisym_validation.cpp and bench_axisym (docs/axisymmetric.md,
/// "Slow limit"). No GoogleTest here, so that the benchmark can include it.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "indentlab/analytic.hpp"
#include "indentlab/analytic_axisym.hpp"
#include "indentlab/simulation.hpp"

namespace indentlab::testing {

/// Deviations sim / quasi-static theory - 1 of the contact radius (sub-grid
/// edge) and of the load, each averaged over every step while the reference
/// radius is in [0.75, 1] of its final value (the edge crosses a quarter of
/// the contact radius: 2, 4, 8 cells at 8, 16, 32 cells, so the average runs
/// over every position of the edge inside a cell), and the values at the end.
struct SlowDeviation {
  double a_mean, F_mean, a_end, F_end;
};

/// Press a cone (Sneddon) or the exact cap (Sneddon/Segedin) at V/c1 = 1e-3
/// until the reference contact radius is 1 = `cells` cells, with the edge
/// speed da/dt = `ratio` cR there (tan_theta or R set from it; the cone's edge
/// speed is constant, the cap's falls like 1/a). Fixed sides beyond c1 t_end:
/// no reflection reaches the contact. a is compared at the penetration, F at
/// the load's time (stress_time(), one step back for the SBP closure).
inline SlowDeviation slow_press(bool sphere, double ratio, int cells, double kappa = 0.3) {
  const double cR = analytic::rayleigh_speed(kappa), c = ratio * cR, V = 1e-3, a_end = 1.0;
  Scene s;
  s.geometry = Geometry::Axisymmetric;
  s.material.kappa = kappa;
  s.contact = ContactKind::Smooth;
  s.boundary.far = FarBoundary::Fixed;
  s.scheme.threads = 1;
  double t_end;
  if (sphere) { // Hertz: a^2 = R delta, a' = R V / (2 a)
    s.punch.shape = PunchShape::Sphere;
    s.punch.radius = 2.0 * a_end * c / V;
    t_end = a_end * a_end / s.punch.radius / V;
  } else { // Sneddon: a = 2 V t / (pi tan_theta)
    s.punch.shape = PunchShape::Cone;
    s.punch.tan_theta = 2.0 * V / (std::numbers::pi * c);
    t_end = a_end / c;
  }
  s.motion.V = V;
  s.grid.dx = a_end / cells;
  s.grid.width = t_end + 2.0 * a_end + 6 * s.grid.dx;
  s.grid.depth = t_end + 6 * s.grid.dx;
  s.time.t_end = t_end;
  s.grid.courant = 0.5;
  Simulation sim(s);
  auto reference = [&](double p) {
    return sphere ? analytic::sphere_cap(kappa, s.punch.radius, p)
                  : analytic::sneddon_cone(kappa, s.punch.tan_theta, p);
  };
  double sum_a = 0, sum_F = 0, a_dev = 0, F_dev = 0;
  int n = 0;
  while (!sim.finished()) {
    sim.step();
    const double a_ref = reference(sim.penetration()).a;
    if (a_ref < 0.75 * a_end) continue;
    a_dev = sim.edge_subgrid() / a_ref - 1.0;
    F_dev = sim.load() / reference(V * sim.stress_time()).F - 1.0;
    sum_a += a_dev;
    sum_F += F_dev;
    ++n;
  }
  n = std::max(n, 1);
  return {sum_a / n, sum_F / n, a_dev, F_dev};
}

} // namespace indentlab::testing
