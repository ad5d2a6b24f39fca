// SurfacePlots: three vtkChartXY in vtkContextActors (see surface_plots.hpp).

#include "indentlab/ui/surface_plots.hpp"

#include "indentlab/geometry_words.hpp"
#include "indentlab/ui/axisym_reference.hpp"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace indentlab::ui {

namespace {

/// A reference curve on its own table (its own x samples), dashed.
struct Overlay {
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x, y;
  vtkPlot* plot = nullptr;
  Overlay() {
    x->SetName("x");
    y->SetName("ref");
    table->AddColumn(x);
    table->AddColumn(y);
  }
  void set(const std::vector<std::array<double, 2>>& pts) {
    const auto n = static_cast<vtkIdType>(pts.size());
    x->SetNumberOfTuples(n);
    y->SetNumberOfTuples(n);
    for (vtkIdType k = 0; k < n; ++k) {
      x->SetValue(k, pts[static_cast<size_t>(k)][0]);
      y->SetValue(k, pts[static_cast<size_t>(k)][1]);
    }
    x->Modified();
    y->Modified();
    table->Modified();
    plot->SetVisible(n > 0);
  }
  std::vector<std::array<double, 2>> points() const {
    std::vector<std::array<double, 2>> out;
    for (vtkIdType k = 0; k < x->GetNumberOfTuples(); ++k)
      out.push_back({x->GetValue(k), y->GetValue(k)});
    return out;
  }
};

struct Chart {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkChartXY> chart;
  vtkNew<vtkTable> table;
  std::vector<vtkSmartPointer<vtkDoubleArray>> columns;
  std::vector<vtkPlot*> plots;
  double ymin = 0, ymax = 0;

  Chart(const char* title, const char* xlabel, const char* ylabel, int series) {
    renderer->SetBackground(0.10, 0.11, 0.13);
    actor->GetScene()->AddItem(chart);
    renderer->AddActor(actor);
    chart->SetTitle(title);
    chart->GetTitleProperties()->SetColor(0.93, 0.94, 0.96);
    chart->GetTitleProperties()->SetBold(true);
    chart->GetBackgroundBrush()->SetColorF(0.10, 0.11, 0.13);
    chart->SetShowLegend(false);
    for (int a : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
      vtkAxis* axis = chart->GetAxis(a);
      axis->SetTitle(a == vtkAxis::BOTTOM ? xlabel : ylabel);
      axis->GetTitleProperties()->SetColor(0.85, 0.86, 0.90);
      axis->GetTitleProperties()->SetBold(false);
      axis->GetLabelProperties()->SetColor(0.80, 0.81, 0.85);
      axis->GetPen()->SetColorF(0.6, 0.62, 0.66);
      axis->GetGridPen()->SetColorF(0.22, 0.23, 0.27);
      axis->SetBehavior(vtkAxis::FIXED);
    }
    for (int k = 0; k <= series; ++k) {
      auto c = vtkSmartPointer<vtkDoubleArray>::New();
      char name[16];
      std::snprintf(name, sizeof name, k == 0 ? "x" : "y%d", k);
      c->SetName(name);
      table->AddColumn(c);
      columns.push_back(c);
    }
  }
  void fonts(int size) {
    chart->GetTitleProperties()->SetFontSize(size + 2);
    for (int a : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
      chart->GetAxis(a)->GetTitleProperties()->SetFontSize(size);
      chart->GetAxis(a)->GetLabelProperties()->SetFontSize(size - 2);
    }
  }
  vtkPlot* add_plot(int column, double r, double g, double b, float width) {
    vtkPlot* p = chart->AddPlot(vtkChart::LINE);
    p->SetInputData(table, 0, column);
    p->SetColor(r, g, b);
    p->SetWidth(width);
    plots.push_back(p);
    return p;
  }
  /// A dashed reference curve, pink (no other curve or text has that colour).
  std::unique_ptr<Overlay> add_overlay() {
    auto o = std::make_unique<Overlay>();
    o->plot = chart->AddPlot(vtkChart::LINE);
    o->plot->SetInputData(o->table, 0, 1);
    o->plot->SetColor(0.95, 0.45, 0.75);
    o->plot->SetWidth(2.0);
    o->plot->GetPen()->SetLineType(vtkPen::DASH_LINE);
    o->plot->SetVisible(false);
    return o;
  }
  void set_rows(vtkIdType n) {
    for (auto& c : columns)
      c->SetNumberOfTuples(n);
  }
  void finish(double x0, double x1, double lo, double hi) {
    // Axis ranges grow, never shrink, so the plots do not jump between frames.
    ymin = std::min(ymin, lo);
    ymax = std::max(ymax, hi);
    double a = ymin, b = ymax;
    if (b - a < 1e-12) b = a + 1e-12;
    const double pad = 0.06 * (b - a);
    chart->GetAxis(vtkAxis::BOTTOM)->SetRange(x0, x1);
    chart->GetAxis(vtkAxis::LEFT)->SetRange(a - pad, b + pad);
    for (auto& c : columns)
      c->Modified();
    table->Modified();
    chart->RecalculateBounds();
  }
};

} // namespace

