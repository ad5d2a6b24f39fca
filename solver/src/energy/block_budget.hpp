#pragma once
/// @file block_budget.hpp
/// The energy budget (energy/budget.hpp) in a blocked pass (step/blocked.hpp).
/// Included by the engine's instantiations.

#include <algorithm>

#include "energy/budget.hpp"
#include "step/engine.hpp"

namespace indentlab {

// The budget of step n -> n+1 reads levels n-1 and n+1 on the surface row
// and in the damping layer, and level n on the surface row (friction). In a
// pass, level k is written over level k - 2: before it is, the cells the
// budget reads are copied (block_keep_old), level k - 2 into the store of
// level k. So the store of level k holds level k - 2, that of level k + 1
// level k - 1 and that of level k + 2 level k; the last two levels are the
// arrays after the pass. The terms of each level are then summed at the
// hand-over by account_energy itself, in its order, from the same values:
// the sums of step by step to the bit.
//
// The cells: row 0 whole ([0, nx): the surface nodes), then rows 1.. of the
// layer, each with its left end [0, left) and right end [right, nx) above
// the bottom layer and whole within it (for_layer_cells' cells, row by row).
template <typename Real, typename Geometry> size_t Engine<Real, Geometry>::budget_cell(int i, int j) const {
  const int bottom = damping.first_bottom_row;
  const int right = nx - damping.cells;
  const int left = std::min(damping.left_cells, std::max(0, right));
  const size_t side = static_cast<size_t>(left) + static_cast<size_t>(nx - std::max(left, right));
  if (j == 0) return static_cast<size_t>(i);
  if (j >= bottom)
    return static_cast<size_t>(nx) * (1 + static_cast<size_t>(j - bottom)) +
           side * static_cast<size_t>(bottom - 1) + static_cast<size_t>(i);
  const size_t row = static_cast<size_t>(nx) + side * static_cast<size_t>(j - 1);
  return row + static_cast<size_t>(i < left ? i : left + i - std::max(left, right));
}

template <typename Real, typename Geometry> size_t Engine<Real, Geometry>::budget_cells() const {
  return budget_cell(0, ny);
}

template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_plan_budget(const BlockPlan& b) {
  if (!track_energy) return;
  const size_t n = budget_cells() * static_cast<size_t>(b.T);
  if (level_old_u.size() < n) {
    level_old_u.resize(n);
    level_old_v.resize(n);
  }
}

// Level k is about to write columns [c0, i1) of row r over level k - 2 (qu,
// qv: that row at column 0): the cells the budget reads, kept.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_keep_old(const BlockPlan&, int k, int r, int c0, int i1, const Real* qu,
                                            const Real* qv) {
  const size_t level = budget_cells() * static_cast<size_t>(k - 1);
  auto keep = [&](int from, int to) {
    const int a = std::max(from, c0), z = std::min(to, i1);
    if (a >= z) return;
    const size_t c = level + budget_cell(a, r);
    std::copy(qu + a, qu + z, level_old_u.begin() + static_cast<long>(c));
    std::copy(qv + a, qv + z, level_old_v.begin() + static_cast<long>(c));
  };
  const int right = nx - damping.cells;
  if (r == 0 || r >= damping.first_bottom_row) {
    keep(0, nx);
    return;
  }
  const int left = std::min(damping.left_cells, std::max(0, right));
  keep(0, left);
  keep(std::max(left, right), nx);
}

// The levels of step k of a pass (levels n-1, n, n+1 = k - 2, k - 1, k),
// read at the hand-over (the arrays hold levels T in u_now, T - 1 in u_prev).
template <typename Real, typename Geometry> struct Engine<Real, Geometry>::BlockLevels {
  const Engine& e;
  const BlockPlan& b;
  int k;
  // Level k - 2 + d at cell (i, j): the store of level k + d, or the arrays.
  double at_level(int d, bool v, int i, int j) const {
    if (k + d <= b.T) {
      const size_t c = e.budget_cells() * static_cast<size_t>(k + d - 1) + e.budget_cell(i, j);
      return static_cast<double>(v ? e.level_old_v[c] : e.level_old_u[c]);
    }
    const bool last = k - 2 + d == b.T;
    const auto& a = v ? (last ? e.levels.v_now : e.levels.v_prev) : (last ? e.levels.u_now : e.levels.u_prev);
    return static_cast<double>(a[e.levels.at(i, j)]);
  }
  void layer_change(size_t, int i, int j, double* du, double* dv) const {
    *du = at_level(2, false, i, j) - at_level(0, false, i, j);
    *dv = at_level(2, true, i, j) - at_level(0, true, i, j);
  }
  double u_next(int i) const { return at_level(2, false, i, 0); }
  double v_next(int i) const { return at_level(2, true, i, 0); }
  double u_now(int i) const { return at_level(1, false, i, 0); }
  double u_old(int i) const { return at_level(0, false, i, 0); }
  double v_old(int i) const { return at_level(0, true, i, 0); }
};

// The budget's terms of level k, as advance() sums them within its step
// (step = n; the contact state of level k restored: contact/block_contact.hpp).
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_account_energy(const BlockPlan& b, int k) {
  if (!track_energy) return;
  const int now = step;
  step = b.step0 + k - 1;
  account_energy(b.p_k[k], BlockLevels{*this, b, k});
  step = now;
}

} // namespace indentlab
