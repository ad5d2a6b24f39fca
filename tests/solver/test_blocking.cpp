// Temporal blocking: Simulation::advance(), T steps per
// pass over the grid, against step() one step at a time (the reference: the
// unblocked sweep). Same operations on the same values, so the results are
// compared bit for bit, at every step (surface, edge, load) and after 1000
// steps (energy over the whole field, the field u and v).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/sweep.hpp"
#include "indentlab/testing/simulation_access.hpp"

#include "support/blocked_alongside.hpp"
#include "support/geometry_cases.hpp"

using namespace indentlab;

namespace {

struct Case {
  const char* name;
  ContactKind contact;
  FarBoundary far;
  bool active_region;
  int threads;
  Precision precision;
  int block; // 0: automatic
  SurfaceScheme surface = SurfaceScheme::Sbp;
  int steps = 1000;
  double dx = 0.01;      // 201 x 126 nodes; 0.005 (401 x 251) goes parallel with 2 threads
  bool receding = false; // p(t) of the preset unload_wedge: 0.02 at t = 0.5, back to 0 at t = 1
  Geometry geometry = Geometry::Plane;
  int tile_columns = 0; // columns per tile of the pass: 0 automatic
  int min_tiles = 0;    // the fewest tiles a pass must have had (the tiling is exercised)
  // Leans the passes of two tiles or more must have had (cut_tiles in
  // indentlab/pass_choice.hpp): one column a level, a cache line a level.
  bool lean_column = false, lean_line = false;
};

Scene scene_of(const Case& c) {
  Scene s;
  s.grid.dx = c.dx;
  s.grid.width = 2.0;
  s.grid.depth = 1.25;
  s.time.t_end = c.steps * s.grid.courant * s.grid.dx;
  s.contact = c.contact;
  s.boundary.far = c.far;
  s.scheme.active_region = c.active_region;
  s.scheme.threads = c.threads;
  s.scheme.precision = c.precision;
  s.scheme.surface = c.surface;
  s.motion.V = 0.02;
  if (c.receding) {
    s.motion.kind = MotionKind::Table;
    s.motion.points = {{0.0, 0.0}, {0.5, 0.02}, {1.0, 0.0}, {2.0, 0.0}};
  }
  s.geometry = c.geometry;
  s.output.snapshot_interval = 0;
  return s;
}

void expect_same_run(const Case& c) {
  SCOPED_TRACE(c.name);
  indentlab::testing::BlockedAlongside run(scene_of(c), c.block, c.tile_columns);
  const Simulation &ref = run.ref, &blocked = run.blocked;
  if (c.surface == SurfaceScheme::Sbp) {
    EXPECT_GT(blocked.time_block(), 1);
  } else {
    EXPECT_EQ(blocked.time_block(), 1) << "the paper's closure is never blocked";
  }
  ASSERT_EQ(ref.steps(), c.steps);
  int max_edge = -1;
  run.step_to_end([&](const Simulation& a, const Simulation& b) {
    max_edge = std::max(max_edge, a.edge_index());
    return indentlab::testing::surface_mismatches(a, b);
  });
  run.expect_same_end(c.min_tiles, c.threads);
  const int line = c.precision == Precision::Float ? 16 : 8; // values per 64-byte cache line
  for (int lean : run.leans)
    EXPECT_TRUE(lean == 1 || lean == line) << "a tile lean of " << lean;
  if (c.lean_column) {
    EXPECT_EQ(run.leans.count(1), 1u) << "tiles leaning one column a level";
  }
  if (c.lean_line) {
    EXPECT_EQ(run.leans.count(line), 1u) << "tiles leaning a cache line a level";
  }
  if (c.receding) {
    EXPECT_GT(max_edge, 5) << "the contact grew";
    if (c.geometry == Geometry::Plane) {
      EXPECT_EQ(ref.edge_index(), -1) << "and receded to nothing";
      EXPECT_EQ(ref.load(), 0.0);
    } else {
      // r-z, smooth: the cone's tip node on the axis is still touching at t = 1.
      EXPECT_LE(ref.edge_index(), 0) << "and receded to the axis node at most";
    }
  } else {
    EXPECT_GT(ref.load(), 0.0) << "the punch is in contact";
  }
  EXPECT_EQ(ref.energy(), blocked.energy());
}

// Each test below runs in both geometries (typed tests: r-z has its own row
// kernel with per-column coefficients, the axis column, no mirror ghost; the
// default wedge profile is a cone in r-z) and, in the TimeBlockingCase suite,
// in both precisions (in<Case>() sets the geometry and the precision over
// those the list gives): the same comparison, bit for bit.
template <class G> Case in(Case c) {
  c.geometry = G::geometry;
  c.precision = G::precision;
  return c;
}

template <class G> class TimeBlockingCase : public ::testing::Test {};
TYPED_TEST_SUITE(TimeBlockingCase, indentlab::testing::BothGeometriesAndPrecisions,
                 indentlab::testing::CaseName);

template <class G> class TimeBlockingGeometry : public ::testing::Test {};
TYPED_TEST_SUITE(TimeBlockingGeometry, indentlab::testing::BothGeometries, indentlab::testing::GeometryName);

} // namespace

