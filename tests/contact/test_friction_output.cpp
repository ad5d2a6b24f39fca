/// @file test_friction_output.cpp
/// What a friction run writes (docs/friction.md, docs/reference/run_file.md):
/// the /friction group (the stick zone's edge, the surface shear and each
/// node's state at every stored step, equal to what the simulation showed),
/// only in friction runs; and the stick/slip events.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "indentlab/events.hpp"
#include "indentlab/output.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "support/scratch_dir.hpp"

using namespace indentlab;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  return indentlab::testing::scratch_dir_for_test("indentlab_friction");
}

// The Fig. 2 wedge at d/25 to t = 0.8 (X about 6 cells), friction mu = 0.3.
Scene small_friction_run() {
  Scene s;
  s.contact = ContactKind::Friction;
  s.friction.mu = 0.3;
  s.grid.dx = 0.04;
  s.grid.width = s.grid.depth = 1.2;
  s.boundary.layer_cells = 10;
  s.time.t_end = 0.8;
  return s;
}

} // namespace

// Every stored step: the file's stick edge, shear and state are the
// simulation's (state 1 where it stuck, 2 where it slipped in contact, 0
// where free); the same scene with smooth contact has no /friction group.
TEST(FrictionOutput, RunFileHoldsStickEdgeShearAndState) {
  const Scene s = small_friction_run();
  const fs::path file = temp_dir() / "friction.h5";
  RunOptions options;
  options.output = file.string();
  std::vector<double> edge, shear, state;
  options.after_step = [&](const Simulation& sim, const RunRecorder&) {
    edge.push_back(sim.stick_edge());
    const auto& surf = sim.surface();
    for (int i = 0; i < sim.nx(); ++i) {
      shear.push_back(surf.sigma_xy[i]);
      state.push_back(surf.sigma_yy[i] < 0 ? (surf.stick[i] ? 1.0 : 2.0) : 0.0);
    }
  };
  const RunSummary summary = run_scene(s, options);
  const RunFile f = read_run_file(file.string());
  ASSERT_EQ(f.t.size(), static_cast<size_t>(summary.steps)); // one row a step
  ASSERT_EQ(f.stick_edge.size(), f.t.size());
  ASSERT_EQ(f.sigma_xy.size(), f.t.size() * f.x.size());
  ASSERT_EQ(f.state.size(), f.sigma_xy.size());
  ASSERT_EQ(shear.size(), f.sigma_xy.size());
  const size_t nx = f.x.size();
  for (size_t k = 0; k < f.t.size(); ++k) {
    ASSERT_EQ(f.stick_edge[k], edge[k]) << "step " << k;
    for (size_t i = 0; i < nx; ++i) {
      ASSERT_EQ(f.sigma_xy[k * nx + i], shear[k * nx + i]) << "step " << k << " i " << i;
      ASSERT_EQ(f.state[k * nx + i], state[k * nx + i]) << "step " << k << " i " << i;
    }
  }
  double stuck = 0, slipped = 0;
  for (double v : f.state) {
    stuck += v == 1.0;
    slipped += v == 2.0;
  }
  EXPECT_GT(stuck, 10);
  EXPECT_GT(slipped, 10);
  EXPECT_GE(f.stick_edge.back(), 0.0);

  Scene smooth = s;
  smooth.contact = ContactKind::Smooth;
  const fs::path plain = temp_dir() / "smooth.h5";
  options.output = plain.string();
  options.after_step = {};
  run_scene(smooth, options);
  const RunFile g = read_run_file(plain.string());
  EXPECT_TRUE(g.stick_edge.empty());
  EXPECT_TRUE(g.sigma_xy.empty());
  EXPECT_TRUE(g.state.empty());
  fs::remove_all(file.parent_path());
}

// The events from stick-edge series made up for the purpose: the first stick,
// full slip (the centre slips while in contact), stick again; nothing without
// friction, and no full slip out of contact.
TEST(FrictionOutput, StickSlipEvents) {
  Scene s = small_friction_run();
  const std::vector<double> t = {0, 1, 2, 3, 4, 5, 6};
  const std::vector<double> X = {-1, 0, 0.1, 0.2, 0.2, -1, 0.1};
  const std::vector<double> C = {-1, -1, 0.0, 0.1, -1, -1, 0.0};
  const auto e = friction_events(s, t, X, C);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].kind, EventKind::StickZoneForms);
  EXPECT_EQ(e[0].t, 2);
  EXPECT_EQ(e[1].kind, EventKind::FullSlip);
  EXPECT_EQ(e[1].t, 4);
  EXPECT_EQ(e[2].kind, EventKind::StickAgain);
  EXPECT_EQ(e[2].t, 6);
  const std::vector<double> X_out = {-1, 0, 0.1, 0.2, -1, -1, -1};
  EXPECT_EQ(friction_events(s, t, X_out, C).size(), 1u); // the centre left the contact: no full slip
  s.contact = ContactKind::Adhesive;
  EXPECT_TRUE(friction_events(s, t, X, C).empty());

  // A run's summary carries the first stick.
  const RunSummary summary = run_scene(small_friction_run(), RunOptions{});
  bool formed = false;
  for (const Event& ev : summary.events)
    formed = formed || ev.kind == EventKind::StickZoneForms;
  EXPECT_TRUE(formed);
}
