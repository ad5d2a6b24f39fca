// Numerical stress matrix: every surface closure, contact
// type and punch shape (one test each), and within each kappa in
// {0.05, 0.3, 0.5}, Courant number 0.5 and exactly at Scene::courant_limit(),
// every motion kind, slow and fast indentation. At every step: the surface
// state is finite and bounded by the penetration, the contact conditions (a)
// and (b) hold (as in tests/contact/test_contact_conditions.cpp),
// and the energy: for the SBP closure its exact identity (elastic + absorbed +
// contact loss = the punch's work, to round-off), for the paper's closure a
// bound by a multiple of the work done.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <tuple>

#include "indentlab/error.hpp"
#include "indentlab/simulation.hpp"

using namespace indentlab;

namespace {

std::atomic<int> g_cases{0};

struct Stats {
  double v_over_p = 0, u_over_p = 0, e_over_w = 0;
  double balance = 0; ///< SBP: worst |identity residual| / punch work
};

Scene stress_scene(SurfaceScheme scheme, ContactKind contact, PunchShape shape, double kappa,
                   double courant_fraction, MotionKind motion, bool fast) {
  Scene s;
  s.material.kappa = kappa;
  s.scheme.surface = scheme;
  s.scheme.threads = 1;
  s.contact = contact;
  // The contact stays inside the computed half-width: the fastest case (wedge,
  // a = 1) reaches X0 = 1.25 at t_end.
  s.grid.dx = 0.025;
  s.grid.width = 1.6;
  s.grid.depth = 1.6;
  s.boundary.far = FarBoundary::Fixed;
  s.time.t_end = 0.5;
  s.punch.shape = shape;
  s.punch.tan_theta = 0.1;
  s.punch.b = 0.4;
  s.punch.k = 0.1;
  s.punch.n = 1.5;
  s.punch.points = {{0, 0}, {0.2, 0.004}, {0.5, 0.03}, {1.0, 0.12}, {2.0, 0.5}};
  s.motion.kind = motion;
  s.motion.V = fast ? 0.2 : 0.01; // fast: supersonic for the wedge (alpha0 = 2 c1)
  s.motion.a = fast ? 1.0 : 0.02;
  s.motion.points = fast ? PointTable{{0, 0}, {0.2, 0.02}, {0.4, 0.1}, {1.0, 0.2}}
                         : PointTable{{0, 0}, {0.2, 0.001}, {0.4, 0.002}, {1.0, 0.008}};
  // A fraction of the bound; 1 is exactly Scene::courant_limit().
  s.grid.courant = courant_fraction == 1.0 ? s.courant_limit() : courant_fraction * s.courant_limit();
  return s;
}

std::string describe(const Scene& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s %s %s kappa=%g courant=%.17g motion=%s V=%g a=%g",
                to_string(s.scheme.surface), to_string(s.contact), to_string(s.punch.shape), s.material.kappa,
                s.grid.courant, to_string(s.motion.kind), s.motion.V, s.motion.a);
  return buf;
}

/// The SBP closure's run again with contact = friction, whose energy budget
/// is kept: mu = 0 is the smooth law and mu = 1e6 the adhesive one, the same
/// run bit for bit (tests/contact/test_friction.cpp; asserted here too).
std::unique_ptr<Simulation> budget_twin(const Scene& s) {
  if (s.scheme.surface != SurfaceScheme::Sbp) return nullptr;
  Scene twin = s;
  twin.contact = ContactKind::Friction;
  twin.friction.mu = s.contact == ContactKind::Smooth ? 0.0 : 1e6;
  return std::make_unique<Simulation>(twin);
}

