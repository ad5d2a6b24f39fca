// Time stepping of the half-space (docs/method.md sections 3 and 4).
//
// Dimensionless form (section 2, c1 = 1, rho = 1, lam + 2 mu = 1):
//   u_tt = u_xx + kappa u_yy + (1 - kappa) v_xy
//   v_tt = kappa v_xx + v_yy + (1 - kappa) u_xy
// Leapfrog: w^{n+1} = 2 w^n - w^{n-1} + dt^2 L w^n, written in place over
// w^{n-1}. With a damping layer (coefficient g, units 1/time) the update is
// w^{n+1} = (2 w^n - (1 - g dt/2) w^{n-1} + dt^2 L w^n) / (1 + g dt/2).
//
// Storage: one array per component and level, rows j = 0..ny (row ny is a
// clamped ghost row), each row has a ghost column on both sides: index
// j*S + i + L, L values per 64-byte cache line (8 double, 16 float), S =
// nx + 2 rounded up to a multiple of L, arrays 64-byte aligned: every row
// starts on a cache line (aligned vector loads of the centre values and
// aligned stores in the row kernel). The left ghost holds the mirror image
// of column 1 (u odd, v even in x: section 3.3), the right ghost stays 0;
// the padding between them is never read.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <new>
#include <numbers>
#include <sstream>
#include <type_traits>
#include <utility>

#include <sys/mman.h>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif
#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

#include "geometry_axisym.hpp"
#include "impact.hpp"
#include "indentlab/axisymmetric.hpp"
#include "indentlab/error.hpp"
#include "indentlab/punch.hpp"
#include "indentlab/simulation.hpp"
#include "row_lanes.hpp"

namespace indentlab {

namespace {

// Cells beyond the front c1 t + margin that the active region keeps
// (issue 5, item 4: work only where waves can have reached). The discrete solution ahead of the physical
// front decays faster than exponentially; 16 cells keep the difference from a
// full-domain run at round-off (ActiveRegion.MatchesFullDomain).
constexpr int kActiveMargin = 16;

// Cells per step below which the sweep runs on one thread.
constexpr double kParallelCells = 1.0e5;

// Fit X from the gaps g1 < g2 < g3 at x1, x1 + h, x1 + 2h, assuming
// g ~ (x - X)^q: q from collinearity of g^(1/q), clamped to [1, 3]; falls
// back to q = 3/2 (the sub-Rayleigh edge, gap ~ (x - X)^{3/2}) when the
// three gaps do not determine it.
double fit_edge(double x1, double h, double g1, double g2, double g3) {
  if (!(g1 > 0.0) || !(g2 > g1)) return std::numeric_limits<double>::quiet_NaN();
  double q = 1.5;
  if (g3 > g2) {
    auto bend = [&](double qq) {
      return std::pow(g2, 1 / qq) - 0.5 * (std::pow(g1, 1 / qq) + std::pow(g3, 1 / qq));
    };
    double lo = 1.0, hi = 3.0;
    const double flo = bend(lo), fhi = bend(hi);
    if (flo * fhi < 0.0) {
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((bend(mid) < 0.0) == (flo < 0.0) ? lo : hi) = mid;
      }
      q = 0.5 * (lo + hi);
    } else {
      q = std::abs(flo) < std::abs(fhi) ? 1.0 : 3.0;
    }
  }
  const double s1 = std::pow(g1, 1 / q), s2 = std::pow(g2, 1 / q);
  return x1 - s1 * h / (s2 - s1);
}

// Row kernels (docs/method.md section 3.1), one function per row. The loop
// is written over explicit vectors of W lanes (GCC/Clang vector extensions,
// unaligned loads and stores through memcpy) from six row pointers (rows
// j-1, j, j+1 of u and v): the compiler's own vectorisation of the same
// loop kept one address register per neighbour (20 streams) and spilled
// them to the stack (AVX-512 build: 60 instructions per 8 updates before,
// 45 now; AVX2 build: 13.3 instructions per update before, 11.6 now). On x86-64 with GCC the function is
// built for the baseline (SSE2, 16-byte vectors), x86-64-v3 (AVX2, 32 bytes) and x86-64-v4 (AVX-512, 64
// bytes), and the loader picks the best one the CPU has (function
// multiversioning, an ifunc): a portable binary runs at the machine's vector
// width. The solver is built without contraction to FMA (-ffp-contract=off),
// and each lane does the operations of the scalar expression in its order,
// so all versions give the same bits.
// (Lanes, load, store: row_lanes.hpp, shared with the r-z row.)
using lanes::Lanes;
using lanes::load;
using lanes::store;

// New values of both components at columns m..m+lanes-1 of one row (V a
// vector type or Real itself); us, uc, un: rows j-1, j, j+1 of u (same for
// v); q: the level n-1 (overwritten by the caller). Undamped:
//   w_new = 2 w - w_old + dt^2 L w,
// damped (keep and scale per column):
//   w_new = (2 w - keep w_old + dt^2 L w) * scale,
// dt^2 L u = C2 (u_{i+1} - 2u + u_{i-1}) + cy (u_{j+1} - 2u + u_{j-1})
//          + cxy (v_{i+1,j+1} - v_{i-1,j+1} - v_{i+1,j-1} + v_{i-1,j-1}),
// dt^2 L v the same with C2 and cy exchanged and u, v exchanged;
// C2 = (dt/h)^2, cy = kappa C2, cxy = (1 - kappa) C2 / 4.
template <bool Damped, typename V, typename Real>
[[gnu::always_inline]] inline void
update_lanes(const Real* __restrict us, const Real* __restrict uc, const Real* __restrict un,
             const Real* __restrict vs, const Real* __restrict vc, const Real* __restrict vn,
             const Real* __restrict qu, const Real* __restrict qv, const Real* __restrict keep,
             const Real* __restrict scale, std::ptrdiff_t m, const V& C2, const V& cy, const V& cxy, V& nu,
             V& nv) {
  V b, e, w, x, y, z;
  load(b, uc + m);
  const V b2 = b + b;
  load(w, uc + m + 1);
  load(x, uc + m - 1);
  load(y, un + m);
  load(z, us + m);
  V lu = C2 * (w - b2 + x) + cy * (y - b2 + z);
  load(w, vn + m + 1);
  load(x, vn + m - 1);
  load(y, vs + m + 1);
  load(z, vs + m - 1);
  lu = lu + cxy * (w - x - y + z);
  load(e, vc + m);
  const V e2 = e + e;
  load(w, vc + m + 1);
  load(x, vc + m - 1);
  load(y, vn + m);
  load(z, vs + m);
  V lv = cy * (w - e2 + x) + C2 * (y - e2 + z);
  load(w, un + m + 1);
  load(x, un + m - 1);
  load(y, us + m + 1);
  load(z, us + m - 1);
  lv = lv + cxy * (w - x - y + z);
  lanes::leapfrog<Damped>(qu, qv, keep, scale, m, b2, e2, lu, lv, nu, nv);
}

// Columns [i0, i1) of one interior row with W lanes; pu, pv, qu, qv point at
// column 0 of the row, S is the row stride.
template <int W, bool Damped, typename Real>
[[gnu::always_inline]] inline void row_lanes(const Real* pu, const Real* pv, Real* qu, Real* qv,
                                             const Real* keep, const Real* scale, int i0, int i1,
                                             std::ptrdiff_t S, Real C2, Real cy, Real cxy) {
  using V = typename Lanes<Real, W>::type;
  const Real *us = pu - S, *un = pu + S, *vs = pv - S, *vn = pv + S;
  const std::ptrdiff_t n = i1 - i0;
  if (n < W) {
    for (std::ptrdiff_t m = i0; m < i1; ++m) {
      Real nu, nv;
      update_lanes<Damped, Real>(us, pu, un, vs, pv, vn, qu, qv, keep, scale, m, C2, cy, cxy, nu, nv);
      qu[m] = nu;
      qv[m] = nv;
    }
    return;
  }
  const V C2v = C2 + V{}, cyv = cy + V{}, cxyv = cxy + V{};
  // The last W columns first, from level n-1: the loop's last vector may
  // overlap them and overwrite it there (with the same new values).
  const std::ptrdiff_t last = i1 - W;
  V tu{}, tv{};
  const bool tail = n % W != 0;
  if (tail)
    update_lanes<Damped, V>(us, pu, un, vs, pv, vn, qu, qv, keep, scale, last, C2v, cyv, cxyv, tu, tv);
  for (std::ptrdiff_t m = i0; m <= last; m += W) {
    V nu, nv;
    update_lanes<Damped, V>(us, pu, un, vs, pv, vn, qu, qv, keep, scale, m, C2v, cyv, cxyv, nu, nv);
    store(qu + m, nu);
    store(qv + m, nv);
  }
  if (tail) {
    store(qu + last, tu);
    store(qv + last, tv);
  }
}

// Columns [i0, i1) of one interior row; pu, pv, qu, qv point at column 0 of
// the row (at(0, j)), S is the row stride; keep == nullptr: undamped, else
// the damping layer (keep and scale indexed by column).
template <int W, typename Real>
[[gnu::always_inline]] inline void row_kernel(const Real* pu, const Real* pv, Real* qu, Real* qv,
                                              const Real* keep, const Real* scale, int i0, int i1,
                                              std::ptrdiff_t S, Real C2, Real cy, Real cxy) {
  if (keep == nullptr)
    row_lanes<W, false>(pu, pv, qu, qv, keep, scale, i0, i1, S, C2, cy, cxy);
  else
    row_lanes<W, true>(pu, pv, qu, qv, keep, scale, i0, i1, S, C2, cy, cxy);
}

#ifdef INDENTLAB_FUNCTION_MULTIVERSIONING
#define INDENTLAB_ROW_VERSION(TARGET, BYTES)                                                                 \
  __attribute__((target(TARGET))) void interior_row(                                                         \
      const double* pu, const double* pv, double* qu, double* qv, const double* keep, const double* scale,   \
      int i0, int i1, std::ptrdiff_t S, double C2, double cy, double cxy) {                                  \
    row_kernel<(BYTES) / 8>(pu, pv, qu, qv, keep, scale, i0, i1, S, C2, cy, cxy);                            \
  }                                                                                                          \
  __attribute__((target(TARGET))) void interior_row(const float* pu, const float* pv, float* qu, float* qv,  \
                                                    const float* keep, const float* scale, int i0, int i1,   \
                                                    std::ptrdiff_t S, float C2, float cy, float cxy) {       \
    row_kernel<(BYTES) / 4>(pu, pv, qu, qv, keep, scale, i0, i1, S, C2, cy, cxy);                            \
  }
INDENTLAB_ROW_VERSION("default", 16)
INDENTLAB_ROW_VERSION("arch=x86-64-v3", 32)
INDENTLAB_ROW_VERSION("arch=x86-64-v4", 64)
#undef INDENTLAB_ROW_VERSION
#else
// Real is deduced from the field rows only: keep and scale may be nullptr.
template <typename Real>
void interior_row(const Real* pu, const Real* pv, Real* qu, Real* qv, const std::type_identity_t<Real>* keep,
                  const std::type_identity_t<Real>* scale, int i0, int i1, std::ptrdiff_t S,
                  std::type_identity_t<Real> C2, std::type_identity_t<Real> cy,
                  std::type_identity_t<Real> cxy) {
  row_kernel<16 / static_cast<int>(sizeof(Real))>(pu, pv, qu, qv, keep, scale, i0, i1, S, C2, cy, cxy);
}
#endif

// A field array of fixed size, zero at construction without touching its
// memory: large arrays come straight from mmap (zero pages, faulted in when
// first written, so rows and columns outside the active region cost neither
// time nor memory) with transparent huge pages asked for (one fault per
// 2 MiB instead of per 4 KiB); small ones from aligned_alloc, zeroed. Both
// are 64-byte aligned. Copies are deep.
template <typename Real> class ZeroArray {
public:
  ZeroArray() = default;
  explicit ZeroArray(size_t n) : n_(n) {
    if (n_ == 0) return;
    const size_t bytes = n_ * sizeof(Real);
    if (bytes >= kMapBytes) {
      void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
      madvise(p, bytes, MADV_HUGEPAGE); // advice only: failure is harmless
#endif
      p_ = static_cast<Real*>(p);
    } else {
      const size_t lines = (bytes + 63) / 64;
      p_ = static_cast<Real*>(std::aligned_alloc(64, lines * 64));
      if (p_ == nullptr) throw std::bad_alloc();
      std::memset(p_, 0, lines * 64);
    }
  }
  ZeroArray(const ZeroArray& o) : ZeroArray(o.n_) {
    if (n_ > 0) std::memcpy(p_, o.p_, n_ * sizeof(Real));
  }
  ZeroArray(ZeroArray&& o) noexcept : p_(std::exchange(o.p_, nullptr)), n_(std::exchange(o.n_, 0)) {}
  ZeroArray& operator=(ZeroArray o) noexcept {
    std::swap(p_, o.p_);
    std::swap(n_, o.n_);
    return *this;
  }
  ~ZeroArray() {
    if (p_ == nullptr) return;
    if (n_ * sizeof(Real) >= kMapBytes)
      munmap(p_, n_ * sizeof(Real));
    else
      std::free(p_);
  }
  Real* data() {
    return p_;
  }
  const Real* data() const {
    return p_;
  }
  Real& operator[](size_t k) {
    return p_[k];
  }
  const Real& operator[](size_t k) const {
    return p_[k];
  }
  size_t size() const {
    return n_;
  }

private:
  static constexpr size_t kMapBytes = size_t(1) << 20;
  Real* p_ = nullptr;
  size_t n_ = 0;
};
// Denormals flushed to zero while rows are swept (x86-64: FTZ and DAZ in
// the thread's MXCSR, restored on leaving the scope). The discrete wave's
// precursor ahead of the front decays faster than exponentially and its tail
// passes through the denormal range (below 2.2e-308 in double, 1.2e-38 in
// float), where x86 arithmetic takes microcode assists: 20-30 % of a
// whole-grid sweep's time in double, 30-45 % in float (docs/performance.md).
// Flushed values are below any value the results resolve: double results
// are unchanged to the last bit in every case compared; float results move
// within float round-off. Only the row sweeps (interior rows and the SBP
// surface row) run flushed, the same in step() and advance().
class FlushDenormals {
public:
  explicit FlushDenormals(bool on) {
#if defined(__x86_64__)
    if (on) {
      saved_ = _mm_getcsr();
      _mm_setcsr(saved_ | 0x8040u); // FTZ (bit 15), DAZ (bit 6)
      active_ = true;
    }
#else
    (void)on;
#endif
  }
  ~FlushDenormals() {
#if defined(__x86_64__)
    // The control bits restored; the sticky exception flags (bits 0-5) raised meanwhile kept.
    if (active_) _mm_setcsr((saved_ & ~0x3Fu) | (_mm_getcsr() & 0x3Fu));
#endif
  }
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

private:
  unsigned saved_ = 0;
  bool active_ = false;
};

} // namespace

