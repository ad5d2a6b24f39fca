#!/usr/bin/env bash
# Installs IndentLab's build and test dependencies from Debian 12's packages.
# libvtk9-dev (with python3-vtk9) conflicts with python3-paraview, which the
# last step of CI (scripts/paraview_check.sh) installs, removing them. apt
# does not resolve that conflict by itself ("pkgProblemResolver::Resolve
# generated breaks"), so when python3-paraview is present this script asks
# for its removal in the same transaction ("python3-paraview-"): a machine
# that ran CI before heals itself.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libhdf5-dev zlib1g-dev hdf5-tools nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libvtk9-dev qt6-base-dev libqt6opengl6-dev qt6-qpa-plugins fonts-dejavu-core
  libosmesa6-dev libegl-dev libgl-dev libgl1-mesa-dri
  xvfb xauth python3 python3-h5py python3-numpy python3-matplotlib
  clang libclang-rt-14-dev clang-format
  ffmpeg
  slurmctld slurmd slurm-client munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
removals=()
if dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q "install ok installed"; then
  removals+=(python3-paraview-)
  echo "install-deps: removing python3-paraview (it conflicts with python3-vtk9)"
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" "${removals[@]}" >/dev/null
