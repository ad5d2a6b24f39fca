// Validation against the analytic references of docs/method.md section 4, and
// convergence orders measured at three resolutions (label: slow).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "indentlab/analytic.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/testing/simulation_access.hpp"

#include "support/convergence_order.hpp"

using namespace indentlab;
using indentlab::testing::converges_at_order;

namespace {

Scene fig2(double dx, SurfaceScheme scheme) {
  Scene s = scene_from_preset("fig2");
  s.grid.dx = dx;
  s.grid.width = s.grid.depth = 1.3;
  s.scheme.surface = scheme;
  s.output.snapshot_interval = 0;
  return s;
}

// RMS error of the contact stress on the window [0.25 X, 0.75 X] against
// (18), in units of A (docs/method.md section 4: the tip singularity is excluded).
double window_stress_error(double dx, SurfaceScheme scheme) {
  const Scene s = fig2(dx, scheme);
  Simulation sim(s);
  while (!sim.finished())
    sim.step();
  const double kappa = s.material.kappa, tn = s.punch.tan_theta;
  const double alpha = *analytic::wedge_alpha(kappa, tn, s.motion.V);
  const double A = analytic::wedge_stress_amplitude(kappa, tn);
  const double t = sim.stress_time(), X = alpha * t;
  double e2 = 0;
  int n = 0;
  for (int i = 1; i < sim.nx(); ++i) {
    const double x = i * dx;
    if (x < 0.25 * X || x > 0.75 * X) continue;
    const double d = sim.surface().sigma_yy[i] - analytic::wedge_stress(kappa, tn, alpha, x, t);
    e2 += d * d;
    ++n;
  }
  return std::sqrt(e2 / n) / A;
}

double contact_speed(const Scene& s) {
  return run_scene(s, {}).contact_speed;
}

} // namespace

// The SBP closure's contact stress converges at second order on the window
// (measured: 2.08 over h = d/100 .. d/400); the paper's closure at first
// order (measured: 1.1).
TEST(Convergence, ContactStressOrder) {
  const std::vector<double> h{0.01, 0.005, 0.0025};
  std::vector<double> sbp, paper;
  for (double dx : h) {
    sbp.push_back(window_stress_error(dx, SurfaceScheme::Sbp));
    paper.push_back(window_stress_error(dx, SurfaceScheme::Paper));
  }
  EXPECT_TRUE(converges_at_order(2.0, 0.1, h, sbp)) << "sbp";
  EXPECT_TRUE(converges_at_order(1.0, 0.2, h, paper)) << "paper";
  EXPECT_LT(sbp.back(), paper.back());
}

// Fig. 2: the contact speed converges to relation (19). The paper's scheme:
// first order (about 1 % low at d/50, docs/method.md section 3); SBP with the
// sub-grid edge at second order: measured relative errors 6.7e-4, 1.3e-4,
// 3.0e-5 at d/100, d/200, d/400 (order 2.2), so each within 1.5 x the
// measured constant times h^2 (6.7 h^2 at d/100) and the fitted order 2 - 0.3.
TEST(Convergence, SubsonicContactSpeed) {
  const double ref = *analytic::wedge_alpha(0.3, 0.1, 0.0273861);
  double prev_paper = 1.0;
  for (double dx : {0.02, 0.01, 0.005}) {
    const double e_paper = std::abs(contact_speed(fig2(dx, SurfaceScheme::Paper)) - ref) / ref;
    EXPECT_LT(e_paper, 0.015) << "dx " << dx;
    EXPECT_LT(e_paper, prev_paper) << "dx " << dx;
    prev_paper = e_paper;
  }
  const std::vector<double> h{0.01, 0.005, 0.0025};
  std::vector<double> errors;
  for (double dx : h) {
    errors.push_back(std::abs(contact_speed(fig2(dx, SurfaceScheme::Sbp)) - ref) / ref);
    EXPECT_LT(errors.back(), 1.5 * 6.7 * dx * dx) << "dx " << dx;
  }
  std::printf("Fig. 2, sbp: relative errors %.2e %.2e %.2e\n", errors[0], errors[1], errors[2]);
  EXPECT_TRUE(converges_at_order(2.0, 0.3, h, errors));
}

// Fig. 4, supersonic: alpha = alpha0 = V/tan(theta) = 1.2.
TEST(Convergence, SupersonicContactSpeed) {
  for (auto scheme : {SurfaceScheme::Sbp, SurfaceScheme::Paper}) {
    Scene s = scene_from_preset("fig4");
    s.scheme.surface = scheme;
    s.output.snapshot_interval = 0;
    const double a = contact_speed(s);
    EXPECT_NEAR(a, 1.2, 2e-3);
  }
}

