// Fig. 6 (a wedge pressed with p = a t^2 / 2, a d / c1^2 = 0.08): the time
// at which the contact edge's smoothed speed (events.hpp: the least-squares
// slope of X over t +- 0.05) passes cR, measured at six grids with both
// closures: its convergence, the Richardson limit of each closure, the two
// limits' agreement, and each limit against the independent reference of
// scripts/lamb_contact_bie.py, a boundary-integral model built on Lamb's
// exact surface response (label: slow). docs/engineering/fig6_crossing.md
// has the measurements.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "indentlab/analytic.hpp"
#include "indentlab/events.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

#include "support/convergence_order.hpp"

using namespace indentlab;
using indentlab::testing::converges_at_order;

namespace {

/// The first time the smoothed edge speed of fig6 at grid dx passes cR.
/// The run stops at t = 0.62 (crossings up to t = 0.57 are seen: the
/// smoothing window must be complete) on a domain whose damping layer
/// starts at 0.65, beyond the P front at t = 0.62: nothing the layer does
/// reaches the surface before the run ends.
double rayleigh_crossing(double dx, SurfaceScheme scheme) {
  Scene s = scene_from_preset("fig6");
  s.grid.dx = dx;
  s.grid.width = s.grid.depth = 0.65 + s.boundary.layer_cells * dx;
  s.time.t_end = 0.62;
  s.scheme.surface = scheme;
  s.scheme.threads = 1;
  s.output.snapshot_interval = 0;
  Simulation sim(s);
  std::vector<double> t, X;
  while (!sim.finished()) {
    sim.step();
    t.push_back(sim.time());
    X.push_back(sim.edge_subgrid());
  }
  for (const Event& e : edge_speed_events(t, X, s.material.kappa))
    if (e.kind == EventKind::EdgeCrossesRayleigh) return e.t;
  ADD_FAILURE() << "no Rayleigh crossing at dx " << dx;
  return NAN;
}

/// Crossing times at a sequence of grids h (coarse to fine, halving) and
/// their Richardson limit from the three finest at the order they show.
struct Crossings {
  std::vector<double> h;     ///< grid (d)
  std::vector<double> t;     ///< crossing time at each grid
  std::vector<double> diffs; ///< t(h) - t(h/2)
  double order = 0;          ///< log2 of the ratio of the last two differences
  double correction = 0;     ///< last difference / (2^order - 1)
  double limit = 0;          ///< finest crossing minus the correction
};

Crossings richardson(std::vector<double> h, std::vector<double> t) {
  Crossings c;
  c.h = std::move(h);
  c.t = std::move(t);
  for (std::size_t k = 0; k + 1 < c.t.size(); ++k)
    c.diffs.push_back(c.t[k] - c.t[k + 1]);
  const std::size_t n = c.diffs.size();
  c.order = std::log2(c.diffs[n - 2] / c.diffs[n - 1]);
  c.correction = c.diffs[n - 1] / (std::exp2(c.order) - 1);
  c.limit = c.t.back() - c.correction;
  return c;
}

const std::vector<double> kGrids{0.01, 0.005, 0.0025, 0.00125, 0.000625, 0.0003125};

/// One closure's crossings at d/100 .. d/3200.
Crossings finite_differences(SurfaceScheme scheme) {
  std::vector<double> t;
  for (double dx : kGrids)
    t.push_back(rayleigh_crossing(dx, scheme));
  return richardson(kGrids, t);
}

/// tests/data/fig6_crossing_bie.csv (h, crossing): the boundary-integral
/// model of scripts/lamb_contact_bie.py.
Crossings boundary_integral() {
  const std::string path = INDENTLAB_REFERENCE_DIR "/fig6_crossing_bie.csv";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::vector<double> h, t;
  std::string line;
  std::getline(in, line); // header
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos) continue;
    h.push_back(std::stod(line.substr(0, comma)));
    t.push_back(std::stod(line.substr(comma + 1)));
  }
  EXPECT_GE(t.size(), 3u) << path;
  if (t.size() < 3) return {};
  return richardson(h, t);
}

void print(const char* name, const Crossings& c) {
  std::printf("Fig. 6, %s: crossings", name);
  for (double t : c.t)
    std::printf(" %.6f", t);
  std::printf("; last order %.3f, limit %.5f (correction %.2e)\n", c.order, c.limit, c.correction);
}

} // namespace

