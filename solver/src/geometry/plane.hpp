#pragma once
/// @file plane.hpp
/// The plane-strain geometry as the engine's type parameter (docs/method.md
/// sections 3 and 4): its mass and surface weights, the mirror image at the
/// symmetry line x = 0 (section 3.3), its row coefficients and its SBP
/// surface row. Internal header.

#include <cstddef>

#include "energy/mass_weights.hpp"
#include "geometry/plane_stencil.hpp"

namespace indentlab {

struct PlaneGeometry {
  /// Interior rows the row sweep takes at once.
  static constexpr int rows_per_sweep = 1;
  /// The paper's closure (section 3.2) exists in the plane only.
  static constexpr bool paper_closure = true;
  /// The weights cover the half domain x >= 0: the full domain is twice it.
  static constexpr double mirror = 2.0;
  /// Column 0 lies on the line of symmetry x = 0 (the axis in r-z): the
  /// derived fields take their x-derivatives there from the symmetry.
  static constexpr bool symmetry_line = true;
  /// Column weight of the mass (energy/mass_weights.hpp).
  static double column_weight(int i) { return energy::plane_column_weight(i); }
  /// Surface each node's contact stress acts on (the load's quadrature
  /// weight), both sides of x = 0: (i == 0 ? 1 : 2) h.
  static double surface_area(int i, double h) { return (i == 0 ? 1.0 : 2.0) * h; }
  /// mass = cell_volume * weight: h^2.
  static double cell_volume(double h) { return h * h; }
  /// The ghost column of one row (pu, pv at column 0): the mirror image of
  /// column 1, u odd and v even in x.
  template <typename Real> static void mirror_row(Real* pu, Real* pv) {
    pu[-1] = -pu[1];
    pv[-1] = pv[1];
  }
  /// The hoop strain u/r, which the plane does not have.
  template <typename U> static double hoop(const U&, int, int, double, double) { return 0.0; }

  /// The per-column data of the plane: none beyond three constants.
  template <typename Real> struct Columns {
    Columns() = default;
    Columns(int, std::ptrdiff_t, double, double, double) {}
    /// The interior row's coefficients (C2, kappa C2, (1 - kappa) C2 / 4).
    plane::Stencil::Coefficients<Real> row(Real C2, Real cu_y, Real cxy) const { return {C2, cu_y, cxy}; }
    /// Columns [i0, i1) of the half-cell SBP surface row (section 4.3), with
    /// traction-free natural conditions; Dx centred, Dxx 3-point:
    ///  u0_tt = Dxx u0 + (2/h)[k (u1-u0)/h + k (Dx v0 + Dx v1)/2] + lam Dx(v1-v0)/h
    ///  v0_tt = k Dxx v0 + (2/h)[(v1-v0)/h + lam (Dx u0 + Dx u1)/2] + k Dx(u1-u0)/h
    /// from the level in pu, pv (row 0 at index row0, row 1 at row0 + S) over
    /// the older level in qu, qv; keep, scale: the damping layer's columns,
    /// or nullptr.
    void surface_row(const Real* pu, const Real* pv, Real* qu, Real* qv, std::size_t row0, std::ptrdiff_t S,
                     int i0, int i1, const Real* keep_x, const Real* scale_x, double C2, double k,
                     double lam) const {
      for (int i = i0; i < i1; ++i) {
        const size_t k0 = row0 + static_cast<size_t>(i), k1 = k0 + static_cast<size_t>(S);
        const double u0 = pu[k0], u1 = pu[k1], v0 = pv[k0], v1 = pv[k1];
        const double du0 = static_cast<double>(pu[k0 + 1]) - pu[k0 - 1];
        const double du1 = static_cast<double>(pu[k1 + 1]) - pu[k1 - 1];
        const double dv0 = static_cast<double>(pv[k0 + 1]) - pv[k0 - 1];
        const double dv1 = static_cast<double>(pv[k1 + 1]) - pv[k1 - 1];
        const double lu = C2 * ((static_cast<double>(pu[k0 + 1]) - 2 * u0 + pu[k0 - 1]) + 2 * k * (u1 - u0) +
                                0.5 * k * (dv0 + dv1) + 0.5 * lam * (dv1 - dv0));
        const double lv = C2 * (k * (static_cast<double>(pv[k0 + 1]) - 2 * v0 + pv[k0 - 1]) + 2 * (v1 - v0) +
                                0.5 * lam * (du0 + du1) + 0.5 * k * (du1 - du0));
        const double keep = keep_x ? static_cast<double>(keep_x[i]) : 1.0;
        const double scale = scale_x ? static_cast<double>(scale_x[i]) : 1.0;
        qu[k0] = static_cast<Real>((2 * u0 - keep * qu[k0] + lu) * scale);
        qv[k0] = static_cast<Real>((2 * v0 - keep * qv[k0] + lv) * scale);
      }
    }
  };
};

} // namespace indentlab
