/// @file test_precision_choice.cpp
/// The choice of float or double by an accuracy target (precision_choice.hpp):
/// against the measured table (tests/data/float_excess.csv), and against the
/// float and double runs themselves on cases the table was not made from.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "indentlab/accuracy.hpp"
#include "indentlab/precision_choice.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/sweep.hpp"

#include "accuracy/float_runs.hpp"

#include "support/scratch_dir.hpp"
#include <nlohmann/json.hpp>

using namespace indentlab;
using namespace indentlab::float_runs;

namespace {

/// The scenes of the table's cases (scripts/measure_float_excess.py, CASES).
Scene table_scene(const std::string& name, const std::string& closure) {
  static const std::map<std::string, std::pair<std::string, std::vector<std::string>>> cases{
      {"fig2", {"fig2", {}}},
      {"fig4", {"fig4", {}}},
      {"fig5", {"fig5", {}}},
      {"fig6", {"fig6", {}}},
      {"unload_wedge", {"unload_wedge", {}}},
      {"fig7", {"fig7", {}}},
      {"fig7_cylinder", {"fig7", {"punch.shape=sphere", "punch.radius=1.25"}}},
      {"indent_cone", {"indent_cone", {}}},
      {"indent_sphere", {"indent_cone", {"punch.shape=sphere", "punch.radius=2"}}},
      {"fig2_friction", {"fig2", {"contact=friction", "friction.mu=0.3"}}},
      {"fig7_friction", {"fig7", {"contact=friction", "friction.mu=0.3"}}},
      {"fig2_sliding", {"fig2", {"motion.U=0.1"}}},
      {"fig7_sliding", {"fig7", {"motion.U=0.3"}}},
  };
  const auto& [preset, sets] = cases.at(name);
  Scene s = make_scene(preset, sets);
  s.scheme.surface = closure == "paper" ? SurfaceScheme::Paper : SurfaceScheme::Sbp;
  return s;
}

/// The comma-separated cells of each line of tests/data/NAME after its
/// header, the lines of ten cells only.
std::vector<std::vector<std::string>> csv_rows(const std::string& name) {
  std::ifstream in(std::string(INDENTLAB_REFERENCE_DIR) + "/" + name);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line); // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');)
      f.push_back(cell);
    if (f.size() == 10) rows.push_back(std::move(f));
  }
  return rows;
}

struct TableRow {
  std::string family, name, closure;
  double target = 0;
  long steps = 0;
  double excess = 0;
};

/// The rows of tests/data/float_excess.csv measured at an accuracy target.
std::vector<TableRow> table_rows() {
  std::vector<TableRow> rows;
  for (const auto& f : csv_rows("float_excess.csv")) {
    if (f[3].empty()) continue; // the impact rows: no target
    rows.push_back({f[0], f[1], f[2], std::stod(f[3]), std::stol(f[6]), std::stod(f[9])});
  }
  return rows;
}

} // namespace

// (a) The rule against the table it was fitted to: on each measured case and
// grid, float is chosen only where the measured excess is within a tenth of
// the target, and the model lies at or above every measured excess.
TEST(PrecisionChoice, AgreesWithTheMeasuredTable) {
  const auto rows = table_rows();
  ASSERT_GE(rows.size(), 60u);
  int floats = 0, doubles = 0;
  for (const TableRow& r : rows) {
    const Scene s = table_scene(r.name, r.closure);
    const ResolutionPlan plan = plan_resolution(s, r.target);
    const Scene planned = apply_resolution(s, plan);
    const PrecisionChoice c = choose_precision(planned, plan);
    const std::string where = r.name + " " + r.closure + " target " + std::to_string(r.target);
    ASSERT_EQ(c.steps, r.steps) << where << ": not the grid that was measured";
    EXPECT_EQ(c.family, r.family) << where;
    const FloatExcessModel* m = float_excess_model(planned);
    ASSERT_NE(m, nullptr) << where;
    EXPECT_GE(predicted_float_excess(*m, r.steps), r.excess) << where << ": the model is below a measurement";
    if (c.precision == Precision::Float) {
      ++floats;
      EXPECT_LE(r.excess, 0.1 * r.target) << where << ": float chosen where the table misses";
    } else {
      ++doubles;
    }
  }
  EXPECT_GT(floats, 40);
  EXPECT_GE(doubles, 2); // the paper closure on the finest wedge grids
}

