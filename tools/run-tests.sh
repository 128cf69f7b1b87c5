#!/usr/bin/env bash
# Installs, builds and runs the whole test suite (ctest, 2 jobs).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
cd build && ctest -j2 --output-on-failure
