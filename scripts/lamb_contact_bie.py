#!/usr/bin/env python3
"""The contact edge of a smooth rigid punch pressed into an elastic half-plane,
computed independently of IndentLab's finite differences: a time-domain
boundary-integral model of the surface built on the exact surface response of
Lamb's problem (a vertical line load on a half-plane, plane strain), marched
in time under the contact conditions. It is the reference for when the edge
of Fig. 6 (a wedge pressed with p = a t^2 / 2) passes the Rayleigh speed,
and it is checked first where closed forms exist.

Units of docs/method.md: c1 = 1, rho = 1, lam + 2 mu = 1, so mu = kappa,
slownesses s1 = 1, s2 = 1 / sqrt(kappa), sR = 1 / cR.

1. The surface response. A pressure P(x, t) on y = 0 (sigma_yy = -P,
   sigma_xy = 0; y into the solid) moves the surface by v. With potentials
   phi, psi (u = phi_x + psi_y, v = phi_y - psi_x), the Laplace transform in
   t (s) and plane waves exp(s (p x - alpha_k y)), alpha_k = sqrt(s_k^2 - p^2),
   the traction-free shear condition and the normal stress give per slowness p

       v = W(p) P / (mu s),    W(p) = s2^2 alpha_1(p) / R(p),
       R(p) = (s2^2 - 2 p^2)^2 + 4 p^2 alpha_1 alpha_2       (Rayleigh's function).

   For a line load P = F delta(x) H(t), Cagniard-de Hoop on the surface (the
   path is the real p axis itself, p = t / |x|) gives the step response

       v(x, t) = F / (pi mu) G(t / |x|),   G(T) = Int_0^T Im W(tau + i0) dtau,

   with Im W = 0 for tau < 1; for 1 < tau < s2 (alpha_1 = -i beta_1,
   beta_k = sqrt(tau^2 - s_k^2)) Im W = -s2^2 beta_1 A / (A^2 + B^2),
   A = (s2^2 - 2 tau^2)^2, B = 4 tau^2 beta_1 alpha_2; for tau > s2, R is real,
   Im W = -s2^2 beta_1 / R(tau), with a simple pole at the Rayleigh slowness
   sR whose +i0 prescription makes G a principal value (a logarithm at the
   Rayleigh arrival). The pole is handled analytically: R is rationalised,
   R = Pc(tau^2) / (A + 4 tau^2 beta_1 beta_2) with the cubic
   Pc(X) = -16 (s2^2 - 1) X^3 + 8 s2^2 (3 s2^2 - 2) X^2 - 8 s2^6 X + s2^8,
   whose root sR^2 is divided out exactly (Pc = (X - sR^2) P2(X)), so that
   g(tau) = (tau - sR) Im W(tau) = -s2^2 beta_1 (A + 4 tau^2 beta_1 beta_2) /
   ((tau + sR) P2(tau^2)) is smooth; the principal value is then
   Int (g - g(sR)) / (tau - sR) + g(sR) log|...| (in the variable u with
   tau = s2 + u^2, which also removes the square root at s2). The window
   1 < tau < s2 is integrated in theta with tau = (1 + s2)/2 - (s2 - 1)/2
   cos(theta) (both square roots removed), the tail tau > s2 + 4 uR^2 in
   log u. Gauss-Legendre, 48 nodes per piece.
   Two identities check it to round-off: the short-time (one-dimensional)
   limit v_t = P / (rho c1) needs Int_1^inf Im W(tau) / tau dtau = pi kappa / 2
   (W(0) = kappa by a dispersion relation: W is analytic in the upper half
   plane); the long-time limit is Flamant's static log,
   Im W ~ 1 / (2 (1 - kappa) tau) = (1 - nu) / tau.

2. Elements. The surface x >= 0 is cut into cells [j h, (j + 1) h], each with
   its mirror image (the punch is symmetric), collocated at the centres
   x_i = (i + 1/2) h. A unit pressure switched on at t = 0 on the strip
   [0, r] moves the surface at its end x = 0 by
   Int_0^r G(t / rho) d rho / (pi mu) = t Phi(t / r) / (pi mu),
   Phi(w) = G(w) / w + Psi(w),  Psi(w) = Int_w^inf Im W / tau dtau
   (Phi = pi kappa / 2 for w <= 1: the P wave of the far end has not
   arrived); any strip and point follow by adding and subtracting strips.
   The pressure is constant over each time step (t_{n-1}, t_n] and the
   displacement is collocated at t_n, so v_i(t_n) = Sum_l Sum_j D_l[i, j]
   q_j^{n-l} with D_l the differences of the step responses at t = (l + 1) dt
   and l dt, divided by pi mu. The time step is dt = 2 h / c1. Like other
   time-domain boundary elements this collocation is unstable when dt is
   small against h / c1 (measured: a flat punch blows up at c1 dt / h = 0.5;
   the wedge at 1 with h = 0.001 after about 450 steps, at 1.5 too); at 2
   every run here stays stable (Fig. 6 down to h = 0.0005, 600 steps; at
   h = 0.00025, 1200 steps, it is not), and each run is checked: any tension
   in the contact or interpenetration outside it (the signature of the
   instability) fails it. (A piecewise-linear pressure in time collocated at t_n is worse:
   its trapezoidal one-dimensional limit has a parasitic root -1.)

3. Contact. At each step, with the history b = Sum_{l >= 1} D_l q^{n-l}, the
   contact cells 0..J-1 solve D_0 q = f - b, f_i = p(t_n) - h(x_i) (the punch
   face, v = f under the punch); J grows while the first free cell would
   interpenetrate (v_J < f_J) and shrinks while the last contact cell is in
   tension (q < 0): conditions (a) and (b) of docs/method.md section 1. The
   edge passes x_J when cell J joins: at the time, between t_{n-1} and t_n,
   where the gap v_J - f_J (positive at t_{n-1}, negative in the trial
   solution without cell J at t_n) reaches zero, linearly interpolated. X(t)
   is the piecewise-linear curve through these points (a constant offset of
   X is immaterial to its speed). Only the first free cell is tested for
   interpenetration while J is found; afterwards every free cell is, and a
   run with any overlap fails (none was found: the lifted surface ahead of a
   transonic edge does not touch the punch).

4. Edge speed and crossing: the least-squares slope of X over t +- 0.05
   (the definition of solver/include/indentlab/events.hpp, on X sampled every
   1e-4), and the first time that slope reaches cR (linear between samples).

Checks (--check, exit 1 on a failure): the identity Int Im W / tau =
pi kappa / 2 of 1 to 1e-12; a smooth wedge (tan(theta) = 0.1, kappa = 0.3)
at constant speed, self-similar, the slope of X(t) over the second half of
the run at h = 0.004 and 0.002: V = 0.01 and 0.02 (towards the static limit)
and Fig. 2 (V = 0.0273861) against relation (19) as tests/data/alpha_rt.csv
has it (scripts/relation19_table.py), Fig. 4 (V = 0.12, supersonic) against
alpha0 = 1.2, each within 3 x the largest error measured at that h; Fig. 3
(V = 0.0712, transonic, no closed form) printed; and the coarsest row of
tests/data/fig6_crossing_bie.csv recomputed to 1e-6.

Fig. 6 (fig6 [H...] [--write]): p = 0.04 t^2 (a = 0.08), the crossing time
at the cell sizes H (default 0.002, 0.001, 0.0005), the observed order of
the three finest in the table, the Richardson limit and its correction;
--write puts them into tests/data/fig6_crossing_bie.csv (rows for other
cell sizes kept).

Sources: H. Lamb, Phil. Trans. R. Soc. A 203 (1904) 1-42 (the line load);
A. T. de Hoop, Appl. Sci. Res. B 8 (1960) 349-356 (the Cagniard-de Hoop
path); J. D. Achenbach, Wave Propagation in Elastic Solids (1973), ch. 7
(the surface response, the Rayleigh function); the derivation above is this
script's own and is checked by the identities and closed forms listed.

usage: /usr/bin/python3 scripts/lamb_contact_bie.py --check | fig6 [H...] [--write]
"""

