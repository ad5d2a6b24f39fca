#include "indentlab/gui/plots.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <QHBoxLayout>
#include <QVBoxLayout>

#include "indentlab/analytic.hpp"
#include "indentlab/diagnostics.hpp"
#include "indentlab/geometry_words.hpp"
#include "indentlab/punch.hpp"
#include "indentlab/ui/field_style.hpp"

namespace indentlab::gui {

namespace {

const QColor kStress(200, 40, 40), kSurface(30, 90, 200), kEdge(20, 140, 60), kPunch(90, 60, 160),
    kLoad(170, 90, 20);

/// The colour of a pinned reference curve: the live curve's, paler.
QColor pale(const QColor& c) {
  return QColor::fromHsvF(c.hsvHueF(), 0.45f * c.hsvSaturationF(), 0.75f);
}

/// A mirrored surface curve: i = nx-1 .. 1 at x < 0, then i = 0 .. nx-1; a
/// whole-width frame's (a sliding punch) as it is, node i at x0 + i h.
QList<QPointF> mirrored(const Frame& f, const std::vector<double>& values) {
  QList<QPointF> out;
  const int nx = f.nx;
  if (nx <= 0 || static_cast<int>(values.size()) < nx) return out;
  if (f.whole_width()) {
    out.reserve(nx);
    for (int i = 0; i < nx; ++i)
      out.append(QPointF(f.x0 + i * f.h, values[static_cast<size_t>(i)]));
    return out;
  }
  out.reserve(2 * nx - 1);
  for (int k = 0; k < 2 * nx - 1; ++k) {
    const int i = k < nx - 1 ? nx - 1 - k : k - (nx - 1);
    const double x = k < nx - 1 ? -(nx - 1 - k) * f.h : (k - (nx - 1)) * f.h;
    out.append(QPointF(x, values[static_cast<size_t>(i)]));
  }
  return out;
}

void write_series(std::ostringstream& os, const PlotSeries* s) {
  if (!s->isVisible()) return;
  os << "# " << s->name().toStdString() << "\n";
  for (const auto& p : s->points())
    os << p.x() << "," << p.y() << "\n";
}

} // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);

  stress_plot_ = new Plot(tr("Contact stress σyy(x, 0, t)"), tr("x / d"), tr("σyy / (λ+2μ)"), this);
  stress_plot_->setAutoY(true, 0.0);
  pin_stress_ = stress_plot_->addSeries(QString(), pale(kStress), Qt::DashLine, 1.6);
  stress_ref_ = stress_plot_->addSeries(tr("(18), Robinson-Thompson"), QColor(40, 40, 40), Qt::DashLine, 1.5);
  stress_ref_->setFitsRange(false); // logarithmic at the tip
  stress_ = stress_plot_->addSeries(tr("numerical"), kStress);

  v_plot_ = new Plot(tr("Surface v(x, 0, t) and punch face f(x, t)"), tr("x / d"),
                     tr("v, f / d  (down: into the solid)"), this);
  v_plot_->setYReversed(true); // y points into the solid: depth downwards, as in the field view
  v_plot_->setAutoY(true, 0.0);
  pin_v_ = v_plot_->addSeries(QString(), pale(kSurface), Qt::DashLine, 1.6);
  face_ = v_plot_->addSeries(tr("punch face f"), QColor(60, 60, 60), Qt::DotLine, 1.5);
  face_->setFitsRange(false);
  v_ = v_plot_->addSeries(tr("surface v"), kSurface);

  edge_plot_ = new Plot(tr("Contact edge X(t)"), tr("t c1 / d"), tr("X / d"), this);
  edge_plot_->setAutoY(true, 0.0);
  pin_edge_ = edge_plot_->addSeries(QString(), pale(kEdge), Qt::DashLine, 1.6);
  edge_ref_ = edge_plot_->addSeries(tr("α t (reference)"), QColor(40, 40, 40), Qt::DashLine, 1.5);
  edge_geo_ = edge_plot_->addSeries(tr("X0(t), geometric"), QColor(150, 150, 150), Qt::DotLine, 1.5);
  pin_edge_->setStatic(true); // a pinned run's whole X(t), set once
  edge_ = edge_plot_->addSeries(tr("X (sub-grid)"), kEdge);
  stick_ = edge_plot_->addSeries(tr("c, stick zone's edge"), QColor(0, 114, 178), Qt::SolidLine, 1.6);

