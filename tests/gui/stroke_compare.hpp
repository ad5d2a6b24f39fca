#pragma once
/// @file stroke_compare.hpp
/// Comparing a thinned stroke with Qt's stroke of every point
/// (test_polyline_thin, test_thinned_plots): how many pixels differ and by
/// how much, and each pixel column's inked vertical extent.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <QImage>
#include <QPainter>
#include <QPen>
#include <QPolygonF>

#include "indentlab/gui/polyline_clip.hpp"
#include "indentlab/gui/polyline_thin.hpp"
#include "indentlab/gui/section_polyline.hpp"

namespace indentlab::gui::testing {

/// A pixel is inked at this darkness (column extents: half coverage).
constexpr int kInkLevel = 128;
/// Differences of a pixel counted beyond these levels: a faint one (about
/// what an 8-bit antialiased edge moves by when a line moves by 1/30 px)
/// and a clear one (a quarter of the contrast).
constexpr int kFaintLevel = 8, kClearLevel = 64;
/// extent_excess at most: the antialiasing's half-coverage crossing moves
/// by a pixel or two when the strokes about a column's extreme change
/// (measured: 2 at most on the presets' curves, 0 on the synthetic ones).
constexpr int kExtentSlack = 2;

/// Device columns a stroke of `pen` inks either side of its points' column: half its width.
inline int reach(const QPen& pen, qreal dpr) {
  return static_cast<int>(std::ceil(0.5 * pen.widthF() * dpr));
}

/// One of the field view's section pens, by k % 5: the surface, the
/// punch face, the contact (flat caps), a front and a translucent front.
inline QPen section_pen(int k) {
  QPen pen(QColor(184, 189, 199), 1.5);
  switch (k % 5) {
  case 1: pen = QPen(QColor(204, 212, 224), 2.0); break;
  case 2: pen = QPen(QColor(255, 209, 64), 5.0), pen.setCapStyle(Qt::FlatCap); break;
  case 3: pen = QPen(Qt::white, 2.5); break;
  case 4: pen = QPen(QColor(140, 242, 217, 140), 1.5); break;
  default: break;
  }
  return pen;
}

/// A wave front as the field view draws it (ui::front_polyline's form):
/// 181 points on the arc from angle a0 to a1 of radius r about (cx, cy),
/// pixels, y down, thinned as the view thins them (append_thinned).
inline QPolygonF thinned_front(double cx, double cy, double r, double a0, double a1) {
  QPolygonF poly;
  for (int k = 0; k <= 180; ++k) {
    const double a = a0 + (a1 - a0) * k / 180;
    append_thinned(poly, QPointF(cx + r * std::cos(a), cy + r * std::sin(a)));
  }
  return poly;
}

/// A w x h image of `format` under a pattern of every colour, so that a
/// stroke's antialiased edges blend with something other than white.
inline QImage patterned_background(int w, int h, QImage::Format format) {
  QImage img(w, h, format);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.setPixel(x, y, qRgb((x * 7) & 255, (y * 5) & 255, ((x + y) * 3) & 255));
  return img;
}

/// `poly` stroked whole by QPainter (antialiased, clipped to `clip`) on
/// patterned_background(w, h, format).
inline QImage stroke_on_pattern(const QPolygonF& poly, const QPen& pen, int w, int h, QImage::Format format,
                                const QRectF& clip) {
  QImage img = patterned_background(w, h, format);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setClipRect(clip);
  p.setPen(pen);
  p.drawPolyline(poly);
  p.end();
  return img;
}

/// `poly` (logical pixels) stroked with `pen` on white, antialiased, the
/// painter clipped to `clip`, into an image of w x h logical pixels at
/// device pixel ratio `dpr`: with every point (QPainter::drawPolyline, the
/// reference) or thinned to the painter's device columns and clipped as
/// Plot::draw_lines strokes a solid curve.
inline QImage stroke_curve(const QPolygonF& poly, const QPen& pen, int w, int h, qreal dpr,
                           const QRectF& clip, bool thinned) {
  QImage img(static_cast<int>(w * dpr), static_cast<int>(h * dpr), QImage::Format_ARGB32_Premultiplied);
  img.setDevicePixelRatio(dpr);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setClipRect(clip);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setPen(pen);
  DeviceColumns columns;
  if (!thinned) {
    p.drawPolyline(poly);
  } else if (DeviceColumns::of(p.combinedTransform(), columns)) {
    draw_clipped_polyline(p, thin_to_columns(poly, columns), clip);
  }
  return img;
}

/// Of two pictures of one size (32-bit): pixels whose largest channel
/// difference exceeds `level`, and the largest difference of any pixel (0..255).
struct PixelDifference {
  long over = 0;
  int worst = 0;
};

inline PixelDifference pixel_difference(const QImage& a, const QImage& b, int level) {
  PixelDifference d;
  if (a.size() != b.size()) return {a.width() * a.height() + 1L, 255};
  for (int y = 0; y < a.height(); ++y) {
    const auto* p = reinterpret_cast<const QRgb*>(a.constScanLine(y));
    const auto* q = reinterpret_cast<const QRgb*>(b.constScanLine(y));
    for (int x = 0; x < a.width(); ++x) {
      const int m = std::max({std::abs(qRed(p[x]) - qRed(q[x])), std::abs(qGreen(p[x]) - qGreen(q[x])),
                              std::abs(qBlue(p[x]) - qBlue(q[x])), std::abs(qAlpha(p[x]) - qAlpha(q[x]))});
      d.worst = std::max(d.worst, m);
      d.over += m > level;
    }
  }
  return d;
}

/// One pixel column's inked rows: the topmost and bottommost pixel whose
/// darkness (255 minus its smallest channel, on a white ground) is at least
/// `level`; top > bottom where none is.
struct ColumnExtent {
  int top = 1, bottom = 0;
  bool operator==(const ColumnExtent&) const = default;
};

inline std::vector<ColumnExtent> column_extents(const QImage& img, int level) {
  std::vector<ColumnExtent> out(static_cast<size_t>(img.width()), ColumnExtent{img.height(), -1});
  for (int y = 0; y < img.height(); ++y) {
    const auto* r = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = 0; x < img.width(); ++x)
      if (255 - std::min({qRed(r[x]), qGreen(r[x]), qBlue(r[x])}) >= level) {
        ColumnExtent& e = out[static_cast<size_t>(x)];
        e.top = std::min(e.top, y);
        e.bottom = std::max(e.bottom, y);
      }
  }
  return out;
}

