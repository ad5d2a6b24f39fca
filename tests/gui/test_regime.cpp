// GUI tests of the Regime tab, under Xvfb:
//  - a small sweep run from the tab's controls completes while the main view
//    keeps stepping, and its rows equal those indentlab-sweep (a separate
//    process: the CLI) computes from the SPEC file the tab saved; a click on
//    a point opens that case in the main view with the CLI row's grid step;
//  - Cancel stops the case in progress at a step (its row never appears;
//    the main view steps meanwhile),
//    keeps the finished rows, and the engine's table holds no duplicate;
//  - Load of a sweep directory written by indentlab-sweep shows its rows as
//    points at (V / tan(theta), kappa), computed here from the table, and a
//    click on one sets the main scene to that case's values;
//  - Continue after a load runs only the missing cases.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>

#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QSurfaceFormat>

#include "gui_harness.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/gui/regime_tab.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/sweep.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace indentlab;
using gui::MainWindow;
using gui::RegimeTab;
using gui::SweepState;

using gui::testing::pump;

/// The main window at 1500 x 950 with the Regime tab raised.
std::unique_ptr<MainWindow> open_window(const Scene& scene) {
  auto w = gui::testing::open_window(scene, 1500, 950);
  w->regimeTab()->dock()->raise();
  pump(50);
  return w;
}

/// fig2 on a coarse grid, short, single-threaded (bitwise the same in any process).
Scene small_fig2() {
  Scene s = scene_from_preset("fig2");
  s.grid.dx = 0.04;
  s.grid.width = 1.2;
  s.grid.depth = 1.0;
  s.time.t_end = 0.4;
  s.boundary.far = FarBoundary::Fixed; // no reflection returns before t = 2 depth = 2
  s.scheme.threads = 1;
  s.output.snapshot_interval = 0;
  return s;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = indentlab::testing::scratch_dir_for_test("indentlab_test_regime") / name;
  fs::remove_all(d);
  return d;
}

int run_cli(const std::string& args) {
  const std::string cmd = std::string(INDENTLAB_SWEEP_EXE) + " " + args + " --quiet";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::vector<SweepRow> table(const fs::path& dir) {
  const SweepSpec spec = sweep_spec_from_file((dir / "sweep.json").string());
  return read_sweep_csv((dir / "results.csv").string(), sweep_columns(spec));
}

/// Every column but wall_seconds.
void expect_same_rows(const std::vector<SweepRow>& a, const std::vector<SweepRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    SCOPED_TRACE("row " + std::to_string(k));
    EXPECT_EQ(a[k].case_index, b[k].case_index);
    EXPECT_EQ(a[k].values, b[k].values);
    EXPECT_EQ(a[k].contact_speed, b[k].contact_speed);
    EXPECT_EQ(a[k].contact_speed_reference, b[k].contact_speed_reference);
    EXPECT_EQ(a[k].contact_speed_error, b[k].contact_speed_error);
    EXPECT_EQ(a[k].regime, b[k].regime);
    EXPECT_EQ(a[k].load, b[k].load);
    EXPECT_EQ(a[k].dx, b[k].dx);
    EXPECT_EQ(a[k].steps, b[k].steps);
    EXPECT_EQ(a[k].status, b[k].status);
    EXPECT_EQ(a[k].message, b[k].message);
  }
}

/// The dots drawn: points of the series with a point radius, except the ring
/// of the opened case.
std::vector<QPointF> dots(gui::Plot* plot) {
  std::vector<QPointF> out;
  for (gui::PlotSeries* s : plot->series())
    if (s->pointRadius() > 0 && s->name() != "open in the main view")
      for (const QPointF& q : s->points())
        out.push_back(q);
  return out;
}

void click(gui::Plot* plot, const QPointF& at) {
  QMouseEvent press(QEvent::MouseButtonPress, at, plot->mapToGlobal(at), Qt::LeftButton, Qt::LeftButton,
                    Qt::NoModifier);
  QApplication::sendEvent(plot, &press);
  pump(50);
}

const SweepRow* row_of(const std::vector<SweepRow>& rows, long k) {
  for (const auto& r : rows)
    if (r.case_index == k) return &r;
  return nullptr;
}

} // namespace

