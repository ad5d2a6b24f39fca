#pragma once
/// @file active_region.hpp
/// Sizes of the active region and of a parallel sweep. Internal header.

namespace indentlab::grid {

// Cells beyond the front c1 t + margin that the active region keeps
// (work only where waves can have reached). The discrete solution ahead of the physical
// front decays faster than exponentially; 16 cells keep the difference from a
// full-domain run at round-off (ActiveRegion.MatchesFullDomain).
constexpr int kActiveMargin = 16;

// Cells per step below which the sweep runs on one thread.
constexpr double kParallelCells = 1.0e5;

} // namespace indentlab::grid
