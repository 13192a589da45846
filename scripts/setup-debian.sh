#!/usr/bin/env bash
# Installs every Debian 12 package Opal needs to build, test and run. Safe to run again; asks
# nothing. Run as root (or it re-runs itself with sudo).
#   bash scripts/setup-debian.sh          what the build and the tests need
#   bash scripts/setup-debian.sh --fuzz   and clang with libFuzzer, for scripts/fuzz.sh
set -euo pipefail

packages=(
  cmake ninja-build g++ pkgconf dpkg-dev
  qt6-base-dev libqt6opengl6-dev qt6-qpa-plugins
  libopenmesh-dev libcgal-dev libeigen3-dev libglm-dev
  libopenimageio-dev libopencolorio-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri
)

if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang libclang-rt-14-dev)
fi

if [ "$(id -u)" -ne 0 ]; then
  exec sudo --preserve-env=DEBIAN_FRONTEND bash "$0" "$@"
fi

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-debian: all ${#packages[@]} packages are installed"
  exit 0
fi
echo "setup-debian: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
