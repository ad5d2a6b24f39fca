/// @file test_derived_fields.cpp
/// The derived fields against smooth analytic states set as the engine's
/// state, in both geometries and both precisions (typed tests): the hoop
/// stress (sigma_zz in the plane) and the fields that take z-derivatives,
/// surface row included, converge at second order (under adhesive contact
/// too); on a pressed surface the sigma_yy field's surface row is the contact stress.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "indentlab/simulation.hpp"
#include "indentlab/testing/simulation_access.hpp"

#include "support/convergence_order.hpp"
#include "support/geometry_cases.hpp"

using namespace indentlab;
using indentlab::testing::converges_at_order;
using indentlab::testing::observed_order;

namespace {

// The clamped scene of each geometry (support/geometry_cases.hpp), 4 wide and 1 deep at h.
template <class Case> Scene derived_fields_scene(double kappa, double h) {
  Scene s = indentlab::testing::small_scene<Case>(kappa);
  s.grid.dx = h;
  s.grid.width = 4.0;
  s.grid.depth = 1.0;
  s.grid.courant = 0.5;
  return s;
}

// The max error each field measured at h = 0.05 (double; float the same to
// three digits, its round-off about 1e-7 / h far below), plane and r-z. The
// tests allow 1.5 x this, scaled by (h / 0.05)^2 (the second order they assert).
double measured_error_at_h005(Geometry g, FieldKind kind) {
  const bool axi = g == Geometry::Axisymmetric;
  switch (kind) {
  case FieldKind::SigmaTT: return axi ? 3.36e-3 : 9.31e-4;
  case FieldKind::Divergence: return axi ? 4.66e-3 : 2.33e-3;
  case FieldKind::MaxShear: return axi ? 1.35e-3 : 1.05e-3;
  case FieldKind::SigmaXY: return axi ? 3.91e-4 : 3.02e-4;
  default: return axi ? 1.50e-3 : 1.09e-3; // curl
  }
}

// The error allowed at h: 1.5 x the measured error scaled at second order.
double allowed_error(Geometry g, FieldKind kind, double h) {
  return 1.5 * measured_error_at_h005(g, kind) * (h / 0.05) * (h / 0.05);
}

template <class Case> class DerivedFields : public ::testing::Test {};
TYPED_TEST_SUITE(DerivedFields, indentlab::testing::BothGeometriesAndPrecisions,
                 indentlab::testing::CaseName);

} // namespace

