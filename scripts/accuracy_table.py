#!/usr/bin/env python3
"""Error reached against accuracy asked (docs/sweeps.md).

Runs indentlab-sweep with "accuracy" on cases that no test and no
calibration of the rule uses (kappa, tan(theta), b, a below), and prints per
accuracy the worst relative error of alpha against (19) (subsonic wedge),
alpha0 (supersonic wedge) and (P) (accelerated parabola).

usage: accuracy_table.py [path/to/indentlab-sweep] [--accuracies 0.01,0.003,0.001]
                         [--jobs 2] [--t-end 1.0] [--out DIR]
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
args = sys.argv[1:]


def opt(name, default):
    return args[args.index(name) + 1] if name in args else default


exe = next((a for a in args if not a.startswith("--") and os.path.exists(a) and os.access(a, os.X_OK)),
           os.path.join(here, "..", "build", "app", "indentlab-sweep"))
accuracies = [float(a) for a in opt("--accuracies", "0.01,0.003,0.001").split(",")]
jobs = opt("--jobs", "2")
t_end = float(opt("--t-end", "1.0"))
out = opt("--out", None) or tempfile.mkdtemp(prefix="indentlab_accuracy_")
os.makedirs(out, exist_ok=True)

# Unseen cases: the rule's constant came from kappa = 0.25, 0.3, 1/3 at
# tan(theta) = 0.1; the tests use kappa = 0.27, tan(theta) = 0.15.
wedges = [(0.2, 0.07), (0.38, 0.2), (0.45, 0.3)]
ratios = [0.2, 0.3, 0.4, 1.15, 1.5]  # V / tan(theta)
parabolas = [(0.22, 0.3, 0.03), (0.4, 0.6, 0.08)]  # kappa, b, a


def run(spec, name):
    d = os.path.join(out, name)
    path = os.path.join(out, name + ".json")
    json.dump(spec, open(path, "w"), indent=1)
    t0 = time.time()
    subprocess.run([exe, path, "--out", d, "--jobs", jobs, "--quiet"], check=False)
    wall = time.time() - t0
    return list(csv.DictReader(open(os.path.join(d, "results.csv")))), wall


print(f"t_end = {t_end}; cases: wedges (kappa, tan) = {wedges} at V/tan = {ratios}; parabolas (kappa, b, a) = {parabolas}")
print(f"{'asked':>8} {'cases':>5} {'(19) worst':>11} {'alpha0 worst':>13} {'(P) worst':>10} {'transonic':>9} "
      f"{'max case [s]':>12} {'sweep [s]':>9}")
for acc in accuracies:
    rows_all, wall_all = [], 0.0
    for kappa, tan in wedges:
        spec = {"base": {"preset": "fig2"},
                "set": {"material.kappa": kappa, "punch.tan_theta": tan, "time.t_end": t_end,
                        "output.snapshot_interval": 0},
                "axes": {"motion.V": [r * tan for r in ratios]}, "accuracy": acc}
        rows, wall = run(spec, f"wedge_k{kappa}_t{tan}_a{acc}")
        rows_all += [dict(r, kind="wedge") for r in rows]
        wall_all += wall
    for kappa, b, a in parabolas:
        spec = {"base": {"preset": "fig7"},
                "set": {"material.kappa": kappa, "punch.b": b, "time.t_end": t_end, "output.snapshot_interval": 0},
                "axes": {"motion.a": [a, 2 * a]}, "accuracy": acc}
        rows, wall = run(spec, f"parabola_k{kappa}_b{b}_a{acc}")
        rows_all += [dict(r, kind="parabola") for r in rows]
        wall_all += wall
    worst = {"(19)": 0.0, "alpha0": 0.0, "(P)": 0.0}
    transonic = 0
    for r in rows_all:
        if r["status"] != "ok":
            print("  not ok:", r)
            continue
        if not r["contact_speed_error"]:
            transonic += 1
            continue
        e = abs(float(r["contact_speed_error"]))
        ref = float(r["contact_speed_reference"])
        key = "(P)" if r["kind"] == "parabola" else ("alpha0" if ref >= 1.0 else "(19)")
        worst[key] = max(worst[key], e)
    maxcase = max(float(r["wall_seconds"]) for r in rows_all)
    print(f"{acc:8.0e} {len(rows_all):5d} {worst['(19)']:11.2e} {worst['alpha0']:13.2e} {worst['(P)']:10.2e} "
          f"{transonic:9d} {maxcase:12.2f} {wall_all:9.1f}", flush=True)
print(f"tables in {out}")
