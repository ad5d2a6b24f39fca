// The plot widget's model (plot.hpp): series, ranges that follow the data,
// and the layout of title, ticks and legend; the painting is in
// plot_paint.cpp.

#include "indentlab/gui/plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QEvent>
#include <QFontMetrics>

#include "indentlab/ui/ticks.hpp"
#include "plot_layout.hpp"

namespace indentlab::gui {

// --- ticks ---------------------------------------------------------------------
// One implementation with the figure charts: indentlab/ui/ticks.hpp.

Ticks nice_ticks(double lo, double hi, int max_intervals) {
  const ui::AxisTicks a = ui::axis_ticks(lo, hi, max_intervals);
  Ticks t;
  t.step = a.step;
  t.values = a.values;
  t.exponent = a.exponent;
  t.decimals = a.decimals;
  for (double v : a.values)
    t.labels.push_back(QString::fromStdString(ui::tick_label(v, a.exponent, a.decimals)));
  return t;
}

std::array<double, 2> nice_range(double lo, double hi, int max_intervals) {
  return ui::tick_range(lo, hi, max_intervals);
}

// --- series --------------------------------------------------------------------

void PlotSeries::setName(const QString& name) {
  if (name == name_) return;
  name_ = name;
  plot_->restyled();
}
void PlotSeries::points_changed(qsizetype kept, qsizetype before) {
  grows_ = points_.size() >= before && kept + 1 >= before;
  unchanged_ = std::min(unchanged_, kept);
  if (static_) ++plot_->still_;
  plot_->changed();
}
void PlotSeries::replace(QList<QPointF> points) {
  // The leading points exactly as before (QPointF's == is fuzzy), a NaN where a NaN was.
  auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  const qsizetype before = points_.size(), n = std::min(before, points.size());
  qsizetype kept = 0;
  while (kept < n && same(points_[kept].x(), points[kept].x()) && same(points_[kept].y(), points[kept].y()))
    ++kept;
  points_ = std::move(points);
  points_changed(kept, before);
}
void PlotSeries::append(const QPointF& p) {
  points_.append(p);
  points_changed(points_.size() - 1, points_.size() - 1);
}
void PlotSeries::clear() {
  const qsizetype before = points_.size();
  points_.clear();
  points_changed(0, before);
}
void PlotSeries::setStatic(bool on) {
  if (on == static_) return;
  static_ = on;
  plot_->restyled();
}
// A style setter that changes nothing does not re-lay out the plot (the
// panel sets the pinned curves' visibility every frame).
void PlotSeries::setVisible(bool visible) {
  if (visible == visible_) return;
  visible_ = visible;
  plot_->restyled();
}
void PlotSeries::setPen(const QPen& pen) {
  if (pen == pen_) return;
  pen_ = pen;
  plot_->restyled();
}
void PlotSeries::setInLegend(bool on) {
  if (on == in_legend_) return;
  in_legend_ = on;
  plot_->restyled();
}
void PlotSeries::setFitsRange(bool on) {
  fits_range_ = on;
  plot_->changed();
}

void PlotSeries::setPointRadius(qreal radius) {
  if (std::max<qreal>(0, radius) == point_radius_) return;
  point_radius_ = std::max<qreal>(0, radius);
  plot_->restyled();
}

// --- plot ------------------------------------------------------------------------

Plot::Plot(const QString& title, const QString& x_label, const QString& y_label, QWidget* parent)
    : QWidget(parent), title_(title), x_label_(x_label), y_label_(y_label) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setToolTip(tr("Wheel: zoom about the cursor (over an axis: that axis only); drag: pan; "
                "double click: the automatic range"));
}

PlotSeries* Plot::addSeries(const QString& name, const QColor& colour, Qt::PenStyle style, qreal width) {
  series_.push_back(std::unique_ptr<PlotSeries>(new PlotSeries(this)));
  PlotSeries* s = series_.back().get();
  s->name_ = name;
  QPen pen(colour);
  pen.setWidthF(width);
  pen.setStyle(style);
  pen.setCapStyle(Qt::FlatCap);
  pen.setJoinStyle(Qt::RoundJoin);
  s->pen_ = pen;
  restyled();
  return s;
}

void Plot::removeSeries(PlotSeries* series) {
  auto it = std::find_if(series_.begin(), series_.end(), [&](const auto& p) { return p.get() == series; });
  if (it == series_.end()) return;
  series_.erase(it);
  restyled();
}

std::vector<PlotSeries*> Plot::series() const {
  std::vector<PlotSeries*> out;
  for (const auto& s : series_)
    out.push_back(s.get());
  return out;
}

void Plot::setMarkers(std::vector<PlotMarker> markers) {
  markers_ = std::move(markers);
  ++still_; // the marker lines are in the background
  changed();
}

