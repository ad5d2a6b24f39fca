/// @file test_row_kernels.cpp
/// Every CPU version of the interior row kernels this machine runs
/// (indentlab/row_kernel.hpp) against the portable one, bit for bit: every
/// preset, both precisions (the presets cover both geometries, with and
/// without the damping layer), on a coarse grid for a hundred and fifty
/// steps. The reference is the portable version, which has no vectors wider
/// than SSE2; the versions repeat the scalar operations in their order, so
/// equal bits are what they must give. And the override INDENTLAB_ROW_KERNEL:
/// a value naming no version, or one the CPU lacks, refused with the variable,
/// the value and the versions the CPU has.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "indentlab/error.hpp"
#include "indentlab/row_kernel.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/testing/row_kernel_access.hpp"
#include "support/scratch_dir.hpp"

using namespace indentlab;

namespace {

constexpr int kSteps = 150;

// What a run leaves that the kernels produce: the displacement fields, the
// surface state, the load and the edge.
struct RunResult {
  std::vector<double> u, v, sigma_yy, surface_v;
  double load = 0, edge = 0;
  int active_columns = 0, active_rows = 0;
};

// The preset on a grid twice as coarse (its damping layer as thick), one
// thread, at most kSteps steps.
Scene coarse_preset(const std::string& name, Precision precision) {
  Scene s = scene_from_preset(name);
  s.scheme.precision = precision;
  s.scheme.threads = 1;
  s.grid.dx *= 2;
  s.boundary.layer_cells /= 2;
  s.time.t_end = std::min(s.time.t_end, kSteps * s.grid.courant * s.grid.dx);
  return s;
}

RunResult run(const Scene& s, RowKernel k) {
  indentlab::testing::use_row_kernel(k);
  Simulation sim(s);
  while (!sim.finished())
    sim.step();
  RunResult r;
  sim.compute_field(FieldKind::U, r.u);
  sim.compute_field(FieldKind::V, r.v);
  r.sigma_yy = sim.surface().sigma_yy;
  r.surface_v = sim.surface().v;
  r.load = sim.load();
  r.edge = sim.edge_subgrid();
  r.active_columns = sim.active_columns();
  r.active_rows = sim.active_rows();
  return r;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

class RowKernelVersions : public ::testing::TestWithParam<Precision> {
protected:
  void TearDown() override { indentlab::testing::use_row_kernel(supported_row_kernels().back()); }
};

} // namespace

TEST_P(RowKernelVersions, EveryVersionGivesThePortableBits) {
  const std::vector<RowKernel> versions = supported_row_kernels();
  ASSERT_EQ(versions.front(), RowKernel::portable);
  int compared = 0;
  for (const std::string& name : preset_names()) {
    const Scene s = coarse_preset(name, GetParam());
    const RunResult ref = run(s, RowKernel::portable);
    // The run moved: the comparison is not between two states at rest.
    ASSERT_TRUE(std::any_of(ref.v.begin(), ref.v.end(), [](double x) { return x != 0; })) << name;
    for (std::size_t k = 1; k < versions.size(); ++k) {
      const RunResult r = run(s, versions[k]);
      const std::string what = name + " " + std::string(to_string(versions[k]));
      EXPECT_TRUE(same_bits(r.u, ref.u)) << what << ": u";
      EXPECT_TRUE(same_bits(r.v, ref.v)) << what << ": v";
      EXPECT_TRUE(same_bits(r.sigma_yy, ref.sigma_yy)) << what << ": sigma_yy";
      EXPECT_TRUE(same_bits(r.surface_v, ref.surface_v)) << what << ": surface v";
      EXPECT_TRUE(same_bits(r.load, ref.load)) << what << ": load";
      EXPECT_TRUE(same_bits(r.edge, ref.edge)) << what << ": edge";
      EXPECT_EQ(r.active_columns, ref.active_columns) << what;
      EXPECT_EQ(r.active_rows, ref.active_rows) << what;
      ++compared;
    }
  }
  // Every preset was compared for every version beyond the portable one.
  EXPECT_EQ(compared, static_cast<int>(preset_names().size() * (versions.size() - 1)));
  std::cout << "compared " << compared << " runs: versions";
  for (RowKernel k : versions)
    std::cout << " " << to_string(k);
  std::cout << "\n";
}

INSTANTIATE_TEST_SUITE_P(Precisions, RowKernelVersions,
                         ::testing::Values(Precision::Double, Precision::Float),
                         [](const auto& param_info) { return std::string(to_string(param_info.param)); });

// With no override the widest version runs; a named one runs when supported.
TEST(RowKernelChoice, DefaultIsTheWidestAndANamedOneIsTaken) {
  const std::vector<RowKernel> three{RowKernel::portable, RowKernel::avx2, RowKernel::avx512};
  EXPECT_EQ(choose_row_kernel("", three), RowKernel::avx512);
  EXPECT_EQ(choose_row_kernel("", {RowKernel::portable, RowKernel::avx2}), RowKernel::avx2);
  EXPECT_EQ(choose_row_kernel("", {RowKernel::portable}), RowKernel::portable);
  for (RowKernel k : three)
    EXPECT_EQ(choose_row_kernel(to_string(k), three), k);
}

// A version the CPU lacks: refused, naming the variable, the value and what the CPU runs.
TEST(RowKernelChoice, RefusesAVersionTheCpuLacks) {
  try {
    choose_row_kernel("avx512", {RowKernel::portable, RowKernel::avx2});
    FAIL() << "avx512 accepted on a CPU without it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "INDENTLAB_ROW_KERNEL");
    EXPECT_STREQ(e.what(), "INDENTLAB_ROW_KERNEL = avx512: this CPU (or build) does not run that "
                           "version; it runs portable, avx2");
  }
  EXPECT_THROW(choose_row_kernel("avx2", {RowKernel::portable}), InputError);
}

// A value naming no version: refused with the names allowed.
TEST(RowKernelChoice, RefusesAnUnknownName) {
  try {
    choose_row_kernel("sse4", {RowKernel::portable});
    FAIL() << "sse4 accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "INDENTLAB_ROW_KERNEL = sse4: not a row-kernel version (portable, avx2 or "
                           "avx512); this CPU runs portable");
  }
}

// The override as a program sees it: the batch runner takes each supported
// version and refuses a bad value with exit code 2 and the message on stderr.
TEST(RowKernelChoice, BatchRunnerTakesTheVariable) {
  const indentlab::testing::ScratchDir dir("indentlab_row_kernel");
  const auto batch = [&](const std::string& value) {
    const std::string cmd = "INDENTLAB_ROW_KERNEL=" + value + " " + INDENTLAB_BATCH_EXE +
                            " --preset fig2 --set time.t_end=0.05 --quiet 2> " + (dir / "err").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  for (RowKernel k : supported_row_kernels())
    EXPECT_EQ(batch(std::string(to_string(k))), 0) << to_string(k);
  EXPECT_EQ(batch("sse4"), 2);
  std::ifstream in(dir / "err");
  std::stringstream err;
  err << in.rdbuf();
  EXPECT_NE(err.str().find("INDENTLAB_ROW_KERNEL = sse4: not a row-kernel version"), std::string::npos)
      << err.str();
}