#ifndef INDENTLAB_BLOCKING_THREADS_LONG
TYPED_TEST(TimeBlockingCase, SmoothDampedWholeGrid) {
  expect_same_run(
      in<TypeParam>({"smooth, damping layer, whole grid, 1 thread, automatic T", ContactKind::Smooth,
                     FarBoundary::Absorbing, false, 1, Precision::Double, 0}));
}

TYPED_TEST(TimeBlockingCase, AdhesiveFixedActiveRegionOddBlock) {
  expect_same_run(in<TypeParam>({"adhesive, fixed, active region, 1 thread, T = 5", ContactKind::Adhesive,
                                 FarBoundary::Fixed, true, 1, Precision::Double, 5}));
}

// Damping layer and active region at T = 8, both contacts (the plane's float
// case was adhesive, the r-z one smooth).
TYPED_TEST(TimeBlockingCase, DampedActiveRegionBothContacts) {
  expect_same_run(
      in<TypeParam>({"adhesive, damping layer, active region, 1 thread, T = 8", ContactKind::Adhesive,
                     FarBoundary::Absorbing, true, 1, Precision::Double, 8}));
  expect_same_run(in<TypeParam>({"smooth, damping layer, active region, 1 thread, T = 8", ContactKind::Smooth,
                                 FarBoundary::Absorbing, true, 1, Precision::Double, 8}));
}

TEST(TimeBlocking, PaperClosureIsNotBlocked) {
  expect_same_run({"paper closure, smooth, damping layer", ContactKind::Smooth, FarBoundary::Absorbing, true,
                   1, Precision::Double, 0, SurfaceScheme::Paper});
}

// Two threads, each on its own tiles, each tile after the one to its right: a grid that
// goes parallel (401 x 251), both contacts, both precisions, 40 steps here;
// the 1000-step runs are in test_blocking_threads (slow). The pass is forced
// (T given): the automatic choice steps a grid this small on two threads
// one step at a time (indentlab/pass_choice.hpp).
TYPED_TEST(TimeBlockingGeometry, TwoThreadsShort) {
  Case smooth{"smooth, damping layer, whole grid, 2 threads, double, T = 16, 40 steps",
              ContactKind::Smooth,
              FarBoundary::Absorbing,
              false,
              2,
              Precision::Double,
              16,
              SurfaceScheme::Sbp,
              40,
              0.005};
  smooth.geometry = TypeParam::geometry;
  expect_same_run(smooth);
  Case adhesive{"adhesive, damping layer, whole grid, 2 threads, float, T = 7, 40 steps",
                ContactKind::Adhesive,
                FarBoundary::Absorbing,
                false,
                2,
                Precision::Float,
                7,
                SurfaceScheme::Sbp,
                40,
                0.005};
  adhesive.geometry = TypeParam::geometry;
  expect_same_run(adhesive);
}

namespace {

// One thread over tiles of `tile_columns` columns, at least `min_tiles` in
// a pass, T = `block`, on 201 x 126 (h = 0.01), double, 300 steps.
Case one_thread_on_tiles(const char* name, ContactKind contact, FarBoundary far, bool active_region,
                         int block, int tile_columns, int min_tiles) {
  Case c{name, contact, far, active_region, 1, Precision::Double, block};
  c.steps = 300;
  c.tile_columns = tile_columns;
  c.min_tiles = min_tiles;
  return c;
}

// Two threads over tiles of `tile_columns` columns, at least `min_tiles` in
// a pass, T = `block`, on the whole grid of 401 x 251 (h = 0.005: the pass
// goes parallel), double, 60 steps.
Case two_threads_on_tiles(const char* name, ContactKind contact, FarBoundary far, int block, int tile_columns,
                          int min_tiles) {
  Case c{name, contact, far, false, 2, Precision::Double, block, SurfaceScheme::Sbp, 60, 0.005};
  c.tile_columns = tile_columns;
  c.min_tiles = min_tiles;
  return c;
}

} // namespace

