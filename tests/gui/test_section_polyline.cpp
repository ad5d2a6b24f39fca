// The field view's lines without the inner vertices of their flat runs
// (without_flat_interior) are stroked as the whole lines are, pixel for
// pixel: surfaces of 1601 nodes flat beyond the waves with a disturbed part
// (random in place, size, sign, and with exact zeros inside it), thinned as
// the view thins them, placed at random sub-pixel offsets and scales, under
// a clip, over a picture that is not uniform, with the view's pens (1.5 and
// 2 px, the contact's 5 px with flat caps, the Rayleigh mark's 2.5 px) and a
// translucent one, into RGB32 and premultiplied ARGB32 images. The
// reference is Qt's stroke of the whole polyline; and the runs must lose
// vertices, or the comparison would show nothing.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <QPen>
#include <QPolygonF>

#include "gui_harness.hpp"
#include "indentlab/gui/polyline_clip.hpp"
#include "indentlab/gui/section_polyline.hpp"
#include "stroke_compare.hpp"

namespace {

using indentlab::gui::append_thinned;
using indentlab::gui::without_flat_interior;
using indentlab::gui::testing::differing_pixels;
using indentlab::gui::testing::thinned_front;

constexpr int kW = 514, kH = 258; // the section of bench_gui's 1500 x 950 window at d/400

/// A surface of n nodes across [x0, x0 + width] px at height y0, flat but
/// for a disturbed part of random place and size, thinned as the view does.
QPolygonF surface(std::mt19937& rng, int n, double x0, double width, double y0, double amplitude) {
  std::uniform_real_distribution<double> u(0, 1);
  const double centre = u(rng), half = 0.4 * u(rng);
  QPolygonF poly;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    double dy = 0;
    if (std::fabs(s - centre) < half && u(rng) > 0.1) // an exact zero now and then inside it
      dy = amplitude * std::cos(7 * (s - centre) / half) * (0.5 + u(rng));
    append_thinned(poly, QPointF(x0 + width * s, y0 + dy));
  }
  return poly;
}

QImage stroke(const QPolygonF& poly, const QPen& pen, QImage::Format format, const QRectF& clip) {
  return indentlab::gui::testing::stroke_on_pattern(poly, pen, kW, kH, format, clip);
}

