#!/usr/bin/env bash
# Installs every Debian package the project needs to build and test (idempotent; run as root).
set -euo pipefail
packages=(
  build-essential cmake ninja-build git pkg-config python3
  libeigen3-dev libgeographiclib-dev liblemon-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libbullet-dev liburdfdom-dev liboctomap-dev libosmesa6-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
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
