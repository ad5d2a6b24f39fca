// Painting the plot widget (plot.hpp): the background (title, grid, ticks,
// labels, legend) kept in a pixmap while the layout holds, and over it every
// frame the live curves, points and the markers' lines and labels.

#include <algorithm>
#include <cmath>
#include <limits>

#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>

#include "indentlab/gui/plot.hpp"
#include "indentlab/gui/polyline_clip.hpp"
#include "indentlab/gui/polyline_thin.hpp"
#include "indentlab/gui/section_polyline.hpp"
#include "plot_layout.hpp"

namespace indentlab::gui {

namespace {

using detail::kLegendSample;

QString with_exponent(const QString& label, int exponent) {
  if (exponent == 0) return label;
  return QStringLiteral("%1  [×10%2]")
      .arg(label, QString::number(exponent)
                      .replace('-', QChar(0x207B))
                      .replace('0', QChar(0x2070))
                      .replace('1', QChar(0x00B9))
                      .replace('2', QChar(0x00B2))
                      .replace('3', QChar(0x00B3))
                      .replace('4', QChar(0x2074))
                      .replace('5', QChar(0x2075))
                      .replace('6', QChar(0x2076))
                      .replace('7', QChar(0x2077))
                      .replace('8', QChar(0x2078))
                      .replace('9', QChar(0x2079)));
}

} // namespace

void Plot::paintEvent(QPaintEvent*) {
  const Layout& L = layout_now();
  QPainter p(this);
  size_t first_live = background_series_;
  if (cache_on_) {
    if (background_key_ != layout_key_ || background_.isNull()) {
      const qreal dpr = devicePixelRatioF();
      background_ = QPixmap(QSize(std::max(1, static_cast<int>(std::ceil(width() * dpr))),
                                  std::max(1, static_cast<int>(std::ceil(height() * dpr)))));
      background_.setDevicePixelRatio(dpr);
      QPainter bp(&background_);
      bp.setFont(font());
      background_text_.clear();
      paint_background(bp, L);
      background_key_ = layout_key_;
      ++background_builds_;
    }
    const size_t end = trail_end();
    if (end > background_series_) {
      update_trail(L, end);
      p.drawPixmap(0, 0, trail_);
      first_live = end;
    } else {
      trail_series_.clear();
      p.drawPixmap(0, 0, background_);
    }
  } else {
    background_text_.clear();
    paint_background(p, L);
  }
  curve_text_.clear();
  paint_curves(p, L, first_live);
  ++paints_;
}

// What changes only with the layout: title, grid, ticks, tick and axis labels, legend.
void Plot::paint_background(QPainter& p, const Layout& L) {
  p.fillRect(QRectF(0, 0, width(), height()), Qt::white);
  const QFontMetricsF fm(font());
  const QRectF& a = L.area;
  const Mapper m{a, x_, y_, y_reversed_};
  auto px = [&](double x) { return m.px(x); };
  auto py = [&](double y) { return m.py(y); };

  // Title.
  if (!title_.isEmpty()) {
    QFont bold = font();
    bold.setBold(true);
    p.setFont(bold);
    p.setPen(QColor(30, 30, 30));
    // A title wider than the plot is elided ("…"), not cut at both ends.
    const QString shown = QFontMetricsF(bold).elidedText(title_, Qt::ElideRight, width() - 6);
    background_text_.draw(p, QRectF(0, 3, width(), L.title_h), Qt::AlignHCenter | Qt::AlignTop, shown);
    p.setFont(font());
  }
  // Grid and ticks.
  p.setPen(QPen(QColor(228, 228, 232), 1));
  for (double v : L.xt.values)
    p.drawLine(QPointF(px(v), a.top()), QPointF(px(v), a.bottom()));
  for (double v : L.yt.values)
    p.drawLine(QPointF(a.left(), py(v)), QPointF(a.right(), py(v)));
  if (y_[0] < 0 && y_[1] > 0) { // the zero line, a little stronger
    p.setPen(QPen(QColor(180, 180, 186), 1));
    p.drawLine(QPointF(a.left(), py(0)), QPointF(a.right(), py(0)));
  }
  p.setPen(QColor(60, 60, 60));
  // An x tick label that would touch the one before it (a narrow plot with a
  // fixed range) is left out; its tick is drawn.
  double label_end = -std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < L.xt.values.size(); ++k) {
    const double x = px(L.xt.values[k]);
    p.drawLine(QPointF(x, a.bottom()), QPointF(x, a.bottom() + 4));
    const double half = 0.5 * fm.horizontalAdvance(L.xt.labels[k]);
    if (x - half < label_end + 4) continue;
    label_end = x + half;
    background_text_.draw(p, QRectF(x - 60, a.bottom() + 4, 120, fm.height()),
                          Qt::AlignHCenter | Qt::AlignTop, L.xt.labels[k]);
  }
  // A y tick label at the bottom of the axis is raised to end above the x
  // tick labels (the first of which reaches left under it).
  const double y_label_lowest = a.bottom() + 3 - 0.5 * fm.height();
  for (size_t k = 0; k < L.yt.values.size(); ++k) {
    const double y = py(L.yt.values[k]), yc = std::min(y, y_label_lowest);
    p.drawLine(QPointF(a.left() - 4, y), QPointF(a.left(), y));
    background_text_.draw(p, QRectF(0, yc - fm.height(), a.left() - 6, 2 * fm.height()),
                          Qt::AlignRight | Qt::AlignVCenter, L.yt.labels[k]);
  }
  // Axis labels (with the exponent of the tick labels). The x label is
  // centred under the data rectangle, moved in to stay inside the widget
  // where it is wider than the rectangle, and shortened in its middle (the
  // exponent at its end kept) only where it is wider than the widget; the y
  // label is held to the data rectangle's height (above it are the legend
  // and the title).
  {
    const QString xl = with_exponent(x_label_, L.xt.exponent);
    const double w = std::min(fm.horizontalAdvance(xl) + 2, width() - 4.0);
    const double left = std::clamp(a.center().x() - 0.5 * w, 2.0, width() - 2.0 - w);
    background_text_.draw(p, QRectF(left, a.bottom() + 4 + fm.height(), w, fm.height() + 4),
                          Qt::AlignHCenter | Qt::AlignTop, fm.elidedText(xl, Qt::ElideMiddle, w));
  }
  p.save();
  p.translate(4, a.center().y());
  p.rotate(-90);
  background_text_.draw(p, QRectF(-0.5 * a.height(), 0, a.height(), fm.height() + 2),
                        Qt::AlignHCenter | Qt::AlignTop,
                        fm.elidedText(with_exponent(y_label_, L.yt.exponent), Qt::ElideMiddle, a.height()));
  p.restore();

