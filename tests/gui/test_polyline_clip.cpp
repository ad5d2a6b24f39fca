// draw_clipped_polyline (polyline_clip.hpp): a plot's curve stroked without
// the points beyond its clip is, inside the clip, pixel for pixel Qt's
// stroke of the whole polyline (the reference: QPainter::drawPolyline of
// every point, as the plots drew before). Plot widths of 120 to 777 px,
// smooth and spiky data of 1601 points (the surface nodes at d/400), noise,
// zoomed so that most points lie left and right of the clip, the x order
// reversed, the live curves' solid pen and a wide one, dashed and dotted
// pens (which keep their leading points); and the span itself: only points
// beyond the margin are left out, the nearest of them kept. The clip in y
// too: a V (the punch face) from above the clip into it and out again,
// solid, dotted and dashed. Level runs merged (merge_level_runs): surface
// curves exactly level off the contact or beyond the front, solid pens of
// 1 to 7 px (1 px is not merged) with every join and cap, in view and zoomed, against the
// whole polyline. And a Plot's own
// clip (Plot::draw_lines passes it): a straight curve from far left of the
// plot's x range to far right of it colours every pixel column of its data
// rectangle, in either x order.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <QImage>
#include <QPainter>
#include <QPen>
#include <QPolygonF>

#include "gui_harness.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/gui/polyline_clip.hpp"

using indentlab::gui::testing::differing_pixels;

namespace {

using indentlab::gui::draw_clipped_polyline;
using indentlab::gui::polyline_margin;
using indentlab::gui::polyline_span;

enum class Data { Smooth, Spiky, Noise };

/// n points over x in [x0, x1] (device pixels) of the kind asked, y about the middle of a plot h high.
QPolygonF curve(Data kind, int n, double x0, double x1, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  QPolygonF poly;
  for (int k = 0; k < n; ++k) {
    const double x = x0 + (x1 - x0) * k / (n - 1);
    double y = 0.5 * h + 0.3 * h * std::sin(x / 17.0);
    if (kind == Data::Spiky && k % 37 == 0) y += 0.4 * h * g(rng);
    if (kind == Data::Noise) y = 0.5 * h + 0.15 * h * g(rng);
    poly.append(QPointF(x, y));
  }
  return poly;
}

QPen plot_pen(Qt::PenStyle style, double width) {
  QPen pen(QColor(200, 40, 40));
  pen.setWidthF(width);
  pen.setStyle(style);
  pen.setCapStyle(Qt::FlatCap);
  pen.setJoinStyle(Qt::RoundJoin);
  return pen;
}

/// How a test strokes the polyline: whole, or through draw_clipped_polyline
/// clipped in x alone or in x and y (the clip rectangle).
enum class Drawn { Whole, ClippedInX, ClippedInRect };

/// The polyline as a plot strokes it (clip to the data rectangle widened by
/// a pixel, antialiased).
QImage stroke(const QPolygonF& poly, const QPen& pen, int w, int h, Drawn how) {
  QImage img(w, h, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::white);
  QPainter p(&img);
  const QRectF clip = QRectF(40, 20, w - 50, h - 40).adjusted(-1, -1, 1, 1);
  p.setClipRect(clip);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setPen(pen);
  switch (how) {
  case Drawn::Whole: p.drawPolyline(poly); break;
  case Drawn::ClippedInX: draw_clipped_polyline(p, poly, clip.left(), clip.right()); break;
  case Drawn::ClippedInRect: draw_clipped_polyline(p, poly, clip); break;
  }
  return img;
}

/// A surface curve as the plots get it: exactly level (y0) beyond |x - c| >
/// reach (a contact stress off the contact, a displacement beyond the P
/// front), a cusp or waves within; n points over [x0, x1].
QPolygonF level_and_cusp(int n, double x0, double x1, double c, double reach, double y0, double depth,
                         bool waves) {
  QPolygonF poly;
  for (int k = 0; k < n; ++k) {
    const double x = x0 + (x1 - x0) * k / (n - 1), r = std::abs(x - c) / reach;
    double y = y0;
    if (r < 1) y = waves ? y0 + depth * (1 - r) * std::cos(9 * r) : y0 + depth * (1 - std::sqrt(r));
    poly.append(QPointF(x, y));
  }
  return poly;
}

long coloured_pixels(const QImage& a) {
  long n = 0;
  for (int y = 0; y < a.height(); ++y) {
    const auto* r = reinterpret_cast<const QRgb*>(a.constScanLine(y));
    for (int x = 0; x < a.width(); ++x)
      n += r[x] != qRgb(255, 255, 255);
  }
  return n;
}

} // namespace

