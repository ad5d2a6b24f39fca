#pragma once
/// @file accuracy.hpp
/// Resolution from an accuracy target (docs/sweeps.md).
///
/// Given a scene and a relative target on the contact-edge speed alpha, the
/// rule chooses grid.dx, grid.width, grid.depth and boundary.far from what is
/// known before the run: the geometric contact edge X0(t) (h(X0) = p(t)),
/// the regime the analytic references predict (V_R of (19), V >= c1 tan(theta)
/// for the wedge; alpha0 = sqrt(a / 2b) against cR for the parabola), and the
/// measured convergence of the default (sbp) scheme: the worst relative error
/// of the sub-grid edge speed is about E = K0 / N with N the number of cells
/// across the contact, K0 = 0.045 (docs/sweeps.md). The rule never uses the
/// computed answer nor the reference value of alpha.

#include <string>

#include "indentlab/scene.hpp"

namespace indentlab {

/// Smallest and largest accuracy targets the rule accepts (relative).
constexpr double kAccuracyMin = 1e-4;
constexpr double kAccuracyMax = 0.1;

/// What the rule decided for one scene.
struct ResolutionPlan {
  double accuracy = 0;                 ///< target asked for (relative error of alpha)
  double x0_end = 0;                   ///< geometric edge X0(t_end) (d)
  double contact_size = 0;             ///< L = 2 X0(t_end / 2): the contact size the cell count refers to (d)
  double cells = 0;                    ///< N = L / dx, cells across the contact
  double x_max = 0;                    ///< bound used for the contact region at t_end (d)
  double dx = 0, width = 0, depth = 0; ///< chosen grid (d)
  FarBoundary far = FarBoundary::Fixed;
  std::string regime; ///< predicted: "sub-Rayleigh", "transonic", "supersonic" or "unknown"
  /// Non-empty when the target is not expected to hold: a smooth wedge within
  /// 10 % below V_R (alpha near cR) or within 3 % above c1 tan(theta), where the
  /// measured error exceeds the target (docs/sweeps.md); or no reference is
  /// known (transonic, adhesive, other punches: the rule is applied but its
  /// error is measured only against (19), (P) and alpha0).
  std::string caveat;
};

/// The rule. Throws InputError("accuracy", ...) when accuracy is outside
/// [kAccuracyMin, kAccuracyMax] or not finite, and InputError naming the
/// scene key when the scene's punch or motion parameters are out of range.
/// Rule (docs/sweeps.md):
///   N  = max(25, ceil(0.1 / accuracy))         cells across the contact
///   dx = L / N, L = 2 X0(t_end / 2)             (L = X0(t_end) at constant speed)
///   far = fixed; depth = 0.55 t_end + 0.05
///   width = max(Xmax + 8 dx, (t_end + Xmax) / 2) + 0.1, Xmax = g X0(t_end),
///   g = 1 (sub-Rayleigh, supersonic), 1.1 (transonic or unknown: alpha may
///   exceed alpha0 by up to 9 %, docs/method.md section 4)
/// so that no P-wave reflection from the clamped far sides returns to the
/// contact region before t_end (2 depth > c1 t_end, 2 width - Xmax > c1 t_end).
ResolutionPlan plan_resolution(const Scene& scene, double accuracy);

/// The scene with the plan's grid.dx, grid.width, grid.depth and
/// boundary.far applied (other keys unchanged).
Scene apply_resolution(const Scene& scene, const ResolutionPlan& plan);

/// plan_resolution then apply_resolution.
Scene with_accuracy(const Scene& scene, double accuracy);

} // namespace indentlab
