// GUI tests of the teaching tools, under Xvfb:
//  - a receiver's trace in the window equals the field of an independent
//    run sampled at that point (bilinear, written here) to 1e-12, with the
//    predicted arrivals marked; a click on the field places a receiver;
//  - the lesson panel shows the preset's text and the events at the times
//    the solver library reports for the same run; pausing at events;
//  - the lesson follows the scene: its claims decided as a headless run
//    decides them, and after a parameter change no preset text, the change
//    named and which claims still hold;
//  - physical units: the SI readout is the round trip of the frame's values;
//  - presenter mode hides the panels and enlarges the fonts, and comes back;
//  - the paper-grid toggle switches between d/50 and the preset's grid.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFontMetricsF>
#include <QLabel>
#include <QListWidget>
#include <QMouseEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QToolBar>

#include "indentlab/analytic.hpp"
#include "indentlab/events.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/lesson_panel.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/plots.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "indentlab/gui/speed_gauge.hpp"
#include "indentlab/gui/teach_tools.hpp"
#include "indentlab/gui/trace_plot.hpp"
#include "indentlab/lesson.hpp"
#include "indentlab/receivers.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"

#include "gui_harness.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/units.hpp"
#include "support/scratch_dir.hpp"

namespace {

using indentlab::gui::testing::open_window;
using indentlab::gui::testing::pump;

using namespace indentlab;
using gui::MainWindow;
using gui::RunState;

Scene small_fig2() {
  Scene s = scene_from_preset("fig2");
  s.grid.dx = 0.02; // the test depends on nothing finer
  s.time.t_end = 0.4;
  s.scheme.threads = 1;
  s.output.snapshot_interval = 0;
  return s;
}

/// Bilinear interpolation of a whole field (double, ny*nx, x fastest).
double interpolate(const std::vector<double>& f, int nx, int ny, double h, double x, double y) {
  const double qx = x / h, qy = y / h;
  const int i = std::min(static_cast<int>(std::floor(qx)), nx - 2);
  const int j = std::min(static_cast<int>(std::floor(qy)), ny - 2);
  const double a = qx - i, b = qy - j;
  auto at = [&](int ii, int jj) { return f[static_cast<size_t>(jj) * nx + ii]; };
  return (1 - a) * (1 - b) * at(i, j) + a * (1 - b) * at(i + 1, j) + (1 - a) * b * at(i, j + 1) +
         a * b * at(i + 1, j + 1);
}

} // namespace

TEST(Teach, ReceiverTraceEqualsTheFieldSampledThere) {
  Scene scene = small_fig2();
  scene.receivers = {{0.3, 0.1}, {0.47, 0.0}};
  auto w = open_window(scene, 1400, 900);
  ASSERT_TRUE(w->runSteps(scene.steps()));
  pump(100);
  gui::TracePlot* tp = w->teachTools()->tracePlot();
  ASSERT_EQ(tp->count(), 2u);
  ASSERT_EQ(tp->t().size(), static_cast<size_t>(scene.steps()));

  Simulation sim(scene);
  std::vector<double> u, v;
  double largest = 0;
  for (int k = 0; k < scene.steps(); ++k) {
    sim.step();
    ASSERT_NEAR(tp->t()[k], sim.time(), 1e-12);
    sim.compute_field(FieldKind::U, u);
    sim.compute_field(FieldKind::V, v);
    for (size_t r = 0; r < 2; ++r) {
      const auto [x, y] = scene.receivers[r];
      const double ue = interpolate(u, sim.nx(), sim.ny(), sim.h(), x, y);
      const double ve = interpolate(v, sim.nx(), sim.ny(), sim.h(), x, y);
      largest = std::max(largest, std::abs(ve));
      ASSERT_NEAR(tp->trace(r, 0)[k], ue, 1e-12) << "u, receiver " << r << " step " << k;
      ASSERT_NEAR(tp->trace(r, 1)[k], ve, 1e-12) << "v, receiver " << r << " step " << k;
    }
  }
  EXPECT_GT(largest, 1e-6); // not trivially zero (measured 1.3e-5)
  // The plotted series is the trace shown (v by default).
  ASSERT_EQ(tp->plot()->series().size(), 2u);
  EXPECT_EQ(tp->plot()->series()[1]->count(), scene.steps());
  EXPECT_EQ(tp->plot()->series()[1]->at(scene.steps() - 1).y(), tp->trace(1, 1).back());
  // Predicted arrivals as markers: P from the axis at distance / c1 (subsonic edge).
  bool p_marked = false;
  for (const auto& m : tp->plot()->markers())
    if (m.label == "P1") p_marked = std::abs(m.x - std::hypot(0.3, 0.1)) < 1e-12;
  EXPECT_TRUE(p_marked);
}

