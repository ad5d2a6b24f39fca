// Unit tests of the time stepper in the plane: the field names, the
// long-run energy at the bound and the SBP closure's Courant bound. Typed
// tests over both geometries (and precisions) hold the rest: operator
// symmetry, energy conservation, u = 0 at x = 0 and absorbing boundaries
// (solver/test_free_vibration.cpp), float against double
// (solver/test_precision.cpp), the active region and two threads
// (solver/test_sweep_shortcuts.cpp), the sigma_yy field on the surface
// (solver/test_derived_fields.cpp), the contact conditions (a) and (b) of
// docs/method.md section 1, self-similarity and the supersonic wedge
// (contact/test_contact_conditions.cpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "indentlab/analytic.hpp"
#include "indentlab/error.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/stability.hpp"
#include "indentlab/testing/simulation_access.hpp"

#include "support/geometry_cases.hpp"

using namespace indentlab;
using indentlab::testing::PlaneDouble;
using indentlab::testing::random_state;
using indentlab::testing::small_scene;

TEST(Fields, NamesRoundTripAndUnknownNameIsRefused) {
  for (auto k : {FieldKind::U, FieldKind::V, FieldKind::Displacement, FieldKind::Speed, FieldKind::Divergence,
                 FieldKind::Curl, FieldKind::SigmaXX, FieldKind::SigmaYY, FieldKind::SigmaXY,
                 FieldKind::MaxShear, FieldKind::SigmaTT})
    EXPECT_EQ(field_from_string(to_string(k)), k);
  try {
    field_from_string("pressure");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "field");
    EXPECT_NE(std::string(e.what()).find("sigma_yy"), std::string::npos);
  }
}

// Long run: 100,000 steps without forcing, energy never
// grows, for kappa from 0.05 to 0.5 at the closure's Courant bound.
TEST(Energy, NeverGrowsOverLongRuns) {
  for (double kappa : {0.05, 0.2, 0.5}) {
    Scene s = small_scene<PlaneDouble>(kappa);
    s.grid.width = 0.6;
    s.grid.depth = 0.4;
    s.grid.courant = s.courant_limit();
    s.time.t_end = 100000 * s.grid.courant * s.grid.dx;
    Simulation sim(s);
    ASSERT_EQ(sim.steps(), 100000);
    SimulationTestAccess::disable_contact(sim);
    std::vector<double> u, v;
    random_state(sim, 7, u, v);
    SimulationTestAccess::set_state(sim, u, v, u, v);
    const double E0 = sim.energy();
    double Emax = E0;
    while (!sim.finished()) {
      for (int k = 0; k < 5000; ++k)
        sim.step();
      Emax = std::max(Emax, sim.energy());
    }
    EXPECT_LE((Emax - E0) / E0, 1e-10) << "kappa " << kappa;
  }
}

// The SBP closure's own Courant bound (stability.hpp): (7) where the
// interior binds (kappa >= 0.25), lower below it; the long-run energy test
// above runs right at it.
TEST(Stability, SbpBoundAgainstInteriorBound) {
  for (double kappa : {0.25, 0.3, 0.4, 0.5})
    EXPECT_NEAR(sbp_courant_limit(kappa), interior_courant_limit(kappa), 1e-9) << kappa;
  EXPECT_NEAR(sbp_courant_limit(0.05), 0.939140, 2e-6);
  EXPECT_LT(sbp_courant_limit(0.1), interior_courant_limit(0.1) - 0.01);
  Scene s;
  s.material.kappa = 0.05;
  EXPECT_DOUBLE_EQ(s.courant_limit(), sbp_courant_limit(0.05));
  s.scheme.surface = SurfaceScheme::Paper;
  EXPECT_DOUBLE_EQ(s.courant_limit(), interior_courant_limit(0.05));
}

namespace {

// Leapfrog w^{n+1} = 2 w^n - w^{n-1} + dt^2 L w^n with the plane operator of
// the SBP closure (SimulationTestAccess::apply: free surface, no punch, the
// far sides clamped) on the small scene, from random data at rest, with
// dt = factor * sbp_courant_limit(kappa) * h: the largest |u|, |v| after
// the given steps.
double plane_leapfrog_max(double kappa, double factor, int steps) {
  Scene s = small_scene<PlaneDouble>(kappa);
  Simulation sim(s);
  const int nx = sim.nx(), ny = sim.ny();
  std::vector<double> u0, v0;
  random_state(sim, 11, u0, v0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (i == nx - 1 || j == ny - 1)
        u0[static_cast<size_t>(j) * nx + i] = v0[static_cast<size_t>(j) * nx + i] = 0;
  std::vector<double> u1 = u0, v1 = v0, Lu, Lv, un(u0.size()), vn(u0.size());
  const double dt = factor * sbp_courant_limit(kappa) * sim.h(), dt2 = dt * dt;
  double w_max = 0;
  for (int n = 0; n < steps && w_max < 1e30; ++n) {
    SimulationTestAccess::apply(sim, u1, v1, Lu, Lv);
    w_max = 0;
    for (size_t k = 0; k < u1.size(); ++k) {
      un[k] = 2 * u1[k] - u0[k] + dt2 * Lu[k];
      vn[k] = 2 * v1[k] - v0[k] + dt2 * Lv[k];
      w_max = std::max({w_max, std::abs(un[k]), std::abs(vn[k])});
    }
    u0.swap(u1);
    v0.swap(v1);
    u1.swap(un);
    v1.swap(vn);
  }
  return w_max;
}

} // namespace

// The plane SBP bound is sharp, as the r-z one (solver/test_axisym.cpp,
// BoundIsSharp): at kappa = 0.05 (surface-bound, 0.939140) and 0.3 (the
// interior's (7)), 2 % above it leapfrog with the closure's operator blows up
// from random data within 600 steps; 2 % below it the data stay O(1) over
// 5000 steps. Measured largest |w|: above, 1e30 reached within the 600 steps
// at both; below, 4.8 at both (the random start is O(1)).
TEST(Stability, PlaneSbpBoundIsSharp) {
  for (double kappa : {0.05, 0.3}) {
    SCOPED_TRACE(kappa);
    const double above = plane_leapfrog_max(kappa, 1.02, 600);
    const double below = plane_leapfrog_max(kappa, 0.98, 5000);
    std::printf("kappa %g: max |w| %.3g at 1.02 x the bound (600 steps), %.3g at 0.98 x (5000 steps)\n",
                kappa, above, below);
    EXPECT_GT(above, 1e6);
    EXPECT_LT(below, 30.0);
  }
}
