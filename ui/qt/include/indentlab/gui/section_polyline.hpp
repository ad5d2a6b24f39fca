#pragma once
/// @file section_polyline.hpp
/// The vertices of the field view's lines (the displaced surface, the punch
/// face, the contact, the fronts), fewer: without changing their stroke
/// (flat runs, the thinning below a pixel the view has always had), and
/// straightened within 1/64 px (a few grey levels of its edges' pixels).
///
/// Qt's antialiased stroker costs per vertex (a segment and a join each):
/// the surface of the 4x finer grid has 1601 nodes across ~500 px, and where
/// the waves have not reached it, it lies flat (v exactly 0), so that most
/// of its vertices sit on one horizontal line.

#include <cmath>

#include <QPointF>
#include <QPolygonF>

namespace indentlab::gui {

/// Appends q to poly, or, where q lies less than 1 px (in x and in y) from
/// the vertex before the last, replaces the last vertex by it: the line
/// keeps its last point and loses detail below a pixel (before it, the
/// stroker of the surface and the punch face, 1601 points each at d/400,
/// took 9.5 M of the field view's 18 M instructions a redraw, callgrind).
/// Inline: the view calls it for every node of its lines (about 5000 a
/// redraw at d/400).
inline void append_thinned(QPolygonF& poly, QPointF q) {
  const qsizetype n = poly.size();
  if (n >= 2) {
    const QPointF d = q - poly[n - 2];
    if (std::fabs(d.x()) < 1.0 && std::fabs(d.y()) < 1.0) {
      poly[n - 1] = q; // the last point stays the newest
      return;
    }
  }
  poly.append(q);
}

/// The polyline without the inner vertices of each run of three or more
/// consecutive vertices of exactly the same y whose x goes one way (its
/// first and last kept; a vertex where the line turns back stays).
/// The stroke is the same, pixel for pixel: such a run is one straight
/// horizontal segment, and the outline the stroker makes of it gains no
/// edge that a horizontal scan crosses (test_section_polyline checks the
/// strokes of the field view's pens against those of the whole polyline).
QPolygonF without_flat_interior(const QPolygonF& poly);

/// The tolerance of straightened() for the field view's lines: 1/64 px,
/// the step of the coordinates Qt's rasteriser takes (26.6 fixed point).
constexpr qreal kStraightenTolerance = 1.0 / 64;

/// The polyline without the inner vertices that lie within `tolerance`
/// (pixels) of the segment that replaces them: of each run of consecutive
/// vertices, from the last vertex kept, the farthest one whose segment
/// passes within `tolerance` of every vertex between and reaches as far as
/// each of them (so that the nearest point of the line to each lies on the
/// segment) is kept, and the run starts again there (one pass: the cone of
/// directions that pass within the tolerance of the run's vertices,
/// narrowed vertex by vertex). The first and last vertex stay; the output
/// is a subsequence of `poly`; `poly` itself for tolerance <= 0.
///
/// Not the same pixels: the outline the stroker makes moves by up to about
/// the tolerance, and an antialiased edge's pixels by a few grey levels
/// (test_section_polyline bounds it). What it saves: the stroker's cost per
/// vertex; the fronts (arcs of radius r px, a vertex a pixel) keep about one
/// vertex in sqrt(8 r tolerance), the surface beyond the waves' reach fewer.
QPolygonF straightened(const QPolygonF& poly, qreal tolerance);

} // namespace indentlab::gui
