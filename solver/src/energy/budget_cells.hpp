#pragma once
/// @file budget_cells.hpp
/// The cells the energy budget reads of levels n-1 and n+1, numbered for
/// the store of a blocked pass (energy/block_budget.hpp): row 0 whole (the
/// surface nodes), then rows 1.. of the damping layer, each with its left
/// end [0, left) and right end [right, nx) above the bottom layer and whole
/// within it (for_layer_cells' cells of the whole grid, row by row).
/// Internal header; no state.

#include <algorithm>
#include <cstddef>

namespace indentlab::energy {

struct BudgetCells {
  std::size_t nx = 0, side = 0, bottom_base = 0, count = 0;
  int bottom = 0, left = 0, gap = 0;

  /// The numbering for nx x ny nodes and a layer of `cells` columns at the
  /// right end, `left_cells` at the left, rows from first_bottom_row (>= 1) at the bottom.
  static BudgetCells of(int nx, int ny, int cells, int left_cells, int first_bottom_row) {
    BudgetCells c;
    const int right = nx - cells;
    c.nx = static_cast<std::size_t>(nx);
    c.left = std::min(left_cells, std::max(0, right));
    c.gap = std::max(c.left, right) - c.left;
    c.side = static_cast<std::size_t>(nx - c.gap);
    c.bottom = first_bottom_row;
    c.bottom_base = c.nx + c.side * static_cast<std::size_t>(first_bottom_row - 1);
    c.count = c.bottom_base + c.nx * static_cast<std::size_t>(std::max(0, ny - first_bottom_row));
    return c;
  }
  /// Columns [0, left) and [left + gap, nx) of a row above the bottom layer.
  int right() const { return left + gap; }
  /// The number of cell (i, j), which must be one of the budget's.
  std::size_t at(int i, int j) const {
    if (j == 0) return static_cast<std::size_t>(i);
    if (j >= bottom)
      return bottom_base + nx * static_cast<std::size_t>(j - bottom) + static_cast<std::size_t>(i);
    return nx + side * static_cast<std::size_t>(j - 1) + static_cast<std::size_t>(i < left ? i : i - gap);
  }
};

} // namespace indentlab::energy
