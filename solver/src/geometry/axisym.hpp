#pragma once
/// @file axisym.hpp
/// The axisymmetric (r, z) geometry as the engine's type parameter
/// (docs/axisymmetric.md): its mass and surface weights, the axis (no
/// mirror: u = 0 there), its per-column coefficients and its SBP surface
/// row. Internal header.

#include <cstddef>
#include <numbers>
#include <vector>

#include "energy/mass_weights.hpp"
#include "geometry/axisym_cells.hpp"
#include "geometry/axisym_stencil.hpp"
#include "grid/zero_array.hpp"
#include "indentlab/axisymmetric.hpp"

namespace indentlab {

struct AxisymGeometry {
  /// Interior rows the row sweep takes at once: the undamped part of two
  /// rows in one sweep (the four coefficient rows and the shared field rows
  /// read once for both; each row's values unchanged).
  static constexpr int rows_per_sweep = 2;
  /// The paper's closure is plane only (validation refuses it; not compiled here).
  static constexpr bool paper_closure = false;
  /// The weights cover the whole solid.
  static constexpr double mirror = 1.0;
  /// Column 0 lies on the line of symmetry x = 0 (the axis in r-z): the
  /// derived fields take their x-derivatives there from the symmetry.
  static constexpr bool symmetry_line = true;
  /// Column weight of the mass, rho_i / h (energy/mass_weights.hpp).
  static double column_weight(int i) { return energy::axisym_column_weight(i); }
  /// Surface each node's contact stress acts on: 2 pi rho_i h.
  static double surface_area(int i, double h) {
    return 2.0 * std::numbers::pi * energy::axisym_column_weight(i) * h * h;
  }
  /// mass = cell_volume * weight: 2 pi h^3.
  static double cell_volume(double h) { return 2.0 * std::numbers::pi * h * h * h; }
  /// No ghost: the axis column's stencil does not reach it (cm_0 = 0).
  template <typename Real> static void mirror_row(Real*, Real*) {}
  /// The hoop strain u/r at node (i, j) (u_r on the axis); U(i, j) the u values, r1 = 1/h.
  template <typename U> static double hoop(const U& u, int i, int j, double h, double r1) {
    return i == 0 ? u(1, j) * r1 : u(i, j) / (i * h);
  }

  /// Per-column coefficients (geometry/axisym_cells.hpp): the interior
  /// row's C2 cp, C2 cm, C2 q, C2 ch (RowCoefficients: ap, am, aq, ac; row a
  /// at a S), each on its own cache lines, in double and rounded once; cp,
  /// cm, ch, q for the surface row.
  template <typename Real> struct Columns {
    static constexpr int kRowCoefficients = 4;
    grid::ZeroArray<Real> row_coef;
    Real rx = 0; // (1 - kappa)/4
    Real kappa_real = 0;
    std::ptrdiff_t S = 0;
    std::vector<double> cp, cm, ch, q;

    Columns() = default;
    Columns(int nx, std::ptrdiff_t stride, double dt, double h, double kappa)
        : row_coef(static_cast<size_t>(kRowCoefficients) * static_cast<size_t>(stride)),
          rx(static_cast<Real>(0.25 * (1.0 - kappa))), kappa_real(static_cast<Real>(kappa)), S(stride),
          cp(nx), cm(nx), ch(nx), q(nx) {
      const AxisymColumns col(nx);
      const double C2 = (dt / h) * (dt / h);
      for (int i = 0; i < nx; ++i) {
        cp[i] = col.cp[i];
        cm[i] = col.cm[i];
        ch[i] = col.ch[i];
        q[i] = col.q[i];
        const double c[kRowCoefficients] = {C2 * col.cp[i], C2 * col.cm[i], C2 * col.q[i], C2 * col.ch[i]};
        for (int a = 0; a < kRowCoefficients; ++a)
          row_coef[static_cast<size_t>(a) * S + i] = static_cast<Real>(c[a]);
      }
    }
    /// The interior row's coefficients (rx ap = cxy cp: cxy unused).
    axisym::RowCoefficients<Real> row(Real C2, Real cu_y, Real /*cxy*/) const {
      const Real* c = row_coef.data();
      return {c, c + S, c + 2 * S, c + 3 * S, C2, cu_y, kappa_real, rx};
    }
    /// Columns [i0, i1) of the half-cell SBP surface row in r-z
    /// (geometry/axisym_cells.hpp, surface_accel), u = 0 on the axis; as
    /// PlaneGeometry::Columns::surface_row.
    void surface_row(const Real* pu, const Real* pv, Real* qu, Real* qv, std::size_t row0,
                     std::ptrdiff_t stride, int i0, int i1, const Real* keep_x, const Real* scale_x,
                     double C2, double k, double lam) const {
      for (int i = i0; i < i1; ++i) {
        const double keep = keep_x ? static_cast<double>(keep_x[i]) : 1.0;
        const double scale = scale_x ? static_cast<double>(scale_x[i]) : 1.0;
        const size_t k0 = row0 + static_cast<size_t>(i);
        double lu = 0, lv = 0;
        axisym::surface_accel<Real, double>(pu, pv, k0, stride, cp[i], cm[i], ch[i], q[i], C2, k, lam, lu,
                                            lv);
        qu[k0] = i == 0 ? Real(0) : static_cast<Real>((2 * pu[k0] - keep * qu[k0] + lu) * scale);
        qv[k0] = static_cast<Real>((2 * pv[k0] - keep * qv[k0] + lv) * scale);
      }
    }
  };
};

} // namespace indentlab
