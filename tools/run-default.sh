#!/usr/bin/env bash
# The main job on the bundled default: plan the 100 real Ity sites with the default solver and
# print the route (JSON on stdout; the route also goes to out/ity_100.geojson and .csv).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
mkdir -p out
./build/tools/romie plan data/ity/ity_100.csv --out out/ity_100.csv >/dev/null
./build/tools/romie plan data/ity/ity_100.csv --out out/ity_100.geojson
