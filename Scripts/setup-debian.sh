#!/usr/bin/env bash
# Installs the Debian 12 packages MeshSeg needs to build, test and run
# (ParaView 5.11 with its VTK 9.2, Eigen, GoogleTest, Google Benchmark, Xvfb,
# Valgrind, Qt 5 for the plugin's GUI part, pybind11 and pip's tools for the
# numpy-only module meshseg_core).
# Uses sudo when not run as root. Does nothing when all are installed.
set -euo pipefail

packages=(
  cmake ninja-build g++ git
  paraview paraview-dev python3-paraview python3-numpy python3-mpi4py mpi-default-bin
  libeigen3-dev libgtest-dev libbenchmark-dev
  # meshseg_core (Python/) and its pip install from a checkout:
  pybind11-dev python3-pybind11 python3-pip python3-setuptools python3-build python3-venv
  xvfb xauth libgl1-mesa-dri libglx-mesa0 libqt5svg5 valgrind
  # paraview-dev's CMake files look for these without depending on them:
  libavcodec-dev libavformat-dev libavutil-dev libswresample-dev libswscale-dev
  libdouble-conversion-dev libegl-dev libgles-dev libglx-dev libopengl-dev libgl-dev
  libglu1-mesa-dev libglew-dev libexpat1-dev libfontconfig-dev libfreetype-dev libjpeg-dev
  libjsoncpp-dev liblz4-dev liblzma-dev mpi-default-dev libpng-dev libpython3-dev libtiff-dev
  libutfcpp-dev libx11-dev libxt-dev zlib1g-dev
  # The plugin's GUI part (abort button): Qt 5, and what the CMake files of
  # ParaView's pqComponents look for without depending on it:
  qtbase5-dev qttools5-dev libqt5opengl5-dev libxml2-dev libhdf5-dev libnetcdf-dev libboost-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ "${#missing[@]}" -eq 0 ]; then
  echo "setup-debian: all ${#packages[@]} packages are installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
echo "setup-debian: installing ${#missing[@]} packages: ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
