#pragma once
/// @file regime_map.hpp
/// The regime map of a sweep (docs/sweeps.md), drawn
/// headless with the chart module (chart.hpp): SVG always, PNG through the
/// offscreen renderer.
///
/// One axis: alpha/c1 against the axis (against alpha0 = V / (c1 tan theta)
/// when the axis is motion.V or punch.tan_theta of a smooth wedge at constant
/// speed; against alpha0 = sqrt(a / 2b) for motion.a or punch.b of a
/// parabola at constant acceleration), points coloured by regime, the
/// reference curve where one exists ((19) subsonic wedge, alpha0 supersonic,
/// (P) parabola), and the speeds cR, c2, c1 (horizontal lines, or curves
/// when kappa is the axis).
/// Two axes: the cases on the plane of the two axes (the first on x, as
/// alpha0 when it is motion.V of the wedge), coloured by regime, with the
/// analytic regime boundaries drawn over them when they apply: V = V_R
/// (alpha0 = V_R / tan(theta), a function of kappa only) and V = c1 tan(theta)
/// (alpha0 = 1).

#include <string>
#include <vector>

#include "indentlab/sweep.hpp"
#include "indentlab/ui/chart.hpp"

namespace indentlab::ui {

/// The map as a chart figure, from the spec and the table's rows (only ok
/// rows are drawn; the others are counted in a footnote). Throws
/// InputError("axes", ...) for a sweep of more than two axes.
chart::Figure regime_map_figure(const SweepSpec& spec, const std::vector<SweepRow>& rows);

/// Where a row is drawn: the position of its point in regime_map_figure's
/// panel (data coordinates of that panel), for hit-testing by a viewer.
struct RegimeMapPoint {
  long case_index = 0;
  double x = 0, y = 0;
};
/// One entry per row that regime_map_figure draws as a point (ok rows with a
/// finite position), in row order. Throws as regime_map_figure.
std::vector<RegimeMapPoint> regime_map_points(const SweepSpec& spec, const std::vector<SweepRow>& rows);

/// Read dir/results.csv, write dir/regime_map.svg and dir/regime_map.png
/// (backend "osmesa", "egl" or "auto"). Returns the paths written. Throws
/// IoError / RenderError (the SVG is written before the PNG is tried).
std::vector<std::string> write_regime_map(const SweepSpec& spec, const std::string& dir,
                                          const std::string& backend = "auto");

} // namespace indentlab::ui
