// The plot's view under the mouse (plot.hpp, userView): the wheel zooms about
// the data point under the cursor, a drag pans, a double click returns to the
// automatic or fixed ranges. The view is kept as data ranges (x0, x1, y0, y1)
// and shown in place of the plot's own (update_ranges).

#include <algorithm>
#include <cmath>

#include <QMouseEvent>
#include <QWheelEvent>

#include "indentlab/gui/plot.hpp"

namespace indentlab::gui {

QPointF Plot::toData(const QPointF& w) {
  const QRectF a = dataRect(); // lays out with the ranges shown
  const double sx = (w.x() - a.left()) / a.width();
  const double sy = y_reversed_ ? (w.y() - a.top()) / a.height() : (a.bottom() - w.y()) / a.height();
  return {x_[0] + sx * (x_[1] - x_[0]), y_[0] + sy * (y_[1] - y_[0])};
}

void Plot::zoomAt(QPointF at, double factor, bool zoom_x, bool zoom_y) {
  if (!(factor > 0) || !std::isfinite(factor)) return;
  const QPointF c = toData(at);
  // About c: a point under the cursor stays under it. Not narrower than
  // 1e-9 of the magnitude (round-off), nor wider than 1e6 times the range.
  auto scaled = [factor](const std::array<double, 2>& r, double centre) {
    const double w = r[1] - r[0];
    const double f = std::clamp(factor, 1e-9 * std::max(1.0, std::fabs(centre)) / w, 1e6);
    return std::array<double, 2>{centre + (r[0] - centre) * f, centre + (r[1] - centre) * f};
  };
  const std::array<double, 2> x = zoom_x ? scaled(x_, c.x()) : x_;
  const std::array<double, 2> y = zoom_y ? scaled(y_, c.y()) : y_;
  view_ = std::array<double, 4>{x[0], x[1], y[0], y[1]};
  changed();
  // The new ranges' tick labels may move the data rectangle: shift the view
  // so that c is under the cursor again (a few passes settle the layout).
  for (int pass = 0; pass < 3; ++pass) {
    const QPointF off = c - toData(at);
    if (std::fabs(off.x()) <= 1e-12 * (x_[1] - x_[0]) && std::fabs(off.y()) <= 1e-12 * (y_[1] - y_[0])) break;
    auto& v = *view_;
    v = {v[0] + off.x(), v[1] + off.x(), v[2] + off.y(), v[3] + off.y()};
    changed();
  }
}

void Plot::panBy(QPointF pixels) {
  const QRectF a = dataRect();
  const double dx = -pixels.x() * (x_[1] - x_[0]) / a.width();
  const double dy = (y_reversed_ ? -pixels.y() : pixels.y()) * (y_[1] - y_[0]) / a.height();
  view_ = std::array<double, 4>{x_[0] + dx, x_[1] + dx, y_[0] + dy, y_[1] + dy};
  changed();
}

void Plot::resetView() {
  if (!view_) return;
  view_.reset();
  changed();
}

void Plot::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (notches == 0) {
    event->ignore();
    return;
  }
  const QRectF a = dataRect();
  const QPointF at = event->position();
  // Over the x tick labels: x only; left of the data (y tick labels): y only.
  const bool below = at.y() > a.bottom(), left = at.x() < a.left();
  zoomAt(at, std::pow(0.8, notches), !left || below, !below || left);
  event->accept();
}

void Plot::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  dragging_ = true;
  drag_last_ = event->position();
  setCursor(Qt::ClosedHandCursor);
  event->accept();
}

void Plot::mouseMoveEvent(QMouseEvent* event) {
  if (!dragging_) return QWidget::mouseMoveEvent(event);
  const QPointF d = event->position() - drag_last_;
  drag_last_ = event->position();
  if (d.x() != 0 || d.y() != 0) panBy(d);
  event->accept();
}

void Plot::mouseReleaseEvent(QMouseEvent* event) {
  if (!dragging_) return QWidget::mouseReleaseEvent(event);
  dragging_ = false;
  unsetCursor();
  event->accept();
}

void Plot::mouseDoubleClickEvent(QMouseEvent* event) {
  resetView();
  event->accept();
}

} // namespace indentlab::gui
