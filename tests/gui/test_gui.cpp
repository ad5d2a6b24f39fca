// GUI tests: run under Xvfb (xvfb-run, see CMakeLists).
//  - the plots of the main window hold the same surface data as a batch run
//    (indentlab::Simulation stepped directly) of the same scene;
//  - a grab of the field view is not blank;
//  - changing a parameter mid-run restarts without a crash or a leak;
//  - closing the window while running exits within a second;
//  - save, open and replay; exports; refused values.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <thread>

#include <pthread.h>
#include <time.h>

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QLabel>
#include <QLayout>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QSlider>
#include <QSurfaceFormat>

#include "gui_harness.hpp"
#include "indentlab/analytic.hpp"
#include "indentlab/frame.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/frame_stock.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/paper_figure_action.hpp"
#include "indentlab/gui/plots.hpp"
#include "indentlab/gui/redraw_budget.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "support/scratch_dir.hpp"

namespace {

using indentlab::gui::testing::open_window;
using indentlab::gui::testing::pump;
using namespace indentlab;
using gui::MainWindow;
using gui::RunState;

/// Processes Qt events until done() holds, at most timeout_ms (which only
/// ends a hang); returns done().
template <typename Done> bool wait_until(Done done, int timeout_ms = 30000) {
  QElapsedTimer c;
  c.start();
  while (!done() && c.elapsed() < timeout_ms)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  return done();
}

/// CPU time of the thread whose clock is `clock` (s).
double cpu_seconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Threads of this process (/proc/self/task).
int thread_count() {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/task"))
    ++n;
  return n;
}

/// Resident set size in MB.
double rss_mb() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return static_cast<double>(resident) * 4096.0 / 1e6;
}

int count_recordings() {
  int n = 0;
  const std::string prefix = "indentlab-gui-" + std::to_string(QCoreApplication::applicationPid()) + "-";
  for (const auto& e : std::filesystem::directory_iterator(QDir::tempPath().toStdString()))
    if (e.path().filename().string().rfind(prefix, 0) == 0) ++n;
  return n;
}

/// x >= 0 half of a mirrored series: point i is at index nx - 1 + i.
double series_y(const gui::PlotSeries* s, int nx, int i) {
  return s->at(nx - 1 + i).y();
}

TEST(Gui, PlotsHoldTheSameSurfaceDataAsABatchRun) {
  const Scene scene = scene_from_preset("fig2");
  auto w = open_window(scene);
  const int steps = 40;
  ASSERT_TRUE(w->runSteps(steps));
  ASSERT_NE(w->shownFrame(), nullptr);
  EXPECT_EQ(w->shownFrame()->step, steps);
  EXPECT_EQ(w->timeSlider()->value(), w->timeSlider()->maximum()) << "the slider follows the run";
  EXPECT_GT(w->timeSlider()->maximum(), 0);

  Simulation batch(scene);
  for (int k = 0; k < steps; ++k)
    batch.step();
  const int nx = batch.nx();
  const auto& surf = batch.surface();
  const auto face = batch.punch_face();
  gui::PlotPanel* plots = w->plots();
  ASSERT_EQ(plots->displacementSeries()->count(), 2 * nx - 1);
  ASSERT_EQ(plots->stressSeries()->count(), 2 * nx - 1);
  double vmax = 0, smax = 0;
  for (int i = 0; i < nx; ++i) {
    vmax = std::max(vmax, std::abs(surf.v[i]));
    smax = std::max(smax, std::abs(surf.sigma_yy[i]));
  }
  ASSERT_GT(vmax, 0);
  ASSERT_GT(smax, 0);
  for (int i = 0; i < nx; ++i) {
    EXPECT_NEAR(plots->displacementSeries()->at(nx - 1 + i).x(), i * batch.h(), 1e-12);
    EXPECT_NEAR(series_y(plots->displacementSeries(), nx, i), surf.v[i], 1e-12 * vmax) << "i = " << i;
    EXPECT_NEAR(series_y(plots->stressSeries(), nx, i), surf.sigma_yy[i], 1e-12 * smax) << "i = " << i;
    EXPECT_NEAR(series_y(plots->faceSeries(), nx, i), face[i], 1e-14);
    // Mirror: v and sigma_yy are even in x.
    EXPECT_EQ(plots->displacementSeries()->at(nx - 1 - i).y(), series_y(plots->displacementSeries(), nx, i));
  }
  // X(t): one sample per step, the last one the batch run's edge.
  ASSERT_EQ(plots->edgeSeries()->count(), steps);
  EXPECT_NEAR(plots->edgeSeries()->at(steps - 1).x(), batch.time(), 1e-12);
  EXPECT_NEAR(plots->edgeSeries()->at(steps - 1).y(), std::max(0.0, batch.edge_subgrid()), 1e-12);
  // The reference line alpha t of relation (19) is shown for fig2.
  EXPECT_TRUE(plots->edgeReferenceSeries()->isVisible());
}

