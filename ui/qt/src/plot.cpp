#include "indentlab/gui/plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QEvent>
#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>

#include "indentlab/ui/ticks.hpp"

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
void PlotSeries::replace(QList<QPointF> points) {
  points_ = std::move(points);
  if (static_) ++plot_->still_;
  plot_->changed();
}
void PlotSeries::append(const QPointF& p) {
  points_.append(p);
  if (static_) ++plot_->still_;
  plot_->changed();
}
void PlotSeries::clear() {
  points_.clear();
  if (static_) ++plot_->still_;
  plot_->changed();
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
  x_ = {lo, hi};
  changed();
}

void Plot::setYRange(double lo, double hi) {
  auto_y_ = false;
  if (!(hi > lo)) hi = lo + 1e-12;
  y_ = {lo, hi};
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
    if (hi > lo) x_ = {lo, hi};
    have_auto_x_ = hi > lo;
  }
  if (auto_y_) {
    double lo = inf, hi = -inf;
    for (const auto& s : series_) {
      if (!s->visible_ || !s->fits_range_) continue;
      for (const QPointF& p : s->points_)
        if (p.x() >= x_[0] && p.x() <= x_[1] && std::isfinite(p.y())) {
          lo = std::min(lo, p.y());
          hi = std::max(hi, p.y());
        }
    }
    if (y_include_) {
      lo = std::min(lo, *y_include_);
      hi = std::max(hi, *y_include_);
    }
    keep_or_fit(y_, have_auto_y_, lo, hi);
  }
}

struct Plot::Layout {
  QRectF area; // the data rectangle, pixels
  Ticks xt, yt;
  double title_h = 0;
  struct Entry {
    const PlotSeries* s;
    QRectF box; // sample + text
  };
  std::vector<Entry> legend;
};

