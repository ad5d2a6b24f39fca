#pragma once
/// @file layer.hpp
/// The damping layer's coefficients (docs/method.md section 3.5): a builder
/// of per-column and per-cell arrays; a run without a layer uses none(), a
/// layer of no cells whose coefficients leave the update as it is
/// (keep = scale = 1). Internal header.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace indentlab::damping {

/// Quadratic damping profile over the last `cells` columns and rows (and,
/// for the whole-width plane of a sliding punch, the first `cells` columns):
/// g(s) = g_max s^2 with s in (0, 1] the depth into the layer, and
/// g_max = 3 ln(1/R) c1 / (2 L) for a target normal reflection R = 1e-4.
/// Stored as the update's coefficients keep = 1 - g dt/2 and
/// scale = 1 / (1 + g dt/2): per column (nx), and per cell in the bottom
/// layer (cells x nx, from row first_bottom_row; there the column and row
/// profiles add), so the kernel never divides.
template <typename Real> struct Layer {
  std::vector<double> gx, gy; ///< g dt / 2 per column (nx) / row (ny)
  std::vector<Real> keep_x, scale_x, keep_bottom, scale_bottom;
  int cells = 0, first_bottom_row = 0;
  /// Damped columns at the left end, [0, left_cells): 0 on the half domain
  /// (its left end is the symmetry line), `cells` on the whole width.
  int left_cells = 0;

  /// The layer of a scene with absorbing far boundaries: layer_cells thick,
  /// at most min(nx, ny) - 1; at both ends of x when both_ends (the whole
  /// width), at x = width only otherwise.
  static Layer absorbing(int nx, int ny, int layer_cells, double dt, double h, bool both_ends = false) {
    const int layer = std::min(layer_cells, std::min(both_ends ? nx / 2 : nx, ny) - 1);
    Layer d = build(nx, ny, layer, dt, h);
    if (both_ends) d.add_left_end(layer, dt, h);
    return d;
  }
  /// No layer: no cells, keep = scale = 1 in every column.
  static Layer none(int nx, int ny) { return build(nx, ny, 0, 0.0, 1.0); }

private:
  // The mirror image of the right end's profile over columns [0, layer),
  // added to the column coefficients and the bottom layer's cells.
  void add_left_end(int layer, double dt, double h) {
    left_cells = layer;
    const int nx = static_cast<int>(gx.size()), ny = static_cast<int>(gy.size());
    const double g_max = 3.0 * std::log(1.0e4) / (2.0 * std::max(layer, 1) * h);
    for (int i = 0; i < layer; ++i) {
      const double sx = static_cast<double>(layer - i) / layer;
      gx[i] = 0.5 * dt * g_max * sx * sx;
      keep_x[i] = static_cast<Real>(1.0 - gx[i]);
      scale_x[i] = static_cast<Real>(1.0 / (1.0 + gx[i]));
    }
    for (int j = first_bottom_row; j < ny; ++j)
      for (int i = 0; i < layer; ++i) {
        const double g = gx[i] + gy[j];
        const size_t k = static_cast<size_t>(j - first_bottom_row) * nx + i;
        keep_bottom[k] = static_cast<Real>(1.0 - g);
        scale_bottom[k] = static_cast<Real>(1.0 / (1.0 + g));
      }
  }

  static Layer build(int nx, int ny, int layer, double dt, double h) {
    Layer d;
    d.gx.assign(nx, 0.0);
    d.gy.assign(ny, 0.0);
    d.cells = layer;
    const double thickness = std::max(layer, 1) * h;
    const double g_max = 3.0 * std::log(1.0e4) / (2.0 * thickness);
    for (int i = nx - layer; i < nx; ++i) {
      const double sx = static_cast<double>(i - (nx - layer) + 1) / layer;
      d.gx[i] = 0.5 * dt * g_max * sx * sx;
    }
    for (int j = std::max(1, ny - layer); j < ny; ++j) {
      const double sy = static_cast<double>(j - (ny - layer) + 1) / layer;
      d.gy[j] = 0.5 * dt * g_max * sy * sy;
    }
    d.keep_x.resize(nx);
    d.scale_x.resize(nx);
    for (int i = 0; i < nx; ++i) {
      d.keep_x[i] = static_cast<Real>(1.0 - d.gx[i]);
      d.scale_x[i] = static_cast<Real>(1.0 / (1.0 + d.gx[i]));
    }
    d.first_bottom_row = ny - layer;
    d.keep_bottom.assign(static_cast<size_t>(layer) * nx, Real(1));
    d.scale_bottom.assign(d.keep_bottom.size(), Real(1));
    for (int j = d.first_bottom_row; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double g = d.gx[i] + d.gy[j];
        const size_t k = static_cast<size_t>(j - d.first_bottom_row) * nx + i;
        d.keep_bottom[k] = static_cast<Real>(1.0 - g);
        d.scale_bottom[k] = static_cast<Real>(1.0 / (1.0 + g));
      }
    return d;
  }
};

} // namespace indentlab::damping
