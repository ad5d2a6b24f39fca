#pragma once
/// @file chart.hpp
/// A small headless chart module (no Qt): a plain description of a figure
/// (one or more panels, side by side or stacked, each with line series,
/// scatter points, reference lines and a legend; a caption and footnotes under
/// the figure) and two writers of it:
///   - SVG: plain text, written by this module (no library);
///   - PNG: drawn with VTK's 2-D context through an OffscreenRenderer
///     (OSMesa or EGL, see offscreen.hpp), from the same geometry as the SVG.
///
/// Both writers draw the same laid-out primitives (chart_layout in the
/// implementation), so the SVG and the PNG of a figure agree. Coordinates of
/// the data are the user's (any unit); sizes (line widths, fonts, marker
/// radii) are in pixels of the output image. Nothing here is owned by
/// reference: a Figure is a value.
///
/// Example, a regime map:
/// @code
///   namespace c = indentlab::ui::chart;
///   c::Figure fig;
///   c::Panel& p = fig.panels.emplace_back();
///   p.title = "contact-edge regime";
///   p.x.label = "V / tan(theta)";
///   p.y.label = "alpha / c1";
///   c::Scatter& s = p.scatter.emplace_back();
///   s.label = "sub-Rayleigh";
///   s.x = {0.2, 0.4};  s.y = {0.19, 0.36};
///   p.lines.push_back({c::RefLine::Horizontal, 0.5067, "cR", c::kGrey, c::Dash::Dashed});
///   fig.caption = "kappa = 0.3";
///   c::write_svg(fig, "map.svg");
///   c::write_png(fig, "map.png");   // needs indentlab_use_offscreen(<exe>)
/// @endcode

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "indentlab/ui/offscreen.hpp"

namespace indentlab::ui::chart {

/// An sRGB colour, components in [0, 1].
struct Colour {
  double r = 0, g = 0, b = 0;
  bool operator==(const Colour&) const = default;
};

/// A few colours that read well on white (Tableau 10).
inline constexpr Colour kBlue{0.122, 0.467, 0.706}, kOrange{1.0, 0.498, 0.055}, kGreen{0.173, 0.627, 0.173},
    kRed{0.839, 0.153, 0.157}, kPurple{0.580, 0.404, 0.741}, kBrown{0.549, 0.337, 0.294},
    kGrey{0.45, 0.45, 0.45}, kBlack{0, 0, 0};

/// Line pattern. Dash lengths scale with the line width (SVG: stroke-dasharray).
enum class Dash { Solid, Dashed, Dotted, DashDot };

/// A polyline through (x[k], y[k]); x and y have the same length. Points with
/// a non-finite coordinate break the line (a gap).
struct Series {
  std::string label; ///< legend entry; empty: not in the legend
  std::vector<double> x, y;
  Colour colour = kBlue;
  Dash dash = Dash::Solid;
  double width = 2.0; ///< pixels
};

/// Markers (filled circles) at (x[k], y[k]).
struct Scatter {
  std::string label; ///< legend entry (drawn in `colour`); empty: none
  std::vector<double> x, y;
  Colour colour = kBlue;       ///< colour of every point, unless `colours` is given
  std::vector<Colour> colours; ///< per-point colours (empty, or one per point)
  double radius = 3.5;         ///< pixels
};

/// A horizontal (y = value) or vertical (x = value) line across the panel,
/// with its label written at the end of the line inside the panel.
struct RefLine {
  enum Orientation { Horizontal, Vertical };
  Orientation orientation = Horizontal;
  double value = 0;
  std::string label;
  Colour colour = kGrey;
  Dash dash = Dash::Dashed;
  double width = 1.2;
};

/// One axis. Range: fixed when both min and max are given; otherwise the
/// missing end comes from the data (series, scatter, reference lines) and is
/// rounded outwards to a tick. Ticks at 1, 2 or 5 times a power of ten.
struct Axis {
  std::string label;
  std::optional<double> min, max;
  bool include_zero = false; ///< the automatic range contains 0
};

/// Where the legend goes inside the panel.
enum class LegendPosition { TopRight, TopLeft, BottomRight, BottomLeft, None };

/// One panel: a plot area with its axes.
struct Panel {
  std::string title; ///< above the plot area (e.g. "(a) sigma_yy(x, 0, t)")
  Axis x, y;
  std::vector<Series> series;
  std::vector<Scatter> scatter;
  std::vector<RefLine> lines;
  LegendPosition legend = LegendPosition::TopRight;
};

/// A figure: panels in a row (SideBySide) or a column (Stacked), an optional
/// title above, and under them a caption and footnotes (wrapped to the width).
struct Figure {
  enum Layout { SideBySide, Stacked };
  std::vector<Panel> panels;
  Layout layout = SideBySide;
  std::string title;
  std::string caption;
  std::vector<std::string> footnotes;
  int width = 1200, height = 560; ///< size of the whole image in pixels (caption included)
  double font_size = 14;          ///< base font size in pixels (tick labels 0.85 of it)
  Colour background{1, 1, 1};
};

/// Ticks of a 1-2-5 sequence covering [lo, hi] with about `target` intervals
/// (indentlab::ui::axis_ticks, shared with the GUI's plots, unscaled, with at
/// most 4/3 target intervals):
/// multiples of the step s = {1, 2, 5} x 10^k that lie in [lo, hi] (to within
/// 1e-9 s). Empty when lo, hi are not finite or hi <= lo.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// The range an axis gets from data in [lo, hi]: the fixed ends kept, the
/// automatic ones rounded outwards to the 1-2-5 step; a degenerate or empty
/// range is widened around its value ([0, 1] without any data).
std::array<double, 2> axis_range(const Axis& axis, double lo, double hi);

/// The figure as an SVG document (UTF-8). Every series, scatter and reference
/// line is a <g> element with class "series", "scatter" or "refline" and a
/// data-label attribute carrying its label. Throws InputError when the figure
/// is malformed (no panel, size below 100 x 80, x/y or colours of different
/// lengths), naming the field.
std::string to_svg(const Figure& figure);
/// to_svg() into a file. Throws IoError when it cannot be written.
void write_svg(const Figure& figure, const std::string& path);

/// The figure drawn offscreen (an OffscreenRenderer of figure.width x
/// figure.height on `backend`: "osmesa", "egl" or "auto"). The executable
/// must render offscreen (CMake: indentlab_use_offscreen). Throws RenderError,
/// InputError as to_svg().
RgbaImage render(const Figure& figure, const std::string& backend = "auto");
/// render() then write_png().
void write_png(const Figure& figure, const std::string& path, const std::string& backend = "auto");

} // namespace indentlab::ui::chart
