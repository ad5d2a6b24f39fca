#pragma once
/// @file block_probes.hpp
/// The probes (Simulation::set_probes: receivers' nodes) inside a blocked
/// pass, sampled at each level as soon as the rows they read are final.
/// Included by step/blocked.hpp.

#include <algorithm>

#include "step/engine.hpp"

namespace indentlab {

// When each probe of each level is sampled. Level k's row r is computed in
// wave r + 2(k - 1); its contact (row 0) runs at the start of wave 2k - 1;
// level k + 1 overwrites level k - 1's row r in wave r + 2k, level k + 2
// level k's in wave r + 2k + 2, and the surface state is level k's from the
// start of wave 2k - 1 to that of wave 2k + 1. A node at row j reads level
// k at rows j - 1..j + 1 (derivatives), level k - 1 at row j (speed), and
// the surface state only on row 0: all final and not yet overwritten at the
// end of wave j + 2k - 1. On row 0 the shear kinds (curl, sigma_xy, max
// shear: u_z one-sided from rows 0..2 under adhesive contact) wait one wave
// more for row 2 (they do not read level k - 1). A node beyond the last
// wave (j > ja of level k) reads nothing (node_value's 0 outside the active
// region): the last wave.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_plan_probes(BlockPlan& b) const {
  const std::size_t n = probes.size();
  b.probe_wave.assign(n * static_cast<std::size_t>(b.T), 0);
  b.wave_samples.assign(static_cast<std::size_t>(b.waves), 0);
  for (int k = 1; k <= b.T; ++k)
    for (std::size_t p = 0; p < n; ++p) {
      const FieldKind kind = probes[p].kind;
      const bool shear = kind == FieldKind::Curl || kind == FieldKind::SigmaXY || kind == FieldKind::MaxShear;
      const int third_row = probes[p].j == 0 && shear ? 1 : 0;
      const int w = std::min(probes[p].j + 2 * k - 1 + third_row, b.waves - 1);
      b.probe_wave[static_cast<std::size_t>(k - 1) * n + p] = w;
      b.wave_samples[static_cast<std::size_t>(w)] = 1;
    }
}

// After wave w (all threads done with it, none started on the next): the
// probes due, each with the engine set to its level (the arrays of levels k
// and k - 1 as u_now and u_prev, its active region) and set back after.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_sample_probes(const BlockPlan& b, int w) {
  const std::size_t n = probes.size();
  const int ia_now = ia, ja_now = ja;
  for (int k = 1; k <= b.T; ++k) {
    const std::size_t off = static_cast<std::size_t>(k - 1) * n;
    if (std::none_of(b.probe_wave.begin() + static_cast<long>(off),
                     b.probe_wave.begin() + static_cast<long>(off + n), [w](int pw) { return pw == w; }))
      continue;
    const bool odd = k % 2 == 1; // odd levels are in the arrays that held u_prev
    if (odd) levels.swap_levels();
    ia = b.ia_k[k];
    ja = b.ja_k[k];
    for (std::size_t p = 0; p < n; ++p)
      if (b.probe_wave[off + p] == w)
        probe_levels[off + p] = node_value(probes[p].kind, probes[p].i, probes[p].j);
    if (odd) levels.swap_levels();
  }
  ia = ia_now;
  ja = ja_now;
}

} // namespace indentlab
