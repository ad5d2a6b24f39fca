// Temporal blocking of the runs that keep an energy budget: friction (the
// plane wedge, the r-z cone) and the sliding punch over the whole width
// (smooth and with friction, at a constant U and with a table of U(t)).
// Simulation::advance(), T steps per pass, against step() one step at a time
// (the reference: the unblocked sweep, which sums the budget within each
// step). Same operations on the same values, so every step is compared bit
// for bit: the surface (u, v, sigma_yy, sigma_xy, the stick flags), the
// contact's edges, the stick zone, the load, the punch's face (its place)
// and every term of the energy budget; at the end the field and the elastic
// energy.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/testing/simulation_access.hpp"

#include "support/blocked_alongside.hpp"
#include "support/geometry_cases.hpp"

using namespace indentlab;

namespace {

struct Case {
  const char* name;
  Geometry geometry = Geometry::Plane;
  Precision precision = Precision::Double;
  ContactKind contact = ContactKind::Friction;
  bool sliding = false;     // the whole width, the punch sliding at U = 0.3
  bool speed_table = false; // sliding at U(t) from a table instead
  int threads = 1;
  int block = 0;        // steps per pass: 0 automatic
  int tile_columns = 0; // columns per tile: 0 automatic, 1 the narrowest (32)
  int min_tiles = 0;    // the fewest tiles a pass must have had
  int steps = 300;
  double dx = 0.01;
  bool active_region = true;
  double width = 0, depth = 0; // the grid's, when given
  double layer = 0.2;          // the damping layer's thickness
  bool noisy = false;          // start from noise at rest (1e-4 N(0, 1) at every node)
};

// Plane: the default wedge at the default V (Fig. 2), 1.5 x 1.0; r-z: the
// cone (tan_theta 0.2) at V = 0.05, 1.5 x 1.0; sliding: a cylinder
// (parabola b = 0.4) pressed at V = 0.02 over the whole width [-0.8, 0.8],
// 0.8 deep, for 200 steps (x_p = 0.3 at U = 0.3, the contact clear of the
// layer). Absorbing far sides (a layer of 20 cells at h = 0.01) and mu = 0.3.
Scene scene_of(const Case& c) {
  Scene s;
  s.geometry = c.geometry;
  s.scheme.precision = c.precision;
  s.scheme.threads = c.threads;
  s.scheme.active_region = c.active_region;
  s.contact = c.contact;
  s.friction.mu = 0.3;
  s.grid.dx = c.dx;
  s.grid.width = 1.5;
  s.grid.depth = 1.0;
  s.boundary.far = FarBoundary::Absorbing;
  s.boundary.layer_cells = static_cast<int>(std::lround(c.layer / c.dx));
  s.output.snapshot_interval = 0;
  if (c.geometry == Geometry::Axisymmetric) {
    s.punch.shape = PunchShape::Cone;
    s.punch.tan_theta = 0.2;
    s.motion.V = 0.05;
  }
  if (c.sliding) {
    s.punch.shape = PunchShape::Parabola;
    s.punch.b = 0.4;
    s.motion.V = 0.02;
    s.grid.width = 0.8;
    s.grid.depth = 0.8;
    if (c.speed_table)
      s.motion.U_table = {{0.0, 0.1}, {0.5, 0.4}, {1.0, 0.1}, {2.0, 0.1}};
    else
      s.motion.U = 0.3;
  }
  if (c.width > 0) s.grid.width = c.width;
  if (c.depth > 0) s.grid.depth = c.depth;
  s.time.t_end = c.steps * s.grid.courant * c.dx;
  return s;
}

using indentlab::testing::BlockedAlongside;
using indentlab::testing::same_bits;

// More than the surface and the edge (surface_mismatches): the shear, the
// stick flags, the punch's face, the contact's ends, the stick zone, the
// penetration, the edge node and every term of the budget.
int step_mismatches(const Simulation& a, const Simulation& b) {
  int n = indentlab::testing::surface_mismatches(a, b);
  const SurfaceState &sa = a.surface(), &sb = b.surface();
  for (int i = 0; i < a.nx(); ++i)
    if (!same_bits(sa.sigma_xy[i], sb.sigma_xy[i]) || sa.stick[i] != sb.stick[i]) ++n;
  const std::vector<double> fa = a.punch_face(), fb = b.punch_face();
  for (int i = 0; i < a.nx(); ++i)
    if (!same_bits(fa[i], fb[i])) ++n;
  for (auto value : {&Simulation::contact_left, &Simulation::contact_right, &Simulation::stick_edge,
                     &Simulation::stick_left, &Simulation::stick_right, &Simulation::penetration})
    if (!same_bits((a.*value)(), (b.*value)())) ++n;
  if (a.edge_index() != b.edge_index()) ++n;
  const Simulation::EnergyBudget ea = a.energy_budget(), eb = b.energy_budget();
  for (auto term : {&Simulation::EnergyBudget::absorbed, &Simulation::EnergyBudget::contact_loss,
                    &Simulation::EnergyBudget::punch_work, &Simulation::EnergyBudget::friction_loss,
                    &Simulation::EnergyBudget::friction_dissipation, &Simulation::EnergyBudget::sliding_work})
    if (!same_bits(ea.*term, eb.*term)) ++n;
  return n;
}

void expect_same_run(const Case& c) {
  SCOPED_TRACE(c.name);
  BlockedAlongside run(scene_of(c), c.block, c.tile_columns);
  Simulation &ref = run.ref, &blocked = run.blocked;
  if (c.noisy) {
    std::vector<double> u, v;
    indentlab::testing::random_state(ref, 25, u, v);
    for (auto* w : {&u, &v})
      for (double& x : *w)
        x *= 1e-4;
    SimulationTestAccess::set_state(ref, u, v, u, v);
    SimulationTestAccess::set_state(blocked, u, v, u, v);
  }
  ASSERT_TRUE(ref.energy_budget().available);
  EXPECT_GT(blocked.time_block(), 1) << "the run is blocked";
  ASSERT_EQ(ref.steps(), c.steps);
  run.step_to_end(step_mismatches);
  run.expect_same_end(c.min_tiles, c.threads);
  EXPECT_TRUE(same_bits(ref.energy_budget().elastic, blocked.energy_budget().elastic));
  // What is compared is there: contact, waves in the layer, and under
  // friction slip (and, under a punch that does not slide, stick).
  const Simulation::EnergyBudget e = ref.energy_budget();
  EXPECT_GT(ref.load(), 0.0);
  EXPECT_GT(e.absorbed, 0.0);
  if (c.contact == ContactKind::Friction) {
    const auto& st = ref.surface().stick;
    if (!c.sliding) {
      EXPECT_GT(std::count(st.begin(), st.end(), 1), 0) << "nodes stick";
    }
    EXPECT_GT(e.friction_dissipation, 0.0) << "nodes slip";
  }
  if (c.sliding) {
    EXPECT_GT(ref.punch_position(), 3 * ref.h()) << "the punch has crossed nodes";
  }
}

template <class G> Case in(Case c) {
  c.geometry = G::geometry;
  c.precision = G::precision;
  return c;
}

// The sliding punch over the whole width (scene_of), 200 steps, in P's precision.
template <class P> Case sliding_case(const char* name, ContactKind contact) {
  Case c{name};
  c.precision = P::precision;
  c.contact = contact;
  c.sliding = true;
  c.steps = 200;
  return c;
}

// The case as `name`: T = `block` over tiles of `tile_columns` columns (1:
// the narrowest, 32), at least `min_tiles` in a pass.
Case on_tiles(Case c, const char* name, int block, int tile_columns, int min_tiles) {
  c.name = name;
  c.block = block;
  c.tile_columns = tile_columns;
  c.min_tiles = min_tiles;
  return c;
}

// The case on two threads over the whole grid (no active region) at h = dx,
// `steps` steps from noise (in the layer from the start).
Case two_threads_from_noise(Case c, double dx, int steps) {
  c.threads = 2;
  c.dx = dx;
  c.steps = steps;
  c.noisy = true;
  c.active_region = false;
  return c;
}

template <class G> class BlockedFriction : public ::testing::Test {};
TYPED_TEST_SUITE(BlockedFriction, indentlab::testing::BothGeometriesAndPrecisions,
                 indentlab::testing::CaseName);

template <Precision P> struct PrecisionCase { static constexpr Precision precision = P; };
struct PrecisionName {
  template <class C> static std::string GetName(int) { return to_string(C::precision); }
};
using BothPrecisions = ::testing::Types<PrecisionCase<Precision::Double>, PrecisionCase<Precision::Float>>;
template <class P> class BlockedSliding : public ::testing::Test {};
TYPED_TEST_SUITE(BlockedSliding, BothPrecisions, PrecisionName);

} // namespace