// The history reuses the buffers of the frames it drops (push_history): every
// entry after the history has wrapped holds its own step's field and surface,
// as a batch run (Simulation stepped directly) computes them.
TEST(Gui, WrappedHistoryHoldsEachStepsOwnData) {
  const Scene scene = scene_from_preset("fig2");
  auto w = open_window(scene);
  w->setHistoryCapacity(6);
  for (int k = 0; k < 10; ++k) // a frame each: 11 with step 0
    ASSERT_TRUE(w->runSteps(7));
  ASSERT_EQ(w->historySize(), 6u) << "the history wrapped";
  std::vector<Frame> kept;
  for (int k = 0; k < 6; ++k) {
    w->timeSlider()->setValue(k);
    ASSERT_NE(w->shownFrame(), nullptr);
    kept.push_back(*w->shownFrame());
  }
  for (int k = 1; k < 6; ++k)
    ASSERT_GT(kept[k].step, kept[k - 1].step);
  ASSERT_GT(kept.front().step, 0) << "frames were dropped";
  Simulation batch(scene);
  std::vector<float> values;
  for (const Frame& f : kept) {
    while (batch.step_index() < f.step)
      batch.step();
    batch.compute_field(f.field, values);
    ASSERT_EQ(f.values.size(), values.size()) << "step " << f.step;
    EXPECT_TRUE(f.values == values) << "step " << f.step;
    EXPECT_TRUE(f.v == batch.surface().v) << "step " << f.step;
    EXPECT_TRUE(f.sigma_yy == batch.surface().sigma_yy) << "step " << f.step;
    EXPECT_EQ(f.t, batch.time());
  }
}

/// Counts the QEvent::LayoutRequest events a widget receives.
class LayoutRequestCounter : public QObject {
public:
  int count = 0;
  bool eventFilter(QObject* o, QEvent* e) override {
    if (e->type() == QEvent::LayoutRequest) ++count;
    return QObject::eventFilter(o, e);
  }
};

// The time readout under the field changes its text every frame; it has a
// fixed size so that the change does not invalidate the layout it sits in
// (with the old minimum width only, each setText posted a LayoutRequest to
// its parent, which then relaid out the field pane and the splitter).
TEST(Gui, TheRedrawBudgetSeesTheCoresBusyOutsideTheGuiThread) {
  // The budget's measure against a real thread of known load: a spinning
  // thread, whose own CPU clock says what share of a core it got over the
  // window (all of one on a free core, less under load), and an idle window
  // (no run), none. A window lasts at least 300 ms (the measure's own windows
  // are at least 250 ms), and those with a spinner until the spinner has had
  // 100 ms of CPU by its own clock as well (a condition, not a time: on a
  // loaded machine a fixed 300 ms could give it almost none).
  auto w = open_window(scene_from_preset("fig2"));
  const auto spin_until = [](clockid_t clock, auto&& during) {
    const double start = cpu_seconds(clock);
    QElapsedTimer wall;
    wall.start();
    while ((cpu_seconds(clock) - start < 0.1 || wall.elapsed() < 300) && wall.elapsed() < 30000)
      during();
    return cpu_seconds(clock) - start;
  };
  QElapsedTimer window;
  window.start();
  (void)w->busyCoresOutsideGui(); // opens a window
  std::atomic<bool> stop{false};
  std::thread spinner([&stop] {
    volatile double x = 1;
    while (!stop.load(std::memory_order_relaxed))
      x = x * 1.0000001 + 1e-9;
  });
  clockid_t spinner_clock{};
  ASSERT_EQ(pthread_getcpuclockid(spinner.native_handle(), &spinner_clock), 0);
  spin_until(spinner_clock, [] { std::this_thread::sleep_for(std::chrono::milliseconds(5)); });
  // The spinner's CPU read before the window closes and the wall read after
  // it: share is at most what the window saw of the spinner alone.
  const double spun = cpu_seconds(spinner_clock);
  const double busy = w->busyCoresOutsideGui();
  const double share = spun / (1e-3 * static_cast<double>(window.elapsed()));
  stop = true;
  spinner.join();
  (void)w->busyCoresOutsideGui();
  QElapsedTimer idle_window;
  idle_window.start();
  while (idle_window.elapsed() < 300)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const double idle = w->busyCoresOutsideGui();
  std::printf(
      "busy cores outside the GUI thread: spinner %.3f (its own clock: %.3f, %.3f s of CPU), idle %.3f\n",
      busy, share, spun, idle);
  EXPECT_GE(spun, 0.1) << "the spinner had under 100 ms of CPU in 30 s";
  EXPECT_GE(busy, 0.95 * share) << "the measure misses the spinner's CPU";
  EXPECT_LT(busy, 1.5);
  EXPECT_GE(idle, 0.0);
  EXPECT_LT(idle, 0.3);
  // The GUI thread's own work is not counted: spin on this thread instead,
  // until it has had 100 ms of CPU.
  (void)w->busyCoresOutsideGui();
  volatile double y = 1;
  const double gui_spun = spin_until(CLOCK_THREAD_CPUTIME_ID, [&y] { y = y * 1.0000001 + 1e-9; });
  EXPECT_GE(gui_spun, 0.1);
  EXPECT_LT(w->busyCoresOutsideGui(), 0.3);
}