namespace {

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

constexpr double kLegendSample = 24; // px of line in a legend entry

} // namespace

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
  // Legend: entries flow in rows; an entry wider than a row wraps its text.
  double y = L.title_h, x = pad;
  const double row_w = std::max(40.0, W - 2 * pad);
  double row_h = 0;
  for (const auto& s : series_) {
    if (!s->visible_ || !s->in_legend_ || s->name_.isEmpty()) continue;
    const double text_w = std::min(fm.horizontalAdvance(s->name_) + 1, row_w - kLegendSample - 6);
    const QRectF text = fm.boundingRect(QRectF(0, 0, text_w, 1e4), Qt::TextWordWrap, s->name_);
    const double w = kLegendSample + 6 + text.width() + 14, h = text.height() + 2;
    if (x > pad && x + w > pad + row_w) {
      y += row_h;
      x = pad;
      row_h = 0;
    }
    L.legend.push_back({s.get(), QRectF(x, y, w, h)});
    x += w;
    row_h = std::max(row_h, h);
  }
  const double top = y + row_h + (L.legend.empty() ? 0 : 4) + fm.height() * 0.5;
  const double bottom = fm.height() * 2 + 10; // tick labels, x label
  const double plot_h = std::max(20.0, H - top - bottom);
  L.yt = nice_ticks(y_[0], y_[1], std::max(2, static_cast<int>(plot_h / (fm.height() * 2.2))));
  double label_w = 0;
  for (const auto& s : L.yt.labels)
    label_w = std::max(label_w, fm.horizontalAdvance(s));
  const double left = pad + fm.height() + 6 + label_w + 5;
  const double right = pad + fm.horizontalAdvance(QStringLiteral("0.000")) * 0.5;
  const double plot_w = std::max(20.0, W - left - right);
  // x ticks: as many as fit with their labels a little apart.
  int n = std::max(2, static_cast<int>(plot_w / 60));
  for (;; --n) {
    L.xt = nice_ticks(x_[0], x_[1], n);
    double need = 0;
    for (const auto& s : L.xt.labels)
      need = std::max(need, fm.horizontalAdvance(s));
    if (n <= 2 || (need + 14) * static_cast<double>(L.xt.values.size()) <= plot_w) break;
  }
  L.area = QRectF(left, top, plot_w, plot_h);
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
                                                       double line_height) {
  const size_t n = line_x.size();
  std::vector<std::optional<QRectF>> boxes(n);
  if (n == 0 || line_height <= 0 || area.height() < line_height) return boxes;
  const int rows = std::max(1, static_cast<int>(0.5 * area.height() / line_height));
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

/// Widget pixels of data coordinates in the data rectangle `a`.
struct Plot::Mapper {
  QRectF a;
  std::array<double, 2> x, y;
  bool reversed;
  double px(double v) const { return a.left() + (v - x[0]) / (x[1] - x[0]) * a.width(); }
  double py(double v) const {
    const double s = (v - y[0]) / (y[1] - y[0]);
    return reversed ? a.top() + s * a.height() : a.bottom() - s * a.height();
  }
};

void Plot::paintEvent(QPaintEvent*) {
  const Layout& L = layout_now();
  QPainter p(this);
  if (cache_on_) {
    if (background_key_ != layout_key_ || background_.isNull()) {
      const qreal dpr = devicePixelRatioF();
      background_ = QPixmap(QSize(std::max(1, static_cast<int>(std::ceil(width() * dpr))),
                                  std::max(1, static_cast<int>(std::ceil(height() * dpr)))));
      background_.setDevicePixelRatio(dpr);
      QPainter bp(&background_);
      bp.setFont(font());
      paint_background(bp, L);
      background_key_ = layout_key_;
      ++background_builds_;
    }
    p.drawPixmap(0, 0, background_);
  } else {
    paint_background(p, L);
  }
  paint_curves(p, L);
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
    p.drawText(QRectF(0, 3, width(), L.title_h), Qt::AlignHCenter | Qt::AlignTop, shown);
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
  for (size_t k = 0; k < L.xt.values.size(); ++k) {
    const double x = px(L.xt.values[k]);
    p.drawLine(QPointF(x, a.bottom()), QPointF(x, a.bottom() + 4));
    p.drawText(QRectF(x - 60, a.bottom() + 4, 120, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
               L.xt.labels[k]);
  }
  for (size_t k = 0; k < L.yt.values.size(); ++k) {
    const double y = py(L.yt.values[k]);
    p.drawLine(QPointF(a.left() - 4, y), QPointF(a.left(), y));
    p.drawText(QRectF(0, y - fm.height(), a.left() - 6, 2 * fm.height()), Qt::AlignRight | Qt::AlignVCenter,
               L.yt.labels[k]);
  }
  // Axis labels (with the exponent of the tick labels).
  p.drawText(QRectF(a.left(), a.bottom() + 4 + fm.height(), a.width(), fm.height() + 4),
             Qt::AlignHCenter | Qt::AlignTop, with_exponent(x_label_, L.xt.exponent));
  p.save();
  p.translate(4, a.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-a.height(), 0, 2 * a.height(), fm.height() + 2), Qt::AlignHCenter | Qt::AlignTop,
             with_exponent(y_label_, L.yt.exponent));
  p.restore();

  // Legend (above the data rectangle: nothing drawn later covers it).
  p.setRenderHint(QPainter::Antialiasing, true);
  for (const auto& e : L.legend) {
    const double ym = e.box.top() + fm.height() * 0.5 + 1;
    p.setPen(e.s->pen_);
    p.drawLine(QPointF(e.box.left(), ym), QPointF(e.box.left() + kLegendSample, ym));
    if (e.s->point_radius_ > 0) {
      p.setPen(Qt::NoPen);
      p.setBrush(e.s->pen_.color());
      p.drawEllipse(QPointF(e.box.left() + kLegendSample * 0.5, ym), e.s->point_radius_, e.s->point_radius_);
      p.setBrush(Qt::NoBrush);
    }
    p.setPen(QColor(40, 40, 40));
    p.drawText(QRectF(e.box.left() + kLegendSample + 6, e.box.top(), e.box.width() - kLegendSample - 6,
                      e.box.height()),
               Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, e.s->name_);
  }
  p.setRenderHint(QPainter::Antialiasing, false);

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
  draw_lines(p, m, 0, background_series_);
  p.restore();
}

void Plot::draw_lines(QPainter& p, const Mapper& m, size_t from, size_t to) {
  QPolygonF poly;
  for (size_t k = from; k < to; ++k) {
    const PlotSeries& s = *series_[k];
    if (!s.visible_ || s.points_.isEmpty()) continue;
    p.setPen(s.pen_);
    poly.clear();
    poly.reserve(s.points_.size());
    auto flush = [&] {
      if (poly.size() >= 2) p.drawPolyline(poly);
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
void Plot::paint_curves(QPainter& p, const Layout& L) {
  const QFontMetricsF fm(font());
  const QRectF& a = L.area;
  const Mapper mp{a, x_, y_, y_reversed_};
  auto px = [&](double x) { return mp.px(x); };
  auto py = [&](double y) { return mp.py(y); };

  // The live series (after the background's), clipped to the data rectangle.
  p.save();
  p.setClipRect(a.adjusted(-1, -1, 1, 1));
  p.setRenderHint(QPainter::Antialiasing, true);
  draw_lines(p, mp, background_series_, series_.size());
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
  std::vector<const PlotMarker*> labelled;
  std::vector<double> line_x, widths;
  for (const PlotMarker& m : markers_) {
    if (m.x < x_[0] || m.x > x_[1] || m.label.isEmpty()) continue;
    labelled.push_back(&m);
    line_x.push_back(px(m.x));
    widths.push_back(fm.horizontalAdvance(m.label) + 6);
  }
  const auto boxes = place_marker_labels(line_x, widths, a.adjusted(0, 1, 0, 0), fm.height());
  for (size_t k = 0; k < labelled.size(); ++k) {
    if (!boxes[k]) continue;
    p.fillRect(*boxes[k], QColor(255, 255, 255, 220));
    p.setPen(labelled[k]->colour);
    // A label wider than the plot (an impact's "max approach p = 0.03544" on
    // a 150 px plot) is cut at its end with an ellipsis, not clipped at both
    // ends by its centred box.
    const QString text = widths[k] > boxes[k]->width()
                             ? fm.elidedText(labelled[k]->label, Qt::ElideRight, boxes[k]->width() - 6)
                             : labelled[k]->label;
    p.drawText(*boxes[k], Qt::AlignCenter, text);
  }
  p.restore();
  // Frame.
  p.setPen(QPen(QColor(120, 120, 125), 1));
  p.drawRect(a);
}

} // namespace indentlab::gui
