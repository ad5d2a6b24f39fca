/// @file test_friction.cpp
/// Coulomb friction under the punch (docs/friction.md), in both geometries
/// and both precisions (typed tests), against what the code did not produce:
/// - the limits: mu = 0 is the smooth run and a large mu the adhesive run,
///   on the same grid, every surface value and field at every step;
/// - the energy: the discrete energy of the fields equals the work of the
///   punch less what the layer absorbed, the contact took at pickups and
///   the friction took, to round-off; the rule's own dissipation
///   mu p |slip| is >= 0 and the friction's work tends to it under refinement;
/// - the law: |sigma_xy| <= mu |sigma_yy| at every node and step, equality
///   where a node slips.
/// And the scene: friction.mu's range, the section only with contact friction.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "indentlab/error.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

#include "support/geometry_cases.hpp"

using namespace indentlab;
using namespace indentlab::testing;

namespace {

// A slow punch pressed at constant speed, the SBP closure, absorbing far sides:
// plane, the wedge (tan_theta 0.1) at V = 0.0273861 (Fig. 2), h = 1/50, to t = 1.5 (X about
// 14 cells); r-z, the cone (tan_theta 0.2) at V = 0.05, h = 1/50, to t = 1.5 (a about 12 cells).
template <class Case> Scene pressed(ContactKind contact, double mu, double h = 0.02) {
  Scene s;
  s.geometry = Case::geometry;
  s.scheme.precision = Case::precision;
  s.contact = contact;
  s.friction.mu = mu;
  s.grid.dx = h;
  s.grid.width = s.grid.depth = 1.5;
  s.boundary.layer_cells = static_cast<int>(std::lround(0.6 / h));
  s.time.t_end = 1.5;
  if constexpr (Case::axisymmetric) {
    s.punch.shape = PunchShape::Cone;
    s.punch.tan_theta = 0.2;
    s.motion.V = 0.05;
  }
  return s;
}

// Every value a run shows at a step: the series, the surface and (at the end) every field.
void expect_same_step(const Simulation& a, const Simulation& b, int step) {
  ASSERT_EQ(a.edge_index(), b.edge_index()) << "step " << step;
  ASSERT_EQ(a.edge_subgrid(), b.edge_subgrid()) << "step " << step;
  ASSERT_EQ(a.load(), b.load()) << "step " << step;
  for (int i = 0; i < a.nx(); ++i) {
    ASSERT_EQ(a.surface().sigma_yy[i], b.surface().sigma_yy[i]) << "step " << step << " i " << i;
    ASSERT_EQ(a.surface().u[i], b.surface().u[i]) << "step " << step << " i " << i;
    ASSERT_EQ(a.surface().v[i], b.surface().v[i]) << "step " << step << " i " << i;
  }
}

// The fields at the end, node by node. Row 0 of the shear-derived fields is
// left out: the surface shear is the recorded traction under friction and a
// one-sided difference under adhesive contact (fields/node_value.hpp); the
// traction itself is compared with that difference in SurfaceShearMatchesDifference.
void expect_same_fields(const Simulation& a, const Simulation& b) {
  for (FieldKind k : {FieldKind::U, FieldKind::V, FieldKind::SigmaXX, FieldKind::SigmaYY, FieldKind::SigmaXY,
                      FieldKind::Divergence, FieldKind::Curl, FieldKind::MaxShear, FieldKind::Speed}) {
    std::vector<double> fa, fb;
    a.compute_field(k, fa);
    b.compute_field(k, fb);
    const bool shear = k == FieldKind::SigmaXY || k == FieldKind::Curl || k == FieldKind::MaxShear;
    for (size_t n = shear ? static_cast<size_t>(a.nx()) : 0; n < fa.size(); ++n)
      ASSERT_EQ(fa[n], fb[n]) << to_string(k) << " node " << n;
  }
}

template <class Case> class Friction : public ::testing::Test {};
TYPED_TEST_SUITE(Friction, BothGeometriesAndPrecisions, CaseName);

} // namespace