namespace {

struct HeldOutRow {
  std::string family, name, closure;
  int k = 0;
  double target = 0, dx = 0;
  long steps = 0;
  double excess = 0;
};

/// The rows of tests/data/float_excess_heldout.csv: cases the model was not
/// fitted to, on the ladder of targets around where the rule turns.
std::vector<HeldOutRow> held_out_rows() {
  std::vector<HeldOutRow> rows;
  for (const auto& f : csv_rows("float_excess_heldout.csv"))
    rows.push_back({f[0], f[1], f[2], std::stoi(f[3]), std::stod(f[4]), std::stod(f[5]), std::stol(f[6]),
                    std::stod(f[9])});
  return rows;
}

} // namespace

// (b) The rule against measured rows it was not fitted on: each held-out
// case and closure on the ladder of targets through the rung where the rule
// turns to double. Wherever the rule takes float, the measured excess is
// within a tenth of the target; at the first rung in double, float either
// would really miss the margin there or the model is at or above the
// measured excess (the rule gave float up only where the model is
// conservative). Every plane case has rows on both sides of its turn.
TEST(PrecisionChoice, AgreesWithHeldOutMeasurements) {
  const auto rows = held_out_rows();
  ASSERT_GE(rows.size(), 60u);
  std::map<std::string, int> floats, doubles;
  std::map<std::string, std::string> family;
  int would_miss = 0;
  for (const HeldOutRow& r : rows) {
    const Scene s = held_out_scene(r.name, r.closure);
    const ResolutionPlan plan = plan_resolution(s, r.target);
    const Scene planned = apply_resolution(s, plan);
    const PrecisionChoice c = choose_precision(planned, plan);
    const std::string where = r.name + " " + r.closure + " k " + std::to_string(r.k);
    const std::string key = r.name + " " + r.closure;
    family[key] = r.family;
    ASSERT_NEAR(plan.dx, r.dx, 1e-12 * r.dx) << where << ": not the grid that was measured";
    ASSERT_LE(std::abs(c.steps - r.steps), 1) << where;
    EXPECT_EQ(c.family, r.family) << where;
    const double model = c.predicted_excess;
    if (c.precision == Precision::Float) {
      EXPECT_EQ(doubles[key], 0) << where << ": float again after double";
      ++floats[key];
      EXPECT_LE(r.excess, kPromisedMargin * r.target)
          << where << ": float chosen where float misses; " << c.reason;
    } else if (doubles[key]++ == 0) {
      const bool misses = r.excess > kPromisedMargin * r.target;
      would_miss += misses;
      if (!misses) {
        EXPECT_GE(model, r.excess) << where
                                   << ": double at the turn though the model is below float's excess";
      }
      std::printf(
          "%-22s %-5s turns at k %d (%ld steps): float's excess %.2e, margin %.2e, model %.2e (%.1f x)\n",
          r.name.c_str(), r.closure.c_str(), r.k, c.steps, r.excess, kPromisedMargin * r.target, model,
          model / r.excess);
    }
  }
  EXPECT_EQ(floats.size(), 13u);
  for (const auto& [key, n] : floats) {
    EXPECT_GE(n, 2) << key;
    // r-z turns only at twice the steps measured (16000 and more), too many cells to measure.
    if (family[key] != "axisymmetric") {
      EXPECT_GT(doubles[key], 0) << key << ": the turn is not in the measured rows";
    }
  }
  std::printf("%d turns where float would really miss\n", would_miss);
}

// The reason names the family and why; what was never measured stays in
// double, and so does a grid beyond twice the steps measured.
TEST(PrecisionChoice, ReasonsNameTheFamilyAndUnmeasuredStaysDouble) {
  for (const char* name : {"fig2", "fig7", "indent_cone", "fig2_friction", "fig2_sliding"})
    for (const double target : {1e-2, 1e-3}) {
      const Scene s = table_scene(name, "sbp");
      const ResolutionPlan plan = plan_resolution(s, target);
      const PrecisionChoice c = choose_precision(apply_resolution(s, plan), plan);
      EXPECT_EQ(c.reason.rfind(c.precision == Precision::Float ? "float: " : "double: ", 0), 0u) << c.reason;
      EXPECT_NE(c.reason.find(c.family + " family"), std::string::npos) << c.reason;
    }
  Scene power = make_scene("fig2", {"punch.shape=power"});
  ResolutionPlan plan = plan_resolution(power, 1e-2);
  PrecisionChoice c = choose_precision(power, plan);
  EXPECT_EQ(c.precision, Precision::Double);
  EXPECT_NE(c.reason.find("not measured"), std::string::npos) << c.reason;
  EXPECT_EQ(precision_family(make_scene("impact_wedge", {})), "impact");
  EXPECT_EQ(float_excess_model(make_scene("impact_wedge", {})), nullptr);
  // The finest target on the SBP wedge is beyond the steps measured: said so.
  plan = plan_resolution(table_scene("fig2", "sbp"), 1e-4);
  c = choose_precision(table_scene("fig2", "sbp"), plan);
  EXPECT_NE(c.reason.find("extrapolated"), std::string::npos) << c.reason;
  // The cone at 1e-4: 40000 steps, ten times the 4000 measured: double.
  plan = plan_resolution(table_scene("indent_cone", "sbp"), 1e-4);
  c = choose_precision(table_scene("indent_cone", "sbp"), plan);
  EXPECT_EQ(c.precision, Precision::Double);
  EXPECT_NE(c.reason.find("beyond 2 x the 4000 steps"), std::string::npos) << c.reason;
}

