#pragma once
/// @file row_driver.hpp
/// The one interior row driver of both geometries (docs/method.md section
/// 3.1, docs/axisymmetric.md), over explicit vectors of W lanes
/// (kernels/lanes.hpp), with its damped/undamped switch and the list of CPU
/// versions it is compiled for. Internal header, included by the files that
/// instantiate it per geometry (kernels/plane_rows.cpp, kernels/axisym_rows.cpp).
///
/// A row is swept from six row pointers (rows j-1, j, j+1 of u and v), each
/// neighbour loaded once per vector: the compiler's own vectorisation of the
/// same loop kept one address register per neighbour (20 streams) and
/// spilled them to the stack. The last partial vector is done first as a
/// full vector ending at the row's end, from level n-1, and stored after the
/// loop (the loop's last vector may overlap it and overwrite it there with
/// the same new values). The solver is built without contraction to FMA
/// (-ffp-contract=off) and each lane does the operations of the scalar
/// expression in its order, so every version gives the same bits.
///
/// A Stencil (geometry/plane_stencil.hpp, geometry/axisym_stencil.hpp) provides
///   Coefficients<Real>            the row's coefficients as the caller passes them
///   constants<V>(c)               the same broadcast to V (V = Real: the scalars)
///   update<Damped>(rows, q, keep, scale, m, k, nu, nv)   the new values at m..m+W-1
///   carries<W, Real>, Carry<V>, carry_at<W>, update_carried<W, Damped>
///                                 differences carried from vector to vector
///   finish_row(qu, i0, i1)        what the geometry imposes on the new row

#include <cstddef>

#include "indentlab/row_kernel.hpp"
#include "kernels/lanes.hpp"

