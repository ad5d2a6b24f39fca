#pragma once
/// @file float_runs.hpp
/// Helpers of the precision tests: scenes from presets, the float and
/// double runs of one scene, and cases outside the measured table.

#include <cmath>
#include <string>
#include <vector>

#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"

namespace indentlab::float_runs {

/// A scene: a preset and --set assignments.
inline Scene make_scene(const std::string& preset, const std::vector<std::string>& sets) {
  Scene s = scene_from_preset(preset);
  s.output.snapshot_interval = 0;
  s.scheme.threads = 1;
  for (const auto& a : sets)
    apply_set(s, a);
  return s;
}

/// |alpha_float - alpha_double| / alpha_double on the scene's grid.
inline double float_excess(Scene s) {
  RunOptions o;
  o.fields_every = 0;
  s.scheme.precision = Precision::Double;
  const double d = run_scene(s, o).contact_speed;
  s.scheme.precision = Precision::Float;
  const double f = run_scene(s, o).contact_speed;
  return std::abs(f - d) / std::abs(d);
}

/// Cases of each family with parameters the table was not measured at.
struct FreshCase {
  const char* what;
  const char* preset;
  std::vector<std::string> sets;
};

inline const std::vector<FreshCase>& fresh_cases() {
  static const std::vector<FreshCase> cases{
      {"wedge", "fig2", {"material.kappa=0.27", "punch.tan_theta=0.15", "motion.V=0.05"}},
      {"wedge adhesive", "fig5", {"motion.V=0.03"}},
      {"parabola", "fig7", {"punch.b=0.6", "motion.a=0.1"}},
      {"cylinder", "fig7", {"punch.shape=sphere", "punch.radius=0.8"}},
      {"cone r-z", "indent_cone", {"punch.tan_theta=0.3", "motion.V=0.02", "time.t_end=5"}},
      {"sphere r-z", "indent_cone", {"punch.shape=sphere", "punch.radius=1.5", "time.t_end=5"}},
      {"friction", "fig7", {"contact=friction", "friction.mu=0.5"}},
      {"sliding", "fig2", {"motion.U=0.2"}},
  };
  return cases;
}

} // namespace indentlab::float_runs
