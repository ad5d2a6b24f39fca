// ui::clipped_colour_range gives the range it gave when it kept its sample
// one node at a time with a branch and std::isfinite (reference_range
// below, kept as it was): the same two doubles, the same clip flag, over
// fields of many shapes (smooth, spanning twenty decades, many equal values,
// mostly zeros of both signs, negative values of an unsigned field, NaN,
// infinities, the smallest denormal and FLT_MAX), sizes below and above the
// sampling stride's threshold, percentiles 0 to 100 and beyond, all and
// some of the rows, signed and unsigned.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "indentlab/frame.hpp"
#include "indentlab/ui/field_style.hpp"

namespace {

using namespace indentlab;

ui::ClippedRange reference_range(const Frame& f, int rows, bool is_signed, double percentile) {
  const size_t nx = static_cast<size_t>(std::max(f.nx, 0));
  const bool have_values = f.values.size() == nx * static_cast<size_t>(std::max(f.ny, 0));
  const size_t n = have_values ? nx * static_cast<size_t>(std::clamp(rows, 0, f.ny)) : 0;
  const size_t stride = std::max<size_t>(1, n / 65536);
  std::vector<float> sample;
  sample.reserve(n / stride + 1);
  float largest = 0;
  for (size_t k = 0; k < n; k += stride) {
    const float v = is_signed ? std::fabs(f.values[k]) : f.values[k];
    if (!std::isfinite(v) || f.values[k] == 0.0f) continue;
    sample.push_back(v);
    largest = std::max(largest, v);
  }
  ui::ClippedRange out;
  out.percentile = std::clamp(percentile, 0.0, 100.0);
  double m = 0;
  if (!sample.empty()) {
    const size_t q = std::min(
        sample.size() - 1, static_cast<size_t>(out.percentile / 100.0 * static_cast<double>(sample.size())));
    std::nth_element(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(q), sample.end());
    m = sample[q];
    if (m <= 0) m = largest;
  }
  if (!(m > 0)) m = 1e-6;
  out.clipped = largest > m;
  out.range = is_signed ? std::array<double, 2>{-m, m} : std::array<double, 2>{0.0, m};
  return out;
}

enum class Shape { Smooth, Decades, FewLevels, MostlyZero, Negative, Specials };

float value_of(Shape shape, size_t k, int nx, std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::uniform_int_distribution<int> level(-3, 3);
  switch (shape) {
  case Shape::Smooth: return std::sin(0.01f * static_cast<float>(k % static_cast<size_t>(nx))) * normal(rng);
  case Shape::Decades: return std::copysign(std::pow(10.0f, -20.0f * unit(rng)), normal(rng));
  case Shape::FewLevels: return 0.25f * static_cast<float>(level(rng));
  case Shape::MostlyZero: return unit(rng) < 0.97f ? 0.0f : (unit(rng) < 0.5f ? -0.0f : normal(rng));
  case Shape::Negative: return normal(rng) - 2.0f;
  case Shape::Specials: {
    const float u = unit(rng);
    return u < 0.02f   ? std::numeric_limits<float>::quiet_NaN()
           : u < 0.04f ? std::numeric_limits<float>::infinity()
           : u < 0.06f ? -std::numeric_limits<float>::infinity()
           : u < 0.07f ? std::numeric_limits<float>::denorm_min()
           : u < 0.08f ? -std::numeric_limits<float>::max()
                       : normal(rng);
  }
  }
  return 0.0f;
}

Frame frame_of(Shape shape, int nx, int ny, std::mt19937& rng) {
  Frame f;
  f.nx = nx;
  f.ny = ny;
  f.h = 0.01;
  f.values.resize(static_cast<size_t>(nx) * static_cast<size_t>(ny));
  for (size_t k = 0; k < f.values.size(); ++k)
    f.values[k] = value_of(shape, k, nx, rng);
  return f;
}

TEST(ColourRangeExact, SameRangeAsKeepingTheSampleOneByOne) {
  std::mt19937 rng(95);
  long cases = 0;
  for (const Shape shape :
       {Shape::Smooth, Shape::Decades, Shape::FewLevels, Shape::MostlyZero, Shape::Negative, Shape::Specials})
    for (const std::array<int, 2> size :
         {std::array<int, 2>{1, 1}, {2, 1}, {37, 11}, {256, 256}, {801, 801}, {1601, 801}})
      for (const bool is_signed : {true, false}) {
        const Frame f = frame_of(shape, size[0], size[1], rng);
        for (const int rows : {size[1], std::max(1, size[1] / 3)})
          for (const double p : {0.0, 50.0, 95.0, 99.0, 99.9, 100.0, 130.0}) {
            const ui::ClippedRange want = reference_range(f, rows, is_signed, p);
            const ui::ClippedRange got = ui::clipped_colour_range(f, rows, is_signed, p);
            const std::string what = "shape " + std::to_string(static_cast<int>(shape)) + " size " +
                                     std::to_string(size[0]) + "x" + std::to_string(size[1]) + " rows " +
                                     std::to_string(rows) + " p " + std::to_string(p) +
                                     (is_signed ? " signed" : " unsigned");
            EXPECT_EQ(got.range[0], want.range[0]) << what;
            EXPECT_EQ(got.range[1], want.range[1]) << what;
            EXPECT_EQ(got.clipped, want.clipped) << what;
            EXPECT_EQ(got.percentile, want.percentile) << what;
            ++cases;
          }
      }
  EXPECT_EQ(cases, 6 * 6 * 2 * 2 * 7);
}

TEST(ColourRangeExact, SameRangeWithoutValuesOrRows) {
  Frame f;
  f.nx = 10;
  f.ny = 10; // no values stored
  for (const int rows : {10, 0}) {
    const ui::ClippedRange want = reference_range(f, rows, true, 95);
    const ui::ClippedRange got = ui::clipped_colour_range(f, rows, true, 95);
    EXPECT_EQ(got.range, want.range);
    EXPECT_EQ(got.clipped, want.clipped);
  }
  std::mt19937 rng(1);
  const Frame g = frame_of(Shape::Smooth, 20, 20, rng);
  const ui::ClippedRange want = reference_range(g, 0, false, 95),
                         got = ui::clipped_colour_range(g, 0, false, 95);
  EXPECT_EQ(got.range, want.range);
  EXPECT_EQ(got.clipped, want.clipped);
}

} // namespace