TEST(Gui, TheRedrawBudgetDoesNotCountTheFrameStocksIdleTime) {
  // A frame stock writing 40 buffers of a d/400 frame ahead at idle
  // priority (frame_stock.hpp) uses only what would have idled: the budget's
  // measure leaves it out, by the stock's own CPU clock.
  auto w = open_window(scene_from_preset("fig2"));
  (void)w->busyCoresOutsideGui(); // opens a window
  QElapsedTimer window;
  window.start();
  const double cpu0 = gui::FrameStock::cpu_seconds_all();
  {
    gui::FrameStock stock(801 * 801, 40);
    ASSERT_TRUE(stock.wait_ready(40, 120));
  }
  while (window.elapsed() < 300)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const double stock_cpu = gui::FrameStock::cpu_seconds_all() - cpu0;
  const double busy = w->busyCoresOutsideGui();
  const double stock_share = stock_cpu / (1e-3 * static_cast<double>(window.elapsed()));
  std::printf("frame stock: %.3f s of CPU, %.3f of a core over the window; measured busy %.3f\n", stock_cpu,
              stock_share, busy);
  ASSERT_GT(stock_cpu, 0.02) << "the stock wrote 100 MB";
  EXPECT_LT(busy, 0.5 * stock_share);
}

// While a run goes the budget holds the redraws to kMaxRunningRate a second
// also where no core is free: there its other bound, a share of the wall
// time, lets a cheap redraw come again after 2.5 times its cost, and a
// redraw made cheaper would only have meant more of them (with the bound
// applied only where a core is free, a 0.02 ms redraw came back after the
// 16 ms coalescing wait: 62 a second).
TEST(Gui, TheRedrawBudgetBoundsTheRateWhereNoCoreIsFree) {
  Scene scene = scene_from_preset("fig2");
  scene.grid.dx = 0.0025; // 801 x 801 nodes: the solver on every core
  scene.scheme.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  validate(scene);
  gui::RedrawBudget budget;
  for (int k = 0; k < 30; ++k) { // redraws costing next to nothing
    budget.redraw_started();
    budget.rendered();
  }
  ASSERT_LT(budget.cost_ms(), 0.1);
  const double least_ms = 1000.0 / gui::RedrawBudget::kMaxRunningRate;
  for (const bool paced : {false, true}) {
    budget.redraw_started();
    QElapsedTimer since;
    since.start();
    const int wait = budget.wait_ms(true, paced, scene);
    // wait_ms rounds down and reads the clock after `since` started.
    EXPECT_GE(wait + since.elapsed() + 1, least_ms) << (paced ? "paced" : "unpaced");
    EXPECT_LE(wait, least_ms) << "the rate's bound, not the redraw cost's";
  }
  // Not running: the coalescing wait alone.
  budget.redraw_started();
  EXPECT_LE(budget.wait_ms(false, false, scene), gui::RedrawBudget::kCoalesceMs);
}

TEST(Gui, TimeReadoutChangeDoesNotRequestALayout) {
  auto w = open_window(scene_from_preset("fig2"));
  auto* label = w->findChild<QLabel*>("time_readout");
  ASSERT_NE(label, nullptr);
  QWidget* parent = label->parentWidget();
  ASSERT_NE(parent, nullptr);
  ASSERT_NE(parent->layout(), nullptr);
  LayoutRequestCounter counter;
  parent->installEventFilter(&counter);
  QApplication::processEvents();
  counter.count = 0;
  const QString before = label->text();
  for (int k = 0; k < 5; ++k) {
    label->setText(QString("t = %1  (step %2)").arg(1000.0 * k + 0.1234, 0, 'f', 4).arg(100000 * k + 7));
    QApplication::processEvents();
  }
  EXPECT_EQ(counter.count, 0);
  // The readout's text still fits: the widest text of a run is not cut.
  const QString widest = QString("t = %1  (step %2)").arg(8888.8888, 0, 'f', 4).arg(8888888);
  EXPECT_LE(label->fontMetrics().horizontalAdvance(widest), label->contentsRect().width());
  // The counter sees a layout request where one is due (a test that can fail).
  auto* grow = new QLabel("x", parent);
  parent->layout()->addWidget(grow);
  QApplication::processEvents();
  EXPECT_GT(counter.count, 0);
  parent->removeEventFilter(&counter);
  label->setText(before);
}

// The edge speed's readout beside the gauge changes its text every frame
// too; its label sits in a holder of a size of its own, so that the change
// does not relay out the row, the field pane and the splitter (a profile
// of idle redraws at fig2 d/400: QLabel::minimumSizeHint under
// QSplitter::event, 7 % of the GUI thread's instructions).
TEST(Gui, SpeedReadoutChangeDoesNotRequestALayout) {
  auto w = open_window(scene_from_preset("fig2"));
  for (int k = 0; k < 8; ++k)
    ASSERT_TRUE(w->runSteps(25)); // a frame each
  auto* label = w->findChild<QLabel*>("speed_readout");
  ASSERT_NE(label, nullptr);
  auto* row = w->findChild<QWidget*>("speed_row");
  ASSERT_NE(row, nullptr);
  ASSERT_TRUE(row->isAncestorOf(label));
  LayoutRequestCounter counter;
  row->installEventFilter(&counter);
  QSlider* slider = w->timeSlider();
  ASSERT_GE(slider->maximum(), 6);
  QApplication::processEvents();
  counter.count = 0;
  QStringList texts;
  for (int k = 2; k <= 6; ++k) {
    slider->setValue(slider->maximum() * k / 6);
    QApplication::processEvents();
    texts << label->text();
  }
  texts.removeDuplicates();
  EXPECT_GE(texts.size(), 3); // the text did change
  EXPECT_EQ(counter.count, 0);
  // Every line of the text is shown whole.
  EXPECT_LE(label->sizeHint().width(), label->width());
  EXPECT_LE(label->sizeHint().height(), label->height());
  row->removeEventFilter(&counter);
}

