#!/usr/bin/env python3
"""The reference table tests/data/alpha_rt.csv made from the formulas, in
plain Python, independently of the solver's own evaluation of them
(solver/src/analytic/): the Rayleigh speed and relation (19) of
docs/method.md section 4 (the contact speed alpha of a smooth wedge pressed
at constant speed V), in the units of docs/units.md (c1 = 1).

  cR:   xi = cR^2 / c2^2 is the root in (0, 1) of the Rayleigh cubic
        xi^3 - 8 xi^2 + (24 - 16 kappa) xi - 16 (1 - kappa) = 0 (bisection).
  (19): I(alpha) = Int_0^inf sqrt(1 + m^2) / (sqrt(1/alpha^2 + m^2) R(m)) dm
        = pi kappa V / (4 (1 - kappa) tan(theta)),
        R = [16(b-1)m^6 + 8b(3b-2)m^4 + 8b^3 m^2 + b^4] / [(b+2m^2)^2 + 4m^2 sqrt((1+m^2)(b+m^2))],
        b = 1/kappa (the rationalised R(-m^2), free of cancellation); m = tan(phi),
        Gauss-Legendre on panels of [0, pi/2]; I increases with alpha, so the
        root is found by bisection.
  regime: subsonic while the root is below cR (V < V_R = V at alpha = cR),
        supersonic from V = c1 tan(theta) on (alpha = V / tan(theta)),
        intermediate between (no closed form: alpha left empty).

usage: relation19_table.py [--check | --write] [CSV]   (default tests/data/alpha_rt.csv)
  --check  recompute every row from its kappa, tan_theta, V_over_c1 and
           fail (exit 1) unless regime matches and alpha, cR are the computed
           values rounded to the table's six decimals (within 6e-7);
           --write rewrites the computed columns.
"""
import csv
import math
import os
import sys


def gauss_legendre(n):
    """Nodes and weights of n-point Gauss-Legendre on [-1, 1] (Newton on P_n)."""
    nodes, weights = [], []
    for k in range(1, n + 1):
        x = math.cos(math.pi * (k - 0.25) / (n + 0.5))
        for _ in range(100):
            p0, p1 = 1.0, x
            for j in range(2, n + 1):
                p0, p1 = p1, ((2 * j - 1) * x * p1 - (j - 1) * p0) / j
            dp = n * (x * p1 - p0) / (x * x - 1)
            dx = p1 / dp
            x -= dx
            if abs(dx) < 1e-16:
                break
        nodes.append(x)
        weights.append(2 / ((1 - x * x) * dp * dp))
    return nodes, weights


NODES, WEIGHTS = gauss_legendre(24)
PANELS = 16


def rayleigh_speed(kappa):
    lo, hi = 0.0, 1.0
    f = lambda xi: xi ** 3 - 8 * xi ** 2 + (24 - 16 * kappa) * xi - 16 * (1 - kappa)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) < 0:
            lo = mid
        else:
            hi = mid
    return math.sqrt(kappa * 0.5 * (lo + hi))


def r_of_m(b, m):
    m2 = m * m
    num = 16 * (b - 1) * m2 ** 3 + 8 * b * (3 * b - 2) * m2 ** 2 + 8 * b ** 3 * m2 + b ** 4
    den = (b + 2 * m2) ** 2 + 4 * m2 * math.sqrt((1 + m2) * (b + m2))
    return num / den


def lhs(kappa, alpha, panels=PANELS):
    """I(alpha) with m = tan(phi), dm = dphi / cos^2(phi)."""
    b = 1 / kappa
    total = 0.0
    width = 0.5 * math.pi / panels
    for p in range(panels):
        a0 = p * width
        for x, w in zip(NODES, WEIGHTS):
            phi = a0 + 0.5 * width * (x + 1)
            c = math.cos(phi)
            m = math.tan(phi)
            total += 0.5 * width * w * math.sqrt(1 + m * m) / (math.sqrt(1 / alpha ** 2 + m * m) * r_of_m(b, m)) / (c * c)
    return total


def row(kappa, tan_theta, V):
    """(regime, alpha or None, cR) for one case."""
    cR = rayleigh_speed(kappa)
    if V >= tan_theta:
        return "supersonic", V / tan_theta, cR
    rhs = math.pi * kappa * V / (4 * (1 - kappa) * tan_theta)
    if rhs >= lhs(kappa, cR):
        return "intermediate", None, cR
    lo, hi = 1e-12, cR
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if lhs(kappa, mid) < rhs:
            lo = mid
        else:
            hi = mid
    return "subsonic", 0.5 * (lo + hi), cR


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    path = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data",
                                             "alpha_rt.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"relation19_table: {path} has no rows")
    # The quadrature's own error: the same integral on twice the panels.
    quad = abs(lhs(0.3, 0.2, 2 * PANELS) / lhs(0.3, 0.2) - 1)
    failures = 0
    for r in rows:
        kappa, tan_theta, V = float(r["kappa"]), float(r["tan_theta"]), float(r["V_over_c1"])
        regime, alpha, cR = row(kappa, tan_theta, V)
        if "--write" in sys.argv:
            r["regime"], r["alpha_over_c1"], r["cR_over_c1"] = regime, "" if alpha is None else f"{alpha:.6f}", f"{cR:.6f}"
            continue
        ok = r["regime"] == regime and abs(float(r["cR_over_c1"]) - cR) <= 6e-7
        ok = ok and (r["alpha_over_c1"] == "" if alpha is None else r["alpha_over_c1"] != "" and abs(float(r["alpha_over_c1"]) - alpha) <= 6e-7)
        alpha_text = "" if alpha is None else f"{alpha:.7f}"
        print(f"{'ok  ' if ok else 'FAIL'} kappa {kappa} tan {tan_theta} V {V}: {regime} {alpha_text} cR {cR:.7f}"
              f" (table: {r['regime']} {r['alpha_over_c1']} {r['cR_over_c1']})")
        failures += not ok
    if "--write" in sys.argv:
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
            w.writeheader()
            w.writerows(rows)
        print(f"relation19_table: wrote {len(rows)} rows to {path}")
        return
    print(f"relation19_table: {len(rows)} rows, {failures} failures (quadrature relative error {quad:.1e})")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