import math
import os
import sys
import time

import numpy as np
from numpy.polynomial.legendre import leggauss

KAPPA, TAN_THETA = 0.3, 0.1


def rayleigh_speed(kappa):
    """cR / c1: xi = cR^2 / c2^2 the root in (0, 1) of the Rayleigh cubic."""
    lo, hi = 0.0, 1.0
    for _ in range(200):
        xi = 0.5 * (lo + hi)
        if xi ** 3 - 8 * xi ** 2 + (24 - 16 * kappa) * xi - 16 * (1 - kappa) < 0:
            lo = xi
        else:
            hi = xi
    return math.sqrt(0.5 * (lo + hi) * kappa)


class LambSurface:
    """Im W(tau) of a vertical line load on the surface, its moments and Phi."""

    def __init__(self, kappa, nodes=48):
        self.kappa = kappa
        self.b = 1.0 / kappa  # s2^2
        self.s2 = math.sqrt(self.b)
        b = self.b
        cubic = np.array([-16 * (b - 1), 8 * b * (3 * b - 2), -8 * b ** 3, b ** 4])
        XR = 1.0 / rayleigh_speed(kappa) ** 2
        for _ in range(5):  # Newton polish of the root sR^2
            XR -= np.polyval(cubic, XR) / np.polyval(np.polyder(cubic), XR)
        self.sR = math.sqrt(XR)
        self.cR = 1.0 / self.sR
        self.P2 = np.polydiv(cubic, np.array([1.0, -XR]))[0]
        self.uR = math.sqrt(self.sR - self.s2)
        self.x, self.w = leggauss(nodes)

    def imw_ps(self, tau):
        """Im W on 1 < tau < s2 (between the P and S arrivals)."""
        beta1 = np.sqrt(tau * tau - 1)
        alpha2 = np.sqrt(self.b - tau * tau)
        A = (self.b - 2 * tau * tau) ** 2
        B = 4 * tau * tau * beta1 * alpha2
        return -self.b * beta1 * A / (A * A + B * B)

    def g(self, tau):
        """(tau - sR) Im W(tau) on tau > s2, smooth through sR."""
        beta1 = np.sqrt(tau * tau - 1)
        beta2 = np.sqrt(np.maximum(tau * tau - self.b, 0.0))
        A = (self.b - 2 * tau * tau) ** 2
        den = (tau + self.sR) * np.polyval(self.P2, tau * tau)
        return -self.b * beta1 * (A + 4 * tau * tau * beta1 * beta2) / den

    def moments(self, w):
        """Int_1^w Im W(tau) phi(tau) dtau for phi = 1, tau, 1/tau (rows); PV at sR."""
        w = np.atleast_1d(np.asarray(w, float))
        out = np.zeros((3, w.size))
        x, wt = self.x, self.w
        s2, sR, uR = self.s2, self.sR, self.uR
        phis = (lambda t: np.ones_like(t), lambda t: t, lambda t: 1.0 / t)
        m = w > 1  # the window [1, min(w, s2)], tau = c - r cos(theta)
        if m.any():
            c, r = 0.5 * (1 + s2), 0.5 * (s2 - 1)
            th = np.arccos(np.clip((c - np.minimum(w[m], s2)) / r, -1, 1))
            TH = 0.5 * th[:, None] * (x[None, :] + 1)
            tau = c - r * np.cos(TH)
            f = self.imw_ps(tau) * r * np.sin(TH) * 0.5 * th[:, None] * wt[None, :]
            for k, phi in enumerate(phis):
                out[k, m] += (f * phi(tau)).sum(axis=1)
        m = w > s2  # [s2, w], tau = s2 + u^2: Im W dtau = h(u) / (u - uR) du
        if m.any():
            U = np.sqrt(w[m] - s2)
            top = np.minimum(U, 2 * uR)
            uu = 0.5 * top[:, None] * (x[None, :] + 1)
            tau = s2 + uu * uu
            tR = np.array([sR])
            for k, phi in enumerate(phis):
                h = self.g(tau) * phi(tau) * 2 * uu / (uu + uR)
                hR = (self.g(tR) * phi(tR))[0]
                val = ((h - hR) / (uu - uR) * wt[None, :]).sum(axis=1) * 0.5 * top
                out[k, m] += val + hR * np.log(np.abs(top - uR) / uR)
            far = U > 2 * uR  # the rest, u = 2 uR e^z
            if far.any():
                Z = np.log(U[far] / (2 * uR))
                zz = 0.5 * Z[:, None] * (x[None, :] + 1)
                uu = 2 * uR * np.exp(zz)
                tau = s2 + uu * uu
                f = self.g(tau) / (tau - sR) * 2 * uu * uu * 0.5 * Z[:, None] * wt[None, :]
                idx = np.flatnonzero(m)[far]
                for k, phi in enumerate(phis):
                    out[k, idx] += (f * phi(tau)).sum(axis=1)
        return out

    def phi(self, w):
        """Phi(w) = G(w) / w + Psi(w); pi kappa / 2 for w <= 1."""
        w = np.atleast_1d(np.asarray(w, float))
        out = np.full(w.shape, 0.5 * math.pi * self.kappa)
        idx = np.flatnonzero(w > 1)
        for k in range(0, idx.size, 65536):  # in chunks: 48 nodes per value
            part = idx[k:k + 65536]
            G, _, N = self.moments(w[part])
            out[part] += G / w[part] - N
        return out