/// Precision-independent part of the state, shared by both engines.
struct Simulation::Impl {
  Scene scene;
  Punch punch;
  int nx = 0, ny = 0, steps = 0, step = 0;
  double h = 0, dt = 0;
  double kappa = 0, lambda = 0;
  SurfaceState surface;
  std::vector<double> profile; // h(x_i)
  std::vector<char> in_contact;
  int edge = -1;
  double edge_sub = -1;
  double load = 0;
  // Surface area each node's contact stress acts on (the load's quadrature
  // weights): (i == 0 ? 1 : 2) h in the plane (both sides of x = 0), 2 pi rho_i h in r-z.
  std::vector<double> surface_area;
  // Mass weight of column i over h^(dim - 1): 1/2 on the symmetry line and 1
  // (plane); rho_i / h = 1/8 on the axis and i (r-z). Row 0 has another 1/2.
  std::vector<double> column_weight;
  double cell_volume = 0; // h^2 (plane) or 2 pi h^3 (r-z): mass = cell_volume * weight
  // The weights above cover the half domain x >= 0 in the plane (the full
  // domain is twice it) and the whole solid in r-z.
  double mirror = 2;
  int solves = 0;
  int ia = 0, ja = 0; // active columns / rows
  double front = 0;   // radius reached by waves (x direction)
  double updates = 0;
  int threads = 1;
  bool contact_enabled = true;
  int time_block = 0; // steps per pass of temporal blocking: 0 automatic, 1 off
  // Penetration at the current level, p^n (prescribed: p(t_n); impact: the
  // punch's state), and at the level before.
  double p_now = 0, p_before = 0;
  // Impact (docs/impact.md): the punch's dynamics, and the energy budget of
  // the SBP closure, half domain x >= 0 (the full domain is twice it):
  // what the damping layer absorbed, what the contact took at node pickups,
  // and the work of the punch's load on the solid, each summed over the steps.
  bool impact = false;
  detail::PunchDynamics dyn;
  bool track_energy = false;
  double absorbed = 0, contact_loss = 0, punch_work = 0;
  explicit Impl(const Scene& s) : scene(s), punch(s) {
    impact = s.motion.kind == MotionKind::Impact;
    // The budget costs a pass over the damping layer a step: impacts only.
    track_energy = impact && s.scheme.surface == SurfaceScheme::Sbp;
    if (impact) {
      dyn = detail::PunchDynamics(s.motion.mass, s.motion.V0, s.motion.force, s.dt());
      p_before = dyn.p_prev(); // p^{-1} = -V0 dt
    }
  }
  virtual ~Impl() = default;
  virtual void advance() = 0;
  // n steps, on_step() after each (fields valid after the last only).
  virtual void advance_many(int n, const std::function<void()>& on_step) {
    for (int k = 0; k < n && step < steps; ++k) {
      advance();
      if (on_step) on_step();
    }
  }
  virtual int block_length() const { return 1; }
  virtual void field(FieldKind kind, std::vector<float>& out) const = 0;
  virtual double node_value(FieldKind kind, int i, int j) const = 0;
  virtual double energy() const = 0;
  virtual void set_state(const std::vector<double>&, const std::vector<double>&, const std::vector<double>&,
                         const std::vector<double>&) = 0;
  virtual void apply(const std::vector<double>& u, const std::vector<double>& v, std::vector<double>& Lu,
                     std::vector<double>& Lv) = 0;

