/// @file test_replay.cpp
/// replay.hpp: the frames made from a run file against the frames
/// fill_frame makes from an independent Simulation of the same scene.

#include "indentlab/frame.hpp"
#include "indentlab/output.hpp"
#include "indentlab/replay.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "support/snapshot_scene.hpp"

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"
#include <filesystem>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using namespace indentlab;

namespace {

/// The run file of indentlab::testing::snapshot_scene(), and fill_frame's frame (sigma_yy) after every step.
struct Recorded {
  std::string path;
  RunFile file;
  std::map<int, Frame> live;
};

const Recorded& recorded() {
  static const Recorded r = [] {
    Recorded out;
    // Read by every test after the first: removed when the program ends.
    static const indentlab::testing::ScratchDir dir("indentlab_replay");
    out.path = (dir / "run.h5").string();
    const Scene scene = indentlab::testing::snapshot_scene();
    RunOptions options;
    options.output = out.path;
    run_scene(scene, options);
    Simulation sim(scene);
    while (!sim.finished()) {
      sim.step();
      fill_frame(sim, FieldKind::SigmaYY, out.live[sim.step_index()]);
    }
    out.file = read_run_file(out.path);
    return out;
  }();
  return r;
}

} // namespace

TEST(Replay, RowsAreEvenlySpacedFromFirstToLast) {
  EXPECT_EQ(replay_rows(10, 4), (std::vector<std::size_t>{0, 3, 6, 9}));
  EXPECT_EQ(replay_rows(5, 10), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(replay_rows(7, 1), (std::vector<std::size_t>{6}));
  EXPECT_EQ(replay_rows(11, 3), (std::vector<std::size_t>{0, 5, 10}));
  EXPECT_TRUE(replay_rows(0, 5).empty());
  EXPECT_TRUE(replay_rows(5, 0).empty());
}

TEST(Replay, FieldIsTheWantedOneIfStoredElseTheFirstStored) {
  const RunFile& file = recorded().file;
  ASSERT_EQ(file.snapshot_fields, (std::vector<std::string>{"u", "v", "sigma_yy", "div"}));
  EXPECT_EQ(replay_field(file, FieldKind::SigmaYY), FieldKind::SigmaYY);
  EXPECT_EQ(replay_field(file, FieldKind::SigmaXY), FieldKind::U);
  RunFile none = file;
  none.snapshot_fields.clear();
  EXPECT_EQ(replay_field(none, FieldKind::SigmaXY), FieldKind::SigmaXY);
}

TEST(Replay, FramesEqualTheLiveRunsFrames) {
  const Recorded& r = recorded();
  const Scene scene = scene_from_json_text(r.file.scene_json, r.path);
  ASSERT_EQ(r.file.t.size(), r.live.size());
  for (std::size_t row = 0; row < r.file.t.size(); ++row) {
    const Frame f = replay_frame(r.file, scene, row, FieldKind::SigmaYY);
    const Frame& live = r.live.at(static_cast<int>(row) + 1);
    EXPECT_EQ(f.step, live.step);
    EXPECT_EQ(f.t, live.t);
    EXPECT_EQ(f.nx, live.nx);
    EXPECT_EQ(f.ny, live.ny);
    EXPECT_DOUBLE_EQ(f.h, live.h);
    EXPECT_EQ(f.kappa, live.kappa);
    EXPECT_EQ(f.geometry, live.geometry);
    EXPECT_EQ(f.field, FieldKind::SigmaYY);
    EXPECT_TRUE(f.values.empty());
    EXPECT_EQ(f.sigma_yy, live.sigma_yy);
    EXPECT_EQ(f.v, live.v);
    EXPECT_EQ(f.u, live.u);
    EXPECT_EQ(f.face, live.face);
    EXPECT_EQ(f.edge, live.edge);
    EXPECT_EQ(f.edge_subgrid, live.edge_subgrid);
    EXPECT_EQ(f.load, live.load);
    EXPECT_EQ(f.penetration, live.penetration);
  }
}

// An impact's penetration is the solver's own (the punch's equation of
// motion), not a prescribed p(t): the replayed punch face must come from the
// stored p, as the live frame's face comes from the engine's p.
TEST(Replay, ImpactFacesFollowTheStoredPenetration) {
  Scene scene = scene_from_preset("impact_cylinder");
  for (const char* set : {"grid.dx=0.05", "time.t_end=0.5", "scheme.threads=1"})
    apply_set(scene, set);
  const indentlab::testing::ScratchDir dir("indentlab_replay_impact");
  RunOptions options;
  options.output = (dir / "run.h5").string();
  run_scene(scene, options);
  const RunFile file = read_run_file(options.output);
  Simulation sim(scene);
  std::size_t compared = 0, with_contact = 0;
  for (std::size_t row = 0; row < file.t.size() && !sim.finished(); ++row) {
    sim.step();
    Frame live;
    fill_frame(sim, FieldKind::SigmaYY, live);
    const Frame replayed = replay_frame(file, scene, row, FieldKind::SigmaYY);
    ASSERT_EQ(replayed.t, live.t);
    EXPECT_EQ(replayed.penetration, live.penetration);
    EXPECT_EQ(replayed.face, live.face) << "row " << row;
    ++compared;
    if (live.penetration > 0) ++with_contact;
  }
  EXPECT_EQ(compared, file.t.size());
  EXPECT_GT(with_contact, compared / 2) << "the punch must be in contact for most of the run";
}

TEST(Replay, FieldComesFromTheLastSnapshotAtOrBeforeTheStep) {
  const Recorded& r = recorded();
  const Scene scene = scene_from_json_text(r.file.scene_json, r.path);
  const std::vector<float> zeros(r.live.at(1).values.size(), 0.0f);
  for (const int step : {3, 5, 7, 10, 29, 30}) {
    Frame f = replay_frame(r.file, scene, static_cast<std::size_t>(step - 1), FieldKind::U);
    replay_fill_field(r.file, r.path, static_cast<std::size_t>(step - 1), FieldKind::SigmaYY, f);
    EXPECT_EQ(f.field, FieldKind::SigmaYY);
    const int snapshot_step = step / 5 * 5;
    if (snapshot_step == 0)
      EXPECT_EQ(f.values, zeros) << "step " << step;
    else
      EXPECT_EQ(f.values, r.live.at(snapshot_step).values) << "step " << step;
  }
  // A field the file does not store: zeros.
  Frame f = replay_frame(r.file, scene, 29, FieldKind::SigmaXY);
  replay_fill_field(r.file, r.path, 29, FieldKind::SigmaXY, f);
  EXPECT_EQ(f.values, zeros);
}
