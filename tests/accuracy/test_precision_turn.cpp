/// @file test_precision_turn.cpp
/// The precision rule where it turns from float to double, against float and
/// double runs: the paper closure (the wedge, the adhesive and accelerated
/// wedges, the parabola, the cylinder), on cases the model was not fitted
/// to. Its float excess reaches the margin within a few rungs of the turn,
/// so these are the checks a looser rule fails.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "accuracy/float_runs.hpp"
#include "accuracy/turn_check.hpp"
#include "indentlab/accuracy.hpp"
#include "indentlab/precision_choice.hpp"

using namespace indentlab;
using namespace indentlab::float_runs;

// On the last rung in float, float's measured excess is within a tenth of
// the target; on the first in double, float would miss the margin there or
// the model is at or above the measured excess.
TEST(PrecisionTurn, PaperClosureOnBothSidesOfTheTurn) {
  for (const char* name : {"fig2_heldout", "fig5", "fig6", "fig7_heldout", "cylinder_heldout"})
    check_turn(name, "paper", "above");
}

// The check catches a rule twice as loose (float up to a fifth of the target;
// for this family the same as its C halved): on the held-out cylinder with
// the paper closure that rule takes float on a rung where float's measured
// excess is above a tenth of the target.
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
