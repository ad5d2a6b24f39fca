#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine and runs IndentLab's main
# job on the default scene (the paper's Fig. 2).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
exec build/app/indentlab-batch --preset fig2 --output out/fig2.h5 --summary - "$@"