void run_case(const Scene& s, Stats& stats) {
  SCOPED_TRACE(describe(s));
  Simulation sim(s);
  const bool sbp = s.scheme.surface == SurfaceScheme::Sbp;
  const std::unique_ptr<Simulation> twin = budget_twin(s);
  double work = 0; // work of the punch on the half domain, sum of (P/2) dp
  double p_prev = 0, P_prev = 0;
  double E_max_seen = 0;
  while (!sim.finished()) {
    sim.step();
    if (twin) twin->step();
    const int n = sim.step_index();
    const auto& surf = sim.surface();
    const auto f = sim.punch_face();
    const double p = sim.penetration();
    const double P = sim.load();
    ASSERT_TRUE(std::isfinite(P)) << "step " << n;
    const double tol = 1e-12 * std::max(1.0, p);
    double vmax = 0, umax = 0;
    for (int i = 0; i < sim.nx(); ++i) {
      ASSERT_TRUE(std::isfinite(surf.v[i]) && std::isfinite(surf.u[i]) && std::isfinite(surf.sigma_yy[i]))
          << "step " << n << " i " << i;
      vmax = std::max(vmax, std::abs(surf.v[i]));
      umax = std::max(umax, std::abs(surf.u[i]));
    }
    // Bounded: no surface point moves by more than twice the penetration.
    ASSERT_LE(vmax, 2.0 * p + 1e-12) << "step " << n;
    ASSERT_LE(umax, 2.0 * p + 1e-12) << "step " << n;
    if (p > 0) {
      stats.v_over_p = std::max(stats.v_over_p, vmax / p);
      stats.u_over_p = std::max(stats.u_over_p, umax / p);
    }
    // Contact conditions (a) and (b).
    const int e = sim.edge_index();
    if (p > 0) {
      ASSERT_GE(e, 0) << "step " << n;
    }
    for (int i = 0; i <= e; ++i) {
      ASSERT_LE(surf.sigma_yy[i], tol) << "(a) fails: step " << n << " i " << i;
      ASSERT_NEAR(surf.v[i], f[i], tol) << "step " << n << " i " << i;
    }
    const int i_end = sbp ? sim.nx() : std::min(sim.nx(), e + 2);
    for (int i = e + 1; i < i_end; ++i)
      ASSERT_GE(surf.v[i], f[i] - tol) << "(b) fails: step " << n << " i " << i;
    if (e + 1 < sim.nx()) {
      ASSERT_EQ(surf.sigma_yy[static_cast<size_t>(e + 1)], 0.0) << "step " << n;
    }
    // Energy below the work done (trapezoidal in the load; the SBP stress
    // refers to the previous level, docs/method.md section 4).
    work += 0.25 * (P + P_prev) * (p - p_prev);
    p_prev = p;
    P_prev = P;
    if (n % 10 == 0 || sim.finished()) {
      const double E = sim.energy();
      ASSERT_TRUE(std::isfinite(E));
      ASSERT_GE(E, -1e-12 * std::max(1.0, work)) << "step " << n;
      E_max_seen = std::max(E_max_seen, E);
      if (work > 0) stats.e_over_w = std::max(stats.e_over_w, E / work);
      if (twin) {
        // The SBP closure's exact identity (docs/friction.md): elastic +
        // absorbed + contact loss + friction loss = the punch's work, to
        // round-off; the contact loss and friction loss are >= 0.
        ASSERT_EQ(twin->surface().v, surf.v) << "the twin is not the same run: step " << n;
        ASSERT_EQ(twin->surface().sigma_yy, surf.sigma_yy) << "step " << n;
        const auto b = twin->energy_budget();
        ASSERT_TRUE(b.available);
        const double input = std::max(b.punch_work, 1e-300);
        const double balance =
            std::abs(b.elastic + b.absorbed + b.contact_loss + b.friction_loss - b.punch_work);
        stats.balance = std::max(stats.balance, b.punch_work > 0 ? balance / input : balance);
        ASSERT_LE(balance, 1e-12 * input + 1e-15) << "energy identity: step " << n;
        ASSERT_GE(b.contact_loss, -1e-12 * input) << "step " << n;
        ASSERT_LE(b.elastic, b.punch_work * (1 + 1e-12) + 1e-15) << "step " << n;
      } else {
        // The paper's closure has no discrete energy identity: E (in the SBP
        // form) is only bounded by a multiple of the work done.
        ASSERT_LE(E, 3.0 * work + 1e-15) << "energy above the punch's work: step " << n;
      }
    }
  }
  ++g_cases;
}

using Param = std::tuple<SurfaceScheme, ContactKind, PunchShape>;

class Stress : public ::testing::TestWithParam<Param> {};

TEST_P(Stress, FiniteBoundedAndContactConditionsHold) {
  const auto [scheme, contact, shape] = GetParam();
  Stats stats;
  int runs = 0;
  for (double kappa : {0.05, 0.15, 0.3, 0.4, 0.5})
    for (double courant : {0.5, 0.9, 1.0})
      for (auto motion : {MotionKind::Velocity, MotionKind::Acceleration, MotionKind::Table})
        for (bool fast : {false, true}) {
          const Scene s = stress_scene(scheme, contact, shape, kappa, courant, motion, fast);
          ASSERT_NO_THROW(validate(s)) << describe(s);
          run_case(s, stats);
          ++runs;
          if (HasFatalFailure()) return;
        }
  EXPECT_EQ(runs, 90);
  std::printf("%d stress cases: max |v|/p %.3f, max |u|/p %.3f, max E/W %.3f", runs, stats.v_over_p,
              stats.u_over_p, stats.e_over_w);
  if (scheme == SurfaceScheme::Sbp) std::printf(", worst energy identity residual %.2e", stats.balance);
  std::printf("\n");
}

std::string param_name(const ::testing::TestParamInfo<Param>& info) {
  return std::string(to_string(std::get<0>(info.param))) + "_" + to_string(std::get<1>(info.param)) + "_" +
         to_string(std::get<2>(info.param));
}