struct SurfacePlots::Impl {
  Chart stress{"sigma_yy(x, 0, t)", "x / d", "lam+2mu", 1};
  Chart surface{"surface -v(x, 0, t), punch -f(x, t)", "x / d", "d", 2};
  Chart edge{"contact edge X(t)", "t / (d/c1)", "d", 1};
  std::unique_ptr<Chart> punch; // p(t) left, P(t) right (impact, table)
  double pmax = 0, Pmax = 0;
  // The quasi-static references of r-z (AxisymReference): sigma_zz(r, 0) at
  // the frame's penetration, a(t) of the punch's p(t).
  AxisymReference reference;
  bool impact = false; // a(t) follows the punch's p(t) (update_punch)
  std::unique_ptr<Overlay> stress_ref, radius_ref;
  double radius_ref_max = 0;
  explicit Impl(bool with_punch) {
    if (with_punch) {
      punch = std::make_unique<Chart>("punch p(t) white, load P(t) yellow", "t / (d/c1)", "p / d", 3);
      punch->add_plot(1, 0.90, 0.92, 0.95, 2.5);
      vtkPlot* load = punch->add_plot(2, 1.0, 0.82, 0.25, 2.0);
      // The load against its own time column (t_P), on the right axis.
      load->SetInputData(punch->table, 3, 2);
      punch->chart->SetPlotCorner(load, 1);
      vtkAxis* right = punch->chart->GetAxis(vtkAxis::RIGHT);
      right->SetTitle("P / (lam+2mu) d");
      right->GetTitleProperties()->SetColor(1.0, 0.82, 0.25);
      right->GetLabelProperties()->SetColor(1.0, 0.82, 0.25);
      right->GetPen()->SetColorF(0.6, 0.62, 0.66);
      right->SetBehavior(vtkAxis::FIXED);
      right->SetGridVisible(false);
    }
    stress_ref = stress.add_overlay(); // under the numerical curve
    stress.add_plot(1, 0.62, 0.86, 1.0, 2.5);
    surface.add_plot(1, 0.90, 0.92, 0.95, 2.5);
    surface.add_plot(2, 1.0, 0.82, 0.25, 2.0);
    radius_ref = edge.add_overlay();
    edge.add_plot(1, 0.55, 0.95, 0.85, 2.5);
  }
  /// "Hertz" or "Sneddon" for the titles.
  const char* theory_name() const {
    return reference.theory() == AxisymReference::Theory::Hertz ? "Hertz" : "Sneddon";
  }
};

SurfacePlots::SurfacePlots(bool punch) : impl_(std::make_unique<Impl>(punch)) {}
SurfacePlots::~SurfacePlots() = default;

