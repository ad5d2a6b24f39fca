// Throughput benchmark: cell updates per second, on one
// grid, of
//   plain   the plain C loop of the interior stencil (plain_stencil.c, gcc -O3
//           -march=native -fopenmp, a function per row with restrict): the
//           practical limit of an unblocked sweep;
//   kernel  the solver stepped in this process (Simulation::step, whole grid:
//           surface row, contact, damping layer, diagnostics);
//   blocked the same through Simulation::advance: temporal blocking, several
//           steps per pass over the grid (T from the L2 model, at least 2, or
//           --block; tiles from the model or --tile);
//   runner  run_scene, what indentlab-batch runs (construction, recording and
//           summary included), with RunOptions' default fields_every = 1:
//           step by step; without and with an HDF5 file;
// interleaved (plain, kernel, blocked, runner, ... repeated --reps times,
// double and float alternating with --precision both) so that all see the
// same machine state; it prints the median and the spread (smallest,
// largest) of the repetitions, the ratios of the medians, the float/double
// ratios, the load average before and after, and a STREAM-like triad for
// the memory bandwidth, and on two threads the round trip of a cache line
// between them (the machine's state). Not a test: it prints figures (docs/engineering/performance.md).
//
//   bench_throughput [--nx 1000] [--ny 500] [--steps 1000] [--precision double|float|both]
//                    [--reps 3] [--threads N]   (N: only that thread count; default 1 and 2)
//                    [--block T] [--tile C]   (the blocked column's steps per pass and columns per
//                                              tile; default: the path choice's, T >= 2)
//                    [--ftz 1]   (x86-64: flush denormals to zero, FTZ and DAZ in MXCSR, for the
//                                 whole process: how much the waves' denormal precursor costs)

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

#include "indentlab/pass_choice.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/testing/simulation_access.hpp"
#include "plain_stencil.h"

using namespace indentlab;
using Clock = std::chrono::steady_clock;

namespace {

// The round trip of one cache line between two threads, ns (median of 5
// runs of 2e5 hand-overs through an atomic): on the 2-core VM it moved
// between about 140 and 560 ns from one quarter of an hour to the next, and
// the two-thread blocked pass with it (docs/engineering/performance.md,
// "Which path"), so every two-thread figure is printed beside it.
double cache_line_round_trip_ns() {
  constexpr int kHandOvers = 200000;
  std::vector<double> runs;
  for (int run = 0; run < 5; ++run) {
    alignas(64) std::atomic<int> flag{0};
    std::thread pong([&] {
      for (int i = 0; i < kHandOvers; ++i) {
        while (flag.load(std::memory_order_acquire) != 2 * i + 1) {
        }
        flag.store(2 * i + 2, std::memory_order_release);
      }
    });
    const auto start = Clock::now();
    for (int i = 0; i < kHandOvers; ++i) {
      flag.store(2 * i + 1, std::memory_order_release);
      while (flag.load(std::memory_order_acquire) != 2 * i + 2) {
      }
    }
    const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
    pong.join();
    runs.push_back(ns / kHandOvers);
  }
  std::sort(runs.begin(), runs.end());
  return runs[runs.size() / 2];
}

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
// block, tile: the blocked pass's steps per pass and columns per tile (0: the path choice's).
double kernel_rate(const Scene& s, bool blocked, double* cpu_rate, int* block = nullptr, int force_block = 0,
                   int tile = 0) {
  Simulation sim(s);
  if (blocked) {
    // The blocked kernel with the path choice's T (indentlab/pass_choice.hpp)
    // on the whole grid, at least 2 even where the choice is step by step:
    // the runner's column has the choice itself.
    PassInputs in;
    in.columns = sim.nx();
    in.active_columns = sim.nx();
    in.active_rows = sim.ny();
    in.threads = s.scheme.threads;
    in.real_bytes = s.scheme.precision == Precision::Float ? 4 : 8;
    sim.set_time_block(force_block > 1 ? force_block : std::max(2, cache_steps_per_pass(in)));
    SimulationTestAccess::set_tile_columns(sim, tile);
  }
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
  if (!output.empty()) {
    std::filesystem::remove(output);
    std::filesystem::remove(std::filesystem::path(output).replace_extension(".xdmf"));
  }
  return r.cell_updates_per_second;
}

// Median and spread (smallest, largest) of the repetitions.
struct Stats {
  double median = 0, lo = 0, hi = 0;
};
Stats stats_of(std::vector<double> x) {
  Stats r;
  if (x.empty()) return r;
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  r.median = n % 2 == 1 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
  r.lo = x.front();
  r.hi = x.back();
  return r;
}

std::string load_average() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  if (f == nullptr) return "?";
  char buf[128] = {};
  const bool ok = std::fgets(buf, sizeof buf, f) != nullptr;
  std::fclose(f);
  if (!ok) return "?";
  std::string s(buf);
  const size_t cut = s.find(' ', s.find(' ', s.find(' ') + 1) + 1); // the three averages
  return s.substr(0, cut);
}

} // namespace