TEST(Regime, SweepFromTheTabEqualsTheCliAndAClickOpensACase) {
  auto w = open_window(small_fig2());
  RegimeTab* tab = w->regimeTab();
  tab->keyBox(0)->setCurrentText("motion.V");
  tab->fromEdit(0)->setText("0.02"); // alpha0 = 0.2, 0.8, 1.4: the three regimes
  tab->toEdit(0)->setText("0.14");
  tab->stepsBox(0)->setValue(3);
  tab->secondAxisBox()->setChecked(false);
  tab->accuracyBox()->setChecked(true);
  tab->accuracyValue()->setValue(0.02);
  tab->jobsBox()->setValue(2);
  tab->runButton()->click();
  ASSERT_TRUE(tab->controller().active()) << tab->statusText().toStdString();
  // The main view runs while the sweep does.
  ASSERT_TRUE(w->runSteps(5));
  ASSERT_TRUE(tab->waitUntilDone(100000));
  ASSERT_EQ(tab->controller().state(), SweepState::Finished) << tab->statusText().toStdString();
  ASSERT_EQ(tab->rows().size(), 3u);
  std::set<std::string> regimes;
  for (const auto& r : tab->rows()) {
    EXPECT_EQ(r.status, "ok") << r.message;
    regimes.insert(r.regime);
  }
  EXPECT_EQ(regimes.size(), 3u); // sub-Rayleigh, transonic, supersonic
  EXPECT_EQ(dots(tab->plot()).size(), 3u);

  // The independent path: indentlab-sweep on the SPEC the tab saved.
  const fs::path saved = fresh_dir("saved"), cli = fresh_dir("cli");
  ASSERT_TRUE(tab->save(QString::fromStdString(saved.string()))) << tab->statusText().toStdString();
  ASSERT_EQ(run_cli((saved / "sweep.json").string() + " --out " + cli.string() + " --jobs 1"), 0);
  const auto mine = table(saved), theirs = table(cli);
  expect_same_rows(mine, theirs);
  // The saved directory is one indentlab-sweep accepts as its own: --resume
  // finds every case done (exit 0, nothing rerun: the table is unchanged).
  ASSERT_EQ(run_cli((saved / "sweep.json").string() + " --out " + saved.string() + " --resume"), 0);
  expect_same_rows(table(saved), mine);

  // A click on the supersonic point opens case 2 with the CLI's grid step.
  const SweepRow* r2 = row_of(theirs, 2);
  ASSERT_NE(r2, nullptr);
  const QPointF at = tab->plot()->toWidget(QPointF(0.14 / 0.1, *r2->contact_speed));
  click(tab->plot(), at + QPointF(3, -2));
  const Scene& opened = w->controller().scene();
  EXPECT_EQ(opened.motion.V, 0.14);
  EXPECT_NEAR(opened.grid.dx, *r2->dx, 1e-9 * *r2->dx); // the CSV keeps 10 digits
  EXPECT_EQ(opened.punch.tan_theta, 0.1);
  // Far from every point: nothing opens.
  click(tab->plot(), tab->plot()->dataRect().topLeft() + QPointF(2, 2));
  EXPECT_EQ(w->controller().scene().motion.V, 0.14);
}

TEST(Regime, CancelKeepsTheFinishedRowsAndStopsTheCaseInProgress) {
  auto w = open_window(small_fig2());
  RegimeTab* tab = w->regimeTab();
  // Case 0 is short (200 steps); case 1 (6000 steps over 75 000 nodes)
  // takes far longer than the cancel below.
  const std::string spec_text = R"({"base": )" + scene_to_json_text(small_fig2()) + R"(,
      "set": {"grid.dx": 0.004, "motion.V": 0.008}, "axes": {"time.t_end": [0.4, 12]}})";
  ASSERT_TRUE(tab->runSpec(sweep_spec_from_json_text(spec_text)));
  QElapsedTimer c;
  c.start();
  while (tab->rows().empty() && c.elapsed() < 60000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  ASSERT_EQ(tab->rows().size(), 1u);
  // The point is drawn while the sweep still runs.
  EXPECT_TRUE(tab->controller().active());
  EXPECT_EQ(dots(tab->plot()).size(), 1u);
  // The main view steps its own run meanwhile.
  ASSERT_TRUE(w->runSteps(5));
  EXPECT_TRUE(tab->controller().active());
  tab->cancelButton()->click();
  EXPECT_EQ(tab->controller().state(), SweepState::Cancelling);
  ASSERT_TRUE(tab->waitUntilDone(60000));
  EXPECT_EQ(tab->controller().state(), SweepState::Cancelled);
  ASSERT_EQ(tab->rows().size(), 1u);
  EXPECT_EQ(tab->rows()[0].case_index, 0);
  EXPECT_EQ(tab->rows()[0].status, "ok");
  // The engine's own table: the finished case once, the cancelled one absent.
  const fs::path work(tab->workingDirectory().toStdString());
  const SweepSpec spec = *tab->spec();
  const auto engine = read_sweep_csv((work / "results.csv").string(), sweep_columns(spec));
  ASSERT_EQ(engine.size(), 1u);
  EXPECT_EQ(engine[0].case_index, 0);
  // Saved, the table holds that row once.
  const fs::path saved = fresh_dir("cancelled");
  ASSERT_TRUE(tab->save(QString::fromStdString(saved.string())));
  const auto rows = table(saved);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].case_index, 0);
  EXPECT_TRUE(tab->runButton()->isEnabled());
}

