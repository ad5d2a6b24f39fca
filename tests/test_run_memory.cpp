/// @file test_run_memory.cpp
/// A run kept in memory (RunOptions::results) against the run file the
/// same scene writes, read back by read_run_file: every member equal bit
/// for bit, the snapshots against RunFile::read_snapshot, for the plane
/// with receivers, the axisymmetric geometry, and friction with and without
/// a sliding punch.

#include "indentlab/run_reader.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/scratch_dir.hpp"
#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using namespace indentlab;

namespace {

Scene scene_with(const std::string& preset, const std::vector<std::string>& sets) {
  Scene s = scene_from_preset(preset);
  for (const std::string& set : sets)
    apply_set(s, set);
  return s;
}

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), sizeof(T) * a.size()) == 0);
}

/// The file's run (read back into `file`) and the memory's, compared member by member.
void expect_same_as_file(const Scene& scene, const std::string& name, RunFile& file) {
  const indentlab::testing::ScratchDir dir("indentlab_run_memory_" + name);
  const std::string path = (dir / (name + ".h5")).string();
  RunOptions to_file;
  to_file.output = path;
  to_file.fields_every = 0;
  const RunSummary file_summary = run_scene(scene, to_file);
  RunFile memory;
  RunOptions to_memory;
  to_memory.fields_every = 0;
  to_memory.results = &memory;
  const RunSummary memory_summary = run_scene(scene, to_memory);
  file = read_run_file(path);

  EXPECT_EQ(memory.scene_json, file.scene_json);
  EXPECT_TRUE(memory.complete && file.complete);
  EXPECT_EQ(memory.steps_done, file.steps_done);
  EXPECT_EQ(memory.nx, file.nx);
  EXPECT_EQ(memory_summary.output, "");
  // The summary the memory holds is the run's (the file's has its own timings).
  EXPECT_EQ(memory.summary_json, summary_to_json(memory_summary).dump());
  EXPECT_EQ(file_summary.steps, memory_summary.steps);
  const std::pair<const char*, std::vector<double> RunFile::*> doubles[] = {
      {"x", &RunFile::x},
      {"y", &RunFile::y},
      {"t", &RunFile::t},
      {"X", &RunFile::X},
      {"X_subgrid", &RunFile::X_subgrid},
      {"P", &RunFile::P},
      {"p", &RunFile::p},
      {"p_dot", &RunFile::p_dot},
      {"t_P", &RunFile::t_P},
      {"sigma_yy", &RunFile::sigma_yy},
      {"v", &RunFile::v},
      {"u", &RunFile::u},
      {"stick_edge", &RunFile::stick_edge},
      {"sigma_xy", &RunFile::sigma_xy},
      {"state", &RunFile::state},
      {"slide_x_p", &RunFile::slide_x_p},
      {"slide_left", &RunFile::slide_left},
      {"slide_right", &RunFile::slide_right},
      {"slide_stick_left", &RunFile::slide_stick_left},
      {"slide_stick_right", &RunFile::slide_stick_right},
      {"snapshot_t", &RunFile::snapshot_t},
      {"receiver_arrival_p", &RunFile::receiver_arrival_p},
      {"receiver_arrival_s", &RunFile::receiver_arrival_s},
      {"receiver_arrival_r", &RunFile::receiver_arrival_r},
      {"receiver_t", &RunFile::receiver_t},
  };
  for (const auto& [member, values] : doubles)
    EXPECT_TRUE(same_bits(memory.*values, file.*values))
        << name << ": " << member << " (" << (memory.*values).size() << " values in memory, "
        << (file.*values).size() << " in the file)";
  EXPECT_EQ(memory.receiver_positions, file.receiver_positions);
  ASSERT_EQ(memory.receiver_fields, file.receiver_fields);
  for (std::size_t f = 0; f < file.receiver_fields.size(); ++f)
    EXPECT_TRUE(same_bits(memory.receiver_values[f], file.receiver_values[f])) << file.receiver_fields[f];
  ASSERT_EQ(memory.snapshot_fields, file.snapshot_fields);
  ASSERT_EQ(memory.snapshot_values.size(), file.snapshot_fields.size());
  EXPECT_TRUE(file.snapshot_values.empty());
  const std::size_t frame = file.x.size() * file.y.size();
  for (std::size_t k = 0; k < file.snapshot_fields.size(); ++k) {
    const std::vector<float>& all = memory.snapshot_values[k];
    ASSERT_EQ(all.size(), file.snapshot_t.size() * frame) << file.snapshot_fields[k];
    for (std::size_t i = 0; i < file.snapshot_t.size(); ++i) {
      const std::vector<float> kept(all.begin() + static_cast<long>(i * frame),
                                    all.begin() + static_cast<long>((i + 1) * frame));
      EXPECT_TRUE(same_bits(kept, file.read_snapshot(path, file.snapshot_fields[k], static_cast<int>(i))))
          << file.snapshot_fields[k] << " snapshot " << i;
    }
  }
}

} // namespace

TEST(RunMemory, PlaneWithReceiversAndSnapshotsIsTheFile) {
  const Scene s =
      scene_with("fig2", {"grid.dx=0.04", "boundary.layer_cells=12", "receivers=[[0.3,0.2],[0.5,0]]",
                          R"(output.receiver_fields=["sigma_yy"])", "output.surface_every=3"});
  RunFile file;
  expect_same_as_file(s, "plane", file);
  EXPECT_GT(file.snapshot_t.size(), 2u);
  EXPECT_EQ(file.receiver_fields.size(), 3u);
  EXPECT_EQ(file.t.size(), (file.receiver_t.size() + 2) / 3); // every third step and the last
}

TEST(RunMemory, AxisymmetricIsTheFile) {
  RunFile file;
  expect_same_as_file(
      scene_with("indent_cone", {"grid.dx=0.1", "grid.width=3", "grid.depth=3", "time.t_end=2",
                                 "boundary.layer_cells=8", "output.snapshot_interval=0.4"}),
      "rz", file);
  EXPECT_GT(file.snapshot_t.size(), 2u);
}

TEST(RunMemory, FrictionIsTheFile) {
  RunFile file;
  expect_same_as_file(scene_with("fig2", {"grid.dx=0.04", "boundary.layer_cells=12", "contact=friction"}),
                      "friction", file);
  EXPECT_EQ(file.stick_edge.size(), file.t.size());
  EXPECT_EQ(file.state.size(), file.t.size() * file.x.size());
}

TEST(RunMemory, SlidingWithFrictionIsTheFile) {
  RunFile file;
  expect_same_as_file(scene_with("slide_subrayleigh", {"grid.dx=0.04", "boundary.layer_cells=12",
                                                       "contact=friction", "time.t_end=0.6"}),
                      "sliding", file);
  EXPECT_EQ(file.slide_x_p.size(), file.t.size());
  EXPECT_EQ(file.slide_stick_left.size(), file.t.size());
  EXPECT_EQ(file.stick_edge.size(), file.t.size());
}

// A smooth slider: the file has /sliding's x_p, X_left and X_right but no
// stick zone ends, and memory keeps none either (they belong to friction).
TEST(RunMemory, SmoothSlidingIsTheFile) {
  RunFile file;
  expect_same_as_file(
      scene_with("slide_subrayleigh", {"grid.dx=0.04", "boundary.layer_cells=12", "time.t_end=0.6"}),
      "smooth_sliding", file);
  EXPECT_EQ(file.slide_x_p.size(), file.t.size());
  EXPECT_TRUE(file.slide_stick_left.empty() && file.slide_stick_right.empty());
  EXPECT_TRUE(file.stick_edge.empty());
}
