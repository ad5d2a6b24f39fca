// Fig. 6 (a wedge pressed with p = a t^2 / 2, a d / c1^2 = 0.08): the time
// at which the contact edge's smoothed speed (events.hpp: the least-squares
// slope of X over t +- 0.05) passes cR, measured at five grids with both
// closures; its convergence, the Richardson limit of each closure and the
// two limits' agreement (label: slow). docs/engineering/fig6_crossing.md
// has the measurements.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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
/// The run stops at t = 0.7 (crossings up to t = 0.65 are seen: the
/// smoothing window must be complete) on a domain whose damping layer
/// starts at 0.75, beyond the P front at t = 0.7: nothing the layer does
/// reaches the surface before the run ends.
double rayleigh_crossing(double dx, SurfaceScheme scheme) {
  Scene s = scene_from_preset("fig6");
  s.grid.dx = dx;
  s.grid.width = s.grid.depth = 0.75 + s.boundary.layer_cells * dx;
  s.time.t_end = 0.7;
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

/// One closure's crossings at h = d/100 .. d/1600 and their Richardson
/// limit from the three finest grids at the order they show.
struct Crossings {
  std::vector<double> t;     ///< crossing time at each grid
  std::vector<double> diffs; ///< t(h) - t(h/2) for h = d/100 .. d/800
  double order = 0;          ///< log2 of the ratio of the last two differences
  double correction = 0;     ///< last difference / (2^order - 1)
  double limit = 0;          ///< finest crossing minus the correction
};

const std::vector<double> kGrids{0.01, 0.005, 0.0025, 0.00125, 0.000625};

Crossings crossings(SurfaceScheme scheme) {
  Crossings c;
  for (double dx : kGrids)
    c.t.push_back(rayleigh_crossing(dx, scheme));
  for (std::size_t k = 0; k + 1 < c.t.size(); ++k)
    c.diffs.push_back(c.t[k] - c.t[k + 1]);
  const std::size_t n = c.diffs.size();
  c.order = std::log2(c.diffs[n - 2] / c.diffs[n - 1]);
  c.correction = c.diffs[n - 1] / (std::exp2(c.order) - 1);
  c.limit = c.t.back() - c.correction;
  return c;
}

} // namespace

// Measured (docs/engineering/fig6_crossing.md): SBP 0.53697, 0.53257,
// 0.52914, 0.52678, 0.52531 at d/100 .. d/1600, successive differences
// 4.4e-3, 3.4e-3, 2.4e-3, 1.5e-3 (fitted order of the last three 0.61,
// last pair 0.69), limit 0.52291 (correction 2.4e-3); the paper's closure
// 0.55497, 0.54386, 0.53645, 0.53102, 0.52748, differences 1.1e-2, 7.4e-3,
// 5.4e-3, 3.5e-3 (0.53, last pair 0.62), limit 0.52088 (correction 6.6e-3).
// The convergence is slow (the sub-grid edge assumes the gap of a sub-Rayleigh
// edge, (x - X)^(3/2), which no longer holds as the edge passes cR), so the
// order asserted is 0.5 - 0.2 on the three finest differences; what makes the
// value is that both closures approach it from above, monotonically, and
// their limits agree within the larger correction (measured: 2.0e-3 apart)
// while the gap between the closures closes at order 0.6 or better
// (1.8e-2, 1.1e-2, 7.3e-3, 4.2e-3, 2.2e-3: fitted order 0.76). Each grid's
// distance from its limit (the preset's grid d/100 among them: the lesson's
// 0.537) lies within 1.5 x the error model C h^p fitted to the measured
// distances: SBP 0.343 h^0.671 (0.0156 at d/100, measured 0.0141; 2.4e-3 at
// d/1600), paper 0.565 h^0.602 (0.0353 and 0.0341; 6.6e-3 at d/1600).
TEST(Fig6Crossing, BothClosuresConvergeToOneCrossingTime) {
  const Crossings sbp = crossings(SurfaceScheme::Sbp);
  const Crossings paper = crossings(SurfaceScheme::Paper);
  for (const Crossings* c : {&sbp, &paper}) {
    const char* name = c == &sbp ? "sbp" : "paper";
    std::printf("Fig. 6, %s: crossings", name);
    for (double t : c->t)
      std::printf(" %.5f", t);
    std::printf("; last order %.3f, limit %.5f (correction %.2e)\n", c->order, c->limit, c->correction);
    for (std::size_t k = 0; k < c->diffs.size(); ++k)
      EXPECT_GT(c->diffs[k], 0) << name << ": not decreasing at dx " << kGrids[k];
    const std::vector<double> h(kGrids.begin() + 1, kGrids.end() - 1);
    const std::vector<double> d(c->diffs.begin() + 1, c->diffs.end());
    EXPECT_TRUE(converges_at_order(0.5, 0.2, h, d)) << name;
    EXPECT_GT(c->order, 0.3) << name;
    EXPECT_LT(c->order, 2.0) << name;
  }
  EXPECT_LT(std::abs(sbp.limit - paper.limit), std::max(sbp.correction, paper.correction));
  std::vector<double> gap;
  for (std::size_t k = 0; k < kGrids.size(); ++k)
    gap.push_back(paper.t[k] - sbp.t[k]);
  EXPECT_TRUE(converges_at_order(0.6, 0.1, kGrids, gap)) << "gap between the closures";
  for (std::size_t k = 0; k < kGrids.size(); ++k) {
    EXPECT_LT(sbp.t[k] - sbp.limit, 1.5 * 0.343 * std::pow(kGrids[k], 0.671)) << "sbp, dx " << kGrids[k];
    EXPECT_LT(paper.t[k] - paper.limit, 1.5 * 0.565 * std::pow(kGrids[k], 0.602))
        << "paper, dx " << kGrids[k];
  }
}
