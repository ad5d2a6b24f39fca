// Probes inside a blocked pass (Simulation::set_probes): the values that
// node_value() gives at the probed nodes inside advance()'s on_step(), every
// step, against step() one step at a time and node_value() after it (the
// reference: the unblocked sweep). Same operations on the same values, so
// compared bit for bit: every field kind, nodes on the surface row, the rows
// below it, deep rows and rows beyond the active region, both contacts, both
// geometries and precisions, one and two threads (the threaded pass forced);
// and the runner with receivers blocked against step by step, every sample.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "indentlab/field_kind.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"

#include "support/geometry_cases.hpp"

using namespace indentlab;

namespace {

const FieldKind kAllKinds[] = {FieldKind::U,        FieldKind::V,          FieldKind::Displacement,
                               FieldKind::Speed,    FieldKind::Divergence, FieldKind::Curl,
                               FieldKind::SigmaXX,  FieldKind::SigmaYY,    FieldKind::SigmaXY,
                               FieldKind::MaxShear, FieldKind::SigmaTT};

Scene probe_scene(Geometry geometry, Precision precision, ContactKind contact, int threads, double dx) {
  Scene s;
  s.geometry = geometry;
  s.grid.dx = dx;
  s.grid.width = 2.0;
  s.grid.depth = 1.25;
  s.time.t_end = 60 * s.grid.courant * dx;
  s.contact = contact;
  s.boundary.far = FarBoundary::Absorbing;
  s.scheme.precision = precision;
  s.scheme.threads = threads;
  s.motion.V = 0.02;
  s.output.snapshot_interval = 0;
  return s;
}

// Every kind at columns 0, 1, 3, 7, ... of rows 0, 1, 2, 3, 6, 20, 60 and the
// last (beyond the active region for most steps).
std::vector<Simulation::Probe> probes_of(const Simulation& sim) {
  std::vector<Simulation::Probe> out;
  for (int j : {0, 1, 2, 3, 6, 20, 60, sim.ny() - 1})
    for (int i : {0, 1, 2, 3, 7, 15, 31, 63, 127})
      for (FieldKind kind : kAllKinds)
        out.push_back({kind, i, j});
  return out;
}

void expect_probes_equal(const Scene& s, int T) {
  Simulation ref(s), blocked(s);
  const auto probes = probes_of(ref);
  blocked.set_probes(probes);
  blocked.set_time_block(T);
  ASSERT_EQ(blocked.time_block(), T);
  std::vector<double> a, b;
  auto sample = [&](const Simulation& sim, std::vector<double>& out) {
    for (const auto& p : probes)
      out.push_back(sim.node_value(p.kind, p.i, p.j));
  };
  while (!ref.finished()) {
    ref.step();
    sample(ref, a);
  }
  blocked.advance(blocked.steps(), [&] { sample(blocked, b); });
  ASSERT_EQ(a.size(), b.size());
  int differ = 0, nonzero = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const bool d = std::memcmp(&a[k], &b[k], sizeof(double)) != 0;
    if (d && differ < 12) {
      const auto& p = probes[k % probes.size()];
      ADD_FAILURE() << "step " << k / probes.size() + 1 << " kind " << static_cast<int>(p.kind) << " i "
                    << p.i << " j " << p.j << ": " << a[k] << " vs " << b[k];
    }
    differ += d;
    nonzero += a[k] != 0;
  }
  EXPECT_EQ(differ, 0) << "of " << a.size() << " samples";
  EXPECT_GT(nonzero, static_cast<int>(a.size() / 20)) << "the waves reached the probes";
}

template <class C> class BlockedProbes : public ::testing::Test {};
TYPED_TEST_SUITE(BlockedProbes, indentlab::testing::BothGeometriesAndPrecisions,
                 indentlab::testing::CaseName);

TYPED_TEST(BlockedProbes, OneThreadEqualsStepByStep) {
  for (ContactKind contact : {ContactKind::Smooth, ContactKind::Adhesive}) {
    SCOPED_TRACE(to_string(contact));
    expect_probes_equal(probe_scene(TypeParam::geometry, TypeParam::precision, contact, 1, 0.01), 7);
  }
}

// 401 x 251: the pass runs on two threads, probes sampled between barriers.
TYPED_TEST(BlockedProbes, TwoThreadsEqualsStepByStep) {
  Scene s = probe_scene(TypeParam::geometry, TypeParam::precision, ContactKind::Adhesive, 2, 0.005);
  s.scheme.active_region = false;
  expect_probes_equal(s, 5);
}

// The runner with receivers (a node, between nodes, on the surface, deep) and
// every receiver field: blocked (fields_every = 0) against step by step
// (fields_every = 1), every step's samples bit for bit; the runs block.
TYPED_TEST(BlockedProbes, RunnerReceivers) {
  Scene s = probe_scene(TypeParam::geometry, TypeParam::precision, ContactKind::Smooth, 1, 0.01);
  s.time.t_end = 200 * s.grid.courant * s.grid.dx;
  s.receivers = {{0.0, 0.0}, {0.3, 0.0}, {0.2, 0.4}, {0.105, 0.013}, {0.5, 1.0}};
  s.output.receiver_fields = {"speed", "div", "curl", "sigma_xx", "sigma_yy", "sigma_xy", "max_shear"};
  if (TypeParam::axisymmetric) s.output.receiver_fields.push_back("sigma_tt");
  ASSERT_GT(Simulation(s).time_block(), 1) << "the runner's path is blocked";
  std::vector<double> traces[2];
  for (int every : {0, 1}) {
    RunOptions o;
    o.fields_every = every;
    o.after_step = [&](const Simulation&, const RunRecorder& rec) {
      for (std::size_t f = 0; f < rec.receivers().fields().size(); ++f) {
        const auto last = rec.receivers().last(f);
        traces[every].insert(traces[every].end(), last.begin(), last.end());
      }
    };
    run_scene(s, o);
  }
  ASSERT_EQ(traces[0].size(), traces[1].size());
  EXPECT_EQ(traces[0].size(), 200u * 5 * (s.output.receiver_fields.size() + 2));
  int differ = 0;
  for (std::size_t k = 0; k < traces[0].size(); ++k)
    differ += std::memcmp(&traces[0][k], &traces[1][k], sizeof(double)) != 0;
  EXPECT_EQ(differ, 0);
  double largest = 0;
  for (double x : traces[1])
    largest = std::max(largest, std::abs(x));
  EXPECT_GT(largest, 0.0) << "the waves reached a receiver";
}

} // namespace
