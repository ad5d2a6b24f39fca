#include "elided_label.hpp"

#include <QEvent>
#include <QFontMetrics>
#include <QMargins>

namespace indentlab::gui {

ElidedLabel::ElidedLabel(QWidget* parent) : QLabel(parent) {
  setTextFormat(Qt::PlainText);
  setWordWrap(false);
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

void ElidedLabel::setFullText(const QString& text) {
  full_ = text;
  setToolTip(text);
  elide();
}

QSize ElidedLabel::one_line(int text_width) const {
  const QMargins m = contentsMargins();
  return {text_width + m.left() + m.right() + 2 * margin(),
          fontMetrics().height() + m.top() + m.bottom() + 2 * margin()};
}

QSize ElidedLabel::sizeHint() const {
  return one_line(20 * fontMetrics().averageCharWidth());
}

QSize ElidedLabel::minimumSizeHint() const {
  return one_line(fontMetrics().horizontalAdvance(QStringLiteral("x…x")));
}

void ElidedLabel::resizeEvent(QResizeEvent* event) {
  QLabel::resizeEvent(event);
  elide();
}

void ElidedLabel::changeEvent(QEvent* event) {
  QLabel::changeEvent(event);
  if (event->type() == QEvent::FontChange) elide();
}

void ElidedLabel::elide() {
  setText(fontMetrics().elidedText(full_, Qt::ElideMiddle, contentsRect().width() - 2 * margin()));
}

} // namespace indentlab::gui
