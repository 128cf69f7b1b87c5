#!/usr/bin/env bash
# ctest label `slurm`: a local single-node Slurm (tools/slurm/local-slurm.sh) runs a 20-variant
# sweep as a 4-task job array; the merge of its shards must give, row for row, the table that
# `romie sweep --run` gives in one process. Where Slurm cannot start (not root, no slurm-wlm) it
# says so and exits 77, which ctest reports as skipped; .ci/run installs Slurm, so it runs there.
#   sweep_array_test.sh ROMIE SOURCE_DIR
set -euo pipefail
romie=$(realpath "$1")
src=$(realpath "$2")
sweep=$src/scenarios/blocked-seeds.sweep.yaml
for p in munged slurmctld slurmd sbatch; do
  command -v "$p" >/dev/null || { echo "SKIPPED: $p is not installed (apt-get install slurm-wlm munge)"; exit 77; }
done
[[ $(id -u) == 0 ]] || { echo "SKIPPED: a local Slurm runs its daemons as root, and this is not root"; exit 77; }
work=$(mktemp -d)
state=$work/slurm
cleanup() { bash "$src/tools/slurm/local-slurm.sh" stop "$state"; rm -rf "$work"; }
trap cleanup EXIT
if ! bash "$src/tools/slurm/local-slurm.sh" start "$state"; then
  echo "SKIPPED: the local Slurm did not start (its logs are above)"
  exit 77
fi
export SLURM_CONF=$state/slurm.conf

# one process, two jobs at once
"$romie" sweep "$sweep" --run --jobs 2 --out "$work/one" > "$work/one.txt"
grep -q "^20 passed, 0 failed$" "$work/one.txt" || { cat "$work/one.txt"; echo "FAIL: the one-process sweep did not pass 20 variants"; exit 1; }

# the array: 4 tasks of 5 variants, then the merge once all have ended
cd "$work"
ROMIE=$romie bash "$src/tools/slurm/submit-sweep.sh" "$sweep" "$work/array" 4 --wait
for k in 1 2 3 4; do
  n=$(find "$work/array/shard-$k" -name metrics.json | wc -l)
  [[ $n == 5 ]] || { echo "FAIL: array task $k ran $n variants, not 5"; cat "$work"/array/slurm-*_"$k".out; exit 1; }
done
cat "$work"/array/slurm-merge-*.out
grep -q "^20 passed, 0 failed$" "$work"/array/slurm-merge-*.out || { echo "FAIL: the merge did not report 20 passed"; exit 1; }
for table in sweep.csv sweep-stats.csv; do
  if ! diff "$work/one/$table" "$work/array/merged/$table"; then
    echo "FAIL: $table of the array differs from the one-process sweep's"
    exit 1
  fi
done
rows=$(($(wc -l < "$work/array/merged/sweep.csv") - 1))
[[ $rows == 20 ]] || { echo "FAIL: the merged sweep.csv has $rows rows, not 20"; exit 1; }

# a task submitted again skips what it already recorded
again=$("$romie" sweep "$sweep" --run --shard 2/4 --jobs 2 --out "$work/array/shard-2")
grep -q "5 variants already had their record" <<< "$again" || { echo "$again"; echo "FAIL: a re-submitted task ran its variants again"; exit 1; }
echo "PASS: the 4-task Slurm array's merged tables equal the one-process sweep's, row for row ($rows variants)"