  for (auto* s : {pin_stress_, pin_v_, pin_edge_})
    s->setVisible(false);
  shear_plot_ = new ShearPlot(this);
  shear_plot_->hide();
  for (Plot* p : {stress_plot_, v_plot_, edge_plot_, static_cast<Plot*>(shear_plot_)})
    layout->addWidget(p, 1);

  // The punch column: p(t) over P(t) (impact and table motions).
  punch_column_ = new QWidget(this);
  auto* col = new QVBoxLayout(punch_column_);
  col->setContentsMargins(0, 0, 0, 0);
  col->setSpacing(2);
  pen_plot_ = new Plot(tr("Punch penetration p(t)"), tr("t c1 / d"), tr("p / d"), punch_column_);
  pen_plot_->setAutoY(true, 0.0);
  pen_ = pen_plot_->addSeries(tr("p"), kPunch);
  load_plot_ = new Plot(tr("Load on the punch P(t)"), tr("t c1 / d"), tr("P / ((λ+2μ) d)"), punch_column_);
  load_plot_->setAutoY(true, 0.0);
  load_ = load_plot_->addSeries(tr("P"), kLoad);
  for (auto* p : {pen_plot_, load_plot_}) {
    p->setMinimumSize(150, 100);
    col->addWidget(p, 1);
  }
  layout->addWidget(punch_column_, 1);
  punch_column_->hide();
}

void PlotPanel::setScene(const Scene& scene) {
  scene_ = scene;
  alpha_ref_ = reference_contact_speed(scene);
  ref_source_ = reference_contact_speed_source(scene);
  // Relation (19)'s root, found once per scene (a root search over
  // quadratures: it cost every frame about 0.1 ms), and only for a wedge
  // pressed at speed V: validate checks V and tan theta only where they are
  // used, and (19) needs both > 0.
  wedge_rt_ = scene.punch.shape == PunchShape::Wedge && scene.motion.kind == MotionKind::Velocity &&
              scene.contact == ContactKind::Smooth;
  wedge_alpha_.reset();
  if (wedge_rt_)
    wedge_alpha_ = analytic::wedge_alpha(scene.material.kappa, scene.punch.tan_theta, scene.motion.V);
  wedge_rt_ = wedge_rt_ && wedge_alpha_.has_value();
  const bool axisym = scene.geometry == Geometry::Axisymmetric;
  axisym_ref_ = ui::AxisymReference(scene);
  if (axisym) wedge_rt_ = false;
  const GeometryWords& w = geometry_words(scene.geometry);
  const QString x = QString::fromUtf8(w.lateral), sigma = QString::fromUtf8(w.normal_stress);
  const QString v = QString::fromUtf8(w.v), edge = QString::fromUtf8(w.edge),
                load = QString::fromUtf8(w.load);
  const QString lateral_axis = tr("%1 / d%2").arg(x, QString::fromUtf8(w.mirrored));
  stress_plot_->setTitle(tr("Contact stress %1(%2, 0, t)").arg(sigma, x));
  stress_plot_->setXLabel(lateral_axis);
  stress_plot_->setYLabel(tr("%1 / (λ+2μ)").arg(sigma));
  v_plot_->setTitle(tr("Surface %1(%2, 0, t) and punch face f(%2, t)").arg(v, x));
  v_plot_->setXLabel(lateral_axis);
  v_plot_->setYLabel(tr("%1, f / d  (down: into the solid)").arg(v));
  v_->setName(tr("surface %1").arg(v));
  edge_plot_->setTitle(tr("%1 %2(t)").arg(QString::fromUtf8(w.edge_noun_cap), edge));
  edge_plot_->setYLabel(tr("%1 / d").arg(edge));
  edge_->setName(tr("%1 (sub-grid)").arg(edge));
  load_plot_->setTitle(tr("%1 on the punch %2(t)").arg(QString::fromUtf8(w.load_noun_cap), load));
  load_plot_->setYLabel(tr("%1 / (%2)").arg(load, QString::fromUtf8(w.load_unit)));
  load_->setName(load);
  using Theory = ui::AxisymReference::Theory;
  if (axisym_ref_.theory() == Theory::Hertz) {
    stress_ref_->setName(tr("Hertz −p0 √(1 − r²/a²), R = %1").arg(axisym_ref_.hertz_radius(), 0, 'g', 4));
    edge_ref_->setName(tr("Hertz a = √(R p)"));
  } else if (axisym_ref_.theory() == Theory::Sneddon) {
    stress_ref_->setName(tr("Sneddon −(E* tanθ/2) arccosh(a/r)"));
    edge_ref_->setName(tr("Sneddon a = 2p / (π tanθ)"));
  } else {
    stress_ref_->setName(tr("(18), Robinson-Thompson"));
    edge_ref_->setName(
        alpha_ref_
            ? tr("α t, %1: α = %2").arg(QString::fromStdString(ref_source_)).arg(*alpha_ref_, 0, 'f', 4)
            : tr("no reference"));
  }
  stress_ref_->setVisible(wedge_rt_ || static_cast<bool>(axisym_ref_));
  edge_ref_->setVisible(static_cast<bool>(axisym_ref_) || (!axisym && alpha_ref_.has_value()));
  for (auto* s : {stress_, stress_ref_, v_, face_, edge_, edge_ref_, edge_geo_, pen_, load_})
    s->clear();
  for (auto* p : {stress_plot_, v_plot_, edge_plot_, pen_plot_, load_plot_})
    p->resetAutoRanges();
  shear_plot_->setScene(scene);
  stick_->clear();
  stick_->setVisible(shear_plot_->wanted() && !scene.sliding()); // a slider's zone is not about x = 0
  punch_.clear();
  punch_drawn_ = static_cast<size_t>(-1);
  punch_shown_ = scene.motion.kind == MotionKind::Impact || scene.motion.kind == MotionKind::Table;
  punch_column_->setVisible(punch_shown_);
  const bool impact = scene.motion.kind == MotionKind::Impact;
  // Drawn once per run into the X(t) plot's kept background (Plot): the
  // reference and X0 over the whole run; an impact's follow p(t), frame by frame.
  edge_ref_->setStatic(!impact);
  edge_geo_->setStatic(!impact);
  const QString edge0 = edge + QLatin1Char('0'); // the geometric edge X0 (a0 in r-z)
  edge_geo_->setName(impact ? tr("%1(p(t)), geometric").arg(edge0) : tr("%1(t), geometric").arg(edge0));

  const double t_end = scene.time.t_end;
  edge_plot_->setXRange(0, t_end);
  pen_plot_->setXRange(0, t_end);
  load_plot_->setXRange(0, t_end);
  // Reference and geometric lines over the whole run.
  const Punch punch(scene);
  QList<QPointF> geo, ref;
  const int n = 200;
  for (int k = 0; k <= n; ++k) {
    const double t = t_end * k / n;
    geo.append(QPointF(t, punch.geometric_edge(t)));
    if (!axisym_ref_ && alpha_ref_ && !axisym) ref.append(QPointF(t, *alpha_ref_ * t));
  }
  if (axisym_ref_)
    for (const auto& q : axisym_ref_.prescribed_radius(scene, n))
      ref.append(QPointF(q[0], q[1]));
  // An impact's p(t) is part of the solution: its X0 follows the run (showPunchUpTo).
  if (scene.motion.kind != MotionKind::Impact) edge_geo_->replace(geo);
  edge_ref_->replace(ref);
}