  paint_legend(p, L);

  // Marker lines and the static series, clipped to the data rectangle (below every live curve).
  p.save();
  p.setClipRect(a.adjusted(-1, -1, 1, 1));
  p.setRenderHint(QPainter::Antialiasing, true);
  for (const PlotMarker& mk : markers_) {
    if (mk.x < x_[0] || mk.x > x_[1]) continue;
    QPen pen(mk.colour, 1.2, mk.style);
    p.setPen(pen);
    const double x = px(mk.x);
    p.drawLine(QPointF(x, a.top()), QPointF(x, a.bottom()));
  }
  draw_lines(p, m, 0, background_series_, a.adjusted(-1, -1, 1, 1), thin_curves_);
  p.restore();
}

// The legend, above the data rectangle: nothing drawn later covers it.
void Plot::paint_legend(QPainter& p, const Layout& L) {
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setFont(L.legend_font);
  const QFontMetricsF lm(L.legend_font);
  for (const auto& e : L.legend) {
    const double ym = e.box.top() + lm.height() * 0.5 + 1;
    p.setPen(e.s->pen_);
    p.drawLine(QPointF(e.box.left(), ym), QPointF(e.box.left() + kLegendSample, ym));
    if (e.s->point_radius_ > 0) {
      p.setPen(Qt::NoPen);
      p.setBrush(e.s->pen_.color());
      p.drawEllipse(QPointF(e.box.left() + kLegendSample * 0.5, ym), e.s->point_radius_, e.s->point_radius_);
      p.setBrush(Qt::NoBrush);
    }
    p.setPen(QColor(40, 40, 40));
    background_text_.draw(p,
                          QRectF(e.box.left() + kLegendSample + 6, e.box.top(),
                                 e.box.width() - kLegendSample - 6, e.box.height()),
                          Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, e.s->name_);
  }
  p.setFont(font());
  p.setRenderHint(QPainter::Antialiasing, false);
}

