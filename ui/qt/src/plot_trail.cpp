// The plot's trail (plot.hpp): the background with the live series that
// only grow (X(t), p(t), P(t) during a run) stroked over it, kept between
// repaints. Changed points are drawn by restoring the background in the
// columns they can colour and stroking the curves again there.
//
// Why that is the picture of the whole curves stroked at once: a solid pen
// with round or bevel joins and flat or round caps colours only pixels
// within half its width of a segment. Two polylines with the same first k
// points have strokes that differ only in the join or cap at point k - 1
// and in what follows it: within half the width of points k - 1.. of
// either (the old ones are kept for that, as widget x). Outside the columns
// that reach (widened to whole device pixels and a pixel more) the trail
// keeps the old stroke, which is there the new one. Inside them it is stroked again, with
// draw_clipped_polyline, whose stroke inside its clip is pixel for pixel
// the whole polyline's (polyline_clip.hpp). Pens outside that set (dashed:
// their pattern runs from the first point; miter joins and square caps,
// which reach further) are not kept in a trail. A curve thinned to its
// device columns (polyline_thin.hpp) keeps the same argument: which points
// of a column are kept depends on that column's points alone, so new points
// change at most the run of point k - 1's column, whose first point lies
// less than a device pixel left of it, inside the columns restored.
// test_plot_trail compares the trail with the whole stroke over runs of
// frames.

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
    if (s.visible_ && !(s.grows_ && trail_pen(s.pen_))) break;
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
  for (size_t k = from; !whole && k < end; ++k)
    whole = trail_series_[k - from].s != series_[k].get();
  auto widget_x = [&](const QPointF& q) {
    return std::isfinite(q.x()) && std::isfinite(q.y()) ? std::clamp(m.px(q.x()), -1e5, 1e5)
                                                        : std::numeric_limits<double>::quiet_NaN();
  };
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
    draw_lines(tp, m, from, end, clip, thin_curves_);
    trail_background_ = background_builds_;
    ++trail_builds_;
  } else {
    // The columns that the points drawn but changed since, the points new
    // now, and the last point kept (whose join or cap changes) can colour.
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    auto cover = [&](double x, double reach) {
      if (std::isnan(x)) return;
      lo = std::min(lo, x - reach);
      hi = std::max(hi, x + reach);
    };
    for (size_t k = from; k < end; ++k) {
      const PlotSeries& s = *series_[k];
      const std::vector<double>& drawn = trail_series_[k - from].x;
      const qsizetype kept = std::min<qsizetype>(s.unchanged_, static_cast<qsizetype>(drawn.size()));
      const double reach = 0.5 * std::max<qreal>(1.0, s.pen_.widthF());
      for (qsizetype i = std::max<qsizetype>(0, kept - 1); i < static_cast<qsizetype>(drawn.size()); ++i)
        cover(drawn[static_cast<size_t>(i)], reach);
      if (s.visible_)
        for (qsizetype i = std::max<qsizetype>(0, kept - 1); i < s.points_.size(); ++i)
          cover(widget_x(s.points_[i]), reach);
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
      draw_lines(tp, m, from, end, strip, thin_curves_);
    }
  }
  trail_series_.resize(end - from);
  for (size_t k = from; k < end; ++k) {
    PlotSeries& s = *series_[k];
    TrailSeries& t = trail_series_[k - from];
    t.s = &s;
    t.x.clear();
    if (s.visible_)
      for (const QPointF& q : s.points_)
        t.x.push_back(widget_x(q));
    s.unchanged_ = s.points_.size();
  }
}

} // namespace indentlab::gui
