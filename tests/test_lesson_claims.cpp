// The presets' lessons against their own runs: every claim a lesson makes
// as data (the regime, each quoted number within its tolerance, each event)
// checked against the run at the preset's own grid; the same claims broken
// on purpose (another regime, a number 5 % off, an event moved 5 % or its
// presence flipped) reported as failing; the claims' numbers quoted in the
// lesson's text; and the reader's errors on malformed claims. Built twice:
// the plane presets (quick, LessonClaims) and, with
// INDENTLAB_LESSON_CLAIMS_RZ, the r-z ones (slow: about 20 s of runs on one
// core, LessonClaimsRz); the checks of scenes alone and of the reader, the
// same in both, in the first only.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "indentlab/error.hpp"
#include "indentlab/lesson.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"

using namespace indentlab;

namespace {

/// A preset's run: its summary and its edge history (lesson.hpp's LessonRun).
struct PresetRun {
  Scene scene;
  RunSummary summary;
  std::vector<double> t, X;
  LessonRun view() const { return {summary, t, X}; }
};

PresetRun run_preset(const std::string& name) {
  PresetRun r;
  r.scene = scene_from_preset(name);
  r.scene.output.snapshot_interval = 0;
  RunOptions opt;
  opt.after_step = [&r](const Simulation& sim, const RunRecorder& rec) {
    if (sim.finished()) {
      r.t = rec.t();
      r.X = rec.edge();
    }
  };
  r.summary = run_scene(r.scene, opt);
  return r;
}

std::vector<std::string> presets_here() {
  std::vector<std::string> names;
  for (const auto& n : preset_names()) {
    const bool rz = scene_from_preset(n).geometry == Geometry::Axisymmetric;
#ifdef INDENTLAB_LESSON_CLAIMS_RZ
    if (rz) names.push_back(n);
#else
    if (!rz) names.push_back(n);
#endif
  }
  return names;
}

/// The claim broken on purpose: every way a lesson could be wrong about it.
std::vector<LessonClaim> broken(const LessonClaim& c) {
  std::vector<LessonClaim> out;
  switch (c.kind) {
  case ClaimKind::Regime:
    for (const auto& r : claim_regime_names()) {
      LessonClaim b = c;
      b.regime = r;
      const bool same = r == c.regime || (r == "transonic" && c.regime.rfind("transonic", 0) == 0) ||
                        (c.regime == "transonic" && r.rfind("transonic", 0) == 0);
      if (!same) out.push_back(b);
    }
    break;
  case ClaimKind::Event: {
    LessonClaim flipped = c;
    flipped.absent = !c.absent;
    flipped.value.reset();
    out.push_back(flipped);
    if (!c.value) break;
    [[fallthrough]];
  }
  case ClaimKind::Value:
    for (double f : {1.05, 0.95}) {
      LessonClaim b = c;
      b.value = *c.value * f;
      out.push_back(b);
    }
    break;
  }
  return out;
}

/// The shortest text of v that reads back to it ("13.8", "0.0448").
std::string shortest(double v) {
  char buf[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::stod(buf) == v) break;
  }
  return buf;
}

} // namespace

#ifdef INDENTLAB_LESSON_CLAIMS_RZ
#define PRESET_CLAIMS LessonClaimsRz
#else
#define PRESET_CLAIMS LessonClaims
#endif

TEST(PRESET_CLAIMS, EveryPresetClaimHoldsInItsRun) {
  for (const auto& name : presets_here()) {
    const PresetRun r = run_preset(name);
    ASSERT_TRUE(r.summary.complete) << name;
    ASSERT_FALSE(r.scene.claims.empty()) << name << ": a lesson without claims cannot be checked";
    const LessonRun run = r.view();
    for (const ClaimVerdict& v : check_claims(r.scene, &run)) {
      EXPECT_EQ(v.state, ClaimState::Holds) << name << ": " << v.claim << " -- " << v.found;
      std::printf("%s: %s -- %s\n", name.c_str(), v.claim.c_str(), v.found.c_str());
    }
    // A broken lesson fails: each claim, broken every way, is reported failing.
    for (const LessonClaim& c : r.scene.claims)
      for (const LessonClaim& b : broken(c)) {
        const ClaimVerdict v = check_claim(b, r.scene, &run);
        EXPECT_EQ(v.state, ClaimState::Fails)
            << name << ": the broken claim " << v.claim << " -- " << v.found;
      }
  }
}