namespace indentlab::kernels {

/// Columns [i0, i1) of one interior row with W lanes; pu, pv, qu, qv point at
/// column 0 of the row, S is the row stride; keep and scale (Damped only)
/// indexed by column.
template <typename Stencil, int W, bool Damped, typename Real>
[[gnu::always_inline]] inline void
row_lanes(const Real* pu, const Real* pv, Real* qu, Real* qv, const Real* keep, const Real* scale,
          const typename Stencil::template Coefficients<Real>& c, int i0, int i1, std::ptrdiff_t S) {
  using V = typename lanes::Lanes<Real, W>::type;
  const Real *us = pu - S, *un = pu + S, *vs = pv - S, *vn = pv + S;
  const std::ptrdiff_t n = i1 - i0;
  if (n < W) {
    const auto k = Stencil::template constants<Real>(c);
    for (std::ptrdiff_t m = i0; m < i1; ++m) {
      Real nu, nv;
      Stencil::template update<Damped>(us, pu, un, vs, pv, vn, qu, qv, keep, scale, m, k, nu, nv);
      qu[m] = nu;
      qv[m] = nv;
    }
  } else {
    const auto k = Stencil::template constants<V>(c);
    const std::ptrdiff_t last = i1 - W;
    V tu{}, tv{};
    const bool tail = n % W != 0;
    if (tail) Stencil::template update<Damped>(us, pu, un, vs, pv, vn, qu, qv, keep, scale, last, k, tu, tv);
    constexpr bool carried = Stencil::template carries<W, Real>;
    [[maybe_unused]] typename Stencil::template Carry<V> carry;
    if constexpr (carried) Stencil::template carry_at<W>(carry, us, pu, un, vs, pv, vn, i0);
    for (std::ptrdiff_t m = i0; m <= last; m += W) {
      V nu, nv;
      if constexpr (carried)
        Stencil::template update_carried<W, Damped>(us, pu, un, vs, pv, vn, qu, qv, keep, scale, m, k, carry,
                                                    nu, nv);
      else
        Stencil::template update<Damped>(us, pu, un, vs, pv, vn, qu, qv, keep, scale, m, k, nu, nv);
      lanes::store(qu + m, nu);
      lanes::store(qv + m, nv);
    }
    if (tail) {
      lanes::store(qu + last, tu);
      lanes::store(qv + last, tv);
    }
  }
  Stencil::finish_row(qu, i0, i1);
}

/// The damped/undamped switch: keep == nullptr, undamped
///   w_new = 2 w - w_old + dt^2 L w;
/// else the damping layer, w_new = (2 w - keep w_old + dt^2 L w) scale.
template <typename Stencil, int W, typename Real>
[[gnu::always_inline]] inline void
row_kernel(const Real* pu, const Real* pv, Real* qu, Real* qv, const Real* keep, const Real* scale,
           const typename Stencil::template Coefficients<Real>& c, int i0, int i1, std::ptrdiff_t S) {
  if (keep == nullptr)
    row_lanes<Stencil, W, false>(pu, pv, qu, qv, keep, scale, c, i0, i1, S);
  else
    row_lanes<Stencil, W, true>(pu, pv, qu, qv, keep, scale, c, i0, i1, S);
}

/// Two rows, j (at pu) and j + 1 (at pu + S), undamped, in one sweep along
/// the row, for a Stencil that carries differences at W lanes: each vector's
/// coefficients loaded once for both rows and the shared field rows (j and
/// j + 1) read once; each row's values formed by the same operations as
/// row_lanes: the same bits. Otherwise two row_lanes.
template <typename Stencil, int W, typename Real>
[[gnu::always_inline]] inline void row_pair(const Real* pu, const Real* pv, Real* qu, Real* qv,
                                            const typename Stencil::template Coefficients<Real>& c, int i0,
                                            int i1, std::ptrdiff_t S) {
  using V = typename lanes::Lanes<Real, W>::type;
  const std::ptrdiff_t n = i1 - i0;
  const Real* none = nullptr;
  if constexpr (!Stencil::template carries<W, Real>) {
    row_lanes<Stencil, W, false>(pu, pv, qu, qv, none, none, c, i0, i1, S);
    row_lanes<Stencil, W, false>(pu + S, pv + S, qu + S, qv + S, none, none, c, i0, i1, S);
    return;
  } else {
    if (n < W) {
      row_lanes<Stencil, W, false>(pu, pv, qu, qv, none, none, c, i0, i1, S);
      row_lanes<Stencil, W, false>(pu + S, pv + S, qu + S, qv + S, none, none, c, i0, i1, S);
      return;
    }
    const Real *us = pu - S, *un = pu + S, *vs = pv - S, *vn = pv + S;
    const Real *un2 = un + S, *vn2 = vn + S;
    Real *qu1 = qu + S, *qv1 = qv + S;
    const auto k = Stencil::template constants<V>(c);
    const std::ptrdiff_t last = i1 - W;
    V tu{}, tv{}, tu1{}, tv1{};
    const bool tail = n % W != 0;
    if (tail) {
      Stencil::template update<false>(us, pu, un, vs, pv, vn, qu, qv, none, none, last, k, tu, tv);
      Stencil::template update<false>(pu, un, un2, pv, vn, vn2, qu1, qv1, none, none, last, k, tu1, tv1);
    }
    typename Stencil::template Carry<V> c0, c1;
    Stencil::template carry_at<W>(c0, us, pu, un, vs, pv, vn, i0);
    Stencil::template carry_at<W>(c1, pu, un, un2, pv, vn, vn2, i0);
    for (std::ptrdiff_t m = i0; m <= last; m += W) {
      V nu, nv, nu1, nv1;
      Stencil::template update_carried<W, false>(us, pu, un, vs, pv, vn, qu, qv, none, none, m, k, c0, nu,
                                                 nv);
      Stencil::template update_carried<W, false>(pu, un, un2, pv, vn, vn2, qu1, qv1, none, none, m, k, c1,
                                                 nu1, nv1);
      lanes::store(qu + m, nu);
      lanes::store(qv + m, nv);
      lanes::store(qu1 + m, nu1);
      lanes::store(qv1 + m, nv1);
    }
    if (tail) {
      lanes::store(qu + last, tu);
      lanes::store(qv + last, tv);
      lanes::store(qu1 + last, tu1);
      lanes::store(qv1 + last, tv1);
    }
    Stencil::finish_row(qu1, i0, i1);
    Stencil::finish_row(qu, i0, i1);
  }
}

} // namespace indentlab::kernels

