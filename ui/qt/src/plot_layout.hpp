#pragma once
// The laid-out plot (Plot's private Layout; plot.hpp): computed in plot.cpp
// (layout_now) with the legend and the marker labels' band of
// plot_layout.cpp, drawn in plot_paint.cpp. Only the plot's sources include
// this.

#include <array>
#include <vector>

#include <QFont>
#include <QFontMetricsF>
#include <QRectF>

#include "indentlab/gui/plot.hpp"

namespace indentlab::gui {

struct Plot::Layout {
  QRectF area; // the data rectangle, pixels
  Ticks xt, yt;
  double title_h = 0;
  struct Entry {
    const PlotSeries* s;
    QRectF box; // sample + text
  };
  std::vector<Entry> legend;
  QFont legend_font; // the plot's, or smaller where the legend would take too much of the height
  // The marker labels' rows, between the legend and the data rectangle:
  // the labels never cover a curve. Empty (0 rows) without labelled markers.
  QRectF marker_band;
  int marker_rows = 0;
};

/// Widget pixels of data coordinates in the data rectangle `a`.
struct Plot::Mapper {
  QRectF a;
  std::array<double, 2> x, y;
  bool reversed;
  double px(double v) const { return a.left() + (v - x[0]) / (x[1] - x[0]) * a.width(); }
  double py(double v) const {
    const double s = (v - y[0]) / (y[1] - y[0]);
    return reversed ? a.top() + s * a.height() : a.bottom() - s * a.height();
  }
};

namespace detail {
constexpr double kLegendSample = 24; // px of line in a legend entry

/// The legend of `series` (the visible ones with a name, in the legend) in
/// rows of width `row_w` from (pad, top); an entry wider than a row wraps
/// its text. The font is the plot's `font`, made smaller (down to 0.6 of it)
/// while the legend would take more than a fifth of the plot's `height`.
/// Fills L.legend and L.legend_font; returns the bottom of its last row
/// (`top` without entries).
double lay_out_legend(const std::vector<PlotSeries*>& series, const QFont& font, double pad, double top,
                      double row_w, double height, Plot::Layout& L);

/// The rows of marker labels the markers in the x range `x` need on a data
/// rectangle from `left` of width `width` (data x to pixels linearly), at
/// most 3 and at most a fifth of `height` of rows of the font's height.
int marker_label_rows(const std::vector<PlotMarker>& markers, const std::array<double, 2>& x, double left,
                      double width, double height, const QFontMetricsF& fm);

/// The label boxes of the markers in the x range `x` (nullopt: not in
/// range, no label, or no free row), in `band`'s `rows`.
std::vector<std::optional<QRectF>> marker_label_boxes(const std::vector<PlotMarker>& markers,
                                                      const std::array<double, 2>& x, const QRectF& area,
                                                      const QRectF& band, int rows, const QFontMetricsF& fm);
} // namespace detail

} // namespace indentlab::gui
