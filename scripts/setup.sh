#!/usr/bin/env bash
# Installs what granular needs from Debian (as root, or with sudo), then
# configures and builds it in Release into build/ (or $GRANULAR_BUILD_DIR).
# Safe to run again: installs only what is missing, rebuilds incrementally.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANULAR_BUILD_DIR:-$here/build}
jobs=${GRANULAR_JOBS:-$(nproc)}

packages=(
  g++ cmake ninja-build git pkg-config
  libdeal.ii-dev          # brings Trilinos, p4est, PETSc, MPI, HDF5-MPI, SUNDIALS
  libsundials-dev libhdf5-openmpi-dev openmpi-bin
  libeigen3-dev catch2 libfftw3-dev voro++-dev
  python3 python3-matplotlib   # PNG plots of every scene's key figures
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
fi
cmake --build "$build" -j "$jobs" >&2
echo "$build"
