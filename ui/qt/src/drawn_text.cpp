// Recording and checking where text was painted (see drawn_text.hpp).

#include "indentlab/gui/drawn_text.hpp"

#include <algorithm>

#include <QFontMetricsF>
#include <QPaintDevice>
#include <QPainter>

namespace indentlab::gui {

namespace {

QString describe(const DrawnText& t) {
  const QRectF& b = t.box;
  return QStringLiteral("'%1' [%2,%3 %4x%5]")
      .arg(t.text)
      .arg(b.x(), 0, 'f', 1)
      .arg(b.y(), 0, 'f', 1)
      .arg(b.width(), 0, 'f', 1)
      .arg(b.height(), 0, 'f', 1);
}

bool inside(const QRectF& box, const QRectF& outer, double slack) {
  return box.left() >= outer.left() - slack && box.top() >= outer.top() - slack &&
         box.right() <= outer.right() + slack && box.bottom() <= outer.bottom() + slack;
}

} // namespace

void DrawnTextLog::add(QPainter& p, const QString& text, const QRectF& box, const QRectF& allowed) {
  const QTransform& t = p.worldTransform();
  items_.push_back({text, t.mapRect(box), t.mapRect(allowed)});
}

void DrawnTextLog::draw(QPainter& p, const QRectF& rect, int flags, const QString& text, QRectF* bounding) {
  QRectF box;
  p.drawText(rect, flags, text, &box);
  if (bounding) *bounding = box;
  QRectF allowed = rect;
  if ((flags & Qt::TextDontClip) && p.device())
    allowed = p.worldTransform().inverted().mapRect(QRectF(0, 0, p.device()->width(), p.device()->height()));
  add(p, text, box, allowed);
}

void DrawnTextLog::draw(QPainter& p, const QPointF& baseline, const QString& text) {
  p.drawText(baseline, text);
  const QFontMetricsF fm(p.font());
  const QRectF box(baseline.x(), baseline.y() - fm.ascent(), fm.horizontalAdvance(text), fm.height());
  const QRectF all =
      p.device()
          ? p.worldTransform().inverted().mapRect(QRectF(0, 0, p.device()->width(), p.device()->height()))
          : box;
  add(p, text, box, all);
}

std::vector<QString> text_layout_problems(const std::vector<DrawnText>& texts, const QRectF& widget,
                                          double slack) {
  std::vector<QString> out;
  auto shown = [](const DrawnText& t) { return !t.text.trimmed().isEmpty() && !t.box.isEmpty(); };
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const DrawnText& a = texts[i];
    if (!shown(a)) continue;
    if (!inside(a.box, a.allowed, slack) || !inside(a.box, widget, slack))
      out.push_back(QStringLiteral("cut: %1 (allowed [%2,%3 %4x%5])")
                        .arg(describe(a))
                        .arg(a.allowed.x(), 0, 'f', 1)
                        .arg(a.allowed.y(), 0, 'f', 1)
                        .arg(a.allowed.width(), 0, 'f', 1)
                        .arg(a.allowed.height(), 0, 'f', 1));
    for (std::size_t j = i + 1; j < texts.size(); ++j) {
      const DrawnText& b = texts[j];
      if (!shown(b)) continue;
      const QRectF c = a.box & b.box;
      if (c.width() > slack && c.height() > slack)
        out.push_back(QStringLiteral("overlap: %1 and %2").arg(describe(a), describe(b)));
    }
  }
  return out;
}

QFont scaled_font(const QFont& base, double factor) {
  QFont f = base;
  if (f.pixelSize() > 0)
    f.setPixelSize(std::max(1, static_cast<int>(f.pixelSize() * factor + 0.5)));
  else
    f.setPointSizeF(f.pointSizeF() * factor);
  return f;
}

} // namespace indentlab::gui
