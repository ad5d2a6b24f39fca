/// @file test_snapshot_writer.cpp
/// RunRecorder with the snapshots compressed on their own threads (at
/// normal and at idle priority) against the snapshots compressed where they
/// are made, and both against the fields an independent Simulation of the
/// same scene holds in memory, and the chunks both store.

#include "indentlab/error.hpp"
#include "indentlab/output.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/snapshot_codec.hpp"
#include "support/snapshot_scene.hpp"
#include "support/stored_chunk.hpp"

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"
#include "support/thread_policies.hpp"
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <sched.h>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using namespace indentlab;

namespace {

fs::path fresh_dir(const std::string& name) {
  return indentlab::testing::fresh_scratch_dir_for_test("indentlab_snapwriter_" + name);
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), 4 * a.size()) == 0;
}

/// The scene recorded twice side by side, to `apart` with compressor threads
/// (at normal priority, or at idle priority as the window's runs) and to
/// `inline_` without, and stepped a third time alone (the reference):
/// `at_snapshot` sees the reference at each step the recorders take a
/// snapshot. Returns the steps between snapshots.
template <class AtSnapshot>
int record_side_by_side(const Scene& scene, const std::string& apart, const std::string& inline_,
                        AtSnapshot&& at_snapshot, SnapshotCompression threads = SnapshotCompression::Apart) {
  Simulation a(scene), b(scene), ref(scene);
  RunRecorder ra(a, apart, threads), rb(b, inline_, SnapshotCompression::InCaller);
  while (!ref.finished()) {
    a.step();
    ra.record(a);
    b.step();
    rb.record(b);
    ref.step();
    if (ref.step_index() % ra.snapshot_every() == 0) at_snapshot(ref);
  }
  ra.finish(ra.summary(a, 1.0));
  rb.finish(rb.summary(b, 1.0));
  return ra.snapshot_every();
}

} // namespace

TEST(SnapshotWriter, CompressedApartEqualsInlineAndTheSolversFields) {
  const fs::path dir = fresh_dir("equal");
  const Scene scene = indentlab::testing::snapshot_scene();
  const std::string apart = (dir / "apart.h5").string(), inline_ = (dir / "inline.h5").string();
  // The reference: the fields an independent Simulation holds at each snapshot step.
  std::map<int, std::map<std::string, std::vector<float>>> expected;
  std::vector<double> expected_t;
  const int every = record_side_by_side(scene, apart, inline_, [&](const Simulation& ref) {
    expected_t.push_back(ref.time());
    for (const char* f : {"u", "v", "sigma_yy", "div"})
      ref.compute_field(field_from_string(f), expected[ref.step_index()][f]);
  });
  ASSERT_EQ(every, 5);
  const RunFile fa = read_run_file(apart), fb = read_run_file(inline_);
  EXPECT_TRUE(fa.complete);
  EXPECT_EQ(fa.steps_done, fb.steps_done);
  EXPECT_EQ(fa.t, fb.t);
  EXPECT_EQ(fa.P, fb.P);
  EXPECT_EQ(fa.sigma_yy, fb.sigma_yy);
  ASSERT_EQ(fa.snapshot_t, expected_t);
  ASSERT_EQ(fb.snapshot_t, expected_t);
  ASSERT_EQ(fa.snapshot_fields, fb.snapshot_fields);
  ASSERT_EQ(fa.snapshot_fields.size(), 4u);
  int k = 0;
  for (const auto& [step, fields] : expected) {
    for (const auto& [name, values] : fields) {
      const auto va = fa.read_snapshot(apart, name, k), vb = fb.read_snapshot(inline_, name, k);
      EXPECT_TRUE(same_bits(va, values)) << name << " at step " << step << " (compressed apart)";
      EXPECT_TRUE(same_bits(vb, values)) << name << " at step " << step << " (inline)";
    }
    ++k;
  }
}

