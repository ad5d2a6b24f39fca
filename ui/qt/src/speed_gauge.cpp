#include "indentlab/gui/speed_gauge.hpp"

#include <algorithm>
#include <cmath>

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include "indentlab/analytic.hpp"
#include "indentlab/geometry_words.hpp"

namespace indentlab::gui {

SpeedGauge::SpeedGauge(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(52);
  setMaterial(0.3);
  setSceneGeometry(Geometry::Plane);
}

void SpeedGauge::setSceneGeometry(Geometry geometry) {
  geometry_ = geometry;
  const GeometryWords& w = geometry_words(geometry);
  setToolTip(tr("Speed of the %1, %2, against cR, c2 and c1")
                 .arg(QString::fromUtf8(w.edge_noun), QString::fromUtf8(w.edge_speed)));
}

QString SpeedGauge::caption() const {
  return QString::fromUtf8(geometry_words(geometry_).edge_noun_cap);
}

QString SpeedGauge::speedSymbol() const {
  return QString::fromUtf8(geometry_words(geometry_).edge_speed);
}

QColor SpeedGauge::colour(Regime regime) {
  switch (regime) {
  case Regime::SubRayleigh: return {30, 130, 60};
  case Regime::TransonicRayleighShear: return {220, 150, 20};
  case Regime::TransonicShearDilatational: return {225, 95, 20};
  case Regime::Supersonic: return {200, 30, 40};
  }
  return Qt::black;
}

SpeedReadout speed_readout(double alpha, double kappa, int decimals) {
  SpeedReadout out;
  const double scale = std::pow(10.0, decimals);
  const double shown = std::round(alpha * scale) / scale;
  if (shown == 0) { // also -0.00004: no "-0.0000 receding"
    out.number = QString::number(0.0, 'f', decimals);
    out.word = SpeedGauge::tr("standing");
    out.colour = QColor(90, 90, 90);
    return out;
  }
  out.number = QString::number(shown, 'f', decimals);
  const Regime r = classify_speed(alpha, kappa);
  out.word = alpha < 0 ? SpeedGauge::tr("receding") : QString::fromUtf8(regime_detail(r));
  out.colour = SpeedGauge::colour(r);
  return out;
}

std::optional<double> live_edge_speed(const std::vector<double>& t, const std::vector<double>& X,
                                      std::size_t n, double h, double min_window) {
  n = std::min({n, t.size(), X.size()});
  if (n < 3 || !(X[n - 1] >= 0)) return std::nullopt;
  const std::size_t k = n - 1;
  std::size_t k0 = k;
  double hi = X[k], lo = X[k];
  while (k0 > 0 && X[k0 - 1] >= 0) {
    const bool long_enough = t[k] - t[k0] >= min_window;
    if (long_enough && std::abs(X[k] - X[k0]) >= h) break;
    const double x = X[k0 - 1];
    const double nhi = std::max(hi, x), nlo = std::min(lo, x);
    // A turn: X went further than the ends of the window differ.
    if (long_enough && (nhi - nlo) - std::abs(X[k] - x) > 0.02 * h) break;
    hi = nhi;
    lo = nlo;
    --k0;
  }
  if (k - k0 < 2) return std::nullopt;
  double m = 0, mt = 0, mx = 0;
  for (std::size_t j = k0; j <= k; ++j) {
    m += 1;
    mt += t[j];
    mx += X[j];
  }
  mt /= m;
  mx /= m;
  double stt = 0, stx = 0;
  for (std::size_t j = k0; j <= k; ++j) {
    stt += (t[j] - mt) * (t[j] - mt);
    stx += (t[j] - mt) * (X[j] - mx);
  }
  if (!(stt > 0)) return std::nullopt;
  return stx / stt;
}

void SpeedGauge::setMaterial(double kappa) {
  kappa_ = kappa;
  cR_ = analytic::rayleigh_speed(kappa);
  c2_ = std::sqrt(kappa);
  update();
}

void SpeedGauge::setSpeed(std::optional<double> alpha, std::optional<double> reference) {
  alpha_ = alpha;
  reference_ = reference;
  if (alpha_) regime_ = classify_speed(*alpha_, kappa_);
  update();
}

QFont SpeedGauge::markFont() const {
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() * 0.85);
  return f;
}

