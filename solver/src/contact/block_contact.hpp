#pragma once
/// @file block_contact.hpp
/// The contact state of each level of a blocked pass (step/blocked.hpp)
/// beyond the surface's u, v, sigma_yy and in_contact: the sliding punch's
/// place, friction's shear and stick state, and the nodal reactions of the
/// energy budget. Included by the engine's instantiations.

#include <algorithm>

#include "step/engine.hpp"

namespace indentlab {

// Each level's punch, as advance() places it within its step (place_punch
// at t_{n+1}, sliding_step = x_p^{n+1} - x_p^n); the level arrays sized.
template <typename Real, typename Geometry> void Engine<Real, Geometry>::block_plan_contact(BlockPlan& b) {
  const size_t per = static_cast<size_t>(nx), n = per * static_cast<size_t>(b.T);
  b.x_k.assign(static_cast<size_t>(b.T) + 1, x_punch);
  b.shift_k.assign(static_cast<size_t>(b.T) + 1, 0.0);
  if (sliding) level_profile.resize(n);
  for (int k = 1; k <= b.T; ++k) {
    if (sliding) {
      b.x_k[k] = punch.position((b.step0 + k) * dt);
      double* level = &level_profile[per * static_cast<size_t>(k - 1)];
      for (int i = 0; i < nx; ++i)
        level[i] = punch.profile(x_of(i) - b.x_k[k]);
    }
    b.shift_k[k] = b.x_k[k] - punch.position((b.step0 + k - 1) * dt);
  }
  if (friction) {
    level_xy.resize(n);
    level_stick.resize(n);
  }
  if (track_energy) {
    level_react_u.resize(n);
    level_react_v.resize(n);
  }
}

template <typename Real, typename Geometry>
typename Engine<Real, Geometry>::PunchLevel Engine<Real, Geometry>::block_punch_level(const BlockPlan& b,
                                                                                      int k) const {
  const double* at =
      sliding ? &level_profile[static_cast<size_t>(nx) * static_cast<size_t>(k - 1)] : profile.data();
  return {at, b.x_k[k], b.shift_k[k]};
}

// After level k's contact on nodes [i0, i1): what the next level's contact
// overwrites, kept.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_keep_contact(int k, int i0, int i1) {
  const size_t off = static_cast<size_t>(nx) * static_cast<size_t>(k - 1);
  for (int i = i0; i < i1; ++i) {
    if (friction) {
      level_xy[off + i] = surface.sigma_xy[i];
      level_stick[off + i] = surface.stick[i];
    }
    if (track_energy) {
      level_react_u[off + i] = react_u[i];
      level_react_v[off + i] = react_v[i];
    }
  }
}

// At the hand-over of level k (its active region set): its kept state back
// in place, as advance() leaves it after its step.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_restore_contact(const BlockPlan& b, int k) {
  const size_t off = static_cast<size_t>(nx) * static_cast<size_t>(k - 1);
  if (sliding) {
    x_punch = b.x_k[k];
    std::copy_n(level_profile.begin() + static_cast<long>(off), nx, profile.begin());
  }
  for (int i = 0; i < ia; ++i) {
    if (friction) {
      surface.sigma_xy[i] = level_xy[off + i];
      surface.stick[i] = level_stick[off + i];
    }
    if (track_energy) {
      react_u[i] = level_react_u[off + i];
      react_v[i] = level_react_v[off + i];
    }
  }
}

} // namespace indentlab
