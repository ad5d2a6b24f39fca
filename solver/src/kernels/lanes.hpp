#pragma once
/// @file lanes.hpp
/// Explicit vectors for the row kernels of both geometries (kernels/row_driver.hpp,
/// geometry/*_stencil.hpp): W lanes of Real as a GCC/Clang vector extension,
/// unaligned loads and stores through memcpy. Internal header.

#include <cstddef>
#include <cstring>

// The row kernels in one version per vector width, the one in use chosen at
// run time (indentlab/row_kernel.hpp): GCC on x86-64 Linux, whose target
// attributes build a function for an ISA level and whose
// __builtin_cpu_supports tells the levels the CPU has. Elsewhere the baseline
// version alone, which gives the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define INDENTLAB_CPU_VERSIONS 1
#endif

namespace indentlab::lanes {

template <typename Real, int W> struct Lanes {
  typedef Real type __attribute__((vector_size(W * sizeof(Real))));
};
template <typename V, typename Real> [[gnu::always_inline]] inline void load(V& v, const Real* p) {
  std::memcpy(&v, p, sizeof v);
}
template <typename V, typename Real> [[gnu::always_inline]] inline void store(Real* p, const V& v) {
  std::memcpy(p, &v, sizeof v);
}

/// The leapfrog update of both components at columns m..m+lanes-1 (V a
/// vector type or Real itself), the same in both geometries' rows: from
/// 2 w (w2, e2), dt^2 L w (lu, lv) and the level n-1 (qu, qv), undamped
///   w_new = 2 w - w_old + dt^2 L w,
/// damped (keep and scale per column)
///   w_new = (2 w - keep w_old + dt^2 L w) * scale.
template <bool Damped, typename V, typename Real>
[[gnu::always_inline]] inline void leapfrog(const Real* __restrict qu, const Real* __restrict qv,
                                            const Real* __restrict keep, const Real* __restrict scale,
                                            std::ptrdiff_t m, const V& w2, const V& e2, const V& lu,
                                            const V& lv, V& nu, V& nv) {
  V w, x;
  load(w, qu + m);
  load(x, qv + m);
  if constexpr (Damped) {
    V y, z;
    load(y, keep + m);
    load(z, scale + m);
    nu = (w2 - y * w + lu) * z;
    nv = (e2 - y * x + lv) * z;
  } else {
    nu = w2 - w + lu;
    nv = e2 - x + lv;
  }
}

} // namespace indentlab::lanes
