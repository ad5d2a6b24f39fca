#pragma once
/// @file field_sweep.hpp
/// A derived field over the whole grid (Simulation::compute_field: frames and
/// snapshots), row by row: the nodes of the boundary rows and columns through
/// node_value (fields/node_value.hpp), the interior nodes through the same
/// formulas with the choice of field and of one-sided differences made once
/// per row instead of at every node. Same operations in the same order as
/// node_value, so the same values, bit for bit. Included by the engine's
/// instantiations.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "step/engine.hpp"

namespace indentlab {

// Interior nodes 1 <= i < i_end of row j (0 < j < ny - 1, i_end <= nx - 1):
// node_value's centred differences, d/dx (w(i+1) - w(i-1)) / 2h and d/dy
// (w(j+1) - w(j-1)) / 2h, its hoop strain, and the field's formula.
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::interior_row(FieldKind kind, int j, int i_end, float* row) const {
  const double r2 = 1.0 / (2.0 * h), r1 = 1.0 / h;
  auto U = [&](int ii, int jj) { return static_cast<double>(levels.u_now[levels.at(ii, jj)]); };
  auto Vv = [&](int ii, int jj) { return static_cast<double>(levels.v_now[levels.at(ii, jj)]); };
  auto dx = [&](auto& w, int i) { return (w(i + 1, j) - w(i - 1, j)) * r2; };
  auto dy = [&](auto& w, int i) { return (w(i, j + 1) - w(i, j - 1)) * r2; };
  auto hoop = [&](int i) { return Geometry::hoop(U, i, j, h, r1); };
  auto sigma_xx = [&](int i) { return dx(U, i) + lambda * (hoop(i) + dy(Vv, i)); };
  auto sigma_yy = [&](int i) { return dy(Vv, i) + lambda * (dx(U, i) + hoop(i)); };
  auto sigma_xy = [&](int i) { return kappa * (dy(U, i) + dx(Vv, i)); };
  auto sweep = [&](auto value) {
    for (int i = 1; i < i_end; ++i)
      row[i] = static_cast<float>(value(i));
  };
  switch (kind) {
  case FieldKind::U: return sweep([&](int i) { return U(i, j); });
  case FieldKind::V: return sweep([&](int i) { return Vv(i, j); });
  case FieldKind::Displacement: return sweep([&](int i) { return std::hypot(U(i, j), Vv(i, j)); });
  case FieldKind::Speed:
    return sweep([&](int i) {
      return std::hypot(U(i, j) - static_cast<double>(levels.u_prev[levels.at(i, j)]),
                        Vv(i, j) - static_cast<double>(levels.v_prev[levels.at(i, j)])) /
             dt;
    });
  case FieldKind::Divergence: return sweep([&](int i) { return dx(U, i) + hoop(i) + dy(Vv, i); });
  case FieldKind::Curl: return sweep([&](int i) { return dx(Vv, i) - dy(U, i); });
  case FieldKind::SigmaXX: return sweep(sigma_xx);
  case FieldKind::SigmaYY: return sweep(sigma_yy);
  case FieldKind::SigmaXY: return sweep(sigma_xy);
  case FieldKind::MaxShear:
    return sweep([&](int i) { return std::hypot(0.5 * (sigma_xx(i) - sigma_yy(i)), sigma_xy(i)); });
  case FieldKind::SigmaTT: return sweep([&](int i) { return hoop(i) + lambda * (dx(U, i) + dy(Vv, i)); });
  }
  for (int i = 1; i < i_end; ++i)
    row[i] = static_cast<float>(node_value(kind, i, j));
}

// The field, ny*nx, x fastest; 0 outside the active region (node_value's rule).
template <typename Real, typename Geometry>
void Engine<Real, Geometry>::field(FieldKind kind, std::vector<float>& out) const {
  out.resize(static_cast<size_t>(nx) * ny);
  const int jmax = std::min(ny, ja + 1), imax = std::min(nx, ia + 1);
  std::fill(out.begin() + static_cast<std::ptrdiff_t>(jmax) * nx, out.end(), 0.0f);
  const int i_end = std::max(1, std::min(imax, nx - 1)); // interior columns end here
  for (int j = 0; j < jmax; ++j) {
    float* row = out.data() + static_cast<size_t>(j) * nx;
    std::fill(row + imax, row + nx, 0.0f);
    const bool interior = j > 0 && j < ny - 1;
    if (interior) {
      row[0] = static_cast<float>(node_value(kind, 0, j));
      interior_row(kind, j, i_end, row);
    }
    for (int i = interior ? i_end : 0; i < imax; ++i)
      row[i] = static_cast<float>(node_value(kind, i, j));
  }
}

} // namespace indentlab