def influence(lamb, N, h, dt, Nt):
    """D[i, l, j], l = 0..Nt-1: v at x_i and t_n per unit pressure on cell j (and
    its mirror) over the step (t_{n-l-1}, t_{n-l}]; [i, l, j] so that the
    history of a step is one matrix-vector product."""
    M = 2 * N + 1
    r = (np.arange(M) + 0.5) * h  # distances (m + 1/2) h from collocation points to cell ends
    t = np.arange(Nt + 1) * dt
    H = np.zeros((M, Nt + 1))  # step response t Phi(t / r) of a strip [0, r] at its end
    W = t[None, 1:] / r[:, None]
    H[:, 1:] = t[None, 1:] * lamb.phi(W.ravel()).reshape(W.shape)
    i = np.arange(N)[:, None]
    j = np.arange(N)[None, :]
    D = np.empty((N, Nt, N))

    def F(k2, n):  # sign(d) H(|d|, t_n) at d = k2 h / 2, k2 odd
        return np.sign(k2) * H[(np.abs(k2) - 1) // 2, n]

    prev = np.zeros((N, N))
    for n in range(1, Nt + 1):
        K = F(2 * (j - i) + 1, n) - F(2 * (j - i) - 1, n) + F(-2 * (j + i) - 1, n) - F(-2 * (j + i) - 3, n)
        D[:, n - 1, :] = (K - prev) / (math.pi * lamb.kappa)
        prev = K
    return D


def march(p, h, t_end, width, kappa=KAPPA, tan_theta=TAN_THETA, beta=2.0):
    """Contact of the wedge f = p(t) - tan(theta) |x| (p a function of t) at
    cell size h, dt = beta h, up to t_end, on cells covering [0, width].
    Returns the edge's passages (t, x_J) as an array, and the most negative
    contact pressure or gap outside the contact (0 when there is none)."""
    lamb = LambSurface(kappa)
    dt = beta * h
    Nt = int(round(t_end / dt))
    N = int(math.ceil(width / h))
    Dt = influence(lamb, N, h, dt, Nt)
    x = (np.arange(N) + 0.5) * h
    q = np.zeros((Nt + 1, N))
    J, front, gap_prev, tension, overlap = 0, [], np.zeros(N), 0.0, 0.0
    for n in range(1, Nt + 1):
        f = p(n * dt) - tan_theta * x
        b = Dt[:, 1:n, :].reshape(N, -1) @ q[n - 1:0:-1, :].reshape(-1) if n > 1 else np.zeros(N)
        for _ in range(4 * N):
            qc = np.linalg.solve(Dt[:J, 0, :J], f[:J] - b[:J]) if J > 0 else np.zeros(0)
            if J > 0 and qc[-1] < 0:
                J -= 1
                continue
            vJ = b[J] + Dt[J, 0, :J] @ qc
            if vJ < f[J]:
                g0 = gap_prev[J]
                front.append((n * dt - dt + dt * g0 / (g0 - (vJ - f[J])) if g0 > 0 else n * dt, x[J]))
                J += 1
                if J >= N:
                    raise RuntimeError("the contact reached the end of the modelled surface")
                continue
            break
        else:
            raise RuntimeError("no contact set satisfies both conditions at step %d" % n)
        q[n, :J] = qc
        if J > 0:
            tension = min(tension, qc.min())
        gap_prev = b + Dt[:, 0, :J] @ qc - f
        overlap = min(overlap, gap_prev[J:].min())
    return np.array(front), min(tension, overlap)


def smoothed_speed(front, w=0.05, ds=1e-4):
    """Least-squares slope of X over t +- w (X piecewise linear through front)."""
    ts = np.arange(front[0, 0], front[-1, 0], ds)
    X = np.interp(ts, front[:, 0], front[:, 1])
    m = int(round(w / ds))
    s = np.arange(-m, m + 1) * ds
    return ts[m:len(ts) - m], np.correlate(X, s / (s * s).sum(), mode="valid")


def first_crossing(tc, speed, c):
    k = int(np.argmax(speed >= c))
    if k == 0:
        raise RuntimeError("the edge speed never reaches %g" % c)
    return tc[k - 1] + (c - speed[k - 1]) / (speed[k] - speed[k - 1]) * (tc[k] - tc[k - 1])


CSV = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "fig6_crossing_bie.csv")
ALPHA_RT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "alpha_rt.csv")


