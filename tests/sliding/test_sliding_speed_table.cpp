/// @file test_sliding_speed_table.cpp
/// A sliding punch whose speed follows a table of U(t) (docs/sliding.md,
/// "A speed that changes"), against things the code did not produce:
///   - a table holding U constant is the constant-U run, every step, bit for
///     bit (smooth, blocked; Coulomb friction, step by step);
///   - a linear ramp's x_p(t) against the analytic U_0 t + (U_1 - U_0) t^2 / (2 T);
///   - the interpolant's integral against Simpson's rule on its own values
///     (exact for the cubic pieces), a table that is not linear included;
///   - the energy identity of the budget while the speed changes;
///   - the table read, written and refused with errors naming the key.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "indentlab/error.hpp"
#include "indentlab/punch.hpp"
#include "indentlab/simulation.hpp"

using namespace indentlab;

namespace {

// A parabola pressed at V = 0.02 while it slides, 3.2 x 1.0 at d/25 (the
// budget scene of test_sliding_limits.cpp).
Scene sliding_scene(ContactKind contact) {
  Scene s;
  s.punch.shape = PunchShape::Parabola;
  s.punch.b = 0.4;
  s.motion.kind = MotionKind::Velocity;
  s.motion.V = 0.02;
  s.contact = contact;
  s.friction.mu = 0.3;
  s.grid.dx = 0.04;
  s.grid.width = 1.6;
  s.grid.depth = 1.0;
  s.boundary.layer_cells = 8;
  s.time.t_end = 0.8;
  s.scheme.threads = 1;
  return s;
}

// Every surface value of every step, and the punch's place.
struct History {
  std::vector<double> x_p, load, left, right, u, v, sigma_yy, sigma_xy;
};

// Every step of a run through advance() (blocked: tests/solver/test_blocking_budget.cpp).
History run(const Scene& s) {
  Simulation sim(s);
  History h;
  sim.advance(sim.steps(), [&] {
    h.x_p.push_back(sim.punch_position());
    h.load.push_back(sim.load());
    h.left.push_back(sim.contact_left());
    h.right.push_back(sim.contact_right());
    const auto& surf = sim.surface();
    h.u.insert(h.u.end(), surf.u.begin(), surf.u.end());
    h.v.insert(h.v.end(), surf.v.begin(), surf.v.end());
    h.sigma_yy.insert(h.sigma_yy.end(), surf.sigma_yy.begin(), surf.sigma_yy.end());
    h.sigma_xy.insert(h.sigma_xy.end(), surf.sigma_xy.begin(), surf.sigma_xy.end());
  });
  return h;
}

void expect_same(const History& a, const History& b) {
  EXPECT_EQ(a.x_p, b.x_p);
  EXPECT_EQ(a.load, b.load);
  EXPECT_EQ(a.left, b.left);
  EXPECT_EQ(a.right, b.right);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.sigma_yy, b.sigma_yy);
  EXPECT_EQ(a.sigma_xy, b.sigma_xy);
}

} // namespace

TEST(SlidingSpeedTable, ConstantTableIsTheConstantRun) {
  for (auto contact : {ContactKind::Smooth, ContactKind::Friction}) {
    SCOPED_TRACE(to_string(contact));
    Scene constant = sliding_scene(contact);
    constant.motion.U = 0.3;
    const History reference = run(constant);
    ASSERT_GT(reference.x_p.back(), 0.2);
    for (const PointTable& table :
         {PointTable{{0.0, 0.3}, {0.8, 0.3}}, PointTable{{0.0, 0.3}, {0.25, 0.3}, {0.5, 0.3}, {2.0, 0.3}}}) {
      Scene tabled = sliding_scene(contact);
      tabled.motion.U_table = table;
      EXPECT_NO_THROW(validate(tabled));
      expect_same(run(tabled), reference);
    }
  }
}

// U from 0.1 to 0.5 over T = 0.8, as two points and as three on the same
// line (the monotone cubic of points on a line is that line).
TEST(SlidingSpeedTable, RampPositionIsTheAnalyticIntegral) {
  const double U0 = 0.1, U1 = 0.5, T = 0.8;
  for (const PointTable& table :
       {PointTable{{0.0, U0}, {T, U1}}, PointTable{{0.0, U0}, {0.3, 0.25}, {T, U1}}}) {
    Scene s = sliding_scene(ContactKind::Smooth);
    s.motion.U_table = table;
    Simulation sim(s);
    double worst = 0;
    while (!sim.finished()) {
      sim.step();
      const double t = sim.time();
      worst = std::max(worst, std::abs(sim.punch_position() - (U0 * t + 0.5 * (U1 - U0) * t * t / T)));
    }
    EXPECT_LT(worst, 1e-15);
    EXPECT_NEAR(sim.punch_position(), 0.5 * (U0 + U1) * T, 1e-15);
  }
}

