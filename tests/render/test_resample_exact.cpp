// ui::resample_field gives the same bytes as the straightforward resampling
// it replaced: every pixel interpolated from a whole mirrored line of nodes,
// then colour mapped one at a time with a branch and std::isfinite
// (reference_resample below, kept as it was). Compared word for word,
// the stride's gaps included, over sizes of the picture (1 px to larger
// than the grid), grids finer and coarser than the pixels, pictures reaching
// beyond the nodes on every side, mirror on and off, odd and even fields,
// the signed and the sequential table, whole-width frames, axisymmetric
// frames, NaN and infinite values, ranges of zero width, reversed and huge
// ranges, a frame without values, and fewer rows shown than stored; and
// each CPU version of the rows this machine runs (portable, AVX2, AVX-512)
// over all of it, with every width of the vectors' last group.
// (test_resample checks the picture against the analytic field.)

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
#include "indentlab/row_kernel.hpp"
#include "indentlab/ui/field_style.hpp"

namespace {

using namespace indentlab;

/// The resampling as it was written first (the reference).
void reference_resample(const Frame& f, bool mirror, int rows, const std::array<double, 2>& range,
                        bool is_signed, const ui::PixelGrid& g, std::uint32_t* out, std::ptrdiff_t stride) {
  if (g.width <= 0 || g.height <= 0) return;
  const int nx = std::max(f.nx, 1), ny = std::max(f.ny, 1);
  rows = std::clamp(rows, 1, ny);
  const double h = f.h > 0 ? f.h : 1.0;
  const bool have_values = f.values.size() == static_cast<size_t>(nx) * static_cast<size_t>(ny);
  const auto& table = ui::colour_table(is_signed);
  const float lo = static_cast<float>(range[0]);
  const float k = static_cast<float>(256.0 / (range[1] - range[0]));
  const float sign = ui::mirror_sign(f);
  mirror = mirror && !f.whole_width();
  const double x_shift = f.whole_width() ? f.x0 : 0.0;
  const int cols = mirror ? 2 * nx - 1 : nx;
  const int c_axis = mirror ? nx - 1 : 0;
  std::vector<float> line(static_cast<size_t>(cols) + 1, 0.0f);
  float* half = line.data() + c_axis;
  for (int m = 0; m < g.height; ++m) {
    const double r = -(g.Y0 - m * g.step) / h;
    int r0 = static_cast<int>(std::floor(r));
    double wr = r - r0;
    if (r0 < 0) {
      r0 = 0;
      wr = 0;
    } else if (r0 >= rows - 1) {
      r0 = rows - 1;
      wr = 0;
    }
    const int r1 = std::min(rows - 1, r0 + 1);
    if (have_values) {
      const float* a = f.values.data() + static_cast<size_t>(r0) * static_cast<size_t>(nx);
      const float* b = f.values.data() + static_cast<size_t>(r1) * static_cast<size_t>(nx);
      const float vr = static_cast<float>(wr);
      for (int i = 0; i < nx; ++i)
        half[i] = a[i] + vr * (b[i] - a[i]);
      for (int i = 1; i <= c_axis; ++i)
        half[-i] = sign * half[i];
    }
    line[static_cast<size_t>(cols)] = line[static_cast<size_t>(cols) - 1];
    for (int q = 0; q < g.width; ++q) {
      const double c = (g.x0 + q * g.step - x_shift) / h + c_axis;
      int c0 = static_cast<int>(std::floor(c));
      double w = c - c0;
      if (c0 < 0) {
        c0 = 0;
        w = 0;
      } else if (c0 >= cols - 1) {
        c0 = cols - 1;
        w = 0;
      }
      const float* l = line.data() + c0;
      const float v = l[0] + static_cast<float>(w) * (l[1] - l[0]);
      float t = (v - lo) * k;
      t = t > 0 ? (t < 255 ? t : 255) : 0;
      const std::uint32_t colour = table[static_cast<size_t>(static_cast<int>(t))];
      out[static_cast<std::ptrdiff_t>(m) * stride + q] =
          0xff000000u | (std::isfinite(v) ? colour : ui::kNanColour);
    }
  }
}

/// nx x ny nodes at spacing h: a smooth field with a steep part, signs of
/// both kinds, plus the special values asked for at random nodes.
Frame frame_of(FieldKind k, int nx, int ny, double h, double x0, bool specials, std::mt19937& rng) {
  Frame f;
  f.nx = nx;
  f.ny = ny;
  f.h = h;
  f.x0 = x0;
  f.field = k;
  f.values.resize(static_cast<size_t>(nx) * static_cast<size_t>(ny));
  std::uniform_real_distribution<float> noise(-0.05f, 0.05f);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      f.values[static_cast<size_t>(j) * static_cast<size_t>(nx) + static_cast<size_t>(i)] =
          static_cast<float>(0.8 * std::cos(3.1 * i * h) * std::sin(2.3 * j * h + 0.4) +
                             0.3 / (0.05 + i * h + j * h)) +
          noise(rng);
  if (specials) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    std::uniform_int_distribution<size_t> node(0, f.values.size() - 1);
    for (float s : {nan, inf, -inf, nan, inf, -inf, std::numeric_limits<float>::max(),
                    -std::numeric_limits<float>::max(), 0.0f, -0.0f})
      f.values[node(rng)] = s;
    f.values[0] = nan;                           // the axis at the surface
    f.values[static_cast<size_t>(nx) - 1] = inf; // the far edge
  }
  return f;
}