def fig6_crossing(h):
    """Fig. 6's Rayleigh crossing at cell size h; fails on tension or overlap."""
    front, worst = march(lambda t: 0.04 * t * t, h, 0.6, 0.145)
    if worst < 0:
        raise RuntimeError("h %g: tension or interpenetration %.1e (an unstable run)" % (h, worst))
    tc, sp = smoothed_speed(front)
    return first_crossing(tc, sp, rayleigh_speed(KAPPA))


def read_csv():
    rows = {}
    if os.path.exists(CSV):
        with open(CSV) as f:
            for line in f.read().splitlines()[1:]:
                h, t = line.split(",")
                rows[float(h)] = float(t)
    return rows


def relation19(V):
    """alpha of tests/data/alpha_rt.csv for kappa 0.3, tan(theta) 0.1, speed V."""
    with open(ALPHA_RT) as f:
        for line in f.read().splitlines()[1:]:
            k, tn, v, regime, alpha, _ = line.split(",")
            if abs(float(k) - KAPPA) < 1e-6 and float(tn) == TAN_THETA and abs(float(v) - V) < 1e-9:
                return float(alpha)
    raise KeyError(V)


def check():
    """The identities and closed forms of the docstring; exit 1 on a failure."""
    ok = True
    lamb = LambSurface(KAPPA)
    _, _, N = lamb.moments(np.array([1e7]))
    psi0 = N[0] + 1 / (2 * (1 - KAPPA)) / 1e7
    print("Int Im W / tau = %.15f, pi kappa / 2 = %.15f" % (psi0, 0.5 * math.pi * KAPPA))
    ok &= abs(psi0 - 0.5 * math.pi * KAPPA) < 1e-12
    # constant speed: (19) (subsonic, the slower towards the static limit), alpha0 (supersonic)
    cases = (("V = 0.01", 0.01, 2.0, 0.09, relation19(0.01)), ("V = 0.02", 0.02, 1.0, 0.125, relation19(0.02)),
             ("fig2", 0.0273861, 1.0, 0.2, relation19(0.0273861)), ("fig4", 0.12, 0.5, 0.65, 1.2),
             ("fig3", 0.0712, 1.0, 0.77, None))
    for name, V, te, width, ref in cases:
        for h in (0.004, 0.002):
            front, worst = march(lambda t: V * t, h, te, width)
            late = front[:, 0] > 0.5 * te
            alpha = np.polyfit(front[late, 0], front[late, 1], 1)[0]
            rel = "" if ref is None else ", %.1e from %.6f" % (alpha / ref - 1, ref)
            print("%s h %g: alpha %.7f%s (largest tension or overlap %.1e)" % (name, h, alpha, rel, worst))
            sys.stdout.flush()
            ok &= worst == 0 and (ref is None or abs(alpha / ref - 1) < ALPHA_TOLERANCE[h])
    # the coarsest row of the table, recomputed
    rows = read_csv()
    h = max(rows)
    t = fig6_crossing(h)
    print("fig6 h %g: crossing %.6f, table %.6f" % (h, t, rows[h]))
    ok &= abs(t - rows[h]) < 1e-6
    print("check: " + ("passed" if ok else "FAILED"))
    return 0 if ok else 1