void Plot::draw_lines(QPainter& p, const Mapper& m, size_t from, size_t to, const QRectF& clip, bool thin) {
  QPolygonF poly;
  DeviceColumns columns;
  thin = thin && DeviceColumns::of(p.combinedTransform(), columns);
  for (size_t k = from; k < to; ++k) {
    const PlotSeries& s = *series_[k];
    if (!s.visible_ || s.points_.isEmpty()) continue;
    p.setPen(s.pen_);
    poly.clear();
    poly.reserve(s.points_.size());
    // Points far beyond the clip are not stroked; a dense solid line is
    // thinned to its device columns (a dashed pen's pattern follows the
    // length of the line: it is stroked whole).
    const bool thin_this = thin && s.pen_.style() == Qt::SolidLine;
    // A thinned curve that is redrawn whole every frame (not one that grows:
    // the trail's argument needs each column's points alone) is also
    // straightened within the rasteriser's step (section_polyline.hpp).
    auto flush = [&] {
      if (poly.size() >= 2 && !thin_this) draw_clipped_polyline(p, poly, clip);
      if (poly.size() >= 2 && thin_this) {
        const QPolygonF thinned = thin_to_columns(poly, columns);
        const bool straighten = !s.grows_ && thinned.size() < poly.size();
        draw_clipped_polyline(p, straighten ? straightened(thinned, kStraightenTolerance) : thinned, clip);
      }
      poly.clear();
    };
    for (const QPointF& q : s.points_) {
      if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
        flush();
        continue;
      }
      // Far outside points are pulled in (the clip cuts them off anyway).
      const double X = std::clamp(m.px(q.x()), -1e5, 1e5), Y = std::clamp(m.py(q.y()), -1e5, 1e5);
      poly.append(QPointF(X, Y));
    }
    flush();
  }
}

// What changes every frame: the live curves, dots, marker labels and the frame over them.
void Plot::paint_curves(QPainter& p, const Layout& L, size_t first) {
  const QFontMetricsF fm(font());
  const QRectF& a = L.area;
  const Mapper mp{a, x_, y_, y_reversed_};
  auto px = [&](double x) { return mp.px(x); };
  auto py = [&](double y) { return mp.py(y); };

  // The live series (after the background's), clipped to the data rectangle.
  p.save();
  p.setClipRect(a.adjusted(-1, -1, 1, 1));
  p.setRenderHint(QPainter::Antialiasing, true);
  draw_lines(p, mp, first, series_.size(), a.adjusted(-1, -1, 1, 1), thin_curves_);
  for (const auto& s : series_) { // dots over every line
    if (!s->visible_ || s->point_radius_ <= 0) continue;
    p.setPen(Qt::NoPen);
    p.setBrush(s->pen_.color());
    const qreal r = s->point_radius_;
    for (const QPointF& q : s->points_)
      if (std::isfinite(q.x()) && std::isfinite(q.y())) p.drawEllipse(QPointF(px(q.x()), py(q.y())), r, r);
  }
  p.setBrush(Qt::NoBrush);
  p.setRenderHint(QPainter::Antialiasing, false);
  p.restore();
  // The marker labels in their band above the data rectangle.
  const auto boxes = detail::marker_label_boxes(markers_, x_, a, L.marker_band, L.marker_rows, fm);
  for (size_t k = 0; k < markers_.size(); ++k) {
    if (!boxes[k]) continue;
    const PlotMarker& m = markers_[k];
    p.fillRect(*boxes[k], QColor(255, 255, 255, 220));
    p.setPen(m.colour);
    // A label wider than the plot (an impact's "max approach p = 0.03544" on
    // a 150 px plot) is cut at its end with an ellipsis, not clipped at both
    // ends by its centred box.
    const bool wide = fm.horizontalAdvance(m.label) + 6 > boxes[k]->width();
    curve_text_.draw(p, *boxes[k], Qt::AlignCenter,
                     wide ? fm.elidedText(m.label, Qt::ElideRight, boxes[k]->width() - 6) : m.label);
  }
  // Frame.
  p.setPen(QPen(QColor(120, 120, 125), 1));
  p.drawRect(a);
}

std::vector<DrawnText> Plot::drawnText() const {
  std::vector<DrawnText> all = background_text_.items();
  all.insert(all.end(), curve_text_.items().begin(), curve_text_.items().end());
  return all;
}

} // namespace indentlab::gui