// sigma_tt against a smooth analytic state: u = f(r) cos z, f = r exp(-r^2)
// (odd in r, u = 0 on the axis), v = -lam (f' + f/r) sin z (even in r, and
// sigma_zz = 0 on z = 0 as the free surface has it; plane: v = -lam f' sin z),
// set as the state. Exact:
//   axisymmetric  sigma_tt = cos z [f/r + lam f' - lam^2 (f' + f/r)]
//   plane         sigma_zz = lam (u_x + v_y) = cos z [lam f' - lam^2 f']
// Max error over the nodes (axis and surface row included, the last row and
// column left out: one-sided there), two grids: second order. Measured
// errors in the comment of the assertions.
TYPED_TEST(DerivedFields, HoopStressFieldIsSecondOrder) {
  constexpr Geometry geometry = TypeParam::geometry;
  double err[2] = {0, 0};
  int k = 0;
  for (double h : {0.05, 0.025}) {
    Simulation sim(derived_fields_scene<TypeParam>(0.3, h));
    const double lam = 1.0 - 2.0 * 0.3;
    const int nx = sim.nx(), ny = sim.ny();
    std::vector<double> u(static_cast<size_t>(nx) * ny), v(u.size());
    auto f = [](double r) { return r * std::exp(-r * r); };
    auto fp = [](double r) { return std::exp(-r * r) * (1 - 2 * r * r); };
    auto f_over_r = [](double r) { return std::exp(-r * r); };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double r = i * h, z = j * h;
        u[static_cast<size_t>(j) * nx + i] = f(r) * std::cos(z);
        const double hoop = geometry == Geometry::Axisymmetric ? f_over_r(r) : 0.0;
        v[static_cast<size_t>(j) * nx + i] = -lam * (fp(r) + hoop) * std::sin(z);
      }
    SimulationTestAccess::set_state(sim, u, v, u, v);
    std::vector<double> tt;
    sim.compute_field(FieldKind::SigmaTT, tt);
    for (int j = 0; j < ny - 1; ++j)
      for (int i = 0; i < nx - 1; ++i) {
        const double r = i * h, z = j * h;
        const double hoop = geometry == Geometry::Axisymmetric ? f_over_r(r) : 0.0;
        const double exact = std::cos(z) * (hoop + lam * fp(r) - lam * lam * (fp(r) + hoop));
        err[k] = std::max(err[k], std::abs(tt[static_cast<size_t>(j) * nx + i] - exact));
      }
    ++k;
  }
  std::printf("%s %s: max error %.3e (h = 0.05), %.3e (h = 0.025), order %.2f\n", to_string(geometry),
              to_string(TypeParam::precision), err[0], err[1],
              observed_order({0.05, 0.025}, {err[0], err[1]}));
  EXPECT_TRUE(converges_at_order(2.0, 0.2, {0.05, 0.025}, {err[0], err[1]}));
  // Measured max errors at h = 0.05, 0.025: 9.31e-4, 2.33e-4 (plane), 3.36e-3, 8.41e-4 (r-z), order
  // 2.00; float the same to three digits (its round-off, about 1e-7 / h, is far below): the same bounds.
  EXPECT_LT(err[0], allowed_error(geometry, FieldKind::SigmaTT, 0.05));
  EXPECT_LT(err[1], allowed_error(geometry, FieldKind::SigmaTT, 0.025));
}

