#include "indentlab/gui/plots.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <QChart>
#include <QChartView>
#include <QHBoxLayout>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include "indentlab/analytic.hpp"
#include "indentlab/diagnostics.hpp"
#include "indentlab/punch.hpp"

namespace indentlab::gui {

namespace {

QLineSeries* make_series(const QString& name, const QColor& colour, Qt::PenStyle style = Qt::SolidLine,
                         qreal width = 2.0) {
  auto* s = new QLineSeries;
  s->setName(name);
  QPen pen(colour);
  pen.setWidthF(width);
  pen.setStyle(style);
  s->setPen(pen);
  return s;
}

QValueAxis* make_axis(const QString& title) {
  auto* a = new QValueAxis;
  a->setTitleText(title);
  a->setLabelFormat("%.3g");
  a->setTickCount(5);
  return a;
}

QChart* make_chart(const QString& title) {
  auto* c = new QChart;
  c->setTitle(title);
  c->setMargins(QMargins(2, 2, 2, 2));
  c->legend()->setAlignment(Qt::AlignBottom);
  c->setAnimationOptions(QChart::NoAnimation);
  return c;
}

void attach(QChart* chart, QLineSeries* s, QValueAxis* x, QValueAxis* y) {
  chart->addSeries(s);
  s->attachAxis(x);
  s->attachAxis(y);
}

/// Range with a margin; never empty.
void set_range(QValueAxis* axis, double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return;
  if (hi - lo < 1e-12) {
    const double m = std::max(1e-6, std::abs(hi) * 0.1);
    lo -= m;
    hi += m;
  } else {
    const double m = 0.05 * (hi - lo);
    lo -= m;
    hi += m;
  }
  axis->setRange(lo, hi);
}

void write_series(std::ostringstream& os, const QLineSeries* s) {
  os << "# " << s->name().toStdString() << "\n";
  const auto pts = s->points();
  for (const auto& p : pts) os << p.x() << "," << p.y() << "\n";
}

} // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);

  QChart* sc = make_chart(tr("Contact stress σyy(x, 0, t)"));
  stress_x_ = make_axis(tr("x / d"));
  stress_y_ = make_axis(tr("σyy / (λ+2μ)"));
  sc->addAxis(stress_x_, Qt::AlignBottom);
  sc->addAxis(stress_y_, Qt::AlignLeft);
  stress_ = make_series(tr("numerical"), QColor(200, 40, 40));
  stress_ref_ = make_series(tr("(18), Robinson-Thompson"), QColor(40, 40, 40), Qt::DashLine, 1.5);
  attach(sc, stress_, stress_x_, stress_y_);
  attach(sc, stress_ref_, stress_x_, stress_y_);
  stress_view_ = make_view(sc);

  QChart* vc = make_chart(tr("Surface v(x, 0, t) and punch face f(x, t)"));
  v_x_ = make_axis(tr("x / d"));
  v_y_ = make_axis(tr("depth / d"));
  v_y_->setReverse(true); // y points into the solid: depth downwards
  vc->addAxis(v_x_, Qt::AlignBottom);
  vc->addAxis(v_y_, Qt::AlignLeft);
  v_ = make_series(tr("surface v"), QColor(30, 90, 200));
  face_ = make_series(tr("punch face f"), QColor(60, 60, 60), Qt::DashLine, 1.5);
  attach(vc, v_, v_x_, v_y_);
  attach(vc, face_, v_x_, v_y_);
  v_view_ = make_view(vc);

  QChart* ec = make_chart(tr("Contact edge X(t)"));
  edge_x_ = make_axis(tr("t c1 / d"));
  edge_y_ = make_axis(tr("X / d"));
  ec->addAxis(edge_x_, Qt::AlignBottom);
  ec->addAxis(edge_y_, Qt::AlignLeft);
  edge_ = make_series(tr("X (sub-grid)"), QColor(20, 140, 60));
  edge_ref_ = make_series(tr("α t (reference)"), QColor(40, 40, 40), Qt::DashLine, 1.5);
  edge_geo_ = make_series(tr("X0(t), geometric"), QColor(150, 150, 150), Qt::DotLine, 1.5);
  attach(ec, edge_, edge_x_, edge_y_);
  attach(ec, edge_ref_, edge_x_, edge_y_);
  attach(ec, edge_geo_, edge_x_, edge_y_);
  edge_view_ = make_view(ec);

  for (auto* v : {stress_view_, v_view_, edge_view_}) layout->addWidget(v, 1);
}

QChartView* PlotPanel::make_view(QChart* chart) {
  auto* view = new QChartView(chart, this);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumSize(220, 180);
  return view;
}