// The speeds the edge's speed is read against (cR, c2, c1 and the
// reference) are a line of their own under the speed's, set once a scene:
// shown whole, below the speed's line, with the Rayleigh speed of the
// scene's material (analytic::rayleigh_speed), and the same while the
// speed's line changes frame by frame.
TEST(Gui, SpeedLevelsAreShownWholeUnderTheSpeed) {
  const Scene scene = scene_from_preset("fig2");
  auto w = open_window(scene);
  for (int k = 0; k < 4; ++k)
    ASSERT_TRUE(w->runSteps(25));
  pump(50);
  auto* speed = w->findChild<QLabel*>("speed_readout");
  auto* levels = w->findChild<QLabel*>("speed_levels");
  ASSERT_TRUE(speed && levels);
  const QString cR = QString::number(analytic::rayleigh_speed(scene.material.kappa), 'f', 4);
  EXPECT_TRUE(levels->text().startsWith(QStringLiteral("cR = %1, c2 = ").arg(cR)))
      << levels->text().toStdString();
  EXPECT_TRUE(levels->text().contains(QStringLiteral("\nreference, "))) << levels->text().toStdString();
  EXPECT_FALSE(speed->text().contains(QStringLiteral("cR = "))) << speed->text().toStdString();
  const QString before = levels->text();
  QSlider* slider = w->timeSlider();
  for (int k = 1; k <= 3; ++k) {
    slider->setValue(slider->maximum() * k / 3);
    QApplication::processEvents();
    EXPECT_EQ(levels->text(), before);
    EXPECT_GE(levels->geometry().top(), speed->geometry().bottom());
    EXPECT_LE(levels->sizeHint().width(), levels->width());
    EXPECT_LE(levels->sizeHint().height(), levels->height());
    EXPECT_TRUE(levels->isVisible());
  }
}

// The speed's line is laid out when its text is set and painted from that
// layout (QLabel lays rich text out inside its paint, and the layout then
// asks for a second paint and flush): its picture is QLabel's own, pixel
// for pixel, for the texts of a run's frames.
TEST(Gui, SpeedLineIsPaintedAsQLabelPaintsIt) {
  auto w = open_window(scene_from_preset("fig2"));
  for (int k = 0; k < 6; ++k)
    ASSERT_TRUE(w->runSteps(25));
  pump(50);
  auto* speed = w->findChild<QLabel*>("speed_readout");
  ASSERT_NE(speed, nullptr);
  QLabel qt_label;
  qt_label.setTextFormat(Qt::RichText);
  qt_label.setFont(speed->font());
  qt_label.setPalette(speed->palette());
  qt_label.setAlignment(speed->alignment());
  qt_label.resize(speed->size());
  QSlider* slider = w->timeSlider();
  QStringList texts;
  for (int k = 1; k <= slider->maximum(); ++k) {
    slider->setValue(k);
    QApplication::processEvents();
    qt_label.setText(speed->text());
    const QImage mine = speed->grab().toImage(), qt = qt_label.grab().toImage();
    ASSERT_EQ(mine.size(), qt.size());
    long differ = 0;
    for (int y = 0; y < mine.height(); ++y)
      for (int x = 0; x < mine.width(); ++x)
        differ += mine.pixel(x, y) != qt.pixel(x, y);
    EXPECT_EQ(differ, 0) << speed->text().toStdString();
    texts << speed->text();
  }
  texts.removeDuplicates();
  EXPECT_GE(texts.size(), 3); // the text did change
  EXPECT_TRUE(texts.join(QString()).contains(QStringLiteral("<b>")));
}

TEST(Gui, FieldViewGrabIsNotBlank) {
  Scene scene = scene_from_preset("fig2");
  auto w = open_window(scene);
  w->setField(FieldKind::Displacement);
  ASSERT_TRUE(w->runSteps(60));
  pump(100);
  const QImage image = w->fieldView()->grabView();
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 200);
  std::set<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2)
      colours.insert(image.pixel(x, y) | 0xff000000u);
  EXPECT_GT(colours.size(), 100u) << "distinct colours in the field view";
  // Opaque.
  EXPECT_EQ(qAlpha(image.pixel(image.width() / 2, image.height() / 2)), 255);
  EXPECT_GT(w->fieldView()->renders(), 0);
  EXPECT_FALSE(w->fieldView()->painterMode()) << "VTK draws the field where OpenGL 3.2 is available";
}

