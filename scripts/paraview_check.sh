#!/usr/bin/env bash
# CI's last step: ParaView opens a run's XDMF sidecar and sees the
# time steps, points and arrays as written (tests/paraview/check_xdmf.py),
# in a run whose chunks take the snapshot compressor's stored-plane and
# zero-run-block paths.
#
# Debian's python3-paraview conflicts with python3-vtk9 and so takes
# libvtk9-dev with it: apt REMOVES both. Run this only after everything that
# builds against VTK is done (CI: at the very end). When it installed
# python3-paraview itself, it runs scripts/install-deps.sh --replace-paraview
# afterwards, which removes python3-paraview again and reinstalls libvtk9-dev.
#
#   bash scripts/paraview_check.sh [BUILD_DIR]        (default build/)
#   PARAVIEW_ROOT=DIR bash scripts/paraview_check.sh  use paraview and
#       python3-paraview unpacked into DIR (dpkg -x) instead of installing
#       them: nothing is removed
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The run file first, while the build's VTK libraries are certainly there.
# 101 x 101 (planes of 10 201 bytes, above the compressor's 8192) until
# t = 2.5: the early snapshots mostly zero (deflated whole), from t = 1.5
# planes 0 and 1 random between zero runs (the zero-run block), then random
# whole (stored blocks); check_xdmf.py fails unless both paths are taken.
"$build/app/indentlab-batch" --preset fig2 --set grid.dx=0.02 --set boundary.layer_cells=10 \
  --set time.t_end=2.5 --set output.snapshot_interval=0.25 --output "$work/run.h5" --quiet

if [ -n "${PARAVIEW_ROOT:-}" ]; then
  export LD_LIBRARY_PATH="$PARAVIEW_ROOT/usr/lib/x86_64-linux-gnu${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  export PYTHONPATH="$PARAVIEW_ROOT/usr/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
  pvpython="$PARAVIEW_ROOT/usr/bin/pvpython"
else
  if ! dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q "install ok installed"; then
    SUDO=""
    [ "$(id -u)" -ne 0 ] && SUDO="sudo"
    echo "paraview: installing python3-paraview (removes python3-vtk9 and libvtk9-dev;" \
         "scripts/install-deps.sh brings libvtk9-dev back)"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq python3-paraview >/dev/null
  fi
  pvpython=pvpython
  installed_here=1
fi
status=0
env -u DISPLAY "$pvpython" --force-offscreen-rendering tests/paraview/check_xdmf.py "$work/run.h5" || status=$?
# Leave the machine as it was found: put libvtk9-dev back (install-deps
# removes python3-paraview in the same apt transaction).
if [ -n "${installed_here:-}" ]; then
  bash scripts/install-deps.sh --tests --replace-paraview
fi
exit "$status"
