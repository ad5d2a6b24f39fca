#include "flow_layout.hpp"

#include <algorithm>

#include <QTimer>
#include <QWidget>

namespace indentlab::gui {

FlowLayout::FlowLayout(QWidget* parent, int spacing) : QLayout(parent), gap_(spacing) {
  setContentsMargins(0, 0, 0, 0);
}

FlowLayout::~FlowLayout() {
  while (QLayoutItem* item = takeAt(0))
    delete item;
}

void FlowLayout::addItem(QLayoutItem* item) {
  items_.append(item);
}

QLayoutItem* FlowLayout::itemAt(int index) const {
  return index >= 0 && index < items_.size() ? items_.at(index) : nullptr;
}

QLayoutItem* FlowLayout::takeAt(int index) {
  return index >= 0 && index < items_.size() ? items_.takeAt(index) : nullptr;
}

int FlowLayout::heightForWidth(int width) const {
  return arrange(QRect(0, 0, width, 0), false);
}

QSize FlowLayout::minimumSize() const {
  QSize size;
  for (const QLayoutItem* item : items_)
    size = size.expandedTo(item->minimumSize());
  const QMargins m = contentsMargins();
  size += QSize(m.left() + m.right(), m.top() + m.bottom());
  return {size.width(), std::max(size.height(), rows_height_)};
}

QSize FlowLayout::sizeHint() const {
  // One row: the width that wraps nothing.
  int width = 0, height = 0;
  for (const QLayoutItem* item : items_) {
    if (item->isEmpty()) continue;
    width += (width > 0 ? gap_ : 0) + item->sizeHint().width();
    height = std::max(height, item->sizeHint().height());
  }
  const QMargins m = contentsMargins();
  return {width + m.left() + m.right(), height + m.top() + m.bottom()};
}

void FlowLayout::setGeometry(const QRect& rect) {
  QLayout::setGeometry(rect);
  const int height = arrange(rect, true);
  if (height != rows_height_) {
    // The rows grew or shrank with the width: report the new minimum height
    // once this layout pass is over (the width does not depend on it, so a
    // second pass ends it).
    rows_height_ = height;
    if (QWidget* w = parentWidget())
      QTimer::singleShot(0, w, [this] {
        invalidate();
        if (QWidget* p = parentWidget()) p->updateGeometry();
      });
  }
}

int FlowLayout::arrange(const QRect& rect, bool apply) const {
  const QRect area = rect.marginsRemoved(contentsMargins());
  int x = area.x(), y = area.y(), row_height = 0;
  for (QLayoutItem* item : items_) {
    if (item->isEmpty()) continue;
    const QSize hint = item->sizeHint().boundedTo(QSize(area.width(), item->sizeHint().height()));
    if (x > area.x() && x + hint.width() > area.right() + 1) { // wrap
      x = area.x();
      y += row_height + gap_;
      row_height = 0;
    }
    if (apply) item->setGeometry(QRect(QPoint(x, y), hint));
    x += hint.width() + gap_;
    row_height = std::max(row_height, hint.height());
  }
  const QMargins m = contentsMargins();
  return y + row_height - rect.y() + m.bottom();
}

} // namespace indentlab::gui
