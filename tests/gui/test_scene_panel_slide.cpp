// The Scene panel's sliding speed U (scene_panel.hpp, docs/sliding.md): a
// number sets motion.U, a blank field removes it (the punch pressed in
// place), and a value the scene refuses (outside 0 <= U <= 3, or a punch of
// the axisymmetric geometry) is refused at the field with the scene's range,
// the scene unchanged. The range is validate's (validate_motion.cpp,
// validate_geometry.cpp), not the panel's.

#include <gtest/gtest.h>

#include <QApplication>
#include <QLineEdit>

#include "indentlab/gui/scene_panel.hpp"

using indentlab::scene_from_preset;
using indentlab::gui::ScenePanel;

TEST(ScenePanelSlide, SetsAndClearsTheSlidingSpeed) {
  ScenePanel panel;
  panel.setScene(scene_from_preset("slide_subrayleigh"));
  auto* u = panel.findChild<QLineEdit*>("motion.U");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->text(), QStringLiteral("0.3"));
  ASSERT_TRUE(panel.enter("motion.U", "0.2")) << panel.lastError().toStdString();
  ASSERT_TRUE(panel.scene().motion.U.has_value());
  EXPECT_EQ(*panel.scene().motion.U, 0.2);
  ASSERT_TRUE(panel.enter("motion.U", "")) << panel.lastError().toStdString();
  EXPECT_FALSE(panel.scene().motion.U.has_value());
  EXPECT_FALSE(panel.scene().sliding());

  // A preset that does not slide shows the field blank.
  panel.setScene(scene_from_preset("fig2"));
  EXPECT_TRUE(panel.findChild<QLineEdit*>("motion.U")->text().isEmpty());
}

TEST(ScenePanelSlide, RefusesASpeedOutsideItsRange) {
  ScenePanel panel;
  panel.setScene(scene_from_preset("slide_subrayleigh"));
  EXPECT_FALSE(panel.enter("motion.U", "3.5"));
  const std::string error = panel.lastError().toStdString();
  EXPECT_NE(error.find("motion.U"), std::string::npos) << error;
  EXPECT_NE(error.find('3'), std::string::npos) << error;
  EXPECT_EQ(*panel.scene().motion.U, 0.3);
  EXPECT_FALSE(panel.enter("motion.U", "-0.1"));
  EXPECT_EQ(*panel.scene().motion.U, 0.3);
}

TEST(ScenePanelSlide, RefusesASlidingAxisymmetricPunch) {
  ScenePanel panel;
  panel.setScene(scene_from_preset("impact_sphere"));
  EXPECT_FALSE(panel.enter("motion.U", "0.3"));
  const std::string error = panel.lastError().toStdString();
  EXPECT_NE(error.find("geometry = plane"), std::string::npos) << error;
  EXPECT_FALSE(panel.scene().motion.U.has_value());
}