TEST(Regime, LoadShowsTheRowsOfASavedSweepAndAClickSetsTheScene) {
  // A two-axis sweep written by indentlab-sweep.
  const fs::path dir = fresh_dir("loaded");
  fs::create_directories(dir);
  const fs::path spec_file = dir / "spec.json";
  {
    std::ofstream f(spec_file);
    f << R"({"name": "two-axes", "base": )" << scene_to_json_text(small_fig2())
      << R"(, "axes": {"motion.V": [0.02, 0.14], "material.kappa": [0.25, 0.35]}})";
  }
  const fs::path out = dir / "out";
  ASSERT_EQ(run_cli(spec_file.string() + " --out " + out.string() + " --jobs 2"), 0);
  const auto rows = table(out);
  ASSERT_EQ(rows.size(), 4u);

  auto w = open_window(small_fig2());
  RegimeTab* tab = w->regimeTab();
  ASSERT_TRUE(tab->load(QString::fromStdString(out.string()))) << tab->statusText().toStdString();
  expect_same_rows(tab->rows(), rows);
  EXPECT_TRUE(tab->secondAxisBox()->isChecked());
  EXPECT_EQ(tab->keyBox(1)->currentText(), "material.kappa");
  // The map: one dot per case at (alpha0 = V / tan(theta), kappa) of its row.
  std::vector<QPointF> expected;
  for (const auto& r : rows)
    expected.emplace_back(std::stod(r.values[0]) / 0.1, std::stod(r.values[1]));
  auto less = [](const QPointF& a, const QPointF& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  std::vector<QPointF> drawn = dots(tab->plot());
  std::sort(expected.begin(), expected.end(), less);
  std::sort(drawn.begin(), drawn.end(), less);
  ASSERT_EQ(drawn.size(), expected.size());
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    EXPECT_NEAR(drawn[k].x(), expected[k].x(), 1e-12);
    EXPECT_NEAR(drawn[k].y(), expected[k].y(), 1e-12);
  }
  // The analytic boundaries over it: V = V_R (a curve) and V = c1 tan(theta).
  bool vr = false;
  for (gui::PlotSeries* s : tab->plot()->series())
    vr = vr || s->name().startsWith("V = V_R");
  EXPECT_TRUE(vr);
  ASSERT_EQ(tab->plot()->markers().size(), 1u);
  EXPECT_EQ(tab->plot()->markers()[0].x, 1.0);

  // Click case 1 (V = 0.02, kappa = 0.35).
  const SweepRow* r1 = row_of(rows, 1);
  ASSERT_NE(r1, nullptr);
  ASSERT_EQ(r1->values, (std::vector<std::string>{"0.02", "0.35"}));
  click(tab->plot(), tab->plot()->toWidget(QPointF(0.2, 0.35)));
  const Scene& s = w->controller().scene();
  EXPECT_EQ(s.motion.V, 0.02);
  EXPECT_EQ(s.material.kappa, 0.35);
  EXPECT_EQ(s.grid.dx, *r1->dx);
  EXPECT_EQ(s.time.t_end, 0.4);
  // A missing directory is refused with the reason, the sweep kept.
  EXPECT_FALSE(tab->load(QString::fromStdString((dir / "nothing").string())));
  EXPECT_TRUE(tab->statusText().startsWith("Cannot load the sweep")) << tab->statusText().toStdString();
  EXPECT_EQ(tab->rows().size(), 4u);
}

