// Receding contact and impact (issue 12, docs/impact.md; equations in
// docs/method.md section 6.2): load-unload tables for both closures and
// both contacts, the conditions (a) and (b) of section 1 at every step, and
// a surface left free and stress-free behind outgoing waves.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "indentlab/error.hpp"
#include "indentlab/simulation.hpp"

using namespace indentlab;

namespace {

// The unload_wedge preset, smaller: the wedge is pressed to p = 0.02 at
// t = 0.5 and withdrawn to p = 0 at t = 1.0, then held there.
Scene unload_scene(SurfaceScheme scheme, ContactKind contact, double dx = 0.02) {
  Scene s = scene_from_preset("unload_wedge");
  s.scheme.surface = scheme;
  s.contact = contact;
  s.grid.dx = dx;
  s.scheme.threads = 1;
  return s;
}

} // namespace

// X(t) rises and falls, the surface separates, and (a) and (b) hold every
// step: under the punch v = f and sigma_yy <= 0; outside v >= f (everywhere
// for the nodal closure, which checks every node; just outside the edge for
// the paper's iteration, which is what it checks).
TEST(Unload, ContactRecedesAndConditionsHoldEveryStep) {
  for (auto scheme : {SurfaceScheme::Sbp, SurfaceScheme::Paper})
    for (auto contact : {ContactKind::Smooth, ContactKind::Adhesive}) {
      SCOPED_TRACE(std::string(to_string(scheme)) + " " + to_string(contact));
      Simulation sim(unload_scene(scheme, contact));
      double X_max = 0, t_max = 0, t_free = -1;
      while (!sim.finished()) {
        sim.step();
        const auto f = sim.punch_face();
        const auto& surf = sim.surface();
        const int e = sim.edge_index();
        for (int i = 0; i <= e; ++i) {
          ASSERT_LE(surf.sigma_yy[i], 1e-12) << "step " << sim.step_index() << " i " << i;
          ASSERT_NEAR(surf.v[i], f[i], 1e-12) << "step " << sim.step_index() << " i " << i;
        }
        const int i_end = scheme == SurfaceScheme::Sbp ? sim.nx() : e + 2;
        for (int i = e + 1; i < i_end; ++i)
          ASSERT_GE(surf.v[i], f[i] - 1e-12) << "step " << sim.step_index() << " i " << i;
        if (sim.edge_grid() > X_max) {
          X_max = sim.edge_grid();
          t_max = sim.time();
        }
        if (e < 0 && t_free < 0 && sim.time() > 0.1) t_free = sim.time();
        if (e < 0) {
          for (int i = 0; i < sim.nx(); ++i)
            ASSERT_EQ(surf.sigma_yy[i], 0.0);
          EXPECT_EQ(sim.load(), 0.0);
        }
      }
      std::printf("%s %s: X_max %.3f at t = %.3f, free from t = %.3f\n", to_string(scheme),
                  to_string(contact), X_max, t_max, t_free);
      // The geometric edge peaks at X0 = p/tan(theta) = 0.2 at t = 0.5; the
      // dynamic edge stays behind it and starts receding while the punch
      // slows down, before p peaks (measured at d/50: X_max 0.16 at t = 0.33-0.36,
      // free from t = 0.74-0.75).
      EXPECT_GT(X_max, 0.1);
      EXPECT_LT(X_max, 0.2);
      EXPECT_GT(t_max, 0.2);
      EXPECT_LT(t_max, 0.5);
      // Separated before the punch is back at p = 0 (t = 1) and stays free.
      EXPECT_GT(t_free, 0.5);
      EXPECT_LE(t_free, 1.0 + 1e-9);
      EXPECT_LT(sim.edge_index(), 0);
    }
}

// Unloaded to p = 0: the surface is left free (no node in contact, no load)
// and, with no load, the static state is the undeformed one, so the
// disturbance must travel away: near the punch (x, y <= 0.3) the surface
// displacement and the stress decay from t = 1 (p back at 0) to t = 1.5,
// the same at two grids. Measured: |v| 7.6e-3 -> 3.7e-3 (p_max 0.02),
// max |sigma_yy| 7.4-7.8e-3 -> 2.0-2.2e-3 (9e-2 loaded); d/50 and d/100
// agree to 2 % on |v|.
TEST(Unload, FreeStressFreeSurfaceBehindOutgoingWaves) {
  std::vector<double> v_end;
  for (double dx : {0.02, 0.01}) {
    SCOPED_TRACE(dx);
    Scene s = unload_scene(SurfaceScheme::Sbp, ContactKind::Smooth, dx);
    Simulation sim(s);
    const int n_near = static_cast<int>(std::lround(0.3 / dx));
    auto near_max = [&](FieldKind k) {
      std::vector<float> f;
      sim.compute_field(k, f);
      double m = 0;
      for (int j = 1; j <= n_near; ++j)
        for (int i = 0; i <= n_near; ++i)
          m = std::max(m, std::abs(static_cast<double>(f[static_cast<size_t>(j) * sim.nx() + i])));
      return m;
    };
    auto v_near = [&] {
      double m = 0;
      for (int i = 0; i <= n_near; ++i)
        m = std::max(m, std::abs(sim.surface().v[i]));
      return m;
    };
    double s_loaded = 0, v1 = 0, s1 = 0;
    while (!sim.finished()) {
      sim.step();
      if (std::abs(sim.time() - 0.5) < 0.5 * sim.dt()) s_loaded = near_max(FieldKind::SigmaYY);
      if (std::abs(sim.time() - 1.0) < 0.5 * sim.dt()) {
        v1 = v_near();
        s1 = near_max(FieldKind::SigmaYY);
      }
      if (sim.time() > 1.0) {
        ASSERT_LT(sim.edge_index(), 0) << "t " << sim.time();
        ASSERT_EQ(sim.load(), 0.0);
      }
    }
    const double v2 = v_near(), s2 = near_max(FieldKind::SigmaYY);
    EXPECT_LT(v2, 0.6 * v1);
    EXPECT_LT(v2, 0.25 * 0.02);
    EXPECT_LT(s2, 0.4 * s1);
    EXPECT_LT(s2, 0.05 * s_loaded);
    EXPECT_LT(near_max(FieldKind::SigmaXY), 0.05 * s_loaded);
    v_end.push_back(v2);
  }
  EXPECT_NEAR(v_end[1], v_end[0], 0.05 * v_end[0]);
}