  double face(int i) const { return p_now - profile[i]; }

  // Last node of the contiguous contact run from x = 0, and the sub-grid edge.
  void update_edge() {
    int e = -1;
    while (e + 1 < nx && in_contact[e + 1])
      ++e;
    edge = e;
    if (e < 0) {
      edge_sub = -1;
      return;
    }
    if (e + 3 >= ia) {
      edge_sub = e * h;
      return;
    }
    auto gap = [&](int i) { return surface.v[i] - face(i); };
    const double X = fit_edge((e + 1) * h, h, gap(e + 1), gap(e + 2), gap(e + 3));
    edge_sub = std::isfinite(X) ? std::clamp(X, e * h, (e + 1) * h) : e * h;
  }

  // P = -2 Int_0^X sigma_yy dx (plane) or F = -2 pi Int_0^a sigma_zz r dr (r-z),
  // with the geometry's nodal weights. Nodes i >= ia have never been reached:
  // their stress is zero (ia only grows).
  void update_load() {
    double sum = 0;
    for (int i = 0; i < ia; ++i)
      sum += surface_area[i] * surface.sigma_yy[i];
    load = -sum;
  }

  // Both geometries' weights, set once by the engine's constructor.
  void set_geometry_weights(bool axisymmetric) {
    const AxisymColumns col(nx);
    surface_area.resize(nx);
    column_weight.resize(nx);
    for (int i = 0; i < nx; ++i) {
      column_weight[i] = axisymmetric ? col.rho[i] : (i == 0 ? 0.5 : 1.0);
      surface_area[i] = axisymmetric ? 2.0 * std::numbers::pi * col.rho[i] * h * h : (i == 0 ? 1.0 : 2.0) * h;
    }
    cell_volume = axisymmetric ? 2.0 * std::numbers::pi * h * h * h : h * h;
    mirror = axisymmetric ? 1.0 : 2.0;
  }

  // p_next: the penetration at t + dt, or an upper bound of it (impact).
  void grow_active_region(double t, double p_next) {
    if (!scene.scheme.active_region) {
      ia = nx;
      ja = ny;
      return;
    }
    // Disturbances start where the punch touches (x <= X0(t)) and travel at c1 = 1.
    front = std::max(front + dt, punch.edge_at(p_next));
    ia = std::min(nx, static_cast<int>(std::ceil(front / h)) + kActiveMargin);
    ja = std::min(ny, static_cast<int>(std::ceil((t + dt) / h)) + kActiveMargin);
  }
};

