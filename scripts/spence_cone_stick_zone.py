#!/usr/bin/env python3
"""The stick zone of a rigid cone (or sphere) pressed slowly into an elastic
half-space with Coulomb friction, computed independently of IndentLab's
solver: a quasi-static boundary-element model of the surface with ring-load
kernels, loaded in small increments with the history of stick and slip
followed element by element. It is the axisymmetric counterpart of
scripts/spence_stick_zone.py (the plane wedge, Flamant kernels) and follows
the same stick/slip rule.

Units of docs/method.md: lam + 2 G = 1, G = kappa = (c2/c1)^2, so Poisson's
ratio nu = (1 - 2 kappa) / (2 (1 - kappa)), Spence's beta = (1 - 2 nu) /
(2 (1 - nu)) = kappa and E* = 2 G / (1 - nu) = 4 kappa (1 - kappa).

Ring-load kernels (surface displacements at radius r; u_z into the solid,
u_r outward; loads per unit length of the ring of radius s)
------------------------------------------------------------------------
Point forces on the surface (Boussinesq and Cerruti; e.g. Johnson, Contact
Mechanics, 1985, sections 3.2 and 3.3), at distance rho from the force:
  normal force P (into the solid):
      u_z = (1 - nu) P / (2 pi G rho),
      u_h = -(1 - 2 nu) P / (4 pi G) rho_vec / rho^2  (drawn towards the force)
  tangential force Q e (e a unit vector along the surface):
      u_h = Q / (2 pi G rho) [(1 - nu) e + nu (e . rho_hat) rho_hat],
      u_z = +(1 - 2 nu) Q / (4 pi G) (e . rho_vec) / rho^2
  The sign of the last term is fixed by Betti's theorem against the inward
  u_h of the normal force (P u_z(A; Q at B) = Q . u_h(B; P at A)), as the
  plane script's Flamant pair is.

Integrated around a ring of radius s (force p s dphi or q s dphi on the arc,
the field point at (r, 0), rho^2 = r^2 + s^2 - 2 r s cos phi, with
m = 4 r s / (r + s)^2 the parameter of K(m), E(m) as scipy.special.ellipk,
ellipe take it):
  int_0^2pi dphi / rho = 4 K(m) / (r + s)
  int_0^2pi cos phi dphi / rho = 4 [(2 - m) K(m) - 2 E(m)] / (m (r + s))
      (phi = pi - 2 t, then int sin^2 t / sqrt(1 - m sin^2 t) = (K - E) / m)
  int_0^2pi (r - s cos phi) / rho^2 dphi = d/dr int ln rho dphi
      = d/dr [2 pi ln max(r, s)] = 2 pi / r (r > s), 0 (r < s)
  int_0^2pi (r cos phi - s) / rho^2 dphi = -d/ds [2 pi ln max(r, s)]
      = -2 pi / s (r < s), 0 (r > s)
and the nu-term of Cerruti's u_h integrates to zero for a radial ring: a
radial (curl-free) surface traction has a longitudinal Fourier transform,
which the transverse projector of that term annihilates (surface Green's
function u_hat = [t - nu k_hat (k_hat . t)] / (G k) for a tangential
traction t, here t parallel to k_hat). So, per unit ring length:
  normal ring p:  u_z(r) = 2 (1 - nu) p s K(m) / (pi G (r + s))
                  u_r(r) = -(1 - 2 nu) p s / (2 G r)   (r > s),  0 (r < s)
  radial ring q:  u_r(r) = 2 (1 - nu) q s [(2 - m) K(m) - 2 E(m)] / (pi G m (r + s))
                  u_z(r) = -(1 - 2 nu) q / (2 G)        (r < s),  0 (r > s)
The same four follow from Hankel transforms (order 0 for u_z and p, order 1
for u_r and q): u_z0 = [(1 - nu) p0 - (1 - 2 nu) q1 / 2] / (G xi),
u_r1 = [(1 - nu) q1 - (1 - 2 nu) p0 / 2] / (G xi), with
int_0^inf J0(r xi) J0(s xi) dxi and int_0^inf J1(r xi) J1(s xi) dxi the ring
integrals above over 2 pi, and int_0^inf J1(r xi) J0(s xi) dxi = H(r - s) / r.

Checks (check_kernels, run first, each against something the formulas above
did not produce):
  1. each closed form against the point-force solutions integrated around
     the ring by the trapezoidal rule (full Cerruti u_h, nu-term included);
  2. Betti between the two ring loads: 2 pi s p u_z(s; radial ring at t)
     = 2 pi t q u_r(t; normal ring at s), and within each load;
  3. far field: the normal ring of force F = 2 pi s p tends to Boussinesq's
     (1 - nu) F / (2 pi G r) and -(1 - 2 nu) F / (4 pi G r);
  4. near field: as r -> s the normal ring's u_z tends to the plane (Flamant)
     kernel, -((1 - nu) / (pi G)) ln|r - s| + const, the plane script's;
  5. a uniform pressure p0 on a disc of radius a: u_z(0) = (1 - nu) p0 a / G,
     u_z(a) = 2 (1 - nu) p0 a / (pi G), u_r = -(1 - 2 nu) p0 r / (4 G) inside
     (Johnson eqs 3.28-3.29 with 2 (1 - nu^2) / E = (1 - nu) / G);
  6. frictionless cone and sphere (mu = 0): the load and pressure of Sneddon
     and Hertz, P = (pi / 2) E* tan(theta) a^2, P = 4 E* a^3 / (3 R).

The model
---------
The surface r >= 0 is cut into annuli of width d with uniform pressure p_j
and radial shear q_j (on the solid, outward), collocated at the annuli's
mid-radii; the influence of an annulus is the ring kernel integrated over
its width (adaptive quadrature across the logarithmic singularity of K for
the nearby annuli, Gauss-Legendre for the others; the coupling terms in
closed form). At each load increment (total load W) the unknowns are p_j,
q_j over the contact and the punch's approach delta:
  contact:  u_z(r_i) = delta - f(r_i)     (cone f = r tan(theta), sphere r^2 / (2 R))
  load:     sum_j p_j pi (b_j^2 - a_j^2) = W
  stick:    u_r(r_i) = its value at the previous increment
  slip:     q_i = s_i mu p_i, s_i = +-1, with the slip of sign -s_i
with the contact set and the stick set found by the plane script's
active-set iteration (a node entering contact tries to stick at its free
position; a stuck node whose |q| exceeds mu p slips; a slipping node whose
slip would reverse sticks). The increments advance the frictionless contact
radius by half an element: W = (pi / 2) E* tan(theta) a^2 (cone),
4 E* a^3 / (3 R) (sphere). c is the outer edge of the run of sticking
annuli from the centre, a the outer edge of the contact; c/a is the slope of
c against a over the second half of the loading (least squares), and its
independence of the load (self-similarity, Spence 1975) is checked by the
slopes over the third and the last quarter apart.

The uncoupled limit by Abel's method (a second route to c/a)
-----------------------------------------------------------
Leaving out the shear's effect on the pressure (Spence's uncoupled
approximation), c/a follows from one increment without any discretisation of
the contact. As the contact radius grows past a, the punch moves the whole
contact down by d delta whatever its profile, so the pressure increment is
the flat punch's, dp = D / sqrt(a^2 - r^2); the rim c < r < a slips,
dq = mu dp (outward: the pressure draws the surface in), and the stuck
centre r < c does not move: du_r = 0 there. Write dq = mu dp 1(r < a) + q',
with q' = 0 for r > c and, on r < c, the displacement
  g(r) = -u_r[dp](r) - mu u_r[dp 1(r < a)](r),
  u_r[dp](r) = -(1 - 2 nu) D (a - sqrt(a^2 - r^2)) / (2 G r)   (the coupling step),
u_r[dp 1(r < a)] the radial ring kernel integrated against D / sqrt(a^2 - s^2).
With the order-1 Hankel transform Q(xi) = int q' J1(xi r) r dr and
u_r(r) = ((1 - nu) / G) int_0^inf Q J1(xi r) dxi, the representation
Q(xi) = int_0^c phi(t) sin(xi t) dt gives q' = 0 for r > c
(int_0^inf sin(xi t) xi J1(xi r) dxi = 0 for t < r) and, on r < c,
u_r(r) = ((1 - nu) / (G r)) int_0^r t phi(t) / sqrt(r^2 - t^2) dt
(int_0^inf sin(xi t) J1(xi r) dxi = t / (r sqrt(r^2 - t^2)), t < r), an Abel
equation: phi(t) = (2 G / (pi (1 - nu) t)) d/dt int_0^t r^2 g(r) / sqrt(t^2 - r^2) dr.
q' behaves as phi(c) / sqrt(c - r) at the stick edge, so the shear is bounded
there, Spence's condition for the stick edge, when
  d/dc int_0^(pi/2) c^2 sin^2(t) g(c sin t) dt = 0      (r = c sin t),
one equation for c/a, independent of D, with mu and beta only through beta / mu.
abel_uncoupled_fraction solves it (Gauss-Legendre in t, Brent's root); the
boundary-element model run with coupled=False must give the same fraction.

Usage: /usr/bin/python3 scripts/spence_cone_stick_zone.py [kappa] [mu] [cone|sphere]
(default kappa = 0.3, mu = 0.3, cone): c/a at 25, 50, 100 and 200 annuli;
--check: the kernel checks and the frictionless limit alone;
--write-table FILE: the table of tests/data/cone_stick_zone.csv (minutes);
--check-table FILE: the checks, the uncoupled limit against Abel's route,
and the table's rows of at most 50 annuli recomputed (seconds; ctest
analytic.ConeStickZoneTable).
"""

