#pragma once
/// @file polyline_clip.hpp
/// The part of a plot's polyline that can colour a pixel of its clip
/// (Plot's live and static curves), and the points of it that add nothing:
/// Qt's stroker computes every segment and join it is given, inside the
/// clip or not, so a curve of 1601 surface nodes with a tenth of them in
/// view costs as much as one wholly in view, and a run of nodes at one
/// height (a contact stress that is zero off the contact) as much as a
/// curve.
///
/// The leading segments that each lie wholly beyond a side of the clip by
/// more than `margin` (left, right, above or below) are dropped, and
/// likewise the trailing ones. What is dropped is stroked wholly outside the
/// clip: a closed outline there adds nothing to the winding number of a
/// pixel inside, so the antialiased stroke inside the clip is the same,
/// pixel for pixel, for a margin of half the pen's width and two pixels
/// (round joins and flat caps reach half the width from a point). A dashed
/// or dotted pen keeps its leading points (its pattern runs from the first
/// point; setting the dash offset to the dropped length did not give the
/// same pixels, measured) and loses only the trailing ones.
///
/// Solid pens wider than a pixel only (Qt draws thinner ones segment by
/// segment; merging changed their pixels, measured): of five or more consecutive points at exactly the same
/// device y, with x monotone through them, only the first two and the last
/// two are kept (merge_level_runs). The stroke is the same set; its outline
/// is the same but for vertices on horizontal edges, which the antialiasing
/// rasterizer gives no area or cover: the joins between the level segments
/// add nothing (the offset points meet), and the joins at the run's ends
/// see the same two segments as before (Qt's inner join depends on the
/// segments' lengths: merging to the run's ends alone changed pixels,
/// measured). Both checked against Qt's stroke of
/// the whole polyline (test_polyline_clip).

#include <QPainter>
#include <QPen>
#include <QPolygonF>
#include <QRectF>

namespace indentlab::gui {

/// The points [first, last] of a polyline that can colour a pixel of the
/// clip (device pixels); empty (first > last) when no segment can.
struct PolylineSpan {
  qsizetype first = 0, last = -1;
  bool empty() const { return first > last; }
};

/// The span for a clip of [left, right] in x, of any height.
PolylineSpan polyline_span(const QPolygonF& poly, qreal left, qreal right, qreal margin);
/// The span for the clip rectangle `clip`.
PolylineSpan polyline_span(const QPolygonF& poly, const QRectF& clip, qreal margin);

/// The margin for `pen`: half its width and two pixels.
qreal polyline_margin(const QPen& pen);

/// poly[first, last] with every run of five or more points at the same y
/// (exactly), x monotone through the run, cut to its first two and last two.
QPolygonF merge_level_runs(const QPolygonF& poly, qsizetype first, qsizetype last);

/// Strokes `poly` with the painter's pen as drawPolyline does, without the
/// points polyline_span leaves out (a dashed pen's trailing ones only) and,
/// for a solid pen wider than a pixel, with its level runs merged. The clip is [left, right] in x, or the
/// rectangle `clip`: the painter's clip (set by the caller).
void draw_clipped_polyline(QPainter& p, const QPolygonF& poly, qreal left, qreal right);
void draw_clipped_polyline(QPainter& p, const QPolygonF& poly, const QRectF& clip);

} // namespace indentlab::gui