void Plot::setXRange(double lo, double hi) {
  auto_x_ = false;
  if (!(hi > lo)) hi = lo + 1e-12;
  home_x_ = {lo, hi};
  changed();
}

void Plot::setYRange(double lo, double hi) {
  auto_y_ = false;
  if (!(hi > lo)) hi = lo + 1e-12;
  home_y_ = {lo, hi};
  changed();
}

void Plot::setYIncludes(std::vector<double> values) {
  if (values == y_includes_) return;
  y_includes_ = std::move(values);
  changed();
}

void Plot::setAutoX(bool on) {
  auto_x_ = on;
  have_auto_x_ = false;
  changed();
}

void Plot::setAutoY(bool on, std::optional<double> include) {
  auto_y_ = on;
  y_include_ = include;
  have_auto_y_ = false;
  changed();
}

void Plot::resetAutoRanges() {
  have_auto_x_ = have_auto_y_ = false;
  changed();
}

void Plot::setYReversed(bool on) {
  if (on == y_reversed_) return;
  y_reversed_ = on;
  restyled();
}

void Plot::setTitle(const QString& title) {
  if (title == title_) return;
  title_ = title;
  restyled();
}
void Plot::setXLabel(const QString& label) {
  if (label == x_label_) return;
  x_label_ = label;
  restyled();
}
void Plot::setYLabel(const QString& label) {
  if (label == y_label_) return;
  y_label_ = label;
  restyled();
}

void Plot::changed() {
  ranges_dirty_ = true;
  update();
}

void Plot::restyled() {
  ++style_;
  changed();
}

void Plot::changeEvent(QEvent* event) {
  if (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange ||
      event->type() == QEvent::PaletteChange)
    restyled();
  QWidget::changeEvent(event);
}

void Plot::setBackgroundCache(bool on) {
  cache_on_ = on; // a kept pixmap stays valid while its key holds
  update();
}

void Plot::setCurveThinning(bool on) {
  if (on == thin_curves_) return;
  thin_curves_ = on;
  restyled(); // the background's solid series and the trail are drawn again
}

std::array<double, 2> Plot::xRange() {
  update_ranges();
  return x_;
}
std::array<double, 2> Plot::yRange() {
  update_ranges();
  return y_;
}

void Plot::update_ranges() {
  if (!ranges_dirty_) return;
  ranges_dirty_ = false;
  // An automatic range is kept while it holds the data and the data spans
  // at least half of it: the axes stay still while a wave grows.
  auto keep_or_fit = [](std::array<double, 2>& range, bool& have, double lo, double hi) {
    if (!(hi >= lo)) return;
    const bool holds = have && lo >= range[0] && hi <= range[1];
    const bool fills = (hi - lo) >= 0.5 * (range[1] - range[0]);
    if (holds && fills) return;
    range = nice_range(lo, hi, 5);
    have = true;
  };
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (auto_x_) {
    double lo = inf, hi = -inf;
    for (const auto& s : series_) {
      if (!s->visible_ || !s->fits_range_) continue;
      for (const QPointF& p : s->points_)
        if (std::isfinite(p.x())) {
          lo = std::min(lo, p.x());
          hi = std::max(hi, p.x());
        }
    }
    // x: the data's own extent (a time axis from 0 to now, a profile over x).
    if (hi > lo) home_x_ = {lo, hi};
    have_auto_x_ = hi > lo;
  }
  if (auto_y_) {
    double lo = inf, hi = -inf;
    for (const auto& s : series_) {
      if (!s->visible_ || !s->fits_range_) continue;
      for (const QPointF& p : s->points_)
        if (p.x() >= home_x_[0] && p.x() <= home_x_[1] && std::isfinite(p.y())) {
          lo = std::min(lo, p.y());
          hi = std::max(hi, p.y());
        }
    }
    if (y_include_) {
      lo = std::min(lo, *y_include_);
      hi = std::max(hi, *y_include_);
    }
    for (double v : y_includes_)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    keep_or_fit(home_y_, have_auto_y_, lo, hi);
  }
  x_ = view_ ? std::array<double, 2>{(*view_)[0], (*view_)[1]} : home_x_;
  y_ = view_ ? std::array<double, 2>{(*view_)[2], (*view_)[3]} : home_y_;
}

Plot::~Plot() = default;