import sys

import numpy as np
from scipy import integrate, interpolate, optimize, special

from spence_stick_zone import update_stick_set


class Solid:
    """Elastic constants in IndentLab's units for kappa = (c2/c1)^2."""

    def __init__(self, kappa):
        self.kappa = kappa
        self.G = kappa
        self.nu = (1.0 - 2.0 * kappa) / (2.0 * (1.0 - kappa))
        self.beta = (1.0 - 2.0 * self.nu) / (2.0 * (1.0 - self.nu))
        self.Estar = 2.0 * self.G / (1.0 - self.nu)


def _m_and_k(r, s):
    """m = 4 r s / (r + s)^2 and K(m), K from the complementary parameter
    1 - m = ((r - s) / (r + s))^2 so that it keeps its digits as r -> s."""
    m1 = ((r - s) / (r + s)) ** 2
    return 1.0 - m1, special.ellipkm1(m1)


def uz_normal_ring(sol, r, s):
    """u_z at r per unit normal line load on the ring of radius s."""
    _, K = _m_and_k(r, s)
    return 2.0 * (1.0 - sol.nu) * s * K / (np.pi * sol.G * (r + s))


def ur_radial_ring(sol, r, s):
    """u_r at r per unit radial line load (outward) on the ring of radius s."""
    m, K = _m_and_k(r, s)
    bracket = (2.0 - m) * K - 2.0 * special.ellipe(m)
    return 2.0 * (1.0 - sol.nu) * s * bracket / (np.pi * sol.G * m * (r + s))


