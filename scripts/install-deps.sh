#!/usr/bin/env bash
# Installs the Debian 12 packages PolycubeLayout needs to build, test and run.
#
# Why an explicit list: Debian's paraview-dev depends on almost none of the -dev packages that
# ParaView's CMake config (ParaView-config.cmake -> VTK-config.cmake) looks for. The list below is the
# -dev part of `apt-cache depends libvtk9-dev` (which the VTK modules ParaView 5.11 was built with need)
# without the conflicting VTK 9.1 packages, plus Qt5 (ParaView's Qt modules), the algorithm libraries
# and the test tools. Idempotent: does nothing when every package is already installed.
set -euo pipefail

packages=(
  # build tools
  cmake ninja-build g++ gcc pkg-config libgtest-dev ccache
  # ParaView 5.11 SDK (its own VTK 9.2) and its Python
  paraview paraview-dev python3-paraview python3-numpy
  # what ParaView's/VTK's CMake config find_package()s
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libdouble-conversion-dev libexpat1-dev
  libfreetype6-dev libgdal-dev libgl-dev libgl2ps-dev libglew-dev libglu1-mesa-dev libhdf5-mpi-dev
  libjpeg-dev libjsoncpp-dev liblz4-dev liblzma-dev libnetcdf-cxx-legacy-dev libnetcdf-dev libpng-dev
  libproj-dev libpython3-dev libtbb-dev libtheora-dev libtiff-dev libutfcpp-dev libx11-dev libxft-dev
  libxml2-dev libxss-dev libxt-dev mpi-default-dev zlib1g-dev
  # Qt5 (ParaView's Qt-based modules are in its CMake config)
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev libqt5opengl5-dev qtxmlpatterns5-dev-tools
  # the algorithm layer
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libtet1.5-dev libboost-dev
  # libFuzzer harnesses (scripts/fuzz.sh): clang and its sanitizer/fuzzer runtimes
  clang-14 libclang-rt-14-dev
  # headless rendering and image checks
  xvfb xauth
  # the reference solvers' virtual environment (scripts/setup-venv.sh)
  python3-venv python3-pip
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q '^install ok installed$' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${#missing[@]} Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
