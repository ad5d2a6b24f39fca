// The field view's lines straightened (straightened(), section_polyline.hpp):
// every vertex left out lies within the tolerance of the segment that
// replaces it, checked point by point against the segment (the geometry),
// and the stroke of the straightened line against Qt's stroke of the whole
// line (the pixels), on the view's kinds of line: surfaces flat beyond the
// waves with a disturbed part, fronts (arcs of every radius the view
// shows), spiky lines and lines that turn back, with the view's pens, into
// RGB32 and premultiplied ARGB32 images.

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <QImage>
#include <QPainter>
#include <QPen>
#include <QPolygonF>

#include "indentlab/gui/section_polyline.hpp"
#include "stroke_compare.hpp"

namespace {

using indentlab::gui::append_thinned;
using indentlab::gui::kStraightenTolerance;
using indentlab::gui::straightened;
using indentlab::gui::without_flat_interior;
using indentlab::gui::testing::thinned_front;

constexpr int kW = 514, kH = 258; // the section of bench_gui's 1500 x 950 window at d/400

double distance_to_segment(QPointF q, QPointF a, QPointF b) {
  const QPointF d = b - a, e = q - a;
  const double dd = QPointF::dotProduct(d, d);
  const double s = dd > 0 ? std::clamp(QPointF::dotProduct(e, d) / dd, 0.0, 1.0) : 0.0;
  const QPointF r = e - s * d;
  return std::hypot(r.x(), r.y());
}

/// The largest distance of a vertex of `whole` from the segment of `fewer`
/// that replaces it; -1 if `fewer` is not a subsequence of `whole` with its
/// first and last vertex.
double largest_deviation(const QPolygonF& whole, const QPolygonF& fewer) {
  if (fewer.isEmpty() || fewer.front() != whole.front() || fewer.back() != whole.back()) return -1;
  double worst = 0;
  qsizetype k = 0; // fewer[k] == whole[at], the last kept vertex reached
  for (qsizetype i = 1; i < whole.size(); ++i) {
    if (k + 1 < fewer.size() && whole[i] == fewer[k + 1] &&
        (k + 2 == fewer.size() ? i + 1 == whole.size() : true)) {
      ++k;
      continue;
    }
    if (k + 1 >= fewer.size()) return -1;
    worst = std::max(worst, distance_to_segment(whole[i], fewer[k], fewer[k + 1]));
  }
  return k + 1 == fewer.size() ? worst : -1;
}

/// A surface of n nodes across [x0, x0 + width] px at height y0, flat but
/// for a smooth disturbed part (a wave's bump, a pulse), thinned as the view does.
QPolygonF surface(std::mt19937& rng, int n, double x0, double width, double y0, double amplitude) {
  std::uniform_real_distribution<double> u(0, 1);
  const double centre = u(rng), half = 0.05 + 0.4 * u(rng), waves = 1 + 6 * u(rng);
  QPolygonF poly;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1), z = (s - centre) / half;
    const double dy = std::fabs(z) < 1 ? amplitude * std::cos(waves * z) * (1 - z * z) : 0.0;
    append_thinned(poly, QPointF(x0 + width * s, y0 + dy));
  }
  return without_flat_interior(poly);
}

/// A line with spikes and turns back: a random walk that reverses now and then.
QPolygonF jagged(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  QPolygonF poly;
  QPointF q(20 + 50 * u(rng), 0.5 * kH);
  double dir = 1;
  for (int k = 0; k < 600; ++k) {
    if (u(rng) < 0.02) dir = -dir;
    const double dy = u(rng) < 0.05 ? 40 * (u(rng) - 0.5) : 0.02 * (u(rng) - 0.5);
    q += QPointF(dir * (0.5 + u(rng)), dy);
    q.setY(std::clamp(q.y(), 5.0, kH - 5.0));
    poly.append(q);
  }
  return poly;
}