def ur_normal_ring(sol, r, s):
    """u_r at r per unit normal line load on the ring of radius s."""
    return np.where(r > s, -(1.0 - 2.0 * sol.nu) * s / (2.0 * sol.G * r), 0.0)


def uz_radial_ring(sol, r, s):
    """u_z at r per unit radial line load on the ring of radius s."""
    return np.where(r < s, -(1.0 - 2.0 * sol.nu) / (2.0 * sol.G), 0.0)


def ring_by_point_forces(sol, r, s, n=20000):
    """The four ring kernels by the trapezoidal rule over the point-force
    solutions (Boussinesq, full Cerruti); r != s."""
    phi = (np.arange(n) + 0.5) * 2.0 * np.pi / n
    w = s * 2.0 * np.pi / n
    sx, sy = s * np.cos(phi), s * np.sin(phi)
    dx, dy = r - sx, -sy  # field point minus force point
    rho2 = dx * dx + dy * dy
    rho = np.sqrt(rho2)
    nu, G = sol.nu, sol.G
    uz_n = np.sum((1.0 - nu) / (2.0 * np.pi * G * rho)) * w
    ur_n = np.sum(-(1.0 - 2.0 * nu) / (4.0 * np.pi * G) * dx / rho2) * w
    ex, ey = np.cos(phi), np.sin(phi)  # the radial force's direction
    e_dot_rhat = (ex * dx + ey * dy) / rho
    ux_r = (1.0 - nu) * ex + nu * e_dot_rhat * dx / rho
    ur_r = np.sum(ux_r / (2.0 * np.pi * G * rho)) * w
    uz_r = np.sum((1.0 - 2.0 * nu) / (4.0 * np.pi * G) * (ex * dx + ey * dy) / rho2) * w
    return uz_n, ur_n, ur_r, uz_r


