#pragma once
/// @file precision_choice.hpp
/// Float or double for an accuracy target (docs/reference/accuracy.md).
///
/// Float adds round-off to the contact-edge speed alpha, the quantity
/// `--accuracy` targets. Measured on the grids the resolution rule
/// (accuracy.hpp) picks, in float and in double, per preset family and
/// closure (resources/bench/float_excess.csv), the extra relative error
/// |alpha_float - alpha_double| / alpha_double is modelled as
///
///     E(n) = C eps n^q,   eps = 2^-24 (float's unit round-off),
///
/// n the number of time steps of the run (the grid enters through n =
/// t_end / (courant dx): a finer grid is more steps, each adding round-off).
/// q is fitted per family and closure by least squares of log E on log n
/// (each measured case its own intercept, points below eps / 10 left out),
/// at least 1/2 (independent round-offs add up as a random walk); C is the
/// smallest value that puts the model at or above every measured point of
/// the family. Float is chosen when E(n) of the planned grid is at most
/// kFloatMarginFraction of the target and n is at most kMaxExtrapolation
/// times the largest n measured in the family.

#include <span>
#include <string>

#include "indentlab/accuracy.hpp"
#include "indentlab/scene.hpp"

namespace indentlab {

/// Float is chosen when its modelled extra error is at most this fraction of the target.
constexpr double kFloatMarginFraction = 0.1;

/// The model is trusted up to this factor beyond the largest number of steps measured.
constexpr double kMaxExtrapolation = 2.0;

/// Float's unit round-off, 2^-24.
constexpr double kFloatRoundOff = 5.9604644775390625e-8;

/// The fitted model of one preset family and closure.
struct FloatExcessModel {
  const char* family;    ///< "wedge", "parabola", "axisymmetric", "friction", "sliding"
  SurfaceScheme closure; ///< the closure it was measured with
  double C;              ///< the envelope coefficient (dimensionless)
  double q;              ///< the exponent on the number of steps
  long n_measured;       ///< the largest number of steps measured (beyond: extrapolated)
};

/// The models, one per measured family and closure.
std::span<const FloatExcessModel> float_excess_models();

/// The scene's family for the float model: "impact" (motion.kind impact),
/// "sliding" (motion.U given), "friction" (contact friction), "axisymmetric"
/// (r-z: cone, sphere), "wedge", "parabola" (a plane parabola or sphere, the
/// cylinder), else "other" (profile and power punches: not measured).
std::string precision_family(const Scene& scene);

/// The model for the scene's family and closure; nullptr when none was measured.
const FloatExcessModel* float_excess_model(const Scene& scene);

/// C eps n^q: the modelled extra relative error of alpha in float after n steps.
double predicted_float_excess(const FloatExcessModel& model, long steps);

/// Time steps of a run of the scene on grid spacing dx: Scene::steps() of
/// the scene with grid.dx = dx, the count Simulation runs.
long planned_steps(const Scene& scene, double dx);

/// What the rule decided.
struct PrecisionChoice {
  Precision precision = Precision::Double;
  std::string family;          ///< precision_family()
  long steps = 0;              ///< steps of the planned grid
  double predicted_excess = 0; ///< the model's E(steps); 0 when no model applies
  double margin = 0;           ///< margin_fraction x target
  std::string reason;          ///< one line: the choice and why
};

/// Float when the scene's family and closure have a model, the steps of
/// plan.dx are at most kMaxExtrapolation x the steps measured and E(steps)
/// <= margin_fraction x plan.accuracy; double otherwise (no model, too far
/// beyond the measurements, or E above the margin). margin_fraction is kFloatMarginFraction but for
/// tests that check what a looser rule would do.
PrecisionChoice choose_precision(const Scene& scene, const ResolutionPlan& plan,
                                 double margin_fraction = kFloatMarginFraction);

} // namespace indentlab