namespace {

/// Geometries (docs/method.md section 7): the plane operator, or the
/// axisymmetric one with its per-column coefficients (geometry_axisym.hpp).
struct PlaneGeometry {
  static constexpr bool axisymmetric = false;
};
struct AxisymGeometry {
  static constexpr bool axisymmetric = true;
};

template <typename Real, typename Geometry> class Engine final : public Simulation::Impl {
public:
  explicit Engine(const Scene& s) : Simulation::Impl(s) {
    nx = s.nx();
    ny = s.ny();
    h = s.grid.dx;
    steps = s.steps();
    dt = s.dt();
    kappa = s.material.kappa;
    lambda = 1.0 - 2.0 * kappa;
    // Rows start on a cache line (64 bytes, kLine values): node (0, j) at
    // j S + kLine, S = nx + 2 rounded up to a multiple of kLine.
    S = (nx + 2 + kLine - 1) / kLine * kLine;
    const size_t n = static_cast<size_t>(S) * static_cast<size_t>(ny + 1) + kLine;
    u = ZeroArray<Real>(n);
    v = ZeroArray<Real>(n);
    uo = ZeroArray<Real>(n);
    vo = ZeroArray<Real>(n);
    surface.sigma_yy.assign(nx, 0.0);
    surface.v.assign(nx, 0.0);
    surface.u.assign(nx, 0.0);
    profile.resize(nx);
    for (int i = 0; i < nx; ++i)
      profile[i] = punch.profile(i * h);
    in_contact.assign(nx, 0);
    u_frozen.assign(nx, 0.0);
    react_v.assign(nx, 0.0);
    react_u.assign(nx, 0.0);
    setup_damping();
    set_geometry_weights(Geometry::axisymmetric);
    if constexpr (Geometry::axisymmetric) {
      const AxisymColumns col(nx);
      col_cp.resize(nx);
      col_cm.resize(nx);
      col_ch.resize(nx);
      col_q.resize(nx);
      // The interior row's coefficient rows (geometry_axisym.hpp,
      // RowCoefficients), each on its own cache lines, in double and rounded once.
      const double C2 = (dt / h) * (dt / h);
      rx_ = static_cast<Real>(0.25 * (1.0 - kappa));
      row_coef = ZeroArray<Real>(static_cast<size_t>(kRowCoefficients) * S);
      for (int i = 0; i < nx; ++i) {
        col_cp[i] = col.cp[i];
        col_cm[i] = col.cm[i];
        col_ch[i] = col.ch[i];
        col_q[i] = col.q[i];
        const double c[kRowCoefficients] = {C2 * col.cp[i], C2 * col.cm[i], C2 * col.q[i], C2 * col.ch[i]};
        for (int a = 0; a < kRowCoefficients; ++a)
          row_coef[static_cast<size_t>(a) * S + i] = static_cast<Real>(c[a]);
      }
    }
#ifdef _OPENMP
    threads = s.scheme.threads > 0 ? s.scheme.threads : omp_get_max_threads();
#else
    threads = 1;
#endif
    ia = ja = 0;
    grow_active_region(-dt, 0.0);
    if (ia == 0) ia = std::min(nx, kActiveMargin);
    if (ja == 0) ja = std::min(ny, kActiveMargin);
  }

  void advance() override {
    const double t_new = (step + 1) * dt;
    const bool sbp = scene.scheme.surface == SurfaceScheme::Sbp;
    // Impact: free flight bounds p^{n+1} (the load only holds the punch back);
    // the paper's closure takes the explicit centred step with P^n at t_n.
    const double p_bound = impact ? dyn.predict() : punch.penetration(t_new);
    if (impact) check_impact_domain(p_bound, t_new);
    grow_active_region(step * dt, p_bound);
    fill_symmetry_ghosts();
    const bool track = track_energy && sbp;
    if (track) save_old_levels();
    // SBP: the surface row is one more row of the same parallel sweep.
    advance_rows(sbp ? 0 : 1, ja);
    double p_next = impact ? dyn.next(load) : p_bound; // the paper's closure: P^n = P(t_n)
    if (sbp) {
      if (contact_enabled) p_next = contact_nodal(p_bound);
      solves = 1;
    } else {
      contact_paper(p_next);
    }
    if (track) account_energy(p_next);
    // SBP: contact_nodal has set load to P^n, the reaction of this step.
    if (impact) dyn.advance(p_next, load);
    p_before = p_now;
    p_now = p_next;
    std::swap(u, uo);
    std::swap(v, vo);
    ++step;
    // Surface nodes i >= ia are at rest (zero): only the active ones change.
    for (int i = 0; i < ia; ++i) {
      surface.u[i] = static_cast<double>(u[at(i, 0)]);
      surface.v[i] = static_cast<double>(v[at(i, 0)]);
    }
    check_finite();
    update_edge();
    update_load();
    updates += static_cast<double>(ia) * static_cast<double>(ja);
  }

  // Temporal blocking (issue 14, item 2; SBP closure): T steps in one pass
  // over the rows. Level k = 1..T (step0 + k) is computed at row r in wave
  // w = r + 2 (k - 1), so that a wave touches 2T - 1 consecutive rows, which
  // stay in cache. Level k reads rows r-1..r+1 of level k-1, finished at
  // least one wave earlier, and overwrites level k-2 (same array), whose last
  // reader ran one wave earlier too: the threads, each on its own columns,
  // need one barrier per wave. The surface row is one more row of the
  // sweep; its contact (local per node) and the ghost of row 0 follow one
  // wave later, on one thread, while the others go on with rows >= 1 of
  // other levels, which do not touch row 0 of that level. The surface state
  // of every level is kept and handed to on_step() after the pass. Same
  // operations on the same values as advance(): identical results.
  void advance_many(int n, const std::function<void()>& on_step) override {
    n = std::min(n, steps - step);
    while (n > 0) {
      const int T = std::min(n, block_length());
      if (T <= 1) {
        advance();
        if (on_step) on_step();
        --n;
        continue;
      }
      advance_block(T, on_step);
      n -= T;
    }
  }

  // Steps per pass: the rows a wave touches, 2T + 1 of the four arrays over
  // a thread's columns, should fit in half of the L2 cache.
  int block_length() const override {
    // Not blocked: the paper's closure (its surface solve and edge iteration
    // are global along the surface within a step) and impact (the punch's
    // motion depends on the load of every step; the energy budget reads the
    // levels the sweep overwrites). Both geometries: r-z sweeps its own row
    // kernel and has no mirror ghost column.
    if (scene.scheme.surface != SurfaceScheme::Sbp || impact || track_energy || time_block == 1) return 1;
    if (time_block > 1) return time_block;
    long l2 = 0;
#ifdef _SC_LEVEL2_CACHE_SIZE
    l2 = sysconf(_SC_LEVEL2_CACHE_SIZE);
#endif
    if (l2 <= 0) l2 = 256 * 1024;
    const double cols = std::max(1.0, static_cast<double>(nx) / std::max(1, threads));
    const double row_bytes = 4.0 * sizeof(Real) * cols;
    const int T = static_cast<int>((0.5 * static_cast<double>(l2) / row_bytes - 1.0) / 2.0);
    return std::clamp(T, 1, 16);
  }

  void advance_block(int T, const std::function<void()>& on_step) {
    const int step0 = step;
    std::vector<int> ia_k(T + 1), ja_k(T + 1);
    for (int k = 1; k <= T; ++k) {
      grow_active_region((step0 + k - 1) * dt, punch.penetration((step0 + k) * dt));
      ia_k[k] = ia;
      ja_k[k] = ja;
    }
    ja = ja_k[1];
    fill_symmetry_ghosts();
    const size_t per = static_cast<size_t>(nx);
    level_u.resize(per * T);
    level_v.resize(per * T);
    level_s.resize(per * T);
    level_c.resize(per * T);
    // Level k reads the arrays of level k-1 and writes over those of k-2:
    // odd levels read (u, v) and write (uo, vo), even levels the reverse.
    Real* const A[2] = {u.data(), v.data()};
    Real* const B[2] = {uo.data(), vo.data()};
    const Real C2 = static_cast<Real>((dt / h) * (dt / h));
    const Real cu_y = static_cast<Real>(kappa) * C2;
    const Real cxy = static_cast<Real>(0.25 * (1.0 - kappa)) * C2;
    const int bottom = damping_on ? first_bottom_row : ny;
    const int ia_max = ia_k[T], ja_max = ja_k[T];
    const int waves = ja_max + 2 * (T - 1) + 2; // + 2: the contact of the last level
    const bool parallel =
        threads > 1 && static_cast<double>(ia_max) * ja_max >= kParallelCells && ia_max >= 32 * threads;

    // Contact and surface state of level k (its row 0 done), on one thread.
    auto finish_surface = [&](int k) {
      const bool even = k % 2 == 0;
      if (even) {
        std::swap(u, uo);
        std::swap(v, vo);
      }
      ia = ia_k[k];
      if (contact_enabled) contact_nodal(punch.penetration((step0 + k) * dt));
      // The active nodes only (the others are at rest: zero, out of contact).
      const size_t off = per * static_cast<size_t>(k - 1);
      for (int i = 0; i < ia; ++i) {
        level_u[off + i] = static_cast<double>(uo[at(i, 0)]);
        level_v[off + i] = static_cast<double>(vo[at(i, 0)]);
        level_s[off + i] = surface.sigma_yy[i];
        level_c[off + i] = in_contact[i];
      }
      if constexpr (!Geometry::axisymmetric) {
        uo[at(-1, 0)] = -uo[at(1, 0)];
        vo[at(-1, 0)] = vo[at(1, 0)];
      }
      if (even) {
        std::swap(u, uo);
        std::swap(v, vo);
      }
    };

    // Thread tid of nt sweeps columns [c0, c1) of every wave. Serial runs
    // call it directly, outside any OpenMP region: libgomp allocates a team
    // for every region, even a region of one thread (if (false)), and that
    // allocation is fatal when memory runs out (docs/reliability.md).
    auto sweep_waves = [&](int tid, int nt) {
      const int c0 = static_cast<int>(static_cast<long>(ia_max) * tid / nt);
      const int c1 = static_cast<int>(static_cast<long>(ia_max) * (tid + 1) / nt);
      for (int w = 0; w < waves; ++w) {
        if (tid == 0 && w >= 1 && (w - 1) % 2 == 0 && (w - 1) / 2 + 1 <= T) finish_surface((w - 1) / 2 + 1);
        const FlushDenormals flush(true); // the rows of this wave (not the contact above)
        for (int k = 1; k <= T; ++k) {
          const int r = w - 2 * (k - 1);
          if (r < 0 || r >= ja_k[k]) continue;
          const int i1 = std::min(c1, ia_k[k]);
          Real* const* src = k % 2 == 1 ? A : B;
          Real* const* dst = k % 2 == 1 ? B : A;
          if (r == 0) {
            if (c0 < i1) surface_row_sbp(src[0], src[1], dst[0], dst[1], c0, i1);
            continue;
          }
          const size_t row = at(0, r);
          const Real *pu = src[0] + row, *pv = src[1] + row;
          Real *qu = dst[0] + row, *qv = dst[1] + row;
          const int i_undamped = damping_on ? std::min(ia_k[k], nx - layer) : ia_k[k];
          const int split = std::clamp(r >= bottom ? 0 : i_undamped, c0, std::max(c0, i1));
          if (c0 < split) geometry_row(pu, pv, qu, qv, nullptr, nullptr, c0, split, C2, cu_y, cxy);
          if (split < i1) {
            const Real* keep =
                r >= bottom ? &keep_bottom[static_cast<size_t>(r - bottom) * nx] : keep_x.data();
            const Real* scale =
                r >= bottom ? &scale_bottom[static_cast<size_t>(r - bottom) * nx] : scale_x.data();
            geometry_row(pu, pv, qu, qv, keep, scale, split, i1, C2, cu_y, cxy);
          }
          if constexpr (!Geometry::axisymmetric) {
            if (tid == 0) {
              qu[-1] = -qu[1];
              qv[-1] = qv[1];
            }
          }
        }
        if (nt > 1) {
#pragma omp barrier
        }
      }
    };
    if (parallel) {
#pragma omp parallel num_threads(threads)
      {
#ifdef _OPENMP
        sweep_waves(omp_get_thread_num(), omp_get_num_threads());
#else
        sweep_waves(0, 1);
#endif
      }
    } else {
      sweep_waves(0, 1);
    }
    if (T % 2 == 1) {
      std::swap(u, uo);
      std::swap(v, vo);
    }
    // Hand the levels over, as advance() would have after each step.
    bool field_check = false;
    for (int k = 1; k <= T; ++k)
      field_check = field_check || (step0 + k) % 100 == 0 || step0 + k == steps;
    for (int k = 1; k <= T; ++k) {
      step = step0 + k;
      ia = ia_k[k];
      ja = ja_k[k];
      const size_t off = per * static_cast<size_t>(k - 1);
      for (int i = 0; i < ia; ++i) {
        surface.u[i] = level_u[off + i];
        surface.v[i] = level_v[off + i];
        surface.sigma_yy[i] = level_s[off + i];
        in_contact[i] = level_c[off + i];
      }
      // The field is that of the last level: checked after it.
      check_finite(k == T && field_check);
      p_before = p_now;
      p_now = punch.penetration(step * dt);
      update_edge();
      update_load();
      updates += static_cast<double>(ia) * static_cast<double>(ja);
      solves = 1;
      if (on_step) on_step();
    }
  }

  void set_state(const std::vector<double>& un, const std::vector<double>& vn, const std::vector<double>& up,
                 const std::vector<double>& vp) override {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const size_t k = static_cast<size_t>(j) * nx + i;
        u[at(i, j)] = static_cast<Real>(un[k]);
        v[at(i, j)] = static_cast<Real>(vn[k]);
        uo[at(i, j)] = static_cast<Real>(up[k]);
        vo[at(i, j)] = static_cast<Real>(vp[k]);
      }
    ia = nx;
    ja = ny;
    front = nx * h;
  }