def check_kernels(sol, verbose=True):
    """Run the kernel checks of the docstring; raise if one fails. Returns the
    worst relative errors by name."""
    worst = {}

    def record(name, err, tol):
        worst[name] = max(worst.get(name, 0.0), err)
        if err > tol:
            raise AssertionError("%s: error %.3g above %.3g" % (name, err, tol))

    # 1. closed forms against the point forces integrated around the ring.
    for r, s in [(0.3, 1.0), (1.0, 0.3), (0.9, 1.0), (1.1, 1.0), (2.5, 0.7), (0.05, 1.0)]:
        quad = ring_by_point_forces(sol, r, s)
        closed = (uz_normal_ring(sol, r, s), ur_normal_ring(sol, r, s),
                  ur_radial_ring(sol, r, s), uz_radial_ring(sol, r, s))
        for name, a, b in zip(("uz_normal", "ur_normal", "ur_radial", "uz_radial"), closed, quad):
            scale = max(abs(b), abs(closed[0]) * 1e-3)
            record("ring quadrature " + name, abs(a - b) / scale, 1e-6)
    # 2. Betti: normal ring (s) against radial ring (t), and each with itself.
    for s, t in [(0.4, 1.0), (1.0, 0.4), (0.7, 0.75)]:
        lhs = 2 * np.pi * s * uz_radial_ring(sol, s, t)
        rhs = 2 * np.pi * t * ur_normal_ring(sol, t, s)
        record("Betti normal/radial", abs(lhs - rhs) / abs(uz_radial_ring(sol, 0.0, 1.0)), 1e-14)
        for kern in (uz_normal_ring, ur_radial_ring):
            lhs, rhs = s * kern(sol, s, t), t * kern(sol, t, s)
            record("Betti " + kern.__name__, abs(lhs - rhs) / abs(lhs), 1e-12)
    # 3. far field: the ring of force F = 2 pi s tends to Boussinesq's point force.
    s = 1.0
    for r in (1e2, 1e3):
        F = 2 * np.pi * s
        uz_point = (1.0 - sol.nu) * F / (2 * np.pi * sol.G * r)
        ur_point = -(1.0 - 2 * sol.nu) * F / (4 * np.pi * sol.G * r)
        err = abs(uz_normal_ring(sol, r, s) / uz_point - 1.0)
        record("far field uz (r = %g s)" % r, err, 2.0 * (s / r) ** 2)
        record("far field ur", abs(ur_normal_ring(sol, r, s) / ur_point - 1.0), 1e-14)
    # 4. near field: the log singularity is Flamant's, -(1 - nu)/(pi G) ln|r - s|.
    # (the corrections are O(e ln e), 1e-5 at these offsets)
    e1, e2 = 1e-6, 1e-7
    slope = (uz_normal_ring(sol, 1.0 + e2, 1.0) - uz_normal_ring(sol, 1.0 + e1, 1.0)) / np.log(e1 / e2)
    record("near field log coefficient", abs(slope / ((1.0 - sol.nu) / (np.pi * sol.G)) - 1.0), 1e-4)
    # 5. uniform pressure p0 = 1 on the disc of radius a = 1.
    a = 1.0
    uz0 = integrate.quad(lambda s: uz_normal_ring(sol, 1e-12, s), 0, a)[0]
    uza = integrate.quad(lambda s: uz_normal_ring(sol, a, s), 0, a, limit=200)[0]
    record("disc centre", abs(uz0 / ((1 - sol.nu) * a / sol.G) - 1.0), 1e-8)
    record("disc edge", abs(uza / (2 * (1 - sol.nu) * a / (np.pi * sol.G)) - 1.0), 1e-8)
    for r in (0.3, 0.8):
        ur = integrate.quad(lambda s: ur_normal_ring(sol, r, s), 0, a, points=[r])[0]
        record("disc u_r", abs(ur / (-(1 - 2 * sol.nu) * r / (4 * sol.G)) - 1.0), 1e-8)
    if verbose:
        for name, err in worst.items():
            print("  %-32s worst relative error %.2e" % (name, err))
    return worst


