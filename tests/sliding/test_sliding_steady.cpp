/// @file test_sliding_steady.cpp
/// Steady sliding below cR (docs/sliding.md, "Steady sliding"): a
/// dead-loaded frictionless cylinder (h = b x^2, a punch of mass M pushed by
/// the force F) settles and slides at U; its contact half-width and peak
/// pressure, averaged over the last third of the run, against the steady
/// moving-punch solution for the load it carries,
///   a^2 = 2 P / (pi b E* F(U)),  p0 = E* F(U) b a
/// (analytic_sliding.hpp: the static Hertz contact with the modulus scaled by
/// F(U), which falls from 1 at U = 0 to 0 at cR), at U = 0, 0.3, 0.6, 0.8 and
/// 0.9 cR; the widening a(0.9 cR) / a(0) (1.80 for the same load) included.
/// The analytic factor itself against its static and Rayleigh limits and the
/// unrationalised form.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "indentlab/analytic.hpp"
#include "indentlab/analytic_sliding.hpp"
#include "indentlab/simulation.hpp"

using namespace indentlab;

namespace {

constexpr double kKappa = 0.3, kB = 0.25, kForce = 0.002, kTEnd = 3.0;

// The factor from D = 4 beta1 beta2 - (1 + beta2^2)^2 as it stands.
double factor_unrationalised(double U) {
  const double m = U * U / kKappa, b1 = std::sqrt(1 - U * U), b2 = std::sqrt(1 - m);
  return (4 * b1 * b2 - (1 + b2 * b2) * (1 + b2 * b2)) / (2 * (1 - kKappa) * b1 * m);
}

struct Steady {
  double a = 0, p0 = 0, load = 0, offset = 0;
};

Steady steady_slider(double U, double dx) {
  Scene s;
  s.material.kappa = kKappa;
  s.punch.shape = PunchShape::Parabola;
  s.punch.b = kB;
  s.motion.kind = MotionKind::Impact;
  s.motion.mass = 0.02;
  s.motion.V0 = 0.001;
  s.motion.force = kForce;
  s.motion.U = U;
  s.grid.dx = dx;
  s.grid.width = std::round((U * kTEnd + 0.65) * 100) / 100;
  s.grid.depth = 1.2;
  s.boundary.layer_cells = static_cast<int>(std::lround(0.3 / dx));
  s.time.t_end = kTEnd;
  s.scheme.threads = 1;
  Simulation sim(s);
  Steady r;
  int n = 0;
  while (!sim.finished()) {
    sim.step();
    if (sim.time() < kTEnd * 2 / 3) continue;
    const auto& sigma = sim.surface().sigma_yy;
    r.a += 0.5 * (sim.contact_right() - sim.contact_left());
    r.p0 += -*std::min_element(sigma.begin(), sigma.end());
    r.load += sim.load();
    r.offset += 0.5 * (sim.contact_right() + sim.contact_left()) - sim.punch_position();
    ++n;
  }
  r.a /= n;
  r.p0 /= n;
  r.load /= n;
  r.offset /= n;
  return r;
}

} // namespace

TEST(SlidingSteady, FactorLimits) {
  const double cR = analytic::rayleigh_speed(kKappa);
  EXPECT_NEAR(analytic::sliding_modulus_factor(kKappa, 0.0), 1.0, 1e-15);
  EXPECT_NEAR(analytic::sliding_modulus_factor(kKappa, cR), 0.0, 1e-12);
  for (double f : {0.3, 0.6, 0.8, 0.9})
    EXPECT_NEAR(analytic::sliding_modulus_factor(kKappa, f * cR), factor_unrationalised(f * cR), 1e-12) << f;
  // Falls steadily from 1 to 0.
  double last = 1.0;
  for (int k = 1; k <= 100; ++k) {
    const double F = analytic::sliding_modulus_factor(kKappa, k * 0.01 * cR);
    EXPECT_LT(F, last);
    last = F;
  }
  // The static limit of the contact: Hertz, a^2 = 2 P / (pi b E*).
  const auto c = analytic::steady_sliding_cylinder(kKappa, 0.0, kB, kForce);
  EXPECT_NEAR(c.a * c.a, 2 * kForce / (std::acos(-1.0) * kB * 4 * kKappa * (1 - kKappa)), 1e-15);
}

// Measured relative errors at d/50, d/100, d/200 (half-width; peak pressure),
// in docs/sliding.md: a within 3.6 %, 1.6 %, 1.0 %; p0 within 1.4 %, 0.8 %,
// 1.0 % (at 0.9 cR the run has not quite reached the steady state: there
// the error does not fall with h). Held at d/100 to about twice its worst:
// 3.5 % and 2 %; the widening a(0.9 cR)/a(0) within 4 % of the theory's.
TEST(SlidingSteady, DeadLoadedCylinderMatchesTheSteadySolution) {
  const double cR = analytic::rayleigh_speed(kKappa);
  double a0 = 0, a0_theory = 0;
  for (double f : {0.0, 0.3, 0.6, 0.8, 0.9}) {
    const Steady r = steady_slider(f * cR, 0.01);
    const auto th = analytic::steady_sliding_cylinder(kKappa, f * cR, kB, r.load);
    std::printf("U = %.1f cR: load %.6f, a %.5f (steady %.5f, %+.4f), p0 %.5f (steady %.5f, %+.4f), "
                "centre - axis %.4f\n",
                f, r.load, r.a, th.a, r.a / th.a - 1, r.p0, th.p0, r.p0 / th.p0 - 1, r.offset);
    EXPECT_NEAR(r.load, kForce, 0.05 * kForce) << f; // the dead load carried
    EXPECT_NEAR(r.a / th.a, 1.0, 0.035) << f;
    EXPECT_NEAR(r.p0 / th.p0, 1.0, 0.02) << f;
    if (f == 0.0) {
      a0 = r.a;
      a0_theory = th.a;
    }
    if (f == 0.9) {
      EXPECT_NEAR((r.a / a0) / (th.a / a0_theory), 1.0, 0.04);
    }
  }
}
