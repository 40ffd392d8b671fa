#!/usr/bin/env bash
# Merges the parts of a train-array.sbatch job into one Q-table file:
#   sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/merge-policies.sbatch FORESIGHT PARTS_DIR POLICY.fsq
#SBATCH --job-name=foresight-merge-policies
#SBATCH --cpus-per-task=1
#SBATCH --output=foresight-merge-policies-%j.log
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: sbatch --dependency=afterok:JOB $0 FORESIGHT PARTS_DIR POLICY.fsq" >&2
  exit 2
fi
exec "$1" merge-policies "$2"/*.fsq -o "$3"
