#!/usr/bin/env bash
# Diagnostics behind docs/finding-analysis.md: compiles scripts/finding_diagnostics.cpp
# against an existing build tree (only libforesight_runtime.a and Eigen), compiles the
# find1-3 scenarios with the foresight binary of that tree, and prints markdown tables.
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
g++ -O2 -std=c++17 -pthread -I "$root/runtime/include" -I "$root/runtime/src" -I /usr/include/eigen3 \
  "$root/scripts/finding_diagnostics.cpp" "$build_dir/runtime/libforesight_runtime.a" -o "$work/finding_diagnostics"
echo "# finding diagnostics: RUNS=$runs SEED=$seed ENVS=\"$envs\" (scripts/finding-diagnostics.sh)"
for env in $envs; do
  "$build_dir/tools/foresight" compile "$root/data/$env/scenario.yaml" -o "$work/$env.fsm" >/dev/null 2>&1
  limit="$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['time_limit_s'])" "$root/docs/results/finding/$env-bench.json")"
  "$work/finding_diagnostics" "$env" "$work/$env.fsm" "$limit" "$runs" "$seed"
done
