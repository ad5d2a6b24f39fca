/// @file precision_choice.cpp
/// The precision rule of precision_choice.hpp (docs/reference/accuracy.md).
///
/// The models were fitted by scripts/measure_float_excess.py --fit from
/// resources/bench/float_excess.csv (each family's cases on the grids of
/// --accuracy 4e-3 to 2.5e-4, float against double, one thread) and the
/// earlier bench_accuracy runs (resources/bench/accuracy.csv against
/// accuracy_float.csv: fig2, fig4, fig7 at d/25 to d/1600); C is rounded up.

#include "indentlab/precision_choice.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace indentlab {

namespace {

constexpr std::array<FloatExcessModel, 7> kModels{{
    {"wedge", SurfaceScheme::Sbp, 1.618, 0.5599, 4000},
    {"wedge", SurfaceScheme::Paper, 117.3, 0.5, 3200},
    {"parabola", SurfaceScheme::Sbp, 0.075, 0.9585, 3205},
    {"parabola", SurfaceScheme::Paper, 0.136, 1.1609, 3200},
    {"axisymmetric", SurfaceScheme::Sbp, 0.2982, 0.5, 4000},
    {"friction", SurfaceScheme::Sbp, 0.5404, 0.7829, 3200},
    {"sliding", SurfaceScheme::Sbp, 0.8264, 0.708, 1600},
}};

} // namespace

std::span<const FloatExcessModel> float_excess_models() {
  return kModels;
}

std::string precision_family(const Scene& s) {
  if (s.motion.kind == MotionKind::Impact) return "impact";
  if (s.sliding()) return "sliding";
  if (s.contact == ContactKind::Friction) return "friction";
  if (s.geometry == Geometry::Axisymmetric) return "axisymmetric";
  if (s.punch.shape == PunchShape::Wedge) return "wedge";
  if (s.punch.shape == PunchShape::Parabola || s.punch.shape == PunchShape::Sphere) return "parabola";
  return "other";
}

const FloatExcessModel* float_excess_model(const Scene& scene) {
  const std::string family = precision_family(scene);
  for (const FloatExcessModel& m : kModels)
    if (family == m.family && scene.scheme.surface == m.closure) return &m;
  return nullptr;
}

double predicted_float_excess(const FloatExcessModel& model, long steps) {
  return model.C * kFloatRoundOff * std::pow(static_cast<double>(steps), model.q);
}

long planned_steps(const Scene& scene, double dx) {
  Scene on_grid = scene;
  on_grid.grid.dx = dx;
  return on_grid.steps();
}

PrecisionChoice choose_precision(const Scene& scene, const ResolutionPlan& plan, double margin_fraction) {
  PrecisionChoice c;
  c.family = precision_family(scene);
  c.steps = planned_steps(scene, plan.dx);
  c.margin = margin_fraction * plan.accuracy;
  const FloatExcessModel* m = float_excess_model(scene);
  char buf[400];
  if (!m) {
    std::snprintf(buf, sizeof buf,
                  "double: float was not measured for the %s family with the %s closure "
                  "(docs/reference/accuracy.md)",
                  c.family.c_str(), to_string(scene.scheme.surface));
    c.reason = buf;
    return c;
  }
  c.predicted_excess = predicted_float_excess(*m, c.steps);
  if (static_cast<double>(c.steps) > kMaxExtrapolation * static_cast<double>(m->n_measured)) {
    std::snprintf(buf, sizeof buf,
                  "double: %ld steps is beyond %g x the %ld steps float was measured at (%s family, %s "
                  "closure)",
                  c.steps, kMaxExtrapolation, m->n_measured, c.family.c_str(),
                  to_string(scene.scheme.surface));
    c.reason = buf;
    return c;
  }
  const bool fits = c.predicted_excess <= c.margin;
  c.precision = fits ? Precision::Float : Precision::Double;
  std::snprintf(buf, sizeof buf,
                "%s: float's modelled extra error of the contact speed after %ld steps (%s family, %s "
                "closure) is %.2g, %s %.2g x target = %.2g%s",
                fits ? "float" : "double", c.steps, c.family.c_str(), to_string(scene.scheme.surface),
                c.predicted_excess, fits ? "within" : "above", margin_fraction, c.margin,
                c.steps > m->n_measured ? " (extrapolated beyond the steps measured)" : "");
  c.reason = buf;
  return c;
}

} // namespace indentlab
