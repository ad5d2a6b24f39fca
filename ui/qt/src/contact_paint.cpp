// A friction run's contact bar and its legend, painted (contact_paint.hpp).

#include "contact_paint.hpp"

#include <QFontMetricsF>
#include <QPen>
#include <QPolygonF>

#include "indentlab/ui/contact_bar.hpp"

namespace indentlab::gui {

namespace {

QColor colour(const std::array<double, 3>& c) {
  return QColor::fromRgbF(float(c[0]), float(c[1]), float(c[2]));
}

} // namespace

void paint_contact_states(QPainter& p, const Frame& f, bool mirror,
                          const std::function<QPointF(double, double)>& at) {
  const std::vector<ui::ContactBarPiece> pieces = ui::contact_bar_pieces(f, mirror);
  std::vector<QPolygonF> lines;
  for (const auto& piece : pieces) {
    QPolygonF poly;
    for (const auto& q : piece.line)
      poly.append(at(q[0], q[1]));
    lines.push_back(poly);
  }
  QPen outline(colour(ui::kContactBarOutline), ui::kContactBarOutlineWidth);
  outline.setCapStyle(Qt::FlatCap);
  p.setPen(outline);
  for (const QPolygonF& poly : lines)
    p.drawPolyline(poly);
  for (size_t k = 0; k < pieces.size(); ++k) {
    QPen pen(colour(ui::contact_state_colour(pieces[k].state)), ui::kContactBarWidth);
    pen.setCapStyle(Qt::FlatCap);
    p.setPen(pen);
    p.drawPolyline(lines[k]);
  }
}

void paint_contact_legend(QPainter& p, const Frame& f, const QRectF& view, const QFont& font,
                          DrawnTextLog& log) {
  if (!ui::has_contact_states(f)) return;
  p.save();
  p.setFont(font);
  const QFontMetricsF fm(font);
  const QString zone = QString::fromStdString(ui::stick_zone_text(f));
  const double pad = 4, sw = 2.2 * fm.height(), gap = fm.horizontalAdvance(QStringLiteral("  "));
  const QString names[2] = {QString::fromUtf8(ui::contact_state_name(NodeContact::Stick)),
                            QString::fromUtf8(ui::contact_state_name(NodeContact::Slip))};
  double w = 2 * pad;
  for (const QString& n : names)
    w += sw + 4 + fm.horizontalAdvance(n) + gap;
  if (!zone.isEmpty()) w += fm.horizontalAdvance(zone);
  const double hgt = fm.height() + 2 * pad;
  const QRectF box(view.left() + 0.02 * view.width(), view.bottom() - hgt - 0.01 * view.height(), w, hgt);
  p.fillRect(box, QColor(10, 10, 12, 200));
  double x = box.left() + pad;
  const double mid = box.center().y();
  for (int k = 0; k < 2; ++k) {
    const NodeContact s = k == 0 ? NodeContact::Stick : NodeContact::Slip;
    QPen pen(colour(ui::contact_state_colour(s)), ui::kContactBarWidth);
    pen.setCapStyle(Qt::FlatCap);
    p.setPen(pen);
    p.drawLine(QPointF(x, mid), QPointF(x + sw, mid));
    x += sw + 4;
    p.setPen(QColor(236, 238, 242));
    const double tw = fm.horizontalAdvance(names[k]);
    log.draw(p, QRectF(x, box.top() + pad, tw + 1, fm.height()), Qt::AlignLeft | Qt::AlignVCenter, names[k]);
    x += tw + gap;
  }
  if (!zone.isEmpty())
    log.draw(p, QRectF(x, box.top() + pad, fm.horizontalAdvance(zone) + 1, fm.height()),
             Qt::AlignLeft | Qt::AlignVCenter, zone);
  p.restore();
}

} // namespace indentlab::gui
