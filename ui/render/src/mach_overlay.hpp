#pragma once
// Internal: the Mach lines of a sliding punch in the VTK field scene
// (mach_lines.hpp for what they are): two line actors, P and S, each with
// its label, in the colours of the P and S fronts over a dark outline.

#include <array>

#include <vtkNew.h>

#include "indentlab/frame.hpp"
#include "indentlab/ui/field_scene.hpp"

class vtkActor;
class vtkCellArray;
class vtkPoints;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;
class vtkTextActor;

namespace indentlab::ui::detail {

class MachOverlay {
public:
  MachOverlay();
  ~MachOverlay();
  MachOverlay(const MachOverlay&) = delete;
  MachOverlay& operator=(const MachOverlay&) = delete;
  void add_to(vtkRenderer* renderer);
  /// Labels `size` pixels high.
  void apply_font_size(int size);
  /// The lines of `f` inside the data rectangle `rect` (xmin, xmax, Ymin,
  /// Ymax, world d) when o.show_mach_lines, else hidden; nothing is
  /// computed for a frame that has none or does not show them.
  void update(const Frame& f, const ViewOptions& o, const std::array<double, 4>& rect);

private:
  struct Line {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkPolyData> data;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor, outline; ///< the line over a wider dark one, seen on any colour
    vtkNew<vtkTextActor> label;
  };
  Line p_, s_;
};

} // namespace indentlab::ui::detail
