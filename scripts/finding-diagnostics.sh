#!/usr/bin/env bash
# Diagnostics behind docs/finding-analysis.md: builds scripts/finding_diagnostics.cpp
# (the finding_diagnostics target; it links only the runtime), compiles the find1-3
# scenarios with the foresight binary of that tree, and prints markdown tables.
#
#   scripts/finding-diagnostics.sh            # RUNS=1000 SEED=1 ENVS="find1 find2 find3"
#
# Environment: BUILD_DIR (default <repo>/build), RUNS (paired episodes, default 1000),
# SEED (master seed, default 1 = the seed of docs/results.md, so episode k is the same
# episode as there), ENVS. Time limits are the calibrated ones read from
# docs/results/finding/<env>-bench.json. Nothing in the library is changed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
runs="${RUNS:-1000}"
seed="${SEED:-1}"
envs="${ENVS:-find1 find2 find3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# The program is a target of the build (tools/CMakeLists.txt), so CI compiles it.
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "$build_dir" "$root" finding-diagnostics)"
echo "finding-diagnostics: building finding_diagnostics in $build_dir" >&2
cmake --build "$build_dir" -j"$(nproc)" --target finding_diagnostics >&2
diagnostics="$build_dir/tools/finding_diagnostics"
echo "# finding diagnostics: RUNS=$runs SEED=$seed ENVS=\"$envs\" (scripts/finding-diagnostics.sh)"
for env in $envs; do
  "$foresight" compile "$root/data/$env/scenario.yaml" -o "$work/$env.fsm" >/dev/null 2>&1
  limit="$("$PYTHON" -c "import json,sys; print(json.load(open(sys.argv[1]))['time_limit_s'])" "$root/docs/results/finding/$env-bench.json")"
  "$diagnostics" "$env" "$work/$env.fsm" "$limit" "$runs" "$seed"
done
