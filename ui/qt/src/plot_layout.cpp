// The plot's legend and the band of its marker labels (plot_layout.hpp).

#include "plot_layout.hpp"

#include <algorithm>

namespace indentlab::gui::detail {

namespace {

/// The legend in `font`: entries flow in rows; the bottom of the last row.
double flow_legend(const std::vector<PlotSeries*>& series, const QFont& font, double pad, double top,
                   double row_w, std::vector<Plot::Layout::Entry>& out) {
  out.clear();
  const QFontMetricsF fm(font);
  double y = top, x = pad, row_h = 0;
  for (const PlotSeries* s : series) {
    if (!s->isVisible() || !s->inLegend() || s->name().isEmpty()) continue;
    const double text_w = std::min(fm.horizontalAdvance(s->name()) + 1, row_w - kLegendSample - 6);
    const QRectF text = fm.boundingRect(QRectF(0, 0, text_w, 1e4), Qt::TextWordWrap, s->name());
    const double w = kLegendSample + 6 + text.width() + 14, h = text.height() + 2;
    if (x > pad && x + w > pad + row_w) {
      y += row_h;
      x = pad;
      row_h = 0;
    }
    out.push_back({s, QRectF(x, y, w, h)});
    x += w;
    row_h = std::max(row_h, h);
  }
  return y + row_h;
}

} // namespace

double lay_out_legend(const std::vector<PlotSeries*>& series, const QFont& font, double pad, double top,
                      double row_w, double height, Plot::Layout& L) {
  double bottom = top;
  for (double factor : {1.0, 0.85, 0.72, 0.6}) {
    L.legend_font = scaled_font(font, factor);
    bottom = flow_legend(series, L.legend_font, pad, top, row_w, L.legend);
    if (bottom - top <= 0.2 * height) break;
  }
  return bottom;
}

std::vector<std::optional<QRectF>> marker_label_boxes(const std::vector<PlotMarker>& markers,
                                                      const std::array<double, 2>& x, const QRectF& area,
                                                      const QRectF& band, int rows, const QFontMetricsF& fm) {
  std::vector<double> line_x, widths;
  std::vector<std::size_t> index;
  for (std::size_t k = 0; k < markers.size(); ++k) {
    const PlotMarker& m = markers[k];
    if (m.x < x[0] || m.x > x[1] || m.label.isEmpty()) continue;
    index.push_back(k);
    line_x.push_back(area.left() + (m.x - x[0]) / (x[1] - x[0]) * area.width());
    widths.push_back(fm.horizontalAdvance(m.label) + 6);
  }
  const auto placed = place_marker_labels(line_x, widths, band, fm.height(), rows);
  std::vector<std::optional<QRectF>> out(markers.size());
  for (std::size_t k = 0; k < index.size(); ++k)
    out[index[k]] = placed[k];
  return out;
}

int marker_label_rows(const std::vector<PlotMarker>& markers, const std::array<double, 2>& x, double left,
                      double width, double height, const QFontMetricsF& fm) {
  const int most = std::min(3, static_cast<int>(0.2 * height / fm.height()));
  if (most <= 0) return 0;
  const QRectF area(left, 0, width, most * fm.height());
  int rows = 0;
  for (const auto& b : marker_label_boxes(markers, x, area, area, most, fm))
    if (b) rows = std::max(rows, static_cast<int>(b->top() / fm.height() + 0.5) + 1);
  return rows;
}

} // namespace indentlab::gui::detail
