#pragma once
/// @file axisym_reference.hpp
/// The quasi-static references the plots of an axisymmetric scene are drawn
/// against (docs/engineering/gui.md, "Axisymmetric scenes"): Hertz for
/// the sphere (its R) and the paraboloid h = b r^2 (R = 1/(2b)), Sneddon for
/// the cone, smooth contact only; none otherwise. One source of the reference
/// curves for the GUI's plots (ui/qt PlotPanel) and the exporter's plots
/// layout (SurfacePlots); the formulas are the analytic module's
/// (indentlab/analytic_axisym.hpp). No Qt, no VTK.

#include <array>
#include <vector>

#include "indentlab/scene.hpp"

namespace indentlab::ui {

class AxisymReference {
public:
  enum class Theory { None, Hertz, Sneddon };

  AxisymReference() = default;
  /// The theory that applies to a scene: None for plane strain, adhesive
  /// contact and the other profiles (power law, table).
  explicit AxisymReference(const Scene& scene);

  Theory theory() const { return theory_; }
  explicit operator bool() const { return theory_ != Theory::None; }
  /// Hertz's sphere radius (d; 0 unless Hertz).
  double hertz_radius() const { return R_; }

  /// The quasi-static contact radius at penetration p (d): Hertz a = sqrt(R p),
  /// Sneddon a = 2 p / (pi tan_theta); 0 for p <= 0 and without a theory.
  double radius(double p) const;
  /// sigma_zz(r, 0) = -pressure at penetration p, at the points
  /// r = reach k / n, k = -n .. n, reach = max(2 a, 10 h) (both sides of the
  /// axis, as the mirrored plots), 0 outside the contact; the cone's tip
  /// r = 0 is left out (logarithmic there). Empty for p <= 0 or no theory.
  std::vector<std::array<double, 2>> surface_stress(double p, double h, int n = 200) const;
  /// a(t) of a penetration history: (t[k], radius(p[k])) for every sample.
  std::vector<std::array<double, 2>> radius_history(const std::vector<double>& t,
                                                    const std::vector<double>& p) const;
  /// a(t) of the scene's prescribed p(t) at t = t_end k / n, k = 0 .. n; empty
  /// for an impact (its p(t) is part of the solution: radius_history).
  std::vector<std::array<double, 2>> prescribed_radius(const Scene& scene, int n = 200) const;

private:
  Theory theory_ = Theory::None;
  double kappa_ = 0.3;
  double R_ = 0;         // Hertz
  double tan_theta_ = 0; // Sneddon
};

} // namespace indentlab::ui
