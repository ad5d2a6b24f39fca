/// @file test_friction_cone_stick_zone.cpp
/// Quasi-static frictional indentation by a cone (docs/friction.md, Stick
/// zone): a cone pressed slowly with Coulomb friction into the axisymmetric
/// half-space has a central stick zone whose fraction c/a of the contact
/// radius is fixed by mu and Poisson's ratio (Spence 1975, self-similar
/// monotone loading). The reference fractions are tests/data/cone_stick_zone.csv,
/// made by scripts/spence_cone_stick_zone.py: a quasi-static boundary-element
/// model of the half-space surface with ring-load kernels (Boussinesq and
/// Cerruti integrated around a ring, closed forms in K and E, checked by
/// quadrature, reciprocity, far field and a uniform disc), the contact and the
/// stick/slip history followed increment by increment: nothing of the finite
/// differences (tests/data/README.md).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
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

/// The boundary-element fraction of the cone at mu (kappa = 0.3): the finest
/// row's c/a and, as its uncertainty, its difference from the next coarser row.
struct Reference {
  double ratio = 0, uncertainty = 0;
};

Reference reference(double mu) {
  std::ifstream in(std::string(INDENTLAB_REFERENCE_DIR) + "/cone_stick_zone.csv");
  std::string line;
  std::getline(in, line); // header: shape,kappa,mu,annuli,c_over_a,third_quarter,last_quarter
  int finest = 0;
  double finer = 0, coarser = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string shape, field;
    std::getline(row, shape, ',');
    std::vector<double> v;
    while (std::getline(row, field, ','))
      v.push_back(std::stod(field));
    if (shape != "cone" || v.size() != 6 || v[0] != 0.3 || std::abs(v[1] - mu) > 1e-12) continue;
    if (static_cast<int>(v[2]) > finest) {
      finest = static_cast<int>(v[2]);
      coarser = finer;
      finer = v[3];
    }
  }
  EXPECT_GT(finest, 0) << "no cone row for mu = " << mu;
  return {finer, std::abs(finer - coarser)};
}

struct StickZone {
  double ratio;   ///< c/a: the slope of the stick edge against the contact edge
  double contact; ///< the contact radius at the end (d)
};

// The cone tan_theta = 0.1 at V = 0.01 (the edge at 0.069 c1, an eighth of
// cR), kappa = 0.3, h = d/200, to t = 3 (a = 0.205, 41 cells) in a 2.2 x 2.2
// domain with a layer of 0.55 d, as the wedge of test_friction_stick_zone.
// The fraction is the slope of the stick edge against the contact edge over
// the second half of the run.
StickZone stick_zone(double mu) {
  Scene s;
  s.geometry = Geometry::Axisymmetric;
  s.punch.shape = PunchShape::Cone;
  s.punch.tan_theta = 0.1;
  s.contact = ContactKind::Friction;
  s.friction.mu = mu;
  s.motion.V = 0.01;
  s.grid.dx = 0.005;
  s.grid.width = s.grid.depth = 2.2;
  s.boundary.layer_cells = 110;
  s.time.t_end = 3.0;
  s.scheme.threads = 1;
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

// Reference (tests/data/cone_stick_zone.csv, 200 annuli; uncertainty the
// 100-annulus row's difference): mu = 0.3: 0.8777 +- 0.0022; mu = 0.15:
// 0.4453 +- 0.0022. The finite differences at h = d/100, d/200, d/300, d/400:
// mu = 0.3: 0.850, 0.878, 0.869, 0.886; mu = 0.15: 0.486, 0.453, 0.439, -
// (docs/engineering/friction.md): their errors stay within one cell of the
// final contact, h / a, the grid's resolution of a fraction read from grid
// edges (0.050, 0.024, 0.016, 0.012). The tolerance is that resolution plus
// the reference's uncertainty: 0.027 here, against 0.0003 (mu = 0.3, 0.8780)
// and 0.0076 (mu = 0.15, 0.4529) measured at this grid (printed). One thread:
// the same bits as two, and 1.3 s instead of 13 s on the loaded 2-core machine.
TEST(FrictionStickZone, ConeMatchesBoundaryElementFraction) {
  for (const double mu : {0.3, 0.15}) {
    SCOPED_TRACE("mu = " + std::to_string(mu));
    const Reference ref = reference(mu);
    ASSERT_GT(ref.ratio, 0.0);
    const StickZone z = stick_zone(mu);
    ASSERT_GT(z.contact, 40 * 0.005);
    const double tolerance = 0.005 / z.contact + ref.uncertainty;
    std::printf("cone, mu = %.2f: c/a %.4f (a = %.4f), reference %.4f +- %.4f, tolerance %.4f\n", mu, z.ratio,
                z.contact, ref.ratio, ref.uncertainty, tolerance);
    EXPECT_NEAR(z.ratio, ref.ratio, tolerance);
  }
}