_GL_X, _GL_W = np.polynomial.legendre.leggauss(12)


def _element_integral(kern, sol, r, lo, hi, near):
    if near:
        pts = [r] if lo < r < hi else None
        return integrate.quad(lambda s: kern(sol, r, s), lo, hi, points=pts, limit=200)[0]
    s = 0.5 * (hi + lo) + 0.5 * (hi - lo) * _GL_X
    return 0.5 * (hi - lo) * np.sum(_GL_W * kern(sol, r, s))


def influence(sol, n, d):
    """Displacements at the n annuli's mid-radii per unit p_j and q_j:
    uz_p, ur_p, ur_q, uz_q (n x n)."""
    lo = np.arange(n) * d
    hi = lo + d
    r = lo + 0.5 * d
    uz_p = np.zeros((n, n))
    ur_q = np.zeros((n, n))
    for i in range(n):
        for j in range(n):
            near = abs(i - j) <= 3
            uz_p[i, j] = _element_integral(uz_normal_ring, sol, r[i], lo[j], hi[j], near)
            ur_q[i, j] = _element_integral(ur_radial_ring, sol, r[i], lo[j], hi[j], near)
    R, LO, HI = r[:, None], lo[None, :], hi[None, :]
    # int_lo^min(hi, r) s ds for the normal annulus; the length of [max(lo, r), hi] for the radial one.
    ur_p = -(1.0 - 2.0 * sol.nu) / (4.0 * sol.G * R) * np.clip(np.minimum(HI, R) ** 2 - LO ** 2, 0, None)
    uz_q = -(1.0 - 2.0 * sol.nu) / (2.0 * sol.G) * np.clip(HI - np.maximum(LO, R), 0, None)
    return r, lo, hi, uz_p, ur_p, ur_q, uz_q


class Punch:
    """The face f(r) below the punch's tip and the frictionless load W(a)."""

    def __init__(self, shape, sol, tan_theta=0.1, radius=1.0):
        self.shape = shape
        self.sol = sol
        self.tan_theta = tan_theta
        self.radius = radius

    def face(self, r):
        if self.shape == "cone":
            return r * self.tan_theta
        return r * r / (2.0 * self.radius)

    def load(self, a):
        if self.shape == "cone":
            return 0.5 * np.pi * self.sol.Estar * self.tan_theta * a * a
        return 4.0 * self.sol.Estar * a ** 3 / (3.0 * self.radius)