// Simpson's rule on each half of every interval is exact for a cubic: the
// interpolant's own values, integrated so, against integral(). The table
// rises and falls (interior slopes 0 and harmonic means) and is continued
// linearly past its ends.
TEST(SlidingSpeedTable, IntegralOfTheInterpolantAgainstSimpson) {
  const PointTable table{{0.0, 0.2}, {0.5, 0.9}, {0.7, 1.6}, {1.5, 0.4}, {2.0, 0.45}};
  const MonotoneCubic U(table);
  auto simpson = [&](double a, double b) {
    const double m = 0.5 * (a + b);
    return (b - a) / 6.0 * (U(a) + 4.0 * U(m) + U(b));
  };
  std::vector<double> knots{-0.3};
  for (const auto& p : table) {
    knots.push_back(0.5 * (knots.back() + p.first));
    knots.push_back(p.first);
  }
  knots.push_back(2.2);
  knots.push_back(2.6);
  // The area from x_0 = 0, piece by piece.
  double area = 0.0;
  for (std::size_t k = 2; k + 1 < knots.size(); ++k) {
    area += simpson(knots[k], knots[k + 1]);
    EXPECT_NEAR(U.integral(knots[k + 1]), area, 1e-14) << "x = " << knots[k + 1];
  }
  EXPECT_NEAR(U.integral(-0.3), -simpson(-0.3, -0.15) - simpson(-0.15, 0.0), 1e-15);
  EXPECT_EQ(U.integral(0.0), 0.0);
}

// elastic + absorbed + contact_loss + friction_loss = punch_work, at every
// tenth step, with U rising 0.1 -> 0.6 and falling to 0.2 (the punch work
// now includes a sliding resistance that changes).
TEST(SlidingSpeedTable, EnergyIdentityWhileTheSpeedChanges) {
  for (auto contact : {ContactKind::Smooth, ContactKind::Friction}) {
    SCOPED_TRACE(to_string(contact));
    Scene s = sliding_scene(contact);
    s.motion.U_table = {{0.0, 0.1}, {0.4, 0.6}, {0.8, 0.2}};
    Simulation sim(s);
    double worst = 0;
    while (!sim.finished()) {
      sim.advance(10);
      const auto b = sim.energy_budget();
      ASSERT_TRUE(b.available);
      worst =
          std::max(worst, std::abs(b.elastic + b.absorbed + b.contact_loss + b.friction_loss - b.punch_work) /
                              std::max(1e-300, std::abs(b.punch_work)));
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(sim.energy_budget().absorbed, 0.0);
    if (contact == ContactKind::Friction) {
      EXPECT_GT(sim.energy_budget().friction_dissipation, 0.0);
    }
  }
}

TEST(SlidingSpeedTable, ReadWrittenAndSet) {
  Scene s = scene_from_json_text(R"({"motion": {"kind": "velocity", "U": [[0, 0.1], [1, 0.4]]}})");
  EXPECT_FALSE(s.motion.U.has_value());
  ASSERT_EQ(s.motion.U_table.size(), 2u);
  EXPECT_TRUE(s.sliding());
  const Scene back = scene_from_json_text(scene_to_json_text(s));
  EXPECT_EQ(back.motion.U_table, s.motion.U_table);
  apply_set(s, "motion.U=0.3");
  EXPECT_EQ(s.motion.U, 0.3);
  EXPECT_TRUE(s.motion.U_table.empty());
  apply_set(s, "motion.U=[[0, 0.2], [2, 0.2]]");
  EXPECT_FALSE(s.motion.U.has_value());
  EXPECT_EQ(s.motion.U_table, (PointTable{{0.0, 0.2}, {2.0, 0.2}}));
  Scene plain;
  EXPECT_FALSE(scene_to_json(plain)["motion"].contains("U"));
  try {
    scene_from_json_text(R"({"motion": {"U": "fast"}})");
    ADD_FAILURE() << "a string accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "motion.U");
    EXPECT_NE(std::string(e.what()).find("an array of [t, U] pairs"), std::string::npos) << e.what();
  }
}

TEST(SlidingSpeedTable, RefusedWithTheKeyAndTheRange) {
  auto refused = [](const PointTable& table, const std::string& key, const std::string& words) {
    Scene s = sliding_scene(ContactKind::Smooth);
    s.motion.U_table = table;
    try {
      validate(s);
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted; expected an error naming " << key;
  };
  refused({{0.0, 0.3}}, "motion.U", "at least 2 points");
  refused({{0.1, 0.3}, {1.0, 0.3}}, "motion.U[0]", "start at t = 0");
  refused({{0.0, 0.3}, {0.5, 0.3}, {0.5, 0.4}, {1.0, 0.4}}, "motion.U[2]", "increase strictly");
  refused({{0.0, 0.3}, {1.0, 3.5}}, "motion.U[1]", "[0, 3]");
  refused({{0.0, -0.1}, {1.0, 0.3}}, "motion.U[0]", "[0, 3]");
  refused({{0.0, 0.3}, {0.5, 0.3}}, "motion.U", "ends at t=0.5 before time.t_end=0.8");
  refused({{0.0, 0.3}, {1.0, std::nan("")}}, "motion.U[1]", "not a finite number");
  // x_p(t_end) = 1.2 plus the contact and the layer: beyond width 1.6.
  refused({{0.0, 1.5}, {1.0, 1.5}}, "grid.width", "contact region");
}