// One thread: T chosen, tiles chosen; T = 16 over the narrowest tiles (32
// columns, leaning 15 columns over a pass), the active region growing under them.
TYPED_TEST(BlockedFriction, OneThread) {
  expect_same_run(in<TypeParam>({"friction, 1 thread, automatic T"}));
  expect_same_run(on_tiles(in<TypeParam>({""}), "friction, 1 thread, T = 16, tiles of 32", 16, 1, 3));
}

// Two threads over tiles of 45 columns (2.0 x 1.25 at h = 0.005: 401 x 251,
// whole grid, so that the pass goes parallel), T = 9, 60 steps from noise
// (in the layer from the start).
TYPED_TEST(BlockedFriction, TwoThreads) {
  Case c = two_threads_from_noise(
      on_tiles(in<TypeParam>({""}), "friction, 2 threads, T = 9, tiles of 45", 9, 45, 6), 0.005, 60);
  c.width = 2.0;
  c.depth = 1.25;
  expect_same_run(c);
}

// The sliding punch over the whole width (the damping layer at both ends),
// smooth and with friction, at U = 0.3 and at U(t) from a table: one thread
// (T chosen; T = 7 over the narrowest tiles) and, smooth at U = 0.3 and
// with friction at U(t), two threads (0.8 x 1.0 at h = 0.004: 401 x 251,
// whole grid, T = 5, tiles of 40, 60 steps from noise).
TYPED_TEST(BlockedSliding, OneAndTwoThreads) {
  for (ContactKind contact : {ContactKind::Smooth, ContactKind::Friction})
    for (bool table : {false, true}) {
      Case c = sliding_case<TypeParam>("sliding, 1 thread, automatic T", contact);
      c.speed_table = table;
      SCOPED_TRACE(std::string(to_string(contact)) + (table ? ", U(t) table" : ", U = 0.3"));
      expect_same_run(c);
      expect_same_run(on_tiles(c, "sliding, 1 thread, T = 7, tiles of 32", 7, 1, 4));
      if (table != (contact == ContactKind::Friction)) continue;
      Case two =
          two_threads_from_noise(on_tiles(c, "sliding, 2 threads, T = 5, tiles of 40", 5, 40, 6), 0.004, 60);
      two.depth = 1.0;
      expect_same_run(two);
    }
}