  // L w = (w^{n+1} - w^n)/dt^2 for w^{n-1} = w^n, free surface, no damping.
  void apply(const std::vector<double>& un, const std::vector<double>& vn, std::vector<double>& Lu,
             std::vector<double>& Lv) override {
    set_state(un, vn, un, vn);
    const bool saved = damping_on;
    damping_on = false;
    fill_symmetry_ghosts();
    advance_rows(0, ny);
    damping_on = saved;
    Lu.assign(static_cast<size_t>(nx) * ny, 0.0);
    Lv.assign(Lu.size(), 0.0);
    const double r = 1.0 / (dt * dt);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const size_t k = static_cast<size_t>(j) * nx + i;
        Lu[k] = (static_cast<double>(uo[at(i, j)]) - un[k]) * r;
        Lv[k] = (static_cast<double>(vo[at(i, j)]) - vn[k]) * r;
      }
  }

  double energy() const override {
    // E^{n-1/2} = 1/2 |(w^n - w^{n-1})/dt|_M^2 - 1/2 <w^n, L w^{n-1}>_M.
    std::vector<double> un(static_cast<size_t>(nx) * ny), vn(un.size()), up(un.size()), vp(un.size());
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const size_t k = static_cast<size_t>(j) * nx + i;
        un[k] = static_cast<double>(u[at(i, j)]);
        vn[k] = static_cast<double>(v[at(i, j)]);
        up[k] = static_cast<double>(uo[at(i, j)]);
        vp[k] = static_cast<double>(vo[at(i, j)]);
      }
    Engine copy(*this);
    std::vector<double> Lu, Lv;
    copy.apply(up, vp, Lu, Lv);
    double kinetic = 0, potential = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const size_t k = static_cast<size_t>(j) * nx + i;
        const double w = (j == 0 ? 0.5 : 1.0) * column_weight[i];
        const double du = (un[k] - up[k]) / dt, dv = (vn[k] - vp[k]) / dt;
        kinetic += w * (du * du + dv * dv);
        potential -= w * (un[k] * Lu[k] + vn[k] * Lv[k]);
      }
    return 0.5 * (kinetic + potential) * cell_volume;
  }

  // One derived field at node (i, j), in double; 0 outside the active region
  // (where no wave has arrived and the arrays are at rest).
  double node_value(FieldKind kind, int i, int j) const override {
    const int jmax = std::min(ny, ja + 1), imax = std::min(nx, ia + 1);
    if (i < 0 || j < 0 || i >= imax || j >= jmax) return 0.0;
    const double r2 = 1.0 / (2.0 * h), r1 = 1.0 / h;
    auto U = [&](int ii, int jj) { return static_cast<double>(u[at(ii, jj)]); };
    auto Vv = [&](int ii, int jj) { return static_cast<double>(v[at(ii, jj)]); };
    // Centred differences; on row 0 the z-derivatives from the closure's traction
    // (dz_v, dz_u), one-sided (first order) on the last row/column.
    // x-derivative; at i = 0 from the symmetry of section 3.3 (u odd: u_x = u1/h; v even: v_x = 0).
    auto dx_of = [&](auto& w, bool odd) {
      if (i == 0) return odd ? w(1, j) * r1 : 0.0;
      if (i == nx - 1) return (w(i, j) - w(i - 1, j)) * r1;
      return (w(i + 1, j) - w(i - 1, j)) * r2;
    };
    auto dy_of = [&](auto& w) {
      if (j == 0) return (w(i, 1) - w(i, 0)) * r1;
      if (j == ny - 1) return (w(i, j) - w(i, j - 1)) * r1;
      return (w(i, j + 1) - w(i, j - 1)) * r2;
    };
    // Hoop strain u/r of the r-z geometry (u_r on the axis); 0 in the plane.
    auto hoop = [&]() {
      if constexpr (Geometry::axisymmetric) return i == 0 ? U(1, j) * r1 : U(i, j) / (i * h);
      return 0.0;
    };
    // v_z for the in-plane normal stresses: on the surface row from the
    // traction sigma_zz = v_z + lam (u_r + u/r) the closure imposes (0 outside
    // the contact, the reaction under it), second order where the one-sided
    // difference is first order; centred below.
    auto dz_v = [&]() {
      if (j == 0) return surface.sigma_yy[i] - lambda * (dx_of(U, true) + hoop());
      return dy_of(Vv);
    };
    // u_z likewise from the shear traction sigma_rz = kappa (u_z + v_r): 0 on
    // the free surface and under smooth contact, so u_z = -v_r there; under
    // adhesive contact (a shear reaction the closure does not record) the
    // second-order one-sided (-3 u_0 + 4 u_1 - u_2) / (2h); centred below.
    auto dz_u = [&]() {
      if (j != 0) return dy_of(U);
      const bool sheared = scene.contact == ContactKind::Adhesive && in_contact[i];
      if (!sheared || ny < 3) return -dx_of(Vv, false);
      return (-3.0 * U(i, 0) + 4.0 * U(i, 1) - U(i, 2)) * r2;
    };
    switch (kind) {
    case FieldKind::U: return U(i, j);
    case FieldKind::V: return Vv(i, j);
    case FieldKind::Displacement: return std::hypot(U(i, j), Vv(i, j));
    case FieldKind::Speed:
      return std::hypot(U(i, j) - static_cast<double>(uo[at(i, j)]),
                        Vv(i, j) - static_cast<double>(vo[at(i, j)])) /
             dt;
    case FieldKind::Divergence: return dx_of(U, true) + hoop() + dz_v();
    case FieldKind::Curl: return dx_of(Vv, false) - dz_u();
    case FieldKind::SigmaXX: return dx_of(U, true) + lambda * (hoop() + dz_v());
    case FieldKind::SigmaYY:
      return j == 0 ? surface.sigma_yy[i] : dy_of(Vv) + lambda * (dx_of(U, true) + hoop());
    case FieldKind::SigmaXY: return kappa * (dz_u() + dx_of(Vv, false));
    case FieldKind::MaxShear: {
      const double sxx = dx_of(U, true) + lambda * (hoop() + dz_v());
      const double syy = j == 0 ? surface.sigma_yy[i] : dy_of(Vv) + lambda * (dx_of(U, true) + hoop());
      const double sxy = kappa * (dz_u() + dx_of(Vv, false));
      return std::hypot(0.5 * (sxx - syy), sxy);
    }
    case FieldKind::SigmaTT: return hoop() + lambda * (dx_of(U, true) + dz_v());
    }
    return 0.0;
  }

  void field(FieldKind kind, std::vector<float>& out) const override {
    out.assign(static_cast<size_t>(nx) * ny, 0.0f);
    const int jmax = std::min(ny, ja + 1), imax = std::min(nx, ia + 1);
    for (int j = 0; j < jmax; ++j)
      for (int i = 0; i < imax; ++i)
        out[static_cast<size_t>(j) * nx + i] = static_cast<float>(node_value(kind, i, j));
  }

