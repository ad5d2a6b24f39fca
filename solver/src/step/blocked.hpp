#pragma once
/// @file blocked.hpp
/// Temporal blocking (SBP closure): several steps in one
/// pass over the rows. Included by the engine's instantiations.

#include <algorithm>
#include <chrono>
#include <memory>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "grid/active_region.hpp"
#include "grid/flush_denormals.hpp"
#include "indentlab/pass_choice.hpp"
#include "step/block_probes.hpp"
#include "step/engine.hpp"
#include "step/tile_progress.hpp"

namespace indentlab {

// A tile whose right neighbour is swept on another core keeps this many waves
// behind it, and asks for the lines it reads from and writes into at the
// seam (block_fetch_seam) kFetchAheadWaves waves ahead, so that their
// transfer between the cores overlaps its work instead of stalling it at
// the tile's edge. Measured at 1000 x 500 on two threads (fixed and
// absorbing boundaries, double and float, docs/engineering/performance.md):
// where a cache line takes 360-560 ns from one core to the other and back,
// the pass went from 1.05-1.2e9 to 1.5-1.64e9 cell updates/s in double
// (step by step 1.0-1.25e9), 1.55-2.2e9 to 2.5-2.6e9 in float; where it
// takes 90-140 ns, within the runs' spread of one wave behind.
inline constexpr int kBehindWaves = 24;
inline constexpr int kFetchAheadWaves = 6;
// The lines fetched ahead are final only where the neighbour has finished
// their wave (block_fetch_seam).
static_assert(kFetchAheadWaves < kBehindWaves);

// Temporal blocking (SBP closure): T steps in one pass
// over the rows. Level k = 1..T (step0 + k) is computed at row r in wave
// w = r + 2 (k - 1), so that a wave touches 2T - 1 consecutive rows, which
// stay in cache. Level k reads rows r-1..r+1 of level k-1, finished at
// least one wave earlier, and overwrites level k-2 (same array), whose last
// reader ran one wave earlier too.
//
// The columns are cut into tiles whose edges lean by s columns per level
// (a cache line where the tiles are wide enough, else 1: cut_tiles in
// indentlab/pass_choice.hpp): tile m holds columns
// [e_m + s (k - 1), e_{m+1} + s (k - 1)) of level k (the first from column 0,
// the last to the level's active width). Level k of a tile then reads level
// k-1 only in its own columns and in the first s + 1 columns of the tile to
// its right, and no tile's level reads what the tile to its left writes: a
// tile depends on its right neighbour alone. Its wave w may start
// once the right neighbour has finished wave w - 1 (the rows its own level k
// reads, and the last reads of the level k-2 it overwrites); each tile
// publishes its finished waves (step/tile_progress.hpp) and the tile to its
// left waits for them, with no barrier. The tiles are swept from right to
// left, dealt round to the threads; a thread's tiles narrow enough to keep
// the 2T - 1 rows of the wave in its L2 cache let T grow on wide grids.
//
// The surface row is one more row of the sweep; its contact (local per node)
// and the ghost of row 0 follow one wave later, on each tile's own columns.
// The surface state of every level is kept and handed to on_step() after the
// pass. Same operations on the same values as advance(): identical results.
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

// The path's inputs (indentlab/pass_choice.hpp) for the run as it is now.
template <typename Real, typename Geometry> PassInputs Engine<Real, Geometry>::pass_inputs() const {
  // Not blocked: the paper's closure (its surface solve and edge iteration
  // are global along the surface within a step) and impact (the punch's
  // motion depends on the load of every step). Every geometry: r-z sweeps
  // its own row kernel and has no mirror ghost column. The energy budget
  // keeps what it reads of the levels the sweep overwrites
  // (energy/block_budget.hpp).
  PassInputs in;
  in.blockable = scene.scheme.surface == SurfaceScheme::Sbp && !impact;
  in.requested = time_block;
  in.requested_tile_columns = tile_columns;
  in.columns = nx;
  in.active_columns = ia;
  in.active_rows = ja;
  in.threads = threads;
  in.real_bytes = sizeof(Real);
  in.probes = !probes.empty();
  in.cores_shared = cores_shared;
  return in;
}

// Steps per pass: the one choice of path (indentlab/pass_choice.hpp).
// Where both paths are measured (path_measured), the one the selector has.
template <typename Real, typename Geometry> int Engine<Real, Geometry>::block_length() const {
  const PassInputs in = pass_inputs();
  const int T = choose_steps_per_pass(in);
  path_timed = T > 1 && path_measured(in, T);
  return path_timed && path_selector.path() == PathSelector::Path::StepByStep ? 1 : T;
}

// One pass of T levels: the plan (each level's active region, penetration
// and arrays), the tiles swept, then the levels handed over as advance() would.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::advance_block(int T, const std::function<void()>& on_step) {
  const double start = path_timed ? path_seconds() : 0.0;
  const double updates_before = updates;
  BlockPlan b;
  b.T = T;
  b.step0 = step;
  b.ia_k.resize(T + 1);
  b.ja_k.resize(T + 1);
  b.p_k.resize(T + 1);
  for (int k = 1; k <= T; ++k) {
    grow_active_region((b.step0 + k - 1) * dt, punch.penetration((b.step0 + k) * dt));
    b.ia_k[k] = ia;
    b.ja_k[k] = ja;
    b.p_k[k] = punch.penetration((b.step0 + k) * dt);
  }
  block_plan_contact(b);
  block_plan_budget(b);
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
  PassInputs in = pass_inputs();
  in.active_columns = b.ia_k[1];
  in.active_rows = b.ja_max;
  const int team = pass_threads(in, T);
  // Serial runs sweep outside any OpenMP region: libgomp allocates a team
  // for every region, even a region of one thread (if (false)), and that
  // allocation is fatal when memory runs out (docs/engineering/reliability.md).
  if (team > 1) {
#pragma omp parallel num_threads(team)
    {
#ifdef _OPENMP
      const int tid = omp_get_thread_num(), nt = omp_get_num_threads();
#else
      const int tid = 0, nt = 1;
#endif
      // Probes are sampled between barriers of the whole team: one tile a thread.
#pragma omp single
      {
        block_plan_tiles(b, probes.empty() ? pass_tiles(in, T, nt) : nt);
        b.remote_neighbour = nt > 1;
      }
      for (int q = tid; q < b.tiles; q += nt)
        block_sweep_tile(b, b.tiles - 1 - q, nt > 1 && !probes.empty());
    }
  } else {
    block_plan_tiles(b, probes.empty() ? pass_tiles(in, T, 1) : 1);
    for (int m = b.tiles - 1; m >= 0; --m)
      block_sweep_tile(b, m, false);
  }
  last_pass_tiles = b.tiles;
  last_pass_lean = b.lean;
  last_pass_threads = team;
  if (T % 2 == 1) {
    levels.swap_levels();
  }
  // The caller's work after each level (on_step: the recording, a snapshot's
  // fields) is not the path's: step by step it falls outside the measured
  // step as well (advance), and a snapshot in a window would make whichever
  // path it fell to look slower.
  const double callers_seconds = block_hand_over(b, on_step);
  if (path_timed)
    path_selector.record(PathSelector::Path::Blocked, updates - updates_before,
                         path_seconds() - start - callers_seconds);
}

