#!/usr/bin/env bash
# Long unattended soak of indentlab-batch and indentlab-sweep
# (docs/engineering/reliability.md): random scenes, random SIGKILL/SIGTERM/SIGINT,
# a nearly full disk (a 3 MiB tmpfs in the test's own mount namespace when
# run as root, else the faultfs LD_PRELOAD shim). Half the time on the batch
# runner, half on the sweep (killed and resumed). Prints the figures.
#   scripts/soak.sh [SECONDS]        (default 1800; needs the build in build/)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-1800}"
exe=build/tests/reliability/test_soak
[ -x "$exe" ] || { echo "soak.sh: build first (cmake --build build)" >&2; exit 2; }
INDENTLAB_SOAK_SECONDS="$seconds" exec nice -n 19 "$exe"
