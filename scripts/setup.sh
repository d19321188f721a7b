#!/usr/bin/env bash
# Installs hexdom's build and test dependencies from Debian's packages (Debian 12 "bookworm").
# Idempotent: when every package is already installed it only checks, and returns in well under a second.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libtet1.5-dev libeigen3-dev libcli11-dev libvtk9-dev
  nlohmann-json3-dev libtbb-dev libgtest-dev
  libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-modeling-data-dev libocct-foundation-dev
  nettle-dev pybind11-dev python3-dev python3-pytest snakemake libcgns-dev cgns-convert
  python3-meshio xvfb python3-numpy python3-gmsh python3-jsonschema
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
