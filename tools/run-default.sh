#!/usr/bin/env bash
# The main job on the bundled default: run the ity-20-boulders mission (20 real Ity sites among
# boulders and equipment) headlessly and write its run directory out/ity-20-boulders/
# (metrics.json, events.jsonl, trajectory.csv, route.geojson, frames/ drawn with OSMesa,
# report.html, summary.md); the metrics are printed too.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
./build/tools/romie run scenarios/ity-20-boulders.yaml --out out/ity-20-boulders
