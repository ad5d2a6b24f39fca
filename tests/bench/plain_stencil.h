/* The plain C reference loops of bench_throughput (plain_stencil.c). */
#pragma once
#include <stddef.h>
#ifdef __cplusplus
extern "C" {
#endif
/* Cell updates per second (wall clock) of `steps` steps of the interior
 * stencil on an nx x ny grid with `threads` OpenMP threads (0 if out of
 * memory); *cpu_rate (if not null): the same per second of process CPU time. */
double plain_stencil_double(int nx, int ny, int steps, int threads, double kappa, double courant,
                            double* cpu_rate);
double plain_stencil_float(int nx, int ny, int steps, int threads, double kappa, double courant,
                           double* cpu_rate);
/* Best bandwidth (bytes/s) of a[k] = b[k] + 3 c[k] over n doubles, `reps` times. */
double stream_triad(size_t n, int reps, int threads);
#ifdef __cplusplus
}
#endif
