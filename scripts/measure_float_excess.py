#!/usr/bin/env python3
"""Float against double on the grids --accuracy chooses: the data of the
precision rule (solver/src/scene/precision_choice.cpp, docs/reference/accuracy.md).

For each case (a preset family, a closure) and each accuracy target, runs
indentlab-batch --accuracy A twice, in double and in float (one thread), and
writes the relative difference of the contact-edge speed,
|alpha_float - alpha_double| / alpha_double, with the grid (cells across the
contact N, dx, steps). The impact presets, which --accuracy refuses, are run
at their own grid and at dx/2, dx/4 for the record.

usage: /usr/bin/python3 scripts/measure_float_excess.py BATCH OUT.csv
       /usr/bin/python3 scripts/measure_float_excess.py --fit OUT.csv
       /usr/bin/python3 scripts/measure_float_excess.py --held-out BATCH OUT.csv
The second form fits the model E(n) = C eps n^q of precision_choice.hpp per
family and closure and prints C, q and the largest n measured. The third
measures the same E on cases the fit never saw (HELD_OUT: other parameters,
and the paper closure on the adhesive and accelerated wedges and on the
cylinder), at targets A_k = 1e-2 2^(-k/8) around where the rule turns from
float to double, for tests/accuracy/test_precision_choice.cpp to check the
rule against (its column k; the rule itself is not run here).
"""
import csv
import json
import math
import subprocess
import sys

EPS = 2.0**-24

TARGETS = [4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4]

# (family, case, closure, batch arguments, finest target measured)
CASES = [
    ("wedge", "fig2", "sbp", ["--preset", "fig2"], 2.5e-4),
    ("wedge", "fig4", "sbp", ["--preset", "fig4"], 2.5e-4),
    ("wedge", "fig5", "sbp", ["--preset", "fig5"], 2.5e-4),
    ("wedge", "fig6", "sbp", ["--preset", "fig6"], 2.5e-4),
    ("wedge", "unload_wedge", "sbp", ["--preset", "unload_wedge"], 5e-4),
    ("wedge", "fig2", "paper", ["--preset", "fig2", "--set", "scheme.surface=paper"], 2.5e-4),
    ("wedge", "fig4", "paper", ["--preset", "fig4", "--set", "scheme.surface=paper"], 2.5e-4),
    ("parabola", "fig7", "sbp", ["--preset", "fig7"], 2.5e-4),
    ("parabola", "fig7_cylinder", "sbp",
     ["--preset", "fig7", "--set", "punch.shape=sphere", "--set", "punch.radius=1.25"], 2.5e-4),
    ("parabola", "fig7", "paper", ["--preset", "fig7", "--set", "scheme.surface=paper"], 2.5e-4),
    ("axisymmetric", "indent_cone", "sbp", ["--preset", "indent_cone"], 1e-3),
    ("axisymmetric", "indent_sphere", "sbp",
     ["--preset", "indent_cone", "--set", "punch.shape=sphere", "--set", "punch.radius=2"], 1e-3),
    ("friction", "fig2_friction", "sbp",
     ["--preset", "fig2", "--set", "contact=friction", "--set", "friction.mu=0.3"], 2.5e-4),
    ("friction", "fig7_friction", "sbp",
     ["--preset", "fig7", "--set", "contact=friction", "--set", "friction.mu=0.3"], 2.5e-4),
    ("sliding", "fig2_sliding", "sbp", ["--preset", "fig2", "--set", "motion.U=0.1"], 5e-4),
    ("sliding", "fig7_sliding", "sbp", ["--preset", "fig7", "--set", "motion.U=0.3"], 5e-4),
]

def ks(*ranges):
    return [k for r in ranges for k in (range(r[0], r[1] + 1) if isinstance(r, tuple) else [r])]