// The steps the rule weighs are the steps the run takes: the plan's count
// against Simulation's, on the plans of several families and targets, and
// on grids where t_end / (courant dx) lies a hair above or below an integer
// (the quotient's rounding: Scene::steps() takes a hair off before ceil).
TEST(PrecisionChoice, PlannedStepsAreTheSimulationsSteps) {
  for (const char* name : {"fig2", "fig7", "indent_cone", "fig2_friction", "fig2_sliding"})
    for (const double target : {4e-3, 1e-3}) {
      const Scene s = table_scene(name, "sbp");
      const ResolutionPlan plan = plan_resolution(s, target);
      const Scene planned = apply_resolution(s, plan);
      const long steps = Simulation(planned).steps();
      EXPECT_EQ(planned_steps(s, plan.dx), steps) << name << " at " << target;
      EXPECT_EQ(choose_precision(planned, plan).steps, steps) << name << " at " << target;
    }
  // fig2 at d/25 and courant 0.5: t_end = 50 courant dx (1 + offset), the
  // quotient 50 (1 + offset): within the hair (1e-9) of 50 it is 50 steps,
  // beyond it above 51.
  const std::pair<double, long> offsets[] = {{-1e-10, 50}, {-1e-13, 50}, {0.0, 50}, {1e-13, 50}, {1e-10, 51}};
  for (const auto& [offset, expected] : offsets) {
    Scene s = make_scene("fig2", {"grid.dx=0.04", "grid.courant=0.5", "boundary.layer_cells=12"});
    s.time.t_end = 50 * 0.5 * 0.04 * (1 + offset);
    const long steps = Simulation(s).steps();
    EXPECT_EQ(steps, expected) << "offset " << offset;
    EXPECT_EQ(planned_steps(s, s.grid.dx), steps) << "offset " << offset;
  }
}

// (b) The independent check: where the rule chooses float, the float run and
// the double run on the same grid differ in alpha by at most a tenth of the
// target. Cases and parameters outside the table.
TEST(PrecisionChoice, WhereFloatIsChosenItStaysWithinTheMargin) {
  int checked = 0;
  for (const FreshCase& fc : fresh_cases())
    for (const double target : {4e-3, 2e-3}) {
      const Scene s = make_scene(fc.preset, fc.sets);
      const ResolutionPlan plan = plan_resolution(s, target);
      const Scene planned = apply_resolution(s, plan);
      const PrecisionChoice c = choose_precision(planned, plan);
      if (c.precision != Precision::Float) continue;
      const double e = float_excess(planned);
      EXPECT_LE(e, 0.1 * target) << fc.what << " at " << target << ": " << c.reason;
      std::printf("%-15s target %.0e steps %5ld: measured %.2e, modelled %.2e, margin %.0e\n", fc.what,
                  target, c.steps, e, c.predicted_excess, c.margin);
      ++checked;
    }
  EXPECT_EQ(checked, 16);
}

namespace {

/// The paper closure on a wedge at 5e-4: float's excess measured 2.0e-4
/// (tests/data/float_excess.csv), above a tenth of the target.
Scene boundary_scene() {
  return make_scene("fig2",
                    {"scheme.surface=paper", "material.kappa=0.27", "punch.tan_theta=0.15", "motion.V=0.05"});
}

} // namespace

// (b) Near the boundary: the paper closure at a fine target must run in
// double, and float there would indeed miss the margin.
TEST(PrecisionChoice, NearTheBoundaryItChoosesDoubleAndFloatWouldMiss) {
  const double target = 5e-4;
  const Scene s = boundary_scene();
  const ResolutionPlan plan = plan_resolution(s, target);
  const Scene planned = apply_resolution(s, plan);
  const PrecisionChoice c = choose_precision(planned, plan);
  EXPECT_EQ(c.precision, Precision::Double) << c.reason;
  const double e = float_excess(planned);
  std::printf("paper closure at %.0e, %ld steps: float's excess %.2e, margin %.0e, modelled %.2e\n", target,
              c.steps, e, c.margin, c.predicted_excess);
  EXPECT_GT(e, 0.1 * target);
}