// Continue after a load runs only the cases without a row (the engine's
// started.log lists what it ran) and completes the table as the CLI has it.
TEST(Regime, ContinueRunsOnlyTheMissingCases) {
  const fs::path dir = fresh_dir("continue");
  fs::create_directories(dir);
  const fs::path spec_file = dir / "spec.json";
  {
    std::ofstream f(spec_file);
    f << R"({"base": )" << scene_to_json_text(small_fig2())
      << R"(, "axes": {"motion.V": {"from": 0.01, "to": 0.04, "steps": 4}}})";
  }
  const fs::path full = dir / "full";
  ASSERT_EQ(run_cli(spec_file.string() + " --out " + full.string() + " --jobs 2"), 0);
  const auto rows = table(full);
  ASSERT_EQ(rows.size(), 4u);
  // A sweep that stopped after cases 0 and 2.
  const fs::path part = dir / "part";
  fs::create_directories(part);
  fs::copy_file(full / "sweep.json", part / "sweep.json");
  const SweepSpec spec = sweep_spec_from_file((part / "sweep.json").string());
  write_sweep_csv((part / "results.csv").string(), sweep_columns(spec), {rows[0], rows[2]});

  auto w = open_window(small_fig2());
  RegimeTab* tab = w->regimeTab();
  ASSERT_TRUE(tab->load(QString::fromStdString(part.string())));
  ASSERT_EQ(tab->rows().size(), 2u);
  ASSERT_TRUE(tab->continueSweep());
  ASSERT_TRUE(tab->waitUntilDone(60000));
  EXPECT_EQ(tab->controller().state(), SweepState::Finished) << tab->statusText().toStdString();
  // Compared as written (the table keeps 10 digits).
  const fs::path saved = dir / "saved";
  ASSERT_TRUE(tab->save(QString::fromStdString(saved.string())));
  expect_same_rows(table(saved), rows);
  std::ifstream log(fs::path(tab->workingDirectory().toStdString()) / "started.log");
  std::vector<std::string> started;
  for (std::string line; std::getline(log, line);)
    started.push_back(line);
  std::sort(started.begin(), started.end());
  EXPECT_EQ(started, (std::vector<std::string>{"case 1", "case 3"}));
  EXPECT_EQ(dots(tab->plot()).size(), 4u);
}

TEST(Regime, RefusesWhatCannotVaryBeforeAnyCase) {
  // fig6 presses at constant acceleration: motion.V is not read, six "cases"
  // would be one run six times. Refused with indentlab-sweep's message
  // (tests/test_sweep.cpp, SweepSpec.BinaryRefusesAnUnreadKeyBeforeAnyCase),
  // before any case runs.
  Scene fig6 = small_fig2();
  fig6.name = "fig6";
  fig6.motion.kind = MotionKind::Acceleration;
  fig6.motion.a = 0.08;
  auto w = open_window(fig6);
  RegimeTab* tab = w->regimeTab();
  tab->secondAxisBox()->setChecked(false);
  tab->accuracyBox()->setChecked(false);
  tab->keyBox(0)->setCurrentText("motion.V");
  tab->fromEdit(0)->setText("0.01");
  tab->toEdit(0)->setText("0.2");
  tab->stepsBox(0)->setValue(6);
  tab->runButton()->click();
  EXPECT_FALSE(tab->controller().active());
  EXPECT_TRUE(tab->rows().empty());
  const std::string status = tab->statusText().toStdString();
  EXPECT_NE(status.find("axes.motion.V: the base scene (fig6) does not read it: motion.V is not read by "
                        "motion.kind = acceleration (it reads motion.a)"),
            std::string::npos)
      << status;
  // One value: refused too.
  tab->keyBox(0)->setCurrentText("motion.a");
  tab->fromEdit(0)->setText("0.08");
  tab->toEdit(0)->setText("0.08");
  tab->stepsBox(0)->setValue(1);
  tab->runButton()->click();
  EXPECT_FALSE(tab->controller().active());
  EXPECT_NE(tab->statusText().indexOf("axes.motion.a has one value (0.08)"), -1)
      << tab->statusText().toStdString();
}

