// Long runs: 10^5 steps on a small grid for each surface
// closure and contact type, absorbing far boundaries, Courant number 0.95 of
// the bound. The punch is pressed in (table motion) and then held, so that
// after the transient nothing drives the solution: a slowly growing mode
// (docs/method.md section 4.7 warns of a period-four surface mode growing 0.7 % a
// step in a ghost-row closure) would show as growth of the energy or of the
// surface displacement late in the run. Label slow.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "indentlab/simulation.hpp"

using namespace indentlab;

namespace {

void long_run(SurfaceScheme scheme, ContactKind contact) {
  Scene s;
  s.scheme.surface = scheme;
  s.scheme.threads = 1;
  s.contact = contact;
  s.material.kappa = 0.3;
  s.grid.dx = 0.025;
  s.grid.width = s.grid.depth = 1.5;
  s.boundary.far = FarBoundary::Absorbing;
  s.boundary.layer_cells = 20;
  s.grid.courant = 0.95 * s.courant_limit();
  const int steps = 100000;
  s.time.t_end = steps * s.grid.courant * s.grid.dx;
  s.punch.shape = PunchShape::Parabola;
  s.punch.b = 0.4;
  s.motion.kind = MotionKind::Table;
  s.motion.points = {{0, 0}, {1.0, 0.01}, {s.time.t_end + 1.0, 0.01}};
  Simulation sim(s);
  ASSERT_EQ(sim.steps(), steps);
  const auto t0 = std::chrono::steady_clock::now();
  double e_mid = 0, v_mid = 0, e_late = 0, v_late = 0;
  while (!sim.finished()) {
    sim.step();
    const int n = sim.step_index();
    if (n % 100 != 0) continue;
    const auto& surf = sim.surface();
    const auto f = sim.punch_face();
    const double p = sim.penetration();
    const int e = sim.edge_index();
    double vmax = 0, wfree = 0; // all surface displacements; those outside the contact
    for (int i = 0; i < sim.nx(); ++i) {
      ASSERT_TRUE(std::isfinite(surf.v[i]) && std::isfinite(surf.u[i]) && std::isfinite(surf.sigma_yy[i]))
          << "step " << n;
      vmax = std::max({vmax, std::abs(surf.v[i]), std::abs(surf.u[i])});
      if (i > e) wfree = std::max({wfree, std::abs(surf.v[i]), std::abs(surf.u[i])});
    }
    ASSERT_LE(vmax, 2.0 * p) << "step " << n;
    ASSERT_GE(e, 0) << "step " << n;
    for (int i = 0; i <= e; ++i)
      ASSERT_LE(surf.sigma_yy[i], 1e-12) << "(a): step " << n << " i " << i;
    if (e + 1 < sim.nx()) {
      ASSERT_GE(surf.v[e + 1], f[e + 1] - 1e-12) << "(b): step " << n;
    }
    if (n % 1000 == 0) {
      const double E = sim.energy();
      ASSERT_TRUE(std::isfinite(E) && E >= 0) << "step " << n;
      // Mid: after the punch stopped (t = 1, step ~ 45) and the transient left.
      if (n >= 5000 && n <= 20000) {
        e_mid = std::max(e_mid, E);
        v_mid = std::max(v_mid, wfree);
      }
      if (n >= 90000) {
        e_late = std::max(e_late, E);
        v_late = std::max(v_late, wfree);
      }
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "%s %s: %d steps in %.1f s, energy mid %.4g late %.4g, free surface max |w| mid %.6g late %.6g\n",
      to_string(scheme), to_string(contact), sim.step_index(), secs, e_mid, e_late, v_mid, v_late);
  EXPECT_LE(e_late, 1.01 * e_mid + 1e-18) << "energy grows late in the run";
  EXPECT_LE(v_late, 1.01 * v_mid + 1e-15) << "surface displacement grows late in the run";
}

} // namespace

TEST(LongRun, SbpSmooth) {
  long_run(SurfaceScheme::Sbp, ContactKind::Smooth);
}
TEST(LongRun, SbpAdhesive) {
  long_run(SurfaceScheme::Sbp, ContactKind::Adhesive);
}
TEST(LongRun, PaperSmooth) {
  long_run(SurfaceScheme::Paper, ContactKind::Smooth);
}
TEST(LongRun, PaperAdhesive) {
  long_run(SurfaceScheme::Paper, ContactKind::Adhesive);
}
