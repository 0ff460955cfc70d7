#!/bin/bash
# A batch split over a Slurm job array (docs/batch.md): task K of M runs shard K/M and writes
# its own results file; merge them when the array is done:
#   sbatch --array=1-16 scripts/batch_slurm.sbatch results/chapter5/batch_convex.json out/convex
#   discoverage batch merge out/convex.*.jsonl --out out/convex.jsonl
#SBATCH --job-name=discoverage-batch
#SBATCH --cpus-per-task=4
#SBATCH --time=04:00:00
#SBATCH --output=discoverage-batch-%A_%a.log
set -euo pipefail
batch=${1:?usage: sbatch --array=1-M batch_slurm.sbatch BATCH.json OUT_PREFIX}
prefix=${2:?usage: sbatch --array=1-M batch_slurm.sbatch BATCH.json OUT_PREFIX}
parts=${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=1-M}
part=${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=1-M}
# A task the scheduler restarts continues its own file.
exec build/cli/discoverage batch "$batch" --out "$prefix.$part.jsonl" --shard "$part/$parts" \
    --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume
