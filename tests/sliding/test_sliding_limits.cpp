/// @file test_sliding_limits.cpp
/// The sliding punch (docs/sliding.md) against things the code did not
/// produce:
///   - U = 0: the whole-width engine (geometry/full_plane.hpp) reproduces the
///     symmetric half-domain run of today's punch, its mirror image included,
///     every step and every surface value, to round-off: a wedge at constant
///     speed and a parabola accelerating (smooth and adhesive), and a
///     dead-loaded cylinder (impact with a force);
///   - the discrete energy identity of docs/impact.md with the punch sliding
///     (elastic + absorbed + contact loss = work of the punch), to round-off,
///     smooth and adhesive; the contact loss (the nodes the leading edge picks
///     up) falls under refinement;
///   - the scene refuses what the engine does not implement.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "indentlab/error.hpp"
#include "indentlab/simulation.hpp"

#include "support/cylinder_impact_scene.hpp"

using namespace indentlab;

namespace {

// A small scene: 1.2 x 1.0 at d/25 with a damping layer of 8 cells.
Scene small_scene(PunchShape shape, MotionKind kind, ContactKind contact) {
  Scene s;
  s.punch.shape = shape;
  s.punch.b = 0.4;
  s.motion.kind = kind;
  s.motion.V = 0.05;
  s.motion.a = 0.08;
  s.contact = contact;
  s.grid.dx = 0.04;
  s.grid.width = 1.2;
  s.grid.depth = 1.0;
  s.boundary.layer_cells = 8;
  s.time.t_end = 1.0;
  s.scheme.threads = 1;
  return s;
}

// Largest |a - b| over the step, relative to the scale of the values.
struct Mismatch {
  double worst = 0;
  void add(double a, double b, double scale) { worst = std::max(worst, std::abs(a - b) / scale); }
};

// Steps the half-domain run and the U = 0 whole-width run side by side; the
// whole width's node c + i is the half domain's node i (c its node at x = 0),
// u odd and v, sigma_yy even in x. Returns the worst relative mismatch.
double u_zero_mismatch(const Scene& half_scene) {
  Scene whole_scene = half_scene;
  whole_scene.motion.U = 0.0;
  Simulation half(half_scene), whole(whole_scene);
  const int n = half.nx(), c = n - 1;
  EXPECT_EQ(whole.nx(), 2 * n - 1);
  EXPECT_DOUBLE_EQ(whole.node_x(c), 0.0);
  Mismatch m;
  while (!half.finished()) {
    half.step();
    whole.step();
    const auto &a = half.surface(), &b = whole.surface();
    double su = 1e-300, sv = 1e-300, ss = 1e-300;
    for (int i = 0; i < n; ++i) {
      su = std::max(su, std::abs(a.u[i]));
      sv = std::max(sv, std::abs(a.v[i]));
      ss = std::max(ss, std::abs(a.sigma_yy[i]));
    }
    for (int i = 0; i < n; ++i)
      for (int side : {-1, 1}) {
        const int k = c + side * i;
        m.add(b.u[k], side * a.u[i], su);
        m.add(b.v[k], a.v[i], sv);
        m.add(b.sigma_yy[k], a.sigma_yy[i], ss);
      }
    m.add(whole.load(), half.load(), std::max(1e-300, std::abs(half.load())));
    m.add(whole.penetration(), half.penetration(), std::max(1e-300, std::abs(half.penetration())));
    m.add(whole.edge_subgrid(), half.edge_subgrid(), half_scene.grid.dx);
    m.add(whole.contact_right(), half.edge_subgrid(), half_scene.grid.dx);
    m.add(whole.contact_left(), -half.edge_subgrid(), half_scene.grid.dx);
    m.add(whole.edge_grid(), half.edge_grid(), half_scene.grid.dx);
    EXPECT_EQ(whole.punch_position(), 0.0);
  }
  // The fields at the end, every node of the half domain and its mirror image.
  for (FieldKind f : {FieldKind::SigmaXX, FieldKind::SigmaYY, FieldKind::SigmaXY, FieldKind::Divergence}) {
    std::vector<double> fa, fb;
    half.compute_field(f, fa);
    whole.compute_field(f, fb);
    double scale = 1e-300;
    for (double x : fa)
      scale = std::max(scale, std::abs(x));
    const double parity = f == FieldKind::SigmaXY ? -1.0 : 1.0;
    for (int j = 0; j < half.ny(); ++j)
      for (int i = 0; i < n; ++i)
        for (int side : {-1, 1})
          m.add(fb[static_cast<size_t>(j) * whole.nx() + c + side * i],
                (side < 0 ? parity : 1.0) * fa[static_cast<size_t>(j) * n + i], scale);
  }
  return m.worst;
}

// The round-off bound of the mirror comparison: the two engines add the same
// terms in another order (the mirror ghost against a computed column, x
// from an integer offset), so their values part by round-off that grows with
// the steps; measured worst 2.1e-14 (the dead-loaded cylinder's fields),
// 7e-15 elsewhere: about 50 times the worst.
constexpr double kRoundOff = 1e-12;

} // namespace

