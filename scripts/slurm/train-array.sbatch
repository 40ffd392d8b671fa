#!/usr/bin/env bash
# follow-train, one start destination per array task (docs/cluster.md).
#   sbatch --array=1-S scripts/slurm/train-array.sbatch PARTS_DIR "START1 START2 ..." foresight follow-train ARGS...
# Task i trains the i-th start: `ARGS... --start START_i -o PARTS_DIR/START_i.fsq`;
# ARGS must not hold --start or -o. The starts are the tables' names
# (`foresight follow-train ... --json` lists them under "tables").
#SBATCH --job-name=foresight-train
#SBATCH --cpus-per-task=1
#SBATCH --output=foresight-train-%A_%a.log
set -euo pipefail
if [ $# -lt 3 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=1-S $0 PARTS_DIR \"START...\" foresight follow-train ARGS..." >&2
  exit 2
fi
parts=$1
read -r -a starts <<< "$2"
shift 2
i=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN))
start=${starts[$i]:?array task $SLURM_ARRAY_TASK_ID has no start (${#starts[@]} given)}
mkdir -p "$parts"
exec "$@" --quiet --threads "${SLURM_CPUS_PER_TASK:-1}" --start "$start" -o "$parts/$start.fsq"
