// Cost that grows with the work, not the grid: the field
// arrays are not initialised up front, so the memory a run touches follows
// the active region (the cells a wave can have reached). Observed
// independently of the solver: the process's resident memory, from the
// kernel's page accounting (/proc/self/statm), against the arrays' size.

#include <gtest/gtest.h>

#include <cstdio>
#include <unistd.h>

#include "indentlab/simulation.hpp"

using namespace indentlab;

namespace {

// Resident memory of this process (bytes); -1 when /proc is not there.
double resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return -1;
  long size = 0, resident = 0;
  const int n = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  return n == 2 ? static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) : -1;
}

Scene big_scene(bool active_region) {
  Scene s;
  s.grid.dx = 0.001;
  s.grid.width = 4.0; // 4001 x 2001 nodes: 4 arrays of 64 MB (double)
  s.grid.depth = 2.0;
  s.time.t_end = 1.0;
  s.scheme.threads = 1;
  s.scheme.active_region = active_region;
  s.boundary.far = FarBoundary::Fixed;
  s.output.snapshot_interval = 0;
  return s;
}

// Resident growth over construction and 10 steps (the whole grid's four
// arrays are `arrays` bytes).
double growth_over_10_steps(bool active_region, double* arrays) {
  const double before = resident_bytes();
  Simulation sim(big_scene(active_region));
  for (int n = 0; n < 10; ++n)
    sim.step();
  *arrays = 4.0 * sizeof(double) * static_cast<double>(sim.nx() + 2) * (sim.ny() + 1);
  return resident_bytes() - before;
}

} // namespace

TEST(ActiveCost, MemoryTouchedFollowsTheActiveRegion) {
  if (resident_bytes() < 0) GTEST_SKIP() << "no /proc/self/statm";
#if defined(__SANITIZE_ADDRESS__)
  // ASan's shadow memory and fake stacks grow the resident set by tens of MB
  // of their own (measured 22-30 MB here): not the solver's memory.
  GTEST_SKIP() << "resident memory under AddressSanitizer includes the sanitizer's own";
#endif
  double arrays = 0;
  const double active = growth_over_10_steps(true, &arrays);
  // The same steps over the whole grid touch every page: the measure sees it.
  const double whole = growth_over_10_steps(false, &arrays);
  std::printf("resident growth over 10 steps: active region %.3g B, whole grid %.3g B; arrays %.3g B\n",
              active, whole, arrays);
  // 10 steps: about 21 rows of 4003 columns reached (a 16-cell margin), 2.7 MB
  // of the 256 MB; transparent huge pages round each array up to 2 MiB pages.
  EXPECT_LT(active, 0.1 * arrays);
  EXPECT_GT(whole, 0.9 * arrays);
}
