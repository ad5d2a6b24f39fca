// The field view's lines with fewer vertices (section_polyline.hpp).

#include "indentlab/gui/section_polyline.hpp"

#include <algorithm>
#include <cmath>

namespace indentlab::gui {

QPolygonF without_flat_interior(const QPolygonF& poly) {
  QPolygonF out;
  out.reserve(poly.size());
  for (const QPointF& q : poly) {
    const qsizetype n = out.size();
    // out[n - 1] inside the segment from out[n - 2] to q: on its line, between its ends.
    const bool inner = n >= 2 && out[n - 1].y() == q.y() && out[n - 2].y() == q.y() &&
                       (out[n - 2].x() <= out[n - 1].x()) == (out[n - 1].x() <= q.x());
    if (inner)
      out.back() = q; // the run's last vertex moves on
    else
      out.append(q);
  }
  return out;
}

namespace {

qreal cross(QPointF a, QPointF b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// The directions from an anchor along which a line passes within a
/// tolerance of every point given it so far: the cone between lo and hi
/// (counter-clockwise from lo, less than a half turn wide), or every
/// direction before the first point.
class DirectionCone {
public:
  explicit DirectionCone(qreal tolerance) : tol_(tolerance) {}
  bool contains(QPointF v) const {
    if (!bounded_) return true;
    return !empty_ && QPointF::dotProduct(v, lo_ + hi_) > 0 && cross(lo_, v) >= 0 && cross(v, hi_) >= 0;
  }
  /// Narrows the cone to the directions within the tolerance of the point
  /// at v from the anchor (no narrowing within the tolerance of the anchor).
  void narrow(QPointF v, qreal d2) {
    if (d2 <= tol_ * tol_) return;
    // v turned by -+asin(tol / |v|): the lines from the anchor at distance tol from v.
    const qreal s = tol_ / std::sqrt(d2), c = std::sqrt(1 - s * s);
    const QPointF lo(v.x() * c + v.y() * s, v.y() * c - v.x() * s),
        hi(v.x() * c - v.y() * s, v.y() * c + v.x() * s);
    if (!bounded_) {
      lo_ = lo, hi_ = hi, bounded_ = true;
      return;
    }
    if (QPointF::dotProduct(v, lo_ + hi_) <= 0) { // a point behind: no line runs on
      empty_ = true;
      return;
    }
    if (cross(lo_, lo) > 0) lo_ = lo;
    if (cross(hi, hi_) > 0) hi_ = hi;
    empty_ = empty_ || cross(lo_, hi_) < 0;
  }
  void reset() { bounded_ = empty_ = false; }

private:
  qreal tol_;
  bool bounded_ = false, empty_ = false;
  QPointF lo_, hi_;
};

} // namespace

QPolygonF straightened(const QPolygonF& poly, qreal tolerance) {
  const qsizetype n = poly.size();
  if (n < 3 || !(tolerance > 0)) return poly;
  QPolygonF out;
  out.reserve(n);
  out.append(poly[0]);
  DirectionCone cone(tolerance);
  QPointF anchor = poly[0];
  qreal farthest2 = 0; // the squared distance of the run's farthest inner point from the anchor
  for (qsizetype j = 1; j < n; ++j) {
    QPointF v = poly[j] - anchor;
    qreal d2 = QPointF::dotProduct(v, v);
    // poly[j] ends the run if the segment to it passes within the tolerance
    // of every inner point and reaches as far from the anchor as they do
    // (so that each one's nearest point of the line lies on the segment).
    if (!cone.contains(v) || d2 < farthest2) {
      anchor = poly[j - 1];
      out.append(anchor);
      cone.reset();
      v = poly[j] - anchor;
      d2 = QPointF::dotProduct(v, v);
      farthest2 = 0;
    }
    cone.narrow(v, d2);
    farthest2 = std::max(farthest2, d2);
  }
  out.append(poly[n - 1]);
  return out;
}

} // namespace indentlab::gui
