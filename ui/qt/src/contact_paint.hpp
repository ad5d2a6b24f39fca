#pragma once
/// @file contact_paint.hpp
/// The painted field view's part of a friction run's contact bar
/// (indentlab/ui/contact_bar.hpp): the bar by node state, and its legend.

#include <functional>

#include <QFont>
#include <QPainter>
#include <QPointF>
#include <QRectF>

#include "indentlab/frame.hpp"
#include "indentlab/gui/drawn_text.hpp"

namespace indentlab::gui {

/// The bar's pieces (ui::contact_bar_pieces), each over its outline; `at`
/// maps world (x, Y) to widget pixels.
void paint_contact_states(QPainter& p, const Frame& f, bool mirror,
                          const std::function<QPointF(double, double)>& at);

/// The legend at the bottom left of `view` (widget pixels): a swatch and
/// the name of each state, then the stick zone (ui::stick_zone_text), on a
/// dark box; nothing for a frame without node states.
void paint_contact_legend(QPainter& p, const Frame& f, const QRectF& view, const QFont& font,
                          DrawnTextLog& log);

} // namespace indentlab::gui
