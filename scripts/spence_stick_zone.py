#!/usr/bin/env python3
"""The stick zone of a rigid wedge pressed slowly into an elastic half-plane
with Coulomb friction, computed independently of IndentLab's solver: a
quasi-static boundary-element model of the surface, loaded in small
increments with the history of stick and slip followed node by node.

Spence (1975, "The Hertz contact problem with finite friction", J. Elasticity
5, 297-319; the self-similar method of Spence 1968, Proc. R. Soc. A 305) shows
that for a power-law punch pressed monotonically the stick zone is a fixed
fraction c/a of the contact, depending only on mu and Poisson's ratio (through
beta = (1 - 2 nu) / (2 (1 - nu)), which is kappa = (c2/c1)^2). This script
computes that fraction for the wedge, by a route that shares nothing with the
finite differences: the surface displacements of the half-plane under point
forces (Flamant's solution, e.g. Johnson, Contact Mechanics, 1985, eqs 2.19
and 2.21), in the units of docs/method.md (lam + 2 mu = 1, E* = 4 kappa (1 -
kappa), beta = kappa):

  normal force P at s (into the solid):
      u_x(x) = -(beta / E*) P sgn(x - s),   u_z(x) = -(2 / (pi E*)) P ln|x - s| + C
  tangential force Q at s (along +x):
      u_x(x) = -(2 / (pi E*)) Q ln|x - s| + C,   u_z(x) = (beta / E*) Q sgn(x - s)

The surface x >= 0 is cut into elements of width d carrying uniform pressure
p_j and shear q_j (pressure even in x, shear odd: each element has its image),
collocated at the element centres. At each load increment (total load W) the
unknowns are p_j, q_j over the contact and the punch's rigid approach delta:
  contact:  u_z(x_i) = delta - x_i tan(theta)           (every contact node)
  load:     2 d sum p_j = W
  stick:    u_x(x_i) = its value at the previous increment (no slip)
  slip:     q_i = s_i mu p_i, s_i = +-1, with the slip u_x - u_x_prev of sign -s_i
The contact set (p >= 0 inside, no interpenetration outside) and the stick
set (|q| <= mu p; a slipping node whose slip would reverse sticks) are found
by an active-set iteration at every increment. The stick zone's edge c is the
outer edge of the run of sticking elements from the centre; a is the outer
edge of the contact. Self-similarity makes c/a constant as the load grows;
the script prints c/a (the slope of c against a over the second half of the
loading) for several element counts, the finest
as the reference.

Usage: /usr/bin/python3 scripts/spence_stick_zone.py [kappa] [mu]
(default kappa = 0.3, mu = 0.3).
"""

import sys

import numpy as np


def F(t):
    """Antiderivative of ln|t| (F(0) = 0)."""
    t = np.asarray(t, dtype=float)
    out = np.zeros_like(t)
    nz = t != 0
    out[nz] = t[nz] * np.log(np.abs(t[nz])) - t[nz]
    return out


def influence(n, d, kappa):
    """Displacements at the n element centres per unit p_j and q_j."""
    E = 4.0 * kappa * (1.0 - kappa)
    beta = kappa
    x = (np.arange(n) + 0.5) * d
    a = np.arange(n) * d
    b = a + d
    X = x[:, None]
    ln_elem = F(X - a[None, :]) - F(X - b[None, :])
    ln_image = F(X + b[None, :]) - F(X + a[None, :])
    # int_a^b sgn(x - s) ds for an element [a, b] with x at a centre.
    sgn_elem = np.where(X > b[None, :], d, np.where(X < a[None, :], -d, 0.0))
    sgn_image = np.full((n, n), d)  # the image lies at x < 0 < x_i
    uz_p = -(2.0 / (np.pi * E)) * (ln_elem + ln_image)
    ux_p = -(beta / E) * (sgn_elem + sgn_image)
    ux_q = -(2.0 / (np.pi * E)) * (ln_elem - ln_image)
    uz_q = (beta / E) * (sgn_elem - sgn_image)
    return x, uz_p, ux_p, ux_q, uz_q