// mu = 0: the cone has no room, every node slips with zero shear: the smooth
// run, bit for bit (measured: no difference at any step in either geometry
// or precision). A large mu (1e6): no node ever slips, the shear is the
// adhesive law's, so the adhesive run bit for bit. The friction runs are
// stepped one step a pass (the energy budget), the smooth and adhesive ones
// blocked: identical too (step/blocked.hpp).
TYPED_TEST(Friction, LimitsAreSmoothAndAdhesive) {
  struct Limit {
    const char* name;
    double mu;
    ContactKind other;
  };
  for (const Limit& l :
       {Limit{"mu = 0", 0.0, ContactKind::Smooth}, Limit{"mu = 1e6", 1e6, ContactKind::Adhesive}}) {
    SCOPED_TRACE(l.name);
    Simulation fr(pressed<TypeParam>(ContactKind::Friction, l.mu));
    Simulation other(pressed<TypeParam>(l.other, 0.3));
    int stuck = 0;
    while (!fr.finished()) {
      fr.step();
      other.step();
      expect_same_step(fr, other, fr.step_index());
      if (::testing::Test::HasFatalFailure()) return;
      for (int i = 0; i <= fr.edge_index(); ++i)
        stuck += fr.surface().stick[i];
    }
    expect_same_fields(fr, other);
    EXPECT_GT(fr.edge_index(), 8);
    if (l.mu > 0) {
      EXPECT_GT(stuck, 100); // the adhesive limit did hold nodes
    }
  }
}

// The cone: |sigma_xy| <= mu |sigma_yy| everywhere, at mu |sigma_yy| where a
// contact node slips (its sign opposite to the slip), zero off contact; a
// central stick zone and a slipping rim at mu = 0.3 (kappa = 0.3). The shear
// is read back from u^{n+1} as stored: to 1e-12 relative in double, and in
// float to the rounding of u, (h/2) |u| FLT_EPSILON / dt^2 (measured up to
// 0.48 of it).
TYPED_TEST(Friction, ShearStaysInTheCone) {
  const double mu = 0.3;
  const double tol = TypeParam::single ? 0.0 : 1e-12;
  Simulation sim(pressed<TypeParam>(ContactKind::Friction, mu));
  const double per_u = 0.5 * sim.h() / (sim.dt() * sim.dt()) * std::numeric_limits<float>::epsilon();
  int slipping = 0, sticking = 0;
  while (!sim.finished()) {
    const std::vector<double> u_before = sim.surface().u;
    sim.step();
    const auto& s = sim.surface();
    for (int i = 0; i < sim.nx(); ++i) {
      const double bound = mu * std::abs(s.sigma_yy[i]);
      const double room = tol * bound + (TypeParam::single ? per_u * std::abs(s.u[i]) : 0.0);
      ASSERT_LE(std::abs(s.sigma_xy[i]), bound + room) << "step " << sim.step_index() << " i " << i;
      if (i > sim.edge_index()) {
        ASSERT_EQ(s.sigma_xy[i], 0.0);
        continue;
      }
      if (s.stick[i]) {
        ++sticking;
        ASSERT_EQ(s.u[i], u_before[i]) << "a sticking node moved, step " << sim.step_index() << " i " << i;
      } else if (s.sigma_xy[i] != 0.0) {
        ++slipping;
        ASSERT_NEAR(std::abs(s.sigma_xy[i]), bound, room);
        // The shear on the solid, -sigma_xy, opposes the slip u^{n+1} - u^n.
        ASSERT_LE(-s.sigma_xy[i] * (s.u[i] - u_before[i]), 0.0);
      }
    }
  }
  EXPECT_GT(sticking, 100);
  EXPECT_GT(slipping, 20);
  EXPECT_GE(sim.stick_edge(), 0.0);
  EXPECT_LT(sim.stick_edge(), sim.edge_grid());
}

