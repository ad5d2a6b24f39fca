#!/usr/bin/env python3
"""Benchmark: a 40-case V sweep of the wedge (kappa 0.3,
tan(theta) 0.1) over the three regimes at accuracy 0.001, run by
indentlab-sweep (--jobs = cores, cases single-threaded) against the same
cases one by one through indentlab-batch --accuracy 0.001 (each run using
every core). Interleaved sweep / batch / sweep so that both see the same
machine load; prints wall times and cases/s. Not a test.

usage: bench_sweep.py [BUILD_DIR] [--jobs N] [--out DIR]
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
build = next((a for a in args if not a.startswith("--") and os.path.isdir(a)), os.path.join(here, "..", "build"))
jobs = args[args.index("--jobs") + 1] if "--jobs" in args else str(os.cpu_count() or 1)
out = args[args.index("--out") + 1] if "--out" in args else tempfile.mkdtemp(prefix="indentlab_bench_sweep_")
os.makedirs(out, exist_ok=True)
sweep_exe = os.path.join(build, "app", "indentlab-sweep")
batch_exe = os.path.join(build, "app", "indentlab-batch")

n = 40
Vs = [round(0.02 + (0.15 - 0.02) * k / (n - 1), 6) for k in range(n)]  # alpha0 0.2 .. 1.5
spec = {"name": "bench-40", "base": {"preset": "fig2"},
        "set": {"material.kappa": 0.3, "punch.tan_theta": 0.1, "output.snapshot_interval": 0},
        "axes": {"motion.V": Vs}, "accuracy": 0.001}
spec_path = os.path.join(out, "bench.json")
json.dump(spec, open(spec_path, "w"), indent=1)


def sweep(tag):
    d = os.path.join(out, "sweep_" + tag)
    t0 = time.time()
    subprocess.run([sweep_exe, spec_path, "--out", d, "--jobs", jobs, "--quiet"], check=True)
    wall = time.time() - t0
    rows = list(csv.DictReader(open(os.path.join(d, "results.csv"))))
    return wall, rows


def batch():
    t0 = time.time()
    speeds = []
    for V in Vs:
        r = subprocess.run([batch_exe, "--preset", "fig2", "--quiet", "--summary", "-", "--accuracy", "0.001",
                            "--set", "material.kappa=0.3", "--set", "punch.tan_theta=0.1",
                            "--set", f"motion.V={V}", "--set", "output.snapshot_interval=0"],
                           check=True, capture_output=True, text=True)
        speeds.append(json.loads(r.stdout)["contact_speed"])
    return time.time() - t0, speeds


w1, rows = sweep("a")
wb, speeds = batch()
w2, _ = sweep("b")
regimes = {}
for r in rows:
    regimes[r["regime"]] = regimes.get(r["regime"], 0) + 1
same = max(abs(float(r["contact_speed"]) - s) / s for r, s in zip(rows, speeds))
print(f"{n} cases, regimes {regimes}, accuracy 0.001, --jobs {jobs}, load average {os.getloadavg()[0]:.1f}")
print(f"indentlab-sweep (run 1):        {w1:8.2f} s  {n / w1:6.2f} cases/s")
print(f"indentlab-batch one by one:     {wb:8.2f} s  {n / wb:6.2f} cases/s")
print(f"indentlab-sweep (run 2):        {w2:8.2f} s  {n / w2:6.2f} cases/s")
print(f"speed-up of the sweep: {wb / w1:.2f}x / {wb / w2:.2f}x; largest relative difference of alpha between "
      f"the two ways: {same:.1e}")
worst = max((abs(float(r["contact_speed_error"])) for r in rows if r["contact_speed_error"]), default=0)
print(f"worst |error| against (19)/alpha0 in the sweep: {worst:.2e}")
