// The PNG writer of chart.hpp: the laid-out Drawing painted by a
// vtkContextItem with vtkContext2D into an OffscreenRenderer (OSMesa/EGL).
// VTK's 2-D y axis points up; the drawing's points down: y -> height - y.

#include <vtkBrush.h>
#include <vtkContext2D.h>
#include <vtkContextActor.h>
#include <vtkContextItem.h>
#include <vtkContextScene.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <cmath>

#include "chart_layout.hpp"
#include "indentlab/ui/chart.hpp"

namespace indentlab::ui::chart {

namespace {

using namespace detail;

unsigned char byte(double v) {
  return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
}

/// Split a polyline into its dashes (pattern in pixels, on/off alternating).
std::vector<std::vector<std::array<double, 2>>> dashes(const std::vector<std::array<double, 2>>& pts,
                                                       const std::vector<double>& pattern) {
  std::vector<std::vector<std::array<double, 2>>> out;
  if (pattern.empty()) {
    out.push_back(pts);
    return out;
  }
  size_t phase = 0;
  double left = pattern[0]; // length left in the current on/off piece
  std::vector<std::array<double, 2>> cur{pts.front()};
  for (size_t k = 0; k + 1 < pts.size(); ++k) {
    std::array<double, 2> a = pts[k];
    const std::array<double, 2> b = pts[k + 1];
    double seg = std::hypot(b[0] - a[0], b[1] - a[1]);
    while (seg > 0) {
      const double step = std::min(seg, left);
      const double f = step / seg;
      a = {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])};
      seg -= step;
      left -= step;
      if (phase % 2 == 0) cur.push_back(a);
      if (left <= 1e-9) {
        if (phase % 2 == 0 && cur.size() >= 2) out.push_back(cur);
        cur.clear();
        phase = (phase + 1) % pattern.size();
        left = pattern[phase];
        if (phase % 2 == 0) cur.push_back(a);
      }
    }
  }
  if (phase % 2 == 0 && cur.size() >= 2) out.push_back(cur);
  return out;
}

class DrawingItem : public vtkContextItem {
public:
  static DrawingItem* New();
  vtkTypeMacro(DrawingItem, vtkContextItem) const Drawing* drawing = nullptr;

  bool Paint(vtkContext2D* painter) override {
    const double H = drawing->height;
    for (const Item& item : drawing->items) {
      if (const auto* r = std::get_if<RectItem>(&item)) {
        const float x = static_cast<float>(r->x), y = static_cast<float>(H - r->y - r->h);
        const float w = static_cast<float>(r->w), h = static_cast<float>(r->h);
        if (r->fill) {
          painter->GetBrush()->SetColor(byte(r->fill->r), byte(r->fill->g), byte(r->fill->b), 255);
          painter->GetPen()->SetLineType(vtkPen::NO_PEN);
          painter->DrawRect(x, y, w, h);
        }
        if (r->stroke) {
          set_pen(painter, *r->stroke, r->stroke_width);
          float loop[10] = {x, y, x + w, y, x + w, y + h, x, y + h, x, y};
          painter->DrawPoly(loop, 5);
        }
      } else if (const auto* p = std::get_if<PolyItem>(&item)) {
        set_pen(painter, p->colour, p->width);
        for (const auto& piece : dashes(p->points, dash_pattern(p->dash, p->width))) {
          std::vector<float> xy;
          xy.reserve(2 * piece.size());
          for (const auto& q : piece) {
            xy.push_back(static_cast<float>(q[0]));
            xy.push_back(static_cast<float>(H - q[1]));
          }
          painter->DrawPoly(xy.data(), static_cast<int>(piece.size()));
        }
      } else if (const auto* c = std::get_if<CircleItem>(&item)) {
        painter->GetBrush()->SetColor(byte(c->colour.r), byte(c->colour.g), byte(c->colour.b), 255);
        set_pen(painter, c->colour, 1);
        const float radius = static_cast<float>(c->r);
        painter->DrawEllipse(static_cast<float>(c->x), static_cast<float>(H - c->y), radius, radius);
      } else if (const auto* t = std::get_if<TextItem>(&item)) {
        vtkTextProperty* tp = painter->GetTextProp();
        tp->SetFontFamilyToArial();
        tp->SetFontSize(static_cast<int>(std::lround(t->size)));
        tp->SetColor(t->colour.r, t->colour.g, t->colour.b);
        tp->SetOpacity(1.0);
        tp->SetBold(t->bold);
        tp->SetItalic(false);
        tp->SetShadow(false);
        tp->SetVerticalJustificationToCentered();
        tp->SetJustification(t->anchor == Anchor::Start    ? VTK_TEXT_LEFT
                             : t->anchor == Anchor::Middle ? VTK_TEXT_CENTERED
                                                           : VTK_TEXT_RIGHT);
        tp->SetOrientation(t->vertical ? 90 : 0);
        // The drawing gives the baseline; VTK centres vertically on the
        // glyph box, about 0.35 em above the baseline.
        const double x = t->vertical ? t->x - 0.35 * t->size : t->x;
        const double y = t->vertical ? t->y : t->y - 0.35 * t->size;
        painter->DrawString(static_cast<float>(x), static_cast<float>(H - y), t->text.c_str());
      }
    }
    return true;
  }

private:
  static void set_pen(vtkContext2D* painter, const Colour& c, double width) {
    vtkPen* pen = painter->GetPen();
    pen->SetLineType(vtkPen::SOLID_LINE);
    pen->SetColor(byte(c.r), byte(c.g), byte(c.b), 255);
    pen->SetWidth(static_cast<float>(width));
  }
};

vtkStandardNewMacro(DrawingItem);

} // namespace

RgbaImage render(const Figure& figure, const std::string& backend) {
  const Drawing d = layout(figure);
  OffscreenRenderer r(d.width, d.height, backend);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(d.background.r, d.background.g, d.background.b);
  vtkNew<vtkContextActor> actor;
  vtkNew<DrawingItem> item;
  item->drawing = &d;
  actor->GetScene()->AddItem(item);
  renderer->AddActor(actor);
  r.window()->AddRenderer(renderer);
  RgbaImage image = r.render();
  r.window()->RemoveRenderer(renderer);
  return image;
}

void write_png(const Figure& figure, const std::string& path, const std::string& backend) {
  ui::write_png(render(figure, backend), path);
}

} // namespace indentlab::ui::chart
