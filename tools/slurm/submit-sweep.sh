#!/usr/bin/env bash
# Submits a sweep as a Slurm job array of TASKS shards (at most AT_ONCE running) and a merge job
# that runs once every task has ended (afterany: a failed task shows in the merge as variants
# not run). Prints the two job ids. With --wait, waits for the merge and exits with its code.
#   tools/slurm/submit-sweep.sh SWEEP OUT TASKS [AT_ONCE] [--wait]
# Needs the results folder OUT on a filesystem every node sees (or copy each OUT/shard-I back
# before the merge); ROMIE names the romie to run (default build/tools/romie).
set -euo pipefail
sweep=${1:?usage: submit-sweep.sh SWEEP OUT TASKS [AT_ONCE] [--wait]}
out=${2:?}
tasks=${3:?}
at_once=${4:-$tasks}
wait=()
[[ ${5:-${4:-}} == --wait ]] && wait=(--wait)
[[ $at_once == --wait ]] && at_once=$tasks
here=$(dirname "$0")
romie=${ROMIE:-build/tools/romie}
mkdir -p "$out"
array=$(sbatch --parsable --array="1-$tasks%$at_once" --output="$out/slurm-%A_%a.out" --export=ALL,ROMIE="$romie" "$here/sweep.sbatch" "$sweep" "$out")
merge=$(sbatch --parsable "${wait[@]}" --dependency="afterany:$array" --output="$out/slurm-merge-%j.out" \
  --wrap "\"$romie\" merge $out/shard-* --out \"$out/merged\" --junit \"$out/merged/junit.xml\"")
echo "array $array merge $merge"