TEST(PolylineClip, TheStrokeInsideTheClipIsTheWholePolylines) {
  const int h = 361;
  int cases = 0;
  for (int w : {120, 254, 777})
    for (Data kind : {Data::Smooth, Data::Spiky, Data::Noise})
      for (double zoom : {1.0, 12.0}) // the curve's x extent over the plot's
        for (bool reversed : {false, true}) {
          // Centred a little off the middle: more points beyond one side than the other.
          const double c = 0.45 * w, half = 0.5 * zoom * w;
          // Noise: 801 points (its overlapping strokes are slow to fill).
          QPolygonF poly = curve(kind, kind == Data::Noise ? 801 : 1601, reversed ? c + half : c - half,
                                 reversed ? c - half : c + half, h, static_cast<unsigned>(w + 7 * cases));
          // The live curves' pen; a wide one on the spiky data (its joins reach far).
          std::vector<QPen> pens{plot_pen(Qt::SolidLine, 2.0)};
          if (kind == Data::Spiky) pens.push_back(plot_pen(Qt::SolidLine, 7.0));
          for (const QPen& pen : pens) {
            const QImage whole = stroke(poly, pen, w, h, Drawn::Whole),
                         clipped = stroke(poly, pen, w, h, Drawn::ClippedInX);
            ASSERT_GT(coloured_pixels(whole), 200) << w << " px";
            EXPECT_EQ(differing_pixels(whole, clipped), 0)
                << w << " px, data " << static_cast<int>(kind) << ", zoom " << zoom << ", reversed "
                << reversed << ", pen width " << pen.widthF();
            ++cases;
          }
        }
  EXPECT_EQ(cases, 3 * 3 * 2 * 2 + 3 * 2 * 2);
}

TEST(PolylineClip, ADashedPenLosesOnlyItsTrailingPoints) {
  // Its pattern runs from the first point: the leading points stay (a dash
  // offset for the dropped length did not give the same pixels, measured),
  // the trailing ones beyond the clip go.
  const int h = 361;
  int cases = 0;
  for (int w : {120, 254, 777})
    for (Data kind : {Data::Smooth, Data::Spiky})
      for (bool reversed : {false, true}) {
        const double c = 0.45 * w, half = 6.0 * w;
        const QPolygonF poly = curve(kind, 1601, reversed ? c + half : c - half,
                                     reversed ? c - half : c + half, h, static_cast<unsigned>(w + cases));
        for (Qt::PenStyle style : {Qt::DashLine, Qt::DotLine}) {
          const QPen pen = plot_pen(style, 1.5);
          EXPECT_EQ(differing_pixels(stroke(poly, pen, w, h, Drawn::Whole),
                                     stroke(poly, pen, w, h, Drawn::ClippedInX)),
                    0)
              << w << " px, data " << static_cast<int>(kind) << ", reversed " << reversed << ", style "
              << static_cast<int>(style);
          ++cases;
        }
      }
  EXPECT_EQ(cases, 3 * 2 * 2 * 2);
}

