#!/usr/bin/env bash
# Old and new builds side by side, interleaved: tests/bench/bench_throughput
# (plain C loop, kernel step by step, blocked kernel, run_scene step by step)
# and indentlab-batch's own summary rate (the path a user gets: the stepping
# rate of cell_updates_per_second in its summary), at 1000 x 500 and
# 4000 x 2000, 1 and 2 threads, double and float, fixed far boundary.
# One table of medians over the rounds, wall-clock cell updates per second.
# Meant for a quiet machine (it prints the load average); 2 rounds took
# 3 min 9 s on 2 cores with nothing else running, so the default 3 about 4.5.
#   scripts/bench_paths.sh OLD_BUILD NEW_BUILD [ROUNDS]
# OLD_BUILD, NEW_BUILD: build directories holding tests/bench/bench_throughput
# and app/indentlab-batch (e.g. a build of main before the change, and build).
set -euo pipefail
old=${1:?usage: bench_paths.sh OLD_BUILD NEW_BUILD [ROUNDS]}
new=${2:?usage: bench_paths.sh OLD_BUILD NEW_BUILD [ROUNDS]}
rounds=${3:-3}
for b in "$old" "$new"; do
  for exe in tests/bench/bench_throughput app/indentlab-batch; do
    [[ -x "$b/$exe" ]] || { echo "bench_paths.sh: no $b/$exe" >&2; exit 2; }
  done
done
raw=$(mktemp -d)
trap 'rm -rf "$raw"' EXIT
# grid: nx ny steps of bench_throughput; the batch scene: dx width depth t_end
# (dt = courant dx = 0.5 dx, so t_end / dt steps: 400 and 100).
grids=("1000 500 400 0.002 2 1 0.4" "4000 2000 60 0.001 4 2 0.05")
echo "bench_paths.sh: $rounds rounds, load average $(cut -d' ' -f1-3 /proc/loadavg) at the start"
for ((round = 1; round <= rounds; ++round)); do
  for g in "${grids[@]}"; do
    read -r nx ny steps dx width depth t_end <<<"$g"
    for threads in 1 2; do
      for side in old new; do
        dir=$old
        [[ $side == new ]] && dir=$new
        OMP_NUM_THREADS=$threads "$dir/tests/bench/bench_throughput" --nx "$nx" --ny "$ny" --steps "$steps" \
          --reps 1 --threads "$threads" --precision both >"$raw/bench_${side}_${nx}_${threads}_${round}.txt"
        for precision in double float; do
          OMP_NUM_THREADS=$threads "$dir/app/indentlab-batch" --preset fig2 --set grid.dx="$dx" \
            --set grid.width="$width" --set grid.depth="$depth" --set time.t_end="$t_end" \
            --set scheme.active_region=false --set output.snapshot_interval=0 \
            --set scheme.threads="$threads" --set scheme.precision="$precision" --quiet \
            --summary "$raw/batch_${side}_${nx}_${threads}_${precision}_${round}.json" >/dev/null
        done
      done
    done
  done
  echo "bench_paths.sh: round $round done, load average $(cut -d' ' -f1-3 /proc/loadavg)"
done
/usr/bin/python3 - "$raw" <<'EOF'
import glob, json, os, re, statistics, sys
raw = sys.argv[1]
names = ["plain C", "kernel", "blocked", "runner"]
cells = {}  # (nx, threads, precision, side) -> column -> [rates]
for path in glob.glob(os.path.join(raw, "bench_*.txt")):
    _, side, nx, threads, _ = os.path.basename(path)[:-4].split("_")
    far = None
    for line in open(path):
        s = line.strip()
        if s.startswith("fixed,") or s.startswith("absorbing,"):
            far = s.split(",")[0]
        m = re.match(r"(double|float)\s+wall\s+plain C", s)
        if far == "fixed" and m:
            row = cells.setdefault((int(nx), int(threads), m.group(1), side), {})
            for name in names:
                v = re.search(re.escape(name) + r" ([0-9.e+]+) \[", s)
                row.setdefault(name, []).append(float(v.group(1)))
        m = re.match(r"(double|float)\s+wall\s+ratios.*blocked: (\d+) steps per pass", s)
        if far == "fixed" and m:
            cells.setdefault((int(nx), int(threads), m.group(1), side), {})["T"] = m.group(2)
for path in glob.glob(os.path.join(raw, "batch_*.json")):
    _, side, nx, threads, precision, _ = os.path.basename(path)[:-5].split("_")
    rate = json.load(open(path))["cell_updates_per_second"]
    cells.setdefault((int(nx), int(threads), precision, side), {}).setdefault("batch", []).append(rate)
med = lambda xs: statistics.median(xs) if xs else float("nan")
trips = [float(m) for path in glob.glob(os.path.join(raw, "bench_*.txt"))
         for m in re.findall(r"cache-line round trip (\d+) ns", open(path).read())]
if trips:
    print(f"\ncache-line round trip between the two threads over the runs: {min(trips):.0f}-{max(trips):.0f} ns "
          f"(median {statistics.median(trips):.0f}; about 140 ns and 400-560 ns are the machine's two states, "
          f"docs/engineering/performance.md)")
print("\nwall-clock cell updates per second, medians over the rounds (fixed far boundary);")
print("runner: run_scene step by step (fields_every = 1); batch: indentlab-batch's summary rate (its own path)\n")
print("| grid | threads | precision | build | plain C | kernel | blocked (T) | runner | batch | batch / kernel |")
print("|---|---|---|---|---|---|---|---|---|---|")
for key in sorted(cells):
    nx, threads, precision, side = key
    if side != "old":
        continue
    for s in ("old", "new"):
        c = cells.get((nx, threads, precision, s), {})
        k, b = med(c.get("kernel", [])), med(c.get("batch", []))
        print(f"| {nx} x {nx // 2} | {threads} | {precision} | {s} | {med(c.get('plain C', [])):.3g} | {k:.3g} "
              f"| {med(c.get('blocked', [])):.3g} ({c.get('T', '?')}) | {med(c.get('runner', [])):.3g} "
              f"| {b:.3g} | {b / k:.2f} |")
EOF
echo "bench_paths.sh: load average $(cut -d' ' -f1-3 /proc/loadavg) at the end"
