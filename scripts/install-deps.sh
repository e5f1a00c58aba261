#!/usr/bin/env bash
# Installs every Debian 12 package JointMesh needs to build, test and run its examples.
# Idempotent and non-interactive; works as root or through sudo.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build git pkg-config clang-format
  # readelf, for the install-layout test (SONAME, RUNPATH, NEEDED)
  binutils
  # solver
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev googletest libgtest-dev
  # the volume mesher (JOINTMESH_WITH_VOLUME): TetGen 1.5's library
  libtet1.5-dev
  # ParaView 5.11 SDK with its bundled VTK 9.2, and its Python
  paraview paraview-dev python3-paraview
  # gmsh, to read the written .msh back in the tests
  python3-gmsh
  # what find_package(ParaView COMPONENTS ...) needs beyond paraview-dev
  qtbase5-dev qttools5-dev libqt5svg5-dev libopenmpi-dev openmpi-bin libdouble-conversion-dev liblz4-dev
  liblzma-dev libutfcpp-dev libexpat1-dev libpng-dev libjpeg-dev libtiff-dev zlib1g-dev
  libfreetype-dev libxml2-dev libglew-dev libgl2ps-dev libjsoncpp-dev
  # the plugin's help pages: xmlpatterns (proxy XML to HTML) and qhelpgenerator (HTML to .qch)
  qtxmlpatterns5-dev-tools qttools5-dev-tools
  # fuzzing (scripts/fuzz.sh): clang 14 with libFuzzer, ASan and UBSan
  clang libfuzzer-14-dev libclang-rt-14-dev libomp-dev
  # headless GUI test and pictures
  xvfb xauth imagemagick x11-apps
  # bench/mpi_conforming_bench.py: peak RSS of every MPI rank (/usr/bin/time)
  time
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

run() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
echo "install-deps: installing ${missing[*]}"
run apt-get update -q
run env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
