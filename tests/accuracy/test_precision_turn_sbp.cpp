/// @file test_precision_turn_sbp.cpp
/// The precision rule where it turns from float to double with the SBP
/// closure, against float and double runs, on cases the model was not
/// fitted to: the parabola and Coulomb friction (where the model reaches the
/// margin) and the sliding punch (where the steps pass twice those
/// measured). 3000 to 4800 steps on up to 2.6 million cells: label slow.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "accuracy/float_runs.hpp"
#include "accuracy/turn_check.hpp"
#include "indentlab/accuracy.hpp"
#include "indentlab/precision_choice.hpp"

using namespace indentlab;
using namespace indentlab::float_runs;

TEST(PrecisionTurnSbp, Parabola) {
  check_turn("fig7_heldout", "sbp", "above");
}

TEST(PrecisionTurnSbp, Friction) {
  check_turn("fig2_friction_heldout", "sbp", "above");
}

TEST(PrecisionTurnSbp, SlidingAtTwiceTheStepsMeasured) {
  check_turn("fig2_sliding_heldout", "sbp", "beyond 2 x the 1600 steps");
}
