// ui::resample_field: the field colour mapped at the
// centres of the view's pixels, the painter's picture at every grid. Checked
// against the analytic field the frame was sampled from, evaluated at each
// pixel centre and mapped by the colour rule of the field view (256 bins over
// the range, the ends saturating): every pixel within one bin of it, and the
// share of pixels in a neighbouring bin no more than the bilinear
// interpolation error allows (|error| <= h^2/8 (|f_xx| + |f_yy|), so a pixel
// can leave its bin only within that distance of a bin edge: a fraction of
// about 2 error / bin width of the pixels). Both a grid finer than the
// pixels (d/400 over ~950 px, the case the resampling is for) and one
// coarser (d/50), an odd field mirrored by parity, saturation and NaN.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "indentlab/frame.hpp"
#include "indentlab/ui/field_style.hpp"

namespace {

using namespace indentlab;

constexpr double kA = 2.1, kB = 1.7; // wave numbers of the test field

/// The test field at (x, depth): even in x for sigma_yy, odd for u.
double field_at(FieldKind k, double x, double depth) {
  const double across = k == FieldKind::U ? std::sin(kA * x) : std::cos(kA * x);
  return 0.9 * across * std::cos(kB * depth);
}

/// nx x ny nodes at spacing h of field_at (x >= 0 only, as frames are; or,
/// with x0 < 0, a whole-width frame from x0 of field_at(x - shift)).
Frame frame_of(FieldKind k, int nx, int ny, double h, double x0 = 0, double shift = 0) {
  Frame f;
  f.nx = nx;
  f.ny = ny;
  f.h = h;
  f.x0 = x0;
  f.field = k;
  f.values.resize(static_cast<size_t>(nx) * static_cast<size_t>(ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      f.values[static_cast<size_t>(j) * static_cast<size_t>(nx) + static_cast<size_t>(i)] =
          static_cast<float>(field_at(k, x0 + i * h - shift, j * h));
  return f;
}

int bin_of(double v, const std::array<double, 2>& range) {
  const double t = (v - range[0]) * 256.0 / (range[1] - range[0]);
  return t <= 0 ? 0 : t >= 255 ? 255 : static_cast<int>(t);
}

struct Outcome {
  long pixels = 0, exact = 0, off_by_one = 0, worse = 0;
};

/// The picture of the whole mirrored half-space (x in [-xmax, xmax], depth
/// [0, depth]) in `width` pixels across, against field_at; with whole, a
/// whole-width frame of nx nodes over [-xmax, xmax] of field_at(x - shift),
/// asked to be mirrored (which it must not be).
Outcome check(FieldKind k, int nx, int ny, double h, int width, bool whole = false, double shift = 0) {
  const double xmax = whole ? 0.5 * (nx - 1) * h : (nx - 1) * h, depth = (ny - 1) * h;
  const Frame f = whole ? frame_of(k, nx, ny, h, -xmax, shift) : frame_of(k, nx, ny, h);
  ui::PixelGrid g;
  g.step = 2 * xmax / width;
  g.width = width;
  g.height = static_cast<int>(depth / g.step);
  g.x0 = -xmax + 0.5 * g.step;
  g.Y0 = -0.5 * g.step;
  const std::array<double, 2> range{-1, 1};
  std::vector<std::uint32_t> image(static_cast<size_t>(g.width) * static_cast<size_t>(g.height));
  ui::resample_field(f, true, ny, range, true, g, image.data(), g.width);
  const auto& table = ui::colour_table(true);
  Outcome o;
  for (int m = 0; m < g.height; ++m)
    for (int q = 0; q < g.width; ++q) {
      const double x = g.x0 + q * g.step, d = -(g.Y0 - m * g.step);
      const int want = bin_of(field_at(k, x - shift, d), range);
      const std::uint32_t got = image[static_cast<size_t>(m) * static_cast<size_t>(g.width) + q] & 0xffffffu;
      ++o.pixels;
      if (got == table[static_cast<size_t>(want)])
        ++o.exact;
      else if ((want > 0 && got == table[static_cast<size_t>(want - 1)]) ||
               (want < 255 && got == table[static_cast<size_t>(want + 1)]))
        ++o.off_by_one;
      else
        ++o.worse;
    }
  return o;
}

/// The largest share of pixels the interpolation error may move to a
/// neighbouring bin: 2 e / (bin width), e = h^2/8 (|f_xx| + |f_yy|) at most
/// 0.9 h^2 (kA^2 + kB^2) / 8; float storage adds ~1e-7, nothing at this scale.
double allowed_off_by_one(double h) {
  const double e = 0.9 * h * h * (kA * kA + kB * kB) / 8;
  return 2 * e / (2.0 / 256) + 1e-3; // + the rounding of the bin edges in float
}

TEST(Resample, FinerGridThanPixelsMatchesTheFieldAtPixelCentres) {
  // d/400: 801 x 401 nodes, 1601 columns mirrored, in 950 px (1.7 nodes a pixel).
  for (FieldKind k : {FieldKind::SigmaYY, FieldKind::U}) {
    const Outcome o = check(k, 801, 401, 0.0025, 950);
    ASSERT_GT(o.pixels, 100000);
    std::printf("%s d/400 in 950 px: %ld pixels, %ld in a neighbouring bin (allowed %.4f of them)\n",
                to_string(k), o.pixels, o.off_by_one, allowed_off_by_one(0.0025));
    EXPECT_EQ(o.worse, 0) << to_string(k);
    EXPECT_LE(static_cast<double>(o.off_by_one) / static_cast<double>(o.pixels), allowed_off_by_one(0.0025))
        << to_string(k);
  }
}

TEST(Resample, CoarserGridThanPixelsMatchesTheFieldAtPixelCentres) {
  // d/50: 101 x 51 nodes in 950 px (4.7 pixels a node).
  for (FieldKind k : {FieldKind::SigmaYY, FieldKind::U}) {
    const Outcome o = check(k, 101, 51, 0.02, 950);
    std::printf("%s d/50 in 950 px: %ld pixels, %ld in a neighbouring bin (allowed %.4f of them)\n",
                to_string(k), o.pixels, o.off_by_one, allowed_off_by_one(0.02));
    EXPECT_EQ(o.worse, 0) << to_string(k);
    EXPECT_LE(static_cast<double>(o.off_by_one) / static_cast<double>(o.pixels), allowed_off_by_one(0.02))
        << to_string(k);
  }
}

TEST(Resample, SaturatesOutsideTheRangeAndMarksNaN) {
  Frame f = frame_of(FieldKind::SigmaYY, 11, 11, 0.1);
  for (float& v : f.values)
    v = 5.0f;                                                     // above the range
  f.values[5 * 11 + 5] = std::numeric_limits<float>::quiet_NaN(); // node (0.5, 0.5)
  ui::PixelGrid g;
  g.step = 0.05;
  g.width = 21; // x = 0 .. 1, not mirrored
  g.height = 21;
  g.x0 = 0;
  g.Y0 = 0;
  std::vector<std::uint32_t> image(21 * 21);
  ui::resample_field(f, false, 11, {-1, 1}, true, g, image.data(), 21);
  const auto& table = ui::colour_table(true);
  EXPECT_EQ(image[0], 0xff000000u | table[255]);
  EXPECT_EQ(image[10 * 21 + 10], 0xff000000u | ui::kNanColour); // at the NaN node
  EXPECT_EQ(image[0 * 21 + 20], 0xff000000u | table[255]);      // x = 1: the edge node
  // Beyond the outer nodes: the edge value (x = 1.5 reads the node at x = 1).
  g.x0 = 1.5;
  g.width = 1;
  std::uint32_t beyond = 0;
  ui::resample_field(f, false, 11, {-1, 1}, true, g, &beyond, 1);
  EXPECT_EQ(beyond, 0xff000000u | table[255]);
}

} // namespace

TEST(Resample, WholeWidthFrameIsDrawnWhereItsNodesAreNotMirrored) {
  // A sliding punch's frame: 201 x 51 nodes over x in [-2, 2] at d/50, the
  // field centred at x = 0.3 (not symmetric about x = 0), in 950 px.
  for (FieldKind k : {FieldKind::SigmaYY, FieldKind::U}) {
    const Outcome o = check(k, 201, 51, 0.02, 950, true, 0.3);
    ASSERT_GT(o.pixels, 10000);
    EXPECT_EQ(o.worse, 0) << to_string(k);
    EXPECT_LE(static_cast<double>(o.off_by_one) / static_cast<double>(o.pixels), allowed_off_by_one(0.02))
        << to_string(k);
  }
}