QPolygonF line_of_case(std::mt19937& rng, int t) {
  std::uniform_real_distribution<double> u(0, 1);
  switch (t % 4) {
  case 0:
    return surface(rng, 1601, -20 + 40 * u(rng), 480 + 80 * u(rng), 10 + 0.8 * kH * u(rng),
                   (u(rng) - 0.5) * 60);
  case 1:
    return thinned_front(0.5 * kW + 40 * (u(rng) - 0.5), 8 + 20 * u(rng), (0.02 + 1.2 * u(rng)) * kW,
                         0.3 * u(rng), M_PI - 0.3 * u(rng));
  case 2:
    return surface(rng, 201, -20 + 40 * u(rng), 480 + 80 * u(rng), 10 + 0.8 * kH * u(rng),
                   (u(rng) - 0.5) * 8);
  default: return jagged(rng);
  }
}

QImage background(QImage::Format format) {
  return indentlab::gui::testing::patterned_background(kW, kH, format);
}

QImage stroke(const QPolygonF& poly, const QPen& pen, QImage::Format format, const QRectF& clip) {
  return indentlab::gui::testing::stroke_on_pattern(poly, pen, kW, kH, format, clip);
}

TEST(Straightened, EveryVertexLeftOutLiesWithinTheToleranceOfItsSegment) {
  std::mt19937 rng(64);
  std::uniform_real_distribution<double> u(0, 1);
  long before = 0, after = 0;
  for (int t = 0; t < 400; ++t) {
    const QPolygonF whole = line_of_case(rng, t);
    for (const double tol : {kStraightenTolerance, 0.25, 1.0}) {
      const QPolygonF fewer = straightened(whole, tol);
      const double worst = largest_deviation(whole, fewer);
      ASSERT_GE(worst, 0) << "case " << t << ": not a subsequence with both ends";
      EXPECT_LE(worst, tol * (1 + 1e-9)) << "case " << t << " tolerance " << tol;
      if (tol == kStraightenTolerance) before += whole.size(), after += fewer.size();
    }
  }
  EXPECT_LT(after, before * 3 / 4) << "too few vertices left out to test anything";
}

TEST(Straightened, KeepsAVertexJustBeyondTheToleranceAndTheTurnsBack) {
  const double tol = kStraightenTolerance;
  // A straight run with one vertex 1.5 tolerances off it: kept, with a
  // vertex or two either side, and the rest of the run goes.
  QPolygonF line;
  for (int i = 0; i <= 40; ++i)
    line.append(QPointF(i, 10 + (i == 17 ? 1.5 * tol : 0.0)));
  const QPolygonF kept = straightened(line, tol);
  EXPECT_TRUE(kept.contains(line[17]));
  EXPECT_LE(kept.size(), 6);
  EXPECT_LE(largest_deviation(line, kept), tol);
  // The same vertex 0.9 tolerances off: left out with every other inner vertex.
  line[17].setY(10 + 0.9 * tol);
  EXPECT_EQ(straightened(line, tol), (QPolygonF{{0, 10}, {40, 10}}));
  // A line that runs out and back along itself keeps its far end.
  const QPolygonF back{{0, 5}, {1, 5}, {2, 5}, {3, 5}, {2, 5}, {1, 5}};
  EXPECT_EQ(straightened(back, tol), (QPolygonF{{0, 5}, {3, 5}, {1, 5}}));
  EXPECT_EQ(straightened(QPolygonF{{0, 0}, {1, 1}}, tol), (QPolygonF{{0, 0}, {1, 1}}));
  EXPECT_TRUE(straightened(QPolygonF(), tol).isEmpty());
}

