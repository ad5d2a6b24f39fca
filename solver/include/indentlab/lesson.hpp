#pragma once
/// @file lesson.hpp
/// A lesson's claims (lesson_claim.hpp) checked against a scene and its run
/// (docs/lessons.md): a regime against the run's edge speed and cR, c2, c1;
/// a quoted number against the run's figure within its tolerance; an event
/// against the run's events. Without a run only what the scene decides is
/// decided: a regime the analytic references predict (diagnostics.hpp's
/// predicted_regime: relation (19) and alpha0 for the wedge, (P) for the
/// parabola) and the reference speed itself. No Qt; the GUI's lesson panel
/// and the lesson test use the same verdicts.

#include <string>
#include <vector>

#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"

namespace indentlab {

enum class ClaimState { Holds, Fails, Undecided };

struct ClaimVerdict {
  ClaimState state = ClaimState::Undecided;
  std::string claim; ///< the claim in words ("alpha/c1 = 0.7265 ± 0.0005")
  std::string found; ///< what the scene or the run gives, or why it is undecided
};

/// What a claim is checked against: the run's summary and its edge history
/// (time and sub-grid X of every recorded step, RunRecorder::t and edge).
struct LessonRun {
  const RunSummary& summary;
  const std::vector<double>& t;
  const std::vector<double>& X;
};

/// The verdict on one claim for `scene` (the scene the run, if any, ran).
ClaimVerdict check_claim(const LessonClaim& claim, const Scene& scene, const LessonRun* run = nullptr);
/// The verdicts on scene.claims, in order.
std::vector<ClaimVerdict> check_claims(const Scene& scene, const LessonRun* run = nullptr);

/// The dotted keys whose values differ between `scene` and `preset` (the
/// preset it was made from), in schema order; keys that do not change a
/// run's results are left out (name, lesson, claims, scheme.threads,
/// output.*, units.*, receivers). Empty: the preset's lesson applies.
std::vector<std::string> changed_keys(const Scene& scene, const Scene& preset);

} // namespace indentlab
