// The edge-speed readout (the status panel's "da/dt = ... c1  <regime>"): a
// speed that rounds to zero at the shown precision reads "standing", printed
// as 0.0000 and never as "-0.0000 receding" (seen in an r-z run whose contact
// radius had stopped); a speed that shows as negative reads "receding"; any
// other the regime of classify_speed against cR, c2, c1.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "indentlab/analytic.hpp"
#include "indentlab/events.hpp"
#include "indentlab/gui/speed_gauge.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

namespace {

using indentlab::gui::speed_readout;

TEST(SpeedReadout, ATinyNegativeSpeedIsStandingNotMinusZero) {
  for (double a : {-4.9e-5, -1e-9, -0.0, 0.0, 1e-9, 4.9e-5}) {
    const auto r = speed_readout(a, 0.3, 4);
    EXPECT_EQ(r.number.toStdString(), "0.0000") << a;
    EXPECT_EQ(r.word.toStdString(), "standing") << a;
  }
  // At 2 decimals the same rule at its own precision.
  EXPECT_EQ(speed_readout(-0.004, 0.3, 2).number.toStdString(), "0.00");
  EXPECT_EQ(speed_readout(-0.004, 0.3, 2).word.toStdString(), "standing");
}

TEST(SpeedReadout, ANegativeSpeedThatShowsIsReceding) {
  const auto r = speed_readout(-5.1e-5, 0.3, 4);
  EXPECT_EQ(r.number.toStdString(), "-0.0001");
  EXPECT_EQ(r.word.toStdString(), "receding");
  EXPECT_EQ(speed_readout(-0.25, 0.3, 4).word.toStdString(), "receding");
}

TEST(SpeedReadout, PositiveSpeedsNameTheirRegime) {
  const double kappa = 0.3, cR = indentlab::analytic::rayleigh_speed(kappa);
  EXPECT_EQ(speed_readout(5.1e-5, kappa).word.toStdString(), "sub-Rayleigh");
  EXPECT_EQ(speed_readout(0.5 * cR, kappa).word.toStdString(), "sub-Rayleigh");
  EXPECT_EQ(speed_readout(0.5 * (cR + std::sqrt(kappa)), kappa).word.toStdString(), "transonic (cR..c2)");
  EXPECT_EQ(speed_readout(0.8, kappa).word.toStdString(), "transonic (c2..c1)");
  EXPECT_EQ(speed_readout(1.7, kappa).word.toStdString(), "supersonic");
  EXPECT_EQ(speed_readout(1.7, kappa).number.toStdString(), "1.7000");
}

} // namespace

