/// @file test_precision_turn.cpp
/// The precision rule where it turns from float to double, against float and
/// double runs: the paper closure (the wedge, the adhesive and accelerated
/// wedges, the parabola, the cylinder), on cases the model was not fitted
/// to. Its float excess reaches the margin within a few rungs of the turn,
/// so these are the checks a looser rule fails.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "accuracy/float_runs.hpp"
#include "indentlab/accuracy.hpp"
#include "indentlab/precision_choice.hpp"

using namespace indentlab;
using namespace indentlab::float_runs;

namespace {

struct TurnCase {
  const char* name; ///< held_out_scene's name
  const char* closure;
};

const std::vector<TurnCase>& paper_cases() {
  static const std::vector<TurnCase> cases{{"fig2_heldout", "paper"},
                                           {"fig5", "paper"},
                                           {"fig6", "paper"},
                                           {"fig7_heldout", "paper"},
                                           {"cylinder_heldout", "paper"}};
  return cases;
}

} // namespace

// On the last rung in float, float's measured excess is within a tenth of
// the target; on the first in double, float would miss the margin there or
// the model is at or above the measured excess.
TEST(PrecisionTurn, PaperClosureOnBothSidesOfTheTurn) {
  for (const TurnCase& tc : paper_cases()) {
    const TurnMeasured m = measure_turn(held_out_scene(tc.name, tc.closure));
    const Turn& t = m.turn;
    ASSERT_GE(t.k_float, 0) << tc.name;
    ASSERT_LE(t.k_double, kLadderLast) << tc.name;
    EXPECT_NE(t.at_double.reason.find("above"), std::string::npos) << t.at_double.reason;
    EXPECT_LE(m.excess_float, kPromisedMargin * ladder_target(t.k_float)) << tc.name << ": " << t.at_float.reason;
    if (m.excess_double <= kPromisedMargin * ladder_target(t.k_double)) {
      EXPECT_GE(t.at_double.predicted_excess, m.excess_double) << tc.name << ": " << t.at_double.reason;
    }
    std::printf("%-17s float at %.3e (%ld steps): excess %.2e, margin %.2e | double at %.3e (%ld steps): "
                "excess %.2e, margin %.2e, model %.2e\n",
                tc.name, ladder_target(t.k_float), t.at_float.steps, m.excess_float, t.at_float.margin,
                ladder_target(t.k_double), t.at_double.steps, m.excess_double, t.at_double.margin,
                t.at_double.predicted_excess);
  }
}

// The check catches a rule twice as loose (float up to a fifth of the target,
// or, the same, one family's C halved): on the held-out cylinder with the
// paper closure that rule takes float on a rung where float's measured excess
// is above a tenth of the target.
TEST(PrecisionTurn, ARuleTwiceAsLooseTakesFloatWhereFloatMisses) {
  const Scene s = held_out_scene("cylinder_heldout", "paper");
  const Turn loose = find_turn(s, 2 * kPromisedMargin);
  const Turn rule = find_turn(s);
  ASSERT_GT(loose.k_float, rule.k_float);
  const double target = ladder_target(loose.k_float);
  const double e = float_excess(loose.planned_float);
  std::printf("twice as loose: float at %.3e (%ld steps), excess %.2e against the margin %.2e\n", target,
              loose.at_float.steps, e, kPromisedMargin * target);
  EXPECT_GT(e, kPromisedMargin * target);
}