void PlotPanel::appendPunch(const std::vector<double>& t, const std::vector<double>& p,
                            const std::vector<double>& t_P, const std::vector<double>& P) {
  punch_.append(t, p, t_P, P);
}

void PlotPanel::showPunchUpTo(double t_shown) {
  const auto& t = punch_.t();
  const size_t n = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), t_shown + 1e-12) - t.begin());
  if (n == punch_drawn_) return;
  punch_drawn_ = n;
  const auto& p = punch_.penetration();
  const auto& tP = punch_.loadTime();
  const auto& P = punch_.load();
  // At most ~2000 points drawn (every sample up to that); the history kept is complete.
  const size_t stride = std::max<size_t>(1, n / 2000);
  auto pick = [&](auto&& point) {
    QList<QPointF> pts;
    pts.reserve(static_cast<qsizetype>(n / stride + 2));
    for (size_t k = 0; k < n; k += stride)
      pts.append(point(k));
    if (n > 0 && (n - 1) % stride != 0) pts.append(point(n - 1));
    return pts;
  };
  if (punch_shown_) {
    pen_->replace(pick([&](size_t k) { return QPointF(t[k], p[k]); }));
    load_->replace(pick([&](size_t k) { return QPointF(tP[k], P[k]); }));
  }
  if (scene_.motion.kind == MotionKind::Impact) {
    const Punch punch(scene_);
    edge_geo_->replace(pick([&](size_t k) { return QPointF(t[k], punch.edge_at(p[k])); }));
    // The quasi-static radius of the punch's own p(t).
    if (axisym_ref_)
      edge_ref_->replace(pick([&](size_t k) { return QPointF(t[k], axisym_ref_.radius(p[k])); }));
  }
}