def solve_increment(nc, W, stick, sign, ur_ref, mats, mu, punch, coupled):
    """p, q (nc each) and delta for contact nc, stick flags and slip signs."""
    r, lo, hi, uz_p, ur_p, ur_q, uz_q = mats
    m = 2 * nc + 1
    A = np.zeros((m, m))
    rhs = np.zeros(m)
    P, Q, D = slice(0, nc), slice(nc, 2 * nc), 2 * nc
    A[:nc, P] = uz_p[:nc, :nc]
    if coupled:
        A[:nc, Q] = uz_q[:nc, :nc]
    A[:nc, D] = -1.0
    rhs[:nc] = -punch.face(r[:nc])
    for i in range(nc):
        row = nc + i
        if stick[i]:
            A[row, P] = ur_p[i, :nc]
            A[row, Q] = ur_q[i, :nc]
            rhs[row] = ur_ref[i]
        else:
            A[row, nc + i] = 1.0
            A[row, i] = -sign[i] * mu
    A[D, P] = np.pi * (hi[:nc] ** 2 - lo[:nc] ** 2)
    rhs[D] = W
    x = np.linalg.solve(A, rhs)
    return x[P], x[Q], x[D]


def displacements(p, q, mats, coupled):
    r, lo, hi, uz_p, ur_p, ur_q, uz_q = mats
    nc = len(p)
    ur = ur_p[:, :nc] @ p + ur_q[:, :nc] @ q
    uz = uz_p[:, :nc] @ p + (uz_q[:, :nc] @ q if coupled else 0.0)
    return ur, uz


def slope(a, c):
    return np.polyfit(a, c, 1)[0]


def stick_ratio(n_contact, sol, mu, shape="cone", per_element=2, coupled=True, mats=None):
    """Load until the contact spans about n_contact annuli. Returns the history
    of (a, c, W, delta, p) and c/a (slope over the second half of the loading)."""
    d = 1.0 / n_contact
    n = n_contact + 8
    if mats is None:
        mats = influence(sol, n, d)
    punch = Punch(shape, sol)
    r = mats[0]
    ur_prev = np.zeros(n)
    stick = np.zeros(n, dtype=bool)
    sign = np.ones(n)
    nc = 1
    history = []
    for k in range(1, per_element * n_contact + 1):
        W = punch.load((k / per_element) * d)
        dropped = -1  # a node taken out at this increment is not put back in it
        for _ in range(400):
            p, q, delta = solve_increment(nc, W, stick, sign, ur_prev, mats, mu, punch, coupled)
            ur, uz = displacements(p, q, mats, coupled)
            if nc > 1 and p[nc - 1] < 0:
                nc -= 1
                stick[nc] = False
                dropped = nc
                continue
            if nc < n and nc != dropped and uz[nc] - (delta - punch.face(r[nc])) < 0:
                stick[nc] = True  # a node entering contact tries to stick at its free position
                nc += 1
                continue
            changed = update_stick_set(stick, sign, p, q, ur - ur_prev, mu, nc)
            if not changed:
                break
        else:
            raise RuntimeError("active set did not settle at increment %d" % k)
        ur_prev = ur.copy()
        stick[nc:] = False
        cs = 0
        while cs < nc and stick[cs]:
            cs += 1
        history.append((nc * d, cs * d, W, delta, p.copy()))
    a = np.array([h[0] for h in history])
    c = np.array([h[1] for h in history])
    half = len(history) // 2
    return history, slope(a[half:], c[half:])


