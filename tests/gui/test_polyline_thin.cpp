// thin_to_columns (polyline_thin.hpp): a polyline cut, in each run of
// consecutive points in one device pixel column, to the run's first,
// lowest, highest and last points. Checked against a brute-force cut of the
// same runs (every column's points scanned for their extremes): random
// walks that turn back in x, dense monotone curves, device pixel ratios 1,
// 1.5 and 2 with offsets; runs shorter than kThinMinRun kept whole (a
// polyline of few points to a column comes back unchanged); the columns
// read from the painter's transform (device pixels at a device pixel ratio
// of 2). And synthetic strokes, against Qt's stroke of every point (the
// reference): a sine, a sine with noise and a spiky curve of 1601 points,
// 2 px antialiased, in plots of 150 to 420 px at DPR 1 and 2: every
// column's inked vertical extent within the other's of the columns within
// the pen's half width (extent_excess), and the pixels that differ held to
// the bounds measured (test_thinned_plots does the same on the presets' own
// curves). A plant that dropped each column's lowest point failed the
// brute-force comparison, the extremes' check and the extents of the noisy
// and spiky curves (by 8-153 px).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <QPen>
#include <QPolygonF>
#include <QTransform>

#include "indentlab/gui/polyline_thin.hpp"
#include "stroke_compare.hpp"

namespace {

using indentlab::gui::DeviceColumns;
using indentlab::gui::kThinMinRun;
using indentlab::gui::thin_to_columns;
namespace gt = indentlab::gui::testing;

/// The brute-force cut: every run of one column (floor(scale x + offset)),
/// its extremes found by scanning the run, the kept indices sorted.
QPolygonF brute_force_thin(const QPolygonF& poly, double scale, double offset) {
  QPolygonF out;
  std::vector<long long> col;
  for (const QPointF& q : poly)
    col.push_back(static_cast<long long>(std::floor(scale * q.x() + offset)));
  size_t i = 0;
  while (i < col.size()) {
    size_t j = i;
    while (j + 1 < col.size() && col[j + 1] == col[i])
      ++j;
    std::vector<size_t> keep;
    if (j - i + 1 < static_cast<size_t>(kThinMinRun)) {
      for (size_t k = i; k <= j; ++k)
        keep.push_back(k);
    } else {
      size_t lo = i, hi = i; // lo: largest y (lowest on screen); the earliest of ties
      for (size_t k = i; k <= j; ++k) {
        if (poly[k].y() > poly[lo].y()) lo = k;
        if (poly[k].y() < poly[hi].y()) hi = k;
      }
      keep = {i, lo, hi, j};
      std::sort(keep.begin(), keep.end());
      keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    }
    for (size_t k : keep)
      out.append(poly[static_cast<qsizetype>(k)]);
    i = j + 1;
  }
  return out;
}

enum class Walk { Monotone, TurningBack, Spiky };

QPolygonF random_polyline(Walk kind, int n, double x_span, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  QPolygonF poly;
  double x = 3.3, y = 100;
  for (int k = 0; k < n; ++k) {
    switch (kind) {
    case Walk::Monotone: x += x_span / n; break;
    case Walk::TurningBack: x += (u(rng) - 0.35) * 3 * x_span / n; break;
    case Walk::Spiky: x += x_span / n * (k % 7 == 0 ? 0 : 1); break; // some points at one x
    }
    y = kind == Walk::Spiky ? 100 + 30 * std::sin(0.05 * k) + (k % 13 == 0 ? 60 * g(rng) : 0)
                            : y + 4 * g(rng);
    if (k % 29 == 0) y = std::round(y); // exact ties of y within a column
    poly.append(QPointF(x, y));
  }
  return poly;
}

} // namespace

TEST(PolylineThin, CutsEachColumnsRunToItsFirstLowestHighestLast) {
  int cases = 0;
  for (Walk kind : {Walk::Monotone, Walk::TurningBack, Walk::Spiky})
    for (double scale : {1.0, 1.5, 2.0})
      for (double offset : {0.0, 0.25, 7.0})
        for (double per_column : {0.7, 3.0, 10.0}) {
          const int n = 1601;
          const QPolygonF poly =
              random_polyline(kind, n, n / (per_column * scale), static_cast<unsigned>(11 * cases + 3));
          const QPolygonF thinned = thin_to_columns(poly, DeviceColumns{scale, offset});
          const QPolygonF expected = brute_force_thin(poly, scale, offset);
          ASSERT_EQ(thinned.size(), expected.size()) << "case " << cases;
          for (qsizetype k = 0; k < expected.size(); ++k) {
            ASSERT_EQ(thinned[k], expected[k]) << "case " << cases << ", point " << k;
          }
          if (per_column >= 10) {
            EXPECT_LT(thinned.size(), n / 2) << "a dense polyline is thinned";
          }
          ++cases;
        }
  EXPECT_EQ(cases, 81);
}