TEST(Gui, PainterFallbackDrawsTheSameField) {
  // The QPainter fallback (--painter-view) shows the frame the VTK view
  // shows: same colour range, a field that is not blank.
  Scene scene = scene_from_preset("fig2");
  Simulation sim(scene);
  for (int k = 0; k < 40; ++k)
    sim.step();
  Frame f;
  fill_frame(sim, FieldKind::SigmaYY, f);
  // VTK asked for: on a software renderer the default view paints its section too.
  gui::FieldView vtk(nullptr, gui::FieldView::Backend::Glx), painter(nullptr, true);
  ASSERT_TRUE(painter.painterMode());
  for (gui::FieldView* v : {&vtk, &painter}) {
    v->resize(800, 450);
    v->showFrame(f);
  }
  EXPECT_EQ(vtk.colourRange(), painter.colourRange());
  const QImage image = painter.grabView();
  std::set<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2)
      colours.insert(image.pixel(x, y) | 0xff000000u);
  EXPECT_GT(colours.size(), 100u);
}

/// A Simulation stepped directly: its X(t) history and its state after n steps.
struct Direct {
  Simulation sim;
  std::vector<double> t, X;
  Direct(const Scene& scene, int n) : sim(scene) {
    for (int k = 0; k < n; ++k) {
      sim.step();
      t.push_back(sim.time());
      X.push_back(sim.edge_subgrid());
    }
  }
};

TEST(Gui, CompareRunsKeepsTheReferenceAndShowsTheDifference) {
  // Run A (the default scene), pinned; run B: the same grid, another punch
  // speed (two values of V). Both checked against Simulations stepped here.
  const int steps = 30;
  const Scene a = scene_from_preset("fig2");
  Scene b = a;
  b.motion.V = 0.6 * a.motion.V;
  validate(b);
  auto w = open_window(a);
  ASSERT_TRUE(w->runSteps(steps));
  w->pinReference();
  ASSERT_TRUE(w->hasReference());
  w->setScene(b);
  ASSERT_TRUE(w->runSteps(steps));
  ASSERT_EQ(w->shownFrame()->step, steps);
  const Direct da(a, steps), db(b, steps);
  const int nx = da.sim.nx();
  gui::PlotPanel* plots = w->plots();

  // The reference curves survived the new run: X(t) of run A, whole ...
  const gui::PlotSeries* pin_edge = plots->pinnedEdgeSeries();
  ASSERT_TRUE(pin_edge->isVisible());
  ASSERT_EQ(pin_edge->count(), steps);
  for (int k = 0; k < steps; ++k) {
    EXPECT_NEAR(pin_edge->at(k).x(), da.t[static_cast<size_t>(k)], 1e-12);
    EXPECT_NEAR(pin_edge->at(k).y(), std::max(0.0, da.X[static_cast<size_t>(k)]), 1e-12) << k;
  }
  // ... and its surface curves at the time shown, while run B's are drawn.
  const auto& sa = da.sim.surface();
  const auto& sb = db.sim.surface();
  ASSERT_EQ(plots->pinnedStressSeries()->count(), 2 * nx - 1);
  double smax = 0, dmax = 0;
  for (int i = 0; i < nx; ++i) {
    smax = std::max(smax, std::abs(sa.sigma_yy[i]));
    dmax = std::max(dmax, std::abs(sa.sigma_yy[i] - sb.sigma_yy[i]));
  }
  ASSERT_GT(dmax, 1e-3 * smax) << "the two runs must differ for this test to mean anything";
  for (int i = 0; i < nx; ++i) {
    EXPECT_NEAR(series_y(plots->pinnedStressSeries(), nx, i), sa.sigma_yy[i], 1e-12 * smax) << i;
    EXPECT_NEAR(series_y(plots->stressSeries(), nx, i), sb.sigma_yy[i], 1e-12 * smax) << i;
    EXPECT_NEAR(series_y(plots->pinnedDisplacementSeries(), nx, i), sa.v[i], 1e-12);
  }
  EXPECT_EQ(plots->edgeSeries()->count(), steps);

  // The difference view: field(run B, shown) - field(run A, reference), node
  // by node, against the two direct Simulations' frames.
  EXPECT_FALSE(w->differenceShown());
  w->setDifference(true);
  pump(50);
  ASSERT_TRUE(w->differenceShown());
  Frame fa, fb;
  fill_frame(da.sim, FieldKind::SigmaYY, fa);
  fill_frame(db.sim, FieldKind::SigmaYY, fb);
  const Frame& shown = w->fieldView()->frame();
  ASSERT_EQ(shown.values.size(), fa.values.size());
  float vmax = 0, diff_max = 0;
  for (size_t k = 0; k < fa.values.size(); ++k) {
    vmax = std::max(vmax, std::abs(fa.values[k]));
    diff_max = std::max(diff_max, std::abs(fb.values[k] - fa.values[k]));
  }
  ASSERT_GT(diff_max, 1e-3f * vmax);
  for (size_t k = 0; k < fa.values.size(); ++k)
    ASSERT_NEAR(shown.values[k], fb.values[k] - fa.values[k], 1e-6f * vmax) << "node " << k;
  // Symmetric colour range for a difference.
  EXPECT_DOUBLE_EQ(w->fieldView()->colourRange()[0], -w->fieldView()->colourRange()[1]);

  // Another grid: no difference (and the view says why), the plain field.
  Scene c = a;
  c.grid.dx = 0.025;
  validate(c);
  w->setScene(c);
  ASSERT_TRUE(w->runSteps(10));
  EXPECT_FALSE(w->differenceShown());
  EXPECT_EQ(w->fieldView()->frame().nx, w->shownFrame()->nx);
  EXPECT_EQ(w->fieldView()->frame().values, w->shownFrame()->values);
  ASSERT_EQ(plots->pinnedEdgeSeries()->count(), steps) << "the reference stays across runs";
  w->clearReference();
  EXPECT_FALSE(plots->pinnedEdgeSeries()->isVisible());
  EXPECT_FALSE(plots->pinnedStressSeries()->isVisible());
}