void SurfacePlots::attach(vtkRenderWindow* window, const std::array<double, 4>& vp) {
  std::vector<Chart*> charts = {&impl_->stress, &impl_->surface, &impl_->edge};
  if (impl_->punch) charts.push_back(impl_->punch.get());
  const int n = static_cast<int>(charts.size());
  const double hgt = (vp[3] - vp[1]) / n;
  for (int k = 0; k < n; ++k) {
    charts[k]->renderer->SetViewport(vp[0], vp[3] - (k + 1) * hgt, vp[2], vp[3] - k * hgt);
    window->AddRenderer(charts[k]->renderer);
  }
  const int* size = window->GetSize();
  const int h = size && size[1] > 0 ? size[1] : 720;
  for (Chart* c : charts)
    c->fonts(std::max(11, h / (16 * n)));
}

void SurfacePlots::set_scene(const Scene& scene) {
  impl_->reference = AxisymReference(scene);
  impl_->impact = scene.motion.kind == MotionKind::Impact;
  const auto a = impl_->reference.prescribed_radius(scene);
  impl_->radius_ref->set(a);
  impl_->radius_ref_max = 0;
  for (const auto& q : a)
    impl_->radius_ref_max = std::max(impl_->radius_ref_max, q[1]);
  impl_->stress_ref->set({});
}

std::vector<std::array<double, 2>> SurfacePlots::stress_reference() const {
  return impl_->stress_ref->points();
}
std::vector<std::array<double, 2>> SurfacePlots::radius_reference() const {
  return impl_->radius_ref->points();
}
std::vector<std::string> SurfacePlots::titles() const {
  std::vector<std::string> out;
  for (const Chart* c : {&impl_->stress, &impl_->surface, &impl_->edge})
    out.push_back(c->chart->GetTitle().c_str());
  if (impl_->punch) out.push_back(impl_->punch->chart->GetTitle().c_str());
  return out;
}

