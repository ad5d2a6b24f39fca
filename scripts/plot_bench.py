#!/usr/bin/env python3
"""Plot run time against error from bench_accuracy's CSV.

usage: plot_bench.py bench_accuracy.csv out.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
scenes = sorted({r["scene"] for r in rows})
fig, axes = plt.subplots(2, len(scenes), figsize=(4.2 * len(scenes), 7), squeeze=False)
styles = {"paper": ("tab:red", "o"), "sbp": ("tab:blue", "s")}
for col, scene in enumerate(scenes):
    for row, (key, label) in enumerate([("alpha_error", "contact-speed error"), ("stress_error", "stress error on [0.25X, 0.75X]")]):
        ax = axes[row][col]
        drawn = False
        for scheme, (colour, marker) in styles.items():
            pts = [(float(r["wall_seconds"]), float(r[key]), int(r["n"])) for r in rows
                   if r["scene"] == scene and r["scheme"] == scheme and r[key] not in ("nan", "")]
            pts = [p for p in pts if p[1] == p[1] and p[1] > 0]
            if not pts:
                continue
            drawn = True
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], marker=marker, color=colour, label=scheme)
            for t, e, n in pts:
                ax.annotate(f"d/{n}", (t, e), fontsize=7, xytext=(3, 3), textcoords="offset points")
        if not drawn:
            ax.set_title(f"{scene}: {label}", fontsize=10)
            ax.text(0.5, 0.5, "no reference stress\n(supersonic: alpha = alpha0 only)", ha="center",
                    va="center", transform=ax.transAxes)
            ax.set_axis_off()
            continue
        if key == "alpha_error":
            ax.axhline(1e-3, color="grey", lw=0.8, ls="--")
        ax.set_title(f"{scene}: {label}", fontsize=10)
        ax.set_xlabel("wall time [s], one core")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
print("wrote", sys.argv[2])