QString PlotPanel::contactStatus(double t) const {
  if (!punch_shown_) return {};
  const PunchHistory::Change* c = punch_.lastChangeAt(t);
  if (!c) return {};
  const bool impact = scene_.motion.kind == MotionKind::Impact;
  if (!c->touching) {
    QString s = tr("punch separated at t = %1").arg(c->t, 0, 'f', 4);
    if (impact && c->speed)
      s += tr(", rebound %1 c1 (restitution %2)")
               .arg(-*c->speed, 0, 'f', 4)
               .arg(-*c->speed / scene_.motion.V0, 0, 'f', 3);
    return s;
  }
  const bool again = punch_.changes().front().t < c->t;
  return again ? tr("punch landed again at t = %1").arg(c->t, 0, 'f', 4) : tr("punch in contact");
}

std::optional<double> PlotPanel::quasiStaticRadius(double p) const {
  if (!axisym_ref_) return std::nullopt;
  return axisym_ref_.radius(p);
}

void PlotPanel::setEdgeHistory(const std::vector<double>& t, const std::vector<double>& X, size_t count) {
  QList<QPointF> pts;
  const size_t n = std::min({t.size(), X.size(), count});
  // At most ~2000 points drawn; the data kept is complete.
  const size_t stride = std::max<size_t>(1, n / 2000);
  pts.reserve(static_cast<qsizetype>(n / stride + 2));
  for (size_t k = 0; k < n; k += stride)
    pts.append(QPointF(t[k], std::max(0.0, X[k])));
  if (n > 0 && (n - 1) % stride != 0) pts.append(QPointF(t[n - 1], std::max(0.0, X[n - 1])));
  edge_->replace(std::move(pts));
}

void PlotPanel::showStickHistory(const FrameHistory& history, size_t upto) {
  if (!shear_plot_->wanted() || history.empty()) return;
  const size_t n = std::min(upto + 1, history.size());
  const size_t stride = std::max<size_t>(1, n / 2000);
  QList<QPointF> pts;
  for (size_t k = 0; k < n; k += stride)
    pts.append(QPointF(history[k].t, std::max(0.0, history[k].stick_edge)));
  if ((n - 1) % stride != 0) pts.append(QPointF(history[n - 1].t, std::max(0.0, history[n - 1].stick_edge)));
  stick_->replace(std::move(pts));
}

void PlotPanel::fit_x_axes(const Frame& f, double reference_half_width) {
  // Rounded up to a tick step, so that an axis moves in steps.
  // A whole-width frame: the half-width -x0 about x = 0, the contact's axis at x_p.
  const double width = f.whole_width() ? -f.x0 : (f.nx - 1) * f.h;
  const double axis = f.whole_width() ? f.punch_x : 0.0;
  auto rounded = [width](double reach) {
    const double step = nice_ticks(0, reach, 4).step;
    return step > 0 ? std::min(width, std::ceil(reach / step - 1e-9) * step) : reach;
  };
  // The waves (v): everything that moves lies within the P front c1 t.
  const double fronts = rounded(std::min(width, std::max(1.1 * f.t, 10 * f.h)));
  v_plot_->setXRange(-fronts, fronts);
  // The contact stress: kContactReach half-widths of the contact either side
  // (the run's edge or the reference's, the wider), at least a few cells.
  const double half = std::max({ui::shown_edge(f), reference_half_width, kMinContactCells * f.h});
  const double contact = rounded(std::min(width, kContactReach * half));
  stress_plot_->setXRange(axis - contact, axis + contact);
  if (shear_plot_->wanted()) shear_plot_->setXRange(axis - contact, axis + contact);
}

void PlotPanel::setEvents(const std::vector<Event>& events) {
  std::vector<PlotMarker> m;
  for (const Event& e : events)
    m.push_back({e.t, QString::fromStdString(e.label), QColor("#ff7f0e"), Qt::SolidLine});
  for (Plot* p : {edge_plot_, pen_plot_, load_plot_})
    if (p->markers().size() != m.size()) p->setMarkers(m);
}

