// The surface shear of a friction run (shear_plot.hpp).

#include "indentlab/gui/shear_plot.hpp"

#include <cmath>

#include "indentlab/geometry_words.hpp"
#include "indentlab/ui/contact_bar.hpp"

namespace indentlab::gui {

namespace {
const QColor kShear(0, 114, 178), kBound(110, 110, 110), kStickMark(0x56, 0xB4, 0xE9);
} // namespace

ShearPlot::ShearPlot(QWidget* parent)
    : Plot(tr("Surface shear σyx(x, 0, t)"), tr("x / d"), tr("σyx / (λ+2μ)"), parent) {
  setAutoY(true, 0.0);
  bound_hi_ = addSeries(tr("± μ |σyy| (slip)"), kBound, Qt::DashLine, 1.3);
  bound_lo_ = addSeries(QString(), kBound, Qt::DashLine, 1.3);
  bound_lo_->setInLegend(false);
  shear_ = addSeries(tr("shear"), kShear);
  setMinimumSize(150, 140);
}

void ShearPlot::setScene(const Scene& scene) {
  wanted_ = scene.contact == ContactKind::Friction;
  mu_ = scene.friction.mu;
  const GeometryWords& w = geometry_words(scene.geometry);
  const QString x = QString::fromUtf8(w.lateral), tau = QString::fromUtf8(w.surface_shear),
                sigma = QString::fromUtf8(w.normal_stress);
  setTitle(tr("Surface shear %1(%2, 0, t), μ = %3").arg(tau, x).arg(mu_, 0, 'g', 3));
  setXLabel(tr("%1 / d%2").arg(x, QString::fromUtf8(w.mirrored)));
  setYLabel(tr("%1 / (λ+2μ)").arg(tau));
  bound_hi_->setName(tr("± μ |%1| (slip)").arg(sigma));
  for (auto* s : {shear_, bound_hi_, bound_lo_})
    s->clear();
  setMarkers({});
  resetAutoRanges();
  setVisible(wanted_);
}

QList<QPointF> ShearPlot::mirroredCurve(const Frame& f, const std::vector<double>& values, double sign) {
  QList<QPointF> out;
  const int nx = f.nx;
  if (nx <= 0 || static_cast<int>(values.size()) < nx) return out;
  if (f.whole_width()) {
    for (int i = 0; i < nx; ++i)
      out.append(QPointF(f.x0 + i * f.h, values[static_cast<size_t>(i)]));
    return out;
  }
  for (int i = nx - 1; i > 0; --i)
    out.append(QPointF(-i * f.h, sign * values[static_cast<size_t>(i)]));
  for (int i = 0; i < nx; ++i)
    out.append(QPointF(i * f.h, values[static_cast<size_t>(i)]));
  return out;
}

void ShearPlot::showFrame(const Frame& f) {
  if (!wanted_ || f.sigma_xy.size() != static_cast<size_t>(f.nx)) return;
  const double sign = f.geometry == Geometry::Plane ? -1.0 : 1.0;
  shear_->replace(mirroredCurve(f, f.sigma_xy, sign));
  std::vector<double> bound(f.sigma_yy.size());
  for (size_t i = 0; i < bound.size(); ++i)
    bound[i] = mu_ * std::fabs(f.sigma_yy[i]);
  QList<QPointF> hi = mirroredCurve(f, bound, 1.0), lo;
  for (const QPointF& q : hi)
    lo.append(QPointF(q.x(), -q.y()));
  bound_hi_->replace(std::move(hi));
  bound_lo_->replace(std::move(lo));
  std::vector<PlotMarker> m;
  const std::array<double, 2> run = ui::stick_run(f);
  if (f.whole_width() && std::isfinite(run[0])) { // a slider's stick zone, wherever it lies
    m.push_back({run[0], QString(), kStickMark, Qt::DashLine});
    m.push_back({run[1], tr("stick"), kStickMark, Qt::DashLine});
  } else if (!f.whole_width() && f.stick_edge >= 0) {
    m.push_back({-f.stick_edge, QString(), kStickMark, Qt::DashLine});
    m.push_back({f.stick_edge, tr("stick"), kStickMark, Qt::DashLine});
  }
  if (markers().size() != m.size() || (!m.empty() && markers().back().x != m.back().x)) setMarkers(m);
}

} // namespace indentlab::gui