/// How far (device pixels) a column's inked extent in one picture lies
/// outside the other's extents of the columns within `radius` of it, either
/// way round (a column inked in one and in none of those of the other: the
/// picture's height). With a pen w device pixels wide, a curve's points in a
/// column ink the columns within w / 2 of it, so a stroke through the same
/// extremes of every column, their neighbours not kept, inks each column
/// within the other's extents of its w / 2 neighbours; a dropped extreme
/// lies outside them by its distance from the rest of the curve.
inline int extent_excess(const QImage& a, const QImage& b, int level, int radius) {
  const auto ea = column_extents(a, level), eb = column_extents(b, level);
  if (ea.size() != eb.size()) return a.height();
  const int n = static_cast<int>(ea.size());
  int worst = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const auto& one = pass ? eb : ea;
    const auto& other = pass ? ea : eb;
    for (int x = 0; x < n; ++x) {
      if (one[static_cast<size_t>(x)].top > one[static_cast<size_t>(x)].bottom) continue; // not inked
      int top = a.height(), bottom = -1;
      for (int k = std::max(0, x - radius); k <= std::min(n - 1, x + radius); ++k) {
        top = std::min(top, other[static_cast<size_t>(k)].top);
        bottom = std::max(bottom, other[static_cast<size_t>(k)].bottom);
      }
      if (top > bottom) return a.height();
      worst = std::max(
          {worst, top - one[static_cast<size_t>(x)].top, one[static_cast<size_t>(x)].bottom - bottom});
    }
  }
  return worst;
}

} // namespace indentlab::gui::testing
