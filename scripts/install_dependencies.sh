#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and tests with.
# One VTK only: ParaView's. Never install libvtk9-dev (its python3-vtk9 conflicts with python3-paraview).
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config
  paraview paraview-dev python3-paraview
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev qtxmlpatterns5-dev-tools
  libutfcpp-dev libdouble-conversion-dev mpi-default-dev
  libeigen3-dev libsuitesparse-dev libcgal-dev libgmp-dev libmpfr-dev libgmsh-dev gmsh
  libgtest-dev nlohmann-json3-dev libpython3-dev python3-matplotlib python3-numpy
  xvfb xauth
  clang libclang-rt-14-dev libomp-dev   # the MPS_HARDENING build: clang, libFuzzer, clang's OpenMP
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all ${#packages[@]} Debian packages are installed"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
