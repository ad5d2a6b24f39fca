#!/usr/bin/env bash
# Installs IndentLab's dependencies from Debian 12's packages (with sudo when
# not root), in two groups:
#
#   scripts/install-deps.sh          what the programs need to build and run
#                                    (scripts/run.sh, scripts/package.sh)
#   scripts/install-deps.sh --tests  that and the test and CI tools
#                                    (scripts/test.sh, .ci/run)
#
# It installs what is missing and removes nothing without saying so (apt runs
# with --no-remove, so any other conflict stops it instead). One
# conflict needs a removal: libvtk9-dev pulls in python3-vtk9, which conflicts
# with python3-paraview (apt removes the one to install the other and does not
# resolve it by itself: "pkgProblemResolver::Resolve generated breaks"). When
# python3-paraview is installed and libvtk9-dev is not, this script asks
# before removing python3-paraview (on a terminal) or refuses with what to do;
# --replace-paraview (or INDENTLAB_REPLACE_PARAVIEW=1; CI and
# scripts/paraview_check.sh) removes it in the same transaction, saying so.
set -euo pipefail

# What the programs need to build and run.
build_run=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libhdf5-dev libdeflate-dev nlohmann-json3-dev
  # The visualiser and the offscreen renderer (frames, figures, regime maps).
  libvtk9-dev qt6-base-dev libqt6opengl6-dev qt6-qpa-plugins fonts-dejavu-core
  libosmesa6-dev libegl-dev libgl-dev libgl1-mesa-dri
  # --video's films; h5dump and h5ls for reading a run file by hand.
  ffmpeg hdf5-tools
  # The Python module: its build and the arrays and tables it returns.
  python3 python3-dev pybind11-dev python3-numpy python3-pandas
)
# What the tests and CI need in addition.
tests_ci=(
  libgtest-dev libgmock-dev
  # zlib's inflate, the independent reader of the snapshot chunks (tests/test_snapshot_codec.cpp).
  zlib1g-dev
  xvfb xauth
  python3-h5py python3-matplotlib python3-scipy
  python3-pytest jupyter-notebook python3-nbconvert python3-ipykernel
  clang libclang-rt-14-dev libomp-14-dev clang-format
  slurmctld slurmd slurm-client munge
)

packages=("${build_run[@]}")
replace_paraview=${INDENTLAB_REPLACE_PARAVIEW:-0}
for arg in "$@"; do
  case "$arg" in
    --tests) packages+=("${tests_ci[@]}") ;;
    --replace-paraview) replace_paraview=1 ;;
    *) echo "install-deps: unknown option '$arg' (allowed: --tests, --replace-paraview)" >&2; exit 2 ;;
  esac
done

# The packages of both lists (and python3-paraview) that are installed, in one query.
present=$(dpkg-query -W -f='${Package} ${Status}\n' "${build_run[@]}" "${tests_ci[@]}" python3-paraview 2>/dev/null |
  awk '$2 == "install" && $3 == "ok" && $4 == "installed" {print $1}' || true)
installed() { grep -qx -- "$1" <<<"$present"; }
missing=()
for p in "${packages[@]}"; do
  installed "$p" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi

removals=()
if installed python3-paraview && ! installed libvtk9-dev; then
  conflict="python3-paraview is installed and conflicts with python3-vtk9, which libvtk9-dev (the
visualiser's and renderer's build) needs: installing it removes python3-paraview"
  if [ "$replace_paraview" != 1 ] && [ -t 0 ]; then
    printf 'install-deps: %s.\nRemove python3-paraview now? [y/N] ' "$conflict"
    read -r answer
    case "$answer" in y | Y | yes) replace_paraview=1 ;; esac
  fi
  if [ "$replace_paraview" != 1 ]; then
    cat >&2 <<EOF
install-deps: $conflict.
Nothing was installed or removed. To proceed, either
  - remove it yourself (sudo apt-get remove python3-paraview) and rerun, or
  - rerun with --replace-paraview (INDENTLAB_REPLACE_PARAVIEW=1 for run.sh and
    test.sh) to let this script remove it.
EOF
    exit 1
  fi
  removals+=(python3-paraview-)
  echo "install-deps: removing python3-paraview (it conflicts with python3-vtk9, which libvtk9-dev needs)"
fi
apt_args=(-y -qq)
[ ${#removals[@]} -eq 0 ] && apt_args+=(--no-remove)
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install "${apt_args[@]}" "${missing[@]}" "${removals[@]}" >/dev/null
