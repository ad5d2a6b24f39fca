#pragma once
/// @file turn_check.hpp
/// The check of the precision rule where it turns from float to double,
/// shared by test_precision_turn.cpp and test_precision_turn_sbp.cpp.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "accuracy/float_runs.hpp"

namespace indentlab::float_runs {

/// Runs float and double on both sides of the turn of the held-out case
/// (name, closure) and checks: on the last rung in float, float's excess is
/// within the promised margin; on the first in double, float would miss it
/// or the model is at or above float's excess. why: what the double's reason
/// must say ("above" for the margin, "beyond ..." for the steps measured).
inline void check_turn(const std::string& name, const std::string& closure, const std::string& why) {
  const TurnMeasured m = measure_turn(held_out_scene(name, closure));
  const Turn& t = m.turn;
  ASSERT_GE(t.k_float, 0) << name;
  ASSERT_LE(t.k_double, kLadderLast) << name;
  EXPECT_NE(t.at_double.reason.find(why), std::string::npos) << t.at_double.reason;
  const double margin_float = kPromisedMargin * ladder_target(t.k_float);
  const double margin_double = kPromisedMargin * ladder_target(t.k_double);
  EXPECT_LE(m.excess_float, margin_float) << name << " " << closure << ": " << t.at_float.reason;
  if (m.excess_double <= margin_double) {
    EXPECT_GE(t.at_double.predicted_excess, m.excess_double)
        << name << " " << closure << ": " << t.at_double.reason;
  }
  std::printf("%-22s %-5s float at %.3e (%ld steps): excess %.2e, margin %.2e | double at %.3e (%ld steps): "
              "excess %.2e, margin %.2e, model %.2e\n",
              name.c_str(), closure.c_str(), ladder_target(t.k_float), t.at_float.steps, m.excess_float,
              margin_float, ladder_target(t.k_double), t.at_double.steps, m.excess_double, margin_double,
              t.at_double.predicted_excess);
}

} // namespace indentlab::float_runs
