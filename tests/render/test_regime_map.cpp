// The regime map of a sweep: its reference curve, speed
// lines and regime boundaries come from the analytic references, checked
// here against analytic.hpp directly; the PNG is drawn offscreen.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "indentlab/analytic.hpp"
#include "indentlab/error.hpp"
#include "indentlab/ui/regime_map.hpp"

namespace fs = std::filesystem;
using namespace indentlab;
namespace c = indentlab::ui::chart;

namespace {

SweepRow row(long k, const std::string& v, double alpha, const std::string& regime) {
  SweepRow r;
  r.case_index = k;
  r.values = {v};
  r.contact_speed = alpha;
  r.regime = regime;
  r.status = "ok";
  return r;
}

const c::Series* series(const c::Panel& p, const std::string& label) {
  for (const auto& s : p.series)
    if (s.label.rfind(label, 0) == 0) return &s;
  return nullptr;
}

} // namespace

TEST(RegimeMap, OneAxisHasReferenceCurveSpeedLinesAndRegimeColours) {
  const SweepSpec spec =
      sweep_spec_from_json_text(R"({"set": {"material.kappa": 0.33, "punch.tan_theta": 0.12},
      "axes": {"motion.V": {"from": 0.02, "to": 0.2, "steps": 4}}})");
  std::vector<SweepRow> rows = {row(0, "0.02", 0.11, "sub-Rayleigh"), row(1, "0.08", 0.7, "transonic"),
                                row(2, "0.14", 1.1667, "supersonic"), row(3, "0.2", 1.6667, "supersonic")};
  rows[1].status = "failed";
  const c::Figure fig = ui::regime_map_figure(spec, rows);
  ASSERT_EQ(fig.panels.size(), 1u);
  const c::Panel& p = fig.panels[0];
  // x is alpha0 = V / tan(theta).
  ASSERT_EQ(p.scatter.size(), 2u); // the failed transonic row is not drawn
  EXPECT_NEAR(p.scatter[0].x[0], 0.02 / 0.12, 1e-12);
  EXPECT_NEAR(p.scatter[1].x[1], 0.2 / 0.12, 1e-12);
  const c::Series* r19 = series(p, "relation (19)");
  ASSERT_NE(r19, nullptr);
  int checked = 0;
  for (std::size_t k = 0; k < r19->x.size(); ++k)
    if (std::isfinite(r19->y[k])) {
      EXPECT_NEAR(r19->y[k], *analytic::wedge_alpha(0.33, 0.12, r19->x[k] * 0.12), 1e-9);
      ++checked;
    }
  EXPECT_GT(checked, 10);
  const c::Series* a0 = series(p, "alpha0");
  ASSERT_NE(a0, nullptr);
  for (std::size_t k = 0; k < a0->x.size(); ++k)
    if (std::isfinite(a0->y[k])) {
      EXPECT_GE(a0->x[k], 1.0);
      EXPECT_NEAR(a0->y[k], a0->x[k], 1e-12);
    }
  ASSERT_EQ(p.lines.size(), 3u);
  EXPECT_NEAR(p.lines[0].value, analytic::rayleigh_speed(0.33), 1e-12);
  EXPECT_NEAR(p.lines[1].value, std::sqrt(0.33), 1e-12);
  EXPECT_EQ(p.lines[2].value, 1.0);
  ASSERT_FALSE(fig.footnotes.empty());
  EXPECT_NE(fig.footnotes[0].find("1 failed"), std::string::npos);
}

TEST(RegimeMap, TwoAxesDrawTheAnalyticBoundaries) {
  const SweepSpec spec = sweep_spec_from_json_text(R"({"set": {"punch.tan_theta": 0.1},
      "axes": {"motion.V": [0.03, 0.12], "material.kappa": [0.2, 0.4]}})");
  std::vector<SweepRow> rows;
  for (long k = 0; k < 4; ++k) {
    SweepRow r = row(k, k < 2 ? "0.03" : "0.12", k < 2 ? 0.2 : 1.2, k < 2 ? "sub-Rayleigh" : "supersonic");
    r.values.push_back(k % 2 ? "0.4" : "0.2");
    rows.push_back(r);
  }
  const c::Figure fig = ui::regime_map_figure(spec, rows);
  const c::Panel& p = fig.panels[0];
  const c::Series* vr = series(p, "V = V_R");
  ASSERT_NE(vr, nullptr);
  ASSERT_GT(vr->x.size(), 10u);
  for (std::size_t k = 0; k < vr->x.size(); ++k)
    EXPECT_NEAR(vr->x[k], analytic::wedge_speed_limit(vr->y[k], 0.1) / 0.1, 1e-9);
  ASSERT_EQ(p.lines.size(), 1u);
  EXPECT_EQ(p.lines[0].orientation, c::RefLine::Vertical);
  EXPECT_EQ(p.lines[0].value, 1.0);
  EXPECT_THROW(ui::regime_map_figure(sweep_spec_from_json_text(R"({"axes": {"motion.V": [0.01, 0.02],
      "material.kappa": [0.3, 0.35], "punch.tan_theta": [0.1, 0.2]}})"),
                                     {}),
               InputError);
}

