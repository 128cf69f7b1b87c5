#!/usr/bin/env bash
# Installs the dependencies (as root) and builds everything into build/ (Release, 2 jobs).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j2
