/* The reference loop of bench_throughput: the interior scheme of
 * docs/method.md section 3.1 as a plain C loop, a function per row with
 * restrict arguments, built with gcc -O3 -march=native -fopenmp. Nothing but
 * the fused u/v update over rows 1..ny-1, columns 0..nx-1, ghost columns
 * and rows around (row stride nx + 2), the two time levels swapped. */
#include "plain_stencil.h"

#include <stdlib.h>
#include <time.h>

#define DEFINE_PLAIN(NAME, REAL)                                                                             \
  static void NAME##_row(const REAL* restrict pu, const REAL* restrict pv, REAL* restrict qu,                \
                         REAL* restrict qv, int n, long S, REAL C2, REAL cy, REAL cxy) {                     \
    for (int i = 0; i < n; ++i) {                                                                            \
      const REAL lu = C2 * (pu[i + 1] - 2 * pu[i] + pu[i - 1]) + cy * (pu[i + S] - 2 * pu[i] + pu[i - S]) +  \
                      cxy * (pv[i + 1 + S] - pv[i - 1 + S] - pv[i + 1 - S] + pv[i - 1 - S]);                 \
      const REAL lv = cy * (pv[i + 1] - 2 * pv[i] + pv[i - 1]) + C2 * (pv[i + S] - 2 * pv[i] + pv[i - S]) +  \
                      cxy * (pu[i + 1 + S] - pu[i - 1 + S] - pu[i + 1 - S] + pu[i - 1 - S]);                 \
      qu[i] = 2 * pu[i] - qu[i] + lu;                                                                        \
      qv[i] = 2 * pv[i] - qv[i] + lv;                                                                        \
    }                                                                                                        \
  }                                                                                                          \
  double NAME(int nx, int ny, int steps, int threads, double kappa, double courant, double* cpu_rate) {      \
    const long S = nx + 2;                                                                                   \
    const size_t n = (size_t)S * (size_t)(ny + 1);                                                           \
    REAL* a[4];                                                                                              \
    for (int q = 0; q < 4; ++q) {                                                                            \
      a[q] = malloc(n * sizeof(REAL));                                                                       \
      if (!a[q]) return 0.0;                                                                                 \
      for (size_t k = 0; k < n; ++k)                                                                         \
        a[q][k] = (REAL)(1e-3 * (double)(k % 17));                                                           \
    }                                                                                                        \
    const REAL C2 = (REAL)(courant * courant), cy = (REAL)(kappa * courant * courant);                       \
    const REAL cxy = (REAL)(0.25 * (1 - kappa) * courant * courant);                                         \
    struct timespec t0, t1, c0, c1;                                                                          \
    clock_gettime(CLOCK_MONOTONIC, &t0);                                                                     \
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);                                                            \
    for (int s = 0; s < steps; ++s) {                                                                        \
      REAL *u = a[0], *v = a[1], *uo = a[2], *vo = a[3];                                                     \
      _Pragma("omp parallel for schedule(static) num_threads(threads)") for (int j = 1; j < ny; ++j) {       \
        const size_t r = (size_t)j * (size_t)S + 1;                                                          \
        NAME##_row(u + r, v + r, uo + r, vo + r, nx, S, C2, cy, cxy);                                        \
      }                                                                                                      \
      a[0] = uo;                                                                                             \
      a[2] = u;                                                                                              \
      a[1] = vo;                                                                                             \
      a[3] = v;                                                                                              \
    }                                                                                                        \
    clock_gettime(CLOCK_MONOTONIC, &t1);                                                                     \
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);                                                            \
    const double cpu = (double)(c1.tv_sec - c0.tv_sec) + 1e-9 * (double)(c1.tv_nsec - c0.tv_nsec);           \
    if (cpu_rate) *cpu_rate = (double)nx * (ny - 1) * steps / cpu;                                           \
    const double wall = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);          \
    volatile REAL sink = a[0][n / 2];                                                                        \
    (void)sink;                                                                                              \
    for (int q = 0; q < 4; ++q)                                                                              \
      free(a[q]);                                                                                            \
    return (double)nx * (ny - 1) * steps / wall;                                                             \
  }

DEFINE_PLAIN(plain_stencil_double, double)
DEFINE_PLAIN(plain_stencil_float, float)

double stream_triad(size_t n, int reps, int threads) {
  double *a = malloc(n * sizeof(double)), *b = malloc(n * sizeof(double)), *c = malloc(n * sizeof(double));
  if (!a || !b || !c) return 0.0;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (size_t k = 0; k < n; ++k) {
    a[k] = 0.0;
    b[k] = 1.0;
    c[k] = 2.0;
  }
  double best = 0.0;
  for (int r = 0; r < reps; ++r) {
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (size_t k = 0; k < n; ++k)
      a[k] = b[k] + 3.0 * c[k];
    clock_gettime(CLOCK_MONOTONIC, &t1);
    const double wall = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    /* 3 arrays moved (write-allocate not counted, as STREAM) */
    const double bw = 3.0 * (double)n * sizeof(double) / wall;
    if (bw > best) best = bw;
  }
  volatile double sink = a[n / 2];
  (void)sink;
  free(a);
  free(b);
  free(c);
  return best;
}
