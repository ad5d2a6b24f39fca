#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine (the programs' packages and
# the test tools: scripts/install-deps.sh --tests) and runs the whole test suite.
#   scripts/test.sh            all tests (about 10 minutes on 2 cores)
#   LABEL=quick scripts/test.sh  the quick subset
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --tests
scripts/build.sh -DINDENTLAB_WERROR="${WERROR:-OFF}" -DINDENTLAB_BUILD_TESTS=ON
# build/ctest-junit.xml: every test's status and output (.ci/check_skips.py reads the skips).
args=(--test-dir build --output-on-failure -j "$(nproc)" --timeout 900 --output-junit ctest-junit.xml)
[ -n "${LABEL:-}" ] && args+=(-L "$LABEL")
ctest "${args[@]}"
