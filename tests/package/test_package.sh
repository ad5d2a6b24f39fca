#!/usr/bin/env bash
# The Debian package (label package): built with CPack from the build tree,
# its control fields, Depends and contents checked with dpkg-deb, its Depends
# resolved by apt (simulated), then unpacked (dpkg -x) and the installed
# indentlab-batch run from there, from another directory, with
# LD_LIBRARY_PATH unset and no source or build tree in reach; the installed
# README's links checked in the installed tree; last, installed with dpkg -i
# in a clean root (clean_root.sh) and the README's sweep command and the
# Python module run there.
#   tests/package/test_package.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "package: $*" >&2; exit 1; }

(cd "$build" && cpack -G DEB -B "$work/pkg") > "$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack failed"; }
debs=("$work"/pkg/indentlab_*.deb)
[ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || fail "expected one indentlab_*.deb, got: ${debs[*]}"
deb=${debs[0]}
echo "package: built $(basename "$deb") ($(du -k "$deb" | cut -f1) kB)"

[ "$(dpkg-deb -f "$deb" Package)" = indentlab ] || fail "Package is not indentlab"
[ "$(dpkg-deb -f "$deb" Architecture)" = "$(dpkg --print-architecture)" ] || fail "wrong Architecture"
depends=$(dpkg-deb -f "$deb" Depends)
echo "package: Depends: $depends"
# From dpkg-shlibdeps (the libraries the binaries link) and the hand-listed runtime ones.
want=(libc6 libstdc++6 libhdf5 libdeflate0 libosmesa6 libvtk9 libgl1-mesa-dri qt6-qpa-plugins fonts-dejavu-core)
gui=0
[ -x "$build/app/indentlab" ] && gui=1 && want+=(libqt6widgets6)
for d in "${want[@]}"; do
  grep -q "\b$d" <<<"$depends" || fail "Depends lacks $d"
done
# Every Depends is installable here (apt's resolver, simulated: nothing is installed).
apt-get install -s "$deb" > "$work/apt.log" 2>&1 || { cat "$work/apt.log"; fail "apt cannot resolve the Depends"; }

contents=$(dpkg-deb -c "$deb" | awk '{print $6}')
files=(./usr/bin/indentlab-batch ./usr/bin/indentlab-sweep ./usr/share/indentlab/scenes/fig2.json
       ./usr/share/indentlab/scenes/fig7.json ./usr/share/indentlab/sweeps/wedge_three_regimes.json
       ./usr/share/doc/indentlab/README.md
       ./usr/share/doc/indentlab/docs/paper_figures.md ./usr/share/doc/indentlab/copyright
       ./usr/share/doc/indentlab/CITATION.cff)
# The renderer plugin indentlab-batch opens for frames and figures (docs/engineering/reliability.md, "Memory caps").
[ -d "$build/ui/render" ] && files+=(./usr/lib/indentlab/libindentlab-render.so)
[ $gui -eq 1 ] && files+=(./usr/bin/indentlab ./usr/share/applications/indentlab.desktop
                          ./usr/share/icons/hicolor/scalable/apps/indentlab.svg)
for f in "${files[@]}"; do
  grep -qx -- "$f" <<<"$contents" || fail "the package lacks $f"
done
# Every sweep spec of resources/sweeps (the README's sweep commands use them).
for f in "$src"/resources/sweeps/*.json; do
  grep -qx -- "./usr/share/indentlab/sweeps/$(basename "$f")" <<<"$contents" || fail "the package lacks the sweep spec $(basename "$f")"
done
# The Python module for the system Python, when the build has it.
python_module=0
grep -q '^INDENTLAB_BUILD_PYTHON:BOOL=ON' "$build/CMakeCache.txt" && python_module=1
if [ $python_module -eq 1 ]; then
  for f in __init__.py _core.pyi; do
    grep -qx -- "./usr/lib/python3/dist-packages/indentlab/$f" <<<"$contents" || fail "the package lacks indentlab/$f"
  done
  grep -q '^\./usr/lib/python3/dist-packages/indentlab/_core\..*\.so$' <<<"$contents" || fail "the package lacks indentlab's _core extension"
  for d in python3-numpy python3-pandas; do
    grep -q "\b$d" <<<"$depends" || fail "Depends lacks $d (the Python module)"
  done
fi
# The notebooks of examples/ and their README.
notebooks=()
for f in "$src"/examples/*.ipynb "$src"/examples/README.md; do
  [[ $f == *.ipynb ]] && notebooks+=("$(basename "$f")")
  grep -qx -- "./usr/share/doc/indentlab/examples/$(basename "$f")" <<<"$contents" || fail "the package lacks the example $(basename "$f")"
done
outside=$(grep -v '^\./$' <<<"$contents" | grep -v '^\./usr/' || true)
[ -z "$outside" ] || fail "files outside /usr: $outside"

root="$work/root"
dpkg -x "$deb" "$root"
# The installed README and docs: every relative link of README.md and of
# examples/README.md, and every image of every page, resolves in the
# installed tree (the docs' other links may name source files, which the
# package does not carry).
python3 - "$root/usr/share/doc/indentlab" <<'PY' || fail "links of the installed documentation do not resolve"
import glob, os, re, sys
doc = sys.argv[1]
readme = os.path.join(doc, "README.md")
examples = os.path.join(doc, "examples", "README.md")
bad = []
pages = [readme, examples] + glob.glob(os.path.join(doc, "docs", "**", "*.md"), recursive=True)
for page in pages:
    text = open(page, encoding="utf-8").read()
    for image, target in re.findall(r"(!?)\[[^\]]*\]\(([^)\s]+)\)", text):
        if re.match(r"[a-z]+:", target) or (page not in (readme, examples) and not image):
            continue
        path = target.partition("#")[0]
        if path and not os.path.exists(os.path.normpath(os.path.join(os.path.dirname(page), path))):
            bad.append(f"{os.path.relpath(page, doc)}: {target}")
for b in bad:
    print("package: not installed:", b)
if bad:
    sys.exit(1)
n = sum(len(re.findall(r"!\[", open(p, encoding="utf-8").read())) for p in pages)
print(f"package: the installed documentation's links resolve ({len(pages)} pages, {n} images)")
PY
if [ $gui -eq 1 ]; then
  exec_line=$(grep '^Exec=' "$root/usr/share/applications/indentlab.desktop" | cut -d= -f2 | cut -d' ' -f1)
  [ -x "$root/usr/bin/$exec_line" ] || fail "the desktop entry runs '$exec_line', not installed"
  icon=$(grep '^Icon=' "$root/usr/share/applications/indentlab.desktop" | cut -d= -f2)
  [ -f "$root/usr/share/icons/hicolor/scalable/apps/$icon.svg" ] || fail "the desktop entry's icon '$icon' is not installed"
fi
# No path of the build or the sources in what the installed program needs.
mkdir -p "$work/elsewhere"
cd "$work/elsewhere"
env -u LD_LIBRARY_PATH "$root/usr/bin/indentlab-batch" --preset fig2 --summary - --quiet > summary.json \
  || fail "the installed indentlab-batch --preset fig2 failed"
python3 - summary.json <<'PY' || fail "the installed run's summary is wrong"
import json, sys
s = json.load(open(sys.argv[1]))
ref = s["contact_speed_reference"]
assert s["complete"] is True, s
assert abs(ref - 0.1883912) < 1e-6, ref   # (19), docs/method.md section 4.1
# the preset's default grid d/100 (accuracy first): +0.067 % measured
assert abs(s["contact_speed"] - ref) / ref < 0.001, s["contact_speed"]
print("package: installed indentlab-batch --preset fig2: alpha/c1 = %.5f, (19) %.7f" % (s["contact_speed"], ref))
PY
# The installed binary draws offscreen (OSMesa/EGL) as the built one does
# (when the build has the renderer, i.e. found VTK).
if [ -d "$build/ui/render" ]; then
  env -u LD_LIBRARY_PATH -u DISPLAY "$root/usr/bin/indentlab-batch" --preset fig4 --paper-figure fig --quiet \
    || fail "the installed indentlab-batch --paper-figure failed"
  [ -s fig/fig4.png ] && [ -s fig/fig4.csv ] || fail "no figure from the installed binary"
fi
# indentlab-sweep links no VTK either: it opens the same plugin for its regime
# map only, after the cases (docs/engineering/reliability.md, "Memory caps"), and draws
# it from the installed tree.
if [ -d "$build/ui/render" ]; then
  ! readelf -d "$root/usr/bin/indentlab-sweep" | grep -q 'NEEDED.*libvtk' || fail "indentlab-sweep links VTK"
  cat > spec.json <<'JSON'
{"name": "two", "base": {"preset": "fig2"}, "set": {"grid.dx": 0.02, "output.snapshot_interval": 0},
 "axes": {"motion.V": [0.02, 0.03]}}
JSON
  env -u LD_LIBRARY_PATH -u DISPLAY "$root/usr/bin/indentlab-sweep" spec.json --out sweep --quiet \
    || fail "the installed indentlab-sweep failed"
  [ -s sweep/regime_map.png ] && [ -s sweep/regime_map.svg ] || fail "no regime map from the installed indentlab-sweep"
fi
if [ $gui -eq 1 ]; then
  env -u LD_LIBRARY_PATH "$root/usr/bin/indentlab" --help > /dev/null || fail "the installed indentlab --help failed"
fi

# Installed with dpkg -i in a clean root (clean_root.sh: the system's packages,
# no source or build tree): the README's sweep command, with the installed
# program and sweep specs, gives the build tree's results; the system Python
# imports the module from /usr/lib/python3/dist-packages and runs a scene.
readme_sweep=$(grep -m1 -E '^    build/app/indentlab-sweep resources/sweeps/[a-z_]+\.json --out [a-z_]+$' "$src/README.md" || true)
[ -n "$readme_sweep" ] || fail "README.md has no sweep command of the form build/app/indentlab-sweep resources/sweeps/SPEC.json --out DIR"
read -r _ spec _ out <<<"$readme_sweep"
installed_sweep="indentlab-sweep /usr/share/indentlab/sweeps/$(basename "$spec") --out $out"
renderer=0
[ -d "$build/ui/render" ] && renderer=1
cat > "$work/in_root.sh" <<SH
set -euo pipefail
echo "package: in the clean root: \$(command -v indentlab-sweep), $installed_sweep"
$installed_sweep --quiet
[ -s $out/results.csv ] || { echo "no $out/results.csv"; exit 1; }
if [ $renderer -eq 1 ]; then [ -s $out/regime_map.png ] || { echo "no $out/regime_map.png"; exit 1; }; fi
mkdir -p /tmp/out && cp $out/results.csv /tmp/out/
if [ $python_module -eq 1 ]; then
  indentlab-batch --preset fig2 --set grid.dx=0.04 --set boundary.layer_cells=10 --set output.snapshot_interval=0 \\
    --summary /tmp/batch_summary.json --quiet
  python3 /tmp/python_check.py
  # The notebooks as installed, executed as Jupyter does (nbconvert, the python3 kernel).
  for nb in ${notebooks[*]}; do
    python3 -m nbconvert --to notebook --execute --ExecutePreprocessor.kernel_name=python3 \\
      --ExecutePreprocessor.timeout=300 --output-dir /tmp/notebooks /usr/share/doc/indentlab/examples/\$nb \\
      > /tmp/nbconvert.log 2>&1 || { cat /tmp/nbconvert.log; echo "the installed \$nb failed"; exit 1; }
    echo "package: in the clean root: /usr/share/doc/indentlab/examples/\$nb executed"
  done
fi
SH
cat > "$work/python_check.py" <<'PY'
import json
import indentlab
# The system Python's own package directory, not a build tree.
assert indentlab.__file__ == "/usr/lib/python3/dist-packages/indentlab/__init__.py", indentlab.__file__
assert "fig2" in indentlab.presets(), indentlab.presets()
# A value with a unit: 120 m/s in steel (c1 = 5900 m/s, docs/units.md) is 120/5900 c1.
s = indentlab.scene("fig2", {"units.material": "steel", "motion.V": "120m/s"})
assert abs(s["motion"]["V"] - 120 / 5900) < 1e-15, s["motion"]["V"]
r = indentlab.run(indentlab.scene("fig2", {"grid.dx": 0.04, "boundary.layer_cells": 10, "output.snapshot_interval": 0}))
ref = r.summary["contact_speed_reference"]
assert r.summary["complete"] is True, r.summary
assert abs(ref - 0.1883912) < 1e-6, ref  # (19), docs/method.md section 4.1
# The same scene through the installed indentlab-batch: the same contact speed and steps.
batch = json.load(open("/tmp/batch_summary.json"))
for key in ("contact_speed", "steps", "complete"):
    assert r.summary[key] == batch[key], (key, r.summary[key], batch[key])
print("package: in the clean root: import indentlab from %s, fig2 at dx = 0.04: alpha/c1 = %.4f as"
      " indentlab-batch's, (19) %.7f" % (indentlab.__file__, r.summary["contact_speed"], ref))
PY
"$build/app/indentlab-sweep" "$src/$spec" --out "$work/$out-build" --quiet || fail "the build tree's $spec failed"
status=0
CLEAN_ROOT_OUT="$work/from_root" bash "$here/clean_root.sh" "$deb" "$work/in_root.sh" "$work/python_check.py" || status=$?
[ $status -eq 77 ] && { echo "package: the clean-root install skipped (needs root and overlayfs)"; exit 77; }
[ $status -eq 0 ] || fail "the clean-root install and run failed"
# Every column but the wall time, row for row.
strip_wall() { python3 -c 'import csv,sys
rows=list(csv.reader(open(sys.argv[1]))); i=rows[0].index("wall_seconds")
[print(",".join(r[:i]+r[i+1:])) for r in rows]' "$1"; }
diff <(strip_wall "$work/$out-build/results.csv") <(strip_wall "$work/from_root/results.csv") \
  || fail "the installed $installed_sweep differs from the build tree's"
echo "package: the installed sweep's $(($(wc -l < "$work/from_root/results.csv") - 1)) cases equal the build tree's"
echo "package: ok"
