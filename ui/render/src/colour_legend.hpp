#pragma once
// Internal: what the VTK field scenes (FieldScene, the 2-D view; RevolvedScene,
// the 3-D view) draw alike: the colour maps and range of the field, the colour
// bar with its title and the time label, and the text style and sizes.

#include <array>
#include <string>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "indentlab/frame.hpp"
#include "indentlab/ui/field_scene.hpp"

class vtkLookupTable;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;
class vtkTextProperty;

namespace indentlab::ui::detail {

/// Arial of `size` pixels in the colour (r, g, b), bold or not, no shadow.
void style_text(vtkTextProperty* p, int size, double r, double g, double b, bool bold = false);

/// The pixel size {width, height} of the renderer's viewport in its window
/// (the window taken as 1280 x 720 before it has a size).
std::array<int, 2> viewport_size(vtkRenderer* renderer);

/// The colour bar (right), its title and the time label (top left) of a
/// field scene. Owns its actors; add_to puts them in the scene's renderer.
struct ColourLegend {
  vtkSmartPointer<vtkLookupTable> diverging, sequential;
  vtkNew<vtkScalarBarActor> bar;
  vtkNew<vtkLookupTable> bar_lut;
  vtkNew<vtkTextActor> bar_title, time_label;

  ColourLegend();
  ~ColourLegend();
  void add_to(vtkRenderer* renderer);
  /// Font sizes for a viewport `vh` pixels high.
  void apply_font_sizes(int vh);
  /// The map of the frame's field (diverging for signed values, also for
  /// o.signed_values, else sequential) with its table range set to *range:
  /// followed over the rows 0..rows-1 (follow_colour_range) or o's fixed one.
  vtkLookupTable* map(const Frame& f, const ViewOptions& o, int rows, std::array<double, 2>* range);
  /// The bar of `lut` over `range`, labelled in the power of ten of
  /// colour_bar_title, titled `title_prefix` + that title; when !visible,
  /// bar and title are hidden and left as they were. The bar's table is
  /// copied only when the map or the range changed: a copy marks the bar
  /// modified, and VTK then rebuilds its layout and label text.
  void show_bar(const Frame& f, vtkLookupTable* lut, const std::array<double, 2>& range,
                const std::string& title_prefix, bool visible);

private:
  vtkLookupTable* bar_source = nullptr;  // the map bar_lut was copied from
  unsigned long bar_source_mtime = 0;    // and its modification time then
  std::array<double, 2> bar_range{0, 0}; // bar_lut's (scaled) range
};

} // namespace indentlab::ui::detail