TEST(SectionPolyline, FlatRunsLoseTheirInnerVerticesAndTheStrokeStaysTheSame) {
  std::mt19937 rng(1601);
  std::uniform_real_distribution<double> u(0, 1);
  long before = 0, after = 0, cases = 0;
  for (int t = 0; t < 60; ++t) {
    const double x0 = -20 + 40 * u(rng), width = 480 + 80 * u(rng), y0 = 10 + 0.8 * kH * u(rng);
    const QPolygonF whole = surface(rng, t % 4 == 0 ? 201 : 1601, x0, width, y0, (u(rng) - 0.5) * 60);
    const QPolygonF fewer = without_flat_interior(whole);
    before += whole.size();
    after += fewer.size();
    const QPen pen = indentlab::gui::testing::section_pen(t);
    const QRectF clip(3.3 + 5 * u(rng), 2.7 + 5 * u(rng), kW - 12.4, kH - 9.1);
    for (const QImage::Format format : {QImage::Format_RGB32, QImage::Format_ARGB32_Premultiplied}) {
      EXPECT_EQ(differing_pixels(stroke(whole, pen, format, clip), stroke(fewer, pen, format, clip)), 0)
          << "case " << t << " pen " << pen.widthF() << " format " << format;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 120);
  EXPECT_LT(after, before / 2) << "the flat runs lost too few vertices to test anything";
}

// The view strokes only the part of a line that can reach its clip
// (polyline_span with polyline_margin): fronts that run out of the clip and
// back, that lie wholly beyond it (nothing drawn), surfaces wider than a
// zoomed view, with the view's pens (square caps and bevel joins but the
// contact's flat caps). The reference: Qt's stroke of the whole line.
TEST(SectionPolyline, LinesBeyondTheClipLoseTheirOuterSegmentsAndTheStrokeStaysTheSame) {
  std::mt19937 rng(181);
  std::uniform_real_distribution<double> u(0, 1);
  long cases = 0, dropped = 0, empty = 0;
  for (int t = 0; t < 80; ++t) {
    const QRectF clip(3.3 + 5 * u(rng), 2.7 + 5 * u(rng), kW - 12.4, kH - 9.1);
    QPolygonF whole;
    if (t % 4 == 3) { // a surface of a view zoomed in: beyond both sides
      whole = without_flat_interior(
          surface(rng, 1601, -900 * u(rng), kW + 1800 * u(rng), 10 + 0.8 * kH * u(rng), (u(rng) - 0.5) * 60));
    } else { // a front about the surface's centre, radius from inside the view to far beyond it
      const double r = (t % 4 == 2 ? 2.0 + 4 * u(rng) : 0.1 + 1.2 * u(rng)) * kW;
      whole = thinned_front(0.5 * kW + 40 * (u(rng) - 0.5), 8 + 20 * u(rng), r, 0.3 * u(rng),
                            M_PI - 0.3 * u(rng));
    }
    QPen pen(QColor(140, 242, 217), 1.5);
    switch (t % 5) {
    case 1: pen = QPen(QColor(204, 212, 224), 2.0); break;
    case 2: pen = QPen(QColor(255, 209, 64), 5.0), pen.setCapStyle(Qt::FlatCap); break;
    case 3: pen = QPen(Qt::white, 2.5); break;
    case 4: pen = QPen(QColor(250, 140, 217, 140), 1.5); break;
    default: break;
    }
    const indentlab::gui::PolylineSpan span =
        indentlab::gui::polyline_span(whole, clip, indentlab::gui::polyline_margin(pen));
    const QPolygonF part = span.empty() ? QPolygonF() : whole.mid(span.first, span.last - span.first + 1);
    dropped += whole.size() - part.size();
    empty += part.isEmpty();
    for (const QImage::Format format : {QImage::Format_RGB32, QImage::Format_ARGB32_Premultiplied}) {
      EXPECT_EQ(differing_pixels(stroke(whole, pen, format, clip), stroke(part, pen, format, clip)), 0)
          << "case " << t << " pen " << pen.widthF() << " format " << format;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 160);
  EXPECT_GT(empty, 10) << "too few lines wholly beyond the clip to test anything";
  EXPECT_GT(dropped, 80 * 40) << "too few segments dropped to test anything";
}

TEST(SectionPolyline, KeepsTheEndsOfRunsAndEveryTurn) {
  // A run's first and last vertex stay; a vertex where the line turns
  // back along the same y stays (dropping it would shorten the line).
  const QPolygonF line{{0, 5}, {1, 5}, {2, 5}, {3, 5}, {3, 6}, {4, 6}, {9, 6}, {2, 6}, {1, 6}};
  const QPolygonF want{{0, 5}, {3, 5}, {3, 6}, {9, 6}, {1, 6}};
  EXPECT_EQ(without_flat_interior(line), want);
  const QPolygonF two{{0, 1}, {5, 1}};
  EXPECT_EQ(without_flat_interior(two), two);
  EXPECT_TRUE(without_flat_interior(QPolygonF()).isEmpty());
}

TEST(SectionPolyline, ThinningKeepsPointsAPixelApartAndTheLastPoint) {
  QPolygonF poly;
  for (int i = 0; i <= 100; ++i)
    append_thinned(poly, QPointF(0.3 * i, 0.0));
  EXPECT_EQ(poly.back(), QPointF(30.0, 0.0));
  for (qsizetype k = 2; k < poly.size(); ++k)
    EXPECT_GE(poly[k].x() - poly[k - 2].x(), 1.0);
}

} // namespace