// The derived fields that take z-derivatives, surface row included, against
// a state traction-free at z = 0 (so the closure's traction on row 0 is the
// state's), with v_zz != 0 there (a one-sided v_z is first order):
//   u = f(r) cos z,  v = -lam g(r) sin z + q(r) z^2,  q = e^{-r^2},
//   g = f' + f/r (axisymmetric) or f' (plane):
//   sigma_zz = 2 q z,  div = (1 - lam) g cos z + 2 q z,  curl = v_r - u_z = (f - lam g') sin z + q' z^2,
//   sigma_rz = kappa (q' z^2 - (f + lam g') sin z),  sigma_rr = (f' + lam (f/r - lam g)) cos z + 2 lam q z,
//   max_shear = hypot((sigma_rr - sigma_zz) / 2, sigma_rz).
// On row 0 div and max_shear take v_z from the closure's sigma_zz and u_z from
// its sigma_rz (a one-sided difference there is first order). Max error over
// the nodes (the last row and column left out), two grids: second order.
TYPED_TEST(DerivedFields, SurfaceRowDerivedFieldsAreSecondOrder) {
  const double kappa = 0.3, lam = 1.0 - 2.0 * kappa;
  const FieldKind kinds[] = {FieldKind::Divergence, FieldKind::MaxShear, FieldKind::SigmaXY, FieldKind::Curl};
  constexpr Geometry geometry = TypeParam::geometry;
  const bool axi = TypeParam::axisymmetric;
  auto f = [](double r) { return r * std::exp(-r * r); };
  auto fp = [](double r) { return std::exp(-r * r) * (1 - 2 * r * r); };
  auto f_over_r = [axi](double r) { return axi ? std::exp(-r * r) : 0.0; };
  // g = f' + f/r = e^{-r^2} (2 - 2 r^2), g' = e^{-r^2} (4 r^3 - 8 r)  (axisymmetric);
  // g = f',  g' = f'' = e^{-r^2} (4 r^3 - 6 r)  (plane).
  auto g = [&](double r) { return fp(r) + f_over_r(r); };
  auto gp = [axi](double r) { return std::exp(-r * r) * (4 * r * r * r - (axi ? 8 : 6) * r); };
  auto q = [](double r) { return std::exp(-r * r); };
  auto qp = [](double r) { return -2 * r * std::exp(-r * r); };
  auto exact = [&](FieldKind kind, double r, double z) {
    const double srz = kappa * (qp(r) * z * z - (f(r) + lam * gp(r)) * std::sin(z));
    const double szz = 2 * q(r) * z;
    const double srr = (fp(r) + lam * (f_over_r(r) - lam * g(r))) * std::cos(z) + lam * szz;
    switch (kind) {
    case FieldKind::Divergence: return (1 - lam) * g(r) * std::cos(z) + szz;
    case FieldKind::Curl: return (f(r) - lam * gp(r)) * std::sin(z) + qp(r) * z * z;
    case FieldKind::SigmaXY: return srz;
    default: return std::hypot(0.5 * (srr - szz), srz);
    }
  };
  for (auto kind : kinds) {
    double err[2] = {0, 0}, err_surface[2] = {0, 0};
    int k = 0;
    for (double h : {0.05, 0.025}) {
      Simulation sim(derived_fields_scene<TypeParam>(kappa, h));
      const int nx = sim.nx(), ny = sim.ny();
      std::vector<double> u(static_cast<size_t>(nx) * ny), v(u.size());
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          u[static_cast<size_t>(j) * nx + i] = f(i * h) * std::cos(j * h);
          v[static_cast<size_t>(j) * nx + i] = -lam * g(i * h) * std::sin(j * h) + q(i * h) * j * h * j * h;
        }
      SimulationTestAccess::set_state(sim, u, v, u, v);
      std::vector<double> out;
      sim.compute_field(kind, out);
      for (int j = 0; j < ny - 1; ++j)
        for (int i = 0; i < nx - 1; ++i) {
          const double e = std::abs(out[static_cast<size_t>(j) * nx + i] - exact(kind, i * h, j * h));
          err[k] = std::max(err[k], e);
          if (j == 0) err_surface[k] = std::max(err_surface[k], e);
        }
      ++k;
    }
    std::printf("%s %s %s: max error %.3e, %.3e (surface row %.3e, %.3e), order %.2f\n", to_string(geometry),
                to_string(TypeParam::precision), to_string(kind), err[0], err[1], err_surface[0],
                err_surface[1], observed_order({0.05, 0.025}, {err[0], err[1]}));
    EXPECT_TRUE(converges_at_order(2.0, 0.2, {0.05, 0.025}, {err[0], err[1]})) << to_string(kind);
    // Measured at h = 0.05 (measured_error_at_h005) and a quarter of it at 0.025, orders 1.96-2.00;
    // float within 1e-7 of double and the same orders: the same bounds.
    EXPECT_LT(err[0], allowed_error(geometry, kind, 0.05)) << to_string(kind);
    EXPECT_LT(err[1], allowed_error(geometry, kind, 0.025)) << to_string(kind);
  }
}

// sigma_yy on the surface row is the contact stress the closure imposes; the
// field is finite everywhere and zero beyond the P-wave front.
TYPED_TEST(DerivedFields, StressFieldConsistentWithSurface) {
  Scene s;
  s.geometry = TypeParam::geometry;
  s.scheme.precision = TypeParam::precision;
  s.time.t_end = 0.5;
  Simulation sim(s);
  while (!sim.finished())
    sim.step();
  std::vector<float> f;
  sim.compute_field(FieldKind::SigmaYY, f);
  for (int i = 0; i < sim.nx(); ++i)
    EXPECT_FLOAT_EQ(f[i], static_cast<float>(sim.surface().sigma_yy[i]));
  for (float x : f)
    EXPECT_TRUE(std::isfinite(x));
  const int far = static_cast<int>(0.9 / s.grid.dx);
  EXPECT_EQ(f[static_cast<size_t>(far) * sim.nx() + 1], 0.0f);
}

