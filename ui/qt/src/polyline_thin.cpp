// A dense polyline cut to the points its device pixel columns can show
// (see polyline_thin.hpp).

#include "indentlab/gui/polyline_thin.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace indentlab::gui {

bool DeviceColumns::of(const QTransform& t, DeviceColumns& out) {
  if (t.type() > QTransform::TxScale || t.m11() == 0) return false;
  out = {t.m11(), t.dx()};
  return true;
}

long long DeviceColumns::column(qreal x) const {
  return static_cast<long long>(std::floor(scale * x + offset));
}

QPolygonF thin_to_columns(const QPolygonF& poly, const DeviceColumns& columns) {
  const qsizetype n = poly.size();
  QPolygonF out;
  bool cut = false;
  long long next = n > 0 ? columns.column(poly[0].x()) : 0;
  for (qsizetype i = 0; i < n;) {
    // The run poly[i, j] in one column; its highest and lowest points.
    const long long c = next;
    qsizetype j = i, top = i, bottom = i;
    while (j + 1 < n && (next = columns.column(poly[j + 1].x())) == c) {
      ++j;
      if (poly[j].y() < poly[top].y()) top = j;
      if (poly[j].y() > poly[bottom].y()) bottom = j;
    }
    if (j - i + 1 < kThinMinRun) {
      if (cut)
        for (qsizetype k = i; k <= j; ++k)
          out.append(poly[k]);
    } else {
      if (!cut) { // the first run cut: the points before it, as they are
        out.reserve(n / 2);
        out.append(poly.mid(0, i));
        cut = true;
      }
      const std::array<qsizetype, 4> keep{i, std::min(top, bottom), std::max(top, bottom), j};
      for (size_t k = 0; k < keep.size(); ++k)
        if (k == 0 || keep[k] != keep[k - 1]) out.append(poly[keep[k]]);
    }
    i = j + 1;
  }
  return cut ? out : poly;
}

} // namespace indentlab::gui
