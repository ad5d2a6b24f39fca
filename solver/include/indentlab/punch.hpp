#pragma once
/// @file punch.hpp
/// Punch face f(x,t) = p(t) - h(|x|) (docs/method.md section 1): the profile h
/// (wedge or cone, parabola, power law, table, exact spherical cap) and the penetration history p(t)
/// (constant velocity, constant acceleration, table). Tables are
/// interpolated by monotone piecewise-cubic Hermite (Fritsch-Carlson), so h
/// and p are C1 and keep the monotonicity of the data.

#include "indentlab/scene.hpp"

namespace indentlab {

/// Monotone C1 cubic Hermite interpolant of a table (x_k, y_k), x increasing.
/// Outside the table it continues linearly with the end slope.
class MonotoneCubic {
public:
  MonotoneCubic() = default;
  explicit MonotoneCubic(const PointTable& points);
  double operator()(double x) const;
  /// Smallest x with value(x) >= y (values are non-decreasing); x >= x_0.
  double inverse(double y) const;

private:
  std::vector<double> x_, y_, slope_;
};

/// The punch of a scene: profile and motion together.
class Punch {
public:
  explicit Punch(const Scene& scene);
  /// Profile h(|x|) >= 0, h(0) = 0, non-decreasing (d).
  double profile(double x) const;
  /// Penetration p(t) (d), p(0) = 0, of a prescribed motion; 0 for an impact,
  /// whose p(t) is part of the solution (Simulation::penetration()).
  double penetration(double t) const;
  /// Horizontal position of the punch's axis, x_p(t) = U t (d); 0 when it
  /// does not slide (scene.hpp, MotionSpec::U).
  double position(double t) const { return U_ * t; }
  /// Horizontal speed U (c1); 0 when it does not slide.
  double sliding_speed() const { return U_; }
  /// Face f(x,t) = p(t) - h(|x - x_p(t)|) (d).
  double face(double x, double t) const { return penetration(t) - profile(x - position(t)); }
  /// Geometric first guess of the contact edge, X0: h(X0) = p(t).
  double geometric_edge(double t) const;
  /// X0 for a given penetration p (d): h(X0) = p; 0 for p <= 0.
  double edge_at(double p) const;
  /// Largest X0 over 0 <= t <= t_end (a table may go down as well as up;
  /// the monotone cubic is monotone between its points, so the largest p is
  /// at a point or at t_end).
  double max_geometric_edge(double t_end) const;

private:
  PunchShape shape_;
  MotionKind kind_;
  double tan_theta_, b_, k_, n_, R_, V_, a_, U_;
  MonotoneCubic profile_table_, motion_table_;
  PointTable motion_points_;
};

} // namespace indentlab