TEST(RegimeMap, WritesSvgAndPngFromTheTable) {
  const fs::path d = fs::path(INDENTLAB_RENDER_OUT_DIR) / "regime_map";
  fs::remove_all(d);
  fs::create_directories(d);
  const SweepSpec spec = sweep_spec_from_json_text(R"({"axes": {"motion.V": [0.02, 0.12]}})");
  write_sweep_csv((d / "results.csv").string(), sweep_columns(spec),
                  {row(0, "0.02", 0.114, "sub-Rayleigh"), row(1, "0.12", 1.2, "supersonic")});
  const auto files = ui::write_regime_map(spec, d.string(), "auto");
  ASSERT_EQ(files.size(), 2u);
  EXPECT_GT(fs::file_size(d / "regime_map.svg"), 1000u);
  EXPECT_GT(fs::file_size(d / "regime_map.png"), 1000u);
}

TEST(RegimeMap, TextAxisGroupsThePointsOfTheNumericAxis) {
  const SweepSpec spec =
      sweep_spec_from_json_text(R"({"axes": {"contact": ["smooth", "adhesive"], "motion.V": [0.02, 0.03]}})");
  std::vector<SweepRow> rows;
  for (long k = 0; k < 4; ++k) {
    SweepRow r = row(k, k < 2 ? "smooth" : "adhesive", 0.1 + 0.01 * static_cast<double>(k), "sub-Rayleigh");
    r.values.push_back(k % 2 ? "0.03" : "0.02");
    rows.push_back(r);
  }
  const c::Figure fig = ui::regime_map_figure(spec, rows);
  const c::Panel& p = fig.panels[0];
  ASSERT_EQ(p.scatter.size(), 2u);
  EXPECT_EQ(p.scatter[0].label, "contact = smooth");
  EXPECT_EQ(p.scatter[1].label, "contact = adhesive");
  EXPECT_NEAR(p.scatter[1].x[1], 0.03 / 0.1, 1e-12); // alpha0 of fig2's tan(theta) = 0.1
  EXPECT_NE(series(p, "relation (19)"), nullptr);
}

// regime_map_points (what a viewer hit-tests) gives every drawn point of the
// figure exactly once, with its case: x = alpha0 = V / tan(theta) of that
// case's own V (computed here), y = its alpha (one axis) or its second value.
TEST(RegimeMap, PointsAreWhereTheFigureDrawsThem) {
  auto drawn = [](const c::Figure& fig) {
    std::vector<std::pair<double, double>> xy;
    for (const auto& sc : fig.panels[0].scatter)
      for (std::size_t k = 0; k < sc.x.size(); ++k)
        xy.emplace_back(sc.x[k], sc.y[k]);
    std::sort(xy.begin(), xy.end());
    return xy;
  };
  auto listed = [](const std::vector<ui::RegimeMapPoint>& pts) {
    std::vector<std::pair<double, double>> xy;
    for (const auto& q : pts)
      xy.emplace_back(q.x, q.y);
    std::sort(xy.begin(), xy.end());
    return xy;
  };
  // One axis, a failed row not drawn.
  const SweepSpec one = sweep_spec_from_json_text(R"({"set": {"punch.tan_theta": 0.12},
      "axes": {"motion.V": [0.02, 0.08, 0.14]}})");
  std::vector<SweepRow> rows = {row(0, "0.02", 0.11, "sub-Rayleigh"), row(1, "0.08", 0.7, "transonic"),
                                row(2, "0.14", 1.1667, "supersonic")};
  rows[1].status = "failed";
  const auto p1 = ui::regime_map_points(one, rows);
  ASSERT_EQ(p1.size(), 2u);
  EXPECT_EQ(p1[0].case_index, 0);
  EXPECT_EQ(p1[1].case_index, 2);
  EXPECT_NEAR(p1[1].x, 0.14 / 0.12, 1e-12);
  EXPECT_EQ(p1[1].y, 1.1667);
  EXPECT_EQ(listed(p1), drawn(ui::regime_map_figure(one, rows)));
  // Two numeric axes: the plane.
  const SweepSpec two = sweep_spec_from_json_text(R"({"set": {"punch.tan_theta": 0.1},
      "axes": {"motion.V": [0.03, 0.12], "material.kappa": [0.2, 0.4]}})");
  rows.clear();
  for (long k = 0; k < 4; ++k) {
    SweepRow r = row(k, k < 2 ? "0.03" : "0.12", k < 2 ? 0.2 : 1.2, k < 2 ? "sub-Rayleigh" : "supersonic");
    r.values.push_back(k % 2 ? "0.4" : "0.2");
    rows.push_back(r);
  }
  const auto p2 = ui::regime_map_points(two, rows);
  ASSERT_EQ(p2.size(), 4u);
  EXPECT_EQ(p2[3].case_index, 3);
  EXPECT_NEAR(p2[3].x, 1.2, 1e-12);
  EXPECT_EQ(p2[3].y, 0.4);
  EXPECT_EQ(listed(p2), drawn(ui::regime_map_figure(two, rows)));
  // A text axis groups the numeric one.
  const SweepSpec grouped =
      sweep_spec_from_json_text(R"({"axes": {"contact": ["smooth", "adhesive"], "motion.V": [0.02, 0.03]}})");
  rows.clear();
  for (long k = 0; k < 4; ++k) {
    SweepRow r = row(k, k < 2 ? "smooth" : "adhesive", 0.1 + 0.01 * static_cast<double>(k), "sub-Rayleigh");
    r.values.push_back(k % 2 ? "0.03" : "0.02");
    rows.push_back(r);
  }
  const auto p3 = ui::regime_map_points(grouped, rows);
  ASSERT_EQ(p3.size(), 4u);
  EXPECT_NEAR(p3[1].x, 0.03 / 0.1, 1e-12);
  EXPECT_EQ(listed(p3), drawn(ui::regime_map_figure(grouped, rows)));
}
