// The field view's lines with fewer vertices (section_polyline.hpp).

#include "indentlab/gui/section_polyline.hpp"

#include <cmath>

namespace indentlab::gui {

void append_thinned(QPolygonF& poly, QPointF q) {
  if (poly.size() < 2) {
    poly.append(q);
    return;
  }
  const QPointF d = q - poly[poly.size() - 2];
  if (std::fabs(d.x()) < 1.0 && std::fabs(d.y()) < 1.0)
    poly.back() = q; // the last point stays the newest
  else
    poly.append(q);
}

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

} // namespace indentlab::gui
