#pragma once
/// @file stability.hpp
/// Time-step bounds of the explicit scheme (docs/method.md section 3.1, bound (7),
/// and the half-cell surface row of section 4).

namespace indentlab {

/// Bound (7) of the interior scheme on c1 dt / h: 1 / sqrt(1 + kappa).
double interior_courant_limit(double kappa);

/// Bound of the second-order (SBP) surface closure on c1 dt / h:
/// 2 / sqrt(h^2 lambda_max), lambda_max the largest eigenvalue of the
/// half-plane operator (mass weight 1/2 on the surface row), from its
/// Fourier modes e^{i k x} (k h in [0, pi]) on a chain of rows. The surface
/// row lowers the bound below (7) for kappa below about 0.25 (0.939 against
/// 0.976 at kappa = 0.05); above it (7) is the binding one. Cached per kappa.
double sbp_courant_limit(double kappa);

} // namespace indentlab
