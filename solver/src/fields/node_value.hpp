#pragma once
/// @file node_value.hpp
/// Derived fields at a node (docs/method.md section 5; the hoop stress of
/// docs/axisymmetric.md). Included by the engine's instantiations.

#include <algorithm>
#include <cmath>

#include "step/engine.hpp"

namespace indentlab {

// One derived field at node (i, j), in double; 0 outside the active region
// (where no wave has arrived and the arrays are at rest).
template <typename Real, typename Geometry>
double Engine<Real, Geometry>::node_value(FieldKind kind, int i, int j) const {
  const int jmax = std::min(ny, ja + 1), imax = std::min(nx, ia + 1);
  if (i < 0 || j < 0 || i >= imax || j >= jmax) return 0.0;
  const double r2 = 1.0 / (2.0 * h), r1 = 1.0 / h;
  auto U = [&](int ii, int jj) { return static_cast<double>(levels.u_now[levels.at(ii, jj)]); };
  auto Vv = [&](int ii, int jj) { return static_cast<double>(levels.v_now[levels.at(ii, jj)]); };
  // Centred differences; on row 0 the z-derivatives from the closure's traction
  // (dz_v, dz_u), one-sided (first order) on the last row/column.
  // x-derivative; at i = 0 from the symmetry of section 3.3 (u odd: u_x = u1/h; v even: v_x = 0),
  // one-sided where column 0 is a far end (the whole width of a sliding punch).
  auto dx_of = [&](auto& w, bool odd) {
    if constexpr (Geometry::symmetry_line) {
      if (i == 0) return odd ? w(1, j) * r1 : 0.0;
    } else {
      if (i == 0) return (w(1, j) - w(0, j)) * r1;
    }
    if (i == nx - 1) return (w(i, j) - w(i - 1, j)) * r1;
    return (w(i + 1, j) - w(i - 1, j)) * r2;
  };
  auto dy_of = [&](auto& w) {
    if (j == 0) return (w(i, 1) - w(i, 0)) * r1;
    if (j == ny - 1) return (w(i, j) - w(i, j - 1)) * r1;
    return (w(i, j + 1) - w(i, j - 1)) * r2;
  };
  // Hoop strain u/r of the r-z geometry (u_r on the axis); 0 in the plane.
  auto hoop = [&]() { return Geometry::hoop(U, i, j, h, r1); };
  // v_z for the in-plane normal stresses: on the surface row from the
  // traction sigma_zz = v_z + lam (u_r + u/r) the closure imposes (0 outside
  // the contact, the reaction under it), second order where the one-sided
  // difference is first order; centred below.
  auto dz_v = [&]() {
    if (j == 0) return surface.sigma_yy[i] - lambda * (dx_of(U, true) + hoop());
    return dy_of(Vv);
  };
  // u_z likewise from the shear traction sigma_rz = kappa (u_z + v_r): 0 on
  // the free surface and under smooth contact, so u_z = -v_r there; under
  // adhesive contact (a shear reaction the closure does not record) the
  // second-order one-sided (-3 u_0 + 4 u_1 - u_2) / (2h); under friction
  // from the shear traction the law records (contact/friction_node.hpp),
  // as dz_v from sigma_zz; centred below.
  auto dz_u = [&]() {
    if (j != 0) return dy_of(U);
    if (friction) return surface.sigma_xy[i] / kappa - dx_of(Vv, false);
    const bool sheared = scene.contact == ContactKind::Adhesive && in_contact[i];
    if (!sheared || ny < 3) return -dx_of(Vv, false);
    return (-3.0 * U(i, 0) + 4.0 * U(i, 1) - U(i, 2)) * r2;
  };
  switch (kind) {
  case FieldKind::U: return U(i, j);
  case FieldKind::V: return Vv(i, j);
  case FieldKind::Displacement: return std::hypot(U(i, j), Vv(i, j));
  case FieldKind::Speed:
    return std::hypot(U(i, j) - static_cast<double>(levels.u_prev[levels.at(i, j)]),
                      Vv(i, j) - static_cast<double>(levels.v_prev[levels.at(i, j)])) /
           dt;
  case FieldKind::Divergence: return dx_of(U, true) + hoop() + dz_v();
  case FieldKind::Curl: return dx_of(Vv, false) - dz_u();
  case FieldKind::SigmaXX: return dx_of(U, true) + lambda * (hoop() + dz_v());
  case FieldKind::SigmaYY:
    return j == 0 ? surface.sigma_yy[i] : dy_of(Vv) + lambda * (dx_of(U, true) + hoop());
  case FieldKind::SigmaXY: return kappa * (dz_u() + dx_of(Vv, false));
  case FieldKind::MaxShear: {
    const double sxx = dx_of(U, true) + lambda * (hoop() + dz_v());
    const double syy = j == 0 ? surface.sigma_yy[i] : dy_of(Vv) + lambda * (dx_of(U, true) + hoop());
    const double sxy = kappa * (dz_u() + dx_of(Vv, false));
    return std::hypot(0.5 * (sxx - syy), sxy);
  }
  case FieldKind::SigmaTT: return hoop() + lambda * (dx_of(U, true) + dz_v());
  }
  return 0.0;
}

} // namespace indentlab
