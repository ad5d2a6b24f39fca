#pragma once
/// @file punch.hpp
/// Punch face f(x,t) = p(t) - h(|x|) (docs/method.md section 1): the profile h
/// (wedge or cone, parabola, power law, table, exact spherical cap) and the penetration history p(t)
/// (constant velocity, constant acceleration, table), and the horizontal
/// position x_p(t) of a sliding punch (constant U or a table of U(t)). Tables are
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
  /// The exact integral of the interpolant from x_0 to x (negative for
  /// x < x_0), the linear continuations included.
  double integral(double x) const;

private:
  std::vector<double> x_, y_, slope_;
  std::vector<double> area_; ///< area_[k]: the integral from x_0 to x_k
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
  /// Horizontal position of the punch's axis (d): x_p(t) = U t, or with a
  /// table of U(t) (MotionSpec::U_table) its exact integral from 0 to t,
  /// written U_0 t + Int_0^t (U - U_0) so that a constant table gives U_0 t
  /// to the bit; 0 when it does not slide.
  double position(double t) const { return speed_table_ ? U_ * t + speed_change_.integral(t) : U_ * t; }
  /// Horizontal speed U(t) (c1); 0 when it does not slide.
  double sliding_speed(double t) const { return speed_table_ ? U_ + speed_change_(t) : U_; }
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
  double tan_theta_, b_, k_, n_, R_, V_, a_;
  double U_; ///< the constant U, or the table's first value U_0
  bool speed_table_ = false;
  MonotoneCubic profile_table_, motion_table_;
  MonotoneCubic speed_change_; ///< U(t) - U_0 of a table of U(t)
  PointTable motion_points_;
};

} // namespace indentlab
