#!/usr/bin/env bash
# Installs every Debian package the project needs to build and test (idempotent; run as root).
# clang-14 and libFuzzer build the fuzz targets (tools/fuzz.sh); OSMesa, EGL and libpng draw the
# frames (sim/render); pugixml writes JUnit; Boost.Geometry grids polygons; Slurm and munge run the
# sweep-as-a-job-array test on a local single-node Slurm (tools/slurm/local-slurm.sh).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkgconf
  libgeographiclib-dev liblemon-dev libglpk-dev nlohmann-json3-dev libcli11-dev libyaml-cpp-dev libeigen3-dev
  libbullet-dev liburdfdom-dev libtinyxml-dev libconsole-bridge-dev liboctomap-dev
  libgtest-dev libbenchmark-dev libssl-dev libpugixml-dev libboost-dev
  libosmesa6-dev libegl-dev libpng-dev
  clang-14 libfuzzer-14-dev
  slurm-wlm munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
