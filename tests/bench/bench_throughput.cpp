// Throughput benchmark (issue 5, item 6): cell updates per second of the
// whole solver on a 1000 x 500 grid with 1 and 2 threads, beside a bare
// interior-stencil loop on the same grid in the same run (the practical
// limit), printed as a ratio. Not a test: it prints figures.
//
//   bench_throughput [--nx 1000] [--ny 500] [--steps 400] [--precision double|float]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "indentlab/simulation.hpp"

using namespace indentlab;
using Clock = std::chrono::steady_clock;

namespace {

// The interior scheme of docs/method.md section 3.1, fused u/v update, nothing else.
template <typename Real>
double bare_stencil(int nx, int ny, int steps, int threads, double kappa, double courant) {
  const int S = nx + 2;
  const size_t n = static_cast<size_t>(S) * static_cast<size_t>(ny + 1);
  std::vector<Real> u(n, Real(0)), v(n, Real(0)), uo(n, Real(0)), vo(n, Real(0));
  for (size_t k = 0; k < n; ++k) u[k] = v[k] = static_cast<Real>(1e-3 * static_cast<double>(k % 17));
  const Real C2 = static_cast<Real>(courant * courant), cy = static_cast<Real>(kappa) * C2;
  const Real cxy = static_cast<Real>(0.25 * (1 - kappa)) * C2;
  const auto start = Clock::now();
  for (int step = 0; step < steps; ++step) {
    const Real* __restrict pu = u.data();
    const Real* __restrict pv = v.data();
    Real* __restrict qu = uo.data();
    Real* __restrict qv = vo.data();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (int j = 1; j < ny; ++j) {
      const size_t row = static_cast<size_t>(j) * S + 1;
#pragma omp simd
      for (int i = 0; i < nx; ++i) {
        const size_t k = row + i;
        const Real lu = C2 * (pu[k + 1] - 2 * pu[k] + pu[k - 1]) + cy * (pu[k + S] - 2 * pu[k] + pu[k - S]) +
                        cxy * (pv[k + 1 + S] - pv[k - 1 + S] - pv[k + 1 - S] + pv[k - 1 - S]);
        const Real lv = cy * (pv[k + 1] - 2 * pv[k] + pv[k - 1]) + C2 * (pv[k + S] - 2 * pv[k] + pv[k - S]) +
                        cxy * (pu[k + 1 + S] - pu[k - 1 + S] - pu[k + 1 - S] + pu[k - 1 - S]);
        qu[k] = 2 * pu[k] - qu[k] + lu;
        qv[k] = 2 * pv[k] - qv[k] + lv;
      }
    }
    std::swap(u, uo);
    std::swap(v, vo);
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  volatile Real sink = u[n / 2];
  (void)sink;
  return static_cast<double>(nx) * (ny - 1) * steps / wall;
}

double whole_solver(int nx, int ny, int steps, int threads, Precision precision, FarBoundary far) {
  Scene s;
  s.grid.dx = 0.002;
  s.grid.width = (nx - 1) * s.grid.dx;
  s.grid.depth = (ny - 1) * s.grid.dx;
  s.grid.courant = 0.5;
  s.time.t_end = steps * s.grid.courant * s.grid.dx;
  s.scheme.threads = threads;
  s.scheme.precision = precision;
  s.scheme.active_region = false; // the whole grid, as the bare loop
  s.boundary.far = far;
  s.output.snapshot_interval = 0;
  Simulation sim(s);
  sim.step(); // first touch
  const double before = sim.cell_updates();
  const auto start = Clock::now();
  while (!sim.finished()) sim.step();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  return (sim.cell_updates() - before) / wall;
}

} // namespace

int main(int argc, char** argv) {
  int nx = 1000, ny = 500, steps = 400;
  Precision precision = Precision::Double;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string a = argv[k];
    if (a == "--nx") nx = std::atoi(argv[k + 1]);
    else if (a == "--ny") ny = std::atoi(argv[k + 1]);
    else if (a == "--steps") steps = std::atoi(argv[k + 1]);
    else if (a == "--precision") precision = std::strcmp(argv[k + 1], "float") == 0 ? Precision::Float : Precision::Double;
  }
  std::printf("grid %d x %d, %d steps, %s\n", nx, ny, steps, precision == Precision::Float ? "float" : "double");
  std::printf("%-8s %-10s %16s %16s %16s %8s %8s\n", "threads", "boundary", "solver [c/s]", "bare [c/s]",
              "", "ratio", "");
  for (int threads : {1, 2}) {
    for (FarBoundary far : {FarBoundary::Fixed, FarBoundary::Absorbing}) {
      // Interleave bare and solver runs, best of three each, so both see the same machine state.
      double best_bare = 0, best_solver = 0;
      for (int rep = 0; rep < 3; ++rep) {
        const double b = precision == Precision::Float ? bare_stencil<float>(nx, ny, steps, threads, 0.3, 0.5)
                                                       : bare_stencil<double>(nx, ny, steps, threads, 0.3, 0.5);
        const double s = whole_solver(nx, ny, steps, threads, precision, far);
        best_bare = std::max(best_bare, b);
        best_solver = std::max(best_solver, s);
      }
      std::printf("%-8d %-10s %16.4g %16.4g %16s %8.3f\n", threads, far == FarBoundary::Fixed ? "fixed" : "absorbing",
                  best_solver, best_bare, "", best_solver / best_bare);
    }
  }
  return 0;
}