TEST(SlidingLimits, UZeroIsTodaysWedge) {
  EXPECT_LT(u_zero_mismatch(small_scene(PunchShape::Wedge, MotionKind::Velocity, ContactKind::Smooth)),
            kRoundOff);
}

TEST(SlidingLimits, UZeroIsTodaysParabolaSmoothAndAdhesive) {
  for (auto contact : {ContactKind::Smooth, ContactKind::Adhesive}) {
    SCOPED_TRACE(to_string(contact));
    EXPECT_LT(u_zero_mismatch(small_scene(PunchShape::Parabola, MotionKind::Acceleration, contact)),
              kRoundOff);
  }
}

TEST(SlidingLimits, UZeroIsTodaysDeadLoadedCylinder) {
  Scene s =
      indentlab::testing::impact_scene(SurfaceScheme::Sbp, ContactKind::Smooth, 0.04, 1.0, 0.05, 0.05, 0.004);
  EXPECT_LT(u_zero_mismatch(s), kRoundOff);
}

TEST(SlidingLimits, RefusesWhatTheEngineDoesNotImplement) {
  Scene s = small_scene(PunchShape::Parabola, MotionKind::Acceleration, ContactKind::Smooth);
  s.motion.U = 0.3;
  EXPECT_NO_THROW(validate(s));
  auto refused_with = [](Scene bad, const std::string& key) {
    try {
      validate(bad);
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted; expected an error naming " << key;
  };
  Scene axisym = s;
  axisym.geometry = Geometry::Axisymmetric;
  refused_with(axisym, "motion.U");
  Scene paper = s;
  paper.scheme.surface = SurfaceScheme::Paper;
  refused_with(paper, "scheme.surface");
  for (double U : {-0.1, 3.5}) {
    Scene fast = s;
    fast.motion.U = U;
    refused_with(fast, "motion.U");
  }
  Scene far = s;
  far.motion.U = 0.9; // x_p(t_end) = 0.9 plus the contact and the layer: beyond 1.2
  refused_with(far, "grid.width");
}

namespace {

// The energy identity of the sliding run at every 10th step, worst relative
// error against the punch's work; and the contact loss over that work at the end.
struct BudgetCheck {
  double identity = 0, loss_fraction = 0;
};

BudgetCheck sliding_budget(double dx, ContactKind contact) {
  Scene s = small_scene(PunchShape::Parabola, MotionKind::Velocity, contact);
  s.grid.dx = dx;
  s.boundary.layer_cells = static_cast<int>(std::lround(0.32 / dx));
  s.grid.width = 1.6;
  s.time.t_end = 0.8;
  s.motion.V = 0.02;
  s.motion.U = 0.3;
  Simulation sim(s);
  BudgetCheck c;
  while (!sim.finished()) {
    sim.advance(10);
    const auto b = sim.energy_budget();
    EXPECT_TRUE(b.available);
    c.identity = std::max(c.identity, std::abs(b.elastic + b.absorbed + b.contact_loss - b.punch_work) /
                                          std::max(1e-300, std::abs(b.punch_work)));
  }
  const auto b = sim.energy_budget();
  EXPECT_GT(b.absorbed, 0.0); // the waves have reached the layer on both sides
  c.loss_fraction = b.contact_loss / b.punch_work;
  return c;
}

} // namespace

TEST(SlidingLimits, EnergyIdentityWhileSliding) {
  for (auto contact : {ContactKind::Smooth, ContactKind::Adhesive}) {
    SCOPED_TRACE(to_string(contact));
    const BudgetCheck coarse = sliding_budget(0.04, contact), fine = sliding_budget(0.02, contact);
    // The identity is exact in exact arithmetic: round-off over the steps.
    EXPECT_LT(coarse.identity, 1e-11);
    EXPECT_LT(fine.identity, 1e-11);
    // The leading edge's pickups cost energy that vanishes with h.
    EXPECT_GE(coarse.loss_fraction, 0.0);
    EXPECT_LT(fine.loss_fraction, coarse.loss_fraction);
    std::printf("%s: identity %.2e %.2e, contact loss / work %.4e %.4e\n", to_string(contact),
                coarse.identity, fine.identity, coarse.loss_fraction, fine.loss_fraction);
  }
}

namespace {

// One sliding run at U = 0.3 (the budget's scene) with the given contact.
struct SlidingRun {
  std::vector<double> load, left, right, u_mid;
  Simulation::EnergyBudget budget;
};

SlidingRun sliding_run(ContactKind contact, double mu) {
  Scene s = small_scene(PunchShape::Parabola, MotionKind::Velocity, contact);
  s.friction.mu = mu;
  s.grid.width = 1.6;
  s.boundary.layer_cells = 8;
  s.time.t_end = 0.8;
  s.motion.V = 0.02;
  s.motion.U = 0.3;
  Simulation sim(s);
  SlidingRun r;
  while (!sim.finished()) {
    sim.step();
    r.load.push_back(sim.load());
    r.left.push_back(sim.contact_left());
    r.right.push_back(sim.contact_right());
    for (double u : sim.surface().u)
      r.u_mid.push_back(u);
  }
  r.budget = sim.energy_budget();
  return r;
}

} // namespace

// Coulomb friction while sliding: mu = 0 is the smooth slider and a large mu
// the adhesive one, every step, bit for bit as the friction law is without
// sliding (docs/friction.md); the budget with friction's term holds to round-off
// and what friction takes is positive (the punch drags the surface).
TEST(SlidingLimits, FrictionLimitsWhileSliding) {
  const SlidingRun smooth = sliding_run(ContactKind::Smooth, 0.0),
                   none = sliding_run(ContactKind::Friction, 0.0);
  EXPECT_EQ(smooth.load, none.load);
  EXPECT_EQ(smooth.left, none.left);
  EXPECT_EQ(smooth.right, none.right);
  EXPECT_EQ(smooth.u_mid, none.u_mid);
  // Sticking nodes follow the punch by u^n + (x_p^{n+1} - x_p^n), adhesive
  // ones by u_pickup + (x_p^{n+1} - x_p^pickup): the same to round-off.
  const SlidingRun adhesive = sliding_run(ContactKind::Adhesive, 0.0),
                   sticky = sliding_run(ContactKind::Friction, 1e6);
  auto worst = [](const std::vector<double>& a, const std::vector<double>& b) {
    double scale = 1e-300, d = 0;
    for (size_t k = 0; k < a.size(); ++k) {
      scale = std::max(scale, std::abs(a[k]));
      d = std::max(d, std::abs(a[k] - b[k]));
    }
    return d / scale;
  };
  ASSERT_EQ(adhesive.load.size(), sticky.load.size());
  ASSERT_EQ(adhesive.u_mid.size(), sticky.u_mid.size());
  const double load_diff = worst(adhesive.load, sticky.load), u_diff = worst(adhesive.u_mid, sticky.u_mid);
  std::printf("adhesive against mu = 1e6: load %.2e, surface u %.2e\n", load_diff, u_diff);
  EXPECT_LT(load_diff, kRoundOff);
  EXPECT_LT(u_diff, kRoundOff);
  const SlidingRun rough = sliding_run(ContactKind::Friction, 0.3);
  const auto& b = rough.budget;
  EXPECT_LT(std::abs(b.elastic + b.absorbed + b.contact_loss + b.friction_loss - b.punch_work) / b.punch_work,
            1e-12);
  EXPECT_GT(b.friction_loss, 0.0);
  EXPECT_GT(b.friction_dissipation, 0.0);
}

// A dead-loaded cylinder (impact with a force) sliding at U = 0.3: the
// punch's own leapfrog energy joins the budget, and the work of its
// horizontal motion (sliding_work) is put in beside the force's:
//   elastic + absorbed + contact_loss + punch_kinetic = initial + force_work + sliding_work.
TEST(SlidingLimits, DeadLoadedSliderEnergy) {
  Scene s =
      indentlab::testing::impact_scene(SurfaceScheme::Sbp, ContactKind::Smooth, 0.04, 1.5, 0.02, 0.01, 0.002);
  s.motion.U = 0.3;
  s.grid.width = 1.6;
  Simulation sim(s);
  double worst = 0;
  while (!sim.finished()) {
    sim.advance(10);
    const auto b = sim.energy_budget();
    const double in = b.initial_kinetic + b.force_work + b.sliding_work;
    worst = std::max(worst, std::abs(b.elastic + b.absorbed + b.contact_loss + b.punch_kinetic - in) / in);
  }
  EXPECT_GT(sim.energy_budget().sliding_work, 0.0); // sliding costs work
  EXPECT_LT(worst, 1e-12);
}
