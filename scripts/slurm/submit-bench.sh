#!/usr/bin/env bash
# Submits a sharded bench and its merge (docs/cluster.md):
#   scripts/slurm/submit-bench.sh N PARTS_DIR OUT.json foresight BENCH ARGS... [-- SBATCH_OPTIONS...]
# prints the merge job's id. Extra sbatch options (partition, time...) go in
# $SBATCH_OPTIONS, e.g. SBATCH_OPTIONS="--partition=long --time=02:00:00".
set -euo pipefail
if [ $# -lt 5 ]; then
  echo "usage: $0 N PARTS_DIR OUT.json FORESIGHT BENCH ARGS..." >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
n=$1 parts=$2 out=$3
shift 3
foresight=$1
read -r -a extra <<< "${SBATCH_OPTIONS:-}"
array=$(sbatch --parsable "${extra[@]}" --array=1-"$n" "$here/bench-array.sbatch" "$parts" "$@")
sbatch --parsable "${extra[@]}" --dependency=afterok:"${array%%;*}" "$here/merge.sbatch" "$foresight" "$parts" "$out"
