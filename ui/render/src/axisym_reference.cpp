// The quasi-static references of axisymmetric plots (see axisym_reference.hpp).

#include "indentlab/ui/axisym_reference.hpp"

#include <algorithm>
#include <cmath>

#include "indentlab/analytic_axisym.hpp"
#include "indentlab/punch.hpp"

namespace indentlab::ui {

AxisymReference::AxisymReference(const Scene& scene) : kappa_(scene.material.kappa) {
  if (scene.geometry != Geometry::Axisymmetric || scene.contact != ContactKind::Smooth) return;
  switch (scene.punch.shape) {
  case PunchShape::Cone:
  case PunchShape::Wedge: // read as the cone of the same profile in r-z
    theory_ = Theory::Sneddon;
    tan_theta_ = scene.punch.tan_theta;
    break;
  case PunchShape::Sphere:
    theory_ = Theory::Hertz;
    R_ = scene.punch.radius;
    break;
  case PunchShape::Parabola:
    theory_ = Theory::Hertz;
    R_ = 1.0 / (2.0 * scene.punch.b);
    break;
  default: break;
  }
}

double AxisymReference::radius(double p) const {
  if (theory_ == Theory::None || !(p > 0)) return 0.0;
  if (theory_ == Theory::Hertz) return analytic::hertz_sphere(kappa_, R_, p).a;
  return analytic::sneddon_cone(kappa_, tan_theta_, p).a;
}

std::vector<std::array<double, 2>> AxisymReference::surface_stress(double p, double h, int n) const {
  std::vector<std::array<double, 2>> out;
  if (theory_ == Theory::None || !(p > 0) || n < 1) return out;
  const double a = radius(p);
  const double reach = std::max(2.0 * a, 10.0 * h);
  out.reserve(static_cast<size_t>(2 * n + 1));
  for (int k = -n; k <= n; ++k) {
    const double r = reach * k / n, ra = std::fabs(r);
    if (ra >= a)
      out.push_back({r, 0.0});
    else if (theory_ == Theory::Hertz)
      out.push_back({r, -analytic::hertz_pressure(kappa_, R_, a, ra)});
    else if (ra > 0) // logarithmic at the tip
      out.push_back({r, -analytic::sneddon_cone_pressure(kappa_, tan_theta_, a, ra)});
  }
  return out;
}

std::vector<std::array<double, 2>> AxisymReference::radius_history(const std::vector<double>& t,
                                                                   const std::vector<double>& p) const {
  std::vector<std::array<double, 2>> out;
  if (theory_ == Theory::None) return out;
  const size_t n = std::min(t.size(), p.size());
  out.reserve(n);
  for (size_t k = 0; k < n; ++k)
    out.push_back({t[k], radius(p[k])});
  return out;
}

std::vector<std::array<double, 2>> AxisymReference::prescribed_radius(const Scene& scene, int n) const {
  std::vector<std::array<double, 2>> out;
  if (theory_ == Theory::None || scene.motion.kind == MotionKind::Impact || n < 1) return out;
  const Punch punch(scene);
  const double t_end = scene.time.t_end;
  out.reserve(static_cast<size_t>(n + 1));
  for (int k = 0; k <= n; ++k) {
    const double t = t_end * k / n;
    out.push_back({t, radius(punch.penetration(t))});
  }
  return out;
}

} // namespace indentlab::ui
