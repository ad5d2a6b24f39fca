// Temporal blocking (issue 14, item 2): Simulation::advance(), T steps per
// pass over the grid, against step() one step at a time (the reference: the
// unblocked sweep). Same operations on the same values, so the results are
// compared bit for bit, at every step (surface, edge, load) and after 1000
// steps (energy over the whole field, the field u and v).

#include <gtest/gtest.h>

#include <vector>

#include "indentlab/simulation.hpp"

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
  double dx = 0.01; // 201 x 126 nodes; 0.005 (401 x 251) goes parallel with 2 threads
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
  s.output.snapshot_interval = 0;
  return s;
}

void expect_same_run(const Case& c) {
  SCOPED_TRACE(c.name);
  const Scene s = scene_of(c);
  Simulation ref(s), blocked(s);
  blocked.set_time_block(c.block);
  if (c.surface == SurfaceScheme::Sbp) {
    EXPECT_GT(blocked.time_block(), 1);
  } else {
    EXPECT_EQ(blocked.time_block(), 1) << "the paper's closure is never blocked";
  }
  ASSERT_EQ(ref.steps(), c.steps);
  int mismatches = 0;
  // A pass size that does not divide the run, so that passes end anywhere.
  while (!blocked.finished()) {
    blocked.advance(37, [&] {
      ref.step();
      ASSERT_EQ(ref.step_index(), blocked.step_index());
      const auto& a = ref.surface();
      const auto& b = blocked.surface();
      for (int i = 0; i < ref.nx(); ++i)
        if (a.u[i] != b.u[i] || a.v[i] != b.v[i] || a.sigma_yy[i] != b.sigma_yy[i]) ++mismatches;
      if (ref.edge_subgrid() != blocked.edge_subgrid() || ref.load() != blocked.load() ||
          ref.active_columns() != blocked.active_columns() || ref.active_rows() != blocked.active_rows())
        ++mismatches;
    });
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_TRUE(ref.finished());
  EXPECT_EQ(ref.cell_updates(), blocked.cell_updates());
  EXPECT_GT(ref.load(), 0.0) << "the punch is in contact";
  EXPECT_EQ(ref.energy(), blocked.energy());
  std::vector<float> fa, fb;
  for (FieldKind f : {FieldKind::U, FieldKind::V}) {
    ref.compute_field(f, fa);
    blocked.compute_field(f, fb);
    EXPECT_EQ(fa, fb) << to_string(f);
  }
}

} // namespace

#ifndef INDENTLAB_BLOCKING_THREADS_LONG
TEST(TimeBlocking, SmoothDampedWholeGrid) {
  expect_same_run({"smooth, damping layer, whole grid, 1 thread, double, automatic T", ContactKind::Smooth,
                   FarBoundary::Absorbing, false, 1, Precision::Double, 0});
}

TEST(TimeBlocking, AdhesiveFixedActiveRegionOddBlock) {
  expect_same_run({"adhesive, fixed, active region, 1 thread, double, T = 5", ContactKind::Adhesive,
                   FarBoundary::Fixed, true, 1, Precision::Double, 5});
}

TEST(TimeBlocking, AdhesiveDampedFloat) {
  expect_same_run({"adhesive, damping layer, active region, 1 thread, float, T = 8", ContactKind::Adhesive,
                   FarBoundary::Absorbing, true, 1, Precision::Float, 8});
}

TEST(TimeBlocking, PaperClosureIsNotBlocked) {
  expect_same_run({"paper closure, smooth, damping layer", ContactKind::Smooth, FarBoundary::Absorbing, true,
                   1, Precision::Double, 0, SurfaceScheme::Paper});
}

// Two threads, each on its own columns, one barrier per wave: a grid that
// goes parallel (401 x 251), both contacts, both precisions, 40 steps here;
// the 1000-step runs are in test_blocking_threads (slow).
TEST(TimeBlocking, TwoThreadsShort) {
  expect_same_run({"smooth, damping layer, whole grid, 2 threads, double, 40 steps", ContactKind::Smooth,
                   FarBoundary::Absorbing, false, 2, Precision::Double, 0, SurfaceScheme::Sbp, 40, 0.005});
  expect_same_run({"adhesive, damping layer, whole grid, 2 threads, float, T = 7, 120 steps",
                   ContactKind::Adhesive, FarBoundary::Absorbing, false, 2, Precision::Float, 7,
                   SurfaceScheme::Sbp, 40, 0.005});
}

#else
TEST(TimeBlocking, TwoThreads1000Steps) {
  expect_same_run({"smooth, damping layer, whole grid, 2 threads, double", ContactKind::Smooth,
                   FarBoundary::Absorbing, false, 2, Precision::Double, 0, SurfaceScheme::Sbp, 1000, 0.005});
  expect_same_run({"adhesive, fixed, active region, 2 threads, double, T = 6", ContactKind::Adhesive,
                   FarBoundary::Fixed, true, 2, Precision::Double, 6, SurfaceScheme::Sbp, 1000, 0.005});
}
#endif

#ifndef INDENTLAB_BLOCKING_THREADS_LONG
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
