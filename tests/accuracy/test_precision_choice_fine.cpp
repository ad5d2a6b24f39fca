/// @file test_precision_choice_fine.cpp
/// The independent check of the precision rule at a finer target, where the
/// margin is tighter: the plane cases outside the measured table at
/// accuracy 5e-4 (1200 to 1600 steps), float and double on the same grid.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "accuracy/float_runs.hpp"
#include "indentlab/accuracy.hpp"
#include "indentlab/precision_choice.hpp"

using namespace indentlab;
using namespace indentlab::float_runs;

TEST(PrecisionChoiceFine, WhereFloatIsChosenAt5e4ItStaysWithinTheMargin) {
  const double target = 5e-4;
  int checked = 0;
  for (const FreshCase& fc : fresh_cases()) {
    const Scene s = make_scene(fc.preset, fc.sets);
    if (s.geometry == Geometry::Axisymmetric) continue; // 10 to 20 times the cells: the quick test's grids
    const ResolutionPlan plan = plan_resolution(s, target);
    const Scene planned = apply_resolution(s, plan);
    const PrecisionChoice c = choose_precision(planned, plan);
    ASSERT_EQ(c.precision, Precision::Float) << fc.what << ": " << c.reason;
    const double e = float_excess(planned);
    EXPECT_LE(e, 0.1 * target) << fc.what << ": " << c.reason;
    std::printf("%-15s target %.0e steps %5ld: measured %.2e, modelled %.2e, margin %.0e\n", fc.what, target,
                c.steps, e, c.predicted_excess, c.margin);
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}
