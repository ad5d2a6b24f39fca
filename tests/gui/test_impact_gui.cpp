// The GUI of an impact, under Xvfb:
//  - the motion panel's impact fields (M, V0, F) and its table editor
//    round-trip to the scene the run uses, and refuse what the scene refuses;
//  - a run of the impact_cylinder preset says "separated" in the status bar
//    at the time the batch runner's summary gives as contact_time (an
//    independent run of indentlab-batch), with its rebound speed;
//  - the p(t) and P(t) plots hold exactly the batch run file's /series/p and
//    /series/P (against /series/t and /series/t_P), and X0(p) = sqrt(p/b);
//  - the regime gauge goes supersonic -> transonic -> sub-Rayleigh, the
//    supersonic readings ending near t* = V0 / (4 b c1^2) (docs/impact.md).

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QStackedWidget>
#include <QSurfaceFormat>
#include <QTableWidget>

#include "indentlab/diagnostics.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/plots.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "indentlab/gui/speed_gauge.hpp"
#include "indentlab/output.hpp"
#include "indentlab/scene.hpp"

#include "gui_harness.hpp"
#include "support/scratch_dir.hpp"

namespace {

using indentlab::gui::testing::open_window;
using indentlab::gui::testing::pump;

using namespace indentlab;
using gui::MainWindow;

std::string temp_path(const std::string& name) {
  return (indentlab::testing::scratch_dir_for_test("indentlab_impact_gui") / name).string();
}

/// indentlab-batch on a preset: the run file and the summary.
struct BatchRun {
  RunFile file;
  nlohmann::json summary;
};
BatchRun run_batch(const std::string& preset) {
  const std::string h5 = temp_path(preset + ".h5"), js = temp_path(preset + ".json");
  const std::string cmd = std::string(INDENTLAB_BATCH_EXE) + " --preset " + preset + " --output " + h5 +
                          " --summary " + js + " --quiet";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  BatchRun r;
  r.file = read_run_file(h5);
  std::ifstream in(js);
  in >> r.summary;
  std::filesystem::remove(h5);
  std::filesystem::remove(js);
  std::filesystem::remove(h5.substr(0, h5.size() - 3) + ".xdmf");
  return r;
}

TEST(ImpactGui, PanelFieldsRoundTripToTheScene) {
  const Scene scene = scene_from_preset("impact_cylinder");
  auto w = open_window(scene, 1400, 900);
  gui::ScenePanel* panel = w->scenePanel();
  // Loaded from the scene.
  ASSERT_NE(panel->field("motion.mass"), nullptr);
  EXPECT_EQ(panel->field("motion.mass")->text(), "0.2");
  EXPECT_EQ(panel->field("motion.V0")->text(), "0.1");
  EXPECT_EQ(panel->field("motion.force")->text(), "0");
  EXPECT_TRUE(panel->field("motion.mass")->isVisible()) << "the impact page is shown";
  // Entered: into the panel's scene and the run's.
  ASSERT_TRUE(panel->enter("motion.mass", "0.35")) << panel->lastError().toStdString();
  ASSERT_TRUE(panel->enter("motion.V0", "0.08"));
  ASSERT_TRUE(panel->enter("motion.force", "0.004"));
  for (const Scene* s : {&panel->scene(), &w->controller().scene()}) {
    EXPECT_EQ(s->motion.kind, MotionKind::Impact);
    EXPECT_DOUBLE_EQ(s->motion.mass, 0.35);
    EXPECT_DOUBLE_EQ(s->motion.V0, 0.08);
    EXPECT_DOUBLE_EQ(s->motion.force, 0.004);
  }
  // Refused at the field, naming the key; the scene keeps its value.
  EXPECT_FALSE(panel->enter("motion.mass", "-1"));
  EXPECT_NE(panel->lastError().indexOf("motion.mass"), -1) << panel->lastError().toStdString();
  EXPECT_FALSE(panel->enter("motion.V0", "3"));
  EXPECT_DOUBLE_EQ(panel->scene().motion.mass, 0.35);
  EXPECT_DOUBLE_EQ(panel->scene().motion.V0, 0.08);

  // The table editor: a load-unload table, loaded, edited, applied.
  const Scene unload = scene_from_preset("unload_wedge");
  w->setScene(unload);
  QTableWidget* table = panel->motionTable();
  EXPECT_TRUE(table->isVisible());
  ASSERT_EQ(table->rowCount(), static_cast<int>(unload.motion.points.size()));
  for (int r = 0; r < table->rowCount(); ++r) {
    EXPECT_DOUBLE_EQ(table->item(r, 0)->text().toDouble(),
                     unload.motion.points[static_cast<size_t>(r)].first);
    EXPECT_DOUBLE_EQ(table->item(r, 1)->text().toDouble(),
                     unload.motion.points[static_cast<size_t>(r)].second);
  }
  const double te = unload.time.t_end;
  const PointTable mine = {{0, 0}, {0.3, 0.015}, {0.7, 0.004}, {te, 0}};
  ASSERT_TRUE(panel->enterTable(mine)) << panel->lastError().toStdString();
  EXPECT_EQ(panel->scene().motion.points, mine);
  EXPECT_EQ(w->controller().scene().motion.points, mine);
  // A table that does not start at (0, 0) is refused; the scene keeps the last one.
  EXPECT_FALSE(panel->enterTable({{0.1, 0}, {te, 0.01}}));
  EXPECT_NE(panel->lastError().indexOf("motion.points"), -1) << panel->lastError().toStdString();
  EXPECT_EQ(panel->scene().motion.points, mine);
  EXPECT_EQ(table->rowCount(), 2) << "a refused table stays in the editor to be corrected";
}

TEST(ImpactGui, SeparationStatusAndPunchPlotsAgreeWithTheBatchRun) {
  const Scene scene = scene_from_preset("impact_cylinder");
  const BatchRun batch = run_batch("impact_cylinder");
  ASSERT_TRUE(batch.summary["contact_time"].is_number()) << batch.summary.dump();
  const double contact_time = batch.summary["contact_time"].get<double>();
  const double rebound = batch.summary["rebound_speed"].get<double>();
  ASSERT_GT(contact_time, 0.5);
  ASSERT_LT(contact_time, scene.time.t_end);

  auto w = open_window(scene, 1400, 900);
  w->controller().setPaced(false);
  gui::PlotPanel* plots = w->plots();
  EXPECT_TRUE(plots->punchPlotsShown());
  const double dt = scene.dt(), t_star = scene.motion.V0 / (4 * scene.punch.b);
  struct Reading {
    double t;
    Regime regime;
  };
  std::vector<Reading> readings;
  bool in_contact_seen = false, separated_early = false;
  while (w->shownFrame() == nullptr || w->shownFrame()->step < scene.steps()) {
    ASSERT_TRUE(w->runSteps(4));
    const double t = w->shownFrame()->t;
    if (auto a = w->speedGauge()->speed()) readings.push_back({t, w->speedGauge()->regime()});
    const QString status = w->contactStatusText();
    if (t < contact_time - 2 * dt) {
      in_contact_seen = in_contact_seen || status == "punch in contact";
      separated_early = separated_early || status.contains("separated");
    }
  }
  EXPECT_TRUE(in_contact_seen);
  EXPECT_FALSE(separated_early);

  // The separation: at the summary's contact_time, with its rebound speed.
  const auto& changes = plots->punchHistory().changes();
  ASSERT_GE(changes.size(), 2u);
  EXPECT_TRUE(changes[0].touching);
  EXPECT_FALSE(changes[1].touching);
  EXPECT_NEAR(changes[1].t, contact_time, 1e-12);
  ASSERT_TRUE(changes[1].speed.has_value());
  EXPECT_NEAR(-*changes[1].speed, rebound, 1e-9 * std::max(1.0, rebound));
  const QString expected = QStringLiteral("punch separated at t = %1").arg(contact_time, 0, 'f', 4);
  EXPECT_TRUE(w->contactStatusText().startsWith(expected)) << w->contactStatusText().toStdString();
  EXPECT_NE(w->contactStatusText().indexOf(QStringLiteral("rebound %1").arg(rebound, 0, 'f', 4)), -1)
      << w->contactStatusText().toStdString();

  // The p(t) and P(t) plots: the run file's series, sample for sample.
  const RunFile& f = batch.file;
  ASSERT_EQ(f.t_P.size(), f.t.size());
  const gui::PlotSeries* pen = plots->penetrationSeries();
  const gui::PlotSeries* load = plots->loadSeries();
  ASSERT_EQ(static_cast<size_t>(pen->count()), f.t.size());
  ASSERT_EQ(static_cast<size_t>(load->count()), f.t.size());
  double pmax = 0, Pmax = 0;
  for (size_t k = 0; k < f.t.size(); ++k) {
    pmax = std::max(pmax, std::abs(f.p[k]));
    Pmax = std::max(Pmax, std::abs(f.P[k]));
  }
  for (size_t k = 0; k < f.t.size(); ++k) {
    const auto q = static_cast<qsizetype>(k);
    EXPECT_NEAR(pen->at(q).x(), f.t[k], 1e-12) << k;
    EXPECT_NEAR(pen->at(q).y(), f.p[k], 1e-12 * pmax) << k;
    EXPECT_NEAR(load->at(q).x(), f.t_P[k], 1e-12) << k;
    EXPECT_NEAR(load->at(q).y(), f.P[k], 1e-12 * Pmax) << k;
  }
  // X0 of the actual penetration: the parabola's sqrt(p / b).
  const gui::PlotSeries* geo = plots->edgeGeometricSeries();
  ASSERT_EQ(static_cast<size_t>(geo->count()), f.t.size());
  for (size_t k = 0; k < f.t.size(); ++k) {
    const double X0 = f.p[k] > 0 ? std::sqrt(f.p[k] / scene.punch.b) : 0.0;
    EXPECT_NEAR(geo->at(static_cast<qsizetype>(k)).y(), X0, 1e-9) << k;
  }

  // The gauge through the three regimes, in order.
  auto first = [&](auto pred) {
    for (const auto& r : readings)
      if (pred(r.regime)) return r.t;
    return std::numeric_limits<double>::infinity();
  };
  const double t_super = first([](Regime r) { return r == Regime::Supersonic; });
  const double t_trans = first([](Regime r) {
    return r == Regime::TransonicShearDilatational || r == Regime::TransonicRayleighShear;
  });
  const double t_sub = first([](Regime r) { return r == Regime::SubRayleigh; });
  ASSERT_TRUE(std::isfinite(t_super) && std::isfinite(t_trans) && std::isfinite(t_sub))
      << t_super << " " << t_trans << " " << t_sub;
  EXPECT_LT(t_super, t_trans);
  EXPECT_LT(t_trans, t_sub);
  EXPECT_GT(t_sub, t_star);
  // The readings are the speed of a window of half-width 0.05 that ends at
  // the frame: supersonic ones end within two windows after t*.
  for (const auto& r : readings)
    if (r.regime == Regime::Supersonic) {
      EXPECT_LT(r.t, t_star + 0.2) << r.t;
    }
}

} // namespace
