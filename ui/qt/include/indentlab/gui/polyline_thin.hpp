#pragma once
/// @file polyline_thin.hpp
/// A dense polyline cut to what its device pixel columns can show (a
/// Plot's solid curves: a surface curve of 1601 nodes at d/400 has about
/// ten points to a column late in a run, and Qt strokes every segment and
/// join it is given). Of each run of consecutive points in one device
/// column, the first, the lowest, the highest and the last are kept, in
/// their order, each once.
///
/// What it keeps: every column's highest and lowest point, so the thinned
/// polyline spans each column's whole height, and the points through which
/// it enters and leaves each column, so the segments between columns are
/// the same. What it changes: inside a column the zigzag between its
/// extremes becomes at most three segments, and with a pen wider than a
/// pixel a segment moved within its column inks the columns beside it a
/// little differently: each column's inked extent stays within the whole
/// stroke's extents of the columns within half the pen's width, and a few
/// pixels a column differ by some grey levels (measured, and bounded, in
/// test_polyline_thin and test_thinned_plots). A visually equivalent
/// drawing, not the same pixels: Plot::setCurveThinning(false) strokes
/// every point.
///
/// Only where it pays: a run of kThinMinRun - 1 points or fewer is kept
/// whole (thinning could keep all of them), so a polyline of at most that
/// many points to a column, a surface curve at d/100, is stroked pixel for
/// pixel as before. The choice for a run depends on that run's points
/// alone: a curve that grows at its end (the plot's trail) changes only in
/// its last column.

#include <QPolygonF>
#include <QTransform>

namespace indentlab::gui {

/// Device pixel columns of painter coordinates: the column of x is
/// floor(scale * x + offset) (scale: the device pixel ratio, or the
/// painter's x scale; offset: its x translation, device pixels).
struct DeviceColumns {
  qreal scale = 1, offset = 0;
  /// The columns of the painter's combined transform (QPainter::combinedTransform),
  /// if it maps x to device x alone (no rotation or shear, a nonzero scale).
  static bool of(const QTransform& t, DeviceColumns& out);
  long long column(qreal x) const;
};

/// Runs of one column with fewer points than this are kept whole.
constexpr qsizetype kThinMinRun = 5;

/// `poly` (finite points, painter coordinates) with each run of
/// consecutive points in one column of kThinMinRun points or more cut to
/// its first, lowest (largest y), highest (smallest y) and last point, in
/// their order, each once; ties keep the earliest. The output is a
/// subsequence of the input; `poly` itself where no run is cut.
QPolygonF thin_to_columns(const QPolygonF& poly, const DeviceColumns& columns);

} // namespace indentlab::gui