void PlotPanel::setScene(const Scene& scene) {
  scene_ = scene;
  alpha_ref_ = reference_contact_speed(scene);
  ref_source_ = reference_contact_speed_source(scene);
  wedge_rt_ = scene.punch.shape == PunchShape::Wedge && scene.motion.kind == MotionKind::Velocity &&
              scene.contact == ContactKind::Smooth &&
              analytic::wedge_alpha(scene.material.kappa, scene.punch.tan_theta, scene.motion.V).has_value();
  stress_ref_->setVisible(wedge_rt_);
  edge_ref_->setVisible(alpha_ref_.has_value());
  edge_ref_->setName(alpha_ref_ ? tr("α t, %1: α = %2")
                                      .arg(QString::fromStdString(ref_source_))
                                      .arg(*alpha_ref_, 0, 'f', 4)
                                : tr("no reference"));
  for (auto* s : {stress_, stress_ref_, v_, face_, edge_, edge_ref_, edge_geo_}) s->clear();

  const double t_end = scene.time.t_end;
  edge_x_->setRange(0, t_end);
  // Reference and geometric lines over the whole run.
  const Punch punch(scene);
  QList<QPointF> geo, ref;
  const int n = 200;
  double ymax = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = t_end * k / n;
    const double x0 = punch.geometric_edge(t);
    geo.append(QPointF(t, x0));
    ymax = std::max(ymax, x0);
    if (alpha_ref_) {
      ref.append(QPointF(t, *alpha_ref_ * t));
      ymax = std::max(ymax, *alpha_ref_ * t);
    }
  }
  edge_geo_->replace(geo);
  edge_ref_->replace(ref);
  set_range(edge_y_, 0, std::max(ymax, 1e-3) / 1.05);
}

void PlotPanel::setEdgeHistory(const std::vector<double>& t, const std::vector<double>& X, size_t count) {
  QList<QPointF> pts;
  const size_t n = std::min({t.size(), X.size(), count});
  // At most ~2000 points drawn; the data kept is complete.
  const size_t stride = std::max<size_t>(1, n / 2000);
  pts.reserve(static_cast<qsizetype>(n / stride + 2));
  for (size_t k = 0; k < n; k += stride) pts.append(QPointF(t[k], std::max(0.0, X[k])));
  if (n > 0 && (n - 1) % stride != 0) pts.append(QPointF(t[n - 1], std::max(0.0, X[n - 1])));
  edge_->replace(pts);
}

void PlotPanel::fit_x_axes(const Frame& f) {
  // Everything that moves lies within the P front c1 t of the punch.
  const double width = (f.nx - 1) * f.h;
  const double reach = std::min(width, std::max(1.1 * f.t, 10 * f.h));
  stress_x_->setRange(-reach, reach);
  v_x_->setRange(-reach, reach);
}

void PlotPanel::showFrame(const Frame& f) {
  const int nx = f.nx;
  if (nx <= 0 || static_cast<int>(f.v.size()) < nx) return;
  QList<QPointF> s, v, face, sref;
  s.reserve(2 * nx);
  v.reserve(2 * nx);
  face.reserve(2 * nx);
  // Mirror: i = nx-1 .. 1 at x < 0, then i = 0 .. nx-1.
  auto x_of = [&](int k) { return k < nx - 1 ? -(nx - 1 - k) * f.h : (k - (nx - 1)) * f.h; };
  auto i_of = [&](int k) { return k < nx - 1 ? nx - 1 - k : k - (nx - 1); };
  double smin = 0, smax = 0, vmin = 0, vmax = 0;
  const double width = (nx - 1) * f.h;
  const double reach = std::min(width, std::max(1.1 * f.t, 10 * f.h));
  for (int k = 0; k < 2 * nx - 1; ++k) {
    const int i = i_of(k);
    const double x = x_of(k);
    s.append(QPointF(x, f.sigma_yy[i]));
    v.append(QPointF(x, f.v[i]));
    if (std::abs(x) <= reach) {
      smin = std::min(smin, f.sigma_yy[i]);
      smax = std::max(smax, f.sigma_yy[i]);
      vmin = std::min(vmin, f.v[i]);
      vmax = std::max(vmax, f.v[i]);
    }
    if (i < static_cast<int>(f.face.size())) face.append(QPointF(x, f.face[i])); // clipped by the axis
  }
  if (wedge_rt_ && f.t > 0) {
    const double kappa = scene_.material.kappa, tan_t = scene_.punch.tan_theta;
    const auto alpha = analytic::wedge_alpha(kappa, tan_t, scene_.motion.V);
    const double X = *alpha * f.t;
    const int n = 200;
    for (int k = -n; k <= n; ++k) {
      const double x = X * k / n;
      if (x == 0) continue; // logarithmic singularity at the tip
      sref.append(QPointF(x, analytic::wedge_stress(kappa, tan_t, *alpha, x, f.t)));
    }
  }
  stress_->replace(s);
  stress_ref_->replace(sref);
  v_->replace(v);
  face_->replace(face);
  fit_x_axes(f);
  set_range(stress_y_, smin, smax);
  set_range(v_y_, std::min(vmin, 0.0), std::max(vmax, f.penetration));
}

std::string PlotPanel::csv() const {
  std::ostringstream os;
  os.precision(12);
  os << "# IndentLab plot data, scene " << scene_.name << "\n";
  os << "# sigma_yy(x,0,t): x, sigma_yy\n";
  write_series(os, stress_);
  if (stress_ref_->isVisible()) write_series(os, stress_ref_);
  os << "# v(x,0,t) and f(x,t): x, value\n";
  write_series(os, v_);
  write_series(os, face_);
  os << "# X(t): t, X\n";
  write_series(os, edge_);
  if (edge_ref_->isVisible()) write_series(os, edge_ref_);
  write_series(os, edge_geo_);
  return os.str();
}

} // namespace indentlab::gui