private:
  int S = 0;
  ZeroArray<Real> u, v, uo, vo;
  std::vector<double> level_u, level_v, level_s; // surface u, v, sigma_yy of each level of a block
  std::vector<char> level_c;                     // in_contact of each level of a block
  std::vector<double> u_frozen;
  // Impact and energy budget: candidate contact nodes, half-domain nodal
  // reactions of this step, and the levels n-1 the sweep overwrites.
  std::vector<double> cand_s, cand_c, react_v, react_u;
  std::vector<double> old_surface_u, old_surface_v, old_layer;
  std::vector<double> damping_x, damping_y; // g dt / 2 per column / row
  std::vector<Real> keep_x, scale_x, keep_bottom, scale_bottom;
  // Axisymmetric column coefficients (geometry_axisym.hpp): the interior row's
  // C2 cp, C2 cm, C2 q, C2 ch (RowCoefficients: ap, am, aq, ac; row a at a S);
  // cp, cm, ch, q for the surface row.
  static constexpr int kRowCoefficients = 4;
  ZeroArray<Real> row_coef;
  Real rx_ = 0; // (1 - kappa)/4
  std::vector<double> col_cp, col_cm, col_ch, col_q;
  int layer = 0, first_bottom_row = 0;
  bool damping_on = false;

  static constexpr int kLine = 64 / static_cast<int>(sizeof(Real)); // values per cache line
  size_t at(int i, int j) const {
    return static_cast<size_t>(j) * S + static_cast<size_t>(i + kLine);
  }

  // Quadratic damping profile over the last layer_cells columns and rows:
  // g(s) = g_max s^2 with s in (0, 1] the depth into the layer, and
  // g_max = 3 ln(1/R) c1 / (2 L) for a target normal reflection R = 1e-4.
  // Stored as the update's coefficients keep = 1 - g dt/2 and
  // scale = 1 / (1 + g dt/2): per column, and per cell in the bottom layer
  // (where the column and row profiles add), so the kernel never divides.
  void setup_damping() {
    damping_x.assign(nx, 0.0);
    damping_y.assign(ny, 0.0);
    damping_on = scene.boundary.far == FarBoundary::Absorbing;
    layer = damping_on ? std::min(scene.boundary.layer_cells, std::min(nx, ny) - 1) : 0;
    const double thickness = std::max(layer, 1) * h;
    const double g_max = 3.0 * std::log(1.0e4) / (2.0 * thickness);
    for (int i = nx - layer; i < nx; ++i) {
      const double sx = static_cast<double>(i - (nx - layer) + 1) / layer;
      damping_x[i] = 0.5 * dt * g_max * sx * sx;
    }
    for (int j = std::max(1, ny - layer); j < ny; ++j) {
      const double sy = static_cast<double>(j - (ny - layer) + 1) / layer;
      damping_y[j] = 0.5 * dt * g_max * sy * sy;
    }
    keep_x.resize(nx);
    scale_x.resize(nx);
    for (int i = 0; i < nx; ++i) {
      keep_x[i] = static_cast<Real>(1.0 - damping_x[i]);
      scale_x[i] = static_cast<Real>(1.0 / (1.0 + damping_x[i]));
    }
    first_bottom_row = ny - layer;
    keep_bottom.assign(static_cast<size_t>(layer) * nx, Real(1));
    scale_bottom.assign(keep_bottom.size(), Real(1));
    for (int j = first_bottom_row; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double g = damping_x[i] + damping_y[j];
        const size_t k = static_cast<size_t>(j - first_bottom_row) * nx + i;
        keep_bottom[k] = static_cast<Real>(1.0 - g);
        scale_bottom[k] = static_cast<Real>(1.0 / (1.0 + g));
      }
  }

  // Plane: the mirror image of column 1 (section 3.3). Axisymmetric: nothing,
  // the axis column's stencil does not reach the ghost (cm_0 = 0).
  void fill_symmetry_ghosts() {
    if constexpr (Geometry::axisymmetric) return;
    for (int j = 0; j < ja; ++j) {
      u[at(-1, j)] = -u[at(1, j)];
      v[at(-1, j)] = v[at(1, j)];
    }
  }

  // Columns [i0, i1) of one interior row of the geometry's scheme (pu .. qv
  // at column 0 of the row; keep == nullptr: undamped).
  void geometry_row(const Real* pu, const Real* pv, Real* qu, Real* qv, const Real* keep, const Real* scale,
                    int i0, int i1, Real C2, Real cu_y, Real cxy) const {
    if constexpr (Geometry::axisymmetric) {
      (void)cxy; // rx ap = cxy cp
      const Real* c = row_coef.data();
      const axisym::RowCoefficients<Real> rc{
          c, c + S, c + 2 * S, c + 3 * S, C2, cu_y, static_cast<Real>(kappa), rx_};
      axisym::interior_row_sweep(pu, pv, qu, qv, keep, scale, rc, i0, i1, S);
    } else {
      interior_row(pu, pv, qu, qv, keep, scale, i0, i1, S, C2, cu_y, cxy);
    }
  }

  // Axisymmetric: columns [i0, i1) of the interior rows j and j + 1 (pu .. qv
  // at column 0 of row j), undamped, in one sweep along r.
  void geometry_row_pair(const Real* pu, const Real* pv, Real* qu, Real* qv, int i0, int i1, Real C2,
                         Real cu_y) const {
    const Real* c = row_coef.data();
    const axisym::RowCoefficients<Real> rc{
        c, c + S, c + 2 * S, c + 3 * S, C2, cu_y, static_cast<Real>(kappa), rx_};
    axisym::interior_row_pair_sweep(pu, pv, qu, qv, rc, i0, i1, S);
  }

  // Rows [j0, j1) of the interior scheme (section 3.1), columns [0, ia);
  // row 0, when asked for, is the SBP surface row.
  void advance_rows(int j0, int j1) {
    const Real C2 = static_cast<Real>((dt / h) * (dt / h));
    const Real cu_y = static_cast<Real>(kappa) * C2;
    const Real cxy = static_cast<Real>(0.25 * (1.0 - kappa)) * C2;
    const int i_end = ia;
    const int i_undamped = damping_on ? std::min(i_end, nx - layer) : i_end;
    const int bottom = damping_on ? first_bottom_row : ny;
    const Real* pu = u.data();
    const Real* pv = v.data();
    Real* qu = uo.data();
    Real* qv = vo.data();
    // Threads only pay off above a few hundred microseconds of work a step;
    // below, the fork/join (and spinning workers on a busy machine) cost more.
    const bool parallel = threads > 1 && static_cast<double>(i_end) * (j1 - j0) >= kParallelCells;
    auto advance_row = [&](int j) {
      if (j == 0) {
        advance_surface_sbp();
        return;
      }
      const size_t row = at(0, j);
      // Undamped part (no branches, contiguous), then the damping layer.
      const int split = j >= bottom ? 0 : i_undamped;
      geometry_row(pu + row, pv + row, qu + row, qv + row, nullptr, nullptr, 0, split, C2, cu_y, cxy);
      if (split < i_end) {
        const Real* keep = j >= bottom ? &keep_bottom[static_cast<size_t>(j - bottom) * nx] : keep_x.data();
        const Real* scale =
            j >= bottom ? &scale_bottom[static_cast<size_t>(j - bottom) * nx] : scale_x.data();
        geometry_row(pu + row, pv + row, qu + row, qv + row, keep, scale, split, i_end, C2, cu_y, cxy);
      }
    };
    // Axisymmetric: rows in pairs, the undamped part of two interior rows
    // in one sweep (geometry_row_pair: the four coefficient rows and the
    // shared field rows read once for both); each row's values unchanged.
    constexpr int R = Geometry::axisymmetric ? 2 : 1;
    auto advance_group = [&](int j) {
      if constexpr (R == 2) {
        if (j >= 1 && j + 1 < j1 && j + 1 < bottom) {
          const size_t row = at(0, j);
          geometry_row_pair(pu + row, pv + row, qu + row, qv + row, 0, i_undamped, C2, cu_y);
          if (i_undamped < i_end)
            for (int k = 0; k < 2; ++k)
              geometry_row(pu + row + k * S, pv + row + k * S, qu + row + k * S, qv + row + k * S,
                           keep_x.data(), scale_x.data(), i_undamped, i_end, C2, cu_y, cxy);
          return;
        }
        advance_row(j);
        if (j + 1 < j1) advance_row(j + 1);
      } else {
        advance_row(j);
      }
    };
    const int groups = (j1 - j0 + R - 1) / R;
    // No OpenMP region when serial (see sweep_waves): the same rows in the same order.
    // Denormals flushed in the rows of both geometries (as in advance_block).
    if (parallel) {
#pragma omp parallel num_threads(threads)
      {
        const FlushDenormals flush(true);
#pragma omp for schedule(static)
        for (int g = 0; g < groups; ++g)
          advance_group(j0 + R * g);
      }
    } else {
      const FlushDenormals flush(true);
      for (int g = 0; g < groups; ++g)
        advance_group(j0 + R * g);
    }
  }

  // Half-cell summation-by-parts row (docs/method.md section 4.3), with
  // traction-free natural conditions; Dx centred, Dxx 3-point:
  //  u0_tt = Dxx u0 + (2/h)[k (u1-u0)/h + k (Dx v0 + Dx v1)/2] + lam Dx(v1-v0)/h
  //  v0_tt = k Dxx v0 + (2/h)[(v1-v0)/h + lam (Dx u0 + Dx u1)/2] + k Dx(u1-u0)/h
  void advance_surface_sbp() {
    surface_row_sbp(u.data(), v.data(), uo.data(), vo.data(), 0, ia);
  }

  // Columns [i0, i1) of the surface row, from the level in pu, pv (rows 0
  // and 1) over the older level in qu, qv (row 0), as advance_surface_sbp.
  void surface_row_sbp(const Real* pu, const Real* pv, Real* qu, Real* qv, int i0, int i1) const {
    const double C2 = (dt / h) * (dt / h);
    const double k = kappa, lam = lambda;
    if constexpr (Geometry::axisymmetric) {
      // The same half-cell row in r-z (geometry_axisym.hpp), u = 0 on the axis.
      for (int i = i0; i < i1; ++i) {
        const double keep = damping_on ? static_cast<double>(keep_x[i]) : 1.0;
        const double scale = damping_on ? static_cast<double>(scale_x[i]) : 1.0;
        const size_t k0 = at(i, 0);
        double lu = 0, lv = 0;
        axisym::surface_accel<Real, double>(pu, pv, k0, S, col_cp[i], col_cm[i], col_ch[i], col_q[i], C2, k,
                                            lam, lu, lv);
        qu[k0] = i == 0 ? Real(0) : static_cast<Real>((2 * pu[k0] - keep * qu[k0] + lu) * scale);
        qv[k0] = static_cast<Real>((2 * pv[k0] - keep * qv[k0] + lv) * scale);
      }
      return;
    }
    for (int i = i0; i < i1; ++i) {
      const size_t k0 = at(i, 0), k1 = at(i, 1);
      const double u0 = pu[k0], u1 = pu[k1], v0 = pv[k0], v1 = pv[k1];
      const double du0 = static_cast<double>(pu[k0 + 1]) - pu[k0 - 1];
      const double du1 = static_cast<double>(pu[k1 + 1]) - pu[k1 - 1];
      const double dv0 = static_cast<double>(pv[k0 + 1]) - pv[k0 - 1];
      const double dv1 = static_cast<double>(pv[k1 + 1]) - pv[k1 - 1];
      const double lu = C2 * ((static_cast<double>(pu[k0 + 1]) - 2 * u0 + pu[k0 - 1]) + 2 * k * (u1 - u0) +
                              0.5 * k * (dv0 + dv1) + 0.5 * lam * (dv1 - dv0));
      const double lv = C2 * (k * (static_cast<double>(pv[k0 + 1]) - 2 * v0 + pv[k0 - 1]) + 2 * (v1 - v0) +
                              0.5 * lam * (du0 + du1) + 0.5 * k * (du1 - du0));
      const double keep = damping_on ? static_cast<double>(keep_x[i]) : 1.0;
      const double scale = damping_on ? static_cast<double>(scale_x[i]) : 1.0;
      qu[k0] = static_cast<Real>((2 * u0 - keep * qu[k0] + lu) * scale);
      qv[k0] = static_cast<Real>((2 * v0 - keep * qv[k0] + lv) * scale);
    }
  }

  // Nodal contact (section 4): where the free update would put the surface
  // above the punch face, v0 = f and the reaction gives
  // sigma_yy = -(h/2)(f - v_free)/dt^2 <= 0; conditions (a) and (b) hold
  // node by node, whether the contact grows or recedes. Adhesive contact
  // also freezes u0 while the node is in contact; a node whose reaction
  // would be tensile is released (docs/impact.md).
  // p_in: the prescribed p^{n+1}, or for an impact the free flight q_free:
  // then the punch and the nodes are solved together (impact.hpp),
  //   p^{n+1} = q_free - dt^2 P^n / M,  P^n = sum of the nodal reactions,
  // and p^{n+1} is returned (the prescribed p otherwise).
  double contact_nodal(double p_in) {
    double p = p_in;
    if (impact) {
      cand_s.clear();
      cand_c.clear();
      for (int i = 0; i < ia; ++i) {
        const double si = profile[i] + static_cast<double>(vo[at(i, 0)]);
        if (si < p_in) {
          cand_s.push_back(si);
          cand_c.push_back(surface_area[i] / h); // m_i / (h^2/2), m_i = area_i h/2
        }
      }
      p = detail::solve_coupled_contact(p_in, 0.5 * h * h / dyn.mass(), cand_s, cand_c);
    }
    const double inv_dt2 = 1.0 / (dt * dt);
    const double react = -0.5 * h * inv_dt2;
    const bool adhesive = scene.contact == ContactKind::Adhesive;
    // Nodes i >= ia are at rest, out of contact, with zero stress (ia only grows).
    for (int i = 0; i < ia; ++i) {
      const size_t k0 = at(i, 0);
      const double f = p - profile[i];
      const double v_free = vo[k0];
      if (v_free < f) {
        surface.sigma_yy[i] = react * (f - v_free);
        vo[k0] = static_cast<Real>(f);
        double u_free = uo[k0];
        if (adhesive) {
          if (!in_contact[i]) u_frozen[i] = uo[k0];
          uo[k0] = static_cast<Real>(u_frozen[i]);
        }
        if (track_energy) {
          // Nodal forces with the mass m_i of the energy's weights (row 0: 1/2).
          const double m = cell_volume * 0.5 * column_weight[i];
          react_v[i] = m * (static_cast<double>(vo[k0]) - v_free) * inv_dt2;
          react_u[i] = m * (static_cast<double>(uo[k0]) - u_free) * inv_dt2;
        }
        in_contact[i] = 1;
      } else {
        surface.sigma_yy[i] = 0.0;
        in_contact[i] = 0;
        if (track_energy) react_v[i] = react_u[i] = 0.0;
      }
    }
    if (!impact) return p;
    update_load();
    return dyn.next(load);
  }

  // The impacting punch's contact region must stay clear of the damping layer
  // (validation cannot know p(t) in advance; free flight bounds it).
  void check_impact_domain(double p_bound, double t_new) const {
    const double layer_width =
        scene.boundary.far == FarBoundary::Absorbing ? scene.boundary.layer_cells * h : 0.0;
    const double room = scene.grid.width - layer_width - 4.0 * h;
    if (scene.punch.shape == PunchShape::Sphere && !(p_bound < scene.punch.radius)) {
      std::ostringstream os;
      os << "punch.radius = " << scene.punch.radius << ": at t = " << t_new
         << " the impacting sphere can reach the penetration p = " << p_bound
         << ", beyond its radius; enlarge punch.radius or lower motion.V0";
      throw RunError(os.str());
    }
    const double x0 = punch.edge_at(p_bound);
    if (!(x0 <= room)) {
      std::ostringstream os;
      os << "grid.width = " << scene.grid.width << ": at t = " << t_new
         << " the impacting punch's contact region can reach x = " << x0
         << " (where h(x) = p), beyond the domain less the damping layer and 4 cells (x = " << room
         << "); enlarge grid.width";
      throw RunError(os.str());
    }
  }

  // Energy budget of the SBP closure (docs/impact.md). The leapfrog energy
  // E^{n+1/2} = 1/2 |(w^{n+1}-w^n)/dt|_M^2 + 1/2 a(w^{n+1}, w^n) changes by
  // the work of the nodal forces R^n over (w^{n+1} - w^{n-1})/2, and the
  // damping layer's force -M g (w^{n+1}-w^{n-1})/(2 dt) takes
  // M gamma (w^{n+1}-w^{n-1})^2 / (2 dt^2), gamma = g dt/2. Needs w^{n-1} in
  // the layer and on the surface row, which the sweep overwrites: saved here.
  void save_old_levels() {
    old_surface_u.resize(static_cast<size_t>(ia));
    old_surface_v.resize(static_cast<size_t>(ia));
    for (int i = 0; i < ia; ++i) {
      old_surface_u[i] = uo[at(i, 0)];
      old_surface_v[i] = vo[at(i, 0)];
    }
    old_layer.clear();
    if (!damping_on) return;
    for_layer_cells([&](int i, int j) {
      old_layer.push_back(uo[at(i, j)]);
      old_layer.push_back(vo[at(i, j)]);
    });
  }

  // Cells of the active region inside the damping layer, in a fixed order.
  template <typename Fn> void for_layer_cells(Fn&& fn) const {
    const int i_layer = nx - layer;
    for (int j = 0; j < ja; ++j)
      for (int i = j >= first_bottom_row ? 0 : std::max(0, i_layer); i < ia; ++i)
        fn(i, j);
  }

  void account_energy(double p_next) {
    const double inv_dt2 = 1.0 / (dt * dt);
    if (damping_on) {
      size_t k = 0;
      double sum = 0;
      for_layer_cells([&](int i, int j) {
        const double g = damping_x[i] + (j >= first_bottom_row ? damping_y[j] : 0.0);
        const double w = (j == 0 ? 0.5 : 1.0) * column_weight[i];
        const double du = static_cast<double>(uo[at(i, j)]) - old_layer[k];
        const double dv = static_cast<double>(vo[at(i, j)]) - old_layer[k + 1];
        k += 2;
        sum += w * g * (du * du + dv * dv);
      });
      absorbed += 0.5 * cell_volume * inv_dt2 * sum;
    }
    if (!contact_enabled) return;
    // Work of the reactions on the solid, and of the punch's motion against them.
    const double dp = p_next - p_before;
    double on_solid = 0, by_punch = 0;
    for (int i = 0; i < ia; ++i) {
      if (!in_contact[i]) continue;
      on_solid += 0.5 * (react_v[i] * (static_cast<double>(vo[at(i, 0)]) - old_surface_v[i]) +
                         react_u[i] * (static_cast<double>(uo[at(i, 0)]) - old_surface_u[i]));
      by_punch += 0.5 * react_v[i] * dp;
    }
    punch_work += by_punch;
    contact_loss += by_punch - on_solid;
  }

  // The paper's closure (section 3.2) at the new level for a given edge i0,
  // by Gauss-Seidel over the surface chains, started from the values in the
  // new-level arrays. eps = dy/(2 dx) = 1/2, delta = lam/(lam+2mu).
  // Converged when a sweep changes nothing above a few units of round-off.
  static constexpr double kGaussSeidelTolerance = 8.0 * std::numeric_limits<Real>::epsilon();

  void solve_surface_paper(int i0, double p, bool adhesive) {
    const double eps = 0.5, delta = lambda;
    const int n = ia;
    double scale = 1e-300;
    for (int i = 0; i < n; ++i)
      scale = std::max(scale, std::abs(static_cast<double>(vo[at(i, 1)])));
    scale = std::max(scale, std::abs(p));
    for (int sweep = 0; sweep < 2000; ++sweep) {
      double change = 0;
      for (int i = 0; i < n; ++i) {
        const size_t k0 = at(i, 0), k1 = at(i, 1);
        if (i == 0) {
          vo[k0 - 1] = vo[k0 + 1];
          uo[k0 - 1] = -uo[k0 + 1];
        }
        double un, vn;
        if (i == 0) {
          un = 0.0;
        } else if (i <= i0 && adhesive) {
          un = u_frozen[i];
        } else {
          un = static_cast<double>(uo[k1]) + eps * (static_cast<double>(vo[k0 + 1]) - vo[k0 - 1]);
        }
        if (i <= i0) {
          vn = p - profile[i];
        } else {
          vn = static_cast<double>(vo[k1]) + eps * delta * (static_cast<double>(uo[k0 + 1]) - uo[k0 - 1]);
        }
        change = std::max({change, std::abs(un - uo[k0]), std::abs(vn - vo[k0])});
        uo[k0] = static_cast<Real>(un);
        vo[k0] = static_cast<Real>(vn);
        if (i == 1) {
          vo[k0 - 2] = vo[k0];
          uo[k0 - 2] = -uo[k0];
        }
      }
      if (change <= kGaussSeidelTolerance * scale) break;
    }
  }

  double paper_stress(int i) const {
    // sigma_yy = (v1 - v0)/h + delta (u0_{i+1} - u0_{i-1})/(2h), new level.
    const size_t k0 = at(i, 0), k1 = at(i, 1);
    return (static_cast<double>(vo[k1]) - vo[k0]) / h +
           lambda * (static_cast<double>(uo[k0 + 1]) - uo[k0 - 1]) / (2 * h);
  }

  // Contact-edge iteration of section 3.4, started from the previous edge:
  // (b) fails just outside -> move out; (a) fails at the edge -> move in,
  // down to no contact at all (i0 = -1) when the punch withdraws (receding
  // contact, docs/impact.md).
  void contact_paper(double p) {
    const bool adhesive = scene.contact == ContactKind::Adhesive;
    for (int i = 0; i < ia; ++i) {
      uo[at(i, 0)] = u[at(i, 0)];
      vo[at(i, 0)] = v[at(i, 0)];
    }
    int i0 = edge;
    if (p > 0.0 && i0 < 0) i0 = 0;
    if (!contact_enabled) {
      solve_surface_paper(-1, p, false);
      solves = 1;
      for (int i = 0; i < ia; ++i)
        surface.sigma_yy[i] = 0.0;
      return;
    }
    // The edge stays below ia - 1 (b is tested for out < ia - 1 only).
    std::vector<char> tried(static_cast<size_t>(ia) + 1, 0);
    solves = 0;
    int moved_out_from = -2;
    for (int iter = 0; iter < 4 * nx; ++iter) {
      if (adhesive)
        for (int i = 0; i <= i0 && i < nx; ++i)
          if (!in_contact[i]) {
            u_frozen[i] = uo[at(i, 0)];
            in_contact[i] = 1;
          }
      solve_surface_paper(i0, p, adhesive);
      ++solves;
      tried[static_cast<size_t>(i0 + 1)] = 1;
      const int out = i0 + 1;
      const bool b_fails = out < ia - 1 && vo[at(out, 0)] < p - profile[out];
      const bool a_fails = i0 >= 0 && paper_stress(i0) > 0.0;
      if (b_fails && !tried[static_cast<size_t>(out + 1)]) {
        moved_out_from = i0;
        ++i0;
      } else if (a_fails && !b_fails && i0 - 1 != moved_out_from && !tried[static_cast<size_t>(i0)]) {
        --i0;
      } else {
        break;
      }
    }
    for (int i = 0; i < ia; ++i) {
      const bool c = i <= i0;
      surface.sigma_yy[i] = c ? paper_stress(i) : 0.0;
      if (!c)
        in_contact[i] = 0;
      else
        in_contact[i] = 1;
    }
  }

  void check_finite() const {
    check_finite(step % 100 == 0 || step == steps);
  }
  void check_finite(bool check_field) const {
    auto report = [&](int i, int j, double val) {
      std::ostringstream os;
      os << "solution diverged at step " << step << " (t = " << step * dt << "), cell (i = " << i
         << ", j = " << j << ", x = " << i * h << ", y = " << j * h << "): value " << val
         << "; reduce grid.courant or check the scene";
      throw RunError(os.str());
    };
    // The surface, stress included (under the punch v and u are imposed, so
    // a blow-up below shows in the reaction first), every step.
    for (int i = 0; i < ia; ++i) {
      const double a = surface.v[i], b = surface.u[i], c = surface.sigma_yy[i];
      if (!(std::abs(a) <= 1e6 && std::abs(b) <= 1e6 && std::abs(c) <= 1e12))
        report(i, 0, !(std::abs(a) <= 1e6) ? a : !(std::abs(b) <= 1e6) ? b : c);
    }
    if (!check_field) return;
    // Whole active field: rows in parallel, the report from the first bad row.
    int bad_row = -1;
    const bool parallel = threads > 1 && static_cast<double>(ia) * ja >= kParallelCells;
    auto row_ok = [&](int j) {
      bool ok = true;
      for (int i = 0; i < ia; ++i) {
        const double a = u[at(i, j)], b = v[at(i, j)];
        ok = ok && std::abs(a) <= 1e6 && std::abs(b) <= 1e6; // false for NaN too
      }
      return ok;
    };
    if (parallel) {
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : bad_row)
      for (int j = 0; j < ja; ++j)
        if (!row_ok(j)) bad_row = std::max(bad_row, ja - j);
    } else {
      for (int j = 0; j < ja; ++j)
        if (!row_ok(j)) bad_row = std::max(bad_row, ja - j);
    }
    if (bad_row < 0) return;
    const int j = ja - bad_row;
    for (int i = 0; i < ia; ++i) {
      const double a = u[at(i, j)], b = v[at(i, j)];
      if (!(std::abs(a) <= 1e6 && std::abs(b) <= 1e6)) report(i, j, std::abs(a) <= 1e6 ? b : a);
    }
  }
};

} // namespace