// The stroke's outline moves by up to about twice the tolerance (the
// removed vertex's offset and the turn of the segments beside it), and a
// pixel an edge crosses by that share of its area: 2 * 255 / 64, 8 levels at
// full contrast, for each of a stroke's two sides: at most 16 levels,
// asserted. Measured over these 240 strokes (Qt 6.4): the largest difference
// 14 levels (the contact's 5 px pen), and at most 0.19 % of the pixels a
// stroke inks beyond 8 levels (6 of 3149); asserted 0.25 % (1.3 times).
TEST(Straightened, TheStrokeDiffersFromTheWholeLinesByAFewGreyLevels) {
  std::mt19937 rng(1601);
  std::uniform_real_distribution<double> u(0, 1);
  using indentlab::gui::testing::pixel_difference;
  long cases = 0, changed = 0;
  int worst = 0;
  double worst_share = 0;
  for (int t = 0; t < 120; ++t) {
    const QPolygonF whole = line_of_case(rng, t);
    const QPolygonF fewer = straightened(whole, kStraightenTolerance);
    changed += whole.size() != fewer.size();
    const QPen pen = indentlab::gui::testing::section_pen(t);
    const QRectF clip(3.3 + 5 * u(rng), 2.7 + 5 * u(rng), kW - 12.4, kH - 9.1);
    for (const QImage::Format format : {QImage::Format_RGB32, QImage::Format_ARGB32_Premultiplied}) {
      const QImage a = stroke(whole, pen, format, clip), b = stroke(fewer, pen, format, clip);
      const auto d = pixel_difference(a, b, 8);
      const long inked = pixel_difference(a, background(format), 0).over;
      const double share = inked > 0 ? static_cast<double>(d.over) / static_cast<double>(inked) : 0.0;
      EXPECT_LE(d.worst, 16) << "case " << t << " pen " << pen.widthF() << " format " << format;
      EXPECT_LE(share, 0.0025) << "case " << t << " pen " << pen.widthF() << " format " << format;
      worst = std::max(worst, d.worst);
      worst_share = std::max(worst_share, share);
      ++cases;
    }
  }
  EXPECT_EQ(cases, 240);
  EXPECT_GT(changed, 60) << "too few lines straightened to test anything";
  std::printf("largest difference %d levels; beyond 8 levels at most %.2f %% of a stroke's pixels\n", worst,
              100 * worst_share);
}

/// The punch body as the view fills it: the face (n nodes of a parabola
/// or of a flat face with rounded edges, thinned as the view thins them)
/// and the view's top.
QPolygonF body(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0, 1);
  const double x0 = -20 + 40 * u(rng), width = 480 + 80 * u(rng), tip = 30 + 0.7 * kH * u(rng),
               a = 200 * u(rng);
  const bool flat = u(rng) < 0.5;
  QPolygonF poly;
  for (int i = 0; i < n; ++i) {
    const double s = 2.0 * i / (n - 1) - 1, e = std::max(0.0, std::fabs(s) - 0.6);
    const double y = flat ? tip - a * e * e * e : tip - a * s * s;
    append_thinned(poly, QPointF(x0 + width * 0.5 * (s + 1), std::max(y, 0.0)));
  }
  poly.append(QPointF(x0 + width, 0));
  poly.append(QPointF(x0, 0));
  return poly;
}

QImage fill(const QPolygonF& poly, const QColor& colour, QImage::Format format) {
  QImage img = background(format);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setPen(Qt::NoPen);
  p.setBrush(colour);
  p.drawPolygon(poly);
  p.end();
  return img;
}

// The punch body's outline is straightened as the lines are, and moves by
// at most the tolerance: a pixel its one edge crosses by 255 / 64, 4
// levels; asserted 8 (two edges in one pixel). Measured over these 80 fills:
// the largest difference 4 levels.
TEST(Straightened, TheFilledBodyDiffersFromTheWholeOnesByAFewGreyLevels) {
  std::mt19937 rng(85);
  using indentlab::gui::testing::pixel_difference;
  int worst = 0;
  long fewer_vertices = 0;
  for (int t = 0; t < 40; ++t) {
    const QPolygonF whole = body(rng, t % 2 ? 1601 : 401);
    const QPolygonF fewer = straightened(whole, kStraightenTolerance);
    EXPECT_LE(largest_deviation(whole, fewer), kStraightenTolerance) << "case " << t;
    fewer_vertices += fewer.size() < whole.size() / 2;
    for (const QImage::Format format : {QImage::Format_RGB32, QImage::Format_ARGB32_Premultiplied}) {
      const auto d = pixel_difference(fill(whole, QColor(117, 128, 148, 217), format),
                                      fill(fewer, QColor(117, 128, 148, 217), format), 0);
      EXPECT_LE(d.worst, 8) << "case " << t << " format " << format;
      worst = std::max(worst, d.worst);
    }
  }
  EXPECT_EQ(fewer_vertices, 40) << "every body loses most of its vertices";
  std::printf("the body's fill: largest difference %d levels\n", worst);
}

} // namespace