// Column tiles (step/blocked.hpp: edges leaning one column a level, each
// tile after the one to its right): one thread over several tiles, the cuts
// at odd columns (201 columns in tiles of 37: cuts at 33, 67, 100, 134, 167),
// whole grid and active region (whose width and depth start below the tiles'
// and T: at first one tile, T beyond the active rows), both contacts, T = 16,
// 16 and 3 (the tiles at their narrowest, 32 columns, leaning 15 columns).
TYPED_TEST(TimeBlockingCase, TilesOneThread) {
  Case whole = one_thread_on_tiles("smooth, damping layer, whole grid, 1 thread, T = 16, tiles of 37",
                                   ContactKind::Smooth, FarBoundary::Absorbing, false, 16, 37, 6);
  whole.lean_column = true;
  expect_same_run(in<TypeParam>(whole));
  // Tiles of 1: the narrowest the pass allows; the active region reaches about 170 columns.
  Case narrow = one_thread_on_tiles("adhesive, fixed, active region, 1 thread, T = 16, tiles of 32",
                                    ContactKind::Adhesive, FarBoundary::Fixed, true, 16, 1, 5);
  narrow.lean_column = true;
  expect_same_run(in<TypeParam>(narrow));
  expect_same_run(
      in<TypeParam>(one_thread_on_tiles("smooth, damping layer, active region, 1 thread, T = 3, tiles of 40",
                                        ContactKind::Smooth, FarBoundary::Absorbing, true, 3, 40, 4)));
}

// Two threads over several tiles each, every tile waiting for the one to its
// right (401 x 251, tiles of 45 and 64 columns: 8 and 6 tiles), both
// contacts, whole grid, 60 steps.
TYPED_TEST(TimeBlockingCase, TilesTwoThreads) {
  expect_same_run(
      in<TypeParam>(two_threads_on_tiles("smooth, damping layer, whole grid, 2 threads, T = 9, tiles of 45",
                                         ContactKind::Smooth, FarBoundary::Absorbing, 9, 45, 8)));
  expect_same_run(
      in<TypeParam>(two_threads_on_tiles("adhesive, fixed, whole grid, 2 threads, T = 14, tiles of 64",
                                         ContactKind::Adhesive, FarBoundary::Fixed, 14, 64, 6)));
}

// Tiles wide enough to lean a cache line a level (cut_tiles: edges on cache
// lines, the inner ones moved left by half the pass's lean), two threads,
// both contacts: two tiles of about 200 columns at T = 16 and four of about
// 100 at T = 9 (401 x 251), in double (8 columns a line) and float (16).
TYPED_TEST(TimeBlockingCase, TilesLeanACacheLine) {
  Case two = two_threads_on_tiles("smooth, damping layer, whole grid, 2 threads, T = 16, tiles of 200",
                                  ContactKind::Smooth, FarBoundary::Absorbing, 16, 200, 2);
  two.lean_line = true;
  expect_same_run(in<TypeParam>(two));
  Case four = two_threads_on_tiles("adhesive, fixed, whole grid, 2 threads, T = 9, tiles of 100",
                                   ContactKind::Adhesive, FarBoundary::Fixed, 9, 100, 4);
  four.lean_line = true;
  expect_same_run(in<TypeParam>(four));
}

// The receding contact over tiles of 33 columns on one thread (nodes leave
// the contact inside a pass, in the first tile, whose edge leans over it).
TYPED_TEST(TimeBlockingGeometry, TilesRecedingContact) {
  for (ContactKind contact : {ContactKind::Smooth, ContactKind::Adhesive}) {
    Case c{contact == ContactKind::Smooth ? "receding, smooth, T = 6, tiles of 33"
                                          : "receding, adhesive, T = 6, tiles of 33",
           contact,
           FarBoundary::Absorbing,
           false,
           1,
           Precision::Double,
           6};
    c.steps = 200;
    c.receding = true;
    c.tile_columns = 33;
    c.min_tiles = 6;
    c.geometry = TypeParam::geometry;
    expect_same_run(c);
  }
}

