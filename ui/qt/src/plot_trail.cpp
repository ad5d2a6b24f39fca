// The plot's trail (plot.hpp): the background with the live series that
// only grow (X(t), p(t), P(t) during a run) stroked over it, kept between
// repaints. New points are drawn by restoring the background in the columns
// they can colour and stroking the curves again there.
//
// Why that is the picture of the whole curves stroked at once: a solid pen
// with round or bevel joins and flat or round caps colours only pixels
// within half its width of a segment, and the stroke of points 0..n differs
// from the stroke of points 0..c only in the join at point c - 1 (a cap
// there before) and the segments and joins after it, all within half the
// width of points c - 1..n. Outside the columns that reach (widened to
// whole device pixels and a pixel more) the trail keeps the stroke of 0..c,
// which is there the stroke of 0..n. Inside them it is stroked again, with
// draw_clipped_polyline, whose stroke inside its clip is pixel for pixel
// the whole polyline's (polyline_clip.hpp). Pens outside that set (dashed:
// their pattern runs from the first point; miter joins and square caps,
// which reach further) are not kept in a trail. test_plot_trail compares
// the trail with the whole stroke over runs of frames.

#include <algorithm>
#include <cmath>
#include <limits>

#include <QPainter>

#include "indentlab/gui/plot.hpp"
#include "plot_layout.hpp"

namespace indentlab::gui {

namespace {

/// A pen whose stroke reaches no further than half its width from its points.
bool trail_pen(const QPen& pen) {
  return pen.style() == Qt::SolidLine &&
         (pen.joinStyle() == Qt::RoundJoin || pen.joinStyle() == Qt::BevelJoin) &&
         (pen.capStyle() == Qt::FlatCap || pen.capStyle() == Qt::RoundCap);
}

} // namespace

size_t Plot::trail_end() const {
  size_t end = background_series_;
  while (end < series_.size()) {
    const PlotSeries& s = *series_[end];
    if (s.visible_ && !(s.extended_ && trail_pen(s.pen_))) break;
    ++end;
  }
  while (end > background_series_ && !series_[end - 1]->visible_) // invisible ones at the end add nothing
    --end;
  return end;
}

void Plot::update_trail(const Layout& L, size_t end) {
  const size_t from = background_series_;
  const Mapper m{L.area, x_, y_, y_reversed_};
  const QRectF clip = L.area.adjusted(-1, -1, 1, 1); // as paint_curves clips
  bool whole = trail_.isNull() || trail_.size() != background_.size() ||
               trail_background_ != background_builds_ || trail_series_.size() != end - from;
  for (size_t k = from; !whole && k < end; ++k) {
    const TrailSeries& t = trail_series_[k - from];
    const PlotSeries& s = *series_[k];
    whole = t.s != &s || t.revision != s.revision_ || t.count > s.points_.size();
  }
  if (whole) {
    if (trail_.size() != background_.size()) {
      trail_ = QPixmap(background_.size());
      trail_.setDevicePixelRatio(background_.devicePixelRatio());
    }
    QPainter tp(&trail_);
    tp.setCompositionMode(QPainter::CompositionMode_Source);
    tp.drawPixmap(0, 0, background_);
    tp.setCompositionMode(QPainter::CompositionMode_SourceOver);
    tp.setClipRect(clip);
    tp.setRenderHint(QPainter::Antialiasing, true);
    draw_lines(tp, m, from, end, clip);
    trail_background_ = background_builds_;
    ++trail_builds_;
  } else {
    // The columns the new points (and the last one drawn, whose cap becomes a join) can colour.
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (size_t k = from; k < end; ++k) {
      const PlotSeries& s = *series_[k];
      if (!s.visible_) continue;
      const double reach = 0.5 * std::max<qreal>(1.0, s.pen_.widthF());
      for (qsizetype i = std::max<qsizetype>(0, trail_series_[k - from].count - 1); i < s.points_.size();
           ++i) {
        const QPointF& q = s.points_[i];
        if (!std::isfinite(q.x()) || !std::isfinite(q.y())) continue;
        const double X = std::clamp(m.px(q.x()), -1e5, 1e5);
        lo = std::min(lo, X - reach);
        hi = std::max(hi, X + reach);
      }
    }
    if (hi >= lo && hi >= clip.left() - 2 && lo <= clip.right() + 2) {
      const qreal dpr = trail_.devicePixelRatio();
      const double left = std::floor((std::max(lo, clip.left() - 2) - 1) * dpr) / dpr;
      const double right = std::ceil((std::min(hi, clip.right() + 2) + 1) * dpr) / dpr;
      const QRectF strip(left, clip.top(), right - left, clip.height());
      QPainter tp(&trail_);
      tp.setClipRect(clip);
      tp.setClipRect(strip, Qt::IntersectClip);
      tp.setCompositionMode(QPainter::CompositionMode_Source);
      tp.drawPixmap(0, 0, background_);
      tp.setCompositionMode(QPainter::CompositionMode_SourceOver);
      tp.setRenderHint(QPainter::Antialiasing, true);
      draw_lines(tp, m, from, end, strip);
    }
  }
  trail_series_.clear();
  for (size_t k = from; k < end; ++k)
    trail_series_.push_back({series_[k].get(), series_[k]->revision_, series_[k]->points_.size()});
}

} // namespace indentlab::gui