TEST(Regime, AnOpenedCaseIsNotTakenAsTheNextBase) {
  // After a dot is opened the main view shows that case; the next sweep would
  // silently take it as its base. The tab names the base, refuses while the
  // view shows the opened case, and takes the scene once it is changed.
  auto w = open_window(small_fig2());
  RegimeTab* tab = w->regimeTab();
  EXPECT_NE(tab->baseLabel()->text().indexOf("the scene in the main view, fig2"), -1)
      << tab->baseLabel()->text().toStdString();
  tab->secondAxisBox()->setChecked(false);
  tab->accuracyBox()->setChecked(false);
  tab->keyBox(0)->setCurrentText("motion.V");
  tab->fromEdit(0)->setText("0.02");
  tab->toEdit(0)->setText("0.05");
  tab->stepsBox(0)->setValue(2);
  tab->jobsBox()->setValue(1);
  tab->runButton()->click();
  ASSERT_TRUE(tab->waitUntilDone(100000));
  ASSERT_EQ(tab->rows().size(), 2u);
  ASSERT_TRUE(tab->openCase(1));
  EXPECT_EQ(w->controller().scene().motion.V, 0.05);
  EXPECT_NE(tab->baseLabel()->text().indexOf("case 1 of the last sweep (motion.V = 0.05)"), -1)
      << tab->baseLabel()->text().toStdString();
  tab->runButton()->click();
  EXPECT_FALSE(tab->controller().active());
  EXPECT_NE(tab->statusText().indexOf("Not started: the main view shows case 1 of the last sweep"), -1)
      << tab->statusText().toStdString();
  ASSERT_EQ(tab->rows().size(), 2u) << "the last sweep's table is kept";
  // Changed in the Parameters panel: a scene of the user's choosing, taken as the base.
  ASSERT_TRUE(w->scenePanel()->enter("punch.theta_deg", "8"));
  EXPECT_EQ(tab->baseLabel()->text().indexOf("case 1"), -1) << tab->baseLabel()->text().toStdString();
  const SweepSpec spec = tab->specFromControls();
  EXPECT_NEAR(spec.base.punch.tan_theta, std::tan(8 * M_PI / 180), 1e-12);
  EXPECT_EQ(spec.base.motion.V, 0.05);
}

TEST(Regime, StatusLineElidesALongPathAndHoldsItWholeInItsTooltip) {
  // A status naming a path far wider than the tab: one line, elided in the
  // middle, the whole text in its tooltip; neither the label nor the tab asks
  // for more room than with a short status, so the tab's scroll area does
  // not scroll sideways and the window keeps its size.
  auto w = open_window(small_fig2());
  RegimeTab* tab = w->regimeTab();
  auto* label = tab->findChild<QLabel*>("regime_status");
  ASSERT_NE(label, nullptr);
  auto* scroll = qobject_cast<QScrollArea*>(tab->dock()->widget());
  ASSERT_NE(scroll, nullptr);
  ASSERT_FALSE(tab->load(QStringLiteral("/nonexistent")));
  QApplication::processEvents(); // the layout requests posted by the text
  const QSize hint = label->sizeHint(), least = label->minimumSizeHint(), tab_least = tab->minimumSizeHint();
  const QSize window = w->size();
  const int height = label->height();

  QString path = QStringLiteral("/nonexistent");
  for (int k = 0; k < 30; ++k)
    path += QStringLiteral("/a-rather-long-folder-name-%1").arg(k);
  ASSERT_FALSE(tab->load(path));
  QApplication::processEvents();
  const QString whole = tab->statusText();
  ASSERT_TRUE(whole.startsWith("Cannot load the sweep")) << whole.toStdString();
  EXPECT_NE(whole.indexOf(path), -1) << whole.toStdString();
  EXPECT_EQ(label->toolTip(), whole);
  EXPECT_EQ(label->sizeHint(), hint);
  EXPECT_EQ(label->minimumSizeHint(), least);
  EXPECT_EQ(tab->minimumSizeHint(), tab_least);
  EXPECT_EQ(label->height(), height);
  EXPECT_EQ(w->size(), window);
  EXPECT_FALSE(scroll->horizontalScrollBar()->isVisible());
  // Shown: the start and the end of the whole text about one ellipsis, in the label's width.
  const QString shown = label->text();
  const qsizetype dots = shown.indexOf(QChar(0x2026));
  ASSERT_GT(dots, 0) << shown.toStdString();
  EXPECT_TRUE(whole.startsWith(shown.left(dots))) << shown.toStdString();
  EXPECT_TRUE(whole.endsWith(shown.mid(dots + 1))) << shown.toStdString();
  EXPECT_GT(shown.size() - 1, 20) << "the label shows next to nothing: " << shown.toStdString();
  EXPECT_LE(label->fontMetrics().horizontalAdvance(shown), label->contentsRect().width());
}