# (family, case, closure, batch arguments, ladder indices k of A_k = 1e-2 2^(-k/8)): two coarse
# targets, then the rungs either side of where the rule turns from float to double (found with
# the rule on the same ladder), and for the paper closure and the SBP parabola on to where the
# model is 2 to 2.5 x the margin (what a rule that much looser would take).
HELD_OUT = [
    ("wedge", "fig2_heldout", "sbp",
     ["--preset", "fig2", "--set", "material.kappa=0.27", "--set", "punch.tan_theta=0.15",
      "--set", "motion.V=0.05"], ks(8, 16, (51, 52))),
    ("wedge", "fig2_heldout", "paper",
     ["--preset", "fig2", "--set", "scheme.surface=paper", "--set", "material.kappa=0.27",
      "--set", "punch.tan_theta=0.15", "--set", "motion.V=0.05"], ks(8, 16, (22, 29))),
    ("wedge", "fig5", "paper", ["--preset", "fig5", "--set", "scheme.surface=paper"],
     ks(8, 16, (22, 29))),
    ("wedge", "fig6", "paper", ["--preset", "fig6", "--set", "scheme.surface=paper"],
     ks(8, 16, (20, 27))),
    ("parabola", "fig7_heldout", "sbp",
     ["--preset", "fig7", "--set", "punch.b=0.6", "--set", "motion.a=0.1"], ks(8, 16, (48, 51))),
    ("parabola", "fig7_heldout", "paper",
     ["--preset", "fig7", "--set", "scheme.surface=paper", "--set", "punch.b=0.6",
      "--set", "motion.a=0.1"], ks(8, 16, (36, 41))),
    ("parabola", "cylinder_heldout", "sbp",
     ["--preset", "fig7", "--set", "punch.shape=sphere", "--set", "punch.radius=0.8"],
     ks(8, 16, (46, 47))),
    ("parabola", "cylinder_heldout", "paper",
     ["--preset", "fig7", "--set", "scheme.surface=paper", "--set", "punch.shape=sphere",
      "--set", "punch.radius=0.8"], ks(8, 16, (34, 39))),
    ("axisymmetric", "cone_heldout", "sbp",
     ["--preset", "indent_cone", "--set", "punch.tan_theta=0.3", "--set", "motion.V=0.02",
      "--set", "time.t_end=5"], ks(8, 16, 24)),
    ("axisymmetric", "sphere_heldout", "sbp",
     ["--preset", "indent_cone", "--set", "punch.shape=sphere", "--set", "punch.radius=1.5",
      "--set", "time.t_end=5"], ks(8, 16, 24)),
    ("friction", "fig2_friction_heldout", "sbp",
     ["--preset", "fig2", "--set", "contact=friction", "--set", "friction.mu=0.5"],
     ks(8, 16, (45, 46))),
    ("friction", "fig7_friction_heldout", "sbp",
     ["--preset", "fig7", "--set", "contact=friction", "--set", "friction.mu=0.5"],
     ks(8, 16, (44, 45))),
    ("sliding", "fig2_sliding_heldout", "sbp", ["--preset", "fig2", "--set", "motion.U=0.2"],
     ks(8, 16, (43, 44))),
]

IMPACT = [("impact", p, "sbp") for p in ("impact_wedge", "impact_cylinder", "impact_sphere",
                                         "slide_subrayleigh")]


