#!/usr/bin/env bash
# The input readers under libFuzzer (clang-14, ASan + UBSan): builds the targets of tests/fuzz into
# build-san/ (the sanitizer build tools/run-sanitized.sh shares), seeds each corpus from the
# bundled files, and runs every target for SECONDS (default 30; two at a time). Exits 1 on a
# finding: a crash, a leak, a sanitizer report, an exception that is not an InputError, or an
# input slower than 10 s; its input is kept as build-san/findings/TARGET-*.
# Usage: tools/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
bash tools/install-deps.sh
targets=(fuzz_sites fuzz_world fuzz_scenario fuzz_urdf fuzz_robot_params fuzz_polygon fuzz_sweep)
CC=clang-14 CXX=clang++-14 cmake -S . -B build-san -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROMIE_FUZZ=ON >/dev/null
cmake --build build-san -j2 --target "${targets[@]}"
seed() {  # seed TARGET FILE...: copy the bundled files into the target's corpus
  local dir=build-san/corpus/$1; shift
  mkdir -p "$dir"
  cp "$@" "$dir"/
}
seed fuzz_sites data/ity/ity_20.csv data/ity/ity_50.csv scenarios/*.csv tests/fuzz/seeds/sites.geojson tests/fuzz/seeds/sites_ids.csv
seed fuzz_world worlds/*.yaml
seed fuzz_scenario tests/fuzz/seeds/scenario.yaml tests/fuzz/seeds/scenario_geo.yaml
seed fuzz_urdf robot/romie.urdf
seed fuzz_robot_params robot/romie.yaml
seed fuzz_polygon scenarios/*.geojson tests/fuzz/seeds/keep_outs.geojson
seed fuzz_sweep tests/fuzz/seeds/sweep.yaml scenarios/*.sweep.yaml
mkdir -p build-san/findings
run() {
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build-san/tests/fuzz/$1" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="build-san/findings/$1-" "build-san/corpus/$1" >"build-san/$1.log" 2>&1
}
failed=0 passed=0 found=0
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  pids=()
  for t in "${targets[@]:i:2}"; do run "$t" & pids+=("$!:$t"); done
  for p in "${pids[@]}"; do
    if wait "${p%%:*}"; then
      echo "${p#*:}: no finding in ${seconds} s ($(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-san/${p#*:}.log" | grep -o '[0-9]*$') runs)"
      passed=$((passed + 1))
    else
      echo "${p#*:}: FINDING (build-san/${p#*:}.log, build-san/findings/)"; tail -30 "build-san/${p#*:}.log"; failed=1
      found=$((found + 1))
    fi
  done
done
echo "fuzz: $passed passed, $found failed"
exit $failed