TEST(PolylineThin, EveryColumnKeepsItsExtremes) {
  // Independently of the cut's order: the y extent of each column's points is the input's.
  for (double scale : {1.0, 2.0}) {
    const QPolygonF poly = random_polyline(Walk::TurningBack, 4000, 300 / scale, 5);
    const QPolygonF thinned = thin_to_columns(poly, DeviceColumns{scale, 0});
    auto extents = [&](const QPolygonF& p) {
      std::vector<std::pair<double, double>> e(2000, {1e300, -1e300});
      for (const QPointF& q : p) {
        auto& c = e.at(static_cast<size_t>(std::floor(scale * q.x())) + 500);
        c = {std::min(c.first, q.y()), std::max(c.second, q.y())};
      }
      return e;
    };
    EXPECT_EQ(extents(poly), extents(thinned)) << "scale " << scale;
  }
}

TEST(PolylineThin, FewPointsToAColumnComeBackUnchanged) {
  // Up to kThinMinRun - 1 points in every column (a surface curve at d/100):
  // the same polyline, so the same pixels.
  for (double scale : {1.0, 2.0}) {
    QPolygonF poly;
    for (int k = 0; k < 1601; ++k)
      poly.append(QPointF(0.3 + k / ((kThinMinRun - 1) * scale), 50 + 40 * std::sin(0.37 * k)));
    EXPECT_EQ(thin_to_columns(poly, DeviceColumns{scale, 0}), poly);
  }
}

TEST(PolylineThin, ColumnsAreThePaintersDevicePixels) {
  QImage img(200, 100, QImage::Format_ARGB32_Premultiplied);
  img.setDevicePixelRatio(2);
  QPainter p(&img);
  DeviceColumns c;
  ASSERT_TRUE(DeviceColumns::of(p.combinedTransform(), c));
  EXPECT_EQ(c.scale, 2);
  EXPECT_EQ(c.column(10.4), 20);
  EXPECT_EQ(c.column(10.6), 21);
  p.translate(3.25, 0);
  ASSERT_TRUE(DeviceColumns::of(p.combinedTransform(), c));
  EXPECT_EQ(c.column(0), 6);
  p.rotate(30);
  EXPECT_FALSE(DeviceColumns::of(p.combinedTransform(), c)) << "a rotated painter has no columns";
}

namespace {

/// 1601 points over the data rectangle of a plot w wide (as the surface
/// curves at d/400 late in a run): a sine, a sine with noise, spikes.
QPolygonF synthetic(int kind, const QRectF& a, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  QPolygonF poly;
  for (int k = 0; k < 1601; ++k) {
    const double s = k / 1600.0, x = a.left() + s * a.width();
    double y = a.center().y() + 0.35 * a.height() * std::sin(9 * s);
    if (kind == 1) y += 0.04 * a.height() * g(rng);
    if (kind == 2 && k % 41 == 0) y += 0.4 * a.height() * g(rng);
    poly.append(QPointF(x, y));
  }
  return poly;
}

} // namespace

/// The bounds per kind (sine, noisy, spiky), 1.25 times the largest
/// measured over the sizes and device pixel ratios (this test's printout):
/// pixels a device column beyond kFaintLevel 0.11, 2.35, 9.72; beyond
/// kClearLevel 0, 0.64, 4.72 (the spiky curve at 254 px and DPR 1, about
/// 7 points to a column). The spikes' flanks move by part of a pixel
/// where the point next to a spike is not its column's first, lowest,
/// highest or last: a spiky curve differs most.
constexpr double kFaintPerColumn[] = {0.14, 2.94, 12.2}, kClearPerColumn[] = {0, 0.8, 5.9};

TEST(PolylineThin, SyntheticStrokesMatchQtsStrokeOfEveryPoint) {
  QPen pen(Qt::black, 2.0);
  pen.setCapStyle(Qt::FlatCap);
  pen.setJoinStyle(Qt::RoundJoin);
  for (int kind : {0, 1, 2})
    for (QSize size : {QSize(150, 140), QSize(254, 361), QSize(420, 260)})
      for (qreal dpr : {1.0, 2.0}) {
        const QRectF a(40, 20, size.width() - 50, size.height() - 45), clip = a.adjusted(-1, -1, 1, 1);
        const QPolygonF poly = synthetic(kind, a, static_cast<unsigned>(size.width() + kind));
        const QImage exact = gt::stroke_curve(poly, pen, size.width(), size.height(), dpr, clip, false);
        const QImage thin = gt::stroke_curve(poly, pen, size.width(), size.height(), dpr, clip, true);
        const double columns = exact.width();
        const double faint =
            static_cast<double>(gt::pixel_difference(exact, thin, gt::kFaintLevel).over) / columns;
        const double clear =
            static_cast<double>(gt::pixel_difference(exact, thin, gt::kClearLevel).over) / columns;
        const int excess = gt::extent_excess(exact, thin, gt::kInkLevel, gt::reach(pen, dpr));
        std::printf(
            "synthetic %d, %dx%d, dpr %.0f: a device column %.2f pixels beyond %d levels, %.2f beyond %d; "
            "extent excess %d px\n",
            kind, size.width(), size.height(), dpr, faint, gt::kFaintLevel, clear, gt::kClearLevel, excess);
        SCOPED_TRACE("synthetic " + std::to_string(kind) + ", " + std::to_string(size.width()) + " px, dpr " +
                     std::to_string(dpr));
        EXPECT_LE(excess, gt::kExtentSlack) << "a column's extreme dropped";
        EXPECT_LE(faint, kFaintPerColumn[kind]);
        EXPECT_LE(clear, kClearPerColumn[kind]);
      }
}
