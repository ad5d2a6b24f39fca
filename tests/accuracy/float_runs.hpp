#pragma once
/// @file float_runs.hpp
/// Helpers of the precision tests: scenes from presets, the float and
/// double runs of one scene, cases outside the measured table, and where
/// the rule turns from float to double on a ladder of targets.

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "indentlab/accuracy.hpp"
#include "indentlab/precision_choice.hpp"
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

/// The margin the user page promises (docs/reference/accuracy.md): float
/// only where its extra error is within a tenth of the target. The checks
/// hold the measurements to it, not to kFloatMarginFraction, so that a
/// looser rule is measured against the promise.
constexpr double kPromisedMargin = 0.1;

/// The ladder of targets the boundary is looked for on: A_k = 1e-2 2^(-k/8),
/// k = 0 .. 53 (1e-2 down to 1.01e-4; 19 % between rungs).
inline double ladder_target(int k) {
  return 1e-2 * std::pow(2.0, -k / 8.0);
}
constexpr int kLadderLast = 53;

/// Where the rule turns: the last rung that runs in float and the first
/// that runs in double (k_double = k_float + 1), each with its choice and
/// planned scene. k_float = -1 when the rule never chooses float, k_double =
/// kLadderLast + 1 when it never chooses double on the ladder.
struct Turn {
  int k_float = -1, k_double = kLadderLast + 1;
  PrecisionChoice at_float, at_double;
  Scene planned_float, planned_double;
};

/// The turn of the rule choose_precision(., ., margin_fraction) for scene s.
inline Turn find_turn(const Scene& s, double margin_fraction = kFloatMarginFraction) {
  Turn t;
  for (int k = 0; k <= kLadderLast; ++k) {
    const ResolutionPlan plan = plan_resolution(s, ladder_target(k));
    const Scene planned = apply_resolution(s, plan);
    const PrecisionChoice c = choose_precision(planned, plan, margin_fraction);
    if (c.precision == Precision::Double) {
      t.k_double = k;
      t.at_double = c;
      t.planned_double = planned;
      return t;
    }
    t.k_float = k;
    t.at_float = c;
    t.planned_float = planned;
  }
  return t;
}

/// The held-out cases of scripts/measure_float_excess.py (HELD_OUT): cases
/// and closures the model of precision_choice.cpp was not fitted to, by
/// name and closure ("sbp" or "paper").
inline Scene held_out_scene(const std::string& name, const std::string& closure) {
  static const std::map<std::string, std::pair<std::string, std::vector<std::string>>> cases{
      {"fig2_heldout", {"fig2", {"material.kappa=0.27", "punch.tan_theta=0.15", "motion.V=0.05"}}},
      {"fig5", {"fig5", {}}},
      {"fig6", {"fig6", {}}},
      {"fig7_heldout", {"fig7", {"punch.b=0.6", "motion.a=0.1"}}},
      {"cylinder_heldout", {"fig7", {"punch.shape=sphere", "punch.radius=0.8"}}},
      {"cone_heldout", {"indent_cone", {"punch.tan_theta=0.3", "motion.V=0.02", "time.t_end=5"}}},
      {"sphere_heldout", {"indent_cone", {"punch.shape=sphere", "punch.radius=1.5", "time.t_end=5"}}},
      {"fig2_friction_heldout", {"fig2", {"contact=friction", "friction.mu=0.5"}}},
      {"fig7_friction_heldout", {"fig7", {"contact=friction", "friction.mu=0.5"}}},
      {"fig2_sliding_heldout", {"fig2", {"motion.U=0.2"}}},
  };
  const auto& [preset, sets] = cases.at(name);
  Scene s = make_scene(preset, sets);
  s.scheme.surface = closure == "paper" ? SurfaceScheme::Paper : SurfaceScheme::Sbp;
  return s;
}

/// What float and double measured on either side of a turn.
struct TurnMeasured {
  Turn turn;
  double excess_float = 0;  ///< float's excess on the last rung in float
  double excess_double = 0; ///< float's excess on the first rung in double
};

/// Runs float and double on both rungs of the turn of s (find_turn).
inline TurnMeasured measure_turn(const Scene& s) {
  TurnMeasured m;
  m.turn = find_turn(s);
  if (m.turn.k_float < 0 || m.turn.k_double > kLadderLast) return m;
  m.excess_float = float_excess(m.turn.planned_float);
  m.excess_double = float_excess(m.turn.planned_double);
  return m;
}

} // namespace indentlab::float_runs
