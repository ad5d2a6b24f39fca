// The painted field view on a HiDPI screen (device pixel ratio 2: this
// program runs with QT_SCALE_FACTOR=2, tests/gui/CMakeLists.txt): the field
// is resampled at the device pixels, so a field with detail finer than two
// device pixels shows it. The reference is a second field view twice the
// size, drawn into an image of ratio 1 (grabView()): the same device pixels,
// the same fit (fit_view is linear in the size, exactly: factors of 2), so
// the same world point at every device pixel centre and the same colours. The
// picture the view gave before, the field resampled at the widget's pixels
// and drawn twice as large, is checked to differ grossly from it (what the
// test tells apart). A second reference, of the view's own code free: the
// bilinear interpolant of the nodes evaluated here at each device pixel's
// centre (worldAt of it), through the colour table's 256 bins.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include <gtest/gtest.h>

#include <QImage>
#include <QPixmap>

#include "indentlab/frame.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/ui/field_style.hpp"

namespace {

using namespace indentlab;

constexpr int kW = 320, kH = 200; // the widget, logical pixels (640 x 400 device pixels)

/// sigma_yy = sin(2 pi x / L) sin(2 pi y / L) on 801 x 401 nodes, h = d/400
/// (x in [0, 2] mirrored, depth [0, 1]); t = 0 and no punch face, so no
/// front, punch or contact is drawn over it (only the surface line at y = 0).
Frame sine_frame(double L) {
  Frame f;
  f.nx = 801;
  f.ny = 401;
  f.h = 0.0025;
  f.field = FieldKind::SigmaYY;
  f.values.resize(static_cast<size_t>(f.nx) * static_cast<size_t>(f.ny));
  const double k = 2 * std::numbers::pi / L;
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i)
      f.values[static_cast<size_t>(j) * static_cast<size_t>(f.nx) + static_cast<size_t>(i)] =
          static_cast<float>(std::sin(k * i * f.h) * std::sin(k * j * f.h));
  return f;
}