TEST(Teach, ClickOnTheFieldPlacesAReceiver) {
  Scene scene = small_fig2();
  auto w = open_window(scene, 1400, 900);
  ASSERT_TRUE(w->runSteps(5));
  EXPECT_EQ(w->teachTools()->tracePlot()->count(), 0u);
  gui::FieldView* view = w->fieldView();
  const QPointF at(view->width() * 0.55, view->height() * 0.6);
  QMouseEvent press(QEvent::MouseButtonPress, at, view->mapToGlobal(at), Qt::LeftButton, Qt::LeftButton,
                    Qt::NoModifier);
  QApplication::sendEvent(view, &press);
  QMouseEvent release(QEvent::MouseButtonRelease, at, view->mapToGlobal(at), Qt::LeftButton, Qt::NoButton,
                      Qt::NoModifier);
  QApplication::sendEvent(view, &release);
  pump(300);
  const Scene& now = w->controller().scene();
  ASSERT_EQ(now.receivers.size(), 1u) << w->statusBar()->currentMessage().toStdString();
  EXPECT_GE(now.receivers[0].first, 0.0);
  EXPECT_LE(now.receivers[0].first, now.grid.width);
  EXPECT_GT(now.receivers[0].second, 0.0) << "below the surface, where the click was";
  EXPECT_LE(now.receivers[0].second, now.grid.depth);
  EXPECT_EQ(w->teachTools()->tracePlot()->count(), 1u);
}

