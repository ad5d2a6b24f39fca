#pragma once
/// @file block_budget.hpp
/// The energy budget (energy/budget.hpp) in a blocked pass (step/blocked.hpp).
/// Included by the engine's instantiations.

#include <algorithm>
#include <vector>

#include "energy/budget.hpp"
#include "energy/budget_cells.hpp"
#include "step/engine.hpp"

namespace indentlab {

// The budget of step n -> n+1 reads levels n-1 and n+1 on the surface row
// and in the damping layer, and level n on the surface row (friction). In a
// pass, level k is written over level k - 2: before it is, the cells the
// budget reads (energy/budget_cells.hpp) are copied (block_keep_old), level
// k - 2 into the store of level k. So the store of level k holds level
// k - 2, that of level k + 1 level k - 1 and that of level k + 2 level k;
// the last two levels are the arrays after the pass. The terms of each
// level are then summed at the hand-over by account_energy itself, in its
// order, from the same values: the sums of step by step to the bit.
template <typename Real, typename Geometry> energy::BudgetCells Engine<Real, Geometry>::budget_cells() const {
  return energy::BudgetCells::of(nx, ny, damping.cells, damping.left_cells, damping.first_bottom_row);
}

template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_plan_budget(const BlockPlan& b) {
  if (!track_energy) return;
  const size_t n = budget_cells().count * static_cast<size_t>(b.T);
  if (level_old_u.size() < n) {
    level_old_u.resize(n);
    level_old_v.resize(n);
  }
}

// Level k is about to write columns [c0, i1) of row r over level k - 2 (qu,
// qv: that row at column 0): the cells the budget reads, kept.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_keep_old(int k, int r, int c0, int i1, const Real* qu, const Real* qv) {
  const energy::BudgetCells cells = budget_cells();
  const size_t level = cells.count * static_cast<size_t>(k - 1);
  auto keep = [&](int from, int to) {
    const int a = std::max(from, c0), z = std::min(to, i1);
    if (a >= z) return;
    const long c = static_cast<long>(level + cells.at(a, r));
    std::copy(qu + a, qu + z, level_old_u.begin() + c);
    std::copy(qv + a, qv + z, level_old_v.begin() + c);
  };
  if (r == 0 || r >= cells.bottom) {
    keep(0, nx);
    return;
  }
  keep(0, cells.left);
  keep(cells.right(), nx);
}

// The levels of step k of a pass (levels n-1, n, n+1 = k - 2, k - 1, k), at
// the hand-over: a level's store where it holds the level, else the arrays
// (level T in u_now, T - 1 in u_prev). Level k - 2 is always in the store.
template <typename Real, typename Geometry> struct Engine<Real, Geometry>::BlockLevels {
  const Engine& e;
  energy::BudgetCells cells;
  const Real *old_u = nullptr, *old_v = nullptr;   // level k - 2, by cell
  const Real* now_u = nullptr;                     // level k - 1, by cell or (now_stored false) by node
  const Real *next_u = nullptr, *next_v = nullptr; // level k, by cell or (next_stored false) by node
  bool now_stored = true, next_stored = true;

  BlockLevels(const Engine& engine, const BlockPlan& b, int k) : e(engine), cells(engine.budget_cells()) {
    auto store = [&](const std::vector<Real>& s, int level) {
      return s.data() + cells.count * static_cast<size_t>(level - 1);
    };
    old_u = store(e.level_old_u, k);
    old_v = store(e.level_old_v, k);
    now_stored = k + 1 <= b.T;
    now_u = now_stored ? store(e.level_old_u, k + 1) : e.levels.u_prev.data(); // k = T: level T - 1
    next_stored = k + 2 <= b.T;
    const bool last = k == b.T;
    next_u = next_stored ? store(e.level_old_u, k + 2) : (last ? e.levels.u_now : e.levels.u_prev).data();
    next_v = next_stored ? store(e.level_old_v, k + 2) : (last ? e.levels.v_now : e.levels.v_prev).data();
  }
  void layer_change(size_t, int i, int j, double* du, double* dv) const {
    const size_t c = cells.at(i, j), n = next_stored ? c : e.levels.at(i, j);
    *du = static_cast<double>(next_u[n]) - static_cast<double>(old_u[c]);
    *dv = static_cast<double>(next_v[n]) - static_cast<double>(old_v[c]);
  }
  // Row 0: cell i is node i of the store.
  double u_next(int i) const { return next_u[next_stored ? i : e.levels.at(i, 0)]; }
  double v_next(int i) const { return next_v[next_stored ? i : e.levels.at(i, 0)]; }
  double u_now(int i) const { return now_u[now_stored ? i : e.levels.at(i, 0)]; }
  double u_old(int i) const { return old_u[i]; }
  double v_old(int i) const { return old_v[i]; }
};

// The budget's terms of level k, as advance() sums them within its step
// (step = n; the contact state of level k restored: contact/block_contact.hpp).
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::block_account_energy(const BlockPlan& b, int k) {
  if (!track_energy) return;
  const int now = step;
  step = b.step0 + k - 1;
  account_energy(b.p_k[k], BlockLevels(*this, b, k));
  step = now;
}

} // namespace indentlab
