// The part of a polyline that can colour a pixel of the clip, and its level
// runs merged (see polyline_clip.hpp).

#include "indentlab/gui/polyline_clip.hpp"

#include <algorithm>
#include <limits>

namespace indentlab::gui {

namespace {

/// The clip widened by the margin: a segment whose bounding box misses it
/// lies wholly beyond one of its sides by more than the margin.
struct Box {
  qreal left, right, top, bottom;
  bool misses(const QPointF& a, const QPointF& b) const {
    return std::max(a.x(), b.x()) < left || std::min(a.x(), b.x()) > right || std::max(a.y(), b.y()) < top ||
           std::min(a.y(), b.y()) > bottom;
  }
};

PolylineSpan span_in(const QPolygonF& poly, const Box& box) {
  PolylineSpan s;
  const qsizetype n = poly.size();
  if (n < 2) return s;
  qsizetype first = 0;
  while (first + 1 < n && box.misses(poly[first], poly[first + 1]))
    ++first;
  if (first + 1 == n) return s; // no segment reaches the clip
  qsizetype last = n - 1;
  while (box.misses(poly[last - 1], poly[last]))
    --last;
  s.first = first;
  s.last = last;
  return s;
}

Box widened(qreal left, qreal right, qreal top, qreal bottom, qreal margin) {
  return {left - margin, right + margin, top - margin, bottom + margin};
}

/// A pen Qt strokes as an outline filled at once (not one of at most a
/// pixel, which its cosmetic stroker draws segment by segment: merged runs
/// changed its pixels, measured).
bool merges_level_runs(const QPen& pen) {
  return !pen.isCosmetic() && pen.widthF() > 1.0;
}

constexpr qreal kInf = std::numeric_limits<qreal>::infinity();

void draw_in(QPainter& p, const QPolygonF& poly, const Box& clip) {
  const QPen pen = p.pen();
  const qreal margin = polyline_margin(pen);
  const PolylineSpan s = span_in(poly, widened(clip.left, clip.right, clip.top, clip.bottom, margin));
  if (s.empty()) return;
  if (pen.style() == Qt::SolidLine && merges_level_runs(pen)) {
    const QPolygonF merged = merge_level_runs(poly, s.first, s.last);
    p.drawPolyline(merged.constData(), static_cast<int>(merged.size()));
    return;
  }
  // A dashed pen's pattern runs from the first point: its leading points stay.
  p.drawPolyline(poly.constData(), static_cast<int>(s.last + 1));
}

} // namespace

PolylineSpan polyline_span(const QPolygonF& poly, qreal left, qreal right, qreal margin) {
  return span_in(poly, widened(left, right, -kInf, kInf, margin));
}

PolylineSpan polyline_span(const QPolygonF& poly, const QRectF& clip, qreal margin) {
  return span_in(poly, widened(clip.left(), clip.right(), clip.top(), clip.bottom(), margin));
}

qreal polyline_margin(const QPen& pen) {
  return 0.5 * std::max<qreal>(1.0, pen.widthF()) + 2.0;
}

QPolygonF merge_level_runs(const QPolygonF& poly, qsizetype first, qsizetype last) {
  QPolygonF out;
  if (last < first) return out;
  out.reserve(last - first + 1);
  for (qsizetype i = first; i <= last;) {
    // The run poly[i, j]: one y, x never turning back.
    qsizetype j = i;
    int direction = 0;
    while (j < last && poly[j + 1].y() == poly[i].y()) {
      const qreal dx = poly[j + 1].x() - poly[j].x();
      const int d = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
      if (d != 0 && direction != 0 && d != direction) break;
      if (d != 0) direction = d;
      ++j;
    }
    if (j - i >= 4) { // its first two and last two points: the joins at its ends see the same segments
      out << poly[i] << poly[i + 1] << poly[j - 1] << poly[j];
    } else {
      for (qsizetype k = i; k <= j; ++k)
        out << poly[k];
    }
    i = j + 1;
  }
  return out;
}

void draw_clipped_polyline(QPainter& p, const QPolygonF& poly, qreal left, qreal right) {
  draw_in(p, poly, {left, right, -kInf, kInf});
}

void draw_clipped_polyline(QPainter& p, const QPolygonF& poly, const QRectF& clip) {
  draw_in(p, poly, {clip.left(), clip.right(), clip.top(), clip.bottom()});
}

} // namespace indentlab::gui