// Measured (docs/engineering/fig6_crossing.md), d/100 .. d/3200: SBP 0.536966,
// 0.532566, 0.529143, 0.526776, 0.525307, 0.524541 (differences 4.4e-3,
// 3.4e-3, 2.4e-3, 1.5e-3, 7.7e-4: fitted order of the last three 0.81, last
// pair 0.94), limit 0.52370 (correction 8.4e-4); the paper's closure
// 0.554972, 0.543860, 0.536453, 0.531018, 0.527480, 0.525228 (1.1e-2, 7.4e-3,
// 5.4e-3, 3.5e-3, 2.3e-3: 0.64, last pair 0.65), limit 0.52128 (correction
// 3.9e-3). The convergence is slow and its order still rising (the sub-grid
// edge assumes the gap of a sub-Rayleigh edge, (x - X)^(3/2), which no longer
// holds as the edge passes cR; the boundary-integral reference converges as
// slowly), so the order asserted is 0.6 - 0.1 on the three finest differences,
// and the last pair's between 0.3 and 2 (a Richardson limit exists). Both
// closures approach the limit from above, monotonically; their limits agree
// within the larger correction (2.4e-3 apart) while the gap between them
// closes at order 0.9 (1.8e-2 .. 6.9e-4; asserted 0.8 - 0.1). Each grid's
// distance from its limit (the preset's grid d/100 among them: the lesson's
// 0.537) lies within 1.5 x the error model C h^p fitted to the six measured
// distances: SBP 0.605 h^0.803 (measured 0.89 to 1.11 x the model), paper
// 0.602 h^0.620 (0.97 to 1.03 x).
//
// The independent reference: the boundary-integral model of
// scripts/lamb_contact_bie.py (Lamb's exact surface response marched under
// the contact conditions; validated there against relation (19) and alpha0
// to 5e-5 at its h = 0.002, and agreeing with the finite differences' Fig. 3
// to 1e-5), at h = 0.002, 0.001, 0.0005: 0.530245, 0.527770, 0.526096
// (differences 2.5e-3, 1.7e-3: order 0.56), limit 0.52260 (correction
// 3.5e-3). Each closure's limit lies within the sum of the two methods'
// Richardson corrections of it (measured: SBP 1.1e-3 off against 4.3e-3,
// paper 1.3e-3 against 7.4e-3). With the scene's acceleration 0.082 instead
// of 0.08 (the crossing scales as 1 / a) the limits move to 0.51150 (SBP,
// 1.1e-2 off against 4.0e-3) and 0.50863 (paper, 1.4e-2 against 7.5e-3) and
// both fail; with kappa 0.31 (a wrong c2 / c1) the SBP limit moves to
// 0.53152 (8.9e-3 off against 4.6e-3) and fails, the paper's to 0.52907
// (6.5e-3 against 7.7e-3: its wider correction lets it pass).
TEST(Fig6Crossing, BothClosuresConvergeToTheBoundaryIntegralReference) {
  // One test, so that the twelve runs are made once.
  const Crossings sbp = finite_differences(SurfaceScheme::Sbp);
  const Crossings paper = finite_differences(SurfaceScheme::Paper);
  for (const Crossings* c : {&sbp, &paper}) {
    const char* name = c == &sbp ? "sbp" : "paper";
    print(name, *c);
    for (std::size_t k = 0; k < c->diffs.size(); ++k)
      EXPECT_GT(c->diffs[k], 0) << name << ": not decreasing at dx " << kGrids[k];
    const std::size_t n = c->diffs.size();
    const std::vector<double> h(kGrids.end() - 4, kGrids.end() - 1);
    const std::vector<double> d(c->diffs.begin() + (n - 3), c->diffs.end());
    EXPECT_TRUE(converges_at_order(0.6, 0.1, h, d)) << name;
    EXPECT_GT(c->order, 0.3) << name;
    EXPECT_LT(c->order, 2.0) << name;
  }
  EXPECT_LT(std::abs(sbp.limit - paper.limit), std::max(sbp.correction, paper.correction));
  std::vector<double> gap;
  for (std::size_t k = 0; k < kGrids.size(); ++k)
    gap.push_back(paper.t[k] - sbp.t[k]);
  EXPECT_TRUE(converges_at_order(0.8, 0.1, kGrids, gap)) << "gap between the closures";
  for (std::size_t k = 0; k < kGrids.size(); ++k) {
    EXPECT_LT(sbp.t[k] - sbp.limit, 1.5 * 0.605 * std::pow(kGrids[k], 0.803)) << "sbp, dx " << kGrids[k];
    EXPECT_LT(paper.t[k] - paper.limit, 1.5 * 0.602 * std::pow(kGrids[k], 0.620))
        << "paper, dx " << kGrids[k];
  }

  const Crossings bie = boundary_integral();
  ASSERT_GE(bie.t.size(), 3u);
  print("boundary integral", bie);
  for (std::size_t k = 0; k < bie.diffs.size(); ++k)
    EXPECT_GT(bie.diffs[k], 0) << "boundary integral: not decreasing at h " << bie.h[k];
  EXPECT_GT(bie.order, 0.3);
  EXPECT_LT(bie.order, 2.0);
  EXPECT_LT(std::abs(sbp.limit - bie.limit), sbp.correction + bie.correction) << "sbp";
  EXPECT_LT(std::abs(paper.limit - bie.limit), paper.correction + bie.correction) << "paper";
}
