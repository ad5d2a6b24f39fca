/// @file test_sliding_sweep.cpp
/// A regime map over (U, mu) in one command (docs/sweeps.md, "Sliding with
/// friction"): the real indentlab-sweep over the axes motion.U and
/// friction.mu of the dead-loaded slider with friction, each row against a
/// single indentlab-batch run of its own scene (--set the same values), and
/// the sliding_regime column against cR, c2, c1 of the scene (cR from the
/// Rayleigh equation solved here by bisection, not by the solver's function).

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "indentlab/sweep.hpp"
#include "support/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace indentlab;

namespace {

constexpr double kKappa = 0.3; // slide_subrayleigh's material

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// cR / c1 (c1 = 1): the root in (0, c2) of the Rayleigh function
// (2 - U^2/kappa)^2 - 4 sqrt(1 - U^2) sqrt(1 - U^2/kappa), by bisection.
double rayleigh_speed_by_bisection(double kappa) {
  auto R = [kappa](double U) {
    const double m = U * U / kappa;
    return (2 - m) * (2 - m) - 4 * std::sqrt(1 - U * U) * std::sqrt(1 - m);
  };
  double lo = 1e-3 * std::sqrt(kappa), hi = std::sqrt(kappa) * (1 - 1e-12);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((R(mid) > 0) == (R(lo) > 0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::string sliding_regime_of(double U) {
  if (U < rayleigh_speed_by_bisection(kKappa)) return "sub-Rayleigh";
  if (U < 1.0) return "transonic";
  return "supersonic";
}

// U = 0.3 (below cR = 0.5074), 0.53 (cR..c2 = 0.5477), 1.5 (beyond c1),
// each at mu = 0 and 0.5: a short, coarse dead-loaded slider with friction.
constexpr const char* kSpec = R"({
  "name": "U-mu",
  "base": {"preset": "slide_subrayleigh"},
  "set": {"contact": "friction", "time.t_end": 0.4, "grid.dx": 0.04, "boundary.layer_cells": 8,
          "output.snapshot_interval": 0, "scheme.threads": 1},
  "axes": {"motion.U": [0.3, 0.53, 1.5], "friction.mu": [0.0, 0.5]}
})";

} // namespace

TEST(SlidingSweep, UMuMapRowsAreTheirSingleRuns) {
  const indentlab::testing::ScratchDir d("indentlab_sliding_sweep");
  std::ofstream(d / "spec.json") << kSpec;
  ASSERT_EQ(run(std::string(INDENTLAB_SWEEP_EXE) + " " + (d / "spec.json").string() + " --out " +
                (d / "out").string() + " --jobs 2 2> " + (d / "stderr").string()),
            0)
      << slurp(d / "stderr");
  const SweepSpec parsed = sweep_spec_from_file((d / "spec.json").string());
  const nlohmann::json common = nlohmann::json::parse(kSpec).at("set");
  const auto columns = sweep_columns(parsed);
  const auto rows = read_sweep_csv((d / "out" / "results.csv").string(), columns);
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& row : rows) {
    SCOPED_TRACE("U = " + row.values[0] + ", mu = " + row.values[1]);
    ASSERT_EQ(row.status, "ok") << row.message;
    ASSERT_TRUE(row.sliding_regime.has_value());
    EXPECT_EQ(*row.sliding_regime, sliding_regime_of(std::stod(row.values[0])));
    std::string command = std::string(INDENTLAB_BATCH_EXE) + " --preset slide_subrayleigh";
    for (const auto& [key, value] : common.items())
      command += " --set " + key + "=" + (value.is_string() ? value.get<std::string>() : value.dump());
    command += " --set motion.U=" + row.values[0] + " --set friction.mu=" + row.values[1] +
               " --quiet --summary " + (d / "single.json").string() + " > /dev/null";
    ASSERT_EQ(run(command), 0) << command;
    const auto single = nlohmann::json::parse(slurp(d / "single.json"));
    EXPECT_EQ(row.sliding_regime, single.at("sliding_regime").get<std::string>());
    EXPECT_EQ(row.regime, single.at("regime").get<std::string>());
    EXPECT_EQ(*row.steps, single.at("steps").get<long>());
    // The table's numbers have 10 significant digits.
    ASSERT_TRUE(row.load && row.contact_speed);
    EXPECT_NEAR(*row.load, single.at("load").get<double>(), 1e-9 * std::abs(*row.load));
    EXPECT_NEAR(*row.contact_speed, single.at("contact_speed").get<double>(),
                1e-9 * std::abs(*row.contact_speed));
  }
}
