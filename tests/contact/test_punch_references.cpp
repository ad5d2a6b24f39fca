/// @file test_punch_references.cpp
/// The punches no other test checks against a reference, each against one:
/// the power law h = k x^n with n = 2 and a profile table sampled from a
/// parabola are the parabola h = b x^2 (profile, edge and a whole Fig. 7 run,
/// whose contact speed relation (P) gives: alpha = 0.2096452, docs/method.md
/// section 4); the load estimate of the subsonic wedge's contact speed,
/// P / (pi A t), against relation (19).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "indentlab/analytic.hpp"
#include "indentlab/punch.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"

#include "support/convergence_order.hpp"

using namespace indentlab;

namespace {

constexpr double kB = 0.4;            // Fig. 7's parabola, b d
constexpr double kAlphaP = 0.2096452; // relation (P) for Fig. 7 (docs/method.md section 4)

Scene fig7(double dx) {
  Scene s = scene_from_preset("fig7");
  s.output.snapshot_interval = 0;
  s.grid.width = s.grid.depth = 1.5;
  s.grid.dx = dx;
  s.scheme.threads = 1;
  return s;
}

Scene as_power_law(Scene s) {
  s.punch.shape = PunchShape::Power;
  s.punch.k = kB;
  s.punch.n = 2.0;
  return s;
}

// The parabola b x^2 sampled every spacing from 0 to x_end, as a profile table.
Scene as_table(Scene s, double spacing, double x_end) {
  s.punch.shape = PunchShape::Profile;
  s.punch.points.clear();
  for (int k = 0; k * spacing <= x_end + 1e-12; ++k)
    s.punch.points.emplace_back(k * spacing, kB * (k * spacing) * (k * spacing));
  return s;
}

// Largest |h_table(x) - b x^2| over [0, x_end) on a fine sampling.
double table_error(double spacing, double x_end) {
  const Punch table(as_table(fig7(0.02), spacing, x_end));
  double e = 0;
  for (double x = 0; x < x_end; x += spacing / 64)
    e = std::max(e, std::abs(table.profile(x) - kB * x * x));
  return e;
}

} // namespace

// n = 2: the power law's profile and edge are the parabola's to round-off,
// and so is a whole run (load and edge at every step to 1e-12 relative);
// its contact speed is relation (P)'s within the parabola's own measured
// error at d/50 (1.8e-3, test_validation's ParabolaContactSpeed; 3e-3 there).
TEST(PunchReferences, PowerLawOfExponentTwoIsTheParabola) {
  const Scene parabola = fig7(0.02);
  const Punch p(parabola), q(as_power_law(parabola));
  for (double x = 0; x <= 1.5; x += 0.0137) {
    EXPECT_NEAR(q.profile(x), p.profile(x), 4e-16 * std::max(1.0, p.profile(x))) << x;
    EXPECT_NEAR(q.edge_at(kB * x * x), p.edge_at(kB * x * x), 4e-16 * std::max(1.0, x)) << x;
  }
  Simulation a(parabola), b(as_power_law(parabola));
  double worst = 0;
  while (!a.finished()) {
    a.step();
    b.step();
    worst = std::max({worst, std::abs(a.load() - b.load()) / std::max(1e-300, std::abs(a.load())),
                      std::abs(a.edge_subgrid() - b.edge_subgrid())});
  }
  EXPECT_LT(worst, 1e-12);
  const double alpha = run_scene(as_power_law(parabola), {}).contact_speed;
  std::printf("power n = 2: worst load/edge difference from the parabola %.1e; alpha %.7f, (P) %.7f\n", worst,
              alpha, kAlphaP);
  EXPECT_LT(std::abs(alpha - kAlphaP) / kAlphaP, 3e-3);
}

// A table sampled from b x^2 every D: Fritsch-Carlson's harmonic-mean slopes
// of a quadratic are 2 b x_k - b D^2 / (2 x_k), the end slope at 0 the secant
// b D (the parabola's is 0); the Hermite basis functions h10, h11 are at most
// 4/27, so the table is within (4/27) D (b D + b D / 2) = (2/9) b D^2 of the
// parabola (the first interval), and the error falls as D^2. Measured:
// 1.92e-6 and 4.81e-7 at D = 0.005 and 0.0025 (0.86 of the bound). A run with
// the table at D = h/4 gives relation (P)'s contact speed as the parabola does
// (measured: the same 0.2100284 to seven digits, 1.8e-3 above (P) at d/50).
TEST(PunchReferences, ProfileTableOfAParabolaIsTheParabola) {
  const std::vector<double> D{0.005, 0.0025};
  std::vector<double> err;
  for (double d : D) {
    err.push_back(table_error(d, 1.0));
    EXPECT_LT(err.back(), 2.0 / 9.0 * kB * d * d) << "D " << d;
  }
  EXPECT_TRUE(indentlab::testing::converges_at_order(2.0, 0.1, D, err));
  const Scene parabola = fig7(0.02);
  const double alpha_parabola = run_scene(parabola, {}).contact_speed;
  const double alpha_table = run_scene(as_table(parabola, 0.005, 1.5), {}).contact_speed;
  std::printf("table: profile errors %.2e %.2e; alpha %.7f (parabola %.7f, (P) %.7f)\n", err[0], err[1],
              alpha_table, alpha_parabola, kAlphaP);
  EXPECT_LT(std::abs(alpha_table - kAlphaP) / kAlphaP, 3e-3);
  EXPECT_LT(std::abs(alpha_table - alpha_parabola), 1e-4);
}

// The load estimate of the subsonic wedge (Fig. 2): P = pi A alpha t under
// (18), so the summary's contact_speed_load, the slope of P over pi A, is
// relation (19)'s alpha. Measured relative errors at d/50, d/100, d/200:
// 1.13e-3, 1.02e-4, 3.64e-5 (fitted order 2.5): each within 1.5 x the
// measured constant times h^2 (2.8 h^2 at d/50), and order 2 - 0.3.
TEST(PunchReferences, LoadEstimateOfTheWedgeIsRelation19) {
  const double ref = *analytic::wedge_alpha(0.3, 0.1, 0.0273861);
  const std::vector<double> h{0.02, 0.01, 0.005};
  std::vector<double> err;
  for (double dx : h) {
    Scene s = scene_from_preset("fig2");
    s.output.snapshot_interval = 0;
    s.grid.width = s.grid.depth = 1.3;
    s.grid.dx = dx;
    s.scheme.threads = 1;
    const RunSummary r = run_scene(s, {});
    ASSERT_TRUE(r.contact_speed_load.has_value());
    err.push_back(std::abs(*r.contact_speed_load - ref) / ref);
    EXPECT_LT(err.back(), 1.5 * 2.8 * dx * dx) << "dx " << dx;
  }
  std::printf("load estimate: relative errors %.2e %.2e %.2e against (19) %.7f\n", err[0], err[1], err[2],
              ref);
  EXPECT_TRUE(indentlab::testing::converges_at_order(2.0, 0.3, h, err));
}
