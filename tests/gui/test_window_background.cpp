// The window's background threads at idle priority, as the kernel reports
// their policy (/proc, support/thread_policies.hpp): the recording's
// snapshot compressors of a window's run (RunController, the recorder's
// SnapshotCompression::ApartAtIdlePriority), so that the solver and the GUI
// thread come first (docs/engineering/output.md, "Who compresses").

#include <sched.h>

#include <gtest/gtest.h>

#include "gui_harness.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/scene.hpp"
#include "support/thread_policies.hpp"

namespace {

using namespace indentlab;

// fig2 with a snapshot every 0.5: the window's run, waiting for Run, has
// made its recorder and the recorder its compressors.
TEST(WindowBackground, TheRecordingsCompressorsRunAtIdlePriority) {
  Scene scene = scene_from_preset("fig2");
  scene.time.t_end = 1.0;
  scene.output.snapshot_interval = 0.5;
  validate(scene);
  ASSERT_NE(indentlab::testing::policy_of_this_thread(), SCHED_IDLE)
      << "the test itself runs at normal priority";
  auto w = indentlab::gui::testing::open_window(scene);
  ASSERT_NE(w->shownFrame(), nullptr) << "the run's first frame";
  const std::vector<int> policies = indentlab::testing::wait_for_threads_named("il-compress", SCHED_IDLE);
  ASSERT_FALSE(policies.empty()) << "no compressor thread while the window's run waits";
  for (int p : policies)
    EXPECT_EQ(p, SCHED_IDLE) << "a compressor thread's policy";
}

} // namespace