TEST(Gui, ChangingAParameterMidRunRestartsWithoutCrashOrLeak) {
  Scene scene = scene_from_preset("fig2");
  // Long enough to be running whenever we change it, on any machine: each
  // restart runs from step 0 and the longest wait between two is a 300 ms
  // pump, against 8.8 s of CPU for the whole run here (t_end = 50 was 0.9 s
  // of CPU: a machine three times faster, quiet, with two threads, could
  // end it inside a pump). The window is closed while it runs: no cost.
  scene.time.t_end = 500;
  scene.motion.V = 0.0001; // slow, so that the contact region stays inside the domain (X0 = 0.05)
  auto w = open_window(scene);
  w->controller().setPaced(false);
  w->runOrPause();
  pump(300);
  ASSERT_EQ(w->controller().state(), RunState::Running);
  // Warm up once (thread pools, caches) before taking the baseline.
  ASSERT_TRUE(w->scenePanel()->enter("punch.theta_deg", "6"));
  pump(300);
  const int threads0 = thread_count();
  const double rss0 = rss_mb();
  for (int k = 0; k < 12; ++k) {
    const double theta = 5.0 + 0.25 * (k % 4);
    ASSERT_TRUE(w->scenePanel()->enter("punch.theta_deg", QString::number(theta)))
        << w->scenePanel()->lastError().toStdString();
    EXPECT_EQ(w->controller().state(), RunState::Running);
    EXPECT_NEAR(w->controller().scene().punch.tan_theta, std::tan(theta * M_PI / 180), 1e-12);
    // The restarted run shows its first frames (within the redraw budget).
    // A wait for the frame, not a time: the 30 s only ends a hang (3 s was
    // short for a machine three times slower under ASan at load 10).
    QElapsedTimer c;
    c.start();
    while ((!w->shownFrame() || w->shownFrame()->step == 0) && c.elapsed() < 30000)
      QApplication::processEvents(QEventLoop::AllEvents, 10);
    ASSERT_NE(w->shownFrame(), nullptr);
    EXPECT_GT(w->shownFrame()->step, 0) << "the restarted run produces frames";
    EXPECT_TRUE(w->bannerText().isEmpty()) << w->bannerText().toStdString();
  }
  // The replaced runs' workers and recordings go as their threads end: wait for that (30 s ends a hang).
  wait_until([&] { return thread_count() <= threads0 && count_recordings() <= 1; });
  EXPECT_LE(thread_count(), threads0) << "worker threads are joined";
  EXPECT_LT(rss_mb() - rss0, 60.0) << "resident memory after 12 restarts";
  EXPECT_LE(count_recordings(), 1) << "recordings of replaced runs are removed";
  EXPECT_EQ(w->controller().state(), RunState::Running);
}

TEST(Gui, InvalidValuesAreRefusedAtTheField) {
  auto w = open_window(scene_from_preset("fig2"));
  const std::string before = scene_to_json_text(w->scenePanel()->scene());
  EXPECT_FALSE(w->scenePanel()->enter("grid.dx", "5"));
  EXPECT_NE(w->scenePanel()->lastError().indexOf("grid.dx"), -1)
      << w->scenePanel()->lastError().toStdString();
  EXPECT_NE(w->scenePanel()->lastError().indexOf("allowed"), -1);
  EXPECT_FALSE(w->scenePanel()->enter("material.c2_over_c1", "0.9"));
  EXPECT_NE(w->scenePanel()->lastError().indexOf("kappa"), -1) << w->scenePanel()->lastError().toStdString();
  EXPECT_FALSE(w->scenePanel()->enter("motion.V", "abc"));
  EXPECT_EQ(scene_to_json_text(w->scenePanel()->scene()), before) << "a refused value leaves the scene";
  EXPECT_FALSE(w->scenePanel()->field("grid.dx")->toolTip().isEmpty()) << "the field shows why";
  EXPECT_TRUE(w->scenePanel()->enter("grid.dx", "0.025"));
  EXPECT_DOUBLE_EQ(w->controller().scene().grid.dx, 0.025);
}

