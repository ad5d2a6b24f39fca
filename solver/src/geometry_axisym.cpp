/// @file geometry_axisym.cpp
/// The axisymmetric operator (docs/method.md section 6.3, docs/axisymmetric.md).
///
/// Discrete energy (per 2 pi; rho_i = r_i, rho_0 = h/8; H_0 = 1/2, H_j = 1;
/// r-edges e = i + 1/2 with r_e = (i + 1/2) h; z-edges between rows j, j+1;
/// bars are averages over the two rows of a z-edge, Dz w = (w_{j+1} - w_j)/h):
///   E = Sum_j H_j h Sum_e r_e h [ (Dr u)^2 + kappa (Dr v)^2 ] / 2       (u_r^2, v_r^2)
///     + Sum_j H_j h Sum_{i>=1} h u^2 / (2 r_i)                           ((u/r)^2)
///     + Sum_{z-edges} h Sum_i rho_i h [ (Dz v)^2 + kappa (Dz u)^2 ] / 2 (v_z^2, u_z^2)
///     + Sum_{z-edges} h^2 Sum_i [ lam Dz v_i P(u_bar)_i + kappa Dz u_i Q(v_bar)_i ]
/// with P(a)_i = (r_{i+1/2} a_{i+1} - r_{i-1/2} a_{i-1})/(2h) + a_i/2 ~ (r a)_r
/// (P(a)_0 = r_{1/2} a_1 / (2h)) and Q(b)_i = P(b)_i - b_i ~ r b_r, adjoint:
/// Sum_i b_i P(a)_i = -Sum_{i>=1} a_i Q(b)_i when a_0 = 0. The cross terms are
/// r lam v_z (u_r + u/r) and r kappa u_z v_r; the remaining lam (u^2/2)_r of
/// the energy density integrates to zero (u = 0 on the axis and far away)
/// and is left out. L = -M^{-1} grad E gives geometry_axisym.hpp's stencils.
/// The weights of P make both the axis row (v) and the first column (u)
/// consistent with the axis mass h/8: see docs/axisymmetric.md.

#include "indentlab/axisymmetric.hpp"

#include "geometry_axisym.hpp"
#include "row_lanes.hpp"

#include "indentlab/error.hpp"
#include "indentlab/stability.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <mutex>
#include <numbers>
#include <type_traits>
#include <utility>

#include <Eigen/Eigenvalues>

