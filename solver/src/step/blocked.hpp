#pragma once
/// @file blocked.hpp
/// Temporal blocking (SBP closure): several steps in one
/// pass over the rows. Included by the engine's instantiations.

#include <algorithm>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "grid/active_region.hpp"
#include "grid/flush_denormals.hpp"
#include "indentlab/pass_choice.hpp"
#include "step/block_probes.hpp"
#include "step/engine.hpp"

namespace indentlab {

// Temporal blocking (SBP closure): T steps in one pass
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
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::advance_many(int n, const std::function<void()>& on_step) {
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

// Steps per pass: the one choice of path (indentlab/pass_choice.hpp).
template <typename Real, typename Geometry> int Engine<Real, Geometry>::block_length() const {
  // Not blocked: the paper's closure (its surface solve and edge iteration
  // are global along the surface within a step) and impact (the punch's
  // motion depends on the load of every step; the energy budget reads the
  // levels the sweep overwrites). Both geometries: r-z sweeps its own row
  // kernel and has no mirror ghost column.
  PassInputs in;
  in.blockable = scene.scheme.surface == SurfaceScheme::Sbp && !impact && !track_energy;
  in.requested = time_block;
  in.columns = nx;
  in.active_columns = ia;
  in.active_rows = ja;
  in.threads = threads;
  in.real_bytes = sizeof(Real);
  return choose_steps_per_pass(in);
}

// One pass of T levels: the plan (each level's active region and arrays),
// the waves over the rows, then the levels handed over as advance() would.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::advance_block(int T, const std::function<void()>& on_step) {
  BlockPlan b;
  b.T = T;
  b.step0 = step;
  b.ia_k.resize(T + 1);
  b.ja_k.resize(T + 1);
  for (int k = 1; k <= T; ++k) {
    grow_active_region((b.step0 + k - 1) * dt, punch.penetration((b.step0 + k) * dt));
    b.ia_k[k] = ia;
    b.ja_k[k] = ja;
  }
  ja = b.ja_k[1];
  fill_symmetry_ghosts();
  const size_t per = static_cast<size_t>(nx);
  level_u.resize(per * T);
  level_v.resize(per * T);
  level_s.resize(per * T);
  level_c.resize(per * T);
  // Level k reads the arrays of level k-1 and writes over those of k-2:
  // odd levels read (u_now, v_now) and write (u_prev, v_prev), even levels the
  // reverse.
  b.A[0] = levels.u_now.data();
  b.A[1] = levels.v_now.data();
  b.B[0] = levels.u_prev.data();
  b.B[1] = levels.v_prev.data();
  b.C2 = static_cast<Real>((dt / h) * (dt / h));
  b.cu_y = static_cast<Real>(kappa) * b.C2;
  b.cxy = static_cast<Real>(0.25 * (1.0 - kappa)) * b.C2;
  b.bottom = damping.first_bottom_row;
  b.ia_max = b.ia_k[T];
  b.ja_max = b.ja_k[T];
  b.waves = b.ja_max + 2 * (T - 1) + 2; // + 2: the contact of the last level
  block_plan_probes(b);
  probe_levels.resize(probes.size() * static_cast<size_t>(T));
  const bool parallel = threads > 1 && static_cast<double>(b.ia_max) * b.ja_max >= grid::kParallelCells &&
                        b.ia_max >= 32 * threads;
  // Serial runs sweep outside any OpenMP region: libgomp allocates a team
  // for every region, even a region of one thread (if (false)), and that
  // allocation is fatal when memory runs out (docs/engineering/reliability.md).
  if (parallel) {
#pragma omp parallel num_threads(threads)
    {
#ifdef _OPENMP
      block_sweep_waves(b, omp_get_thread_num(), omp_get_num_threads());
#else
      block_sweep_waves(b, 0, 1);
#endif
    }
  } else {
    block_sweep_waves(b, 0, 1);
  }
  if (T % 2 == 1) {
    levels.swap_levels();
  }
  block_hand_over(b, on_step);
}

// Contact and surface state of level k (its row 0 done), on one thread.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_finish_surface(const BlockPlan& b, int k) {
  const size_t per = static_cast<size_t>(nx);
  const bool even = k % 2 == 0;
  if (even) {
    levels.swap_levels();
  }
  ia = b.ia_k[k];
  if (contact_enabled) contact_nodal(punch.penetration((b.step0 + k) * dt));
  // The active nodes only (the others are at rest: zero, out of contact).
  const size_t off = per * static_cast<size_t>(k - 1);
  for (int i = 0; i < ia; ++i) {
    level_u[off + i] = static_cast<double>(levels.u_prev[levels.at(i, 0)]);
    level_v[off + i] = static_cast<double>(levels.v_prev[levels.at(i, 0)]);
    level_s[off + i] = surface.sigma_yy[i];
    level_c[off + i] = in_contact[i];
  }
  Geometry::mirror_row(levels.u_prev.data() + levels.at(0, 0), levels.v_prev.data() + levels.at(0, 0));
  if (even) {
    levels.swap_levels();
  }
}

