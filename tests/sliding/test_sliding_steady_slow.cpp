/// @file test_sliding_steady_slow.cpp
/// Steady sliding at 0.9 cR, run long enough (docs/sliding.md, "Steady
/// sliding below cR"): the dead-loaded frictionless cylinder of
/// test_sliding_steady.cpp at U = 0.9 cR, to t = 8 (the start's Rayleigh
/// waves leave the punch only at cR - U = 0.05), its half-width and peak
/// pressure averaged over t in [6, 8] against the steady moving-punch
/// solution for the load it carries (analytic_sliding.hpp), at d/50, d/100
/// and d/200. The domain is 2 deep (a shallower one sends the start's waves
/// back under the punch within the window) and reaches cR t_end + 0.65
/// ahead (the leading Rayleigh wave must not return from the layer).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "indentlab/analytic.hpp"
#include "indentlab/analytic_sliding.hpp"
#include "indentlab/simulation.hpp"

using namespace indentlab;

namespace {

constexpr double kKappa = 0.3, kB = 0.25, kForce = 0.002, kTEnd = 8.0, kWindow = 2.0;

struct Steady {
  double a = 0, p0 = 0, load = 0;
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
  s.grid.width = std::round((analytic::rayleigh_speed(kKappa) * kTEnd + 0.65) * 100) / 100;
  s.grid.depth = 2.0;
  s.boundary.layer_cells = static_cast<int>(std::lround(0.3 / dx));
  s.time.t_end = kTEnd;
  s.scheme.threads = 1;
  Simulation sim(s);
  Steady r;
  int n = 0;
  while (!sim.finished()) {
    sim.step();
    if (sim.time() < kTEnd - kWindow) continue;
    const auto& sigma = sim.surface().sigma_yy;
    r.a += 0.5 * (sim.contact_right() - sim.contact_left());
    r.p0 += -*std::min_element(sigma.begin(), sigma.end());
    r.load += sim.load();
    ++n;
  }
  r.a /= n;
  r.p0 /= n;
  r.load /= n;
  return r;
}

} // namespace

// Measured relative errors (docs/sliding.md): a -2.95 %, -1.51 %, -0.82 %
// (ratios 1.95, 1.84: first order); p0 +1.40 %, +0.67 %, +0.33 % (ratios
// 2.1, 2.0). Held to twice the measured error at each grid, and the
// half-width's error to fall by at least 1.5 per halving of h.
TEST(SlidingSteadySlow, NinetyPercentOfCRConvergesToTheSteadySolution) {
  const double U = 0.9 * analytic::rayleigh_speed(kKappa);
  const double dxs[] = {0.02, 0.01, 0.005}, a_measured[] = {0.0295, 0.0151, 0.0082},
               p0_measured[] = {0.0140, 0.0067, 0.0033};
  double a_error[3] = {};
  for (int k = 0; k < 3; ++k) {
    const Steady r = steady_slider(U, dxs[k]);
    const auto th = analytic::steady_sliding_cylinder(kKappa, U, kB, r.load);
    a_error[k] = r.a / th.a - 1;
    const double p0_error = r.p0 / th.p0 - 1;
    std::printf("h = d/%.0f: load %.6f, a %.5f (steady %.5f, %+.4f), p0 %.5f (steady %.5f, %+.4f)\n",
                1 / dxs[k], r.load, r.a, th.a, a_error[k], r.p0, th.p0, p0_error);
    EXPECT_NEAR(r.load, kForce, 0.02 * kForce) << dxs[k]; // the dead load carried
    EXPECT_LT(std::abs(a_error[k]), 2 * a_measured[k]) << dxs[k];
    EXPECT_LT(std::abs(p0_error), 2 * p0_measured[k]) << dxs[k];
  }
  EXPECT_GT(std::abs(a_error[0]) / std::abs(a_error[1]), 1.5);
  EXPECT_GT(std::abs(a_error[1]) / std::abs(a_error[2]), 1.5);
}