// The interior row sweep, built like the plane rows of simulation.cpp: over
// explicit vectors of W lanes (row_lanes.hpp) from six row pointers, each
// neighbour loaded once per vector, the per-column coefficients
// (RowCoefficients) loaded beside them; the last partial vector done first
// as a full vector ending at the row's end. The AVX-512 version carries the
// r-differences from one vector to the next (update_carried) and sweeps
// the undamped part of two rows at once (row_pair). On x86-64 with GCC for the
// baseline (16-byte vectors), x86-64-v3 (AVX2, 32) and x86-64-v4 (AVX-512,
// 64), the loader picking the best the CPU has; without FMA contraction
// (-ffp-contract=off) and with each lane doing the scalar expression's
// operations in its order, all versions give the same bits.
namespace indentlab {

namespace {

using axisym::RowCoefficients;
using lanes::load;
using lanes::store;

// New values of both components at columns m..m+lanes-1 (V a vector type or
// Real itself); us, uc, un: rows j-1, j, j+1 of u (same for v); qu, qv: the
// level n-1 (overwritten by the caller); ap .. ac: the coefficient rows.
template <bool Damped, typename V, typename Real>
[[gnu::always_inline]] inline void
update_lanes(const Real* __restrict us, const Real* __restrict uc, const Real* __restrict un,
             const Real* __restrict vs, const Real* __restrict vc, const Real* __restrict vn,
             const Real* __restrict qu, const Real* __restrict qv, const Real* __restrict keep,
             const Real* __restrict scale, const Real* __restrict ap, const Real* __restrict am,
             const Real* __restrict aq, const Real* __restrict ac, std::ptrdiff_t m, const V& C2, const V& cy,
             const V& kap, const V& rx, V& nu, V& nv) {
  V b, e, w, x, y, z, uN, uS, vN, vS, cp, cm, ch, cq;
  load(cp, ap + m);
  load(cm, am + m);
  load(ch, ac + m);
  // u: r-direction with the per-column weights, then z.
  load(b, uc + m);
  load(w, uc + m + 1);
  load(x, uc + m - 1);
  load(cq, aq + m);
  V lu = cp * (w - b) - cm * (b - x) - cq * b;
  const V b2 = b + b;
  load(uN, un + m);
  load(uS, us + m);
  lu = lu + cy * (uN - b2 + uS);
  // Mixed term of u from W = vN - vS at i+1, i-1, i.
  load(vN, vn + m);
  load(vS, vs + m);
  load(w, vn + m + 1);
  load(x, vs + m + 1);
  load(y, vn + m - 1);
  load(z, vs + m - 1);
  lu = lu + rx * (cp * (w - x) - cm * (y - z) - ch * (vN - vS));
  // Mixed term of v from Z = uN - uS.
  load(w, un + m + 1);
  load(x, us + m + 1);
  load(y, un + m - 1);
  load(z, us + m - 1);
  V lv = rx * (cp * (w - x) - cm * (y - z) + ch * (uN - uS));
  // v: r-direction, then z.
  load(e, vc + m);
  load(w, vc + m + 1);
  load(x, vc + m - 1);
  const V e2 = e + e;
  lv = kap * (cp * (w - e) - cm * (e - x)) + C2 * (vN - e2 + vS) + lv;
  lanes::leapfrog<Damped>(qu, qv, keep, scale, m, b2, e2, lu, lv, nu, nv);
}

// Lanes k of the pair (prev, cur) shifted by Shift towards higher columns:
// result[k] = prev[W - Shift + k] for k < Shift, cur[k - Shift] otherwise
// (valignq / vpermt2 and the like: one shuffle, no arithmetic).
template <int Shift, typename V, std::size_t... I>
[[gnu::always_inline]] inline void shift_in(V& out, const V& prev, const V& cur, std::index_sequence<I...>) {
  constexpr int W = static_cast<int>(sizeof...(I));
#if defined(__clang__)
  out = __builtin_shufflevector(prev, cur, (W - Shift + static_cast<int>(I))...);
#else
  using E = std::conditional_t<sizeof(prev[0]) == 8, long long, int>;
  typedef E M __attribute__((vector_size(sizeof(V))));
  out = __builtin_shuffle(prev, cur, M{(W - Shift + static_cast<int>(I))...});
#endif
}
// (Out parameters, not return values: vectors passed by value change the ABI between the versions.)
template <int Shift, int W, typename V>
[[gnu::always_inline]] inline void shift_in(V& out, const V& prev, const V& cur) {
  shift_in<Shift>(out, prev, cur, std::make_index_sequence<W>{});
}

// The differences a vector at columns m..m+W-1 hands to the next one, all
// taken at the columns i+1: du = u_{i+1} - u_i, dv = v_{i+1} - v_i,
// wz = vN_{i+1} - vS_{i+1} (W of the mixed term of u), zu = uN_{i+1} - uS_{i+1}.
// The next vector's (u - u-) at its column i is this du at i - 1, its W and
// W- are wz at i - 1 and i - 2: lane shifts of two consecutive vectors
// instead of a subtraction and two loads each. The same subtractions of
// the same values as update_lanes: the same bits.
template <typename V> struct Carry { V du, dv, wz, zu; };

// The carry a vector at column m needs, from the columns m-W..m-1: at m = 0
// inside the row's left padding (64 bytes, simulation.cpp `at`, as wide as
// the carried vectors), whose values only reach lanes that are shifted out.
template <int W, typename V, typename Real>
[[gnu::always_inline]] inline void carry_at(Carry<V>& c, const Real* us, const Real* uc, const Real* un,
                                            const Real* vs, const Real* vc, const Real* vn,
                                            std::ptrdiff_t m) {
  V a, b;
  load(a, uc + m - W + 1);
  load(b, uc + m - W);
  c.du = a - b;
  load(a, vc + m - W + 1);
  load(b, vc + m - W);
  c.dv = a - b;
  load(a, vn + m - W + 1);
  load(b, vs + m - W + 1);
  c.wz = a - b;
  load(a, un + m - W + 1);
  load(b, us + m - W + 1);
  c.zu = a - b;
}

// update_lanes over a vector of W lanes with the differences carried from
// the vector to the left (c, updated for the vector to the right): 25
// additions instead of 31, 18 loads instead of 24, 6 lane shifts.
template <int W, bool Damped, typename V, typename Real>
[[gnu::always_inline]] inline void
update_carried(const Real* __restrict us, const Real* __restrict uc, const Real* __restrict un,
               const Real* __restrict vs, const Real* __restrict vc, const Real* __restrict vn,
               const Real* __restrict qu, const Real* __restrict qv, const Real* __restrict keep,
               const Real* __restrict scale, const Real* __restrict ap, const Real* __restrict am,
               const Real* __restrict aq, const Real* __restrict ac, std::ptrdiff_t m, const V& C2,
               const V& cy, const V& kap, const V& rx, Carry<V>& c, V& nu, V& nv) {
  V b, e, w, x, uN, uS, vN, vS, cp, cm, ch, cq;
  load(cp, ap + m);
  load(cm, am + m);
  load(ch, ac + m);
  // u: r-direction with the per-column weights, then z.
  load(b, uc + m);
  load(w, uc + m + 1);
  load(cq, aq + m);
  const V du = w - b;
  V s1, s2;
  shift_in<1, W>(s1, c.du, du);
  V lu = cp * du - cm * s1 - cq * b;
  const V b2 = b + b;
  load(uN, un + m);
  load(uS, us + m);
  lu = lu + cy * (uN - b2 + uS);
  // Mixed term of u from W = vN - vS at i+1 (formed), i and i-1 (carried).
  load(vN, vn + m);
  load(vS, vs + m);
  load(w, vn + m + 1);
  load(x, vs + m + 1);
  const V wz = w - x;
  shift_in<1, W>(s1, c.wz, wz);
  shift_in<2, W>(s2, c.wz, wz);
  lu = lu + rx * (cp * wz - cm * s2 - ch * s1);
  // Mixed term of v from Z = uN - uS.
  load(w, un + m + 1);
  load(x, us + m + 1);
  const V zu = w - x;
  shift_in<1, W>(s1, c.zu, zu);
  shift_in<2, W>(s2, c.zu, zu);
  V lv = rx * (cp * zu - cm * s2 + ch * s1);
  // v: r-direction, then z.
  load(e, vc + m);
  load(w, vc + m + 1);
  const V dv = w - e;
  const V e2 = e + e;
  shift_in<1, W>(s1, c.dv, dv);
  lv = kap * (cp * dv - cm * s1) + C2 * (vN - e2 + vS) + lv;
  lanes::leapfrog<Damped>(qu, qv, keep, scale, m, b2, e2, lu, lv, nu, nv);
  c = {du, dv, wz, zu};
}

template <int W, bool Damped, typename Real>
[[gnu::always_inline]] inline void
row_lanes(const Real* pu, const Real* pv, Real* qu, Real* qv, const Real* keep, const Real* scale,
          const RowCoefficients<Real>& c, int i0, int i1, std::ptrdiff_t S) {
  using V = typename lanes::Lanes<Real, W>::type;
  const Real *us = pu - S, *un = pu + S, *vs = pv - S, *vn = pv + S;
  // Local copies: loaded once, not from the struct in every iteration.
  const Real *ap = c.ap, *am = c.am, *aq = c.aq, *ac = c.ac;
  const std::ptrdiff_t n = i1 - i0;
  if (n < W) {
    for (std::ptrdiff_t m = i0; m < i1; ++m) {
      Real nu, nv;
      update_lanes<Damped, Real>(us, pu, un, vs, pv, vn, qu, qv, keep, scale, ap, am, aq, ac, m, c.C2, c.cu_y,
                                 c.kappa, c.rx, nu, nv);
      qu[m] = nu;
      qv[m] = nv;
    }
  } else {
    const V C2 = c.C2 + V{}, cy = c.cu_y + V{}, kap = c.kappa + V{}, rx = c.rx + V{};
    // The last W columns first, from level n-1: the loop's last vector may
    // overlap them and overwrite it there (with the same new values).
    const std::ptrdiff_t last = i1 - W;
    V tu{}, tv{};
    const bool tail = n % W != 0;
    if (tail)
      update_lanes<Damped, V>(us, pu, un, vs, pv, vn, qu, qv, keep, scale, ap, am, aq, ac, last, C2, cy, kap,
                              rx, tu, tv);
    // AVX-512 (64-byte vectors): the differences carried along the row
    // (update_carried), a lane shift being one instruction there. The
    // narrower versions form them anew in every vector: a shift across the
    // two 128-bit halves of an AVX2 vector takes two instructions, and the
    // AVX2 loop ran 4 % more instructions carried (callgrind, 200 x 200).
    constexpr bool carried = W * sizeof(Real) == 64;
    [[maybe_unused]] Carry<V> carry;
    if constexpr (carried) carry_at<W>(carry, us, pu, un, vs, pv, vn, i0);
    for (std::ptrdiff_t m = i0; m <= last; m += W) {
      V nu, nv;
      if constexpr (carried)
        update_carried<W, Damped, V>(us, pu, un, vs, pv, vn, qu, qv, keep, scale, ap, am, aq, ac, m, C2, cy,
                                     kap, rx, carry, nu, nv);
      else
        update_lanes<Damped, V>(us, pu, un, vs, pv, vn, qu, qv, keep, scale, ap, am, aq, ac, m, C2, cy, kap,
                                rx, nu, nv);
      store(qu + m, nu);
      store(qv + m, nv);
    }
    if (tail) {
      store(qu + last, tu);
      store(qv + last, tv);
    }
  }
  if (i0 == 0 && i1 > 0) qu[0] = 0; // u = 0 on the axis
}

// Two rows, j (at pu) and j + 1 (at pu + S), undamped, in one sweep along r
// (AVX-512, carried): each vector's coefficients loaded once for both rows
// and the shared field rows (j and j + 1) read once; each row's values
// formed by the same operations as row_lanes: the same bits.
template <int W, typename Real>
[[gnu::always_inline]] inline void row_pair(const Real* pu, const Real* pv, Real* qu, Real* qv,
                                            const RowCoefficients<Real>& c, int i0, int i1,
                                            std::ptrdiff_t S) {
  using V = typename lanes::Lanes<Real, W>::type;
  const std::ptrdiff_t n = i1 - i0;
  const Real* none = nullptr;
  if constexpr (W * sizeof(Real) != 64) {
    row_lanes<W, false>(pu, pv, qu, qv, none, none, c, i0, i1, S);
    row_lanes<W, false>(pu + S, pv + S, qu + S, qv + S, none, none, c, i0, i1, S);
    return;
  } else {
    if (n < W) {
      row_lanes<W, false>(pu, pv, qu, qv, none, none, c, i0, i1, S);
      row_lanes<W, false>(pu + S, pv + S, qu + S, qv + S, none, none, c, i0, i1, S);
      return;
    }
    const Real *us = pu - S, *un = pu + S, *vs = pv - S, *vn = pv + S;
    const Real *un2 = un + S, *vn2 = vn + S;
    Real *qu1 = qu + S, *qv1 = qv + S;
    const Real *ap = c.ap, *am = c.am, *aq = c.aq, *ac = c.ac;
    const V C2 = c.C2 + V{}, cy = c.cu_y + V{}, kap = c.kappa + V{}, rx = c.rx + V{};
    const std::ptrdiff_t last = i1 - W;
    V tu{}, tv{}, tu1{}, tv1{};
    const bool tail = n % W != 0;
    if (tail) {
      update_lanes<false, V>(us, pu, un, vs, pv, vn, qu, qv, none, none, ap, am, aq, ac, last, C2, cy, kap,
                             rx, tu, tv);
      update_lanes<false, V>(pu, un, un2, pv, vn, vn2, qu1, qv1, none, none, ap, am, aq, ac, last, C2, cy,
                             kap, rx, tu1, tv1);
    }
    Carry<V> c0, c1;
    carry_at<W>(c0, us, pu, un, vs, pv, vn, i0);
    carry_at<W>(c1, pu, un, un2, pv, vn, vn2, i0);
    for (std::ptrdiff_t m = i0; m <= last; m += W) {
      V nu, nv, nu1, nv1;
      update_carried<W, false, V>(us, pu, un, vs, pv, vn, qu, qv, none, none, ap, am, aq, ac, m, C2, cy, kap,
                                  rx, c0, nu, nv);
      update_carried<W, false, V>(pu, un, un2, pv, vn, vn2, qu1, qv1, none, none, ap, am, aq, ac, m, C2, cy,
                                  kap, rx, c1, nu1, nv1);
      store(qu + m, nu);
      store(qv + m, nv);
      store(qu1 + m, nu1);
      store(qv1 + m, nv1);
    }
    if (tail) {
      store(qu + last, tu);
      store(qv + last, tv);
      store(qu1 + last, tu1);
      store(qv1 + last, tv1);
    }
    if (i0 == 0) qu[0] = qu1[0] = 0; // u = 0 on the axis
  }
}

template <int W, typename Real>
[[gnu::always_inline]] inline void
row_kernel(const Real* pu, const Real* pv, Real* qu, Real* qv, const Real* keep, const Real* scale,
           const RowCoefficients<Real>& c, int i0, int i1, std::ptrdiff_t S) {
  if (keep == nullptr)
    row_lanes<W, false>(pu, pv, qu, qv, keep, scale, c, i0, i1, S);
  else
    row_lanes<W, true>(pu, pv, qu, qv, keep, scale, c, i0, i1, S);
}

#ifdef INDENTLAB_FUNCTION_MULTIVERSIONING
#define INDENTLAB_AXISYM_ROW_VERSION(TARGET, BYTES)                                                          \
  __attribute__((target(TARGET))) void row_version(                                                          \
      const double* pu, const double* pv, double* qu, double* qv, const double* keep, const double* scale,   \
      const RowCoefficients<double>& c, int i0, int i1, std::ptrdiff_t S) {                                  \
    row_kernel<(BYTES) / 8>(pu, pv, qu, qv, keep, scale, c, i0, i1, S);                                      \
  }                                                                                                          \
  __attribute__((target(TARGET))) void row_version(                                                          \
      const float* pu, const float* pv, float* qu, float* qv, const float* keep, const float* scale,         \
      const RowCoefficients<float>& c, int i0, int i1, std::ptrdiff_t S) {                                   \
    row_kernel<(BYTES) / 4>(pu, pv, qu, qv, keep, scale, c, i0, i1, S);                                      \
  }                                                                                                          \
  __attribute__((target(TARGET))) void pair_version(const double* pu, const double* pv, double* qu,          \
                                                    double* qv, const RowCoefficients<double>& c, int i0,    \
                                                    int i1, std::ptrdiff_t S) {                              \
    row_pair<(BYTES) / 8>(pu, pv, qu, qv, c, i0, i1, S);                                                     \
  }                                                                                                          \
  __attribute__((target(TARGET))) void pair_version(const float* pu, const float* pv, float* qu, float* qv,  \
                                                    const RowCoefficients<float>& c, int i0, int i1,         \
                                                    std::ptrdiff_t S) {                                      \
    row_pair<(BYTES) / 4>(pu, pv, qu, qv, c, i0, i1, S);                                                     \
  }
INDENTLAB_AXISYM_ROW_VERSION("default", 16)
INDENTLAB_AXISYM_ROW_VERSION("arch=x86-64-v3", 32)
INDENTLAB_AXISYM_ROW_VERSION("arch=x86-64-v4", 64)
#undef INDENTLAB_AXISYM_ROW_VERSION
#else
void row_version(const double* pu, const double* pv, double* qu, double* qv, const double* keep,
                 const double* scale, const RowCoefficients<double>& c, int i0, int i1, std::ptrdiff_t S) {
  row_kernel<2>(pu, pv, qu, qv, keep, scale, c, i0, i1, S);
}
void row_version(const float* pu, const float* pv, float* qu, float* qv, const float* keep,
                 const float* scale, const RowCoefficients<float>& c, int i0, int i1, std::ptrdiff_t S) {
  row_kernel<4>(pu, pv, qu, qv, keep, scale, c, i0, i1, S);
}
void pair_version(const double* pu, const double* pv, double* qu, double* qv,
                  const RowCoefficients<double>& c, int i0, int i1, std::ptrdiff_t S) {
  row_pair<2>(pu, pv, qu, qv, c, i0, i1, S);
}
void pair_version(const float* pu, const float* pv, float* qu, float* qv, const RowCoefficients<float>& c,
                  int i0, int i1, std::ptrdiff_t S) {
  row_pair<4>(pu, pv, qu, qv, c, i0, i1, S);
}
#endif

} // namespace

namespace axisym {
// The dispatch (an ifunc on x86-64 with GCC) resolved in this file, where the versions are.
void interior_row_sweep(const double* pu, const double* pv, double* qu, double* qv, const double* keep,
                        const double* scale, const RowCoefficients<double>& c, int i0, int i1,
                        std::ptrdiff_t S) {
  row_version(pu, pv, qu, qv, keep, scale, c, i0, i1, S);
}
void interior_row_sweep(const float* pu, const float* pv, float* qu, float* qv, const float* keep,
                        const float* scale, const RowCoefficients<float>& c, int i0, int i1,
                        std::ptrdiff_t S) {
  row_version(pu, pv, qu, qv, keep, scale, c, i0, i1, S);
}
void interior_row_pair_sweep(const double* pu, const double* pv, double* qu, double* qv,
                             const RowCoefficients<double>& c, int i0, int i1, std::ptrdiff_t S) {
  pair_version(pu, pv, qu, qv, c, i0, i1, S);
}
void interior_row_pair_sweep(const float* pu, const float* pv, float* qu, float* qv,
                             const RowCoefficients<float>& c, int i0, int i1, std::ptrdiff_t S) {
  pair_version(pu, pv, qu, qv, c, i0, i1, S);
}
} // namespace axisym

AxisymColumns::AxisymColumns(int nr) : cp(nr), cm(nr), ch(nr), q(nr), rho(nr) {
  for (int i = 0; i < nr; ++i) {
    if (i == 0) {
      cp[0] = 4.0; // r_{1/2} / rho_0 = (h/2) / (h/8)
      cm[0] = ch[0] = q[0] = 0.0;
      rho[0] = 0.125;
      continue;
    }
    const double di = i;
    cp[i] = (di + 0.5) / di;
    cm[i] = (di - 0.5) / di;
    ch[i] = 1.0 / di;
    q[i] = 1.0 / (di * di);
    rho[i] = di;
  }
}

AxisymOperator::AxisymOperator(int nr, int nz, double h, double kappa)
    : nr_(nr), nz_(nz), h_(h), kappa_(kappa), col_(std::max(nr, 1)) {
  INDENTLAB_VERIFY(nr >= 2 && nr <= 1 << 16, "nr", "nr must be in [2, 65536], got " << nr);
  INDENTLAB_VERIFY(nz >= 2 && nz <= 1 << 16, "nz", "nz must be in [2, 65536], got " << nz);
  INDENTLAB_VERIFY(h > 0.0 && std::isfinite(h), "h", "h must be in (0, inf), got " << h);
  INDENTLAB_VERIFY(kappa > 0.0 && kappa <= 0.5, "kappa", "kappa must be in (0, 0.5], got " << kappa);
}

void AxisymOperator::apply(const std::vector<double>& u, const std::vector<double>& v,
                           std::vector<double>& Lu, std::vector<double>& Lv) const {
  const size_t n = static_cast<size_t>(nr_) * nz_;
  INDENTLAB_VERIFY(u.size() == n && v.size() == n, "u", "u and v must have nz*nr = " << n << " values");
  // Padded copy: ghost column on both sides, clamped ghost row below; the
  // left ghost is multiplied by cm_0 = 0 and stays 0.
  const int S = nr_ + 2;
  std::vector<double> pu(static_cast<size_t>(S) * (nz_ + 1), 0.0), pv(pu.size(), 0.0);
  auto at = [S](int i, int j) { return static_cast<size_t>(j) * S + static_cast<size_t>(i + 1); };
  for (int j = 0; j < nz_; ++j)
    for (int i = 0; i < nr_; ++i) {
      pu[at(i, j)] = i == 0 ? 0.0 : u[static_cast<size_t>(j) * nr_ + i];
      pv[at(i, j)] = v[static_cast<size_t>(j) * nr_ + i];
    }
  Lu.assign(n, 0.0);
  Lv.assign(n, 0.0);
  // The kernels return dt^2 L w; with dt = h, C2 = 1 and the result is h^2 L w.
  const double C2 = 1.0, cu_y = kappa_, cxy = 0.25 * (1.0 - kappa_), lam = 1.0 - 2.0 * kappa_;
  const double r = 1.0 / (h_ * h_);
  for (int j = 0; j < nz_; ++j)
    for (int i = 0; i < nr_; ++i) {
      double lu = 0, lv = 0;
      const size_t k = at(i, j);
      if (j == 0)
        axisym::surface_accel(pu.data(), pv.data(), k, S, col_.cp[i], col_.cm[i], col_.ch[i], col_.q[i], C2,
                              kappa_, lam, lu, lv);
      else
        axisym::interior_accel(pu.data(), pv.data(), k, S, col_.cp[i], col_.cm[i], col_.ch[i], col_.q[i], C2,
                               cu_y, cxy, lu, lv);
      const size_t o = static_cast<size_t>(j) * nr_ + i;
      Lu[o] = i == 0 ? 0.0 : lu * r;
      Lv[o] = lv * r;
    }
}

std::vector<double> AxisymOperator::mass_weights() const {
  std::vector<double> w(static_cast<size_t>(nr_) * nz_);
  for (int j = 0; j < nz_; ++j)
    for (int i = 0; i < nr_; ++i)
      w[static_cast<size_t>(j) * nr_ + i] = col_.rho[i] * (j == 0 ? 0.5 : 1.0);
  return w;
}

double AxisymOperator::potential_energy(const std::vector<double>& u, const std::vector<double>& v) const {
  const size_t n = static_cast<size_t>(nr_) * nz_;
  INDENTLAB_VERIFY(u.size() == n && v.size() == n, "u", "u and v must have nz*nr = " << n << " values");
  const double h = h_, kappa = kappa_, lam = 1.0 - 2.0 * kappa_;
  // Values with the clamped far column / row and u = 0 on the axis.
  auto U = [&](int i, int j) {
    return i <= 0 || i >= nr_ || j >= nz_ ? 0.0 : u[static_cast<size_t>(j) * nr_ + i];
  };
  auto V = [&](int i, int j) {
    return i < 0 || i >= nr_ || j >= nz_ ? 0.0 : v[static_cast<size_t>(j) * nr_ + i];
  };
  auto r_at = [h](double idx) { return idx * h; };
  auto rho = [&](int i) { return i == 0 ? h / 8.0 : r_at(i); };
  double E = 0;
  for (int j = 0; j < nz_; ++j) {
    const double Hj = (j == 0 ? 0.5 : 1.0) * h;
    for (int i = 0; i < nr_; ++i) {
      const double dru = (U(i + 1, j) - U(i, j)) / h, drv = (V(i + 1, j) - V(i, j)) / h;
      E += Hj * r_at(i + 0.5) * h * 0.5 * (dru * dru + kappa * drv * drv);
      if (i >= 1) E += Hj * h * U(i, j) * U(i, j) / (2.0 * r_at(i));
    }
  }
  for (int j = 0; j < nz_; ++j) { // z-edge between rows j and j + 1 (row nz clamped)
    auto ubar = [&](int i) { return 0.5 * (U(i, j) + U(i, j + 1)); };
    auto vbar = [&](int i) { return 0.5 * (V(i, j) + V(i, j + 1)); };
    for (int i = 0; i < nr_; ++i) {
      const double dzu = (U(i, j + 1) - U(i, j)) / h, dzv = (V(i, j + 1) - V(i, j)) / h;
      E += h * rho(i) * h * 0.5 * (dzv * dzv + kappa * dzu * dzu);
      const double P =
          i == 0 ? r_at(0.5) * ubar(1) / (2.0 * h)
                 : (r_at(i + 0.5) * ubar(i + 1) - r_at(i - 0.5) * ubar(i - 1)) / (2.0 * h) + 0.5 * ubar(i);
      E += h * h * lam * dzv * P;
      if (i >= 1) {
        const double Q =
            (r_at(i + 0.5) * vbar(i + 1) - r_at(i - 0.5) * vbar(i - 1)) / (2.0 * h) - 0.5 * vbar(i);
        E += h * h * kappa * dzu * Q;
      }
    }
  }
  return E;
}

namespace {

// h^2 lambda_max of -L on an nr x nz corner grid (h = 1): the symmetric
// matrix M^{1/2} (-L) M^{-1/2} over the unknowns (v everywhere, u off the axis).
double corner_lambda_max(double kappa, int nr, int nz) {
  const AxisymOperator op(nr, nz, 1.0, kappa);
  const std::vector<double> w = op.mass_weights();
  std::vector<int> comp, node; // unknown -> (0 = u, 1 = v), node index
  for (int k = 0; k < nr * nz; ++k) {
    if (k % nr != 0) {
      comp.push_back(0);
      node.push_back(k);
    }
    comp.push_back(1);
    node.push_back(k);
  }
  const int n = static_cast<int>(comp.size());
  Eigen::MatrixXd A(n, n);
  std::vector<double> u(static_cast<size_t>(nr) * nz, 0.0), v(u.size(), 0.0), Lu, Lv;
  for (int c = 0; c < n; ++c) {
    (comp[c] == 0 ? u : v)[node[c]] = 1.0;
    op.apply(u, v, Lu, Lv);
    (comp[c] == 0 ? u : v)[node[c]] = 0.0;
    for (int r = 0; r < n; ++r) {
      const double Lrc = -(comp[r] == 0 ? Lu : Lv)[node[r]];
      A(r, c) = std::sqrt(w[node[r]]) * Lrc / std::sqrt(w[node[c]]);
    }
  }
  const Eigen::MatrixXd H = 0.5 * (A + A.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H, Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff();
}

// h^2 lambda_max of the deep axis chain: interior rows with the z-mode
// e^{i k z} (a = 2 - 2 cos k, s = sin k), columns i = 0..nr-1 (clamped at nr):
//   -L_u = -[cp (U+ - U) - cm (U - U-) - q U] + kappa a U - i s (1-kappa)/2 [cp V+ - cm V- - ch V]
//   -L_v = -kappa [cp (V+ - V) - cm (V - V-)] + a V - i s (1-kappa)/2 [cp U+ - cm U- + ch U]
// self-adjoint for the weights rho_i; U_0 = 0.
double axis_chain_lambda_max(double kappa, double k, int nr) {
  using C = std::complex<double>;
  const AxisymColumns col(nr);
  const double a = 2.0 - 2.0 * std::cos(k), s = std::sin(k);
  const C is(0.0, s * 0.5 * (1.0 - kappa));
  const int n = 2 * nr - 1; // V_0, then (U_i, V_i) for i >= 1
  auto U = [](int i) { return 2 * i - 1; };
  auto V = [](int i) { return i == 0 ? 0 : 2 * i; };
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(n, n);
  for (int i = 0; i < nr; ++i) {
    const double cp = col.cp[i], cm = col.cm[i], ch = col.ch[i], q = col.q[i];
    // v row
    A(V(i), V(i)) += kappa * (cp + cm) + a;
    if (i + 1 < nr) A(V(i), V(i + 1)) += -kappa * cp;
    if (i >= 1) A(V(i), V(i - 1)) += -kappa * cm;
    if (i + 1 < nr) A(V(i), U(i + 1)) += -is * cp;
    if (i >= 2) A(V(i), U(i - 1)) += is * cm;
    if (i >= 1) A(V(i), U(i)) += -is * ch;
    if (i == 0) continue;
    // u row
    A(U(i), U(i)) += cp + cm + q + kappa * a;
    if (i + 1 < nr) A(U(i), U(i + 1)) += -cp;
    if (i >= 2) A(U(i), U(i - 1)) += -cm;
    if (i + 1 < nr) A(U(i), V(i + 1)) += -is * cp;
    A(U(i), V(i - 1)) += is * cm;
    A(U(i), V(i)) += is * ch;
  }
  Eigen::VectorXd sq(n);
  for (int i = 0; i < nr; ++i) {
    sq(V(i)) = std::sqrt(col.rho[i]);
    if (i >= 1) sq(U(i)) = std::sqrt(col.rho[i]);
  }
  const Eigen::MatrixXcd B = sq.asDiagonal() * A * sq.cwiseInverse().asDiagonal();
  const Eigen::MatrixXcd H = 0.5 * (B + B.adjoint());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(H, Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff();
}

double axis_chain_sup(double kappa, int nr) {
  constexpr int samples = 32;
  const double pi = std::numbers::pi;
  double best = 0, best_k = pi;
  for (int m = 0; m <= samples; ++m) {
    const double k = pi * m / samples, l = axis_chain_lambda_max(kappa, k, nr);
    if (l > best) {
      best = l;
      best_k = k;
    }
  }
  double lo = std::max(0.0, best_k - pi / samples), hi = std::min(pi, best_k + pi / samples);
  for (int it = 0; it < 30; ++it) { // ternary search of the (locally unimodal) maximum
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (axis_chain_lambda_max(kappa, m1, nr) < axis_chain_lambda_max(kappa, m2, nr))
      lo = m1;
    else
      hi = m2;
  }
  return std::max(best, axis_chain_lambda_max(kappa, 0.5 * (lo + hi), nr));
}

} // namespace

double axisym_corner_lambda_max(double kappa, int nr, int nz) {
  return corner_lambda_max(kappa, nr, nz);
}

double axisym_chain_lambda_max(double kappa, double kz, int nr) {
  return axis_chain_lambda_max(kappa, kz, nr);
}

double axisym_courant_limit(double kappa) {
  INDENTLAB_VERIFY(kappa > 0.0 && kappa <= 0.5, "kappa", "kappa must be in (0, 0.5], got " << kappa);
  static std::mutex mutex;
  static std::map<double, double> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(kappa);
  if (it != cache.end()) return it->second;
  // Modes at the surface and the axis (corner grid), along the axis at depth
  // (z-Fourier chain), far from the axis (the plane closure's bound).
  const double lmax = std::max(corner_lambda_max(kappa, 16, 12), axis_chain_sup(kappa, 32));
  const double limit = std::min(sbp_courant_limit(kappa), 2.0 / std::sqrt(lmax));
  if (cache.size() > 4096) cache.clear();
  cache.emplace(kappa, limit);
  return limit;
}

} // namespace indentlab