// Fig. 3, transonic: no closed form (docs/method.md section 4). Checked
// against independent bounds and by two closures converging to one limit,
// not against a stored value. At d/100, d/200 and d/400 the contact speed of
// both closures lies above the geometric edge's speed alpha0 = V / tan(theta)
// (the surface ahead of the edge is lifted towards the punch), above cR and
// c2 (transonic), below c1 (the edge is supersonic only from V = c1 tan(theta)
// on, and then alpha = alpha0). The paper's closure converges at least at its
// first order (successive differences 1.65e-4, 5.3e-5: 1.65); the gap between
// the two closures closes at least at first order (2.0e-4, 5.4e-5, 2.5e-5);
// the SBP closure's value at d/400 lies within the Richardson correction of
// the paper's (its observed order) of the paper's extrapolated limit
// (measured: 1.7e-7 off, correction 2.5e-5). The SBP values themselves sit at
// the sub-grid edge's floor from d/100 on (0.7263026, 0.7262872, 0.7262634:
// differences 1.5e-5, 2.4e-5, no order visible), each step below the paper's.
TEST(Convergence, TransonicContactSpeed) {
  const double kappa = 0.3;
  Scene s = scene_from_preset("fig3");
  s.output.snapshot_interval = 0;
  s.grid.width = s.grid.depth = 1.2;
  const double alpha0 = s.motion.V / s.punch.tan_theta, c2 = std::sqrt(kappa);
  ASSERT_LT(s.motion.V, s.punch.tan_theta); // below c1 tan(theta): not supersonic
  const std::vector<double> h{0.01, 0.005, 0.0025};
  std::vector<double> sbp, paper;
  for (double dx : h)
    for (auto scheme : {SurfaceScheme::Sbp, SurfaceScheme::Paper}) {
      s.grid.dx = dx;
      s.scheme.surface = scheme;
      const double a = contact_speed(s);
      (scheme == SurfaceScheme::Sbp ? sbp : paper).push_back(a);
      SCOPED_TRACE(dx);
      EXPECT_GT(a, alpha0);
      EXPECT_GT(a, c2);
      EXPECT_GT(a, analytic::rayleigh_speed(kappa));
      EXPECT_LT(a, 1.0);
    }
  std::vector<double> d_paper, d_sbp, gap;
  for (size_t k = 0; k < h.size(); ++k) {
    gap.push_back(std::abs(sbp[k] - paper[k]));
    if (k == 0) continue;
    d_paper.push_back(std::abs(paper[k - 1] - paper[k]));
    d_sbp.push_back(std::abs(sbp[k - 1] - sbp[k]));
  }
  const double ratio = d_paper[0] / d_paper[1];
  const double correction = d_paper[1] / (ratio - 1), limit = paper[2] - correction;
  std::printf(
      "Fig. 3: sbp %.7f %.7f %.7f, paper %.7f %.7f %.7f (alpha0 %.4f); paper's limit %.7f (correction "
      "%.2e), sbp at d/400 %.2e off\n",
      sbp[0], sbp[1], sbp[2], paper[0], paper[1], paper[2], alpha0, limit, correction,
      std::abs(sbp[2] - limit));
  EXPECT_TRUE(converges_at_order(1.0, 0.2, {h[0], h[1]}, d_paper)) << "paper";
  EXPECT_TRUE(converges_at_order(1.0, 0.2, h, gap)) << "gap between the closures";
  EXPECT_LT(std::abs(sbp[2] - limit), std::abs(correction));
  for (size_t k = 0; k < d_sbp.size(); ++k)
    EXPECT_LT(d_sbp[k], d_paper[k]) << "dx " << h[k + 1];
}

// Fig. 7, accelerated parabola: relation (P), alpha = 0.2096452. Measured
// errors: 1.8e-3 at d/50, then 1.4e-4 and 1.8e-4 at d/100 and d/200 (the
// sub-grid edge's own floor at t = 1).
TEST(Convergence, ParabolaContactSpeed) {
  Scene s = scene_from_preset("fig7");
  s.output.snapshot_interval = 0;
  s.grid.width = s.grid.depth = 1.5;
  const double ref = 0.2096452;
  s.grid.dx = 0.02;
  EXPECT_LT(std::abs(contact_speed(s) - ref) / ref, 3e-3);
  for (double dx : {0.01, 0.005}) {
    s.grid.dx = dx;
    EXPECT_LT(std::abs(contact_speed(s) - ref) / ref, 5e-4) << "dx " << dx;
  }
}