TEST(PRESET_CLAIMS, NumbersClaimedAreTheNumbersQuoted) {
  // The text and the data say the same: every claimed number (and event
  // time) is written in the lesson as it stands in the claim, and its
  // tolerance is below 5 % of it (so that a quote 5 % off cannot pass).
  for (const auto& name : presets_here()) {
    const Scene s = scene_from_preset(name);
    for (const LessonClaim& c : s.claims) {
      if (!c.value) continue;
      EXPECT_NE(s.lesson.find(shortest(*c.value)), std::string::npos)
          << name << ": " << c.quantity << c.event << " = " << shortest(*c.value) << " is not in the lesson";
      EXPECT_LT(c.tolerance, 0.05 * std::abs(*c.value)) << name << ": " << c.quantity << c.event;
    }
  }
}

#ifndef INDENTLAB_LESSON_CLAIMS_RZ
TEST(LessonClaims, SceneDecidesTheRegimeWithoutARun) {
  // Relation (19) and alpha0 (docs/method.md 6.1) decide a constant-speed
  // smooth wedge's regime from the scene alone: Fig. 2 below V_R = 0.0467,
  // Fig. 4 above c1 tan(theta); Fig. 3 (transonic) only says transonic, the
  // half (cR..c2 or c2..c1) waits for the run.
  const auto regime_state = [](const char* preset, const char* regime) {
    Scene s = scene_from_preset(preset);
    return check_claim(LessonClaim{ClaimKind::Regime, regime, "", "", std::nullopt, 0, false}, s).state;
  };
  EXPECT_EQ(regime_state("fig2", "sub-Rayleigh"), ClaimState::Holds);
  EXPECT_EQ(regime_state("fig2", "supersonic"), ClaimState::Fails);
  EXPECT_EQ(regime_state("fig4", "supersonic"), ClaimState::Holds);
  EXPECT_EQ(regime_state("fig3", "transonic"), ClaimState::Holds);
  EXPECT_EQ(regime_state("fig3", "sub-Rayleigh"), ClaimState::Fails);
  EXPECT_EQ(regime_state("fig3", "transonic (c2..c1)"), ClaimState::Undecided);
  EXPECT_EQ(regime_state("fig6", "transonic (c2..c1)"), ClaimState::Undecided); // no closed form
  // Fig. 2 made faster than V_R: its lesson's regime no longer holds.
  Scene s = scene_from_preset("fig2");
  s.motion.V = 0.06;
  EXPECT_EQ(check_claims(s)[0].state, ClaimState::Fails);
  EXPECT_EQ(changed_keys(s, scene_from_preset("fig2")), std::vector<std::string>{"motion.V"});
  s = scene_from_preset("fig2");
  s.scheme.threads = 2;
  s.name = "fig2 (edited)";
  EXPECT_TRUE(changed_keys(s, scene_from_preset("fig2")).empty()) << "threads do not change a run";
}

TEST(LessonClaims, ReaderRefusesMalformedClaims) {
  struct Bad {
    const char* claims;
    const char* key;
  };
  const Bad bad[] = {
      {R"([{"regime": "subsonic"}])", "claims[0].regime"},
      {R"([{"quantity": "alpha", "value": 1, "tolerance": 0.1}])", "claims[0].quantity"},
      {R"([{"quantity": "contact_speed"}])", "claims[0].value"},
      {R"([{"quantity": "contact_speed", "value": 0.2}])", "claims[0].tolerance"},
      {R"([{"quantity": "contact_speed", "value": 0.2, "tolerance": 0}])", "claims[0].tolerance"},
      {R"([{"regime": "sub-Rayleigh"}, {"event": "edge_passes_cR"}])", "claims[1].event"},
      {R"([{"event": "separation", "absent": true, "value": 1, "tolerance": 0.1}])", "claims[0].value"},
      {R"([{"regime": "sub-Rayleigh", "event": "separation"}])", "claims[0]"},
      {R"([{"regime": "sub-Rayleigh", "colour": 1}])", "claims[0].colour"},
      {R"([3])", "claims[0]"},
      {R"({"regime": "sub-Rayleigh"})", "claims"},
  };
  for (const Bad& b : bad) {
    try {
      scene_from_json_text(std::string(R"({"claims": )") + b.claims + "}");
      ADD_FAILURE() << b.claims << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), b.key) << b.claims << ": " << e.what();
    }
  }
  // A good list reads back as written.
  const Scene s = scene_from_preset("fig6");
  const Scene again = scene_from_json_text(scene_to_json_text(s));
  ASSERT_EQ(again.claims.size(), s.claims.size());
  EXPECT_EQ(scene_to_json_text(again), scene_to_json_text(s));
}
#endif
