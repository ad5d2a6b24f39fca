#!/usr/bin/env python3
"""Benchmark: indentlab.run() on the default scene (fig2 with its
snapshots) against indentlab-batch --output on the same scene, and the way
run() worked before its results came from memory (the run written to a
temporary run file, then read back whole with its snapshots), with the time
of each part. Interleaved batch / before / now, the order turned each round,
so that all three see the same machine load; prints medians of the wall
time and of the CPU time (user + system, all threads: the process's for
batch, the interpreter's over the call for run()), and the load average.
On a loaded machine, and under nice, the wall time is mostly waiting for a
core; the CPU time is the work. Not a test.

usage: PYTHONPATH=BUILD/python /usr/bin/python3 scripts/bench_python_run.py [BUILD] [--rounds N] [--preset NAME]
"""
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import indentlab
from indentlab import RunResult, _core

here = os.path.dirname(os.path.abspath(__file__))
args = sys.argv[1:]
build = next((a for a in args if not a.startswith("--") and os.path.isdir(a)), os.path.join(here, "..", "build"))
rounds = int(args[args.index("--rounds") + 1]) if "--rounds" in args else 9
preset = args[args.index("--preset") + 1] if "--preset" in args else "fig2"
batch_exe = os.path.join(build, "app", "indentlab-batch")
scene = indentlab.scene(preset)
text = json.dumps(scene)
work = tempfile.mkdtemp(prefix="indentlab_bench_python_run_")


def children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def batch(output):
    """indentlab-batch as a process: its wall and CPU time, and its own summary's wall time."""
    summary = os.path.join(work, "summary.json")
    command = [batch_exe, "--preset", preset, "--quiet", "--summary", summary]
    c0, t0 = children_cpu(), time.perf_counter()
    subprocess.run(command + (["--output", os.path.join(work, "batch.h5")] if output else []), check=True)
    wall, cpu = time.perf_counter() - t0, children_cpu() - c0
    return {"process": wall, "process CPU": cpu, "inside": json.load(open(summary))["wall_seconds"]}


def before():
    """run() without output as it was: a temporary file written and read back whole."""
    parts = {}
    c0, t0 = time.process_time(), time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="indentlab-run-", dir=work) as folder:
        path = os.path.join(folder, "run.h5")
        summary = json.loads(_core.run(text, path, None))
        t1 = time.perf_counter()
        result = RunResult(_core.read_run_file(path), path, summary)
        t2 = time.perf_counter()
        for name in result.snapshots:
            result.snapshots[name]
        t3 = time.perf_counter()
    t4, c4 = time.perf_counter(), time.process_time()
    parts.update({"run() total": t4 - t0, "run() CPU": c4 - c0, "solver + HDF5 write": t1 - t0, "inside (wall_seconds)": summary["wall_seconds"],
                  "read_run_file": t2 - t1, "snapshots read back": t3 - t2, "temporary folder removed": t4 - t3})
    return parts


def now():
    c0, t0 = time.process_time(), time.perf_counter()
    result = indentlab.run(scene)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return {"run() total": wall, "run() CPU": cpu, "inside (wall_seconds)": result.summary["wall_seconds"]}


kinds = {"batch --output": lambda: batch(True), "batch, no file": lambda: batch(False), "run() before": before,
         "run() now": now}
times = {k: [] for k in kinds}
load_before = os.getloadavg()
for name in kinds:  # one warm-up each: page cache, first-call costs
    kinds[name]()
for r in range(rounds):
    order = list(kinds)
    order = order[r % len(order):] + order[:r % len(order)]
    for name in order:
        times[name].append(kinds[name]())
load_after = os.getloadavg()


def median(name, part):
    return statistics.median(t[part] for t in times[name])


print(f"{preset}, {rounds} rounds interleaved, OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', '(unset)')}, "
      f"load average {load_before[0]:.2f} before, {load_after[0]:.2f} after (1 min)")
print("medians in ms:")
for name in kinds:
    for part in times[name][0]:
        lo, hi = min(t[part] for t in times[name]), max(t[part] for t in times[name])
        print(f"  {name:16s} {part:26s} {1e3 * median(name, part):8.2f}   (min {1e3 * lo:.2f}, max {1e3 * hi:.2f})")
for what, batch_part, run_part in (("wall", "process", "run() total"), ("CPU", "process CPU", "run() CPU")):
    reference = median("batch --output", batch_part)
    print(f"{what}: run() now / batch --output: {median('run() now', run_part) / reference:.3f}, "
          f"run() before / batch --output: {median('run() before', run_part) / reference:.3f}, "
          f"now / before: {median('run() now', run_part) / median('run() before', run_part):.3f}")
