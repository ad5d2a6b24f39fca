/// @file test_axisym_impact.cpp
/// A sphere with mass striking the half-space in (r, z) (docs/axisymmetric.md,
/// equations in docs/method.md section 6.2): the exact momentum balance, the
/// SBP energy budget, a sphere sinking deeper than its radius. Hertz's impact
/// theory is in test_axisym_impact_slow.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "axisym_impact_case.hpp"
#include "indentlab/error.hpp"
#include "indentlab/simulation.hpp"

using namespace indentlab;
using namespace indentlab::testing;

// Momentum (docs/method.md section 6.2) in r-z: sum F^n dt = m (V0 - V_end) +
// F_push t_end to round-off (the identity of the punch's leapfrog), the load F = -2 pi Int sigma_zz r dr:
// paraboloid and exact cap, smooth and adhesive, with and without a pushing force, through contact and
// (without the force) separation.
TEST(AxisymImpact, MomentumBalanceExact) {
  for (auto shape : {PunchShape::Parabola, PunchShape::Sphere})
    for (auto contact : {ContactKind::Smooth, ContactKind::Adhesive})
      for (double push : {0.0, 0.3}) {
        SCOPED_TRACE(std::string(to_string(shape)) + " " + to_string(contact) + " push " +
                     std::to_string(push));
        HertzCase c = hertz_case(0.04, 8, contact, shape);
        c.scene.motion.force = push * c.hertz.F_max;
        c.scene.time.t_end = 1.2 / 0.04;
        Simulation sim(c.scene);
        double impulse = 0, F_max = 0;
        bool separated = false;
        while (!sim.finished()) {
          sim.step();
          F_max = std::max(F_max, sim.load());
          if (sim.stress_time() < sim.scene().time.t_end - 0.5 * sim.dt()) impulse += sim.load() * sim.dt();
          if (F_max > 0 && sim.load() == 0.0) separated = true;
        }
        const double expected = c.m * (c.V0 - sim.punch_velocity()) + c.scene.motion.force * sim.time();
        // Round-off of a sum over the steps (measured worst 1.5e-13 over 580 steps,
        // 2e-13 of the impulse): a few units of DBL_EPSILON per step.
        const double tol = 2.0 * sim.step_index() * std::numeric_limits<double>::epsilon() *
                           (std::abs(expected) + c.m * c.V0);
        EXPECT_NEAR(impulse, expected, tol);
        EXPECT_NEAR(sim.punch_impulse(), expected, tol);
        EXPECT_TRUE(separated || push > 0.0);
        EXPECT_GT(expected, 0.5 * c.m * c.V0);
      }
}

// Energy (docs/impact.md) in r-z, the whole solid's: elastic + absorbed by the
// layer + contact loss + punch kinetic = m V0^2/2 + work of the pushing force,
// to round-off at every step, with waves entering the damping layer.
TEST(AxisymImpact, EnergyBalanceRoundOff) {
  for (auto contact : {ContactKind::Smooth, ContactKind::Adhesive})
    for (double push : {0.0, 0.3}) {
      SCOPED_TRACE(std::string(to_string(contact)) + " push " + std::to_string(push));
      HertzCase c = hertz_case(0.04, 8, contact);
      Scene& s = c.scene;
      s.motion.force = push * c.hertz.F_max;
      s.boundary.far = FarBoundary::Absorbing;
      s.boundary.layer_cells = 16;
      s.grid.width = s.grid.depth = 8.0; // waves enter the layer from t = 6
      s.time.t_end = 30.0;
      Simulation sim(s);
      double worst = 0;
      while (!sim.finished()) {
        sim.step();
        if (sim.step_index() % 10 != 0) continue;
        const auto b = sim.energy_budget();
        ASSERT_TRUE(b.available);
        const double in = b.initial_kinetic + b.force_work;
        worst =
            std::max(worst, std::abs(b.elastic + b.absorbed + b.contact_loss + b.punch_kinetic - in) / in);
        if (contact == ContactKind::Smooth) {
          EXPECT_GE(b.contact_loss, -1e-15 * in);
        }
      }
      const auto b = sim.energy_budget();
      EXPECT_LT(worst, 1e-12);
      EXPECT_GT(b.absorbed, 0.05 * b.initial_kinetic); // the layer did take energy
      EXPECT_NEAR(b.initial_kinetic, 0.5 * c.m * c.V0 * c.V0, 1e-15 * b.initial_kinetic);
    }
}

// A sphere that would sink deeper than its radius stops the run with a
// one-line error naming punch.radius (validation cannot know p(t) in advance).
TEST(AxisymImpact, SphereDeeperThanItsRadiusIsARunError) {
  HertzCase c = hertz_case(0.04, 8, ContactKind::Smooth, PunchShape::Sphere);
  c.scene.punch.radius = 0.05; // free flight reaches p = R at t = 0.05 / V0
  Simulation sim(c.scene);
  try {
    while (!sim.finished())
      sim.step();
    FAIL() << "no error";
  } catch (const RunError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("punch.radius"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}
