/// @file lesson.cpp
/// A lesson's claims against a scene and its run (lesson.hpp).

#include "indentlab/lesson.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <nlohmann/json.hpp>

#include "indentlab/analytic.hpp"
#include "indentlab/diagnostics.hpp"
#include "indentlab/punch.hpp"

namespace indentlab {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

ClaimVerdict verdict(bool holds, std::string claim, std::string found) {
  return {holds ? ClaimState::Holds : ClaimState::Fails, std::move(claim), std::move(found)};
}

ClaimVerdict undecided(std::string claim, std::string why) {
  return {ClaimState::Undecided, std::move(claim), std::move(why)};
}

/// A claimed regime holds for a regime's detail name ("transonic" for either transonic one).
bool regime_matches(const std::string& claimed, const std::string& detail) {
  if (claimed == "transonic") return detail.rfind("transonic", 0) == 0;
  return claimed == detail;
}

ClaimVerdict check_regime(const LessonClaim& c, const Scene& scene, const LessonRun* run) {
  // A sliding punch's regime is that of its speed U against cR, c2, c1
  // (docs/sliding.md), known from the scene (a table of U(t): the speed it ends at).
  const double U = scene.sliding() ? Punch(scene).sliding_speed(scene.time.t_end) : 0.0;
  if (U > 0.0) {
    const std::string detail = regime_detail(classify_speed(U, scene.material.kappa));
    char found[160];
    std::snprintf(found, sizeof found, "the scene: U/c1 = %.5g (cR = %.5g, c2 = %.5g): %s", U,
                  analytic::rayleigh_speed(scene.material.kappa), std::sqrt(scene.material.kappa),
                  detail.c_str());
    return verdict(regime_matches(c.regime, detail), "the punch slides " + c.regime, found);
  }
  const std::string claim = "the edge is " + c.regime;
  if (run) {
    const double alpha = run->summary.contact_speed;
    const std::string detail = regime_detail(classify_speed(alpha, scene.material.kappa));
    char found[160];
    std::snprintf(found, sizeof found, "the run: alpha/c1 = %.5g (cR = %.5g, c2 = %.5g): %s", alpha,
                  analytic::rayleigh_speed(scene.material.kappa), std::sqrt(scene.material.kappa),
                  detail.c_str());
    return verdict(regime_matches(c.regime, detail), claim, found);
  }
  // Without a run: the regime the references predict, when they predict one.
  const std::string predicted = predicted_regime(scene);
  if (predicted == "unknown") return undecided(claim, "decided by the run (no closed form for this scene)");
  const std::string found = "predicted " + predicted + " (" + reference_contact_speed_source(scene) +
                            (reference_contact_speed_source(scene).empty() ? "" : ", ") +
                            "docs/method.md 6.1)";
  if (predicted == "transonic" && c.regime.rfind("transonic (", 0) == 0)
    return undecided(claim, "predicted transonic; cR..c2 or c2..c1 is decided by the run");
  return verdict(regime_matches(c.regime, predicted), claim, found);
}

/// The run's (or, for contact_speed_reference, the scene's) figure named by a Value claim.
std::optional<double> quantity(const std::string& q, const Scene& scene, const LessonRun* run) {
  if (q == "contact_speed_reference") return reference_contact_speed(scene);
  if (!run) return std::nullopt;
  const RunSummary& s = run->summary;
  if (q == "contact_speed") return s.contact_speed;
  if (q == "edge_end") return s.edge_subgrid;
  if (q == "load_end") return s.load;
  if (q == "max_load") return s.max_load;
  if (q == "max_penetration") return s.max_penetration;
  if (q == "contact_time") return s.contact_time;
  if (q == "restitution") return s.restitution;
  if (q == "energy_radiated_fraction") return s.energy_radiated_fraction;
  if (s.sliding_speed && q == "contact_left") return s.contact_left;
  if (s.sliding_speed && q == "contact_right") return s.contact_right;
  if ((q == "max_edge" || q == "max_edge_time") && !run->X.empty() && run->X.size() == run->t.size()) {
    const auto k = static_cast<std::size_t>(std::max_element(run->X.begin(), run->X.end()) - run->X.begin());
    return q == "max_edge" ? run->X[k] : run->t[k];
  }
  return std::nullopt;
}

ClaimVerdict check_value(const LessonClaim& c, const Scene& scene, const LessonRun* run) {
  const std::string claim = c.quantity + " = " + num(*c.value) + " ± " + num(c.tolerance);
  const auto v = quantity(c.quantity, scene, run);
  const bool from_scene = c.quantity == "contact_speed_reference";
  if (!v) {
    if (from_scene) return verdict(false, claim, "no analytic reference applies to this scene");
    if (!run) return undecided(claim, "decided by the run");
    return verdict(false, claim, "the run has no " + c.quantity);
  }
  return verdict(std::abs(*v - *c.value) <= c.tolerance, claim,
                 (from_scene ? "the scene's reference: " : "the run: ") + num(*v));
}

ClaimVerdict check_event(const LessonClaim& c, const LessonRun* run) {
  std::string claim = c.absent ? "no " + c.event : c.event;
  if (c.value) claim += " at t = " + num(*c.value) + " ± " + num(c.tolerance);
  if (!run) return undecided(claim, "decided by the run");
  const auto& ev = run->summary.events;
  const auto it =
      std::find_if(ev.begin(), ev.end(), [&](const Event& e) { return c.event == to_string(e.kind); });
  if (c.absent)
    return verdict(it == ev.end(), claim,
                   it == ev.end() ? "not in the run" : "the run: at t = " + num(it->t));
  if (it == ev.end()) return verdict(false, claim, "not in the run");
  const bool on_time = !c.value || std::abs(it->t - *c.value) <= c.tolerance;
  return verdict(on_time, claim, "the run: at t = " + num(it->t));
}

/// Keys of a flattened scene JSON ("grid.dx") with their values.
void flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object())
      flatten(*it, key, out);
    else
      out.emplace_back(key, it->dump());
  }
}

bool result_neutral(const std::string& key) {
  static const char* const exact[] = {"name", "lesson", "claims", "scheme.threads", "receivers"};
  for (const char* k : exact)
    if (key == k) return true;
  return key.rfind("output.", 0) == 0 || key.rfind("units.", 0) == 0;
}

} // namespace

ClaimVerdict check_claim(const LessonClaim& c, const Scene& scene, const LessonRun* run) {
  switch (c.kind) {
  case ClaimKind::Regime: return check_regime(c, scene, run);
  case ClaimKind::Value: return check_value(c, scene, run);
  case ClaimKind::Event: return check_event(c, run);
  }
  return {};
}

std::vector<ClaimVerdict> check_claims(const Scene& scene, const LessonRun* run) {
  std::vector<ClaimVerdict> out;
  for (const LessonClaim& c : scene.claims)
    out.push_back(check_claim(c, scene, run));
  return out;
}

std::vector<std::string> changed_keys(const Scene& scene, const Scene& preset) {
  std::vector<std::pair<std::string, std::string>> a, b;
  flatten(scene_to_json(scene), "", a);
  flatten(scene_to_json(preset), "", b);
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (result_neutral(a[i].first)) continue;
    if (i >= b.size() || a[i] != b[i]) keys.push_back(a[i].first);
  }
  return keys;
}

} // namespace indentlab