// The CPU versions: on x86-64 with GCC (kernels/lanes.hpp,
// INDENTLAB_CPU_VERSIONS) a function defined through
// INDENTLAB_FOR_EACH_CPU(DEFINE) is built for the baseline (SSE2, 16-byte
// vectors), x86-64-v3 (AVX2, 32 bytes) and x86-64-v4 (AVX-512, 64 bytes), each
// under its own name; INDENTLAB_CALL_CPU_VERSION calls the one in use
// (indentlab/row_kernel.hpp: the widest the CPU has unless
// INDENTLAB_ROW_KERNEL says otherwise). A portable binary runs at the
// machine's vector width. Elsewhere the baseline only.
// DEFINE(ATTRIBUTE, BYTES, VERSION) defines one version, ATTRIBUTE its target
// attribute, VERSION its RowKernel name (the suffix of its function's name).
#ifdef INDENTLAB_CPU_VERSIONS
#define INDENTLAB_FOR_EACH_CPU(DEFINE)                                                                       \
  DEFINE(, 16, portable)                                                                                     \
  DEFINE(__attribute__((target("arch=x86-64-v3"))), 32, avx2)                                                \
  DEFINE(__attribute__((target("arch=x86-64-v4"))), 64, avx512)
/// Return FUNCTION_VERSION(...) for the version in use.
#define INDENTLAB_CALL_CPU_VERSION(FUNCTION, ...)                                                            \
  switch (::indentlab::row_kernel_in_use()) {                                                                \
  case ::indentlab::RowKernel::avx512: return FUNCTION##_avx512(__VA_ARGS__);                                \
  case ::indentlab::RowKernel::avx2: return FUNCTION##_avx2(__VA_ARGS__);                                    \
  default: return FUNCTION##_portable(__VA_ARGS__);                                                          \
  }
#else
#define INDENTLAB_FOR_EACH_CPU(DEFINE) DEFINE(, 16, portable)
#define INDENTLAB_CALL_CPU_VERSION(FUNCTION, ...) return FUNCTION##_portable(__VA_ARGS__)
#endif

// One version of the interior row (row_kernel) and of the row pair
// (row_pair) of the Stencil named RowStencil where they are instantiated, in
// double and float, for INDENTLAB_FOR_EACH_CPU.
#define INDENTLAB_DEFINE_ROW_VERSION(ATTRIBUTE, BYTES, VERSION)                                              \
  ATTRIBUTE void row_version_##VERSION(                                                                      \
      const double* pu, const double* pv, double* qu, double* qv, const double* keep, const double* scale,   \
      const RowStencil::Coefficients<double>& c, int i0, int i1, std::ptrdiff_t S) {                         \
    kernels::row_kernel<RowStencil, (BYTES) / 8>(pu, pv, qu, qv, keep, scale, c, i0, i1, S);                 \
  }                                                                                                          \
  ATTRIBUTE void row_version_##VERSION(                                                                      \
      const float* pu, const float* pv, float* qu, float* qv, const float* keep, const float* scale,         \
      const RowStencil::Coefficients<float>& c, int i0, int i1, std::ptrdiff_t S) {                          \
    kernels::row_kernel<RowStencil, (BYTES) / 4>(pu, pv, qu, qv, keep, scale, c, i0, i1, S);                 \
  }
#define INDENTLAB_DEFINE_ROW_PAIR_VERSION(ATTRIBUTE, BYTES, VERSION)                                         \
  ATTRIBUTE void pair_version_##VERSION(const double* pu, const double* pv, double* qu, double* qv,          \
                                        const RowStencil::Coefficients<double>& c, int i0, int i1,           \
                                        std::ptrdiff_t S) {                                                  \
    kernels::row_pair<RowStencil, (BYTES) / 8>(pu, pv, qu, qv, c, i0, i1, S);                                \
  }                                                                                                          \
  ATTRIBUTE void pair_version_##VERSION(const float* pu, const float* pv, float* qu, float* qv,              \
                                        const RowStencil::Coefficients<float>& c, int i0, int i1,            \
                                        std::ptrdiff_t S) {                                                  \
    kernels::row_pair<RowStencil, (BYTES) / 4>(pu, pv, qu, qv, c, i0, i1, S);                                \
  }
