#pragma once
/// @file axisym_impact_case.hpp
/// The Hertz impact scenes shared by test_axisym_impact.cpp (quick) and
/// test_axisym_impact_slow.cpp (slow).

#include <gtest/gtest.h>

#include <cmath>

#include "indentlab/analytic_axisym.hpp"
#include "indentlab/simulation.hpp"

namespace indentlab::testing {

constexpr double kKappa = 0.3;

// A paraboloid h = r^2/(2R) (or the exact cap) of mass m striking at V0, set
// so that Hertz's theory gives a_max = 1 and t_c = 1/eps: eps = a_max/(c1 t_c)
// is the quasi-static parameter (waves cross the contact in a fraction eps of
// the contact time). In linear elasticity R only scales the amplitude
// (delta_max = 1/R, V0 = 2.9432 eps/R, m = 16 E* a_max / (15 (2.9432 eps)^2)).
// The domain, width and depth t_c/2 + 1.5 a_max, fixed: the first reflection
// returns to the contact after t_c.
struct HertzCase {
  Scene scene;
  analytic::HertzImpact hertz;
  double R, m, V0;
};

inline HertzCase hertz_case(double eps, int cells, ContactKind contact = ContactKind::Smooth,
                            PunchShape shape = PunchShape::Parabola) {
  HertzCase c;
  c.R = 10.0;
  const double a_max = 1.0, tc = a_max / eps, delta = a_max * a_max / c.R;
  c.V0 = analytic::hertz_time_constant() * delta / tc;
  c.m =
      16.0 * analytic::contact_modulus(kKappa) * std::sqrt(c.R) * std::pow(delta, 2.5) / (15.0 * c.V0 * c.V0);
  Scene& s = c.scene;
  s.geometry = Geometry::Axisymmetric;
  s.material.kappa = kKappa;
  s.contact = contact;
  s.punch.shape = shape;
  s.punch.b = 1.0 / (2.0 * c.R);
  s.punch.radius = c.R;
  s.motion.kind = MotionKind::Impact;
  s.motion.mass = c.m;
  s.motion.V0 = c.V0;
  s.motion.force = 0.0;
  s.boundary.far = FarBoundary::Fixed;
  s.scheme.threads = 1;
  s.grid.dx = a_max / cells;
  s.grid.width = s.grid.depth = 0.5 * tc + 1.5 * a_max + 6 * s.grid.dx;
  s.time.t_end = 1.1 * tc;
  s.grid.courant = 0.5;
  c.hertz = analytic::hertz_impact(kKappa, c.R, c.m, c.V0);
  return c;
}

struct Measured {
  double delta, F, tc, radiated;
};

// Runs to separation: maximum approach and force, contact time (the load's
// time of the first zero load after contact), radiated fraction 1 - e^2.
inline Measured run_to_separation(const HertzCase& c) {
  Simulation sim(c.scene);
  Measured r{0, 0, -1, 0};
  bool touched = false;
  while (!sim.finished() && r.tc < 0) {
    sim.step();
    r.delta = std::max(r.delta, sim.penetration());
    r.F = std::max(r.F, sim.load());
    if (sim.load() > 0) {
      touched = true;
    } else if (touched) {
      r.tc = sim.stress_time();
      const double e = -sim.punch_velocity() / c.V0;
      r.radiated = 1.0 - e * e;
    }
  }
  EXPECT_GT(r.tc, 0.0) << "no separation before t_end";
  return r;
}

} // namespace indentlab::testing
