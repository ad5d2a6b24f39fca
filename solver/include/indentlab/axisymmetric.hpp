#pragma once
/// @file axisymmetric.hpp
/// The axisymmetric (r, z) elastodynamic operator of docs/method.md section
/// 6.3 on the node grid r_i = i h (i = 0..nr-1, i = 0 the axis), z_j = j h
/// (j = 0..nz-1, j = 0 the surface, z into the solid), in the units of
/// section 2 (c1 = 1, rho = 1, lam + 2 mu = 1, mu = kappa). Unknowns
/// u = u_r and v = u_z; arrays are nz*nr, r fastest (index j*nr + i). The
/// far column i = nr and row j = nz are clamped (u = v = 0); u = 0 on the
/// axis. The surface row is the traction-free half cell of the
/// summation-by-parts closure (docs/axisymmetric.md).
///
/// The operator L is -M^{-1} grad E of a discrete energy E(u, v) >= 0 (see
/// potential_energy), M the diagonal mass of mass_weights(), so L is
/// self-adjoint in the M inner product and leapfrog conserves
/// 1/2 |(w^n - w^{n-1})/dt|_M^2 - 1/2 <w^n, L w^{n-1}>_M exactly below the
/// bound of axisym_courant_limit().

#include <vector>

namespace indentlab {

/// Per-column coefficients of the radial differences (index i = 0..nr-1):
/// cp = r_{i+1/2}/rho_i, cm = r_{i-1/2}/rho_i, ch = h/r_i, q = h^2/r_i^2;
/// the axis i = 0 has rho_0 = h/8, cp = 4, cm = ch = q = 0.
struct AxisymColumns {
  std::vector<double> cp, cm, ch, q;
  /// rho_i / h: 1/8 on the axis, i elsewhere (the r-weight of the mass).
  std::vector<double> rho;
  explicit AxisymColumns(int nr);
};

/// Standalone axisymmetric operator (free surface, no contact, no damping):
/// the reference the solver's engine is tested against, and the source of
/// the stability bound.
class AxisymOperator {
public:
  /// nr, nz >= 2; h > 0; kappa in (0, 1/2]. Throws InputError otherwise.
  AxisymOperator(int nr, int nz, double h, double kappa);

  int nr() const { return nr_; }
  int nz() const { return nz_; }
  double h() const { return h_; }
  double kappa() const { return kappa_; }

  /// Accelerations (Lu, Lv) = L (u, v) (units 1/time^2 times length), resized to nz*nr.
  /// Lu on the axis is 0 and u there is ignored (treated as 0).
  void apply(const std::vector<double>& u, const std::vector<double>& v, std::vector<double>& Lu,
             std::vector<double>& Lv) const;

  /// Mass weights w_ij = (rho_i / h) H_j, H_0 = 1/2, H_j = 1: the cell
  /// volume over 2 pi h^3 (so Sum w h^3 = the area weight of Int r dr dz).
  std::vector<double> mass_weights() const;

  /// Discrete strain energy per 2 pi, E = Sum over cells of the r-weighted
  /// energy density (d^3 (lam + 2 mu)), evaluated from its own definition
  /// (edge and node sums, not from L): 2E = -<w, L w>_M.
  double potential_energy(const std::vector<double>& u, const std::vector<double>& v) const;

private:
  int nr_, nz_;
  double h_, kappa_;
  AxisymColumns col_;
};

/// Bound on c1 dt / h of the axisymmetric scheme: the smaller of the plane
/// SBP bound (the limit far from the axis) and 2 / sqrt(h^2 lambda_max),
/// lambda_max the larger of the operator's on a 16 x 12 corner grid at the
/// axis and the surface (dense eigenvalues of M^{1/2} (-L) M^{-1/2}) and of
/// the deep axis chain (z-Fourier modes, 32 columns, sup over kz). Cached
/// per kappa.
double axisym_courant_limit(double kappa);

/// h^2 lambda_max of -L on an nr x nz grid (clamped far sides): what
/// axisym_courant_limit uses (on 24 x 12); exposed for tests and benches.
double axisym_corner_lambda_max(double kappa, int nr, int nz);
/// h^2 lambda_max of the deep axis chain for the z-mode e^{i kz z/h}
/// (interior rows, nr columns from the axis, clamped at nr).
double axisym_chain_lambda_max(double kappa, double kz, int nr);

} // namespace indentlab