struct Case {
  std::string name;
  Frame frame;
  bool mirror = true, is_signed = true;
  int rows = 0;
  std::array<double, 2> range{-1, 1};
  ui::PixelGrid grid;
};

/// Both resamplings into images with a stride wider than the picture
/// (the gaps hold a marker neither writes): the words that differ, summed
/// over resample_field and each CPU version this machine runs
/// (resample_field_with).
long differing_words(const Case& c) {
  const std::ptrdiff_t stride = c.grid.width + 3;
  const size_t n = static_cast<size_t>(stride) * static_cast<size_t>(std::max(c.grid.height, 0)) + 1;
  std::vector<std::uint32_t> want(n, 0x12345678u);
  reference_resample(c.frame, c.mirror, c.rows, c.range, c.is_signed, c.grid, want.data(), stride);
  auto differing = [&](const std::vector<std::uint32_t>& got) {
    long differ = 0;
    for (size_t i = 0; i < n; ++i)
      differ += want[i] != got[i];
    return differ;
  };
  std::vector<std::uint32_t> got(n, 0x12345678u);
  ui::resample_field(c.frame, c.mirror, c.rows, c.range, c.is_signed, c.grid, got.data(), stride);
  long differ = differing(got);
  for (const RowKernel kernel : supported_row_kernels()) {
    std::vector<std::uint32_t> by(n, 0x12345678u);
    ui::resample_field_with(kernel, c.frame, c.mirror, c.rows, c.range, c.is_signed, c.grid, by.data(),
                            stride);
    const long d = differing(by);
    EXPECT_EQ(d, 0) << c.name << ", version " << to_string(kernel);
    differ += d;
  }
  return differ;
}

/// A picture of `width` x `height` pixels over the world rectangle from
/// (x_left, Y_top) at `step` d a pixel.
ui::PixelGrid grid_of(double x_left, double Y_top, double step, int width, int height) {
  ui::PixelGrid g;
  g.x0 = x_left + 0.5 * step;
  g.Y0 = Y_top - 0.5 * step;
  g.step = step;
  g.width = width;
  g.height = height;
  return g;
}

TEST(ResampleExact, SameBytesAsTheReferenceOverSizesGridsAndViews) {
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  long cases = 0;
  for (const int nx : {2, 3, 41, 201, 801})
    for (const FieldKind k : {FieldKind::SigmaYY, FieldKind::U, FieldKind::Speed})
      for (const bool specials : {false, true}) {
        const int ny = std::max(2, nx / 2 + 1);
        const double h = 2.0 / (nx - 1);
        for (int view = 0; view < 6; ++view) {
          Case c;
          c.frame = frame_of(k, nx, ny, h, 0.0, specials, rng);
          c.mirror = view % 2 == 0;
          c.is_signed = view % 3 != 2;
          c.rows = view == 4 ? ny / 2 : ny;
          c.range = c.is_signed ? std::array<double, 2>{-0.7, 0.7} : std::array<double, 2>{0.0, 1.2};
          const double xmax = (nx - 1) * h, depth = (ny - 1) * h;
          const double left = c.mirror ? -xmax : 0.0;
          // Fitted (pixels finer or coarser than the nodes), then views
          // reaching beyond the nodes on each side at a random offset.
          const int width = view < 2 ? 514 : 1 + static_cast<int>(unit(rng) * 700);
          const double step = (xmax - left) / width * (view < 2 ? 1.0 : 0.6 + unit(rng));
          const double shift = view < 2 ? 0.0 : (unit(rng) - 0.5) * xmax;
          c.grid = grid_of(left + shift, 0.2 * depth * (unit(rng) - 0.3), step, width,
                           std::max(1, static_cast<int>(1.1 * depth / step * unit(rng))));
          c.name = std::string(to_string(k)) + " nx " + std::to_string(nx) + " view " + std::to_string(view) +
                   (specials ? " specials" : "");
          EXPECT_EQ(differing_words(c), 0) << c.name;
          ++cases;
        }
      }
  EXPECT_EQ(cases, 5 * 3 * 2 * 6);
}

