// The Mach lines painted with QPainter (mach_lines_paint.hpp).

#include "mach_lines_paint.hpp"

#include <QColor>
#include <QFontMetricsF>
#include <QPainter>
#include <QPen>

namespace indentlab::gui::detail {

namespace {

// The P and S fronts' colours (ui/render field_scene.cpp, mach_overlay.cpp).
QColor wave_colour(char wave) {
  return wave == 'P' ? QColor::fromRgbF(0.55f, 0.95f, 0.85f) : QColor::fromRgbF(0.98f, 0.55f, 0.85f);
}

} // namespace

void paint_mach_lines(QPainter& p, const std::vector<ui::MachLine>& lines, const WorldToWidget& at) {
  for (const ui::MachLine& m : lines) {
    const QPointF a = at(m.from[0], m.from[1]), b = at(m.to[0], m.to[1]);
    p.setPen(QPen(QColor::fromRgbF(0.05f, 0.05f, 0.06f), 4.0, Qt::SolidLine, Qt::FlatCap));
    p.drawLine(a, b);
    p.setPen(QPen(wave_colour(m.wave), 2.0, Qt::SolidLine, Qt::FlatCap));
    p.drawLine(a, b);
  }
}

void paint_mach_labels(QPainter& p, const std::vector<ui::MachLine>& lines, const WorldToWidget& at,
                       const std::function<bool(double x, double Y)>& inside, const QFontMetricsF& fm,
                       DrawnTextLog& log) {
  for (const ui::MachLine& m : lines) {
    if (!inside(m.label[0], m.label[1])) continue;
    const QString text = QString::fromStdString(ui::mach_label(m));
    const QPointF corner = at(m.label[0], m.label[1]); // the label's top right
    const QRectF box(corner.x() - fm.horizontalAdvance(text), corner.y(), fm.horizontalAdvance(text),
                     fm.height());
    bool covers = false;
    for (const DrawnText& t : log.items())
      covers = covers || t.box.intersects(box);
    if (covers) continue;
    p.setPen(wave_colour(m.wave));
    log.draw(p, QPointF(box.left(), box.top() + fm.ascent()), text);
  }
}

} // namespace indentlab::gui::detail