/// Per pixel the largest difference of the R, G, B values (0-255).
int channel_difference(QRgb a, QRgb b) {
  return std::max(
      {std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
}

struct Difference {
  long pixels = 0, differing = 0; ///< compared; differing by more than one colour bin
  long unequal = 0;               ///< differing at all
  double mean = 0;                ///< mean channel_difference
};

/// The largest difference of a channel between two adjacent bins of the
/// signed colour table: a pixel within it of the reference's is within one
/// bin of it.
int bin_step() {
  const auto& table = ui::colour_table(true);
  int step = 0;
  for (size_t k = 1; k < table.size(); ++k)
    step = std::max(step, channel_difference(table[k - 1], table[k]));
  return step;
}

/// a against b over the device pixels of `region` (device pixels).
Difference compare(const QImage& a, const QImage& b, const QRect& region) {
  const int one_bin = bin_step();
  Difference d;
  double sum = 0;
  for (int y = region.top(); y <= region.bottom(); ++y)
    for (int x = region.left(); x <= region.right(); ++x) {
      const int c = channel_difference(a.pixel(x, y), b.pixel(x, y));
      ++d.pixels;
      d.differing += c > one_bin;
      d.unequal += c > 0;
      sum += c;
    }
  d.mean = d.pixels ? sum / static_cast<double>(d.pixels) : 0.0;
  return d;
}

/// A painter field view (the section resampled by the view) of `w` x `h`
/// logical pixels with the colour range [-1, 1].
void set_up(gui::FieldView& view, int w, int h) {
  view.resize(w, h);
  view.options().follow_range = false;
  view.options().range_min = -1;
  view.options().range_max = 1;
}

/// The colour of the bilinear interpolant of f's nodes at (x, depth) (x
/// mirrored: sigma_yy is even in x), 256 bins over [-1, 1], the ends saturating.
int bin_at(const Frame& f, double x, double depth) {
  const double s = std::fabs(x) / f.h, t = depth / f.h;
  const int i = std::min(f.nx - 2, static_cast<int>(s)), j = std::min(f.ny - 2, static_cast<int>(t));
  const double a = s - i, b = t - j;
  auto at = [&](int ii, int jj) {
    return static_cast<double>(
        f.values[static_cast<size_t>(jj) * static_cast<size_t>(f.nx) + static_cast<size_t>(ii)]);
  };
  const double v =
      (1 - b) * ((1 - a) * at(i, j) + a * at(i + 1, j)) + b * ((1 - a) * at(i, j + 1) + a * at(i + 1, j + 1));
  return std::clamp(static_cast<int>(std::floor((v + 1) * 128)), 0, 255);
}

/// How many pixels of `image` in `region` (device pixels, ratio 2) have not
/// the colour of the interpolant at their centre, nor that of a neighbouring
/// bin; `inexact`: how many have not that colour.
long off_the_interpolant(const QImage& image, const QRect& region, const gui::FieldView& view, const Frame& f,
                         long& inexact) {
  inexact = 0;
  const auto& table = ui::colour_table(true);
  long off = 0;
  for (int y = region.top(); y <= region.bottom(); ++y)
    for (int x = region.left(); x <= region.right(); ++x) {
      const auto w = view.worldAt(QPointF(0.5 * (x + 0.5), 0.5 * (y + 0.5)));
      if (!w) {
        ++off;
        continue;
      }
      const int k = bin_at(f, (*w)[0], (*w)[1]);
      const QRgb got = image.pixel(x, y) & 0xffffffu;
      inexact += got != (table[static_cast<size_t>(k)] & 0xffffffu);
      bool near = false;
      for (int n = std::max(0, k - 1); n <= std::min(255, k + 1); ++n)
        near = near || got == (table[static_cast<size_t>(n)] & 0xffffffu);
      off += !near;
    }
  return off;
}

TEST(FieldViewHiDpi, TheFieldIsResampledAtDevicePixels) {
  gui::FieldView view(nullptr, true), twice(nullptr, true);
  set_up(view, kW, kH);
  set_up(twice, 2 * kW, 2 * kH);
  ASSERT_DOUBLE_EQ(view.devicePixelRatioF(), 2.0) << "run with QT_SCALE_FACTOR=2 (its ctest registration)";
  view.showFrame(sine_frame(0.0025)); // a first frame for the fit: the period follows from it
  const double px_per_d = 2.0 * (view.widgetAt(1, 0).x() - view.widgetAt(0, 0).x()); // device pixels
  // A period of about 3 device pixels (9.1 nodes at this size: the bilinear
  // interpolant of the nodes still shows it).
  const double L = 3.0 / px_per_d;
  ASSERT_GT(L, 8 * 0.0025);
  const Frame f = sine_frame(L);
  view.showFrame(f);
  twice.showFrame(f);

  const QImage shown = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
  ASSERT_EQ(shown.size(), QSize(2 * kW, 2 * kH));
  const QImage reference = twice.grabView().convertToFormat(QImage::Format_RGB32);
  ASSERT_EQ(reference.size(), shown.size());
  ASSERT_DOUBLE_EQ(reference.devicePixelRatio(), 1.0);
  // What the view showed before: resampled at the widget's pixels, each
  // drawn as 2 x 2 device pixels.
  const QImage upscaled = view.grabView()
                              .scaled(2 * kW, 2 * kH, Qt::IgnoreAspectRatio, Qt::FastTransformation)
                              .convertToFormat(QImage::Format_RGB32);

  // The field's rectangle, x in [-2, 2], depth [0, 1], less 3 widget pixels
  // a side (the surface line's pen of 1.5 px, antialiased, along the top).
  const QPointF tl = 2.0 * view.widgetAt(-2, 0), br = 2.0 * view.widgetAt(2, 1);
  const QRect region(
      QPoint(static_cast<int>(std::ceil(tl.x())) + 6, static_cast<int>(std::ceil(tl.y())) + 6),
      QPoint(static_cast<int>(std::floor(br.x())) - 7, static_cast<int>(std::floor(br.y())) - 7));
  ASSERT_GT(region.width(), 400);
  ASSERT_GT(region.height(), 100);

  const Difference now = compare(shown, reference, region), before = compare(upscaled, reference, region);
  std::printf("period %.2f device px; %ld pixels: at device pixels %ld differ (%ld by more than a colour "
              "bin of %d); the 2x upscale %ld (mean %.1f)\n",
              L * px_per_d, now.pixels, now.unequal, now.differing, bin_step(), before.differing,
              before.mean);
  // The tolerance: each pixel within one colour bin of the reference's, and
  // at most 1 in 1000 differing at all. The two views give resample_field
  // the same pixel centres (measured: no pixel differs); an arithmetic that
  // rounds a centre's last bit otherwise may move a value across a bin edge
  // into the next bin, never further.
  EXPECT_EQ(now.differing, 0) << "the field as the reference shows it, to a colour bin";
  EXPECT_LE(now.unequal, now.pixels / 1000);
  EXPECT_GT(before.differing, now.pixels / 2) << "the old picture (a 2x upscale) is told apart";
  // Against the interpolant: every pixel in its bin or the next (a value
  // within rounding of a bin edge; the view's float arithmetic differs from
  // this double one), as test_resample checks resample_field itself.
  long inexact_now = 0, inexact_before = 0;
  const long off_now = off_the_interpolant(shown, region, view, f, inexact_now),
             off_before = off_the_interpolant(upscaled, region, view, f, inexact_before);
  std::printf("against the interpolant at device pixel centres: %ld pixels not in its bin, %ld off by more "
              "than a bin (the 2x upscale %ld, %ld)\n",
              inexact_now, off_now, inexact_before, off_before);
  EXPECT_EQ(off_now, 0);
  EXPECT_GT(off_before, now.pixels / 2);
}

} // namespace