void PlotPanel::showFrame(const Frame& f) {
  const int nx = f.nx;
  if (nx <= 0 || static_cast<int>(f.v.size()) < nx) return;
  QList<QPointF> sref;
  double ref_half = 0; // the reference's contact half-width
  if (wedge_rt_ && f.t > 0) {
    const double kappa = scene_.material.kappa, tan_t = scene_.punch.tan_theta;
    const double alpha = *wedge_alpha_;
    const double X = alpha * f.t;
    ref_half = X;
    const int n = 200;
    for (int k = -n; k <= n; ++k) {
      const double x = X * k / n;
      if (x == 0) continue; // logarithmic singularity at the tip
      sref.append(QPointF(x, analytic::wedge_stress(kappa, tan_t, alpha, x, f.t)));
    }
  }
  if (axisym_ref_) { // the quasi-static pressure at the frame's penetration
    ref_half = axisym_ref_.radius(f.penetration);
    for (const auto& q : axisym_ref_.surface_stress(f.penetration, f.h))
      sref.append(QPointF(q[0], q[1]));
  }
  // The y range holds the reference from the first node out (at the
  // singular tip of a wedge or a cone its points would set the range).
  std::vector<double> ref_extent;
  for (const QPointF& q : sref)
    if (std::fabs(q.x()) >= f.h) ref_extent.push_back(q.y());
  if (!ref_extent.empty()) {
    const auto [lo, hi] = std::minmax_element(ref_extent.begin(), ref_extent.end());
    stress_plot_->setYIncludes({*lo, *hi});
  } else {
    stress_plot_->setYIncludes({});
  }
  stress_->replace(mirrored(f, f.sigma_yy));
  stress_ref_->replace(std::move(sref));
  v_->replace(mirrored(f, f.v));
  face_->replace(mirrored(f, f.face));
  shear_plot_->showFrame(f);
  fit_x_axes(f, ref_half);
}

void PlotPanel::setReference(const QString& label, const std::vector<double>& t,
                             const std::vector<double>& X) {
  has_reference_ = true;
  const GeometryWords& w = geometry_words(scene_.geometry);
  pin_stress_->setName(tr("%1, %2").arg(QString::fromUtf8(w.normal_stress), label));
  pin_v_->setName(tr("%1, %2").arg(QString::fromUtf8(w.v), label));
  pin_edge_->setName(tr("%1, %2").arg(QString::fromUtf8(w.edge), label));
  QList<QPointF> pts;
  const size_t n = std::min(t.size(), X.size());
  const size_t stride = std::max<size_t>(1, n / 2000);
  for (size_t k = 0; k < n; k += stride)
    pts.append(QPointF(t[k], std::max(0.0, X[k])));
  if (n > 0 && (n - 1) % stride != 0) pts.append(QPointF(t[n - 1], std::max(0.0, X[n - 1])));
  pin_edge_->replace(std::move(pts));
  pin_edge_->setVisible(true);
}

void PlotPanel::showReferenceFrame(const Frame* f) {
  const bool on = has_reference_ && f;
  pin_stress_->replace(on ? mirrored(*f, f->sigma_yy) : QList<QPointF>{});
  pin_v_->replace(on ? mirrored(*f, f->v) : QList<QPointF>{});
  pin_stress_->setVisible(on);
  pin_v_->setVisible(on);
}

void PlotPanel::clearReference() {
  has_reference_ = false;
  for (auto* s : {pin_stress_, pin_v_, pin_edge_}) {
    s->clear();
    s->setVisible(false);
  }
}

std::string PlotPanel::csv() const {
  std::ostringstream os;
  os.precision(12);
  const GeometryWords& w = geometry_words(scene_.geometry);
  const std::string x = w.lateral, sigma = w.normal_stress_ascii, v = w.v, edge = w.edge, load = w.load;
  os << "# IndentLab plot data, scene " << scene_.name << "\n";
  os << "# " << sigma << "(" << x << ",0,t): " << x << ", " << sigma << "\n";
  for (auto* s : {stress_, stress_ref_, pin_stress_})
    write_series(os, s);
  os << "# " << v << "(" << x << ",0,t) and f(" << x << ",t): " << x << ", value\n";
  for (auto* s : {v_, face_, pin_v_})
    write_series(os, s);
  os << "# " << edge << "(t): t, " << edge << "\n";
  for (auto* s : {edge_, edge_ref_, edge_geo_, pin_edge_, stick_})
    write_series(os, s);
  if (shear_plot_->wanted()) {
    const std::string tau = w.components_ascii[4];
    os << "# " << tau << "(" << x << ",0,t): " << x << ", " << tau << "\n";
    for (auto* s : shear_plot_->series())
      write_series(os, s);
  }
  if (punch_shown_) {
    os << "# p(t): t, p;  " << load << "(t): t_" << load << ", " << load << "\n";
    for (auto* s : {pen_, load_})
      write_series(os, s);
  }
  return os.str();
}

} // namespace indentlab::gui