def solve_increment(nc, W, stick, sign, ux_ref, mats, mu, tan_theta, d):
    """p, q (nc each) and delta for contact nc, stick flags and slip signs."""
    x, uz_p, ux_p, ux_q, uz_q = mats
    m = 2 * nc + 1
    A = np.zeros((m, m))
    r = np.zeros(m)
    P, Q, D = slice(0, nc), slice(nc, 2 * nc), 2 * nc
    # Normal: u_z(x_i) - delta = -x_i tan(theta).
    A[:nc, P] = uz_p[:nc, :nc]
    A[:nc, Q] = uz_q[:nc, :nc]
    A[:nc, D] = -1.0
    r[:nc] = -x[:nc] * tan_theta
    # Tangential: stick u_x = ux_ref, slip q - s mu p = 0.
    for i in range(nc):
        row = nc + i
        if stick[i]:
            A[row, P] = ux_p[i, :nc]
            A[row, Q] = ux_q[i, :nc]
            r[row] = ux_ref[i]
        else:
            A[row, nc + i] = 1.0
            A[row, i] = -sign[i] * mu
    # Load.
    A[2 * nc, P] = 2.0 * d
    r[2 * nc] = W
    sol = np.linalg.solve(A, r)
    return sol[P], sol[Q], sol[D]


def displacements(p, q, mats, n):
    x, uz_p, ux_p, ux_q, uz_q = mats
    nc = len(p)
    ux = ux_p[:n, :nc] @ p + ux_q[:n, :nc] @ q
    uz = uz_p[:n, :nc] @ p + uz_q[:n, :nc] @ q
    return ux, uz


def stick_ratio(n_contact, kappa, mu, tan_theta=0.1, per_element=2):
    """Load the wedge until the contact spans about n_contact elements; return
    the history of (a, c) and the final c/a."""
    d = 1.0 / n_contact
    n = n_contact + 8
    mats = influence(n, d, kappa)
    x = mats[0]
    E = 4.0 * kappa * (1.0 - kappa)
    ux_prev = np.zeros(n)
    stick = np.zeros(n, dtype=bool)
    sign = np.ones(n)
    nc = 1
    history = []
    steps = per_element * n_contact
    for k in range(1, steps + 1):
        W = E * tan_theta * (k / per_element) * d  # frictionless: P = E* tan(theta) a
        dropped = -1  # a node taken out at this increment is not put back in it
        for _ in range(200):
            p, q, delta = solve_increment(nc, W, stick, sign, ux_prev, mats, mu, tan_theta, d)
            ux, uz = displacements(p, q, mats, n)
            if nc > 1 and p[nc - 1] < 0:
                nc -= 1
                stick[nc] = False
                dropped = nc
                continue
            if nc < n and nc != dropped and uz[nc] - (delta - x[nc] * tan_theta) < 0:
                # A node entering contact tries to stick at its free position.
                stick[nc] = True
                nc += 1
                continue
            changed = update_stick_set(stick, sign, p, q, ux - ux_prev, mu, nc)
            if not changed:
                break
        else:
            raise RuntimeError("active set did not settle at increment %d" % k)
        ux_prev = ux.copy()
        stick[nc:] = False
        cs = 0
        while cs < nc and stick[cs]:
            cs += 1
        history.append((nc * d, cs * d))
    # c/a as the slope of c against a over the second half of the loading
    # (least squares): the staircase of both edges averages out.
    a, c = np.array(history[len(history) // 2:]).T
    return history, np.polyfit(a, c, 1)[0]


def update_stick_set(stick, sign, p, q, slip_increment, mu, nc):
    """One pass of the stick/slip rule over the nc contact nodes, in place:
    a sticking node whose shear exceeds the cone |q| <= mu p slips, opposing
    its shear (sign); a slipping node whose slip increment runs against
    sign sticks again. Returns whether any node changed."""
    changed = False
    for i in range(nc):
        if stick[i] and abs(q[i]) > mu * p[i]:
            stick[i] = False
            sign[i] = np.sign(q[i]) if q[i] != 0 else 1.0
            changed = True
        elif not stick[i] and sign[i] * slip_increment[i] > 0:
            stick[i] = True
            changed = True
    return changed


def main():
    kappa = float(sys.argv[1]) if len(sys.argv) > 1 else 0.3
    mu = float(sys.argv[2]) if len(sys.argv) > 2 else 0.3
    print("kappa = %g (beta), mu = %g, mu/beta = %g" % (kappa, mu, mu / kappa))
    ratios = []
    counts = [25, 50, 100, 200]
    for nc in counts:
        history, ratio = stick_ratio(nc, kappa, mu)
        half = [c / a for a, c in history[len(history) // 2:]]
        ratios.append(ratio)
        print("contact %4d elements: c/a = %.4f (slope over the second half of the loading; "
              "c/a there %.4f .. %.4f)" % (nc, ratio, min(half), max(half)))
    # The staircase of the edges makes the convergence irregular: the finest
    # count is the reference, the last two counts' difference its uncertainty.
    print("reference: c/a = %.4f +- %.4f" % (ratios[-1], abs(ratios[-1] - ratios[-2])))


if __name__ == "__main__":
    main()
