// The part of a polyline that can colour a pixel of the clip (see polyline_clip.hpp).

#include "indentlab/gui/polyline_clip.hpp"

#include <algorithm>

namespace indentlab::gui {

namespace {

// -1 left of [left, right] by more than the margin, +1 right of it, 0 else.
int side(qreal x, qreal left, qreal right, qreal margin) {
  if (x < left - margin) return -1;
  if (x > right + margin) return 1;
  return 0;
}

} // namespace

PolylineSpan polyline_span(const QPolygonF& poly, qreal left, qreal right, qreal margin) {
  PolylineSpan s;
  const qsizetype n = poly.size();
  if (n == 0) return s;
  // Leading points beyond one side: the last of them stays.
  const int s0 = side(poly[0].x(), left, right, margin);
  qsizetype first = 0;
  if (s0 != 0)
    while (first + 1 < n && side(poly[first + 1].x(), left, right, margin) == s0)
      ++first;
  if (s0 != 0 && first == n - 1) return s; // wholly beyond one side
  // Trailing points beyond one side: the first of them stays.
  const int s1 = side(poly[n - 1].x(), left, right, margin);
  qsizetype last = n - 1;
  if (s1 != 0)
    while (last - 1 > first && side(poly[last - 1].x(), left, right, margin) == s1)
      --last;
  s.first = first;
  s.last = last;
  return s;
}

qreal polyline_margin(const QPen& pen) {
  return 0.5 * std::max<qreal>(1.0, pen.widthF()) + 2.0;
}

void draw_clipped_polyline(QPainter& p, const QPolygonF& poly, qreal left, qreal right) {
  const PolylineSpan s = polyline_span(poly, left, right, polyline_margin(p.pen()));
  // A dashed pen's pattern runs from the first point: only its trailing points go.
  const qsizetype first = p.pen().style() == Qt::SolidLine ? s.first : 0;
  if (s.empty() || s.last - first < 1) return;
  p.drawPolyline(poly.constData() + first, static_cast<int>(s.last - first + 1));
}

} // namespace indentlab::gui
