// The parameter panel with physical units (scene_panel.hpp, unit_input.hpp):
// with a material chosen, a field shows its SI value beside the program's
// value and takes a value with a unit; without one, a unit is refused. The
// expected values are worked by hand from docs/units.md (steel: c1 = 5900
// m/s; d = 10 mm, so one d/c1 is 1.695 us).

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QSurfaceFormat>

#include <cstdlib>
#include <cstring>
#include <string>

#include "gui_harness.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "indentlab/units.hpp"
#include "support/scratch_dir.hpp"

using indentlab::Scene;
using indentlab::scene_from_preset;
using indentlab::UnitScale;
using indentlab::gui::ScenePanel;

namespace {

QString si_text(const ScenePanel& panel, const QString& key) {
  const auto* label = panel.findChild<QLabel*>(key + ".si");
  return label ? label->text() : QStringLiteral("(no label)");
}

UnitScale steel_10mm() {
  return UnitScale(indentlab::material("steel"), 0.01);
}

} // namespace

TEST(ScenePanelUnits, WithoutAMaterialAUnitIsRefused) {
  ScenePanel panel;
  panel.setScene(scene_from_preset("fig2"));
  const double V = panel.scene().motion.V;
  EXPECT_EQ(si_text(panel, "motion.V"), QString());
  EXPECT_FALSE(panel.enter("motion.V", "120m/s"));
  EXPECT_NE(panel.lastError().indexOf("motion.V"), -1) << panel.lastError().toStdString();
  EXPECT_NE(panel.lastError().indexOf("units.material"), -1) << panel.lastError().toStdString();
  EXPECT_EQ(panel.scene().motion.V, V);
}

TEST(ScenePanelUnits, ShowsSiAndTakesValuesWithUnits) {
  ScenePanel panel;
  panel.setScene(scene_from_preset("fig2"));
  panel.setUnits(steel_10mm());
  // fig2: V = 0.0273861 c1 = 0.0273861 * 5900 m/s = 161.6 m/s; dx = 0.01 d = 100 um.
  EXPECT_EQ(si_text(panel, "motion.V"), QString::fromUtf8("= 162 m/s"));
  EXPECT_EQ(si_text(panel, "grid.dx"), QString::fromUtf8("= 100 \xC2\xB5m"));
  ASSERT_TRUE(panel.enter("motion.V", "120m/s")) << panel.lastError().toStdString();
  EXPECT_DOUBLE_EQ(panel.scene().motion.V, 0.020338983050847458); // 120 / 5900
  EXPECT_EQ(panel.field("motion.V")->text(), QString("0.020339"));
  EXPECT_EQ(si_text(panel, "motion.V"), QString::fromUtf8("= 120 m/s"));
  ASSERT_TRUE(panel.enter("grid.dx", "0.2 mm")) << panel.lastError().toStdString();
  EXPECT_DOUBLE_EQ(panel.scene().grid.dx, 0.02); // 0.2 mm / 10 mm
  ASSERT_TRUE(panel.enter("time.t_end", "3us")) << panel.lastError().toStdString();
  EXPECT_DOUBLE_EQ(panel.scene().time.t_end, 1.77); // 3e-6 s * 5900 m/s / 0.01 m
  EXPECT_EQ(si_text(panel, "time.t_end"), QString::fromUtf8("= 3 \xC2\xB5s"));
  // A plain number is in the program's units, as before.
  ASSERT_TRUE(panel.enter("motion.V", "0.03"));
  EXPECT_EQ(panel.scene().motion.V, 0.03);
  EXPECT_EQ(si_text(panel, "motion.V"), QString::fromUtf8("= 177 m/s")); // 0.03 * 5900
  // A unit that does not fit: refused, naming the key, the unit and the units allowed.
  EXPECT_FALSE(panel.enter("motion.V", "120mm"));
  for (const char* w : {"motion.V", "'mm'", "m/s, km/s"})
    EXPECT_NE(panel.lastError().indexOf(w), -1) << w << " not in " << panel.lastError().toStdString();
  EXPECT_EQ(panel.scene().motion.V, 0.03);
  // No material again: no SI shown.
  panel.setUnits(std::nullopt);
  EXPECT_EQ(si_text(panel, "motion.V"), QString());
}

// motion.U is optional: blank (fig2 does not slide) has no SI reading, not
// "= nan m/s"; a value reads in SI, 0.3 c1 = 0.3 * 5900 m/s = 1.77 km/s.
TEST(ScenePanelUnits, AnOptionalValueLeftBlankHasNoSiReading) {
  ScenePanel panel;
  panel.setScene(scene_from_preset("fig2"));
  panel.setUnits(steel_10mm());
  EXPECT_EQ(panel.field("motion.U")->text(), QString());
  EXPECT_EQ(si_text(panel, "motion.U"), QString());
  ASSERT_TRUE(panel.enter("motion.U", "0.3")) << panel.lastError().toStdString();
  EXPECT_EQ(si_text(panel, "motion.U"), QString::fromUtf8("= 1.77 km/s"));
  ASSERT_TRUE(panel.enter("motion.U", "")) << panel.lastError().toStdString();
  EXPECT_FALSE(panel.scene().motion.U.has_value());
  EXPECT_EQ(si_text(panel, "motion.U"), QString());
}

TEST(ScenePanelUnits, TheLessonDocksMaterialReachesThePanel) {
  auto w = indentlab::gui::testing::open_window(scene_from_preset("fig2"));
  auto* material = w->findChild<QComboBox*>("units_material");
  ASSERT_NE(material, nullptr);
  EXPECT_FALSE(w->scenePanel()->enter("motion.V", "120m/s"));
  material->setCurrentIndex(material->findData(QStringLiteral("steel")));
  EXPECT_EQ(si_text(*w->scenePanel(), "motion.V"), QString::fromUtf8("= 162 m/s"));
  ASSERT_TRUE(w->scenePanel()->enter("motion.V", "120m/s")) << w->scenePanel()->lastError().toStdString();
  EXPECT_DOUBLE_EQ(w->scenePanel()->scene().motion.V, 0.020338983050847458);
}