const Plot::Layout& Plot::layout_now() {
  update_ranges();
  const CacheKey key{width(), height(), devicePixelRatioF(), font().key(), x_, y_, y_reversed_,
                     style_,  still_};
  if (layout_ && key == layout_key_ && cache_on_) return *layout_;
  layout_key_ = key;
  ++layout_builds_;
  layout_ = std::make_unique<Layout>();
  Layout& L = *layout_;
  const QFontMetricsF fm(font());
  QFont bold = font();
  bold.setBold(true);
  const QFontMetricsF fb(bold);
  const double pad = 6, W = width(), H = height();
  L.title_h = title_.isEmpty() ? pad : fb.height() + pad;
  const double legend_bottom =
      detail::lay_out_legend(series(), font(), pad, L.title_h, std::max(40.0, W - 2 * pad), H, L);
  double top = legend_bottom + (L.legend.empty() ? 0 : 4) + fm.height() * 0.5;
  const double bottom = fm.height() * 2 + 10; // tick labels, x label
  // The axes below `top`: y ticks as many as fit, the left margin their
  // labels' width, x ticks as many as fit with their labels a little apart.
  auto axes = [&] {
    const double plot_h = std::max(20.0, H - top - bottom);
    L.yt = nice_ticks(y_[0], y_[1], std::max(2, static_cast<int>(plot_h / (fm.height() * 2.2))));
    double label_w = 0;
    for (const auto& s : L.yt.labels)
      label_w = std::max(label_w, fm.horizontalAdvance(s));
    const double left = pad + fm.height() + 6 + label_w + 5;
    const double right = pad + fm.horizontalAdvance(QStringLiteral("0.000")) * 0.5;
    const double plot_w = std::max(20.0, W - left - right);
    // Adjacent labels at least 8 px apart (one tick, or two, on the narrowest plots).
    for (int n = std::max(2, static_cast<int>(plot_w / 60));; --n) {
      L.xt = nice_ticks(x_[0], x_[1], n);
      double need = 0;
      for (const auto& s : L.xt.labels)
        need = std::max(need, fm.horizontalAdvance(s));
      if (n <= 1 || L.xt.step / (x_[1] - x_[0]) * plot_w >= need + 8) break;
    }
    L.area = QRectF(left, top, plot_w, plot_h);
  };
  axes();
  // The marker labels' rows above the data rectangle (then the axes again, lower).
  L.marker_rows = detail::marker_label_rows(markers_, x_, L.area.left(), L.area.width(), L.area.height(), fm);
  if (L.marker_rows > 0) {
    L.marker_band = QRectF(L.area.left(), top, L.area.width(), L.marker_rows * fm.height());
    top += L.marker_band.height() + 2;
    axes();
    L.marker_band.setLeft(L.area.left());
    L.marker_band.setWidth(L.area.width());
  }
  // The static series before the first visible live one go into the
  // background (a live series empty now counts: its points come without a
  // new layout).
  background_series_ = 0;
  while (background_series_ < series_.size()) {
    const PlotSeries& s = *series_[background_series_];
    if (s.visible_ && (!s.static_ || s.point_radius_ > 0)) break;
    ++background_series_;
  }
  return L;
}

QRectF Plot::dataRect() {
  return layout_now().area;
}

QPointF Plot::toWidget(const QPointF& q) {
  const QRectF a = layout_now().area;
  const double sx = (q.x() - x_[0]) / (x_[1] - x_[0]), sy = (q.y() - y_[0]) / (y_[1] - y_[0]);
  return {a.left() + sx * a.width(), y_reversed_ ? a.top() + sy * a.height() : a.bottom() - sy * a.height()};
}

Ticks Plot::xTicks() {
  return layout_now().xt;
}
Ticks Plot::yTicks() {
  return layout_now().yt;
}

std::vector<std::optional<QRectF>> place_marker_labels(const std::vector<double>& line_x,
                                                       const std::vector<double>& widths, const QRectF& area,
                                                       double line_height, std::optional<int> max_rows) {
  const size_t n = line_x.size();
  std::vector<std::optional<QRectF>> boxes(n);
  if (n == 0 || line_height <= 0 || (!max_rows && area.height() < line_height)) return boxes;
  const int rows = max_rows ? *max_rows : std::max(1, static_cast<int>(0.5 * area.height() / line_height));
  std::vector<size_t> order(n);
  for (size_t k = 0; k < n; ++k)
    order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) { return line_x[i] < line_x[j]; });
  // The right end of the last box placed in each row (boxes go left to right).
  std::vector<double> row_end(rows, -std::numeric_limits<double>::infinity());
  for (size_t k : order) {
    const double w = std::min(widths[k], area.width());
    const double left = std::clamp(line_x[k] + 2, area.left(), area.right() - w);
    for (int r = 0; r < rows; ++r) {
      if (left < row_end[r]) continue;
      boxes[k] = QRectF(left, area.top() + r * line_height, w, line_height);
      row_end[r] = std::max(row_end[r], left + w + 1);
      break;
    }
  }
  return boxes;
}

} // namespace indentlab::gui