Simulation::Simulation(const Scene& scene) {
  validate(scene);
  if (scene.scheme.precision == Precision::Float)
    impl_ = scene.geometry == Geometry::Axisymmetric
                ? std::unique_ptr<Impl>(std::make_unique<Engine<float, AxisymGeometry>>(scene))
                : std::make_unique<Engine<float, PlaneGeometry>>(scene);
  else
    impl_ = scene.geometry == Geometry::Axisymmetric
                ? std::unique_ptr<Impl>(std::make_unique<Engine<double, AxisymGeometry>>(scene))
                : std::make_unique<Engine<double, PlaneGeometry>>(scene);
}
Simulation::~Simulation() = default;

void Simulation::step() {
  if (!finished()) impl_->advance();
}
void Simulation::advance(int n, const std::function<void()>& on_step) {
  if (n > 0 && !finished()) impl_->advance_many(n, on_step);
}
void Simulation::set_time_block(int steps_per_pass) {
  impl_->time_block = std::max(0, steps_per_pass);
}
int Simulation::time_block() const {
  return impl_->block_length();
}
bool Simulation::finished() const {
  return impl_->step >= impl_->steps;
}
const Scene& Simulation::scene() const {
  return impl_->scene;
}
int Simulation::nx() const {
  return impl_->nx;
}
int Simulation::ny() const {
  return impl_->ny;
}
double Simulation::h() const {
  return impl_->h;
}
double Simulation::dt() const {
  return impl_->dt;
}
int Simulation::steps() const {
  return impl_->steps;
}
int Simulation::step_index() const {
  return impl_->step;
}
double Simulation::time() const {
  return impl_->step * impl_->dt;
}
double Simulation::edge_grid() const {
  return impl_->edge < 0 ? -1.0 : impl_->edge * impl_->h;
}
double Simulation::edge_subgrid() const {
  return impl_->edge_sub;
}
int Simulation::edge_index() const {
  return impl_->edge;
}
double Simulation::load() const {
  return impl_->load;
}
double Simulation::penetration() const {
  return impl_->p_now;
}
double Simulation::punch_velocity() const {
  const auto& m = *impl_;
  if (m.impact) return m.dyn.velocity();
  return m.step > 0 ? (m.p_now - m.p_before) / m.dt : 0.0;
}
double Simulation::punch_impulse() const {
  return impl_->impact ? impl_->dyn.impulse() : 0.0;
}
Simulation::EnergyBudget Simulation::energy_budget() const {
  const auto& m = *impl_;
  EnergyBudget b;
  b.available = m.track_energy;
  if (!b.available) return b;
  b.elastic = m.mirror * m.energy();
  b.absorbed = m.mirror * m.absorbed;
  b.contact_loss = m.mirror * m.contact_loss;
  b.punch_work = m.mirror * m.punch_work;
  if (m.impact) {
    const double M = m.dyn.mass(), V = m.dyn.velocity(), V0 = m.scene.motion.V0;
    b.initial_kinetic = 0.5 * M * V0 * V0;
    b.punch_kinetic = 0.5 * M * V * V;
    // F sum (p^{n+1} - p^{n-1})/2 telescopes to F (p^N + p^{N-1} - p^0 - p^{-1})/2.
    b.force_work = m.dyn.force() * 0.5 * (m.dyn.p() + m.dyn.p_prev() + V0 * m.dt);
  }
  return b;
}
const SurfaceState& Simulation::surface() const {
  return impl_->surface;
}
double Simulation::stress_time() const {
  const bool lagged = impl_->scene.scheme.surface == SurfaceScheme::Sbp && impl_->step > 0;
  return time() - (lagged ? impl_->dt : 0.0);
}
std::vector<double> Simulation::punch_face() const {
  std::vector<double> f(impl_->nx);
  for (int i = 0; i < impl_->nx; ++i)
    f[i] = impl_->face(i);
  return f;
}
int Simulation::surface_solves_last_step() const {
  return impl_->solves;
}
void Simulation::compute_field(FieldKind kind, std::vector<float>& out) const {
  impl_->field(kind, out);
}
void Simulation::compute_field(FieldKind kind, std::vector<double>& out) const {
  const int nx = impl_->nx, ny = impl_->ny;
  out.assign(static_cast<size_t>(nx) * ny, 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      out[static_cast<size_t>(j) * nx + i] = impl_->node_value(kind, i, j);
}
double Simulation::node_value(FieldKind kind, int i, int j) const {
  return impl_->node_value(kind, i, j);
}
double Simulation::energy() const {
  return impl_->energy();
}
int Simulation::active_columns() const {
  return impl_->ia;
}
int Simulation::active_rows() const {
  return impl_->ja;
}
double Simulation::cell_updates() const {
  return impl_->updates;
}
void Simulation::disable_contact() {
  impl_->contact_enabled = false;
}
void Simulation::set_state(const std::vector<double>& un, const std::vector<double>& vn,
                           const std::vector<double>& up, const std::vector<double>& vp) {
  impl_->set_state(un, vn, up, vp);
}
void Simulation::apply_operator(const std::vector<double>& u, const std::vector<double>& v,
                                std::vector<double>& Lu, std::vector<double>& Lv) const {
  impl_->apply(u, v, Lu, Lv);
}
std::vector<double> Simulation::mass_weights() const {
  std::vector<double> w(static_cast<size_t>(impl_->nx) * impl_->ny);
  for (int j = 0; j < impl_->ny; ++j)
    for (int i = 0; i < impl_->nx; ++i)
      w[static_cast<size_t>(j) * impl_->nx + i] = (j == 0 ? 0.5 : 1.0) * impl_->column_weight[i];
  return w;
}

} // namespace indentlab