TEST(PolylineClip, TheSpanLeavesOutOnlyPointsBeyondTheMargin) {
  const QPolygonF poly = curve(Data::Smooth, 1601, -1000, 2000, 300, 1); // 1.875 px apart
  const double left = 0, right = 400, margin = polyline_margin(plot_pen(Qt::SolidLine, 2.0));
  EXPECT_DOUBLE_EQ(margin, 3.0);
  const auto s = polyline_span(poly, left, right, margin);
  ASSERT_FALSE(s.empty());
  // The kept ends are the nearest points beyond the margin; all between are kept.
  EXPECT_LT(poly[s.first].x(), left - margin);
  EXPECT_GE(poly[s.first + 1].x(), left - margin);
  EXPECT_GT(poly[s.last].x(), right + margin);
  EXPECT_LE(poly[s.last - 1].x(), right + margin);
  // About 400 / 1.875 points in view of 1601.
  EXPECT_LT(s.last - s.first, 240);
  EXPECT_GT(s.last - s.first, 210);
}

TEST(PolylineClip, ALineWhollyBeyondOneSideIsNotDrawnOneAcrossIsKept) {
  QPolygonF left_only, across;
  for (int k = 0; k < 50; ++k)
    left_only.append(QPointF(-100 + k, 10 + k % 3));
  EXPECT_TRUE(polyline_span(left_only, 0, 100, 3).empty());
  across << QPointF(-50, 0) << QPointF(150, 10); // one segment through the whole clip
  const auto s = polyline_span(across, 0, 100, 3);
  EXPECT_EQ(s.first, 0);
  EXPECT_EQ(s.last, 1);
}

TEST(PolylineClip, APlotsCurveBeyondItsRangeCrossesTheWholeDataRectangle) {
  for (const bool reversed : {false, true}) {
    SCOPED_TRACE(reversed ? "x decreasing" : "x increasing");
    indentlab::gui::Plot plot(QStringLiteral("line"), QStringLiteral("x"), QStringLiteral("y"));
    plot.resize(520, 300);
    plot.setXRange(-1, 1);
    plot.setYRange(-1, 1);
    indentlab::gui::PlotSeries* line = plot.addSeries(QStringLiteral("y = 0.3"), QColor(255, 0, 0));
    line->setInLegend(false);
    QList<QPointF> points; // x in [-8, 8]: 15 of every 16 points beyond the range
    for (int k = 0; k <= 1600; ++k)
      points.append(QPointF(reversed ? 8.0 - 0.01 * k : -8.0 + 0.01 * k, 0.3));
    line->replace(points);
    const QImage image = plot.grab().toImage().convertToFormat(QImage::Format_ARGB32);
    const QRectF data = plot.dataRect();
    const int row = static_cast<int>(std::lround(plot.toWidget(QPointF(0, 0.3)).y()));
    ASSERT_GT(data.width(), 300);
    int missing = 0, columns = 0;
    for (int x = static_cast<int>(std::ceil(data.left())) + 2; x <= static_cast<int>(data.right()) - 2; ++x) {
      const QRgb c = image.pixel(x, row);
      missing += !(qRed(c) > 200 && qGreen(c) < 80 && qBlue(c) < 80);
      ++columns;
    }
    EXPECT_EQ(missing, 0) << "of " << columns << " columns at row " << row;
  }
}

