#!/usr/bin/env bash
# Merges the parts of a bench-array.sbatch job; submit it to run after the array:
#   sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/merge.sbatch FORESIGHT PARTS_DIR OUT.json
# `foresight merge` refuses (exit 2, one line) a missing or mismatched part.
#SBATCH --job-name=foresight-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=foresight-merge-%j.log
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: sbatch --dependency=afterok:JOB $0 FORESIGHT PARTS_DIR OUT.json" >&2
  exit 2
fi
exec "$1" merge "$2"/part-*.json -o "$3"