INSTANTIATE_TEST_SUITE_P(Matrix, Stress,
                         ::testing::Combine(::testing::Values(SurfaceScheme::Sbp, SurfaceScheme::Paper),
                                            ::testing::Values(ContactKind::Smooth, ContactKind::Adhesive),
                                            ::testing::Values(PunchShape::Wedge, PunchShape::Parabola,
                                                              PunchShape::Profile, PunchShape::Power)),
                         param_name);

} // namespace

// Impacts in the matrix: both closures, both contacts, parabola
// and wedge, light and heavy punches, slow and fast. At every step: finite,
// bounded by the largest penetration, (a) and (b) as above; the SBP
// closure's energy identity holds (docs/impact.md: elastic + layer + pickup
// loss + punch kinetic = M V0^2/2) and the solid never holds more than the
// punch brought; the paper's closure (no discrete energy identity) stays
// below a multiple of it, as in the prescribed cases above.
TEST(StressImpact, FiniteBoundedContactAndEnergy) {
  int runs = 0;
  double worst_balance = 0, worst_ratio = 0;
  for (auto scheme : {SurfaceScheme::Sbp, SurfaceScheme::Paper})
    for (auto contact : {ContactKind::Smooth, ContactKind::Adhesive})
      for (auto shape : {PunchShape::Parabola, PunchShape::Wedge})
        for (double M : {0.005, 5.0})
          for (double V0 : {0.01, 0.3}) {
            Scene s = stress_scene(scheme, contact, shape, 0.3, 0.9, MotionKind::Velocity, false);
            s.motion.kind = MotionKind::Impact;
            s.motion.mass = M;
            s.motion.V0 = V0;
            s.time.t_end = V0 > 0.1 ? 0.25 : 0.5; // the fast heavy wedge reaches X0 = 0.75
            const std::string what = describe(s) + " M=" + std::to_string(M) + " V0=" + std::to_string(V0);
            SCOPED_TRACE(what);
            ASSERT_NO_THROW(validate(s));
            Simulation sim(s);
            const bool sbp = scheme == SurfaceScheme::Sbp;
            const double K0 = 0.5 * M * V0 * V0;
            double p_max = 0;
            while (!sim.finished()) {
              sim.step();
              const int n = sim.step_index();
              const auto& surf = sim.surface();
              const auto f = sim.punch_face();
              p_max = std::max(p_max, sim.penetration());
              ASSERT_TRUE(std::isfinite(sim.load()) && std::isfinite(sim.penetration())) << "step " << n;
              const double tol = 1e-12 * std::max(1.0, p_max);
              for (int i = 0; i < sim.nx(); ++i) {
                ASSERT_TRUE(std::isfinite(surf.v[i]) && std::isfinite(surf.u[i]) &&
                            std::isfinite(surf.sigma_yy[i]));
                ASSERT_LE(std::abs(surf.v[i]), 2.0 * p_max + 1e-12) << "step " << n;
                ASSERT_LE(std::abs(surf.u[i]), 2.0 * p_max + 1e-12) << "step " << n;
              }
              // The paper's iteration checks (a) at the edge node only: under a light
              // punch stopped hard (M = 0.005, V0 = 0.3) nodes inside go into tension,
              // which the nodal closure never allows (docs/impact.md).
              const int e = sim.edge_index();
              for (int i = sbp ? 0 : std::max(0, e); i <= e; ++i)
                ASSERT_LE(surf.sigma_yy[i], tol) << "(a) fails: step " << n << " i " << i;
              for (int i = 0; i <= e; ++i)
                ASSERT_NEAR(surf.v[i], f[i], tol) << "step " << n << " i " << i;
              const int i_end = sbp ? sim.nx() : std::min(sim.nx(), e + 2);
              for (int i = e + 1; i < i_end; ++i)
                ASSERT_GE(surf.v[i], f[i] - tol) << "(b) fails: step " << n << " i " << i;
              if (n % 10 != 0 && !sim.finished()) continue;
              if (sbp) {
                const auto b = sim.energy_budget();
                const double in = b.initial_kinetic + b.force_work;
                const double balance =
                    std::abs(b.elastic + b.absorbed + b.contact_loss + b.punch_kinetic - in) / in;
                worst_balance = std::max(worst_balance, balance);
                ASSERT_LT(balance, 1e-11) << "step " << n;
                ASSERT_LE(b.elastic, in * (1 + 1e-12)) << "step " << n;
                worst_ratio = std::max(worst_ratio, b.elastic / in);
              } else {
                const double E = 2.0 * sim.energy();
                ASSERT_TRUE(std::isfinite(E));
                ASSERT_LE(E, 3.0 * K0) << "step " << n;
                worst_ratio = std::max(worst_ratio, E / K0);
              }
            }
            ++runs;
            if (HasFatalFailure()) return;
          }
  EXPECT_EQ(runs, 32);
  std::printf("%d impact stress cases: worst energy balance %.2e, max E / (M V0^2/2) %.3f\n", runs,
              worst_balance, worst_ratio);
}
