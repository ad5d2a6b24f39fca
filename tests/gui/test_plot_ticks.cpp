// The plots' tick algorithm against hand-computed cases:
// steps are 1, 2 or 5 x 10^k, labels carry the decimals the step needs, and
// small or large magnitudes are scaled by 10^(3m).
//
// Hand computation, e.g. [-0.0331, 0.00736] in at most 4 intervals: the raw
// step is 0.04046 / 4 = 0.0101, the smallest 1-2-5 step above it is 0.02; the
// multiples of 0.02 inside the range are -0.02 and 0; two decimals.

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "indentlab/gui/plot.hpp"
#include "indentlab/ui/chart.hpp"

namespace {

using indentlab::gui::nice_range;
using indentlab::gui::nice_ticks;
using indentlab::gui::Ticks;

const QString kMinus(QChar(0x2212));

void expect_ticks(const Ticks& t, double step, const std::vector<double>& values, int exponent, int decimals,
                  const std::vector<QString>& labels) {
  EXPECT_DOUBLE_EQ(t.step, step);
  ASSERT_EQ(t.values.size(), values.size());
  for (size_t k = 0; k < values.size(); ++k)
    EXPECT_NEAR(t.values[k], values[k], 1e-12 * step) << k;
  EXPECT_EQ(t.exponent, exponent);
  EXPECT_EQ(t.decimals, decimals);
  ASSERT_EQ(t.labels.size(), labels.size());
  for (size_t k = 0; k < labels.size(); ++k)
    EXPECT_EQ(t.labels[k], labels[k]) << k;
}

TEST(PlotTicks, UnitIntervalInFiveSteps) {
  // raw 0.2 -> step 0.2 (exactly, not 0.5 after rounding).
  expect_ticks(nice_ticks(0, 1, 5), 0.2, {0, 0.2, 0.4, 0.6, 0.8, 1.0}, 0, 1,
               {"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"});
}

TEST(PlotTicks, AnAxisOnceTickedAtItsRawBounds) {
  // The axis that used to tick at -0.0331 and 0.00736.
  expect_ticks(nice_ticks(-0.0331, 0.00736, 4), 0.02, {-0.02, 0}, 0, 2, {kMinus + "0.02", "0.00"});
  // raw 0.00506 -> 0.01: -0.03 ... 0.
  expect_ticks(nice_ticks(-0.0331, 0.00736, 8), 0.01, {-0.03, -0.02, -0.01, 0}, 0, 2,
               {kMinus + "0.03", kMinus + "0.02", kMinus + "0.01", "0.00"});
}

TEST(PlotTicks, SymmetricRangeWithHalves) {
  // raw 0.5 -> 0.5.
  expect_ticks(nice_ticks(-1, 1, 4), 0.5, {-1, -0.5, 0, 0.5, 1}, 0, 1,
               {kMinus + "1.0", kMinus + "0.5", "0.0", "0.5", "1.0"});
}

TEST(PlotTicks, SmallMagnitudesAreScaled) {
  // max 0.0073 < 1e-2: labels in 1e-3; raw 0.00146 -> 0.002 = 2 x 1e-3.
  expect_ticks(nice_ticks(0, 0.0073, 5), 0.002, {0, 0.002, 0.004, 0.006}, -3, 0, {"0", "2", "4", "6"});
  // max 4.2e-5: 1e-6 (42 x 1e-6); raw 8.4e-6 -> 1e-5 = 10 x 1e-6.
  expect_ticks(nice_ticks(-4.2e-5, 0, 5), 1e-5, {-4e-5, -3e-5, -2e-5, -1e-5, 0}, -6, 0,
               {kMinus + "40", kMinus + "30", kMinus + "20", kMinus + "10", "0"});
}

TEST(PlotTicks, LargeMagnitudes) {
  // raw 888.8 -> 1000; 5678 < 1e4: not scaled.
  expect_ticks(nice_ticks(1234, 5678, 5), 1000, {2000, 3000, 4000, 5000}, 0, 0,
               {"2000", "3000", "4000", "5000"});
  // 25000 >= 1e4: in 1e3; raw 5000 -> 5000.
  expect_ticks(nice_ticks(0, 25000, 5), 5000, {0, 5000, 10000, 15000, 20000, 25000}, 3, 0,
               {"0", "5", "10", "15", "20", "25"});
}

TEST(PlotTicks, TimeAxis) {
  // t in [0, 1.5], 6 intervals: raw 0.25 -> 0.5.
  expect_ticks(nice_ticks(0, 1.5, 6), 0.5, {0, 0.5, 1.0, 1.5}, 0, 1, {"0.0", "0.5", "1.0", "1.5"});
  // 7 intervals: raw 0.214 -> 0.5 as well; 8: raw 0.1875 -> 0.2.
  expect_ticks(nice_ticks(0, 1.5, 8), 0.2, {0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4}, 0, 1,
               {"0.0", "0.2", "0.4", "0.6", "0.8", "1.0", "1.2", "1.4"});
}

TEST(PlotTicks, AShortRangeBetweenMultiplesStillHasTwoTicks) {
  // [0.4, 4.6] in 2: raw 2.1 -> 5 leaves no multiple of 5 inside; 2 leaves 2, 4.
  expect_ticks(nice_ticks(0.4, 4.6, 2), 2, {2, 4}, 0, 0, {"2", "4"});
}

TEST(PlotTicks, EmptyOrInvalidRangesGiveNoTicks) {
  EXPECT_TRUE(nice_ticks(1, 1, 5).values.empty());
  EXPECT_TRUE(nice_ticks(2, 1, 5).values.empty());
  EXPECT_TRUE(nice_ticks(0, std::nan(""), 5).values.empty());
}

TEST(PlotTicks, NiceRangeWidensToMultiplesOfTheStep) {
  // [-0.0331, 0.00736] in 5: raw 0.0081 -> 0.01: [-0.04, 0.01].
  const auto r = nice_range(-0.0331, 0.00736, 5);
  EXPECT_NEAR(r[0], -0.04, 1e-15);
  EXPECT_NEAR(r[1], 0.01, 1e-15);
  // A flat zero curve: [-1, 1].
  const auto z = nice_range(0, 0, 5);
  EXPECT_DOUBLE_EQ(z[0], -1);
  EXPECT_DOUBLE_EQ(z[1], 1);
}

TEST(PlotTicks, RandomRangesKeepTheRules) {
  // Properties over many ranges: mantissa 1, 2 or 5; at most max_intervals
  // steps unless that would leave fewer than two ticks; at least two ticks,
  // inside the range.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> mag(-8, 8), u(-1, 1);
  std::uniform_int_distribution<int> n(2, 12);
  for (int k = 0; k < 2000; ++k) {
    const double scale = std::pow(10.0, mag(rng));
    double lo = u(rng) * scale, hi = u(rng) * scale;
    if (lo > hi) std::swap(lo, hi);
    if (!(hi > lo)) continue;
    const int m = n(rng);
    const Ticks t = nice_ticks(lo, hi, m);
    const double e = std::floor(std::log10(t.step));
    const double mant = t.step / std::pow(10.0, e);
    EXPECT_TRUE(std::fabs(mant - 1) < 1e-9 || std::fabs(mant - 2) < 1e-9 || std::fabs(mant - 5) < 1e-9)
        << t.step;
    if ((hi - lo) / t.step > m + 1e-9) { // then the next larger step leaves < 2 ticks
      const double larger = t.step * (std::fabs(mant - 2) < 1e-9 ? 2.5 : 2.0);
      EXPECT_LT(std::floor(hi / larger + 1e-9) - std::ceil(lo / larger - 1e-9), 1) << lo << " " << hi;
    }
    ASSERT_GE(t.values.size(), 2u);
    EXPECT_GE(t.values.front(), lo - 1e-9 * t.step);
    EXPECT_LE(t.values.back(), hi + 1e-9 * t.step);
    EXPECT_EQ(t.labels.size(), t.values.size());
  }
}

TEST(PlotTicks, TheFigureChartsTickTheSameValues) {
  // One implementation (indentlab/ui/ticks.hpp): the GUI's plots and the
  // figure charts of ui/render put their ticks at the same values.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> mag(-6, 6), u(-1, 1);
  std::uniform_int_distribution<int> n(2, 10);
  for (int k = 0; k < 500; ++k) {
    const double scale = std::pow(10.0, mag(rng));
    double lo = u(rng) * scale, hi = u(rng) * scale;
    if (lo > hi) std::swap(lo, hi);
    if (!(hi > lo)) continue;
    const int m = 3 * n(rng); // the charts' "about m" is "at most 4/3 m"
    EXPECT_EQ(nice_ticks(lo, hi, 4 * m / 3).values, indentlab::ui::chart::nice_ticks(lo, hi, m))
        << lo << " " << hi;
  }
}

} // namespace