#else
TEST(TimeBlocking, TwoThreads1000Steps) {
  expect_same_run({"smooth, damping layer, whole grid, 2 threads, double, T = 16", ContactKind::Smooth,
                   FarBoundary::Absorbing, false, 2, Precision::Double, 16, SurfaceScheme::Sbp, 1000, 0.005});
  expect_same_run({"adhesive, fixed, active region, 2 threads, double, T = 6", ContactKind::Adhesive,
                   FarBoundary::Fixed, true, 2, Precision::Double, 6, SurfaceScheme::Sbp, 1000, 0.005});
  Case rz{"r-z, smooth, damping layer, whole grid, 2 threads, double, T = 16",
          ContactKind::Smooth,
          FarBoundary::Absorbing,
          false,
          2,
          Precision::Double,
          16,
          SurfaceScheme::Sbp,
          1000,
          0.005};
  rz.geometry = Geometry::Axisymmetric;
  expect_same_run(rz);
}
#endif

#ifndef INDENTLAB_BLOCKING_THREADS_LONG
// Receding contact (a motion table that goes down): nodes leave the contact
// inside a pass, the edge recedes to nothing; both contacts.
TYPED_TEST(TimeBlockingGeometry, RecedingContact) {
  for (ContactKind contact : {ContactKind::Smooth, ContactKind::Adhesive}) {
    Case c{contact == ContactKind::Smooth ? "receding, smooth, T = 6" : "receding, adhesive, T = 6",
           contact,
           FarBoundary::Absorbing,
           true,
           1,
           Precision::Double,
           6};
    c.steps = 200; // t = 1: the surface separates completely near t = 0.75 (docs/impact.md)
    c.receding = true;
    c.geometry = TypeParam::geometry;
    expect_same_run(c);
  }
}

// An impacting punch's motion depends on every step's load: never blocked,
// and advance() gives what step() gives.
TEST(TimeBlocking, ImpactIsNotBlocked) {
  Case c{"impact", ContactKind::Smooth, FarBoundary::Absorbing, true, 1, Precision::Double, 8};
  Scene s = scene_of(c);
  s.time.t_end = 200 * s.grid.courant * s.grid.dx;
  s.motion.kind = MotionKind::Impact;
  s.motion.mass = 0.2;
  s.motion.V0 = 0.05;
  Simulation ref(s), blocked(s);
  blocked.set_time_block(8);
  EXPECT_EQ(blocked.time_block(), 1);
  while (!ref.finished())
    ref.step();
  while (!blocked.finished())
    blocked.advance(50);
  EXPECT_GT(ref.load(), 0.0);
  EXPECT_EQ(ref.penetration(), blocked.penetration());
  EXPECT_EQ(ref.energy(), blocked.energy());
  EXPECT_EQ(ref.surface().v, blocked.surface().v);
}

// The runner: blocked between field reads (fields_every = 0) against step by
// step (fields_every = 1), with and without receivers (whose nodes the pass
// samples at each level): every step's edge and load, and the receivers'
// traces, identical.
TEST(TimeBlocking, RunnerWithAndWithoutReceivers) {
  for (bool receivers : {false, true}) {
    Case c{receivers ? "runner, receivers" : "runner",
           ContactKind::Smooth,
           FarBoundary::Absorbing,
           true,
           1,
           Precision::Double,
           0};
    Scene s = scene_of(c);
    s.time.t_end = 300 * s.grid.courant * s.grid.dx;
    if (receivers) s.receivers = {{0.3, 0.0}, {0.2, 0.4}};
    std::vector<double> series[2], traces[2];
    for (int every : {1, 0}) {
      RunOptions o;
      o.fields_every = every;
      auto& out = series[every];
      auto& tr = traces[every];
      o.after_step = [&](const Simulation& sim, const RunRecorder& rec) {
        out.push_back(sim.edge_subgrid());
        out.push_back(sim.load());
        if (rec.receivers().count() > 0)
          for (std::size_t f = 0; f < rec.receivers().fields().size(); ++f) {
            const auto last = rec.receivers().last(f);
            tr.insert(tr.end(), last.begin(), last.end());
          }
      };
      run_scene(s, o);
    }
    SCOPED_TRACE(c.name);
    EXPECT_EQ(series[0].size(), 600u);
    EXPECT_EQ(series[0], series[1]);
    EXPECT_EQ(traces[0], traces[1]);
    if (receivers) {
      EXPECT_FALSE(traces[1].empty());
      double largest = 0;
      for (double x : traces[1])
        largest = std::max(largest, std::abs(x));
      EXPECT_GT(largest, 0.0) << "the waves reached a receiver";
    }
  }
}