// Thread tid of nt sweeps columns [c0, c1) of every wave.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_sweep_waves(const BlockPlan& b, int tid, int nt) {
  const int T = b.T;
  const int c0 = static_cast<int>(static_cast<long>(b.ia_max) * tid / nt);
  const int c1 = static_cast<int>(static_cast<long>(b.ia_max) * (tid + 1) / nt);
  for (int w = 0; w < b.waves; ++w) {
    if (tid == 0 && w >= 1 && (w - 1) % 2 == 0 && (w - 1) / 2 + 1 <= T)
      block_finish_surface(b, (w - 1) / 2 + 1);
    {
      const grid::FlushDenormals flush(true); // the rows of this wave (not the contact above)
      for (int k = 1; k <= T; ++k) {
        const int r = w - 2 * (k - 1);
        if (r < 0 || r >= b.ja_k[k]) continue;
        const int i1 = std::min(c1, b.ia_k[k]);
        Real* const* src = k % 2 == 1 ? b.A : b.B;
        Real* const* dst = k % 2 == 1 ? b.B : b.A;
        if (r == 0) {
          if (c0 < i1) surface_row_sbp(src[0], src[1], dst[0], dst[1], c0, i1, damping);
          continue;
        }
        const size_t row = levels.at(0, r);
        const Real *pu = src[0] + row, *pv = src[1] + row;
        Real *qu = dst[0] + row, *qv = dst[1] + row;
        const int i_undamped = std::min(b.ia_k[k], nx - damping.cells);
        const int split = std::clamp(r >= b.bottom ? 0 : i_undamped, c0, std::max(c0, i1));
        if (c0 < split) geometry_row(pu, pv, qu, qv, nullptr, nullptr, c0, split, b.C2, b.cu_y, b.cxy);
        if (split < i1) {
          const Real* keep = r >= b.bottom ? &damping.keep_bottom[static_cast<size_t>(r - b.bottom) * nx]
                                           : damping.keep_x.data();
          const Real* scale = r >= b.bottom ? &damping.scale_bottom[static_cast<size_t>(r - b.bottom) * nx]
                                            : damping.scale_x.data();
          geometry_row(pu, pv, qu, qv, keep, scale, split, i1, b.C2, b.cu_y, b.cxy);
        }
        if (tid == 0) Geometry::mirror_row(qu, qv);
      }
    }
    if (nt > 1) {
#pragma omp barrier
    }
    // In the caller's floating-point environment, as node_value() after step().
    if (b.wave_samples[static_cast<size_t>(w)]) {
      if (tid == 0) block_sample_probes(b, w);
      if (nt > 1) {
#pragma omp barrier
      }
    }
  }
}

// Hand the levels over, as advance() would have after each step.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_hand_over(const BlockPlan& b, const std::function<void()>& on_step) {
  const int T = b.T, step0 = b.step0;
  const size_t per = static_cast<size_t>(nx);
  bool field_check = false;
  for (int k = 1; k <= T; ++k)
    field_check = field_check || field_check_due(step0 + k);
  struct Outside {
    int& level;
    ~Outside() { level = -1; }
  } outside{probe_level};
  for (int k = 1; k <= T; ++k) {
    step = step0 + k;
    ia = b.ia_k[k];
    ja = b.ja_k[k];
    const size_t off = per * static_cast<size_t>(k - 1);
    for (int i = 0; i < ia; ++i) {
      surface.u[i] = level_u[off + i];
      surface.v[i] = level_v[off + i];
      surface.sigma_yy[i] = level_s[off + i];
      in_contact[i] = level_c[off + i];
    }
    // The field is that of the last level: checked after it.
    finish_step(punch.penetration(step * dt), k == T && field_check);
    solves = 1;
    probe_level = k - 1;
    if (on_step) on_step();
  }
}

} // namespace indentlab