// The live readout's estimator (live_edge_speed) at every step a user can
// stop at, against the run's own history differentiated independently:
//  - an impact of a sphere (r-z, through the rebound) against the Hertz rate
//    d/dt sqrt(R p(t)) of the punch's own recorded penetration (the contact
//    radius of the run follows sqrt(R p) to a few per cent; p(t) is smooth,
//    where the sub-grid edge is a staircase of its grid cells);
//  - an impact of a cylinder (plane, through the rebound) against a centred
//    difference of the recorded X over at least a cell on either side;
//  - supersonic pressing (a wedge in plane strain, a cone in r-z), where the
//    contact is the geometric one: X = V t / tan_theta exactly.
// Nothing here depends on the wall time: the runs are stepped to the end.
namespace {

using indentlab::gui::live_edge_speed;
using indentlab::gui::speed_readout;

struct History {
  std::vector<double> t, X, p;
  double h = 0, dt = 0;
};

History run(indentlab::Scene scene) {
  scene.scheme.threads = 1;
  indentlab::Simulation sim(scene);
  History out;
  out.h = sim.h();
  out.dt = sim.dt();
  while (!sim.finished()) {
    sim.step();
    out.t.push_back(sim.time());
    out.X.push_back(sim.edge_subgrid());
    out.p.push_back(sim.penetration());
  }
  return out;
}

// The shortest window the readout takes for impacts and tables (main_window.cpp).
constexpr double kImpactWindow = 2 * indentlab::kEdgeSpeedWindow;

// What the readout showed before: the lessons' smoothing, its newest complete
// window (a fixed 0.1 d/c1).
double old_readout(const History& r, std::size_t n) {
  const double from = r.t[n - 1] - 3 * indentlab::kEdgeSpeedWindow;
  const auto k0 = static_cast<long>(std::lower_bound(r.t.begin(), r.t.begin() + static_cast<long>(n), from) -
                                    r.t.begin());
  const auto s = indentlab::smoothed_edge_speed(
      std::vector<double>(r.t.begin() + k0, r.t.begin() + static_cast<long>(n)),
      std::vector<double>(r.X.begin() + k0, r.X.begin() + static_cast<long>(n)));
  return s.speed.empty() ? NAN : s.speed.back();
}

// The readout's word for speed a: what a user reads.
std::string word(double a) {
  return speed_readout(a, 0.3, 4).word.toStdString();
}

TEST(LiveEdgeSpeed, SphereImpactReadsTheHertzRateOfItsOwnPenetrationThroughTheRebound) {
  indentlab::Scene scene = indentlab::scene_from_preset("impact_sphere");
  const History r = run(scene);
  const double R = scene.punch.radius;
  const double p_max = *std::max_element(r.p.begin(), r.p.end());
  int checked = 0, receding = 0, old_wrong = 0;
  double worst = 0;
  for (std::size_t n = 3; n + 1 < r.t.size(); ++n) {
    const std::size_t k = n - 1;
    if (r.X[k] < 0 || r.p[k] < 0.25 * p_max || r.p[k - 1] <= 0) continue;
    // d sqrt(R p)/dt by a centred difference of the recorded p.
    const double ref = (std::sqrt(R * r.p[k + 1]) - std::sqrt(R * r.p[k - 1])) / (r.t[k + 1] - r.t[k - 1]);
    if (std::abs(ref) < 0.01) continue; // about the maximum approach: standing or either way
    const auto a = live_edge_speed(r.t, r.X, n, r.h, kImpactWindow);
    ASSERT_TRUE(a.has_value()) << "step " << k;
    ++checked;
    receding += ref < 0;
    const std::string expected = ref < 0 ? "receding" : "sub-Rayleigh";
    EXPECT_EQ(word(*a), expected) << "step " << k << " t " << r.t[k] << ": " << *a << " against " << ref;
    worst = std::max(worst, std::abs(*a / ref - 1));
    const double o = old_readout(r, n);
    old_wrong += !(std::isfinite(o) && word(o) == expected && std::abs(o / ref - 1) <= 0.6);
  }
  // The staircase of the cells (the sub-grid edge stands on each cell for up
  // to a third of its passage) and the window's lag: at most 0.6 off
  // (measured 0.45 at this grid), i.e. the right digit of the speed's size.
  EXPECT_LE(worst, 0.6);
  EXPECT_GT(checked, 500);
  EXPECT_GT(receding, 200);
  // The old fixed window fails this (it read 0.0000 "standing" at step 300).
  EXPECT_GT(old_wrong, 50);
  const double o300 = old_readout(r, 301);
  EXPECT_EQ(word(o300), "standing");
  const auto a300 = live_edge_speed(r.t, r.X, 301, r.h, kImpactWindow);
  ASSERT_TRUE(a300);
  EXPECT_EQ(word(*a300), "sub-Rayleigh");
  std::printf(
      "impact_sphere: %d stop steps (%d receding), worst |a/ref - 1| = %.3f; step 300: %.4f (Hertz rate "
      "%.4f, old readout %.4f); old readout off at %d\n",
      checked, receding, worst, *a300,
      (std::sqrt(R * r.p[301]) - std::sqrt(R * r.p[299])) / (r.t[301] - r.t[299]), o300, old_wrong);
}

// Centred difference of X over the nearest symmetric span of at least 0.1 d/c1
// with the edge a cell away on each side; NAN near the ends or a separation.
double centred_rate(const History& r, std::size_t k) {
  for (std::size_t d = 1; d <= k && k + d < r.t.size(); ++d) {
    if (r.X[k - d] < 0 || r.X[k + d] < 0) return NAN;
    if (r.t[k + d] - r.t[k - d] >= kImpactWindow && std::abs(r.X[k + d] - r.X[k]) >= r.h &&
        std::abs(r.X[k] - r.X[k - d]) >= r.h)
      return (r.X[k + d] - r.X[k - d]) / (r.t[k + d] - r.t[k - d]);
  }
  return NAN;
}

TEST(LiveEdgeSpeed, CylinderImpactFollowsTheCentredRateOfItsEdgeThroughTheRebound) {
  const History r = run(indentlab::scene_from_preset("impact_cylinder"));
  int checked = 0, receding = 0;
  double worst = 0;
  for (std::size_t n = 3; n + 1 < r.t.size(); ++n) {
    const std::size_t k = n - 1;
    const double ref = centred_rate(r, k);
    if (!std::isfinite(ref) || std::abs(ref) < 0.05) continue;
    const auto a = live_edge_speed(r.t, r.X, n, r.h, kImpactWindow);
    ASSERT_TRUE(a.has_value()) << "step " << k;
    ++checked;
    receding += ref < 0;
    if (ref < 0)
      EXPECT_EQ(word(*a), "receding") << "step " << k;
    else
      EXPECT_NE(word(*a), "receding") << "step " << k;
    EXPECT_NE(word(*a), "standing") << "step " << k;
    worst = std::max(worst, std::abs(std::log(*a / ref)));
  }
  // The edge decelerates from 1.6 c1 to 0.8 c1 in the first 0.05 d/c1 and
  // turns within a cell at t = 0.33: the one-sided window's lag (half of
  // its 0.1 d/c1) against the centred difference puts the readout up to a
  // factor 1.72 (measured) from it; a factor 2 is the claim.
  EXPECT_LE(worst, std::log(2.0));
  EXPECT_GT(checked, 100);
  EXPECT_GT(receding, 50);
  std::printf("impact_cylinder: %d stop steps (%d receding), worst factor %.3f\n", checked, receding,
              std::exp(worst));
}

// Supersonic pressing: the contact is the geometric one, X = V t / tan_theta.
void expect_geometric(indentlab::Scene scene) {
  const double speed = scene.motion.V / scene.punch.tan_theta;
  const History r = run(scene);
  int checked = 0;
  double worst = 0;
  for (std::size_t n = 10; n <= r.t.size(); ++n) {
    const double window = std::max(0.2 * r.t[n - 1], 8 * r.dt);
    const auto a = live_edge_speed(r.t, r.X, n, r.h, window);
    ASSERT_TRUE(a.has_value()) << "step " << n - 1;
    worst = std::max(worst, std::abs(*a / speed - 1));
    ++checked;
  }
  // The sub-grid edge of a supersonic contact is a line to rounding.
  EXPECT_LE(worst, 0.02) << checked << " steps";
  std::printf("%s: %d stop steps, worst |a/(V/tan_theta) - 1| = %.2e\n", scene.name.c_str(), checked, worst);
}

TEST(LiveEdgeSpeed, SupersonicWedgeAndConeReadTheGeometricSpeed) {
  indentlab::Scene wedge = indentlab::scene_from_preset("fig2");
  indentlab::apply_set(wedge, "motion.V=0.15"); // X = 1.5 t
  indentlab::apply_set(wedge, "grid.dx=0.02");
  indentlab::apply_set(wedge, "time.t_end=0.6");
  expect_geometric(wedge);
  indentlab::Scene cone = indentlab::scene_from_preset("indent_cone");
  indentlab::apply_set(cone, "motion.V=0.3"); // a = 1.5 t
  indentlab::apply_set(cone, "grid.width=2");
  indentlab::apply_set(cone, "grid.depth=2");
  indentlab::apply_set(cone, "time.t_end=0.6");
  expect_geometric(cone);
}

TEST(LiveEdgeSpeed, NoSpeedWithoutContact) {
  const std::vector<double> t{0.1, 0.2, 0.3, 0.4}, X{0.1, 0.2, 0.3, -1};
  EXPECT_FALSE(live_edge_speed(t, X, 4, 0.02, 0.1));
  EXPECT_FALSE(live_edge_speed(t, X, 2, 0.02, 0.1));
  EXPECT_NEAR(*live_edge_speed(t, X, 3, 0.02, 0.1), 1.0, 1e-12);
}

} // namespace
