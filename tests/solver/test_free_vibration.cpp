/// @file test_free_vibration.cpp
/// The engine without contact, in both geometries (typed tests over plane
/// and r-z, and over double and float where the property holds in float):
/// the operator is self-adjoint and negative in the mass inner product
/// (summation by parts), the leapfrog energy is conserved to round-off on a
/// clamped block, u vanishes on the axis x = 0 (r = 0), and absorbing far
/// boundaries take what reaches them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "indentlab/simulation.hpp"
#include "indentlab/testing/simulation_access.hpp"

#include "support/geometry_cases.hpp"

using namespace indentlab;
using namespace indentlab::testing;

namespace {

double weighted_dot(const std::vector<double>& w, const std::vector<double>& a1,
                    const std::vector<double>& b1, const std::vector<double>& a2,
                    const std::vector<double>& b2) {
  double s = 0;
  for (size_t k = 0; k < w.size(); ++k)
    s += w[k] * (a1[k] * a2[k] + b1[k] * b2[k]);
  return s;
}

// The double tolerance, or in float the one its measured round-off supports.
template <class Case> constexpr double tolerance(double in_double, double in_float) {
  return Case::single ? in_float : in_double;
}

template <class Case> class FreeVibration : public ::testing::Test {};
TYPED_TEST_SUITE(FreeVibration, BothGeometriesAndPrecisions, CaseName);

} // namespace

// The SBP closure's operator is self-adjoint and negative in the M inner
// product: <a, L b>_M = <b, L a>_M and <a, L a>_M < 0.
TYPED_TEST(FreeVibration, OperatorIsSelfAdjointAndNegative) {
  for (double kappa : {0.05, 0.3, 0.5}) {
    Simulation sim(small_scene<TypeParam>(kappa));
    std::vector<double> ua, va, ub, vb, Lua, Lva, Lub, Lvb;
    random_state(sim, 1, ua, va);
    random_state(sim, 2, ub, vb);
    SimulationTestAccess::apply(sim, ua, va, Lua, Lva);
    SimulationTestAccess::apply(sim, ub, vb, Lub, Lvb);
    const auto w = SimulationTestAccess::mass_weights(sim);
    const double ab = weighted_dot(w, ua, va, Lub, Lvb), ba = weighted_dot(w, ub, vb, Lua, Lva);
    const double aa = weighted_dot(w, ua, va, Lua, Lva);
    // Measured |ab - ba| / |aa|: below 5e-17 in double; in float (the kernel's
    // dt^2 L w rounded to float) 0.5-2.8e-9 at these kappa, both geometries.
    EXPECT_NEAR(ab, ba, tolerance<TypeParam>(1e-11, 1e-8) * std::abs(aa)) << "kappa " << kappa;
    EXPECT_LT(aa, 0.0);
  }
}

// Without contact and with clamped far boundaries, the leapfrog energy of the
// SBP closure is conserved to round-off and never grows.
TYPED_TEST(FreeVibration, EnergyConservedWithoutForcing) {
  for (double kappa : {0.05, 0.3, 0.5}) {
    Scene s = small_scene<TypeParam>(kappa);
    s.grid.courant = 0.999 * s.courant_limit();
    s.time.t_end = 2000 * s.grid.courant * s.grid.dx;
    Simulation sim(s);
    SimulationTestAccess::disable_contact(sim);
    std::vector<double> u, v;
    random_state(sim, 3, u, v);
    SimulationTestAccess::set_state(sim, u, v, u, v);
    const double E0 = sim.energy();
    ASSERT_GT(E0, 0.0);
    double Emax = E0;
    while (!sim.finished()) {
      for (int k = 0; k < 100 && !sim.finished(); ++k)
        sim.step();
      Emax = std::max(Emax, sim.energy());
    }
    // Measured over the 2000 steps: (Emax - E0) / E0 and |E - E0| / E0 below
    // 1.1e-14 in double; in float at most 3.5e-7 and 5.3e-7 (both geometries).
    EXPECT_LE((Emax - E0) / E0, tolerance<TypeParam>(1e-12, 2e-6)) << "kappa " << kappa;
    EXPECT_NEAR(sim.energy(), E0, tolerance<TypeParam>(1e-11, 2e-6) * E0);
  }
}

// u is odd and v even in x (r): u(0, y) = 0 at every step, exactly, with the
// punch moving (plane: the wedge at V = 0.05, r-z: the cone at V = 0.05).
TYPED_TEST(FreeVibration, UVanishesOnAxis) {
  Scene s = small_scene<TypeParam>();
  s.motion.V = 0.05;
  s.time.t_end = 0.5;
  Simulation sim(s);
  double u_next = 0;
  std::vector<float> u;
  while (!sim.finished()) {
    sim.step();
    sim.compute_field(FieldKind::U, u);
    for (int j = 0; j < sim.ny(); ++j) {
      ASSERT_EQ(u[static_cast<size_t>(j) * sim.nx()], 0.0f) << "step " << sim.step_index() << " j " << j;
      u_next = std::max(u_next, std::abs(static_cast<double>(u[static_cast<size_t>(j) * sim.nx() + 1])));
    }
  }
  EXPECT_GT(u_next, 0.0); // the column next to the axis does move
}

// Absorbing far boundaries: a pulse below the free surface
// radiates P, S and Rayleigh waves into the damping layer; the energy left in
// the model once the direct waves have entered the layer bounds the
// reflected energy. Measured: 0.19 % (plane) and 0.070 % (r-z) at t = 8 (30
// cells at d/50), float as double; with clamped boundaries all of it stays
// (the control: to 5e-16 in double, 7.5e-8 (plane) and 2.4e-7 (r-z) in float).
TYPED_TEST(FreeVibration, AbsorbingBoundaryReflectsBelowHalfAPercent) {
  for (auto far : {FarBoundary::Fixed, FarBoundary::Absorbing}) {
    Scene s;
    s.geometry = TypeParam::geometry;
    s.scheme.precision = TypeParam::precision;
    s.grid.dx = 0.02;
    s.boundary.layer_cells = 30;
    s.grid.width = s.grid.depth = 1.4 + s.boundary.layer_cells * s.grid.dx;
    s.boundary.far = far;
    s.scheme.active_region = false;
    s.time.t_end = 8.0;
    s.motion.V = 0.001; // the punch stays inside the domain (it is not used: contact is off)
    Simulation sim(s);
    SimulationTestAccess::disable_contact(sim);
    const int nx = sim.nx(), ny = sim.ny();
    std::vector<double> u(static_cast<size_t>(nx) * ny), v(u.size());
    const double y0 = 0.6, w = 0.1;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double x = i * s.grid.dx, y = j * s.grid.dx;
        const double g = 0.01 * std::exp(-(x * x + (y - y0) * (y - y0)) / (w * w)) / w;
        u[static_cast<size_t>(j) * nx + i] = x * g;
        v[static_cast<size_t>(j) * nx + i] = (y - y0) * g - 0.7 * x * g;
      }
    SimulationTestAccess::set_state(sim, u, v, u, v);
    const double E0 = sim.energy();
    while (!sim.finished())
      sim.step();
    const double remaining = sim.energy() / E0;
    if (far == FarBoundary::Fixed)
      EXPECT_NEAR(remaining, 1.0, TypeParam::single ? 2e-6 : 1e-9);
    else
      EXPECT_LT(remaining, 0.005) << "reflected energy " << 100 * remaining << " %";
  }
}