TEST(Teach, LessonAndEventsAtTheTimesTheSolverReports) {
  Scene scene = scene_from_preset("fig6");
  scene.grid.dx = 0.02; // cheap; the events are compared at the same grid
  scene.scheme.threads = 1;
  scene.output.snapshot_interval = 0;
  auto w = open_window(scene, 1400, 900);
  // The grid is not the preset's (d/100): the panel names the change instead
  // of stating the preset's lesson (TheLessonFollowsTheScene).
  const QString text = w->teachTools()->lessonPanel()->lessonLabel()->text();
  EXPECT_NE(text.indexOf("grid.dx"), -1) << text.toStdString();
  EXPECT_EQ(text.indexOf(QString::fromStdString(scene.lesson)), -1) << "the preset's text as if it applied";
  ASSERT_TRUE(w->runSteps(scene.steps(), 60000));
  pump(100);

  Simulation sim(scene);
  std::vector<double> t, X;
  while (!sim.finished()) {
    sim.step();
    t.push_back(sim.time());
    X.push_back(sim.edge_subgrid());
  }
  const auto want = run_events(scene, t, X);
  const auto& got = w->teachTools()->lessonPanel()->events();
  ASSERT_GE(want.size(), 2u) << "fig6 crosses cR and c2";
  ASSERT_EQ(got.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(got[k].kind, want[k].kind);
    EXPECT_NEAR(got[k].t, want[k].t, 1e-12);
  }
  EXPECT_EQ(w->teachTools()->lessonPanel()->eventList()->count(), static_cast<int>(want.size()));
  // Marked on the time axis of the trace plot.
  int marked = 0;
  for (const auto& m : w->teachTools()->tracePlot()->plot()->markers())
    for (const auto& e : want)
      if (m.label.toStdString() == e.label && std::abs(m.x - e.t) < 1e-12) ++marked;
  EXPECT_EQ(marked, static_cast<int>(want.size()));

  // Pausing at events: a new run (paced, as by default) stops on its own
  // after the first event.
  w->teachTools()->lessonPanel()->setPauseAtEvents(true);
  w->reset();
  w->controller().setPaced(true);
  w->runOrPause();
  QElapsedTimer c;
  c.start();
  while (w->controller().state() == RunState::Running && c.elapsed() < 60000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  EXPECT_EQ(w->controller().state(), RunState::Paused);
  ASSERT_FALSE(w->teachTools()->lessonPanel()->events().empty());
  // The paused frame is shown at the next redraw: waited for (up to 30 s,
  // which only ends a hang), not a 200 ms pump that a machine three times
  // slower under ASan at load 10 may not fit a redraw into.
  c.restart();
  while ((!w->shownFrame() || w->shownFrame()->t < want[0].t) && c.elapsed() < 30000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  ASSERT_NE(w->shownFrame(), nullptr);
  EXPECT_GE(w->shownFrame()->t, want[0].t);
  EXPECT_LT(w->shownFrame()->t, scene.time.t_end);
}

namespace {

/// Waits (up to 60 s, which only ends a hang) until no claim is left open.
bool wait_for_verdicts(const gui::LessonPanel* lesson) {
  QElapsedTimer c;
  c.start();
  const auto decided = [&] {
    const auto& v = lesson->verdicts();
    return !v.empty() && std::none_of(v.begin(), v.end(),
                                      [](const ClaimVerdict& x) { return x.state == ClaimState::Undecided; });
  };
  while (!decided() && c.elapsed() < 60000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  return decided();
}

int count_of(const QString& text, const QString& word) {
  return static_cast<int>(text.count(word));
}

} // namespace

TEST(Teach, TheLessonFollowsTheScene) {
  // Fig. 3 at its own grid (threads and snapshots do not change a run): the
  // preset's lesson, its claims open until the run ends (the scene says
  // transonic, not which half), then every one decided as a headless run of
  // the same scene decides it (lesson.hpp).
  Scene scene = scene_from_preset("fig3");
  scene.scheme.threads = 1;
  scene.output.snapshot_interval = 0;
  auto w = open_window(scene, 1400, 900);
  const gui::LessonPanel* lesson = w->teachTools()->lessonPanel();
  EXPECT_EQ(lesson->lessonLabel()->text().toStdString(), scene.lesson);
  EXPECT_TRUE(lesson->changedKeys().empty());
  ASSERT_EQ(lesson->verdicts().size(), scene.claims.size());
  for (const ClaimVerdict& v : lesson->verdicts())
    EXPECT_EQ(v.state, ClaimState::Undecided) << v.claim;
  w->runOrPause();
  ASSERT_TRUE(wait_for_verdicts(lesson));
  RunSummary summary;
  std::vector<double> t, X;
  RunOptions opt;
  opt.after_step = [&](const Simulation& sim, const RunRecorder& rec) {
    if (sim.finished()) t = rec.t(), X = rec.edge();
  };
  summary = run_scene(scene, opt);
  const LessonRun run{summary, t, X};
  const auto want = check_claims(scene, &run);
  ASSERT_EQ(lesson->verdicts().size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(lesson->verdicts()[k].state, ClaimState::Holds) << want[k].claim;
    EXPECT_EQ(lesson->verdicts()[k].found, want[k].found);
  }
  EXPECT_EQ(count_of(lesson->claimsLabel()->text(), "✓ holds"), static_cast<int>(want.size()));

  // V made 0.02 c1 (below V_R = 0.0467): a custom scene. The preset's text is
  // gone, the change named; relation (19) refutes the regime at once, the
  // quoted speed waits for the run and then fails too.
  ASSERT_TRUE(w->scenePanel()->enter("motion.V", "0.02")) << w->scenePanel()->lastError().toStdString();
  const QString custom = lesson->lessonLabel()->text();
  EXPECT_EQ(custom.indexOf(QString::fromStdString(scene.lesson)), -1);
  EXPECT_EQ(custom.indexOf("between c2 and c1"), -1);
  EXPECT_NE(custom.indexOf("motion.V"), -1) << custom.toStdString();
  EXPECT_NE(custom.indexOf("fig3"), -1) << custom.toStdString();
  ASSERT_EQ(lesson->changedKeys(), std::vector<std::string>{"motion.V"});
  ASSERT_EQ(lesson->verdicts().size(), 2u);
  EXPECT_EQ(lesson->verdicts()[0].state, ClaimState::Fails) << lesson->verdicts()[0].found; // the regime
  EXPECT_EQ(lesson->verdicts()[1].state, ClaimState::Undecided);                            // the number
  if (w->controller().state() != RunState::Running) w->runOrPause();
  ASSERT_TRUE(wait_for_verdicts(lesson));
  EXPECT_EQ(lesson->verdicts()[0].state, ClaimState::Fails);
  EXPECT_EQ(lesson->verdicts()[1].state, ClaimState::Fails);
  EXPECT_EQ(count_of(lesson->claimsLabel()->text(), "✗ does not hold"), 2);

  // V = 0.08 c1: still transonic; the run decides that the edge is between
  // c2 and c1 as the preset's was (the claim still holds), its speed not.
  ASSERT_TRUE(w->scenePanel()->enter("motion.V", "0.08"));
  EXPECT_EQ(lesson->verdicts()[0].state, ClaimState::Undecided);
  if (w->controller().state() != RunState::Running) w->runOrPause();
  ASSERT_TRUE(wait_for_verdicts(lesson));
  EXPECT_EQ(lesson->verdicts()[0].state, ClaimState::Holds) << lesson->verdicts()[0].found;
  EXPECT_EQ(lesson->verdicts()[1].state, ClaimState::Fails);
  EXPECT_EQ(lesson->lessonLabel()->text().indexOf(QString::fromStdString(scene.lesson)), -1);
}

TEST(Teach, ARefusedValueSaysWhyUnderItsFieldInItsUnits) {
  // θ is typed in degrees, the scene keeps tan θ in (0, 10]: the reason under
  // the field gives θ's own range, (0°, atan 10 = 84.2894°], and keeps "90".
  auto w = open_window(small_fig2(), 1400, 900);
  gui::ScenePanel* panel = w->scenePanel();
  gui::NumberField* theta = panel->field("punch.theta_deg");
  ASSERT_NE(theta, nullptr);
  QLabel* why = theta->reasonLabel();
  ASSERT_NE(why, nullptr);
  EXPECT_TRUE(why->isHidden());
  EXPECT_FALSE(panel->enter("punch.theta_deg", "90"));
  EXPECT_EQ(theta->text().toStdString(), "90");
  EXPECT_FALSE(why->isHidden());
  const QString want = QStringLiteral("θ = 90°: allowed range (0°, %1°]")
                           .arg(QString::number(std::atan(10.0) * 180 / 3.14159265358979323846, 'g', 6));
  EXPECT_TRUE(why->text().startsWith(want)) << why->text().toStdString() << "\nwant " << want.toStdString();
  EXPECT_NE(why->text().indexOf("punch.tan_theta"), -1) << "and the scene's own reason";
  EXPECT_EQ(theta->toolTip(), why->text());
  EXPECT_EQ(panel->scene().punch.tan_theta, 0.1) << "the scene unchanged";
  EXPECT_TRUE(panel->enter("punch.theta_deg", "10"));
  EXPECT_TRUE(why->isHidden());
  // c2/c1 in its own terms: kappa = (c2/c1)^2 <= 1/2 is c2/c1 <= 0.707107.
  gui::NumberField* ratio = panel->field("material.c2_over_c1");
  EXPECT_FALSE(panel->enter("material.c2_over_c1", "0.9"));
  EXPECT_EQ(ratio->text().toStdString(), "0.9");
  EXPECT_TRUE(ratio->reasonLabel()->text().startsWith("c2/c1 = 0.9: allowed range (0, 0.707107]"))
      << ratio->reasonLabel()->text().toStdString();
  // A field in the scene's own units keeps the scene's message.
  EXPECT_FALSE(panel->enter("grid.dx", "-1"));
  EXPECT_TRUE(panel->field("grid.dx")->reasonLabel()->text().startsWith("grid.dx = -1"))
      << panel->field("grid.dx")->reasonLabel()->text().toStdString();
  EXPECT_FALSE(panel->field("grid.dx")->reasonLabel()->isHidden());
}

TEST(Teach, ImpactEventsAtTheTimesTheSolverReports) {
  // The cylinder impact: contact, the edge slowing through c1, c2 and cR,
  // maximum force and approach, separation; as run_events reports them from
  // an independent run's edge and punch history, marked on the X(t), p(t)
  // and P(t) axes; separation at the runner's contact_time (the first zero
  // load after contact).
  Scene scene = scene_from_preset("impact_cylinder");
  scene.grid.dx = 0.02;
  scene.scheme.threads = 1;
  scene.output.snapshot_interval = 0;
  auto w = open_window(scene, 1400, 900);
  ASSERT_TRUE(w->runSteps(scene.steps(), 60000));
  pump(100);

  Simulation sim(scene);
  std::vector<double> t, X;
  ContactHistory punch;
  while (!sim.finished()) {
    sim.step();
    t.push_back(sim.time());
    X.push_back(sim.edge_subgrid());
    punch.t.push_back(sim.time());
    punch.p.push_back(sim.penetration());
    punch.t_P.push_back(sim.stress_time());
    punch.P.push_back(sim.load());
  }
  const auto want = run_events(scene, t, X, &punch);
  const auto& got = w->teachTools()->lessonPanel()->events();
  ASSERT_GE(want.size(), 7u);
  ASSERT_EQ(got.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(got[k].kind, want[k].kind) << k;
    EXPECT_NEAR(got[k].t, want[k].t, 1e-12) << k;
  }
  const RunSummary sum = run_scene(scene, {});
  ASSERT_TRUE(sum.contact_time.has_value());
  bool separation = false;
  for (const Event& e : got)
    if (e.kind == EventKind::Separation) {
      separation = true;
      EXPECT_NEAR(e.t, *sum.contact_time, 1e-12);
    }
  EXPECT_TRUE(separation);
  const auto plots = w->plots()->plots(); // stress, v, X(t), p(t), P(t)
  for (size_t k : {size_t{2}, size_t{3}, size_t{4}}) {
    int marked = 0;
    for (const auto& m : plots[k]->markers())
      for (const auto& e : want)
        if (m.label.toStdString() == e.label && std::abs(m.x - e.t) < 1e-12) ++marked;
    EXPECT_EQ(marked, static_cast<int>(want.size())) << "plot " << k;
  }

  // Pausing at events (paced, as by default: unpaced, the run may end
  // before the window has taken the frames that report them): the run stops
  // at the events (some in the same frame: contact edge below c2 and cR one
  // step apart, maximum force and separation reported together), the last
  // time after separation.
  w->teachTools()->lessonPanel()->setPauseAtEvents(true);
  w->reset();
  w->controller().setPaced(true);
  w->runOrPause();
  QElapsedTimer c;
  c.start();
  bool paused_after_separation = false;
  int pauses = 0;
  while (c.elapsed() < 90000 && w->controller().state() != RunState::Finished) {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
    if (w->controller().state() != RunState::Paused) continue;
    ++pauses;
    pump(50);
    for (const Event& e : w->teachTools()->lessonPanel()->events())
      if (e.kind == EventKind::Separation && w->shownFrame() && w->shownFrame()->t >= e.t)
        paused_after_separation = true;
    w->runOrPause(); // resume
  }
  EXPECT_GE(pauses, 3);
  EXPECT_TRUE(paused_after_separation);
}

TEST(Teach, SiReadoutIsTheRoundTripOfTheFrame) {
  Scene scene = small_fig2();
  scene.units.material = "steel";
  scene.units.d = 0.01;
  auto w = open_window(scene, 1400, 900);
  ASSERT_TRUE(w->runSteps(40));
  pump(100);
  const auto units = w->teachTools()->lessonPanel()->units();
  ASSERT_TRUE(units.has_value());
  EXPECT_DOUBLE_EQ(units->c1, material("steel").c1);
  EXPECT_DOUBLE_EQ(units->d, 0.01);
  const Frame* f = w->shownFrame();
  ASSERT_NE(f, nullptr);
  const double t_si = units->to_si(Quantity::Time, f->t);
  EXPECT_NEAR(units->from_si(Quantity::Time, t_si), f->t, 1e-15);
  EXPECT_NEAR(t_si, f->t * 0.01 / 5900.0, 1e-20);
  const QString label = w->teachTools()->siLabel()->text();
  EXPECT_NE(label.indexOf(QString::fromStdString(format_si(t_si, Quantity::Time))), -1)
      << label.toStdString();
  EXPECT_NE(label.indexOf(QString::fromStdString(
                format_si(units->to_si(Quantity::Velocity, scene.motion.V), Quantity::Velocity))),
            -1)
      << label.toStdString();
  EXPECT_NE(w->teachTools()->tracePlot()->plot()->xRange()[1], 0.0);
}

TEST(Teach, PresenterModeHidesThePanelsAndComesBack) {
  auto w = open_window(small_fig2(), 1400, 900);
  auto* dock = w->findChild<QDockWidget*>("parameters");
  ASSERT_NE(dock, nullptr);
  ASSERT_TRUE(dock->isVisible());
  const qreal size0 = w->font().pointSizeF();
  w->teachTools()->presenterAction()->trigger();
  pump(300);
  EXPECT_TRUE(w->teachTools()->presenterMode());
  EXPECT_FALSE(dock->isVisible());
  EXPECT_FALSE(w->findChild<QDockWidget*>("lesson")->isVisible());
  for (auto* tb : w->findChildren<QToolBar*>())
    EXPECT_FALSE(tb->isVisible());
  EXPECT_FALSE(w->statusBar()->isVisible());
  EXPECT_TRUE(w->fieldView()->isVisible());
  EXPECT_TRUE(w->plots()->isVisible());
  EXPECT_GT(w->font().pointSizeF(), 1.5 * size0);
  EXPECT_TRUE(w->isFullScreen());
  w->teachTools()->presenterAction()->trigger();
  pump(300);
  EXPECT_FALSE(w->teachTools()->presenterMode());
  EXPECT_TRUE(dock->isVisible());
  EXPECT_TRUE(w->statusBar()->isVisible());
  EXPECT_DOUBLE_EQ(w->font().pointSizeF(), size0);
  EXPECT_FALSE(w->isFullScreen());
}

TEST(Teach, PaperGridToggle) {
  Scene scene = scene_from_preset("fig2");
  scene.time.t_end = 0.2;
  const double preset_dx = scene.grid.dx;
  ASSERT_LT(preset_dx, gui::TeachTools::paper_dx) << "fig2 runs finer than the paper by default";
  auto w = open_window(scene, 1400, 900);
  QAction* a = w->teachTools()->paperGridAction();
  EXPECT_FALSE(a->isChecked());
  a->trigger();
  pump(100);
  EXPECT_DOUBLE_EQ(w->controller().scene().grid.dx, 0.02);
  EXPECT_TRUE(a->isChecked());
  a->trigger();
  pump(100);
  EXPECT_DOUBLE_EQ(w->controller().scene().grid.dx, preset_dx);
}

TEST(Teach, TheWindowFitsA1280By720Screen) {
  // A laptop or a projector of 1280 x 720: the window takes that size (its
  // minimum width was 1850 px: the field bar in one row, the Regime form),
  // the field bar wraps above the view instead of under it, and the field
  // view, the time slider and the edge readout do not overlap.
  for (const char* preset : {"fig2", "impact_sphere"}) {
    SCOPED_TRACE(preset);
    Scene scene = scene_from_preset(preset);
    scene.scheme.threads = 1;
    auto w = open_window(scene, 1280, 720);
    pump(300);
    EXPECT_LE(w->minimumSizeHint().width(), 1280);
    EXPECT_EQ(w->width(), 1280);
    auto* bar = w->findChild<QWidget*>("field_bar");
    auto* view = w->findChild<gui::FieldView*>();
    auto* slider = w->findChild<QWidget*>("time_slider");
    auto* readout = w->findChild<QWidget*>("speed_readout");
    ASSERT_TRUE(bar && view && slider && readout);
    auto rect_in_window = [&](QWidget* c) { return QRect(c->mapTo(w.get(), QPoint(0, 0)), c->size()); };
    const QRect b = rect_in_window(bar), v = rect_in_window(view), s = rect_in_window(slider),
                r = rect_in_window(readout);
    EXPECT_FALSE(b.intersects(v)) << "field bar over the view";
    EXPECT_FALSE(v.intersects(s)) << "time slider over the view";
    EXPECT_FALSE(s.intersects(r)) << "edge readout over the time slider";
    EXPECT_LT(b.top(), v.top());
    EXPECT_LT(v.top(), s.top());
    EXPECT_LT(s.top(), r.top());
    EXPECT_GE(v.height(), 100);
    // Every control of the bar lies inside it (wrapped rows, not clipped).
    for (QWidget* c : bar->findChildren<QWidget*>())
      if (c->isVisibleTo(bar)) {
        EXPECT_TRUE(b.contains(rect_in_window(c))) << c->metaObject()->className();
      }
  }
}

TEST(Teach, TheGaugesSpeedLabelsDoNotRunIntoEachOther) {
  // cR and c2 are 0.51 and 0.55 c1 at kappa = 0.3: centred under their
  // marks on a 300 px gauge the labels overlapped ("cRc2").
  for (double kappa : {0.1, 0.2, 0.3, 0.4, 0.45, 0.49})
    for (int width : {220, 300, 450, 700}) {
      gui::SpeedGauge g;
      g.resize(width, 52);
      g.setMaterial(kappa);
      const std::vector<QRectF> r = g.markLabelRects();
      ASSERT_EQ(r.size(), 3u);
      const std::string at = "kappa " + std::to_string(kappa) + ", " + std::to_string(width) + " px";
      for (size_t a = 0; a < r.size(); ++a) {
        EXPECT_GE(r[a].left(), 0) << at;
        EXPECT_LE(r[a].right(), width) << at;
        EXPECT_LE(r[a].bottom(), 52) << at;
        for (size_t b = a + 1; b < r.size(); ++b)
          EXPECT_FALSE(r[a].intersects(r[b])) << at << ": labels " << a << " and " << b << " overlap";
      }
      // In order, each beside or under its own mark.
      EXPECT_LT(r[0].center().x(), r[1].center().x()) << at;
      EXPECT_LT(r[1].center().x(), r[2].center().x()) << at;
    }
  // The old placement (centred, 40 px boxes) overlaps at kappa = 0.3 on
  // 300 px: the check above can fail.
  gui::SpeedGauge g;
  g.resize(300, 52);
  g.setMaterial(0.3);
  const double cR = indentlab::analytic::rayleigh_speed(0.3), c2 = std::sqrt(0.3);
  const double span = 300 - 16.0;
  EXPECT_LT((c2 - cR) / 1.3 * span, QFontMetricsF(g.font()).horizontalAdvance("cR"));
}

TEST(Teach, StatusReadoutsKeepTheirPlaceAsTheDigitsGrow) {
  // "step 9/120" -> "step 120/120", "redraw 0/s" -> "redraw 24/s": the labels
  // of the status bar moved every time a number gained a digit.
  Scene scene = scene_from_preset("fig2");
  scene.time.t_end = 0.6; // 120 steps
  scene.scheme.threads = 1;
  auto w = open_window(scene, 1280, 720);
  w->controller().resume();
  QElapsedTimer c;
  c.start();
  while (w->controller().state() != gui::RunState::Finished && c.elapsed() < 60000)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  ASSERT_EQ(w->controller().state(), gui::RunState::Finished);
  pump(200);
  auto* slider = w->findChild<QSlider*>("time_slider");
  ASSERT_TRUE(slider);
  auto geometry = [&] {
    std::vector<QRect> out;
    for (QLabel* l : w->statusBar()->findChildren<QLabel*>())
      if (l->isVisible()) out.push_back(QRect(l->mapTo(w.get(), QPoint(0, 0)), l->size()));
    return out;
  };
  slider->setValue(slider->minimum());
  pump(200);
  const auto first = geometry();
  slider->setValue(slider->maximum());
  pump(200);
  const auto last = geometry();
  ASSERT_EQ(first.size(), last.size());
  ASSERT_GE(first.size(), 4u);
  for (size_t k = 0; k < first.size(); ++k)
    EXPECT_EQ(first[k], last[k]) << "status label " << k << " moved or changed size";
  EXPECT_EQ(w->width(), 1280);
}

TEST(Teach, TheParametersShowTheirFieldsWholeOnAProjector) {
  // At 1500 x 950 the Parameters dock took a fifth of the width (300 px) and
  // its panel needed more: a horizontal scroll bar, and every value field
  // cut at the right (tan theta 5.71059 read "5.7105", dx 0.01 read "0.0").
  // Plane and r-z (whose labels are longer), projector and laptop sizes.
  for (const char* preset : {"fig2", "impact_sphere"})
    for (const QSize size : {QSize(1280, 720), QSize(1500, 950), QSize(1920, 1080)}) {
      SCOPED_TRACE(std::string(preset) + " " + std::to_string(size.width()) + " x " +
                   std::to_string(size.height()));
      Scene scene = scene_from_preset(preset);
      scene.scheme.threads = 1;
      auto w = open_window(scene, size.width(), size.height());
      pump(300);
      auto* dock = w->findChild<QDockWidget*>("parameters");
      ASSERT_TRUE(dock);
      auto* scroll = qobject_cast<QScrollArea*>(dock->widget());
      ASSERT_TRUE(scroll && scroll->widget());
      EXPECT_FALSE(scroll->horizontalScrollBar()->isVisible())
          << "panel " << scroll->widget()->width() << " px, needs "
          << scroll->widget()->minimumSizeHint().width();
      EXPECT_GE(scroll->widget()->width(), scroll->widget()->minimumSizeHint().width());
      EXPECT_EQ(w->width(), size.width());
    }
}