int main(int argc, char** argv) {
  int nx = 1000, ny = 500, steps = 1000, reps = 3, only_threads = 0, force_block = 0, tile = 0;
  bool ftz = false;
  std::vector<Precision> precisions = {Precision::Double};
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
    else if (a == "--block")
      force_block = std::atoi(argv[k + 1]);
    else if (a == "--tile")
      tile = std::atoi(argv[k + 1]);
    else if (a == "--ftz")
      ftz = std::atoi(argv[k + 1]) != 0;
    else if (a == "--precision")
      precisions = std::strcmp(argv[k + 1], "float") == 0 ? std::vector<Precision>{Precision::Float}
                   : std::strcmp(argv[k + 1], "both") == 0
                       ? std::vector<Precision>{Precision::Double, Precision::Float}
                       : std::vector<Precision>{Precision::Double};
  }
  // Threads started later (OpenMP's) inherit the floating-point environment.
#if defined(__x86_64__)
  if (ftz) _mm_setcsr(_mm_getcsr() | 0x8040); // FTZ (bit 15) and DAZ (bit 6)
#endif
  const std::string h5 = (std::filesystem::temp_directory_path() / "bench_throughput_run.h5").string();
  std::printf(
      "grid %d x %d, %d steps, %d repetitions interleaved (double and float too with --precision both);\n"
      "cell updates per second, median [smallest, largest]; load average %s%s\n",
      nx, ny, steps, reps, load_average().c_str(), ftz ? "; denormals flushed (FTZ, DAZ)" : "");
  std::vector<int> thread_counts = {1, 2};
  if (only_threads > 0) thread_counts = {only_threads};
  const char* names[5] = {"plain C", "kernel", "blocked", "runner", "runner+h5"};
  for (int threads : thread_counts) {
    const double bw = stream_triad(static_cast<size_t>(1) << 25, 5, threads);
    std::printf("threads %d: triad bandwidth %.3g GB/s (3 x 256 MiB arrays)\n", threads, bw * 1e-9);
    if (threads > 1)
      std::printf("threads %d: cache-line round trip %.0f ns\n", threads, cache_line_round_trip_ns());
    for (FarBoundary far : {FarBoundary::Fixed, FarBoundary::Absorbing}) {
      const char* far_name = far == FarBoundary::Fixed ? "fixed" : "absorbing";
      // rate[precision][variant][clock][rep]; clock 0: wall, 1: process CPU time.
      std::vector<std::vector<std::vector<double>>> rate[2];
      for (auto& r : rate)
        r.assign(5, std::vector<std::vector<double>>(2));
      int block[2] = {1, 1};
      const std::string load_before = load_average();
      for (int rep = 0; rep < reps; ++rep)
        for (size_t q = 0; q < precisions.size(); ++q) {
          const bool is_float = precisions[q] == Precision::Float;
          const Scene s = bench_scene(nx, ny, steps, threads, precisions[q], far);
          auto& r = rate[q];
          double cpu = 0;
          const double p = is_float ? plain_stencil_float(nx, ny, steps, threads, 0.3, 0.5, &cpu)
                                    : plain_stencil_double(nx, ny, steps, threads, 0.3, 0.5, &cpu);
          r[0][0].push_back(p), r[0][1].push_back(cpu);
          const double k = kernel_rate(s, false, &cpu);
          r[1][0].push_back(k), r[1][1].push_back(cpu);
          const double b = kernel_rate(s, true, &cpu, &block[q], force_block, tile);
          r[2][0].push_back(b), r[2][1].push_back(cpu);
          const double rr = runner_rate(s, "", &cpu);
          r[3][0].push_back(rr), r[3][1].push_back(cpu);
          const double r5 = runner_rate(s, h5, &cpu);
          r[4][0].push_back(r5), r[4][1].push_back(cpu);
        }
      std::printf("  %s, load average %s before, %s after\n", far_name, load_before.c_str(),
                  load_average().c_str());
      for (size_t q = 0; q < precisions.size(); ++q) {
        const char* prec = precisions[q] == Precision::Float ? "float" : "double";
        for (int c = 0; c < 2; ++c) {
          Stats st[5];
          for (int v = 0; v < 5; ++v)
            st[v] = stats_of(rate[q][v][c]);
          std::printf("    %-6s %-4s", prec, c == 0 ? "wall" : "cpu");
          for (int v = 0; v < 5; ++v)
            std::printf("  %s %.3g [%.3g, %.3g]", names[v], st[v].median, st[v].lo, st[v].hi);
          std::printf(
              "\n    %-6s %-4s  ratios of medians: kernel/plain %.3f  runner/kernel %.3f  h5/kernel %.3f"
              "  blocked/kernel %.3f  blocked/plain %.3f (blocked: %d steps per pass)\n",
              prec, c == 0 ? "wall" : "cpu", st[1].median / st[0].median, st[3].median / st[1].median,
              st[4].median / st[1].median, st[2].median / st[1].median, st[2].median / st[0].median,
              block[q]);
        }
      }
      if (precisions.size() == 2)
        for (int c = 0; c < 2; ++c) {
          std::printf("    float/double %-4s (median of the per-repetition ratios):",
                      c == 0 ? "wall" : "cpu");
          for (int v = 0; v < 5; ++v) {
            std::vector<double> ratio;
            for (int rep = 0; rep < reps; ++rep)
              ratio.push_back(rate[1][v][c][rep] / rate[0][v][c][rep]);
            const Stats st = stats_of(ratio);
            std::printf("  %s %.2f [%.2f, %.2f]", names[v], st.median, st.lo, st.hi);
          }
          std::printf("\n");
        }
      std::fflush(stdout);
    }
  }
  return 0;
}
