#pragma once
/// @file geometry_axisym.hpp
/// Per-cell accelerations of the axisymmetric operator (docs/method.md
/// section 6.3), written to be inlined into a row sweep. Internal header.
///
/// Node grid r_i = i h, z_j = j h; a row is contiguous in i with a ghost
/// column on each side (k - 1 exists at i = 0, its value is multiplied by
/// cm_0 = 0) and rows are `stride` apart. All functions return dt^2 L w,
/// with C2 = (dt/h)^2, cu_y = kappa C2, cxy = (1 - kappa) C2 / 4.
///
/// The operator is -M^{-1} grad a(w, w)/2 of the discrete energy documented
/// in geometry_axisym.cpp; in it the radial differences carry per-column
/// coefficients (see AxisymColumns):
///   cp_i = r_{i+1/2} / rho_i,  cm_i = r_{i-1/2} / rho_i,  ch_i = h / r_i,  q_i = h^2 / r_i^2
/// with the mass weights rho_0 = h/8 (the disc r < h/2), rho_i = r_i:
/// cp_0 = 4, cm_0 = ch_0 = q_0 = 0. The plane operator is the special case
/// cp = cm = 1, ch = q = 0 (cp_0 = 2 from the mirror image at x = 0).

#include <cstddef>

namespace indentlab::axisym {

/// Interior node (row j >= 1):
///   u_tt = [cp (u_{i+1} - u_i) - cm (u_i - u_{i-1}) - q u_i] / h^2 + kappa d_zz u
///          + (1 - kappa) [cp W_{i+1} - cm W_{i-1} - ch W_i] / (2h),   W = D0z v
///   v_tt = kappa [cp (v_{i+1} - v_i) - cm (v_i - v_{i-1})] / h^2 + d_zz v
///          + (1 - kappa) [cp Z_{i+1} - cm Z_{i-1} + ch Z_i] / (2h),   Z = D0z u
/// i.e. u_rr + u_r/r - u/r^2 + kappa u_zz + (1 - kappa) v_rz and
/// kappa (v_rr + v_r/r) + v_zz + (1 - kappa)(u_rz + u_z/r) to O(h^2) (O(h^2/r) near the axis).
template <typename Real>
inline void interior_accel(const Real* __restrict pu, const Real* __restrict pv, std::size_t k,
                           std::ptrdiff_t s, Real cp, Real cm, Real ch, Real q, Real C2, Real cu_y, Real cxy,
                           Real& lu, Real& lv) {
  lu = C2 * (cp * (pu[k + 1] - pu[k]) - cm * (pu[k] - pu[k - 1]) - q * pu[k]) +
       cu_y * (pu[k + s] - 2 * pu[k] + pu[k - s]) +
       cxy * (cp * (pv[k + 1 + s] - pv[k + 1 - s]) - cm * (pv[k - 1 + s] - pv[k - 1 - s]) -
              ch * (pv[k + s] - pv[k - s]));
  lv = cu_y * (cp * (pv[k + 1] - pv[k]) - cm * (pv[k] - pv[k - 1])) +
       C2 * (pv[k + s] - 2 * pv[k] + pv[k - s]) +
       cxy * (cp * (pu[k + 1 + s] - pu[k + 1 - s]) - cm * (pu[k - 1 + s] - pu[k - 1 - s]) +
              ch * (pu[k + s] - pu[k - s]));
}

/// Surface node (row 0, half cell, traction-free natural conditions), k in row 0:
///   u_tt = [cp (u_{i+1}-u_i) - cm (u_i-u_{i-1}) - q u_i]/h^2 + (2/h)[kappa (u1-u0)/h + kappa Q(s)]
///          + lam Q(v1 - v0)/h,            s = (v0 + v1)/2
///   v_tt = kappa [cp (v_{i+1}-v_i) - cm (v_i-v_{i-1})]/h^2 + (2/h)[(v1-v0)/h + lam P(m)]
///          + kappa P(u1 - u0)/h,          m = (u0 + u1)/2
/// with Q(b)_i = [cp b_{i+1} - cm b_{i-1} - ch b_i]/(2h) (r-weighted d/dr, adjoint of P) and
/// P(a)_i = [cp a_{i+1} - cm a_{i-1} + ch a_i]/(2h) ((1/r) d(r a)/dr).
template <typename Real>
inline void surface_accel(const Real* pu, const Real* pv, std::size_t k0, std::ptrdiff_t s, Real cp, Real cm,
                          Real ch, Real q, Real C2, Real kappa, Real lam, Real& lu, Real& lv) {
  const std::size_t k1 = k0 + static_cast<std::size_t>(s);
  const Real sp = pv[k0 + 1] + pv[k1 + 1], sm = pv[k0 - 1] + pv[k1 - 1], sc = pv[k0] + pv[k1];
  const Real dp = pv[k1 + 1] - pv[k0 + 1], dm = pv[k1 - 1] - pv[k0 - 1], dc = pv[k1] - pv[k0];
  const Real mp = pu[k0 + 1] + pu[k1 + 1], mm = pu[k0 - 1] + pu[k1 - 1], mc = pu[k0] + pu[k1];
  const Real ep = pu[k1 + 1] - pu[k0 + 1], em = pu[k1 - 1] - pu[k0 - 1], ec = pu[k1] - pu[k0];
  const Real half = Real(0.5);
  lu = C2 * (cp * (pu[k0 + 1] - pu[k0]) - cm * (pu[k0] - pu[k0 - 1]) - q * pu[k0] + 2 * kappa * ec +
             half * kappa * (cp * sp - cm * sm - ch * sc) + half * lam * (cp * dp - cm * dm - ch * dc));
  lv = C2 * (kappa * (cp * (pv[k0 + 1] - pv[k0]) - cm * (pv[k0] - pv[k0 - 1])) + 2 * dc +
             half * lam * (cp * mp - cm * mm + ch * mc) + half * kappa * (cp * ep - cm * em + ch * ec));
}

} // namespace indentlab::axisym