// A sweep case reads only the run's summary, so run_sweep_case advances
// blocked; its row (load, contact speed from the fit of the edge over every
// step) must be that of the same scene stepped one step at a time
// (run_scene with fields_every = 1), bit for bit, for both contacts. The
// preset keeps its snapshot interval (no file: nothing is read there).
TEST(TimeBlocking, SweepCaseBlockedEqualsStepByStep) {
  const SweepSpec spec = sweep_spec_from_json_text(R"({"base": {"preset": "fig2"},
    "set": {"grid.dx": 0.01, "time.t_end": 1.0, "scheme.threads": 1},
    "axes": {"contact": ["smooth", "adhesive"]}})");
  ASSERT_EQ(spec.case_count(), 2);
  for (long k = 0; k < spec.case_count(); ++k) {
    const SweepCase c = sweep_case(spec, k);
    ASSERT_EQ(c.refusal, "");
    ASSERT_GT(c.scene.output.snapshot_interval, 0.0);
    EXPECT_GT(Simulation(c.scene).time_block(), 1) << "the case is blocked";
    const auto row = run_sweep_case(spec, c, nullptr);
    ASSERT_TRUE(row.has_value());
    ASSERT_EQ(row->status, "ok") << row->message;
    RunOptions o;
    o.fields_every = 1;
    const RunSummary ref = run_scene(c.scene, o);
    SCOPED_TRACE(k);
    EXPECT_EQ(row->steps, std::optional<long>(ref.steps));
    ASSERT_TRUE(row->load && row->contact_speed);
    EXPECT_EQ(*row->load, ref.load);
    EXPECT_EQ(*row->contact_speed, ref.contact_speed);
    // The whole summary of the blocked run, not only the row's columns.
    o.fields_every = 0;
    const RunSummary blocked = run_scene(c.scene, o);
    EXPECT_EQ(blocked.edge_subgrid, ref.edge_subgrid);
    EXPECT_EQ(blocked.max_load, ref.max_load);
    EXPECT_EQ(blocked.contact_speed_grid, ref.contact_speed_grid);
    EXPECT_EQ(blocked.contact_speed_load, ref.contact_speed_load);
  }
}

#if defined(__x86_64__)
// The row sweeps flush denormals (FTZ and DAZ in MXCSR) and restore the
// caller's floating-point environment: after step() and advance() (one and
// two threads) MXCSR's control bits (6-15: DAZ, exception masks, rounding,
// FTZ; bits 0-5 are sticky exception flags) are what they were, and a
// denormal computed by the caller afterwards is still a denormal.
TEST(TimeBlocking, CallersFloatingPointEnvironmentIsRestored) {
  const auto control = [] { return _mm_getcsr() & ~0x3Fu; };
  const unsigned before = control();
  for (int threads : {1, 2}) {
    Case c{"mxcsr", ContactKind::Smooth, FarBoundary::Absorbing, true, threads, Precision::Float, 0};
    c.dx = 0.005; // 401 x 251: two threads go parallel
    Scene s = scene_of(c);
    s.time.t_end = 40 * s.grid.courant * s.grid.dx;
    Simulation sim(s);
    sim.step();
    EXPECT_EQ(control(), before);
    sim.advance(20, [&] { EXPECT_EQ(control(), before) << "on_step runs in the caller's environment"; });
    EXPECT_EQ(control(), before);
  }
  volatile double tiny = 1e-300;
  const double denormal = tiny * 1e-10;
  EXPECT_GT(denormal, 0.0);
  EXPECT_EQ(std::fpclassify(denormal), FP_SUBNORMAL);
}
#endif

// advance() and step() can be mixed: a blocked pass, one step, a pass.
TEST(TimeBlocking, MixedWithStep) {
  Case c{"mixed", ContactKind::Smooth, FarBoundary::Absorbing, true, 1, Precision::Double, 4};
  Scene s = scene_of(c);
  s.time.t_end = 50 * s.grid.courant * s.grid.dx;
  Simulation ref(s), mixed(s);
  mixed.set_time_block(4);
  while (!ref.finished())
    ref.step();
  while (!mixed.finished()) {
    mixed.advance(7);
    mixed.step();
  }
  EXPECT_EQ(ref.energy(), mixed.energy());
  EXPECT_EQ(ref.surface().v, mixed.surface().v);
}
#endif
