// Steady sliding below cR (indentlab/analytic_sliding.hpp, docs/sliding.md).

#include "indentlab/analytic_sliding.hpp"

#include <cmath>
#include <numbers>

namespace indentlab::analytic {

// With m = M2^2 = U^2 / kappa: 16 beta1^2 beta2^2 - (2 - m)^4
// = m [16 (1 - kappa) + 16 U^2 - 24 m + 8 m^2 - m^3], so
// D / m = [...] / (4 beta1 beta2 + (2 - m)^2).
double sliding_modulus_factor(double kappa, double U) {
  const double U2 = U * U, m = U2 / kappa;
  const double beta1 = std::sqrt(1.0 - U2), beta2 = std::sqrt(1.0 - m);
  const double numerator = 16.0 * (1.0 - kappa) + 16.0 * U2 - 24.0 * m + 8.0 * m * m - m * m * m;
  const double conjugate = 4.0 * beta1 * beta2 + (2.0 - m) * (2.0 - m);
  return numerator / (2.0 * (1.0 - kappa) * beta1 * conjugate);
}

SteadySlidingContact steady_sliding_cylinder(double kappa, double U, double b, double P) {
  const double modulus = 4.0 * kappa * (1.0 - kappa) * sliding_modulus_factor(kappa, U);
  SteadySlidingContact c;
  c.a = std::sqrt(2.0 * P / (std::numbers::pi * b * modulus));
  c.p0 = modulus * b * c.a;
  return c;
}

} // namespace indentlab::analytic