TEST(PolylineClip, LevelRunsMergedStrokeTheSamePixels) {
  // Solid pens of every join and cap, 1 to 7 px; the contact stress's cusp
  // and the displacement's waves; in view and zoomed 4x; either x order.
  const int w = 254, h = 361;
  int cases = 0;
  for (const bool waves : {false, true})
    for (const double zoom : {1.0, 4.0})
      for (const bool reversed : {false, true}) {
        const double c = 0.5 * w, half = 0.5 * zoom * (w - 50);
        QPolygonF poly = level_and_cusp(1601, c - half, c + half, c + 3, 0.3 * half, 0.3 * h, 0.5 * h, waves);
        if (reversed) std::reverse(poly.begin(), poly.end());
        const QPolygonF merged = indentlab::gui::merge_level_runs(poly, 0, poly.size() - 1);
        ASSERT_LT(merged.size(), poly.size() / 2) << "the level runs were not merged";
        for (const double width : {1.0, 1.5, 2.0, 3.0, 7.0})
          for (const Qt::PenJoinStyle join : {Qt::RoundJoin, Qt::BevelJoin, Qt::MiterJoin})
            for (const Qt::PenCapStyle cap : {Qt::FlatCap, Qt::RoundCap, Qt::SquareCap}) {
              QPen pen = plot_pen(Qt::SolidLine, width);
              pen.setJoinStyle(join);
              pen.setCapStyle(cap);
              const QImage whole = stroke(poly, pen, w, h, Drawn::Whole);
              ASSERT_GT(coloured_pixels(whole), 300);
              EXPECT_EQ(differing_pixels(whole, stroke(poly, pen, w, h, Drawn::ClippedInRect)), 0)
                  << (waves ? "waves" : "cusp") << ", zoom " << zoom << ", reversed " << reversed
                  << ", width " << width << ", join " << join << ", cap " << cap;
              ++cases;
            }
      }
  EXPECT_EQ(cases, 2 * 2 * 2 * 5 * 3 * 3);
}

TEST(PolylineClip, MergeLevelRunsKeepsTheEndsOfEachRunAndTurnsBack) {
  QPolygonF poly;
  poly << QPointF(0, 5) << QPointF(1, 0); // into a level run of 6 points
  for (int k = 2; k <= 7; ++k)
    poly << QPointF(k, 0);
  poly << QPointF(6.5, 0) << QPointF(6, 0) << QPointF(8, 3); // turns back on the level: a run of its own
  const QPolygonF m = indentlab::gui::merge_level_runs(poly, 0, poly.size() - 1);
  const QPolygonF want{QPointF(0, 5), QPointF(1, 0),   QPointF(2, 0), QPointF(6, 0),
                       QPointF(7, 0), QPointF(6.5, 0), QPointF(6, 0), QPointF(8, 3)};
  EXPECT_EQ(m, want);
  // Four level points: nothing to leave out.
  const QPolygonF four{QPointF(0, 1), QPointF(1, 1), QPointF(2, 1), QPointF(3, 1)};
  EXPECT_EQ(indentlab::gui::merge_level_runs(four, 0, 3), four);
}

TEST(PolylineClip, SegmentsBeyondTheTopOrBottomAreLeftOut) {
  // The punch face: a V from far above the clip down into it and up again,
  // solid and dotted (which keeps its leading points, above the clip).
  const int w = 254, h = 361;
  QPolygonF v;
  for (int k = 0; k <= 800; ++k) {
    const double x = 40 + (w - 50) * k / 800.0;
    v.append(QPointF(x, 0.8 * h - 6.0 * std::abs(x - 0.5 * w)));
  }
  const QRectF clip = QRectF(40, 20, w - 50, h - 40).adjusted(-1, -1, 1, 1);
  for (const Qt::PenStyle style : {Qt::SolidLine, Qt::DotLine, Qt::DashLine}) {
    const QPen pen = plot_pen(style, 1.5);
    const QImage whole = stroke(v, pen, w, h, Drawn::Whole);
    ASSERT_GT(coloured_pixels(whole), 100);
    EXPECT_EQ(differing_pixels(whole, stroke(v, pen, w, h, Drawn::ClippedInRect)), 0) << "style " << style;
  }
  const double margin = polyline_margin(plot_pen(Qt::DotLine, 1.5));
  const auto s = polyline_span(v, clip, margin);
  ASSERT_FALSE(s.empty());
  // Kept: from the last point of the left arm above the clip to the first of the right arm above it.
  EXPECT_LT(v[s.first].y(), clip.top() - margin);
  EXPECT_GE(v[s.first + 1].y(), clip.top() - margin);
  EXPECT_LT(v[s.last].y(), clip.top() - margin);
  EXPECT_GE(v[s.last - 1].y(), clip.top() - margin);
  EXPECT_LT(s.last - s.first, v.size() / 2); // the arms are in view over 90 of their 204 px
}
