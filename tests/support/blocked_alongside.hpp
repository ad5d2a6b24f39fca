#pragma once
/// @file blocked_alongside.hpp
/// The set-up and the end checks shared by the tests of the blocked path
/// (solver/test_blocking.cpp, solver/test_blocking_budget.cpp): one scene
/// run twice, blocked by Simulation::advance() (T steps a pass, column
/// tiles) and one step at a time by step() (the reference: the unblocked
/// sweep), stepped alongside so that every step is compared bit for bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <set>
#include <vector>

#include "indentlab/field_kind.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/testing/simulation_access.hpp"

namespace indentlab::testing {

/// Equal to the bit (NaN equals NaN; -0 differs from +0).
inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// What every blocked-path test compares at every step: the surface (u, v,
/// sigma_yy; one mismatch a node), the sub-grid edge, the load and the
/// active region.
inline int surface_mismatches(const Simulation& a, const Simulation& b) {
  int n = 0;
  const SurfaceState &sa = a.surface(), &sb = b.surface();
  for (int i = 0; i < a.nx(); ++i)
    if (!same_bits(sa.u[i], sb.u[i]) || !same_bits(sa.v[i], sb.v[i]) ||
        !same_bits(sa.sigma_yy[i], sb.sigma_yy[i]))
      ++n;
  if (!same_bits(a.edge_subgrid(), b.edge_subgrid()) || !same_bits(a.load(), b.load()) ||
      a.active_columns() != b.active_columns() || a.active_rows() != b.active_rows())
    ++n;
  return n;
}

/// The scene's blocked run and its reference. `block`: steps a pass (0:
/// automatic); `tile_columns`: columns a tile (0: automatic, 1: the
/// narrowest the pass allows, 32).
class BlockedAlongside {
public:
  BlockedAlongside(const Scene& scene, int block, int tile_columns) : ref(scene), blocked(scene) {
    blocked.set_time_block(block);
    SimulationTestAccess::set_tile_columns(blocked, tile_columns);
  }

  /// Steps both to the end: `blocked` by advance(37) (a pass size that does
  /// not divide the run, so that passes end anywhere), `ref` one step after
  /// each of its steps; `mismatches(ref, blocked)` is summed over the steps
  /// and the passes' tiles, threads and leans are kept.
  template <class Mismatches> void step_to_end(Mismatches&& mismatches) {
    while (!blocked.finished()) {
      blocked.advance(37, [&] {
        const int tiles = SimulationTestAccess::last_pass_tiles(blocked);
        if (tiles >= 2) leans.insert(SimulationTestAccess::last_pass_lean(blocked));
        most_tiles = std::max(most_tiles, tiles);
        most_threads = std::max(most_threads, SimulationTestAccess::last_pass_threads(blocked));
        ref.step();
        ASSERT_EQ(ref.step_index(), blocked.step_index());
        const int n =
            mismatches(static_cast<const Simulation&>(ref), static_cast<const Simulation&>(blocked));
        if (n > 0 && first_bad < 0) first_bad = ref.step_index();
        total_mismatches += n;
      });
    }
  }

  /// After step_to_end: no mismatch at any step; at least `min_tiles` tiles
  /// in a pass and, when the case asks for tiles on several threads, passes
  /// on all `threads`; both runs finished with the same cell updates and
  /// the same fields u and v.
  void expect_same_end(int min_tiles, int threads) const {
    EXPECT_EQ(total_mismatches, 0) << "first at step " << first_bad;
    EXPECT_GE(most_tiles, min_tiles) << "column tiles in a pass";
    if (threads > 1 && min_tiles > 0) {
      EXPECT_EQ(most_threads, threads) << "threads of the tiled passes";
    }
    EXPECT_TRUE(ref.finished());
    EXPECT_EQ(ref.cell_updates(), blocked.cell_updates());
    std::vector<float> fa, fb;
    for (FieldKind f : {FieldKind::U, FieldKind::V}) {
      ref.compute_field(f, fa);
      blocked.compute_field(f, fb);
      EXPECT_EQ(fa, fb) << to_string(f);
    }
  }

  Simulation ref, blocked;
  int total_mismatches = 0, first_bad = -1;
  int most_tiles = 0, most_threads = 0;
  std::set<int> leans; ///< of the passes of two tiles or more
};

} // namespace indentlab::testing