// (c) The check catches a broken rule: with the margin ten times looser (the
// whole target) the rule takes float at the boundary case, and the measured
// excess there is outside the real margin: the check above would fail.
TEST(PrecisionChoice, ARuleTenTimesLooserIsCaughtByTheCheck) {
  const double target = 5e-4;
  const Scene s = boundary_scene();
  const ResolutionPlan plan = plan_resolution(s, target);
  const Scene planned = apply_resolution(s, plan);
  const PrecisionChoice loose = choose_precision(planned, plan, 1.0);
  ASSERT_EQ(loose.precision, Precision::Float) << loose.reason;
  EXPECT_GT(float_excess(planned), 0.1 * target);
}

// A sweep with an accuracy target chooses per case, and says so in the case's
// note; a sweep that fixes scheme.precision keeps it.
TEST(PrecisionChoice, SweepCasesChooseUnlessTheSpecFixesThePrecision) {
  const char* chosen = R"({"base": {"preset": "fig2"}, "axes": {"motion.V": [0.02, 0.04]},
                           "accuracy": 0.002})";
  const SweepSpec spec = sweep_spec_from_json_text(chosen);
  EXPECT_FALSE(sweep_sets_precision(spec));
  for (long k = 0; k < spec.case_count(); ++k) {
    const SweepCase c = sweep_case(spec, k);
    ASSERT_EQ(c.refusal, "");
    EXPECT_EQ(c.scene.scheme.precision, Precision::Float) << c.note;
    EXPECT_NE(c.note.find("float: float's modelled extra error"), std::string::npos) << c.note;
  }
  const char* fixed = R"({"base": {"preset": "fig2"}, "set": {"scheme.precision": "double"},
                          "axes": {"motion.V": [0.02, 0.04]}, "accuracy": 0.002})";
  const SweepSpec kept = sweep_spec_from_json_text(fixed);
  EXPECT_TRUE(sweep_sets_precision(kept));
  EXPECT_EQ(sweep_case(kept, 0).scene.scheme.precision, Precision::Double);
  EXPECT_EQ(sweep_case(kept, 0).note.find("float"), std::string::npos);
}

namespace {

/// indentlab-batch ARGS --summary FILE --quiet: the summary and the exit code.
nlohmann::json batch_summary(const std::string& args, int* code = nullptr) {
  const std::string path =
      (indentlab::testing::scratch_dir_for_test("indentlab_precision_choice") / "summary.json").string();
  std::remove(path.c_str());
  const int status = std::system(
      (std::string(INDENTLAB_BATCH_EXE) + " " + args + " --summary " + path + " --quiet").c_str());
  if (code) *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(path);
  if (!in) return nullptr;
  return nlohmann::json::parse(in);
}

} // namespace

// indentlab-batch --accuracy: the precision chosen and why in the summary;
// --precision and --set scheme.precision win; without --accuracy no key.
TEST(PrecisionChoice, BatchSaysWhichPrecisionAndWhy) {
  const std::string base = "--preset fig2 --set output.snapshot_interval=0 --set scheme.threads=1";
  nlohmann::json j = batch_summary(base + " --accuracy 4e-3");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["precision"], "float");
  EXPECT_EQ(j["precision_choice"].get<std::string>().rfind("float: ", 0), 0u) << j["precision_choice"];
  j = batch_summary(base + " --set scheme.surface=paper --accuracy 5e-4");
  EXPECT_EQ(j["precision"], "double");
  EXPECT_NE(j["precision_choice"].get<std::string>().find("above"), std::string::npos)
      << j["precision_choice"];
  j = batch_summary(base + " --accuracy 4e-3 --precision double");
  EXPECT_EQ(j["precision"], "double");
  EXPECT_EQ(j["precision_choice"], "double: given on the command line");
  j = batch_summary(base + " --set scheme.precision=double --accuracy 4e-3");
  EXPECT_EQ(j["precision"], "double");
  j = batch_summary(base + " --precision float --set grid.dx=0.02");
  EXPECT_EQ(j["precision"], "float");
  EXPECT_FALSE(j.contains("precision_choice"));
  int code = 0;
  EXPECT_TRUE(batch_summary(base + " --precision half", &code).is_null());
  EXPECT_EQ(code, 2);
}
