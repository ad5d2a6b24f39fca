#pragma once
/// @file polyline_clip.hpp
/// The part of a plot's polyline that can colour a pixel of its clip
/// (Plot's live and static curves): the points before it and after it are
/// left to the clip in a stroke of the whole line, but Qt's stroker still
/// computes every segment and join, so a curve of 1601 surface nodes with a
/// tenth of them in view costs as much as one wholly in view.
///
/// The leading points that all lie left of the clip by more than `margin`
/// (or all right of it) are dropped but the last of them, and likewise the
/// trailing ones but the first. What is dropped is stroked wholly outside
/// the clip: a closed outline there adds nothing to the winding number of a
/// pixel inside, so the antialiased stroke inside the clip is the same,
/// pixel for pixel, for a margin of half the pen's width and two pixels
/// (round joins and flat caps reach half the width from a point). A dashed
/// or dotted pen keeps its leading points (its pattern runs from the first
/// point; setting the dash offset to the dropped length did not give the
/// same pixels, measured) and loses only the trailing ones. Checked against
/// Qt's stroke of the whole polyline (test_polyline_clip).

#include <QPainter>
#include <QPen>
#include <QPolygonF>

namespace indentlab::gui {

/// The points [first, last] of a polyline that can colour a pixel within
/// [left, right] (device x); empty (first > last) when every point lies
/// beyond the same side.
struct PolylineSpan {
  qsizetype first = 0, last = -1;
  bool empty() const { return first > last; }
};

PolylineSpan polyline_span(const QPolygonF& poly, qreal left, qreal right, qreal margin);

/// The margin for `pen`: half its width and two pixels.
qreal polyline_margin(const QPen& pen);

/// Strokes `poly` with the painter's pen as drawPolyline does; the points
/// polyline_span leaves out (a dashed pen's trailing ones only) are not
/// passed to Qt. [left, right] is the painter's clip in x (set by the caller).
void draw_clipped_polyline(QPainter& p, const QPolygonF& poly, qreal left, qreal right);

} // namespace indentlab::gui
