#include "colour_legend.hpp"

#include <algorithm>
#include <cmath>

#include <vtkCoordinate.h>
#include <vtkLookupTable.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "colour_maps.hpp"
#include "indentlab/ui/field_style.hpp"

namespace indentlab::ui::detail {

void style_text(vtkTextProperty* p, int size, double r, double g, double b, bool bold) {
  p->SetFontFamilyToArial();
  p->SetFontSize(size);
  p->SetColor(r, g, b);
  p->SetBold(bold);
  p->SetItalic(false);
  p->SetShadow(false);
}

std::array<int, 2> viewport_size(vtkRenderer* renderer) {
  vtkRenderWindow* w = renderer->GetRenderWindow();
  const int* size = w ? w->GetSize() : nullptr;
  const double* vp = renderer->GetViewport();
  const int wd = size && size[0] > 0 ? size[0] : 1280;
  const int h = size && size[1] > 0 ? size[1] : 720;
  return {std::max(1, static_cast<int>(std::lround(wd * (vp[2] - vp[0])))),
          std::max(1, static_cast<int>(std::lround(h * (vp[3] - vp[1]))))};
}

ColourLegend::ColourLegend() : diverging(diverging_lookup_table()), sequential(sequential_lookup_table()) {
  bar->SetOrientationToVertical();
  bar->SetNumberOfLabels(5);
  bar->SetMaximumNumberOfColors(256);
  bar->SetDrawFrame(false);
  bar->SetUnconstrainedFontSize(true);
  bar->SetTextPositionToSucceedScalarBar();
  bar->SetPosition(0.875, 0.08);
  bar->SetPosition2(0.115, 0.74);
  bar->SetBarRatio(0.28);
  bar->SetLookupTable(diverging);
  bar_title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar_title->SetPosition(0.985, 0.86);
  time_label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  time_label->SetPosition(0.02, 0.935);
}

ColourLegend::~ColourLegend() = default;

void ColourLegend::add_to(vtkRenderer* renderer) {
  renderer->AddActor2D(bar);
  renderer->AddActor2D(bar_title);
  renderer->AddActor2D(time_label);
}

void ColourLegend::apply_font_sizes(int vh) {
  const int base = std::max(11, vh / 38);
  style_text(time_label->GetTextProperty(), std::max(13, vh / 28), 0.93, 0.94, 0.96, true);
  style_text(bar_title->GetTextProperty(), base, 0.93, 0.94, 0.96, true);
  bar_title->GetTextProperty()->SetJustificationToRight();
  style_text(bar->GetLabelTextProperty(), base, 0.85, 0.86, 0.90);
  style_text(bar->GetTitleTextProperty(), base, 0.85, 0.86, 0.90);
}

vtkLookupTable* ColourLegend::map(const Frame& f, const ViewOptions& o, int rows,
                                  std::array<double, 2>* range) {
  const bool is_signed = field_is_signed(f.field) || o.signed_values;
  if (o.follow_range)
    *range = follow_colour_range(f, rows, is_signed);
  else
    *range = {o.range_min, o.range_max > o.range_min ? o.range_max : o.range_min + 1e-12};
  vtkLookupTable* lut = is_signed ? diverging : sequential;
  lut->SetTableRange((*range)[0], (*range)[1]);
  return lut;
}

void ColourLegend::show_bar(const Frame& f, vtkLookupTable* lut, const std::array<double, 2>& range,
                            const std::string& title_prefix, bool visible) {
  bar->SetVisibility(visible);
  bar_title->SetVisibility(visible);
  if (!visible) return;
  // The bar shows the range in a power of ten that keeps its labels short:
  // "u [1e-3 d]" with labels -1.33 ... 1.33.
  double scale = 1;
  const std::string title = colour_bar_title(f.field, range, &scale, f.geometry);
  const std::array<double, 2> scaled{range[0] * scale, range[1] * scale};
  // The map's own range (set by map() every frame) is not what the bar
  // shows; its colours change only with its identity. So the copy is
  // redone when the map or the scaled range differs, or the map was changed
  // otherwise since (its time stamp moved with anything but SetTableRange
  // to the same values).
  if (lut != bar_source || scaled != bar_range || lut->GetMTime() != bar_source_mtime) {
    bar_lut->DeepCopy(lut);
    bar_lut->SetTableRange(scaled[0], scaled[1]);
    bar_source = lut;
    bar_source_mtime = lut->GetMTime();
    bar_range = scaled;
  }
  bar->SetLookupTable(bar_lut);
  bar->SetLabelFormat("%-#6.3g");
  bar_title->SetInput((title_prefix + title).c_str());
}

} // namespace indentlab::ui::detail
