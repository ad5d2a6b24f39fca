#pragma once
/// @file analytic_sliding.hpp
/// Steady sliding of a frictionless rigid punch on the elastic half-plane
/// below the Rayleigh speed (docs/sliding.md, "Steady sliding"; Craggs and
/// Roberts 1967, Georgiadis and Barber 1993). Units of docs/method.md
/// section 2: c1 = 1, stresses in lam + 2 mu, kappa = (c2/c1)^2.
///
/// In the punch's frame the surface's normal displacement under a pressure
/// moving at U obeys the static relation with the contact modulus
/// E* = 4 kappa (1 - kappa) replaced by E* F(U),
///   F(U) = D(U) / (2 (1 - kappa) beta1 M2^2),
///   D(U) = 4 beta1 beta2 - (2 - M2^2)^2,
/// beta1 = sqrt(1 - U^2), beta2 = sqrt(1 - M2^2), M2 = U / c2. F(0) = 1 (the
/// static limit) and F(cR) = 0 (D is minus the Rayleigh function).

namespace indentlab::analytic {

/// F(U) for 0 <= U < cR (1 at U = 0, falling to 0 at cR); evaluated in the
/// rationalised form D / M2^2 = [16 (1 - kappa) + 16 U^2 - 24 M2^2 + 8 M2^4 - M2^6]
/// / (4 beta1 beta2 + (2 - M2^2)^2), free of the cancellation of D at small U.
double sliding_modulus_factor(double kappa, double U);

/// Steady sliding of a cylinder h = b x^2 under the load P per unit length
/// (the Hertz contact with the modulus E* F(U)): half-width a and peak
/// pressure p0 of p(x) = p0 sqrt(1 - (x - x_p)^2 / a^2),
///   a^2 = 2 P / (pi b E* F(U)),   p0 = E* F(U) b a = 2 P / (pi a).
struct SteadySlidingContact {
  double a = 0;  ///< contact half-width (d)
  double p0 = 0; ///< peak pressure (lam + 2 mu)
};
SteadySlidingContact steady_sliding_cylinder(double kappa, double U, double b, double P);

} // namespace indentlab::analytic
