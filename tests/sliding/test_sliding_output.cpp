/// @file test_sliding_output.cpp
/// The sliding punch's outputs (docs/sliding.md): the run file's
/// /sliding/x_p, X_left, X_right at the rows of the step series, x_p = U t
/// (the prescribed motion), the contact about the punch and inside the
/// geometric one; the grid's x over the whole width; the summary's sliding
/// keys and regime (U against cR, c2, c1). A run that does not slide has
/// neither the group nor the keys.

#include <gtest/gtest.h>

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "indentlab/analytic.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/sweep.hpp"
#include "support/scratch_dir.hpp"

using namespace indentlab;

namespace {

std::vector<double> read_doubles(hid_t f, const char* path) {
  std::vector<double> out;
  if (H5Lexists(f, path, H5P_DEFAULT) <= 0) return out;
  const hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  out.resize(static_cast<size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(d);
  return out;
}

Scene sliding_scene(double U) {
  Scene s;
  s.punch.shape = PunchShape::Parabola;
  s.punch.b = 0.4;
  s.motion.kind = MotionKind::Acceleration;
  s.motion.a = 0.08;
  s.motion.U = U;
  s.grid.dx = 0.04;
  s.grid.width = 1.2;
  s.grid.depth = 1.0;
  s.boundary.layer_cells = 8;
  s.time.t_end = 0.6;
  s.scheme.threads = 1;
  return s;
}

std::string temp_path(const std::string& name) {
  return (indentlab::testing::scratch_dir_for_test("indentlab_sliding") / (name + ".h5")).string();
}

} // namespace

TEST(SlidingOutput, SeriesAndSummary) {
  const double U = 0.3;
  const Scene s = sliding_scene(U);
  RunOptions o;
  o.output = temp_path("series");
  const RunSummary r = run_scene(s, o);
  const hid_t f = H5Fopen(o.output.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const auto t = read_doubles(f, "/series/t"), xp = read_doubles(f, "/sliding/x_p"),
             left = read_doubles(f, "/sliding/X_left"), right = read_doubles(f, "/sliding/X_right"),
             half = read_doubles(f, "/series/X_subgrid"), x = read_doubles(f, "/grid/x");
  H5Fclose(f);
  std::filesystem::remove(o.output);
  ASSERT_EQ(xp.size(), t.size());
  ASSERT_EQ(left.size(), t.size());
  ASSERT_EQ(right.size(), t.size());
  ASSERT_EQ(x.size(), static_cast<size_t>(2 * 31 - 1));
  EXPECT_DOUBLE_EQ(x.front(), -1.2);
  EXPECT_DOUBLE_EQ(x[30], 0.0);
  EXPECT_DOUBLE_EQ(x.back(), 1.2);
  int touching = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_DOUBLE_EQ(xp[k], U * t[k]);
    if (half[k] < 0) continue; // no contact yet
    ++touching;
    // The contact holds the punch's axis and lies inside the geometric
    // contact h(x - x_p) <= p (plus a cell: the sub-grid fit's reach).
    const double p = 0.5 * 0.08 * t[k] * t[k], X0 = std::sqrt(p / 0.4);
    EXPECT_LE(left[k], xp[k] + s.grid.dx);
    EXPECT_GE(right[k], xp[k] - s.grid.dx);
    EXPECT_GE(left[k], xp[k] - X0 - s.grid.dx);
    EXPECT_LE(right[k], xp[k] + X0 + s.grid.dx);
    EXPECT_NEAR(half[k], 0.5 * (right[k] - left[k]), 1e-15);
  }
  EXPECT_GT(touching, static_cast<int>(t.size()) / 2);
  const nlohmann::json j = summary_to_json(r);
  EXPECT_DOUBLE_EQ(j.at("sliding_speed").get<double>(), U);
  EXPECT_EQ(j.at("sliding_regime").get<std::string>(), "sub-Rayleigh");
  EXPECT_DOUBLE_EQ(j.at("punch_position").get<double>(), U * 0.6);
  EXPECT_TRUE(j.at("contact_speed_reference").is_null()); // no reference for a sliding punch
  EXPECT_LT(std::abs(j.at("energy_balance_error").get<double>()), 1e-12);
}

// With friction the budget's identity holds with the shear's share:
// elastic + absorbed + contact_loss + friction_loss = punch_work (docs/sliding.md),
// so the summary's balance is round-off, and the shear took a share of the work.
TEST(SlidingOutput, FrictionBalanceHoldsWithTheShearsShare) {
  Scene s = sliding_scene(0.3);
  s.contact = ContactKind::Friction;
  s.friction.mu = 0.3;
  const RunSummary r = run_scene(s, RunOptions{});
  ASSERT_TRUE(r.energy_balance_error.has_value());
  EXPECT_LT(std::abs(*r.energy_balance_error), 1e-12);
  Simulation sim(s);
  while (!sim.finished())
    sim.step();
  const Simulation::EnergyBudget b = sim.energy_budget();
  EXPECT_GT(b.friction_loss / b.punch_work, 0.01) << "the shear's share of the punch's work";
}

TEST(SlidingOutput, RegimeOfTheSlidingSpeed) {
  const double kappa = 0.3, cR = analytic::rayleigh_speed(kappa), c2 = std::sqrt(kappa);
  const struct {
    double U;
    const char* detail;
  } cases[] = {{0.9 * cR, "sub-Rayleigh"},
               {0.5 * (cR + c2), "transonic (cR..c2)"},
               {0.5 * (c2 + 1.0), "transonic (c2..c1)"},
               {1.2, "supersonic"}};
  for (const auto& c : cases) {
    Scene s = sliding_scene(c.U);
    s.time.t_end = 0.1;
    s.grid.width = 1.2 + c.U * 0.1;
    const RunSummary r = run_scene(s, RunOptions{});
    EXPECT_EQ(r.sliding_regime_detail, c.detail) << "U = " << c.U;
  }
}

TEST(SlidingOutput, NotSlidingHasNeither) {
  Scene s = sliding_scene(0.0);
  s.motion.U.reset();
  RunOptions o;
  o.output = temp_path("still");
  const RunSummary r = run_scene(s, o);
  const hid_t f = H5Fopen(o.output.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_LE(H5Lexists(f, "/sliding", H5P_DEFAULT), 0);
  H5Fclose(f);
  std::filesystem::remove(o.output);
  const nlohmann::json j = summary_to_json(r);
  EXPECT_FALSE(j.contains("sliding_speed"));
  EXPECT_FALSE(j.contains("punch_position"));
}

// A sweep over U: the table gains sliding_regime after regime (U against
// cR, c2, c1), written and read back; a sweep that does not slide has no
// such column.
TEST(SlidingOutput, SweepTableHasTheSlidingRegime) {
  const SweepSpec spec = sweep_spec_from_json_text(R"({
    "set": {"punch.shape": "parabola", "motion.kind": "acceleration", "motion.a": 0.08,
            "grid.dx": 0.04, "grid.width": 1.5, "grid.depth": 1.0, "boundary.layer_cells": 8,
            "time.t_end": 0.3},
    "axes": {"motion.U": [0.3, 0.53, 0.8, 1.5]}})");
  ASSERT_TRUE(sweep_slides(spec));
  const auto columns = sweep_columns(spec);
  const auto at = std::find(columns.begin(), columns.end(), "regime");
  ASSERT_NE(at, columns.end());
  EXPECT_EQ(*(at + 1), "sliding_regime");
  std::vector<SweepRow> rows;
  for (long k = 0; k < spec.case_count(); ++k) {
    const auto r = run_sweep_case(spec, sweep_case(spec, k), nullptr);
    ASSERT_TRUE(r.has_value());
    rows.push_back(*r);
  }
  const char* expected[] = {"sub-Rayleigh", "transonic", "transonic", "supersonic"};
  for (size_t k = 0; k < rows.size(); ++k) {
    ASSERT_TRUE(rows[k].sliding_regime.has_value());
    EXPECT_EQ(*rows[k].sliding_regime, expected[k]) << rows[k].message;
  }
  const std::string path = temp_path("sweep") + ".csv";
  write_sweep_csv(path, columns, rows);
  const auto back = read_sweep_csv(path, columns);
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(back[k].sliding_regime, rows[k].sliding_regime);
    EXPECT_EQ(back[k].regime, rows[k].regime);
    ASSERT_TRUE(back[k].load && rows[k].load);
    EXPECT_NEAR(*back[k].load, *rows[k].load, 1e-9 * *rows[k].load); // written to 10 digits
  }
  const SweepSpec still = sweep_spec_from_json_text(R"({"axes": {"motion.V": [0.01, 0.02]}})");
  EXPECT_FALSE(sweep_slides(still));
  const auto plain = sweep_columns(still);
  EXPECT_EQ(std::find(plain.begin(), plain.end(), "sliding_regime"), plain.end());
}
