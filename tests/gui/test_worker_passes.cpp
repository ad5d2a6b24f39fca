// The GUI's worker steps as indentlab-batch does: in passes of the engine's
// one choice of path (Simulation::time_block, indentlab/pass_choice.hpp),
// cut where a paced frame, a snapshot or the end of a step budget is due;
// and it fills a frame only when the GUI will take one. Counted, not timed:
// the controller's passes and frame counters. The frames shown are compared,
// bit for bit, with a Simulation of the same scene stepped here one step at
// a time (Simulation::step, never blocked): the blocked passes change
// neither the steps the frames are taken at (paced) nor their content.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QSlider>

#include "gui_harness.hpp"
#include "indentlab/frame.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

namespace {

using indentlab::gui::testing::open_window;
using namespace indentlab;
using gui::MainWindow;
using gui::RunState;

/// fig2 at its own grid (d/100: one solver thread, so that the path choice
/// blocks every pass alike), run to t_end; a snapshot every 0.5 (100 steps,
/// longer than any pass).
Scene blocked_scene(double t_end) {
  Scene s = scene_from_preset("fig2");
  s.time.t_end = t_end;
  s.output.snapshot_interval = 0.5;
  validate(s);
  return s;
}

/// Waits (a condition, up to 60 s) for the run to finish and its last frame to be shown.
void wait_for_the_end(MainWindow& w, int steps) {
  QElapsedTimer c;
  c.start();
  while (!(w.controller().state() == RunState::Finished && w.shownFrame() && w.shownFrame()->step == steps) &&
         c.elapsed() < 60000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  ASSERT_EQ(w.controller().state(), RunState::Finished);
  ASSERT_TRUE(w.shownFrame() && w.shownFrame()->step == steps) << "the final frame is shown";
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

/// Every frame of the window's history against a Simulation of `scene`
/// stepped one step at a time to the frame's step, filled with the frame's
/// field: the field and the surface arrays bit for bit, the scalars exactly.
/// Returns the steps of the frames.
std::vector<int> expect_history_is_step_by_step(MainWindow& w, const Scene& scene) {
  std::vector<int> steps;
  Simulation sim(scene);
  QSlider* slider = w.timeSlider();
  for (int k = 0; k <= slider->maximum(); ++k) {
    slider->setValue(k);
    const Frame* shown = w.shownFrame();
    EXPECT_NE(shown, nullptr);
    if (!shown) break;
    steps.push_back(shown->step);
    EXPECT_GE(shown->step, sim.step_index()) << "the history is in step order";
    while (sim.step_index() < shown->step)
      sim.step();
    Frame direct;
    fill_frame(sim, shown->field, direct);
    SCOPED_TRACE("frame " + std::to_string(k) + " at step " + std::to_string(shown->step));
    EXPECT_TRUE(same_bits(shown->values, direct.values)) << "the field";
    EXPECT_TRUE(same_bits(shown->sigma_yy, direct.sigma_yy)) << "the contact stress";
    EXPECT_TRUE(same_bits(shown->v, direct.v)) << "the surface v";
    EXPECT_TRUE(same_bits(shown->u, direct.u)) << "the surface u";
    EXPECT_EQ(shown->edge_subgrid, direct.edge_subgrid);
    EXPECT_EQ(shown->load, direct.load);
    EXPECT_EQ(shown->active_columns, direct.active_columns);
  }
  return steps;
}

TEST(WorkerPasses, UnpacedTheWorkerStepsThePathChoicesPassesAndFillsOnlyFramesTheGuiTakes) {
  const Scene scene = blocked_scene(1.5);
  const int T = Simulation(scene).time_block();
  if (T <= 1) GTEST_SKIP() << "the path choice steps this scene one step at a time on this machine";
  const int steps = scene.steps();
  auto w = open_window(scene);
  w->controller().setPaced(false);
  w->runOrPause();
  wait_for_the_end(*w, steps);
  const gui::RunController& c = w->controller();
  EXPECT_EQ(c.longestPass(), T) << "the worker's passes are the path choice's";
  // Each pass is T steps but where a snapshot (every 100 steps) cuts it.
  const long snapshot_cuts = steps / 100;
  EXPECT_GE(c.passes() * T, steps);
  EXPECT_LE(c.passes(), steps / T + snapshot_cuts + 1) << "passes of " << T << " steps, not one step each";
  // A frame is filled once the GUI has taken the last, or at the end (which
  // may overwrite one not taken): never more than one the GUI did not take.
  EXPECT_LE(c.framesPublished(), c.framesTaken() + 1);
  EXPECT_EQ(static_cast<long>(w->historySize()), c.framesTaken()) << "every frame taken is kept";
  const std::vector<int> shown = expect_history_is_step_by_step(*w, scene);
  ASSERT_GE(shown.size(), 2u);
  EXPECT_EQ(shown.front(), 0);
  EXPECT_EQ(shown.back(), steps);
}

TEST(WorkerPasses, PacedFramesComeAtTheirStepsWithThePassesCutThere) {
  const Scene scene = blocked_scene(1.0);
  const int T = Simulation(scene).time_block();
  if (T <= 1) GTEST_SKIP() << "the path choice steps this scene one step at a time on this machine";
  constexpr int every = 5;
  const int steps = scene.steps();
  ASSERT_EQ(steps % every, 0);
  auto w = open_window(scene);
  w->controller().setStepsPerFrame(every);
  w->runOrPause(); // paced: the GUI's default
  wait_for_the_end(*w, steps);
  const gui::RunController& c = w->controller();
  EXPECT_EQ(c.longestPass(), std::min(T, every)) << "passes end at the frames";
  EXPECT_EQ(c.framesPublished(), 1 + steps / every) << "one frame every 5 steps and the step-0 frame";
  // The window may coalesce frames (its redraw budget): those it kept are
  // at the steps they were due.
  const std::vector<int> shown = expect_history_is_step_by_step(*w, scene);
  ASSERT_GE(shown.size(), 2u);
  for (size_t k = 0; k < shown.size(); ++k)
    EXPECT_EQ(shown[k] % every, 0) << "frame " << k << " at step " << shown[k];
  EXPECT_EQ(shown.back(), steps);
}

TEST(WorkerPasses, AStepBudgetEndsAPassWhereItEnds) {
  const Scene scene = blocked_scene(1.0);
  const int T = Simulation(scene).time_block();
  if (T <= 1) GTEST_SKIP() << "the path choice steps this scene one step at a time on this machine";
  auto w = open_window(scene); // paused at step 0
  ASSERT_EQ(w->controller().state(), RunState::Paused);
  // Unpaced: the budget's steps in passes, its last frame at its end (paced,
  // a frame is due every step, which then ends each pass).
  w->controller().setPaced(false);
  constexpr int budget = 23;
  EXPECT_EQ(w->controller().step(budget), budget);
  QElapsedTimer c;
  c.start();
  while (!(w->shownFrame() && w->shownFrame()->step == budget) && c.elapsed() < 30000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  ASSERT_TRUE(w->shownFrame() && w->shownFrame()->step == budget) << "the frame of the budget's last step";
  EXPECT_EQ(w->controller().longestPass(), std::min(T, budget));
  EXPECT_EQ(w->controller().passes(), (budget + T - 1) / T);
  Simulation sim(scene);
  for (int k = 0; k < budget; ++k)
    sim.step();
  Frame direct;
  fill_frame(sim, w->shownFrame()->field, direct);
  EXPECT_TRUE(same_bits(w->shownFrame()->values, direct.values));
  EXPECT_TRUE(same_bits(w->shownFrame()->sigma_yy, direct.sigma_yy));
}

} // namespace

// A window starts its runs paused (until the user presses Run) and a run
// may be paused midway: the run's summary times the run without those
// waits, as indentlab-batch's summary times its steps, so that its rates
// (cell_updates_per_second, in the saved file too) are the run's. Before,
// its wall time ran from the worker's start, the waiting included.
TEST(WorkerPasses, TheRunsWallTimeLeavesOutTheTimePaused) {
  const Scene scene = blocked_scene(0.5);
  QElapsedTimer since_open;
  since_open.start();
  auto w = open_window(scene);
  constexpr qint64 kPauseMs = 800; // the window sits paused before Run
  while (since_open.elapsed() < kPauseMs)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  w->controller().setPaced(false);
  QElapsedTimer since_run;
  since_run.start();
  w->runOrPause();
  wait_for_the_end(*w, scene.steps());
  const double open_to_end = 1e-3 * static_cast<double>(since_open.elapsed());
  const double run_to_end = 1e-3 * static_cast<double>(since_run.elapsed());
  const gui::RunController::Results* results = w->controller().results();
  ASSERT_NE(results, nullptr);
  const double wall = results->summary.wall_seconds;
  EXPECT_GT(wall, 0.0);
  // The worker starts its clock after it is set up and shows step 0, both
  // within the pause: at most the time from Run to the end, the 0.8 s paused
  // left out (before: about open_to_end).
  EXPECT_LE(wall, run_to_end) << "opened to end " << open_to_end << " s";
}
