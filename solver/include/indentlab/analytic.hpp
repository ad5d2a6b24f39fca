#pragma once
/// @file analytic.hpp
/// Analytic references of docs/method.md section 4, in the dimensionless units of
/// section 2 (c1 = 1, lengths in d, time in d/c1, stresses in lam + 2 mu).
/// kappa = (c2/c1)^2 in (0, 1/2].

#include <optional>

namespace indentlab::analytic {

/// Rayleigh wave speed cR/c1: the root in (0, sqrt(kappa)) of
/// (2 - s^2/c2^2)^2 = 4 sqrt(1 - s^2/c1^2) sqrt(1 - s^2/c2^2)  (section 2).
double rayleigh_speed(double kappa);

/// R(-m^2) of (19) in rationalised form (no cancellation at large m):
/// R = [16(b-a)m^6 + 8b(3b-2a)m^4 + 8b^3 m^2 + b^4]
///     / [(b+2m^2)^2 + 4m^2 sqrt((a+m^2)(b+m^2))],  a = 1, b = 1/kappa.
double rayleigh_function(double kappa, double m);

/// Left side of (19) as a function of alpha (monotone in alpha):
/// Int_0^inf sqrt(1 + m^2) / ( sqrt(1/alpha^2 + m^2) R(-m^2) ) dm.
double relation19_lhs(double kappa, double alpha);

/// Contact-edge speed alpha/c1 of a smooth wedge (tan_theta) pressed at
/// constant speed V/c1, from relation (19). Empty when (19) has no root with
/// alpha < cR (V above the limit V_R).
std::optional<double> wedge_alpha(double kappa, double tan_theta, double V);

/// V_R: the largest indentation speed for which (19) has a root (alpha -> cR).
double wedge_speed_limit(double kappa, double tan_theta);

/// Amplitude A of (18), A = 4 mu (1 - c2^2/c1^2) tan(theta) / pi, in units of
/// lam + 2 mu: A = 4 kappa (1 - kappa) tan_theta / pi.
double wedge_stress_amplitude(double kappa, double tan_theta);

/// Contact stress (18): sigma_yy(x,0,t) = -A arccosh(alpha t / |x|) for
/// |x| < alpha t, 0 outside.
double wedge_stress(double kappa, double tan_theta, double alpha, double x, double t);

/// Integral J_k(alpha) of relation (P).
double parabola_J(double kappa, int k, double alpha);

/// Result of relation (P) for the uniformly accelerated smooth parabola.
struct ParabolaReference {
  double alpha; ///< contact-edge speed alpha/c1 (X = alpha t)
  double B;     ///< stress amplitude B d/(lam+2mu): sigma_yy = -B t sqrt(alpha^2 - (x/t)^2)
};

/// Relation (P): alpha0^2 = a/(2b) = J0(alpha)/J2(alpha), B = 2 alpha kappa^2 b / J2.
/// Empty when no root with alpha < cR exists.
std::optional<ParabolaReference> parabola_reference(double kappa, double b, double a);

/// Supersonic wedge: alpha0 = V / tan_theta (valid when alpha0 >= c1 = 1).
double wedge_alpha0(double tan_theta, double V);

} // namespace indentlab::analytic
