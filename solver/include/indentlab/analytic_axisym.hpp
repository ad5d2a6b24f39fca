#pragma once
/// @file analytic_axisym.hpp
/// Quasi-static and kinematic references for axisymmetric punches
/// (docs/method.md section 6.3), in the dimensionless units of section 2:
/// c1 = 1, rho = 1, lengths in d, time in d/c1, stresses in lam + 2 mu, so
/// mu = kappa, lam = 1 - 2 kappa and the contact modulus is
/// E* = E / (1 - nu^2) = 4 kappa (1 - kappa). Forces in (lam + 2 mu) d^2,
/// masses in rho d^3. Frictionless contact of a rigid punch with a half-space.
/// Every function throws InputError naming the argument when it is outside
/// its range.

namespace indentlab::analytic {

/// E* = 4 kappa (1 - kappa), kappa in (0, 1/2].
double contact_modulus(double kappa);

/// Contact radius a, load F and the maximum of the pressure for a given depth.
struct AxisymContact {
  double a;  ///< contact radius (d)
  double F;  ///< total load F = 2 pi Int_0^a p r dr ((lam + 2 mu) d^2)
  double p0; ///< pressure at r = 0 (lam + 2 mu); infinite (log) for the cone, NaN for the cap
};

/// Sneddon's cone (face at angle theta to the surface, h = r tan_theta):
/// delta = (pi/2) a tan_theta, F = (pi/2) E* a^2 tan_theta.
AxisymContact sneddon_cone(double kappa, double tan_theta, double depth);
/// Cone pressure (E* tan_theta / 2) arccosh(a / r) for r < a, 0 outside (r > 0).
double sneddon_cone_pressure(double kappa, double tan_theta, double a, double r);

/// Hertz (paraboloid h = r^2 / (2 R)): a^2 = R delta,
/// F = (4/3) E* R^(1/2) delta^(3/2), p0 = 2 E* a / (pi R).
AxisymContact hertz_sphere(double kappa, double R, double depth);
/// Hertz pressure p0 sqrt(1 - r^2/a^2) for r < a, 0 outside.
double hertz_pressure(double kappa, double R, double a, double r);

/// Exact spherical cap h = R - sqrt(R^2 - r^2) (Segedin 1957, from Sneddon's
/// integrals): delta = (a/2) ln((R + a)/(R - a)),
/// F = (E*/2) [(a^2 + R^2) ln((R + a)/(R - a)) - 2 a R]. a from delta by
/// bisection; depth in (0, inf) (a -> R as delta -> inf).
AxisymContact sphere_cap(double kappa, double R, double depth);

/// Hertz impact of a rigid sphere (mass m, radius R, speed V0) on the half-space.
struct HertzImpact {
  double delta_max; ///< (15 m V0^2 / (16 E* R^(1/2)))^(2/5) (d)
  double F_max;     ///< (4/3) E* R^(1/2) delta_max^(3/2)
  double t_c;       ///< contact time hertz_time_constant() delta_max / V0 (d/c1)
};
HertzImpact hertz_impact(double kappa, double R, double mass, double V0);
/// 2 Int_0^1 dx / sqrt(1 - x^(5/2)) = (4/5) B(2/5, 1/2) = 2.9432...
double hertz_time_constant();
/// Approach delta(t) of the quasi-static Hertz impact for 0 <= t <= t_c
/// (solution of m delta'' = -(4/3) E* R^(1/2) delta^(3/2), delta(0) = 0,
/// delta'(0) = V0), symmetric about t_c / 2; 0 outside [0, t_c].
double hertz_impact_approach(double kappa, double R, double mass, double V0, double t);

/// Radiation resistance of the half-space to a vertical point force (Miller
/// and Pursey 1954): a harmonic force F e^{i w t} at the surface does the mean
/// work  w^2 F^2 I / (4 pi mu c2)  per unit time, so a transient force F(t)
/// whose duration is long against the time waves take to cross its contact
/// radiates  E = I / (2 pi mu c2) Int F'(t)^2 dt.  With k = x w/c2 the
/// horizontal wavenumber and the Rayleigh denominator
/// D(x) = (2x^2 - 1)^2 - 4 x^2 sqrt(x^2 - kappa) sqrt(x^2 - 1):
///   I = Int_0^sqrt(kappa) x sqrt(kappa - x^2) / D dx              (P and S waves)
///     + Int_sqrt(kappa)^1 4 x^3 (x^2 - kappa) sqrt(1 - x^2) / |D|^2 dx  (S waves)
///     + pi x_R sqrt(x_R^2 - kappa) / |D'(x_R)|,  x_R = c2/cR    (Rayleigh wave).
struct PointForceRadiation {
  double I;              ///< total, dimensionless
  double rayleigh_share; ///< the pole's part of I (0.674 at nu = 1/4, Miller and Pursey)
};
PointForceRadiation point_force_radiation(double kappa);

/// Energy radiated by the Hertz impact (Hunter 1957): the quasi-static Hertz
/// force history F = K delta(t)^(3/2), K = (4/3) E* R^(1/2), fed to the point-force
/// radiation above,  Int F'^2 dt = (9/2) K^2 V0 delta_max^2 J,
/// J = Int_0^1 x sqrt(1 - x^(5/2)) dx = (2/5) B(4/5, 3/2);  returned as a fraction of
/// m V0^2 / 2. Equal to C(kappa) a_max / (c1 t_c) (C = 11.197 at kappa = 0.3):
/// proportional to (V0/c1)^(3/5) at a given mass and radius. The first term of an
/// expansion in a_max / (c1 t_c): valid when that is small.
double hertz_impact_radiated_fraction(double kappa, double R, double mass, double V0);

/// Geometric contact radius of a sphere at penetration p: sqrt(2 R p - p^2)
/// for the exact cap (p <= R), sqrt(2 R p) for the paraboloid.
double sphere_geometric_radius(double R, double p, bool exact_cap);

/// End of the supersonic stage of a sphere pressed at constant speed V: the
/// time when the geometric radius slows to c1, da/dt = V (R - p)/a (cap) or
/// V R / a (paraboloid) = 1. Paraboloid: t* = R V / 2, a* = R V.
struct SupersonicStage {
  double t_end; ///< t* (d/c1)
  double a_end; ///< a(t*) (d)
};
SupersonicStage sphere_supersonic_stage(double R, double V, bool exact_cap);

} // namespace indentlab::analytic
