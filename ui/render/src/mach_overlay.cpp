// The Mach lines in the VTK field scene (mach_overlay.hpp).

#include "mach_overlay.hpp"

#include <algorithm>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "colour_legend.hpp"
#include "indentlab/ui/mach_lines.hpp"

namespace indentlab::ui::detail {

namespace {

constexpr double kP[3] = {0.55, 0.95, 0.85}, kS[3] = {0.98, 0.55, 0.85}; // the P and S fronts' colours

/// The part of the segment a-b inside the rectangle (Liang-Barsky); false if none.
bool clip(std::array<double, 2>& a, std::array<double, 2>& b, const std::array<double, 4>& r) {
  double t0 = 0, t1 = 1;
  const double d[2] = {b[0] - a[0], b[1] - a[1]};
  const double p[4] = {-d[0], d[0], -d[1], d[1]};
  const double q[4] = {a[0] - r[0], r[1] - a[0], a[1] - r[2], r[3] - a[1]};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  if (t0 > t1) return false;
  const std::array<double, 2> a0 = a;
  a = {a0[0] + t0 * d[0], a0[1] + t0 * d[1]};
  b = {a0[0] + t1 * d[0], a0[1] + t1 * d[1]};
  return true;
}

} // namespace

MachOverlay::MachOverlay() {
  for (Line* l : {&p_, &s_}) {
    const double* c = l == &p_ ? kP : kS;
    l->data->SetPoints(l->points);
    l->data->SetLines(l->cells);
    l->mapper->SetInputData(l->data);
    l->actor->SetMapper(l->mapper);
    l->actor->GetProperty()->SetColor(c[0], c[1], c[2]);
    l->actor->GetProperty()->SetLineWidth(2.0f);
    l->actor->GetProperty()->SetLighting(false);
    l->actor->SetVisibility(false);
    l->outline->SetMapper(l->mapper);
    l->outline->GetProperty()->SetColor(0.05, 0.05, 0.06);
    l->outline->GetProperty()->SetLineWidth(4.0f);
    l->outline->GetProperty()->SetLighting(false);
    l->outline->SetPosition(0, 0, -0.01); // under the line
    l->outline->SetVisibility(false);
    l->label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    l->label->SetVisibility(false);
  }
  apply_font_size(18);
}

MachOverlay::~MachOverlay() = default;

void MachOverlay::add_to(vtkRenderer* renderer) {
  for (Line* l : {&p_, &s_}) {
    renderer->AddActor(l->outline);
    renderer->AddActor(l->actor);
    renderer->AddActor2D(l->label);
  }
}

void MachOverlay::apply_font_size(int size) {
  style_text(p_.label->GetTextProperty(), size, kP[0], kP[1], kP[2], true);
  style_text(s_.label->GetTextProperty(), size, kS[0], kS[1], kS[2], true);
  for (Line* l : {&p_, &s_}) { // its top right corner at the point past the line's far end
    l->label->GetTextProperty()->SetJustificationToRight();
    l->label->GetTextProperty()->SetVerticalJustificationToTop();
  }
}

void MachOverlay::update(const Frame& f, const ViewOptions& o, const std::array<double, 4>& rect) {
  for (Line* l : {&p_, &s_}) {
    l->actor->SetVisibility(false);
    l->outline->SetVisibility(false);
    l->label->SetVisibility(false);
  }
  if (!o.show_mach_lines || !f.whole_width()) return;
  for (const MachLine& m : mach_lines(f)) {
    Line& l = m.wave == 'P' ? p_ : s_;
    l.points->Reset();
    l.cells->Reset();
    std::array<double, 2> a = m.from, b = m.to;
    if (clip(a, b, rect)) {
      const vtkIdType ids[2] = {l.points->InsertNextPoint(a[0], a[1], 0.35),
                                l.points->InsertNextPoint(b[0], b[1], 0.35)};
      l.cells->InsertNextCell(2, ids);
      l.actor->SetVisibility(true);
      l.outline->SetVisibility(true);
    }
    l.points->Modified();
    l.cells->Modified();
    l.data->Modified();
    const auto& p = m.label;
    const bool inside = p[0] >= rect[0] && p[0] <= rect[1] && p[1] >= rect[2] && p[1] <= rect[3];
    l.label->SetInput(mach_label(m).c_str());
    l.label->SetPosition(p[0], p[1]);
    l.label->SetVisibility(inside);
  }
}

} // namespace indentlab::ui::detail