def run(batch, args, precision):
    cmd = [batch, *args, "--set", f"scheme.precision={precision}", "--set", "scheme.threads=1",
           "--summary", "-", "--quiet"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def preset_dx(name):
    with open(f"resources/scenes/{name}.json") as f:
        return json.load(f)["grid"]["dx"]


BENCH_FAMILY = {"fig2": "wedge", "fig4": "wedge", "fig7": "parabola"}


def bench_points():
    """The earlier measurement (bench_accuracy, resources/bench/accuracy*.csv:
    the presets at dx = 1/n, t_end 1, courant 0.5, so 2 n steps), its excess
    |error_float - error_double| from the errors against the reference."""
    def read(name):
        with open(f"resources/bench/{name}") as f:
            return {(r["scene"], r["scheme"], int(r["n"])): float(r["alpha_error"])
                    for r in csv.DictReader(f)}
    d, s = read("accuracy.csv"), read("accuracy_float.csv")
    return [(BENCH_FAMILY[k[0]], k[1], "bench_" + k[0], 2 * k[2], abs(s[k] - d[k])) for k in d if k in s]


def fit(path):
    """q: least squares of log E on log n with an intercept per case, points
    below EPS / 10 left out, at least 1/2; C: the envelope of every point."""
    groups = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["family"] == "impact":
                continue
            groups.setdefault((r["family"], r["closure"]), []).append(
                (r["case"], int(r["steps"]), float(r["float_excess"])))
    for family, closure, case, n, e in bench_points():
        groups.setdefault((family, closure), []).append((case, n, e))
    for (family, closure), rows in groups.items():
        sxy = sxx = 0.0
        for case in {c for c, _, _ in rows}:
            pts = [(math.log(n), math.log(e)) for c, n, e in rows if c == case and e >= EPS / 10]
            if len(pts) < 2:
                continue
            mx = sum(x for x, _ in pts) / len(pts)
            my = sum(y for _, y in pts) / len(pts)
            sxy += sum((x - mx) * (y - my) for x, y in pts)
            sxx += sum((x - mx) ** 2 for x, _ in pts)
        q_fit = sxy / sxx
        q = round(max(q_fit, 0.5), 4)
        C = max(e / (EPS * n**q) for _, n, e in rows)
        C = math.ceil(C / 10 ** (math.floor(math.log10(C)) - 3)) * 10 ** (math.floor(math.log10(C)) - 3)
        n_max = max(n for _, n, _ in rows)
        print(f"{family} {closure}: q_fit {q_fit:.4f} q {q:.4f} C {C:.4g} (rounded up) n_max {n_max}")


def held_out(batch, out_path):
    fields = ["family", "case", "closure", "k", "target", "dx", "steps", "alpha_double",
              "alpha_float", "float_excess"]
    with open(out_path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(fields)
        for family, case, closure, args, k_list in HELD_OUT:
            for k in k_list:
                target = 1e-2 * 2.0 ** (-k / 8)
                a = args + ["--accuracy", repr(target)]
                d, s = run(batch, a, "double"), run(batch, a, "float")
                excess = abs(s["contact_speed"] - d["contact_speed"]) / abs(d["contact_speed"])
                w.writerow([family, case, closure, k, repr(target), d["dx"], d["steps"],
                            repr(d["contact_speed"]), repr(s["contact_speed"]), f"{excess:.3e}"])
                f.flush()
                print(family, case, closure, k, d["steps"], f"{excess:.3e}", flush=True)


def main():
    if sys.argv[1] == "--fit":
        fit(sys.argv[2])
        return
    if sys.argv[1] == "--held-out":
        held_out(sys.argv[2], sys.argv[3])
        return
    batch, out_path = sys.argv[1], sys.argv[2]
    fields = ["family", "case", "closure", "target", "cells", "dx", "steps", "alpha_double",
              "alpha_float", "float_excess"]
    with open(out_path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(fields)
        for family, case, closure, args, finest in CASES:
            for target in [t for t in TARGETS if t >= finest]:
                a = args + ["--accuracy", repr(target)]
                d, s = run(batch, a, "double"), run(batch, a, "float")
                cells = max(25, -(-0.1 // target))
                excess = abs(s["contact_speed"] - d["contact_speed"]) / abs(d["contact_speed"])
                w.writerow([family, case, closure, target, int(cells), d["dx"], d["steps"],
                            repr(d["contact_speed"]), repr(s["contact_speed"]), f"{excess:.3e}"])
                f.flush()
                print(family, case, closure, target, d["steps"], f"{excess:.3e}", flush=True)
        for family, case, closure in IMPACT:
            for k in (1, 2, 4):
                dx = preset_dx(case) / k
                a = ["--preset", case, "--set", f"grid.dx={dx!r}"]
                d, s = run(batch, a, "double"), run(batch, a, "float")
                excess = abs(s["contact_speed"] - d["contact_speed"]) / abs(d["contact_speed"])
                w.writerow([family, case, closure, "", "", d["dx"], d["steps"],
                            repr(d["contact_speed"]), repr(s["contact_speed"]), f"{excess:.3e}"])
                f.flush()
                print(family, case, closure, dx, d["steps"], f"{excess:.3e}", flush=True)


if __name__ == "__main__":
    main()