// Under adhesive contact the surface row's u_z is not the free surface's -v_r
// (a shear reaction holds the surface) but the second-order one-sided
// difference (-3 u_0 + 4 u_1 - u_2) / (2h). Checked against the definition
// sigma_rz = kappa (u_z + v_r), curl = v_r - u_z on a smooth state set while
// an adhesive cone holds the nodes 0..edge in contact (r-z, and the plane the
// same): u = r e^{-r^2} e^z, v = e^{-r^2} (1 + z^2), so at z = 0
//   u_z = r e^{-r^2},  v_r = -2 r e^{-r^2}.
// Max error over the contact nodes at h = 0.05 and 0.025: second order.
TYPED_TEST(DerivedFields, AdhesiveSurfaceShearIsItsDefinition) {
  const double kappa = 0.3;
  const std::vector<double> hs{0.05, 0.025};
  std::vector<double> err_sxy, err_curl;
  for (double h : hs) {
    Scene s = indentlab::testing::small_scene<TypeParam>(kappa);
    s.grid.dx = h;
    s.contact = ContactKind::Adhesive;
    s.punch.shape = TypeParam::axisymmetric ? PunchShape::Cone : PunchShape::Wedge;
    s.punch.tan_theta = 0.2;
    s.motion.V = 0.05;
    s.time.t_end = 1.0;
    Simulation sim(s);
    while (!sim.finished() && sim.edge_index() * h < 0.15)
      sim.step();
    const int edge = sim.edge_index();
    ASSERT_GE(edge, 2) << "h " << h;
    const int nx = sim.nx(), ny = sim.ny();
    std::vector<double> u(static_cast<size_t>(nx) * ny), v(u.size());
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double r = i * h, z = j * h;
        u[static_cast<size_t>(j) * nx + i] = r * std::exp(-r * r) * std::exp(z);
        v[static_cast<size_t>(j) * nx + i] = std::exp(-r * r) * (1 + z * z);
      }
    SimulationTestAccess::set_state(sim, u, v, u, v);
    std::vector<double> sxy, curl;
    sim.compute_field(FieldKind::SigmaXY, sxy);
    sim.compute_field(FieldKind::Curl, curl);
    double e_sxy = 0, e_curl = 0;
    for (int i = 1; i <= edge; ++i) {
      const double r = i * h, uz = r * std::exp(-r * r), vr = -2 * r * std::exp(-r * r);
      e_sxy = std::max(e_sxy, std::abs(sxy[static_cast<size_t>(i)] - kappa * (uz + vr)));
      e_curl = std::max(e_curl, std::abs(curl[static_cast<size_t>(i)] - (vr - uz)));
    }
    err_sxy.push_back(e_sxy);
    err_curl.push_back(e_curl);
    std::printf("%s adhesive, h %g: contact nodes 0..%d, max error sigma_rz %.3e, curl %.3e\n",
                to_string(TypeParam::geometry), h, edge, e_sxy, e_curl);
  }
  EXPECT_TRUE(converges_at_order(2.0, 0.2, hs, err_sxy)) << "sigma_rz";
  EXPECT_TRUE(converges_at_order(2.0, 0.2, hs, err_curl)) << "curl";
  // Measured at h = 0.05: 1.78e-4 (sigma_rz) and 8.48e-4 (curl), both geometries and precisions;
  // 1.5 x that scaled at second order.
  for (std::size_t k = 0; k < hs.size(); ++k) {
    const double scale = 1.5 * (hs[k] / 0.05) * (hs[k] / 0.05);
    EXPECT_LT(err_sxy[k], scale * 1.78e-4) << "h " << hs[k];
    EXPECT_LT(err_curl[k], scale * 8.48e-4) << "h " << hs[k];
  }
}
