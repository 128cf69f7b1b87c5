#!/bin/bash
# One shard of a sweep per array task. Submit with as many tasks as shards:
#   sbatch --array=1-N%K tools/slurm/sweep.sbatch SWEEP OUT
# Task I runs `romie sweep SWEEP --run --shard I/N` into OUT/shard-I (N is the array's size), its
# variants' cores from --cpus-per-task. A task that fails (a node lost, a time limit) is re-run by
# submitting the same task again (--array=I): variants already recorded there are not run twice.
# Once all have ended: romie merge OUT/shard-* --out OUT/merged (tools/slurm/submit-sweep.sh does both).
#SBATCH --job-name=romie-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
sweep=${1:?usage: sbatch --array=1-N tools/slurm/sweep.sbatch SWEEP OUT}
out=${2:?usage: sbatch --array=1-N tools/slurm/sweep.sbatch SWEEP OUT}
romie=${ROMIE:-build/tools/romie}
: "${SLURM_ARRAY_TASK_ID:?submit as a job array (sbatch --array=1-N)}"
shards=${SLURM_ARRAY_TASK_COUNT:?}
# a shard's variants fail or pass by the base scenario's expectations: the merge reports them, so
# the task itself ends well whenever its records were written (exit 1: an expectation failed)
code=0
"$romie" sweep "$sweep" --run --shard "$SLURM_ARRAY_TASK_ID/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out/shard-$SLURM_ARRAY_TASK_ID" || code=$?
[[ $code == 0 || $code == 1 ]] || exit "$code"