// The tiles (cut_tiles: their left edges at level 1 and their lean) and
// their progress.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_plan_tiles(BlockPlan& b, int tiles) {
  TileCuts cuts = cut_tiles(b.ia_k[1], tiles, b.T, sizeof(Real));
  b.tiles = tiles;
  b.lean = cuts.lean;
  b.edge = std::move(cuts.edge);
  b.progress = std::make_unique<TileProgress[]>(static_cast<size_t>(tiles));
}

// Columns [*i0, *i1) of tile m at level k.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::BlockPlan::columns_of(int m, int k, int* i0, int* i1) const {
  *i0 = m == 0 ? 0 : edge[static_cast<size_t>(m)] + lean * (k - 1);
  *i1 = m == tiles - 1 ? ia_k[k] : edge[static_cast<size_t>(m) + 1] + lean * (k - 1);
}

// Contact and surface state of level k (its row 0 done) on tile m's columns.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_finish_surface(const BlockPlan& b, int k, int m) {
  int i0 = 0, i1 = 0;
  b.columns_of(m, k, &i0, &i1);
  Real* const* level = k % 2 == 1 ? b.B : b.A;  // level k
  Real* const* before = k % 2 == 1 ? b.A : b.B; // level k - 1
  const size_t row0 = levels.at(0, 0);
  Real *u0 = level[0] + row0, *v0 = level[1] + row0;
  if (contact_enabled) contact_columns(b.p_k[k], block_punch_level(b, k), i0, i1, u0, v0, before[0] + row0);
  block_keep_contact(k, i0, i1);
  // The active nodes only (the others are at rest: zero, out of contact).
  const size_t off = static_cast<size_t>(nx) * static_cast<size_t>(k - 1);
  for (int i = i0; i < i1; ++i) {
    level_u[off + i] = static_cast<double>(u0[i]);
    level_v[off + i] = static_cast<double>(v0[i]);
    level_s[off + i] = surface.sigma_yy[i];
    level_c[off + i] = in_contact[i];
  }
  if (m == 0) Geometry::mirror_row(u0, v0);
}