namespace {

// Standing Rayleigh wave, an exact solution of the traction-free half-space
// (SW4-style verification with a known solution): potentials
//   phi = A e^{-k p y} cos(k x - w t) + (w -> -w),  psi = B e^{-k s y} sin(k x - w t) + (w -> -w)
// with p = sqrt(1 - cR^2), s = sqrt(1 - cR^2/kappa), w = k cR, B = -2 p A / (1 + s^2)
// (sigma_xy = 0; sigma_yy = 0 is the Rayleigh equation), u = phi_x + psi_y, v = phi_y - psi_x:
//   u = -2k (A e^{-kpy} + B s e^{-ksy}) sin(kx) cos(wt),  v = -2k (A p e^{-kpy} + B e^{-ksy}) cos(kx)
//   cos(wt).
struct RayleighWave {
  double kappa, k, A = 1e-3;
  double cR = analytic::rayleigh_speed(kappa);
  double p = std::sqrt(1 - cR * cR), s = std::sqrt(1 - cR * cR / kappa);
  double B = -2 * p * A / (1 + s * s);
  double u(double x, double y, double t) const {
    return -2 * k * (A * std::exp(-k * p * y) + B * s * std::exp(-k * s * y)) * std::sin(k * x) *
           std::cos(k * cR * t);
  }
  double v(double x, double y, double t) const {
    return -2 * k * (A * p * std::exp(-k * p * y) + B * std::exp(-k * s * y)) * std::cos(k * x) *
           std::cos(k * cR * t);
  }
};

// Max error of the surface displacement on x <= 1 at t = 0.5, where no
// disturbance from the clamped far boundaries (x = 2, y = 1.5) has arrived.
double rayleigh_error(double dx, SurfaceScheme scheme) {
  const RayleighWave w{0.3, 2 * std::numbers::pi / 0.5};
  Scene s;
  s.grid.dx = dx;
  s.grid.width = 2.0;
  s.grid.depth = 1.5;
  s.boundary.far = FarBoundary::Fixed;
  s.scheme.surface = scheme;
  s.scheme.active_region = false;
  s.time.t_end = 0.5;
  Simulation sim(s);
  SimulationTestAccess::disable_contact(sim);
  const int nx = sim.nx(), ny = sim.ny();
  std::vector<double> u(static_cast<size_t>(nx) * ny), v(u.size()), up(u.size()), vp(u.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const size_t k = static_cast<size_t>(j) * nx + i;
      u[k] = w.u(i * dx, j * dx, 0.0);
      v[k] = w.v(i * dx, j * dx, 0.0);
      up[k] = w.u(i * dx, j * dx, -sim.dt());
      vp[k] = w.v(i * dx, j * dx, -sim.dt());
    }
  SimulationTestAccess::set_state(sim, u, v, up, vp);
  while (!sim.finished())
    sim.step();
  double err = 0, scale = 0;
  for (int i = 0; i * dx <= 1.0; ++i) {
    const double x = i * dx;
    err = std::max({err, std::abs(sim.surface().u[i] - w.u(x, 0, sim.time())),
                    std::abs(sim.surface().v[i] - w.v(x, 0, sim.time()))});
    scale = std::max(scale, std::abs(w.v(x, 0, 0)));
  }
  return err / scale;
}

} // namespace

// The exact Rayleigh wave at three resolutions: the SBP closure converges at
// second order (measured errors 2.5e-2, 6.6e-3, 1.65e-3 at d/50..d/200:
// order 1.96), the paper's closure at first (0.17, 0.083, 0.041: order 1.03).
TEST(Convergence, RayleighWaveOrder) {
  const std::vector<double> h{0.02, 0.01, 0.005};
  std::vector<double> sbp, paper;
  for (double dx : h) {
    sbp.push_back(rayleigh_error(dx, SurfaceScheme::Sbp));
    paper.push_back(rayleigh_error(dx, SurfaceScheme::Paper));
  }
  EXPECT_TRUE(converges_at_order(2.0, 0.1, h, sbp)) << "sbp";
  EXPECT_TRUE(converges_at_order(1.0, 0.2, h, paper)) << "paper";
  EXPECT_LT(sbp.back(), 0.01);
}
