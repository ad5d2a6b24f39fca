#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine (the programs' packages and
# the test tools: scripts/install-deps.sh --tests) and runs the whole test suite.
#   scripts/test.sh            all tests (about 10 minutes on 2 cores)
#   LABEL=quick scripts/test.sh  the quick subset
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --tests
scripts/build.sh -DINDENTLAB_WERROR="${WERROR:-OFF}" -DINDENTLAB_BUILD_TESTS=ON
args=(--test-dir build --output-on-failure -j "$(nproc)" --timeout 900)
[ -n "${LABEL:-}" ] && args+=(-L "$LABEL")
ctest "${args[@]}"
