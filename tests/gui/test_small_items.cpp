// The window's smaller readouts and controls: the status bar's rate says
// what the user sees advance and the solver's capacity as such, in a box
// that holds it at any rate the solver reaches; counts take their plural;
// receivers are named Rx1, Rx2 (the arrivals keep P1, S1, R1)
// and can be removed; a run saved without a suffix gets ".h5" (Open lists *.h5);
// showing a frame relays out neither the window nor its status bar.

#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QStatusBar>

#include "gui_harness.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/readouts.hpp"
#include "indentlab/gui/teach_tools.hpp"
#include "indentlab/gui/trace_plot.hpp"
#include "indentlab/scene.hpp"
#include "support/scratch_dir.hpp"

namespace {

using indentlab::gui::testing::open_window;
using namespace indentlab;
using gui::RunState;

TEST(SmallItems, AdvanceRateIsTheStepsShownPerSecond) {
  // A paced run: 30 frames a second of 1 step each, shown for 3 s; the
  // solver's capacity plays no part.
  gui::AdvanceRate rate(1.0);
  EXPECT_EQ(rate.rate(), 0.0);
  for (int k = 0; k <= 90; ++k)
    rate.sample(k / 30.0, k);
  EXPECT_NEAR(rate.rate(), 30.0, 1e-9);
  // 4 steps a frame from then on: 120 steps/s over the last second.
  for (int k = 1; k <= 30; ++k)
    rate.sample(3.0 + k / 30.0, 90 + 4 * k);
  EXPECT_NEAR(rate.rate(), 120.0, 1e-9);
  rate.clear();
  EXPECT_EQ(rate.rate(), 0.0);
}

TEST(SmallItems, TheStatusBarSaysTheAdvanceAndTheCapacity) {
  QStatusBar bar;
  gui::StatusReadouts readouts(&bar);
  gui::StatusLine line{};
  line.state = QStringLiteral("running");
  line.total_steps = 200;
  line.t_end = 1;
  line.steps_per_second = 5310;
  line.cells_per_second = 21.2e6;
  line.advance_rate = 30;
  readouts.show(line);
  const QLabel* rate = bar.findChild<QLabel*>("rate_readout");
  EXPECT_EQ(rate->text().toStdString(), "advancing 30 steps/s; solver capacity 5310 steps/s");
  EXPECT_TRUE(rate->toolTip().contains(QStringLiteral("21.2 Mcell/s"))) << rate->toolTip().toStdString();
}

TEST(SmallItems, TheRateFitsItsBoxFromTheSlowestRunToTheFastest) {
  // The rate box keeps one width through a run (no relayout per frame), so
  // that width must hold the text at any rate shown: from a run not
  // advancing (0) to the fastest a step can go. fig2 on 19 x 19 points, near
  // the smallest grid the scene validator allows, steps about 1.7e5 times a
  // second on 2 loaded cores; 99 999 999 steps/s is 10 ns a step.
  QStatusBar bar;
  bar.resize(1800, 40);
  gui::StatusReadouts readouts(&bar);
  bar.show();
  const QLabel* rate = bar.findChild<QLabel*>("rate_readout");
  ASSERT_NE(rate, nullptr);
  gui::StatusLine line{};
  line.state = QStringLiteral("running");
  line.total_steps = 1000;
  line.t_end = 1;
  for (const double capacity : {0.0, 0.4, 30.0, 5310.0, 173000.0, 2.5e6, 99999999.0})
    for (const double advance : {0.0, 30.0, capacity}) {
      line.steps_per_second = capacity;
      line.cells_per_second = 361 * capacity;
      line.advance_rate = advance;
      readouts.show(line);
      QApplication::processEvents();
      const int text = QFontMetrics(rate->font()).horizontalAdvance(rate->text());
      EXPECT_LE(text, rate->parentWidget()->contentsRect().width()) << rate->text().toStdString();
      EXPECT_LE(text, rate->contentsRect().width()) << rate->text().toStdString();
    }
}

/// Counts the layout requests a widget receives (QEvent::LayoutRequest:
/// each one lays the widget's layout out again, and the window's after it).
class LayoutRequests : public QObject {
public:
  explicit LayoutRequests(QObject* watched) { watched->installEventFilter(this); }
  long count = 0;

protected:
  bool eventFilter(QObject*, QEvent* e) override {
    if (e->type() == QEvent::LayoutRequest) ++count;
    return false;
  }
};

TEST(SmallItems, ShowingAFrameRelaysOutNothing) {
  // The readouts that change with every frame (step, time, rates, the
  // edge's speed, the SI line while no units are chosen) keep their sizes:
  // scrubbing between two frames, once each has been shown, posts no layout
  // request to the window or its status bar.
  Scene s = scene_from_preset("fig2");
  s.grid.dx = 0.02;
  auto w = open_window(s);
  // Three budgets of 10 steps, each waited for until its last frame is
  // shown: the history holds the frames of steps 0, 10, 20 and 30 at least
  // (one budget of 30 gives as few as two on a loaded machine, the frames
  // of its passes replacing one another in the hand-off until the window
  // takes one).
  for (int k = 0; k < 3; ++k)
    ASSERT_TRUE(w->runSteps(10));
  QSlider* slider = w->timeSlider();
  const int last = slider->maximum();
  ASSERT_GE(last, 3);
  // Every event posted so far delivered (the layout requests of a text's
  // new width, and those their relayout posts in turn): how many layout
  // requests the window and its status bar received.
  LayoutRequests window(w.get()), bar(w->statusBar());
  const auto delivered = [&] {
    QCoreApplication::sendPostedEvents();
    QApplication::processEvents();
    return window.count + bar.count;
  };
  auto show = [&](int index) {
    slider->setValue(index);
    return delivered();
  };
  show(last / 2);
  show(last);
  // Settled: a round of delivering posted events that brings no new layout request.
  for (long seen = -1, round = 0;; ++round) {
    const long now = delivered();
    if (now == seen) break;
    ASSERT_LT(round, 100) << "the window keeps relaying itself out";
    seen = now;
  }
  window.count = bar.count = 0;
  for (int k = 0; k < 10; ++k)
    show(k % 2 ? last : last / 2);
  EXPECT_EQ(window.count, 0);
  EXPECT_EQ(bar.count, 0);
}

TEST(SmallItems, CountsTakeTheirPlural) {
  EXPECT_EQ(gui::count_noun(1, "thread", "threads").toStdString(), "1 thread");
  EXPECT_EQ(gui::count_noun(2, "thread", "threads").toStdString(), "2 threads");
  EXPECT_EQ(gui::count_noun(0, "case", "cases").toStdString(), "0 cases");
}

/// Waits (a condition, up to 10 s) until the run's scene has n receivers.
bool wait_for_receivers(gui::MainWindow& w, size_t n) {
  QElapsedTimer c;
  c.start();
  while (w.controller().scene().receivers.size() != n && c.elapsed() < 10000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  return w.controller().scene().receivers.size() == n;
}

std::vector<std::string> marker_labels(const gui::MainWindow& w) {
  std::vector<std::string> out;
  for (const auto& m : w.fieldView()->markers())
    out.push_back(m.label.toStdString());
  return out;
}

TEST(SmallItems, ReceiversAreNamedApartFromTheArrivalsAndCanBeRemoved) {
  auto w = open_window(scene_from_preset("fig2"));
  w->teachTools()->addReceiver(0.5, 0.3);
  ASSERT_TRUE(wait_for_receivers(*w, 1));
  w->teachTools()->addReceiver(-0.8, 0.2); // folded to x >= 0
  ASSERT_TRUE(wait_for_receivers(*w, 2));
  EXPECT_EQ(marker_labels(*w), (std::vector<std::string>{"Rx1", "Rx2"}));
  // The arrivals on the traces: P, S and R(ayleigh) with the receiver's number.
  std::vector<std::string> arrivals;
  for (const auto& m : w->teachTools()->tracePlot()->plot()->markers())
    arrivals.push_back(m.label.toStdString());
  EXPECT_NE(std::find(arrivals.begin(), arrivals.end(), "R1"), arrivals.end());
  const std::vector<std::string> receivers = marker_labels(*w);
  for (const auto& a : arrivals)
    EXPECT_EQ(std::find(receivers.begin(), receivers.end(), a), receivers.end())
        << a << " names both an arrival and a receiver";

  auto* list = w->findChild<QComboBox*>("receiver_list");
  auto* remove = w->findChild<QPushButton*>("remove_receiver");
  ASSERT_NE(list, nullptr);
  ASSERT_NE(remove, nullptr);
  ASSERT_EQ(list->count(), 2);
  list->setCurrentIndex(0);
  remove->click();
  ASSERT_TRUE(wait_for_receivers(*w, 1));
  EXPECT_DOUBLE_EQ(w->controller().scene().receivers[0].first, 0.8);
  EXPECT_DOUBLE_EQ(w->controller().scene().receivers[0].second, 0.2);
  EXPECT_EQ(marker_labels(*w), (std::vector<std::string>{"Rx1"}));
  ASSERT_EQ(list->count(), 1);
  remove->click();
  ASSERT_TRUE(wait_for_receivers(*w, 0));
  EXPECT_TRUE(w->fieldView()->markers().empty());
  EXPECT_FALSE(remove->isEnabled());
}

TEST(SmallItems, ARunSavedWithoutASuffixGetsH5) {
  Scene s = scene_from_preset("fig2");
  s.time.t_end = 0.05;
  validate(s);
  auto w = open_window(s);
  ASSERT_TRUE(w->runSteps(s.steps()));
  const std::string dir = indentlab::testing::scratch_dir_for_test("indentlab_test_small_items").string();
  ASSERT_TRUE(w->saveRun(QString::fromStdString(dir + "/lecture"))) << w->bannerText().toStdString();
  EXPECT_TRUE(std::filesystem::exists(dir + "/lecture.h5"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/lecture"));
  EXPECT_TRUE(w->openRun(QString::fromStdString(dir + "/lecture.h5"))) << w->bannerText().toStdString();
  // A suffix the user gave is kept.
  ASSERT_TRUE(w->saveRun(QString::fromStdString(dir + "/copy.hdf5")));
  EXPECT_TRUE(std::filesystem::exists(dir + "/copy.hdf5"));
}

} // namespace