// The vector versions take 8 or 16 pixels at once and store the last
// partial group under a mask: every width from 1 to 49 px (tails of every
// length, the stride's gaps must keep their marker), mirrored and not, an
// odd field, NaN and infinite nodes, values beyond both ends of the range.
TEST(ResampleExact, SameBytesForEveryWidthOfTheVectorRows) {
  std::mt19937 rng(11);
  long cases = 0;
  for (int width = 1; width <= 49; ++width)
    for (const bool mirror : {true, false}) {
      Case c;
      c.frame = frame_of(FieldKind::U, 37, 19, 0.05, 0.0, true, rng);
      c.mirror = mirror;
      c.rows = 19;
      c.range = {-0.3, 0.3}; // the field reaches about +-1: both ends saturate
      const double left = mirror ? -1.8 : 0.0;
      c.grid = grid_of(left - 0.07, 0.03, (1.95 - left) / width, width, 23);
      c.name = "width " + std::to_string(width) + (mirror ? " mirrored" : "");
      EXPECT_EQ(differing_words(c), 0) << c.name;
      ++cases;
    }
  EXPECT_EQ(cases, 98);
}

TEST(ResampleExact, SameBytesForWholeWidthAndAxisymmetricFrames) {
  std::mt19937 rng(7);
  for (const bool whole : {true, false})
    for (const FieldKind k : {FieldKind::U, FieldKind::SigmaXY, FieldKind::V}) {
      Case c;
      const int nx = whole ? 401 : 301, ny = 151;
      const double h = 0.01;
      c.frame = frame_of(k, nx, ny, h, whole ? -0.5 * (nx - 1) * h : 0.0, true, rng);
      if (!whole) c.frame.geometry = Geometry::Axisymmetric; // mirrored with sign 1 for every field
      c.rows = ny;
      const double xmax = whole ? 0.5 * (nx - 1) * h : (nx - 1) * h;
      c.grid = grid_of(-xmax - 0.1, 0.05, 2.2 * xmax / 333, 333, 120);
      c.name = std::string(to_string(k)) + (whole ? " whole width" : " axisymmetric");
      EXPECT_EQ(differing_words(c), 0) << c.name;
    }
}

TEST(ResampleExact, SameBytesForDegenerateRangesAndFrames) {
  std::mt19937 rng(3);
  const double huge = std::numeric_limits<double>::max();
  const std::array<std::array<double, 2>, 6> ranges{{{0.25, 0.25},         // zero width: k infinite
                                                     {1e30, 1e30 + 1e-12}, // zero width in float too
                                                     {1, -1},              // reversed
                                                     {-huge, huge},        // k = 0 in float
                                                     {-1e-30, 1e-30},
                                                     {-3, 0.5}}};
  for (const auto& range : ranges)
    for (const bool is_signed : {true, false}) {
      Case c;
      c.frame = frame_of(FieldKind::SigmaYY, 61, 31, 0.05, 0.0, true, rng);
      c.rows = 31;
      c.range = range;
      c.is_signed = is_signed;
      c.grid = grid_of(-3.2, 0.1, 0.011, 600, 150);
      EXPECT_EQ(differing_words(c), 0) << range[0] << " .. " << range[1];
    }
  // A frame without values (drawn as zeros), one of a single node, and a
  // picture of one pixel.
  Case empty;
  empty.frame.nx = 50;
  empty.frame.ny = 20;
  empty.frame.h = 0.1;
  empty.rows = 20;
  empty.grid = grid_of(-5, 0, 0.02, 400, 60);
  EXPECT_EQ(differing_words(empty), 0) << "no values";
  Case single;
  single.frame = frame_of(FieldKind::U, 1, 1, 0.0, 0.0, false, rng);
  single.rows = 1;
  single.grid = grid_of(-1, 0.5, 0.01, 200, 100);
  EXPECT_EQ(differing_words(single), 0) << "one node";
  Case pixel;
  pixel.frame = frame_of(FieldKind::V, 21, 11, 0.1, 0.0, true, rng);
  pixel.rows = 11;
  pixel.grid = grid_of(0.33, -0.2, 0.5, 1, 1);
  EXPECT_EQ(differing_words(pixel), 0) << "one pixel";
}

} // namespace
