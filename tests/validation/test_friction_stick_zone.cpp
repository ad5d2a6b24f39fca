/// @file test_friction_stick_zone.cpp
/// Quasi-static frictional indentation (docs/friction.md, Stick zone): a wedge
/// pressed slowly with Coulomb friction has a central stick zone whose
/// fraction c/a of the contact is fixed by mu and Poisson's ratio (Spence
/// 1975, "The Hertz contact problem with finite friction", J. Elasticity 5;
/// the self-similar method of Spence 1968). The reference fractions come from
/// scripts/spence_stick_zone.py, a quasi-static boundary-element model of the
/// half-plane (Flamant's point-force displacements, the contact and the
/// stick/slip history followed increment by increment): nothing of the
/// finite differences.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "indentlab/simulation.hpp"

using namespace indentlab;

namespace {

/// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  double sxy = 0, sxx = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
  }
  return sxy / sxx;
}

struct StickZone {
  double ratio;   ///< c/a: the slope of the stick edge against the contact edge
  double contact; ///< the contact edge at the end (d)
};

// The wedge of Fig. 2 (tan_theta 0.1) at V = 0.0137 (the edge at 0.064 c1, an
// eighth of cR: quasi-static to within the grid, below), kappa = 0.3, h = d/200,
// to t = 3 (a = 0.19, 38 cells) in a 2.2 x 2.2 domain: the waves leave through
// the layer before the static field could feel its far side (a 1.6 domain gives
// 0.71 instead of 0.646). The fraction is the slope of the stick edge against the
// contact edge over the second half of the run, where both staircases cross
// many cells.
StickZone stick_zone(double mu) {
  Scene s;
  s.contact = ContactKind::Friction;
  s.friction.mu = mu;
  s.motion.V = 0.0137;
  s.grid.dx = 0.005;
  s.grid.width = s.grid.depth = 2.2;
  s.boundary.layer_cells = 110;
  s.time.t_end = 3.0;
  Simulation sim(s);
  std::vector<double> a, c;
  while (!sim.finished()) {
    sim.step();
    if (2 * sim.step_index() >= sim.steps() && sim.step_index() % 10 == 0) {
      a.push_back(sim.edge_grid());
      c.push_back(sim.stick_edge());
    }
  }
  return {slope(a, c), sim.edge_grid()};
}

} // namespace

// c/a from scripts/spence_stick_zone.py at kappa = 0.3 (beta = kappa = 0.3):
// mu = 0.3 (mu/beta = 1): 0.6412, 0.6443, 0.6465 with 50, 100, 200 elements;
// mu = 0.15 (mu/beta = 1/2): 0.1453, 0.1434, 0.1442. The finite differences
// (second-half slopes) at h = d/100, d/133, d/200: mu = 0.3: 0.689, 0.700,
// 0.646; mu = 0.15: 0.140, -, 0.144 (docs/engineering/friction.md). The
// tolerance is the grid's resolution of the fraction, one cell of the final
// contact, h / a (0.026 here); the edge speed a factor 2 higher (0.18 c1)
// moves the fraction by 0.008 at this grid (0.638).
TEST(FrictionStickZone, WedgeMatchesSpenceFraction) {
  struct Case {
    double mu, reference;
  };
  for (const Case& k : {Case{0.3, 0.6465}, Case{0.15, 0.1442}}) {
    SCOPED_TRACE("mu = " + std::to_string(k.mu));
    const StickZone z = stick_zone(k.mu);
    ASSERT_GT(z.contact, 30 * 0.005);
    EXPECT_NEAR(z.ratio, k.reference, 0.005 / z.contact);
  }
}
