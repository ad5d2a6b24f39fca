// The layout check of drawn texts (drawn_text.hpp) on boxes given by hand:
// two boxes that overlap are reported, two that touch or lie apart are not,
// a box outside its widget or its allowed rectangle is reported cut.

#include <gtest/gtest.h>

#include "indentlab/gui/drawn_text.hpp"

namespace {

using indentlab::gui::DrawnText;
using indentlab::gui::text_layout_problems;

const QRectF kWidget(0, 0, 200, 100);

DrawnText text(const char* s, QRectF box) {
  return {QString::fromLatin1(s), box, kWidget};
}

TEST(DrawnText, TwoOverlappingBoxesAreReported) {
  const auto p = text_layout_problems(
      {text("t = 1.0", {10, 10, 60, 14}), text("difference", {50, 20, 80, 14})}, kWidget);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(p[0].startsWith("overlap: 't = 1.0'")) << p[0].toStdString();
  EXPECT_TRUE(p[0].contains("'difference'")) << p[0].toStdString();
}

TEST(DrawnText, BoxesThatTouchOrLieApartAreNot) {
  // One row under the other (touching), and one beside them.
  EXPECT_TRUE(
      text_layout_problems(
          {text("a", {10, 10, 60, 14}), text("b", {10, 24, 60, 14}), text("c", {120, 10, 30, 14})}, kWidget)
          .empty());
}

TEST(DrawnText, ABoxOutOfItsWidgetOrItsRectangleIsCut) {
  const auto out = text_layout_problems({text("r / d (mirrored)", {150, 80, 70, 14})}, kWidget);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].startsWith("cut: 'r / d (mirrored)'")) << out[0].toStdString();
  const DrawnText clipped{QStringLiteral("(step 200)"), {10, 10, 80, 14}, {10, 10, 60, 14}};
  EXPECT_EQ(text_layout_problems({clipped}, kWidget).size(), 1u);
}

TEST(DrawnText, EmptyTextsAreIgnored) {
  EXPECT_TRUE(
      text_layout_problems({text("  ", {10, 10, 60, 14}), text("b", {10, 10, 60, 14})}, kWidget).empty());
}

} // namespace