// Energy (the identity of docs/impact.md with the friction's term): at every
// fifth step, elastic + absorbed + contact_loss + friction_loss = punch_work to
// round-off; the tolerance is that of the impact energy test (1e-12 double,
// 1e-5 float). The rule's dissipation mu p |slip| is >= 0 and positive; the
// friction's work over the leapfrog's centred displacement tends to it under
// refinement (measured gap 6.7 %, 4.6 %, 2.7 % plane and 14 %, 7.5 %, 5.1 % r-z at h = 1/25,
// 1/50, 1/100; worst identity residual 4.9e-15 double, 2.0e-6 float at 1/50).
TYPED_TEST(Friction, EnergyBalance) {
  const double mu = 0.3;
  std::vector<double> gap;
  for (double h : {0.04, 0.02}) {
    SCOPED_TRACE("h = " + std::to_string(h));
    Simulation sim(pressed<TypeParam>(ContactKind::Friction, mu, h));
    double worst = 0;
    while (!sim.finished()) {
      sim.step();
      if (sim.step_index() % 5 != 0) continue;
      const auto b = sim.energy_budget();
      ASSERT_TRUE(b.available);
      if (b.punch_work <= 0) continue;
      worst =
          std::max(worst, std::abs(b.elastic + b.absorbed + b.contact_loss + b.friction_loss - b.punch_work) /
                              b.punch_work);
      ASSERT_GE(b.friction_dissipation, 0.0);
    }
    const auto b = sim.energy_budget();
    EXPECT_LT(worst, TypeParam::single ? 1e-5 : 1e-12);
    EXPECT_GT(b.friction_dissipation, 0.0);
    gap.push_back(std::abs(b.friction_loss - b.friction_dissipation) / b.friction_dissipation);
  }
  // The gap between the two definitions of the friction's work shrinks with h.
  EXPECT_LT(gap[1], gap[0]);
}

TEST(FrictionScene, MuRangeAndSection) {
  Scene s;
  s.contact = ContactKind::Friction;
  s.friction.mu = -0.1;
  try {
    validate(s);
    ADD_FAILURE() << "mu < 0 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "friction.mu");
    EXPECT_NE(std::string(e.what()).find("[0, inf)"), std::string::npos) << e.what();
  }
  s.friction.mu = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate(s), InputError);
  s.friction.mu = 0.5;
  EXPECT_NO_THROW(validate(s));
  s.scheme.surface = SurfaceScheme::Paper;
  EXPECT_THROW(validate(s), InputError);

  // The section is written only with contact = friction, and read only then.
  const Scene smooth;
  EXPECT_FALSE(scene_to_json(smooth).contains("friction"));
  const Scene back = scene_from_json(scene_to_json(Scene(s)));
  EXPECT_EQ(back.contact, ContactKind::Friction);
  EXPECT_EQ(back.friction.mu, 0.5);
  try {
    scene_from_json_text(R"({"contact": "adhesive", "friction": {"mu": 0.2}})");
    ADD_FAILURE() << "friction section accepted with adhesive contact";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "friction");
  }
  EXPECT_EQ(scene_from_json_text(R"({"contact": "friction", "friction": {"mu": 0.2}})").friction.mu, 0.2);
  EXPECT_THROW(scene_from_json_text(R"({"contact": "friction", "friction": {"nu": 0.2}})"), InputError);

  // --set: friction.mu only once contact = friction; leaving friction drops it.
  Scene t;
  EXPECT_THROW(apply_set(t, "friction.mu=0.2"), InputError);
  apply_set(t, "contact=friction");
  apply_set(t, "friction.mu=0.2");
  EXPECT_EQ(t.friction.mu, 0.2);
  apply_set(t, "contact=smooth");
  EXPECT_FALSE(scene_to_json(t).contains("friction"));
}
