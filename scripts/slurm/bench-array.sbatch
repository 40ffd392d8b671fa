#!/usr/bin/env bash
# One shard of a foresight bench per array task (docs/cluster.md).
#   sbatch --array=1-N scripts/slurm/bench-array.sbatch PARTS_DIR foresight find-bench ARGS...
# Task K of the array (K = 1..N, whatever the array's first index) runs
# `ARGS... --shard K/N -o PARTS_DIR/part-K.json`; ARGS must not hold --shard or -o.
#SBATCH --job-name=foresight-shard
#SBATCH --cpus-per-task=1
#SBATCH --output=foresight-shard-%A_%a.log
set -euo pipefail
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=1-N $0 PARTS_DIR foresight BENCH ARGS..." >&2
  exit 2
fi
parts=$1
shift
n=$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))
k=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1))
mkdir -p "$parts"
exec "$@" --quiet --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$n" -o "$parts/part-$k.json"
