// The plots' marker labels (event labels overlapped on small
// plots): no two label boxes intersect, every box lies in the data area and
// starts at its line (or is pulled left at the right edge), close events
// stack into rows, and a label that finds no row is left out, not drawn over
// another. Checked on hand-made cases and on random marker sets.

#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "indentlab/gui/plot.hpp"

namespace {

using indentlab::gui::place_marker_labels;

const QRectF kArea(40, 20, 300, 120); // 120 px high: 60 px of label rows, 4 of 15 px

TEST(PlotMarkers, FarApartLabelsShareTheTopRow) {
  const auto b = place_marker_labels({60, 160, 260}, {50, 50, 50}, kArea, 15);
  ASSERT_EQ(b.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    ASSERT_TRUE(b[k]) << k;
    EXPECT_DOUBLE_EQ(b[k]->top(), 20);
  }
  EXPECT_DOUBLE_EQ(b[0]->left(), 62);
  EXPECT_DOUBLE_EQ(b[1]->left(), 162);
}

TEST(PlotMarkers, CloseLabelsStackInRows) {
  // Contact, maximum approach, maximum force and separation of an impact,
  // 10 px apart on a small plot: four rows, each label at its own line.
  const auto b = place_marker_labels({100, 110, 120, 130}, {70, 90, 70, 70}, kArea, 15);
  for (int k = 0; k < 4; ++k) {
    ASSERT_TRUE(b[k]) << k;
    EXPECT_DOUBLE_EQ(b[k]->top(), 20 + 15.0 * k) << k;
    EXPECT_DOUBLE_EQ(b[k]->left(), 100 + 10.0 * k + 2) << k;
  }
}

TEST(PlotMarkers, ALabelWithNoFreeRowIsLeftOut) {
  const auto b = place_marker_labels({100, 101, 102, 103, 104}, {60, 60, 60, 60, 60}, kArea, 15);
  for (size_t k = 0; k < 4; ++k)
    EXPECT_TRUE(b[k]) << k;
  EXPECT_FALSE(b[4]);
}

TEST(PlotMarkers, AtTheRightEdgeTheBoxIsPulledIn) {
  const auto b = place_marker_labels({335}, {50}, kArea, 15);
  ASSERT_TRUE(b[0]);
  EXPECT_DOUBLE_EQ(b[0]->right(), kArea.right());
}

TEST(PlotMarkers, RandomSetsNeverOverlapAndStayInside) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(kArea.left(), kArea.right()), w(10, 120);
  std::uniform_int_distribution<int> count(1, 12);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = count(rng);
    std::vector<double> xs(n), ws(n);
    for (int k = 0; k < n; ++k) {
      xs[k] = x(rng);
      ws[k] = w(rng);
    }
    const auto b = place_marker_labels(xs, ws, kArea, 15);
    ASSERT_EQ(b.size(), static_cast<size_t>(n));
    int placed = 0;
    for (int i = 0; i < n; ++i) {
      if (!b[i]) continue;
      ++placed;
      EXPECT_TRUE(kArea.contains(*b[i])) << trial << " " << i;
      EXPECT_DOUBLE_EQ(b[i]->width(), ws[i]);
      // At its line, or pulled left only as far as the right edge asks.
      EXPECT_LE(b[i]->left(), xs[i] + 2 + 1e-9);
      if (b[i]->left() < xs[i] + 2 - 1e-9) {
        EXPECT_DOUBLE_EQ(b[i]->right(), kArea.right());
      }
      for (int j = 0; j < i; ++j)
        if (b[j]) {
          EXPECT_FALSE(b[i]->intersects(*b[j])) << trial << " " << i << " " << j;
        }
    }
    EXPECT_GE(placed, 1) << trial; // the leftmost always finds the top row
  }
}

} // namespace
