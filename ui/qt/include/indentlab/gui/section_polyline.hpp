#pragma once
/// @file section_polyline.hpp
/// The vertices of the field view's lines (the displaced surface, the punch
/// face, the contact, the fronts), fewer without changing their stroke.
///
/// Qt's antialiased stroker costs per vertex (a segment and a join each):
/// the surface of the 4x finer grid has 1601 nodes across ~500 px, and where
/// the waves have not reached it, it lies flat (v exactly 0), so that most
/// of its vertices sit on one horizontal line.

#include <QPointF>
#include <QPolygonF>

namespace indentlab::gui {

/// Appends q to poly, or, where q lies less than 1 px (in x and in y) from
/// the vertex before the last, replaces the last vertex by it: the line
/// keeps its last point and loses detail below a pixel (before it, the
/// stroker of the surface and the punch face, 1601 points each at d/400,
/// took 9.5 M of the field view's 18 M instructions a redraw, callgrind).
void append_thinned(QPolygonF& poly, QPointF q);

/// The polyline without the inner vertices of each run of three or more
/// consecutive vertices of exactly the same y whose x goes one way (its
/// first and last kept; a vertex where the line turns back stays).
/// The stroke is the same, pixel for pixel: such a run is one straight
/// horizontal segment, and the outline the stroker makes of it gains no
/// edge that a horizontal scan crosses (test_section_polyline checks the
/// strokes of the field view's pens against those of the whole polyline).
QPolygonF without_flat_interior(const QPolygonF& poly);

} // namespace indentlab::gui