def quarter_slopes(history):
    """c/a over the third and the last quarter of the loading apart."""
    a = np.array([h[0] for h in history])
    c = np.array([h[1] for h in history])
    n = len(a)
    return slope(a[n // 2:3 * n // 4], c[n // 2:3 * n // 4]), slope(a[3 * n // 4:], c[3 * n // 4:])


def check_frictionless(sol, shape, n_contact=50):
    """mu = 0: the final load against Sneddon's cone or Hertz's sphere at the
    computed contact radius, and the pressure at mid-radius."""
    history, _ = stick_ratio(n_contact, sol, 0.0, shape)
    a, _, W, _, p = history[-1]
    punch = Punch(shape, sol)
    d = 1.0 / n_contact
    r = (np.arange(len(p)) + 0.5) * d
    if shape == "cone":
        exact = 0.5 * sol.Estar * punch.tan_theta * np.arccosh(a / r)
    else:
        exact = 2.0 * sol.Estar * a / (np.pi * punch.radius) * np.sqrt(1.0 - (r / a) ** 2)
    i = len(p) // 2
    return a, W / punch.load(a), p[i] / exact[i]


def abel_uncoupled_fraction(sol, mu):
    """c/a of the uncoupled limit by Abel's method (the docstring): the root of
    d/dc int_0^(pi/2) c^2 sin^2(t) g(c sin t) dt in 0 < c/a < 1, a = 1."""
    def u_pressure(r):  # u_r of dp = 1 / sqrt(1 - s^2) on s < 1, the coupling step
        return -(1.0 - 2.0 * sol.nu) * (1.0 - np.sqrt(1.0 - r * r)) / (2.0 * sol.G * r)

    def u_slip(r):  # u_r of a radial traction 1 / sqrt(1 - s^2) on s < 1
        f = lambda s: ur_radial_ring(sol, r, s) / np.sqrt(1.0 + s)
        inner = integrate.quad(lambda s: f(s) / np.sqrt(1.0 - s), 0.0, r, limit=200)[0]
        outer = integrate.quad(f, r, 1.0, weight="alg", wvar=(0.0, -0.5), limit=200)[0]
        return inner + outer

    nodes = np.linspace(0.002, 0.995, 500)
    slip = interpolate.CubicSpline(nodes, [u_slip(r) for r in nodes])
    t, w = np.polynomial.legendre.leggauss(200)
    t, w = 0.25 * np.pi * (t + 1.0), 0.25 * np.pi * w

    def abel_integral(c):
        r = c * np.sin(t)
        return np.sum(w * r * r * (-u_pressure(r) - mu * slip(r)))

    def edge_condition(k, e=1e-4):
        return (abel_integral(k + e) - abel_integral(k - e)) / (2.0 * e)

    ks = np.linspace(0.05, 0.98, 40)
    vals = [edge_condition(k) for k in ks]
    roots = [optimize.brentq(edge_condition, ks[i], ks[i + 1], xtol=1e-8)
             for i in range(len(ks) - 1) if vals[i] * vals[i + 1] < 0]
    if len(roots) != 1:
        raise RuntimeError("the edge condition has %d roots in 0.05 < c/a < 0.98" % len(roots))
    return roots[0]


TABLE_CASES = [("cone", 0.3, 0.3), ("cone", 0.3, 0.15), ("sphere", 0.3, 0.3), ("sphere", 0.3, 0.15)]
TABLE_COUNTS = [25, 50, 100, 200]
TABLE_HEADER = "shape,kappa,mu,annuli,c_over_a,third_quarter,last_quarter"


def table_row(shape, kappa, mu, annuli):
    history, ratio = stick_ratio(annuli, Solid(kappa), mu, shape)
    q3, q4 = quarter_slopes(history)
    return "%s,%g,%g,%d,%.4f,%.4f,%.4f" % (shape, kappa, mu, annuli, ratio, q3, q4)


def write_table(path):
    """The reference table of tests/data (every case at every count)."""
    rows = [table_row(shape, kappa, mu, n) for shape, kappa, mu in TABLE_CASES for n in TABLE_COUNTS]
    with open(path, "w") as out:
        out.write(TABLE_HEADER + "\n" + "\n".join(rows) + "\n")


def check_table(path):
    """The kernel checks, the frictionless limits, and every row of the table
    with at most 50 annuli recomputed (the finer rows take minutes); exit 1
    on a difference."""
    sol = Solid(0.3)
    check_kernels(sol)
    for shape in ("cone", "sphere"):
        a, wr, pr = check_frictionless(sol, shape)
        if abs(pr - 1.0) > 1e-3:
            sys.exit("frictionless %s: pressure at a/2 off by %.2e" % (shape, pr - 1.0))
    with open(path) as f:
        lines = f.read().split("\n")
    if lines[0] != TABLE_HEADER:
        sys.exit("%s: header %r, expected %r" % (path, lines[0], TABLE_HEADER))
    checked = 0
    ratios = {}
    for line in filter(None, lines[1:]):
        shape, kappa, mu, annuli, ratio = line.split(",")[:5]
        ratios[(shape, kappa, mu, int(annuli))] = float(ratio)
        if int(annuli) > 50:
            continue
        row = table_row(shape, float(kappa), float(mu), int(annuli))
        if row != line:
            sys.exit("%s: row %r recomputes as %r" % (path, line, row))
        checked += 1
    if checked == 0:
        sys.exit("%s: no row to recompute" % path)
    # The uncoupled limit: the model at 50 annuli against Abel's route, within
    # the model's measured convergence there (its 50- to 100-annulus change).
    for mu in ("0.3", "0.15"):
        tolerance = abs(ratios[("cone", "0.3", mu, 50)] - ratios[("cone", "0.3", mu, 100)])
        _, bem = stick_ratio(50, sol, float(mu), "cone", coupled=False)
        abel = abel_uncoupled_fraction(sol, float(mu))
        print("uncoupled, mu = %s: model (50 annuli) %.4f, Abel %.4f, tolerance %.4f" % (mu, bem, abel, tolerance))
        if abs(bem - abel) > tolerance:
            sys.exit("uncoupled limit at mu = %s: model %.4f against Abel's %.4f" % (mu, bem, abel))
    print("kernels, frictionless limits, the uncoupled limit and %d rows of %s agree" % (checked, path))


def main():
    if "--write-table" in sys.argv:
        write_table(sys.argv[-1])
        return
    if "--check-table" in sys.argv:
        check_table(sys.argv[-1])
        return
    args = [x for x in sys.argv[1:] if not x.startswith("--")]
    kappa = float(args[0]) if len(args) > 0 else 0.3
    mu = float(args[1]) if len(args) > 1 else 0.3
    shape = args[2] if len(args) > 2 else "cone"
    sol = Solid(kappa)
    print("kappa = %g: nu = %.4f, beta = %.4f, E* = %.4f; mu = %g, mu/beta = %g, %s"
          % (kappa, sol.nu, sol.beta, sol.Estar, mu, mu / sol.beta, shape))
    print("kernel checks:")
    check_kernels(sol)
    if "--check" in sys.argv:
        a, wr, pr = check_frictionless(sol, shape)
        print("frictionless %s, 50 annuli: a = %.3f, W / W_exact(a) = %.4f, p / p_exact at a/2 = %.4f"
              % (shape, a, wr, pr))
        return
    ratios = []
    for nc in TABLE_COUNTS:
        history, ratio = stick_ratio(nc, sol, mu, shape)
        q3, q4 = quarter_slopes(history)
        ratios.append(ratio)
        print("contact %4d annuli: c/a = %.4f (third quarter %.4f, last quarter %.4f)"
              % (nc, ratio, q3, q4), flush=True)
    print("reference: c/a = %.4f +- %.4f" % (ratios[-1], abs(ratios[-1] - ratios[-2])))


if __name__ == "__main__":
    main()