// Closing while running stops the worker within one step: stop() sets the
// cancel flag under the lock the worker takes before it begins each step, so
// no step begins after it (counted, not timed: the wall time of the close is
// printed as a figure, not asserted).
TEST(Gui, ClosingTheWindowWhileRunningBeginsNoStepAfterTheCancel) {
  Scene scene = scene_from_preset("fig2");
  scene.grid.dx = 0.01;
  // Still running at the close on any machine: 19 s of CPU here (t_end = 100
  // was 1.9 s, which a machine three times faster with two threads could end
  // inside the old 500 ms pump). The close comes once the run has shown a
  // frame past step 0 (a wait for the frame, not a time).
  scene.time.t_end = 1000;
  scene.motion.V = 0.0001; // slow, so that the contact region stays inside the domain (X0 = 0.1)
  auto w = open_window(scene);
  w->controller().setPaced(false);
  w->runOrPause();
  QElapsedTimer c;
  c.start();
  while ((!w->shownFrame() || w->shownFrame()->step == 0) && c.elapsed() < 30000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  ASSERT_TRUE(w->shownFrame() && w->shownFrame()->step > 0) << "no frame of the run in 30 s";
  ASSERT_EQ(w->controller().state(), RunState::Running);
  const int threads_running = thread_count();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(w->close());
  const int at_cancel = w->controller().stepsBegunAtCancel(), at_join = w->controller().stepsBegunAtJoin();
  w.reset();
  QApplication::processEvents();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GT(at_cancel, 0) << "the run was stopped while it ran";
  EXPECT_EQ(at_join, at_cancel) << "steps begun after the cancel flag was set";
  RecordProperty("close_seconds", std::to_string(seconds));
  std::printf("close and destroy while running: %.3f s\n", seconds);
  EXPECT_LT(thread_count(), threads_running);
  EXPECT_EQ(count_recordings(), 0);
}

TEST(Gui, SaveOpenAndReplayARun) {
  Scene scene = scene_from_preset("fig2");
  scene.time.t_end = 0.5;
  auto w = open_window(scene);
  w->controller().setPaced(false);
  w->runOrPause();
  QElapsedTimer c;
  c.start();
  while (w->controller().state() != RunState::Finished && c.elapsed() < 30000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  ASSERT_EQ(w->controller().state(), RunState::Finished);
  wait_until([&] { return w->shownFrame() && w->shownFrame()->step == scene.steps(); });
  ASSERT_NE(w->shownFrame(), nullptr);
  ASSERT_EQ(w->shownFrame()->step, scene.steps()) << "the final frame is shown once the run ends";
  const std::string dir = indentlab::testing::scratch_dir_for_test("indentlab_test_gui").string();
  const QString path = QString::fromStdString(dir + "/run.h5");
  ASSERT_TRUE(w->saveRun(path)) << w->bannerText().toStdString();
  ASSERT_TRUE(std::filesystem::exists(path.toStdString()));
  const Frame last = *w->shownFrame();

  ASSERT_TRUE(w->openRun(path)) << w->bannerText().toStdString();
  EXPECT_TRUE(w->replaying());
  EXPECT_GT(w->historySize(), 10u);
  // The end of the replay is the end of the run.
  ASSERT_NE(w->shownFrame(), nullptr);
  EXPECT_NEAR(w->shownFrame()->t, last.t, 1e-12);
  ASSERT_EQ(w->shownFrame()->v.size(), last.v.size());
  for (size_t i = 0; i < last.v.size(); ++i)
    EXPECT_DOUBLE_EQ(w->shownFrame()->v[i], last.v[i]);
  // Scrub to the middle: an earlier time, a field from the snapshots.
  w->timeSlider()->setValue(w->timeSlider()->maximum() / 2);
  EXPECT_LT(w->shownFrame()->t, last.t);
  w->setField(FieldKind::V);
  bool nonzero = false;
  for (float v : w->shownFrame()->values)
    nonzero = nonzero || v != 0.0f;
  EXPECT_TRUE(nonzero) << "replayed field from the run's snapshots";
  // Exports.
  EXPECT_TRUE(w->exportView(QString::fromStdString(dir + "/view.png")));
  EXPECT_TRUE(w->exportPlotData(QString::fromStdString(dir + "/plots.csv")));
  EXPECT_GT(std::filesystem::file_size(dir + "/view.png"), 1000u);
  std::ifstream csv(dir + "/plots.csv");
  std::string first;
  std::getline(csv, first);
  EXPECT_NE(first.find("IndentLab"), std::string::npos);
}

TEST(Gui, FieldChangeWhilePausedShowsTheNewField) {
  auto w = open_window(scene_from_preset("fig4"));
  ASSERT_TRUE(w->runSteps(30));
  w->setField(FieldKind::Curl);
  QElapsedTimer c;
  c.start();
  while (w->shownFrame()->field != FieldKind::Curl && c.elapsed() < 5000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  EXPECT_EQ(w->shownFrame()->field, FieldKind::Curl);
  EXPECT_EQ(w->shownFrame()->step, 30);
  EXPECT_EQ(w->controller().state(), RunState::Paused);
}

TEST(Gui, WorkerErrorsAreShown) {
  // A scene that does not validate reaches the worker only through the
  // controller: the message is shown and the state is Failed.
  Scene bad = scene_from_preset("fig2");
  bad.grid.dx = -1;
  auto w = open_window(scene_from_preset("fig2"));
  w->controller().start(bad);
  QElapsedTimer c;
  c.start();
  while (w->controller().state() != RunState::Failed && c.elapsed() < 5000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  EXPECT_EQ(w->controller().state(), RunState::Failed);
  EXPECT_NE(w->controller().errorMessage().indexOf("grid.dx"), -1);
  pump(50);
  EXPECT_NE(w->bannerText().indexOf("grid.dx"), -1) << w->bannerText().toStdString();
}

// GUI soak: a few hundred random parameter changes (valid
// and invalid), runs, pauses, single steps, resets and field changes, then a
// close while running. No crash, no deadlock (each action returns), no failed
// run, worker threads joined; under ASan (scripts/sanitize.sh asan with
// GUI=ON) also no leak or memory error.
TEST(Gui, SoakRandomActionsThenCloseWhileRunning) {
  Scene scene = scene_from_preset("fig2");
  scene.grid.dx = 0.025;
  scene.time.t_end = 20;
  scene.motion.V = 0.004; // X0(t_end) = 0.8: inside the domain
  scene.output.snapshot_interval = 0;
  auto w = open_window(scene);
  w->controller().setPaced(false);
  const int threads0 = thread_count();
  std::mt19937 rng(20261213);
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  auto real = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  const FieldKind fields[] = {FieldKind::U,    FieldKind::V,       FieldKind::Speed,   FieldKind::Divergence,
                              FieldKind::Curl, FieldKind::SigmaYY, FieldKind::MaxShear};
  int refused = 0, accepted = 0;
  for (int k = 0; k < 300; ++k) {
    switch (pick(8)) {
    case 0:
      (w->scenePanel()->enter("punch.theta_deg", QString::number(real(4.0, 12.0))) ? accepted : refused)++;
      break;
    case 1:
      (w->scenePanel()->enter("motion.V", QString::number(real(0.0005, 0.004))) ? accepted : refused)++;
      break;
    case 2:
      (w->scenePanel()->enter("grid.dx", QString::number(0.02 + 0.005 * pick(3))) ? accepted : refused)++;
      break;
    case 3: {
      const char* bad[] = {"-5", "abc", "95", "0", "nan", "1e999", ""};
      const char* keys[] = {"punch.theta_deg", "motion.V", "grid.dx"};
      EXPECT_FALSE(w->scenePanel()->enter(keys[pick(3)], bad[pick(7)]));
      ++refused;
      break;
    }
    case 4: w->runOrPause(); break;
    case 5: w->stepOnce(); break;
    case 6: w->reset(); break;
    default: w->setField(fields[pick(7)]); break;
    }
    pump(pick(25));
    ASSERT_NE(w->controller().state(), RunState::Failed)
        << "action " << k << ": " << w->controller().errorMessage().toStdString();
  }
  EXPECT_GT(accepted, 20);
  EXPECT_GT(refused, 20);
  // The close must come while a run goes, on any machine. A soak run (1600
  // steps at dx = 0.025: 0.07 s of CPU in indentlab-batch here) can end
  // inside a fixed pump, so the last run is made 100 times longer (t_end =
  // 2000, X0 = 0.08 at the V entered) and the close comes once it has shown
  // a frame past step 0 (a wait for the frame, not a time).
  ASSERT_TRUE(w->scenePanel()->enter("motion.V", "0.00004")) << w->scenePanel()->lastError().toStdString();
  ASSERT_TRUE(w->scenePanel()->enter("time.t_end", "2000")) << w->scenePanel()->lastError().toStdString();
  if (w->controller().state() != RunState::Running) w->runOrPause();
  {
    QElapsedTimer c;
    c.start();
    while ((!w->shownFrame() || w->shownFrame()->step == 0) && c.elapsed() < 30000)
      QApplication::processEvents(QEventLoop::AllEvents, 10);
  }
  ASSERT_TRUE(w->shownFrame() && w->shownFrame()->step > 0) << "no frame of the last run in 30 s";
  ASSERT_EQ(w->controller().state(), RunState::Running);
  EXPECT_TRUE(w->close());
  EXPECT_GT(w->controller().stepsBegunAtCancel(), 0) << "the run was stopped while it ran";
  EXPECT_EQ(w->controller().stepsBegunAtJoin(), w->controller().stepsBegunAtCancel())
      << "steps begun after the cancel flag was set";
  w.reset();
  QApplication::processEvents();
  pump(100);
  EXPECT_LE(thread_count(), threads0) << "worker threads are joined";
}

TEST(Gui, FileMenuPaperFigureRunsTheBatch) {
  auto w = open_window(scene_from_preset("fig4"));
  QAction* act = w->findChild<QAction*>("paper_figure");
  ASSERT_NE(act, nullptr);
  QMenu* file = nullptr;
  for (QAction* m : w->menuBar()->actions())
    if (m->menu() && m->text().remove('&') == "File") file = m->menu();
  ASSERT_NE(file, nullptr);
  EXPECT_TRUE(file->actions().contains(act));
  // What the action starts once the figure and directory are chosen.
  const std::string dir = (indentlab::testing::scratch_dir_for_test("indentlab_test_gui") / "fig4").string();
  std::filesystem::remove_all(dir);
  bool done = false;
  int code = -1;
  QProcess* p =
      gui::start_paper_figure(w.get(), "fig4", QString::fromStdString(dir), false, INDENTLAB_BATCH_EXE);
  QObject::connect(p, &QProcess::finished, [&](int c, QProcess::ExitStatus) {
    done = true;
    code = c;
  });
  QElapsedTimer clock;
  clock.start();
  while (!done && clock.elapsed() < 60000)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  ASSERT_TRUE(done);
  EXPECT_EQ(code, 0);
  for (const char* f : {"fig4.png", "fig4.svg", "fig4.csv", "fig4.h5"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
}

} // namespace