namespace {

// The chunks of both files of record_side_by_side (compressor threads of
// the given priority against inline), and one FieldCompressor's of the
// independent Simulation's field. At idle priority the threads are also
// seen at it, as the kernel reports them, while the run goes.
void expect_inline_chunks_are_the_threads(SnapshotCompression threads) {
  const bool idle = threads == SnapshotCompression::ApartAtIdlePriority;
  SCOPED_TRACE(idle ? "threads at idle priority" : "threads at normal priority");
  const int expected_policy = idle ? SCHED_IDLE : indentlab::testing::policy_of_this_thread();
  const fs::path dir = fresh_dir(idle ? "chunks_idle" : "chunks");
  const Scene scene = indentlab::testing::snapshot_scene();
  const std::string apart = (dir / "apart.h5").string(), inline_ = (dir / "inline.h5").string();
  const std::vector<std::string> names = {"u", "v", "sigma_yy", "div"};
  std::vector<std::vector<std::vector<unsigned char>>> expected; // [snapshot][field]
  std::vector<int> policies;
  record_side_by_side(
      scene, apart, inline_,
      [&](const Simulation& ref) {
        if (expected.empty())
          policies = indentlab::testing::wait_for_threads_named("il-compress", expected_policy);
        expected.emplace_back();
        for (const std::string& name : names) {
          std::vector<float> values;
          ref.compute_field(field_from_string(name), values);
          FieldCompressor alone;
          expected.back().push_back(alone.compress(values));
        }
      },
      threads);
  EXPECT_FALSE(policies.empty()) << "no compressor thread seen";
  for (int p : policies)
    EXPECT_EQ(p, expected_policy) << "a compressor thread's policy";
  ASSERT_EQ(read_run_file(inline_).snapshot_t.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k)
    for (std::size_t f = 0; f < names.size(); ++f) {
      std::uint32_t mask_apart = 99, mask_inline = 99;
      const auto from_threads =
          indentlab::testing::stored_chunk(apart, names[f], static_cast<int>(k), mask_apart);
      const auto from_inline =
          indentlab::testing::stored_chunk(inline_, names[f], static_cast<int>(k), mask_inline);
      EXPECT_EQ(mask_apart, 0u);
      EXPECT_EQ(mask_inline, 0u) << "both filters applied";
      EXPECT_FALSE(from_inline.empty()) << names[f] << " of snapshot " << k;
      EXPECT_TRUE(from_inline == from_threads)
          << names[f] << " of snapshot " << k << ": " << from_inline.size() << " bytes inline, "
          << from_threads.size() << " from the threads";
      EXPECT_TRUE(from_inline == expected[k][f]) << names[f] << " of snapshot " << k;
    }
}

} // namespace

// Without compressor threads the recorder compresses the snapshots itself
// into the chunks the threads make (compress_snapshot), not through HDF5's
// own pipeline on the solver's thread: every stored chunk of the inline
// file is the apart file's, both filters applied, and the bytes one
// FieldCompressor makes of the field an independent Simulation computes.
TEST(SnapshotWriter, InlineStoresTheChunksTheCompressorThreadsStore) {
  for (const SnapshotCompression threads :
       {SnapshotCompression::Apart, SnapshotCompression::ApartAtIdlePriority})
    expect_inline_chunks_are_the_threads(threads);
}

// A recorder given up without finish() (an error on the way out) right
// after a snapshot: that snapshot, handed to the compressor and written
// only at the next one, is in the partial file (written by the recorder's
// destructor), which reads back with complete = 0.
TEST(SnapshotWriter, AbandonedRightAfterASnapshotKeepsIt) {
  const fs::path dir = fresh_dir("abandoned");
  const Scene scene = indentlab::testing::snapshot_scene();
  const std::string path = (dir / "run.h5").string();
  std::vector<float> last;
  double last_t = 0;
  {
    Simulation sim(scene);
    RunRecorder rec(sim, path, indentlab::SnapshotCompression::Apart);
    while (sim.step_index() < 10) {
      sim.step();
      rec.record(sim);
    }
    last_t = sim.time();
    sim.compute_field(FieldKind::SigmaYY, last);
  }
  ASSERT_FALSE(fs::exists(path));
  const RunFile f = read_run_file(path + ".partial");
  EXPECT_FALSE(f.complete);
  EXPECT_EQ(f.t.size(), 10u);
  ASSERT_EQ(f.snapshot_t.size(), 2u); // steps 5 and 10
  EXPECT_EQ(f.snapshot_t.back(), last_t);
  EXPECT_TRUE(same_bits(f.read_snapshot(path + ".partial", "sigma_yy", 1), last));
}
