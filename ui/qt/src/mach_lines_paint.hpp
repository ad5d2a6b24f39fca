#pragma once
// The Mach lines of a sliding punch painted with QPainter (the field view's
// painted section, field_view_paint.cpp), as the VTK scene draws them
// (ui/render mach_overlay.cpp): each line 2 px wide in its wave's colour over
// a 4 px dark one, labelled "P  41.8°" with the label's top right corner
// just past the line's far end.

#include <functional>
#include <vector>

#include <QPointF>

#include "indentlab/gui/drawn_text.hpp"
#include "indentlab/ui/mach_lines.hpp"

class QPainter;
class QFontMetricsF;

namespace indentlab::gui::detail {

/// World (x, Y) (d) to widget pixels.
using WorldToWidget = std::function<QPointF(double x, double Y)>;

/// The lines (clipped to the painter's clip rectangle by the caller).
void paint_mach_lines(QPainter& p, const std::vector<ui::MachLine>& lines, const WorldToWidget& at);
/// Their labels, those whose point is inside (inside(x, Y)), each left out
/// where it would cover a text drawn before it (log).
void paint_mach_labels(QPainter& p, const std::vector<ui::MachLine>& lines, const WorldToWidget& at,
                       const std::function<bool(double x, double Y)>& inside, const QFontMetricsF& fm,
                       DrawnTextLog& log);

} // namespace indentlab::gui::detail
