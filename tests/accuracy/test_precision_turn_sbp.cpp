/// @file test_precision_turn_sbp.cpp
/// The precision rule where it turns from float to double with the SBP
/// closure, against float and double runs, on cases the model was not
/// fitted to: the parabola (the model's margin), Coulomb friction (the
/// margin) and the sliding punch (twice the steps measured). 3600 to 4800
/// steps on 1e6 to 2.6e6 cells: label slow.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "accuracy/float_runs.hpp"
#include "indentlab/accuracy.hpp"
#include "indentlab/precision_choice.hpp"

using namespace indentlab;
using namespace indentlab::float_runs;

namespace {

/// On the last rung in float, float's excess is within the promised margin;
/// on the first in double, float would miss it or the model is at or above
/// float's excess. why: what the double's reason must say.
void check_turn(const std::string& name, const std::string& why) {
  const TurnMeasured m = measure_turn(held_out_scene(name, "sbp"));
  const Turn& t = m.turn;
  ASSERT_GE(t.k_float, 0) << name;
  ASSERT_LE(t.k_double, kLadderLast) << name;
  EXPECT_NE(t.at_double.reason.find(why), std::string::npos) << t.at_double.reason;
  const double margin_float = kPromisedMargin * ladder_target(t.k_float);
  const double margin_double = kPromisedMargin * ladder_target(t.k_double);
  EXPECT_LE(m.excess_float, margin_float) << name << ": " << t.at_float.reason;
  if (m.excess_double <= margin_double) {
    EXPECT_GE(t.at_double.predicted_excess, m.excess_double) << name << ": " << t.at_double.reason;
  }
  std::printf("%-22s float at %.3e (%ld steps): excess %.2e, margin %.2e | double at %.3e (%ld steps): "
              "excess %.2e, margin %.2e, model %.2e\n",
              name.c_str(), ladder_target(t.k_float), t.at_float.steps, m.excess_float, margin_float,
              ladder_target(t.k_double), t.at_double.steps, m.excess_double, margin_double,
              t.at_double.predicted_excess);
}

} // namespace

TEST(PrecisionTurnSbp, Parabola) {
  check_turn("fig7_heldout", "above");
}

TEST(PrecisionTurnSbp, Friction) {
  check_turn("fig2_friction_heldout", "above");
}

TEST(PrecisionTurnSbp, SlidingAtTwiceTheStepsMeasured) {
  check_turn("fig2_sliding_heldout", "beyond 2 x the 1600 steps");
}