void SurfacePlots::update(const Frame& f, const std::vector<double>& t, const std::vector<double>& X,
                          double t_end) {
  // Titles in the frame's coordinates: (x, y) plane strain, (r, z) axisymmetric.
  const GeometryWords& w = geometry_words(f.geometry);
  const std::string x = w.lateral;
  const bool ref = f.geometry == Geometry::Axisymmetric && static_cast<bool>(impl_->reference);
  const std::string theory = ref ? std::string(", ") + impl_->theory_name() + " dashed" : "";
  impl_->stress.chart->SetTitle(std::string(w.normal_stress_ascii) + "(" + x + ", 0, t)" + theory);
  impl_->surface.chart->SetTitle("surface -" + std::string(w.v) + "(" + x + ", 0, t), punch -f(" + x +
                                 ", t)");
  impl_->edge.chart->SetTitle(std::string(w.edge_noun) + " " + w.edge + "(t)" + theory);
  if (impl_->punch) {
    impl_->punch->chart->SetTitle("punch p(t) white, " + std::string(w.load_noun) + " " + w.load +
                                  "(t) yellow");
    impl_->punch->chart->GetAxis(vtkAxis::RIGHT)->SetTitle(std::string(w.load) + " / " + w.load_unit_ascii);
  }
  for (Chart* c : {&impl_->stress, &impl_->surface})
    c->chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(x + " / d");
  const int nx = f.nx;
  const double h = f.h;
  // A whole-width frame (a sliding punch) is drawn as it is over [x0, -x0],
  // the near-contact test about the punch's axis; a half-domain one mirrored.
  const bool whole = f.whole_width();
  const double W = (nx - 1) * h;
  const double x_lo = whole ? f.x0 : -W, x_hi = whole ? f.x0 + W : W;
  auto mirrored = [&](Chart& c, const std::vector<std::vector<double>>& ys, double& lo, double& hi) {
    const vtkIdType n = nx > 0 ? (whole ? nx : 2 * nx - 1) : 0;
    c.set_rows(n);
    lo = 0;
    hi = 0;
    for (vtkIdType r = 0; r < n; ++r) {
      const int i = whole ? static_cast<int>(r) : static_cast<int>(r) - (nx - 1);
      const double x_i = whole ? f.x0 + i * h : i * h, off_axis = whole ? x_i - f.punch_x : i * h;
      c.columns[0]->SetValue(r, x_i);
      for (size_t s = 0; s < ys.size(); ++s) {
        const auto& y = ys[s];
        const double v = y.size() == static_cast<size_t>(nx) ? y[static_cast<size_t>(std::abs(i))] : 0.0;
        c.columns[s + 1]->SetValue(r, v);
        if (s == 0 ||
            std::fabs(off_axis) <= std::max(0.0, f.edge) * 2 + 2 * h) { // the face only near contact
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      }
    }
  };
  double lo, hi;
  mirrored(impl_->stress, {f.sigma_yy}, lo, hi);
  if (ref) {
    // The quasi-static pressure at the frame's penetration; in the range
    // from one cell off the axis on (the cone's is logarithmic at the tip).
    const auto pts = impl_->reference.surface_stress(f.penetration, h);
    impl_->stress_ref->set(pts);
    for (const auto& q : pts)
      if (std::fabs(q[0]) >= h) lo = std::min(lo, q[1]);
  }
  impl_->stress.finish(x_lo, x_hi, lo, hi);
  // v is positive into the solid: plot -v and -f so that up is up on screen.
  std::vector<double> mv(f.v.size()), mf(f.face.size());
  std::transform(f.v.begin(), f.v.end(), mv.begin(), [](double v) { return -v; });
  std::transform(f.face.begin(), f.face.end(), mf.begin(), [](double v) { return -v; });
  mirrored(impl_->surface, {mv, mf}, lo, hi);
  impl_->surface.finish(x_lo, x_hi, lo, hi);

  Chart& e = impl_->edge;
  const size_t n = std::min(t.size(), X.size());
  e.set_rows(static_cast<vtkIdType>(n));
  double xmax = 0;
  for (size_t k = 0; k < n; ++k) {
    e.columns[0]->SetValue(static_cast<vtkIdType>(k), t[k]);
    e.columns[1]->SetValue(static_cast<vtkIdType>(k), std::max(0.0, X[k]));
    xmax = std::max(xmax, X[k]);
  }
  if (ref) xmax = std::max(xmax, impl_->radius_ref_max);
  e.finish(0, t_end > 0 ? t_end : 1, 0, xmax);
}

void SurfacePlots::update_punch(const std::vector<double>& t, const std::vector<double>& p,
                                const std::vector<double>& P, double load_lag, double t_end) {
  if (impl_->impact && impl_->reference) {
    // An impact's quasi-static radius is that of the punch's own p(t).
    const auto a = impl_->reference.radius_history(t, p);
    impl_->radius_ref->set(a);
    for (const auto& q : a)
      impl_->radius_ref_max = std::max(impl_->radius_ref_max, q[1]);
  }
  if (!impl_->punch) return;
  Chart& c = *impl_->punch;
  const size_t n = std::min({t.size(), p.size(), P.size()});
  c.set_rows(static_cast<vtkIdType>(n));
  for (size_t k = 0; k < n; ++k) {
    const auto r = static_cast<vtkIdType>(k);
    c.columns[0]->SetValue(r, t[k]);
    c.columns[1]->SetValue(r, p[k]);
    c.columns[2]->SetValue(r, P[k]);
    c.columns[3]->SetValue(r, t[k] - load_lag);
    impl_->pmax = std::max(impl_->pmax, p[k]);
    impl_->Pmax = std::max(impl_->Pmax, P[k]);
  }
  // Left: p (grows only, from 0 or below: a rebounding punch goes negative).
  double pmin = 0;
  for (size_t k = 0; k < n; ++k)
    pmin = std::min(pmin, p[k]);
  c.finish(0, t_end > 0 ? t_end : 1, pmin, impl_->pmax);
  const double top = impl_->Pmax > 0 ? impl_->Pmax : 1e-12;
  c.chart->GetAxis(vtkAxis::RIGHT)->SetRange(-0.06 * top, 1.06 * top);
}

} // namespace indentlab::ui
