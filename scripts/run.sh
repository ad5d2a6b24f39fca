#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine (only what the programs need
# to build and run: scripts/install-deps.sh; the tests are not built) and runs IndentLab's main
# job on the default scene (the paper's Fig. 2): the visualiser when a display
# is available, otherwise the headless runner (summary on stdout, the run in
# out/fig2.h5 and its frames in out/frames/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh -DINDENTLAB_BUILD_TESTS=OFF
if [ -x build/app/indentlab ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
  exec build/app/indentlab --preset fig2 "$@"
fi
echo "run: no display; running the headless runner on fig2 (the GUI: build/app/indentlab)" >&2
mkdir -p out
exec build/app/indentlab-batch --preset fig2 --output out/fig2.h5 --frames out/frames --field sigma_yy --every 10 --summary - "$@"
