#!/usr/bin/env python3
"""Contact speed of the default scheme on the subsonic cases of
tests/data/alpha_rt.csv (relation (19)), through indentlab-batch.

The resolution comes from the geometric contact size X0 = V t_end / tan(theta)
(what a user knows before the run, not the answer): dx = X0 / 40, with
clamped far boundaries just far enough that no reflection returns before t_end.

usage: alpha_table.py [path/to/indentlab-batch] [--scheme sbp|paper] [--cells 40]
"""
import csv
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
batch = next((a for a in sys.argv[1:] if not a.startswith("--") and os.path.exists(a)),
             os.path.join(here, "..", "build", "app", "indentlab-batch"))
scheme = sys.argv[sys.argv.index("--scheme") + 1] if "--scheme" in sys.argv else "sbp"
cells = float(sys.argv[sys.argv.index("--cells") + 1]) if "--cells" in sys.argv else 40.0
rows = list(csv.DictReader(open(os.path.join(here, "..", "tests", "data", "alpha_rt.csv"))))
print(f"{'kappa':>8} {'V/c1':>9} {'dx':>9} {'alpha':>10} {'(19)':>10} {'error':>10} {'wall [s]':>9}")
worst = 0.0
for r in rows:
    if r["regime"] != "subsonic":
        continue
    kappa, tan, V = float(r["kappa"]), float(r["tan_theta"]), float(r["V_over_c1"])
    t_end = 1.0
    X0 = V * t_end / tan
    dx = X0 / cells
    args = [batch, "--preset", "fig2", "--quiet", "--summary", "-",
            "--set", f"material.kappa={kappa}", "--set", f"punch.tan_theta={tan}",
            "--set", f"motion.V={V}", "--set", f"grid.dx={dx:.6g}",
            "--set", f"scheme.surface={scheme}", "--set", "boundary.far=fixed",
            "--set", f"grid.depth={0.55 * t_end + 0.05}",
            "--set", f"grid.width={max(X0, 0.5 * (t_end + X0)) + 0.1}",
            "--set", "output.snapshot_interval=0"]
    s = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    ref = s["contact_speed_reference"]
    err = (s["contact_speed"] - ref) / ref
    worst = max(worst, abs(err))
    print(f"{kappa:8.6f} {V:9.7f} {dx:9.6f} {s['contact_speed']:10.6f} {ref:10.6f} {err:+10.2e} {s['wall_seconds']:9.3f}")
print(f"worst relative error {worst:.2e}")