// The lines at tile m's right edge that wave w reads from (level k - 1)
// and writes over (level k - 2) in its right neighbour's columns, asked for
// ahead of the wave: [i1 - lean, i1] of level k - 1 at row r + 1 (the new row
// of the three level k reads) and [i1 - 2 lean, i1) of level k - 2 at row r
// (with intent to write), r = w - 2 (k - 1). The neighbour has finished
// wave w and writes none of them again in this pass (its columns lean right).
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_fetch_seam(const BlockPlan& b, int m, int w) const {
  const int line = static_cast<int>(64 / sizeof(Real));
  for (int k = 2; k <= b.T; ++k) {
    const int r = w - 2 * (k - 1);
    if (r < 1 || r + 1 >= b.ja_k[k]) continue;
    int i0 = 0, i1 = 0;
    b.columns_of(m, k, &i0, &i1);
    if (i1 >= nx || i1 - 2 * b.lean < i0) continue;
    const Real* const* read = k % 2 == 1 ? b.A : b.B;
    Real* const* written = k % 2 == 1 ? b.B : b.A;
    const size_t next = levels.at(0, r + 1), here = levels.at(0, r);
    for (int a = 0; a < 2; ++a) {
      for (int c = i1 - b.lean; c < i1 + line; c += line)
        __builtin_prefetch(read[a] + next + std::min(c, i1), 0);
      for (int c = i1 - 2 * b.lean; c < i1; c += line)
        __builtin_prefetch(written[a] + here + c, 1);
      __builtin_prefetch(written[a] + here + i1 - 1, 1);
    }
  }
}