# Relative tolerance on the constant-speed alpha: 3 x the largest error measured
# over the four cases with a closed form at that cell size (8.8e-5 at h = 0.004,
# fig2; 1.6e-5 at h = 0.002, V = 0.01; docs/engineering/fig6_crossing.md).
ALPHA_TOLERANCE = {0.004: 3 * 8.8e-5, 0.002: 3 * 1.6e-5}


def fig6(hs, write):
    rows = read_csv()
    for h in hs:
        t0 = time.time()
        rows[h] = fig6_crossing(h)
        print("h %g: crossing %.6f (%.0f s)" % (h, rows[h], time.time() - t0))
        sys.stdout.flush()
    hs = sorted(rows, reverse=True)
    ts = [rows[h] for h in hs]
    if len(ts) >= 3:
        d = [ts[-3] - ts[-2], ts[-2] - ts[-1]]
        order = math.log2(d[0] / d[1])
        corr = d[1] / (2 ** order - 1)
        print("last differences %.2e %.2e, order %.2f, limit %.6f (correction %.1e)" % (d[0], d[1], order,
                                                                                        ts[-1] - corr, corr))
    if write:
        with open(CSV, "w") as out:
            out.write("h,crossing\n")
            for h, t in zip(hs, ts):
                out.write("%g,%.6f\n" % (h, t))


if __name__ == "__main__":
    args = sys.argv[1:]
    if "--check" in args:
        sys.exit(check())
    if args[:1] == ["fig6"]:
        hs = [float(a) for a in args[1:] if a != "--write"] or [0.002, 0.001, 0.0005]
        fig6(hs, "--write" in args)
    else:
        sys.exit(__doc__)