// The whole width's left damping layer, columns [0, 20): a smooth slider
// whose waves reach it (from x = 0 at c1 = 1, past x = -0.6 from t = 0.6),
// over tiles of 32 (the left layer inside the first tile), T = 6; the field
// in the left layer is nonzero at the end, and the blocked run steps it
// with the layer's coefficients as advance() does.
TYPED_TEST(BlockedSliding, LeftDampingLayer) {
  const Case c = on_tiles(sliding_case<TypeParam>("", ContactKind::Smooth),
                          "sliding, smooth, left layer, T = 6, tiles of 32", 6, 1, 4);
  expect_same_run(c);
  Simulation sim(scene_of(c));
  sim.set_time_block(6);
  while (!sim.finished())
    sim.advance(50);
  std::vector<double> u;
  sim.compute_field(FieldKind::U, u);
  double largest = 0;
  for (int j = 0; j < sim.ny(); ++j)
    for (int i = 0; i < 20; ++i)
      largest = std::max(largest, std::abs(u[static_cast<size_t>(j) * sim.nx() + i]));
  EXPECT_GT(largest, 1e-6) << "the waves reached the left layer";
}

// The runner: a friction run and a sliding one with receivers (sampled at
// each level of a pass), blocked between field reads (fields_every = 0)
// against step by step (fields_every = 1): every step's edges, load, stick
// zone and budget terms, the receivers' traces and the slider's energy
// balance in the summary, identical.
TEST(BlockedBudget, RunnerWithReceivers) {
  for (bool sliding : {false, true}) {
    Case c{sliding ? "runner, sliding friction, receivers" : "runner, friction, receivers"};
    c.sliding = sliding;
    c.steps = 200;
    Scene s = scene_of(c);
    s.receivers = {{0.1, 0.0}, {0.2, 0.3}};
    ASSERT_GT(Simulation(s).time_block(), 1) << "blocked between field reads";
    std::vector<double> series[2];
    double balance[2] = {0, 0};
    for (int every : {1, 0}) {
      RunOptions o;
      o.fields_every = every;
      auto& out = series[every];
      o.after_step = [&](const Simulation& sim, const RunRecorder& rec) {
        const auto b = sim.energy_budget();
        for (double x :
             {sim.contact_left(), sim.contact_right(), sim.load(), sim.stick_edge(), b.absorbed,
              b.contact_loss, b.punch_work, b.friction_loss, b.friction_dissipation, b.sliding_work})
          out.push_back(x);
        for (std::size_t f = 0; f < rec.receivers().fields().size(); ++f) {
          const auto last = rec.receivers().last(f);
          out.insert(out.end(), last.begin(), last.end());
        }
      };
      const RunSummary r = run_scene(s, o);
      // The summary's balance is a slider's (docs/sliding.md).
      ASSERT_EQ(r.energy_balance_error.has_value(), sliding);
      balance[every] = r.energy_balance_error.value_or(0.0);
    }
    SCOPED_TRACE(c.name);
    ASSERT_EQ(series[0].size(), series[1].size());
    int mismatches = 0;
    for (std::size_t k = 0; k < series[0].size(); ++k)
      if (!same_bits(series[0][k], series[1][k])) ++mismatches;
    EXPECT_EQ(mismatches, 0);
    EXPECT_TRUE(same_bits(balance[0], balance[1]));
  }
}

// The adhesive slider (whole width, U = 0.3): a touching node moves with
// the punch, u = u_frozen + x_p of its level, so each level's x_p reaches
// the contact itself, not only the budget; one thread, T chosen and T = 7
// over the narrowest tiles.
TYPED_TEST(BlockedSliding, Adhesive) {
  const Case c = sliding_case<TypeParam>("sliding, adhesive, 1 thread, automatic T", ContactKind::Adhesive);
  expect_same_run(c);
  expect_same_run(on_tiles(c, "sliding, adhesive, 1 thread, T = 7, tiles of 32", 7, 1, 4));
}
