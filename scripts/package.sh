#!/usr/bin/env bash
# Sets up, builds (build/, Release) and makes the Debian package
# build/indentlab_<version>_<arch>.deb with CPack (cmake/Package.cmake).
# Install it with: sudo apt install ./build/indentlab_*.deb
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh "$@"
(cd build && cpack -G DEB)
ls build/indentlab_*.deb