// Every wave of tile m, each once the tile to its right has finished the
// wave before (or kBehindWaves waves more, on another core). team: the whole
// team samples the probes between barriers (one tile a thread).
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_sweep_tile(const BlockPlan& b, int m, bool team) {
  const int T = b.T;
  const TileProgress* right = m + 1 < b.tiles ? &b.progress[static_cast<size_t>(m) + 1] : nullptr;
  // Behind a neighbour on another core (not where the team meets at the
  // probes' barriers, which would deadlock on it): kBehindWaves behind it,
  // fetching the seam's lines kFetchAheadWaves ahead.
  const bool behind = b.remote_neighbour && !team;
  for (int w = 0; w < b.waves; ++w) {
    if (right != nullptr) {
      right->wait_for(behind ? std::min(w + kBehindWaves, b.waves) : w);
      if (behind) block_fetch_seam(b, m, w + kFetchAheadWaves);
    }
    if (w >= 1 && (w - 1) % 2 == 0 && (w - 1) / 2 + 1 <= T) block_finish_surface(b, (w - 1) / 2 + 1, m);
    {
      const grid::FlushDenormals flush(true); // the rows of this wave (not the contact above)
      for (int k = 1; k <= T; ++k) {
        const int r = w - 2 * (k - 1);
        if (r < 0 || r >= b.ja_k[k]) continue;
        int c0 = 0, i1 = 0;
        b.columns_of(m, k, &c0, &i1);
        Real* const* src = k % 2 == 1 ? b.A : b.B;
        Real* const* dst = k % 2 == 1 ? b.B : b.A;
        if (track_energy) block_keep_old(k, r, c0, i1, dst[0] + levels.at(0, r), dst[1] + levels.at(0, r));
        if (r == 0) {
          if (c0 < i1) surface_row_sbp(src[0], src[1], dst[0], dst[1], c0, i1, damping);
          continue;
        }
        const size_t row = levels.at(0, r);
        const Real *pu = src[0] + row, *pv = src[1] + row;
        Real *qu = dst[0] + row, *qv = dst[1] + row;
        // The layer's left end (the whole-width plane), the undamped part, the layer.
        const int i_undamped = std::min(b.ia_k[k], nx - damping.cells);
        const int left =
            std::clamp(r >= b.bottom ? 0 : std::min(damping.left_cells, i_undamped), c0, std::max(c0, i1));
        const int split = std::clamp(r >= b.bottom ? 0 : i_undamped, left, std::max(left, i1));
        if (c0 < left)
          geometry_row(pu, pv, qu, qv, damping.keep_x.data(), damping.scale_x.data(), c0, left, b.C2, b.cu_y,
                       b.cxy);
        if (left < split) geometry_row(pu, pv, qu, qv, nullptr, nullptr, left, split, b.C2, b.cu_y, b.cxy);
        if (split < i1) {
          const Real* keep = r >= b.bottom ? &damping.keep_bottom[static_cast<size_t>(r - b.bottom) * nx]
                                           : damping.keep_x.data();
          const Real* scale = r >= b.bottom ? &damping.scale_bottom[static_cast<size_t>(r - b.bottom) * nx]
                                            : damping.scale_x.data();
          geometry_row(pu, pv, qu, qv, keep, scale, split, i1, b.C2, b.cu_y, b.cxy);
        }
        if (m == 0) Geometry::mirror_row(qu, qv);
      }
    }
    b.progress[static_cast<size_t>(m)].publish(w + 1);
    // In the caller's floating-point environment, as node_value() after step(),
    // with every tile at the end of wave w.
    if (b.wave_samples[static_cast<size_t>(w)]) {
      if (team) {
#pragma omp barrier
      }
      if (m == 0) block_sample_probes(b, w);
      if (team) {
#pragma omp barrier
      }
    }
  }
}

// Hand the levels over, as advance() would have after each step.
template <typename Real, typename Geometry>
double Engine<Real, Geometry>::block_hand_over(const BlockPlan& b, const std::function<void()>& on_step) {
  const int T = b.T, step0 = b.step0;
  const size_t per = static_cast<size_t>(nx);
  bool field_check = false;
  for (int k = 1; k <= T; ++k)
    field_check = field_check || field_check_due(step0 + k);
  struct Outside {
    int& level;
    ~Outside() { level = -1; }
  } outside{probe_level};
  double callers_seconds = 0;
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
    block_restore_contact(b, k);
    block_account_energy(b, k);
    // The field is that of the last level: checked after it.
    finish_step(punch.penetration(step * dt), k == T && field_check);
    solves = 1;
    probe_level = k - 1;
    if (on_step) {
      const double t0 = path_timed ? path_seconds() : 0.0;
      on_step();
      if (path_timed) callers_seconds += path_seconds() - t0;
    }
  }
  return callers_seconds;
}

} // namespace indentlab
