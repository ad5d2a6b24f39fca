#include "indentlab/punch.hpp"

#include <algorithm>
#include <cmath>

namespace indentlab {

// Fritsch-Carlson: secants d_k; interior slopes by the weighted harmonic
// mean when neighbouring secants agree in sign, else 0; end slopes one-sided.
MonotoneCubic::MonotoneCubic(const PointTable& points) {
  const size_t n = points.size();
  x_.resize(n);
  y_.resize(n);
  for (size_t k = 0; k < n; ++k) {
    x_[k] = points[k].first;
    y_[k] = points[k].second;
  }
  slope_.assign(n, 0.0);
  if (n < 2) return;
  std::vector<double> secant(n - 1);
  for (size_t k = 0; k + 1 < n; ++k)
    secant[k] = (y_[k + 1] - y_[k]) / (x_[k + 1] - x_[k]);
  slope_[0] = secant[0];
  slope_[n - 1] = secant[n - 2];
  for (size_t k = 1; k + 1 < n; ++k) {
    const double s0 = secant[k - 1], s1 = secant[k];
    if (s0 * s1 <= 0.0) continue;
    const double h0 = x_[k] - x_[k - 1], h1 = x_[k + 1] - x_[k];
    const double w0 = 2 * h1 + h0, w1 = h1 + 2 * h0;
    slope_[k] = (w0 + w1) / (w0 / s0 + w1 / s1);
  }
  // The Hermite basis integrated over a whole interval: h00, h01 give 1/2, h10 1/12, h11 -1/12.
  area_.assign(n, 0.0);
  for (size_t k = 0; k + 1 < n; ++k) {
    const double hk = x_[k + 1] - x_[k];
    area_[k + 1] = area_[k] + hk * (0.5 * (y_[k] + y_[k + 1]) + hk * (slope_[k] - slope_[k + 1]) / 12.0);
  }
}

// Int_{x_k}^{x} of the cubic on [x_k, x_k+1], s = (x - x_k)/h_k, from the integrated basis
//   H00 = s - s^3 + s^4/2, H10 = s^2/2 - 2 s^3/3 + s^4/4, H01 = s^3 - s^4/2, H11 = s^4/4 - s^3/3;
// outside the table the linear continuation y + m (x - x_end) integrated.
double MonotoneCubic::integral(double x) const {
  if (x_.empty()) return 0.0;
  if (x <= x_.front()) {
    const double dx = x - x_.front();
    return dx * (y_.front() + 0.5 * slope_.front() * dx);
  }
  if (x >= x_.back()) {
    const double dx = x - x_.back();
    return area_.back() + dx * (y_.back() + 0.5 * slope_.back() * dx);
  }
  const size_t k = static_cast<size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
  const double hk = x_[k + 1] - x_[k];
  const double s = (x - x_[k]) / hk, s2 = s * s, s3 = s2 * s, s4 = s3 * s;
  const double H00 = s - s3 + 0.5 * s4, H10 = 0.5 * s2 - 2.0 * s3 / 3.0 + 0.25 * s4;
  const double H01 = s3 - 0.5 * s4, H11 = 0.25 * s4 - s3 / 3.0;
  return area_[k] + hk * (H00 * y_[k] + H10 * hk * slope_[k] + H01 * y_[k + 1] + H11 * hk * slope_[k + 1]);
}

double MonotoneCubic::operator()(double x) const {
  if (x_.empty()) return 0.0;
  const size_t n = x_.size();
  if (x <= x_.front()) return y_.front() + slope_.front() * (x - x_.front());
  if (x >= x_.back()) return y_.back() + slope_.back() * (x - x_.back());
  const size_t k = static_cast<size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
  const double hk = x_[k + 1] - x_[k];
  const double s = (x - x_[k]) / hk;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  (void)n;
  return h00 * y_[k] + h10 * hk * slope_[k] + h01 * y_[k + 1] + h11 * hk * slope_[k + 1];
}

double MonotoneCubic::inverse(double y) const {
  if (x_.empty() || y <= y_.front()) return x_.empty() ? 0.0 : x_.front();
  double lo = x_.front(), hi = x_.back();
  if ((*this)(hi) < y) {
    if (slope_.back() <= 0.0) return hi;
    return hi + (y - y_.back()) / slope_.back();
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15 * (1 + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    ((*this)(mid) >= y ? hi : lo) = mid;
  }
  return hi;
}

Punch::Punch(const Scene& s)
    : shape_(s.punch.shape), kind_(s.motion.kind), tan_theta_(s.punch.tan_theta), b_(s.punch.b),
      k_(s.punch.k), n_(s.punch.n), R_(s.punch.radius), V_(s.motion.V), a_(s.motion.a),
      U_(s.motion.U.value_or(0.0)) {
  if (shape_ == PunchShape::Profile) profile_table_ = MonotoneCubic(s.punch.points);
  if (kind_ == MotionKind::Table) {
    motion_table_ = MonotoneCubic(s.motion.points);
    motion_points_ = s.motion.points;
  }
  if (!s.motion.U_table.empty()) {
    speed_table_ = true;
    U_ = s.motion.U_table.front().second;
    PointTable change = s.motion.U_table;
    for (auto& point : change)
      point.second -= U_;
    speed_change_ = MonotoneCubic(change);
  }
}

double Punch::profile(double x) const {
  x = std::abs(x);
  switch (shape_) {
  case PunchShape::Wedge:
  case PunchShape::Cone: return tan_theta_ * x;
  case PunchShape::Parabola: return b_ * x * x;
  // Exact cap; beyond x = R the sphere's side is vertical: h grows without bound there.
  case PunchShape::Sphere: return x < R_ ? R_ - std::sqrt((R_ - x) * (R_ + x)) : R_ + 1e6 * (x - R_ + 1.0);
  case PunchShape::Power: return k_ * std::pow(x, n_);
  case PunchShape::Profile: return std::max(0.0, profile_table_(x));
  }
  return 0.0;
}

double Punch::penetration(double t) const {
  switch (kind_) {
  case MotionKind::Velocity: return V_ * t;
  case MotionKind::Acceleration: return 0.5 * a_ * t * t;
  case MotionKind::Table: return motion_table_(t);
  case MotionKind::Impact: return 0.0; // a state of the run (Simulation::penetration)
  }
  return 0.0;
}

double Punch::geometric_edge(double t) const {
  return edge_at(penetration(t));
}

double Punch::max_geometric_edge(double t_end) const {
  double p = penetration(t_end);
  if (kind_ == MotionKind::Table)
    for (const auto& [t, pt] : motion_points_)
      if (t <= t_end) p = std::max(p, pt);
  return edge_at(p);
}

double Punch::edge_at(double p) const {
  if (p <= 0.0) return 0.0;
  switch (shape_) {
  case PunchShape::Wedge:
  case PunchShape::Cone: return p / tan_theta_;
  case PunchShape::Parabola: return std::sqrt(p / b_);
  case PunchShape::Sphere: {
    const double q = std::min(p, R_);
    return std::sqrt(q * (2.0 * R_ - q));
  }
  case PunchShape::Power: return std::pow(p / k_, 1.0 / n_);
  case PunchShape::Profile: return profile_table_.inverse(p);
  }
  return 0.0;
}

} // namespace indentlab