double SpeedGauge::scaleEnd() const {
  return std::max({1.3, alpha_.value_or(0) * 1.1, reference_.value_or(0) * 1.1});
}

std::vector<QRectF> SpeedGauge::markLabelRects() const {
  const double vmax = scaleEnd();
  const double left = 8, right = width() - 8.0, y = height() * 0.45;
  auto X = [&](double s) { return left + (right - left) * std::clamp(s / vmax, 0.0, 1.0); };
  const QFontMetricsF fm(markFont());
  const double speeds[] = {cR_, c2_, 1.0};
  const char* names[] = {"cR", "c2", "c1"};
  std::vector<QRectF> out;
  for (std::size_t k = 0; k < 3; ++k) {
    const double w = fm.horizontalAdvance(QString::fromLatin1(names[k])) + 2;
    out.emplace_back(X(speeds[k]) - 0.5 * w, y + 9, w, fm.height());
  }
  // cR and c2 lie close (0.51 and 0.55 c1 at kappa = 0.3: the labels ran
  // into each other, "cRc2"): then each label goes to the outer side of
  // its line, cR's ending at it, c2's starting there.
  for (std::size_t k = 0; k + 1 < out.size(); ++k)
    if (out[k].right() > out[k + 1].left()) {
      out[k].moveRight(X(speeds[k]) - 1);
      out[k + 1].moveLeft(X(speeds[k + 1]) + 1);
    }
  return out;
}

void SpeedGauge::paintEvent(QPaintEvent*) {
  QPainter p(this);
  text_log_.clear();
  p.setRenderHint(QPainter::Antialiasing);
  const double vmax = scaleEnd();
  const double left = 8, right = width() - 8.0, y = height() * 0.45;
  auto X = [&](double s) { return left + (right - left) * std::clamp(s / vmax, 0.0, 1.0); };
  // Coloured bands of the regimes.
  struct Band {
    double a, b;
    Regime r;
  };
  const Band bands[] = {{0, cR_, Regime::SubRayleigh},
                        {cR_, c2_, Regime::TransonicRayleighShear},
                        {c2_, 1.0, Regime::TransonicShearDilatational},
                        {1.0, vmax, Regime::Supersonic}};
  for (const auto& b : bands) {
    QColor c = colour(b.r);
    c.setAlpha(70);
    p.fillRect(QRectF(X(b.a), y - 6, X(b.b) - X(b.a), 12), c);
  }
  p.setPen(QPen(palette().color(QPalette::WindowText), 1));
  p.setFont(markFont());
  const std::vector<QRectF> boxes = markLabelRects();
  const char* names[] = {"cR", "c2", "c1"};
  const double speeds[] = {cR_, c2_, 1.0};
  for (std::size_t k = 0; k < 3; ++k) {
    p.drawLine(QPointF(X(speeds[k]), y - 9), QPointF(X(speeds[k]), y + 9));
    text_log_.draw(p, boxes[k], Qt::AlignHCenter | Qt::AlignTop, QString::fromLatin1(names[k]));
  }
  if (reference_) { // reference speed: open triangle
    QPainterPath tri;
    const double x = X(*reference_);
    tri.moveTo(x, y - 8);
    tri.lineTo(x - 5, y - 17);
    tri.lineTo(x + 5, y - 17);
    tri.closeSubpath();
    p.setPen(QPen(Qt::black, 1.2));
    p.setBrush(Qt::NoBrush);
    p.drawPath(tri);
  }
  if (alpha_) { // current speed: filled marker in the regime's colour
    const double x = X(*alpha_);
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(colour(regime_));
    p.drawEllipse(QPointF(x, y), 6, 6);
  }
}

} // namespace indentlab::gui
