// Throughput benchmark (issues 5 and 14): cell updates per second, on one
// grid, of
//   plain   the plain C loop of the interior stencil (plain_stencil.c, gcc -O3
//           -march=native -fopenmp, a function per row with restrict): the
//           practical limit of an unblocked sweep;
//   kernel  the solver stepped in this process (Simulation::step, whole grid:
//           surface row, contact, damping layer, diagnostics);
//   blocked the same through Simulation::advance: temporal blocking, several
//           steps per pass over the grid;
//   runner  run_scene, what indentlab-batch runs (construction, recording and
//           summary included), without and with an HDF5 file;
// interleaved (plain, kernel, runner, ... repeated, best of --reps) so that
// all see the same machine state, with the ratios kernel/plain and
// runner/kernel, and a STREAM-like triad for the memory bandwidth. Not a
// test: it prints figures (docs/performance.md).
//
//   bench_throughput [--nx 1000] [--ny 500] [--steps 1000] [--precision double|float]
//                    [--reps 3] [--threads N]   (N: only that thread count; default 1 and 2)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"
#include "plain_stencil.h"

using namespace indentlab;
using Clock = std::chrono::steady_clock;

namespace {

Scene bench_scene(int nx, int ny, int steps, int threads, Precision precision, FarBoundary far) {
  Scene s;
  s.grid.dx = 0.002;
  s.grid.width = (nx - 1) * s.grid.dx;
  s.grid.depth = (ny - 1) * s.grid.dx;
  s.grid.courant = 0.5;
  s.time.t_end = steps * s.grid.courant * s.grid.dx;
  s.scheme.threads = threads;
  s.scheme.precision = precision;
  s.scheme.active_region = false; // the whole grid, as the plain loop
  s.boundary.far = far;
  s.output.snapshot_interval = 0;
  return s;
}

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Wall-clock rate; *cpu_rate the same per second of process CPU time.
// blocked: Simulation::advance (temporal blocking), else step() by step.
double kernel_rate(const Scene& s, bool blocked, double* cpu_rate, int* block = nullptr) {
  Simulation sim(s);
  sim.step(); // first touch
  if (block) *block = sim.time_block();
  const double before = sim.cell_updates();
  const double cpu0 = cpu_now();
  const auto start = Clock::now();
  if (blocked) sim.advance(sim.steps());
  while (!sim.finished())
    sim.step();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  *cpu_rate = (sim.cell_updates() - before) / (cpu_now() - cpu0);
  return (sim.cell_updates() - before) / wall;
}

// The runner's own figure (stepping rate, setup excluded); the CPU-time rate
// is over the whole call, setup included.
double runner_rate(const Scene& s, const std::string& output, double* cpu_rate) {
  RunOptions o;
  o.output = output;
  const double cpu0 = cpu_now();
  const RunSummary r = run_scene(s, o);
  *cpu_rate = r.cell_updates_per_second * (r.wall_seconds - r.setup_seconds) / (cpu_now() - cpu0);
  if (!output.empty()) std::filesystem::remove(output);
  return r.cell_updates_per_second;
}

} // namespace

int main(int argc, char** argv) {
  int nx = 1000, ny = 500, steps = 1000, reps = 3, only_threads = 0;
  Precision precision = Precision::Double;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string a = argv[k];
    if (a == "--nx")
      nx = std::atoi(argv[k + 1]);
    else if (a == "--ny")
      ny = std::atoi(argv[k + 1]);
    else if (a == "--steps")
      steps = std::atoi(argv[k + 1]);
    else if (a == "--reps")
      reps = std::max(1, std::atoi(argv[k + 1]));
    else if (a == "--threads")
      only_threads = std::atoi(argv[k + 1]);
    else if (a == "--precision")
      precision = std::strcmp(argv[k + 1], "float") == 0 ? Precision::Float : Precision::Double;
  }
  const bool is_float = precision == Precision::Float;
  const std::string h5 = (std::filesystem::temp_directory_path() / "bench_throughput_run.h5").string();
  std::printf("grid %d x %d, %d steps, %s, best of %d interleaved; cell updates per second\n", nx, ny, steps,
              is_float ? "float" : "double", reps);
  std::vector<int> thread_counts = {1, 2};
  if (only_threads > 0) thread_counts = {only_threads};
  for (int threads : thread_counts) {
    const double bw = stream_triad(static_cast<size_t>(1) << 25, 5, threads);
    std::printf("threads %d: triad bandwidth %.3g GB/s (3 x 256 MiB arrays)\n", threads, bw * 1e-9);
    std::printf("  %-10s %-5s %11s %11s %11s %11s %11s %10s %9s %9s %9s\n", "boundary", "clock", "plain C",
                "kernel", "blocked", "runner", "runner+h5", "kern/plain", "run/kern", "h5/kern", "blk/plain");
    for (FarBoundary far : {FarBoundary::Fixed, FarBoundary::Absorbing}) {
      const Scene s = bench_scene(nx, ny, steps, threads, precision, far);
      // [0]: wall clock, [1]: process CPU time; best of the repetitions.
      double plain[2] = {}, kernel[2] = {}, blocked[2] = {}, runner[2] = {}, runner_h5[2] = {};
      int block = 1;
      auto best = [](double* b, double wall, double cpu) {
        b[0] = std::max(b[0], wall);
        b[1] = std::max(b[1], cpu);
      };
      for (int rep = 0; rep < reps; ++rep) {
        double cpu = 0;
        const double p = is_float ? plain_stencil_float(nx, ny, steps, threads, 0.3, 0.5, &cpu)
                                  : plain_stencil_double(nx, ny, steps, threads, 0.3, 0.5, &cpu);
        best(plain, p, cpu);
        const double k = kernel_rate(s, false, &cpu);
        best(kernel, k, cpu);
        const double b = kernel_rate(s, true, &cpu, &block);
        best(blocked, b, cpu);
        const double r = runner_rate(s, "", &cpu);
        best(runner, r, cpu);
        const double r5 = runner_rate(s, h5, &cpu);
        best(runner_h5, r5, cpu);
      }
      for (int c = 0; c < 2; ++c)
        std::printf("  %-10s %-5s %11.4g %11.4g %11.4g %11.4g %11.4g %10.3f %9.3f %9.3f %9.3f\n",
                    far == FarBoundary::Fixed ? "fixed" : "absorbing", c == 0 ? "wall" : "cpu", plain[c],
                    kernel[c], blocked[c], runner[c], runner_h5[c], kernel[c] / plain[c],
                    runner[c] / kernel[c], runner_h5[c] / kernel[c], blocked[c] / plain[c]);
      std::printf("  (blocked: %d steps per pass)\n", block);
      std::fflush(stdout);
    }
  }
  return 0;
}
