#!/usr/bin/env bash
# POMCP against the HMM-based search (docs/finding.md, "POMCP"): regenerates
# the "POMCP baseline" section of docs/results.md. One command:
#
#   scripts/reproduce-pomcp.sh
#
# Per environment (data/find1, find2, find3) and per POMCP budget (simulations
# per decision): `foresight find-bench --methods greedy,one-step,limited,full,pomcp`
# with the environment's calibrated time limit (docs/results/finding/<env>-bench.json),
# seed SEED, paired, with each method's mean wall time per decision
# (--time-decisions: machine dependent, so these JSONs differ run to run in
# that field only). Larger budgets cost more per decision, so they run fewer
# episodes (RUNS_<budget>); the other methods run on the same episodes, so
# every comparison is paired. Then the markdown
# (scripts/results_pomcp_to_markdown.py) from every <env>-pomcp-<budget>.json in
# RESULTS_DIR, so a partial rerun (ENVS=find2 BUDGETS=100000, say) refreshes
# its rows and keeps the others. Every number in the section comes from those
# JSON files.
#
# Environment:
#   BUILD_DIR   build directory with the foresight binary (default: <repo>/build)
#   SEED        evaluation seed (default: 1)
#   BUDGETS     simulations per decision (default: "100 1000 10000 100000")
#   RUNS_100 RUNS_1000 RUNS_10000 RUNS_100000   episodes per budget (default 500, 500, 100, 20)
#   ENVS        default: "find1 find2 find3"; BIG_ENVS: where the largest budget runs (default: ENVS)
#   THREADS     worker threads (default: nproc; the results do not depend on it)
#   RESULTS_DIR default <repo>/docs/results/pomcp; OUTPUT default <repo>/docs/results.md;
#   BENCHMARKS_OUTPUT default <repo>/docs/benchmarks.md (its "POMCP budget that matches full" section)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
seed="${SEED:-1}"
budgets="${BUDGETS:-100 1000 10000 100000}"
envs="${ENVS:-find1 find2 find3}"
big_envs="${BIG_ENVS:-$envs}"
threads="${THREADS:-$(nproc)}"
results="${RESULTS_DIR:-$root/docs/results/pomcp}"
output="${OUTPUT:-$root/docs/results.md}"

log() { echo "reproduce-pomcp: $*" >&2; }
invocation="scripts/reproduce-pomcp.sh"
# ENVS, BUDGETS and BIG_ENVS only choose which rows this run refreshes, so they are left out.
for v in SEED RUNS_100 RUNS_1000 RUNS_10000 RUNS_100000; do
  if [ -n "${!v:-}" ]; then invocation="$v=$(printf '%q' "${!v}") $invocation"; fi
done

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "$build_dir" "$root" reproduce-pomcp)"
mkdir -p "$results"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
runs_for() {
  case "$1" in
    100) echo "${RUNS_100:-500}" ;;
    1000) echo "${RUNS_1000:-500}" ;;
    10000) echo "${RUNS_10000:-100}" ;;
    100000) echo "${RUNS_100000:-20}" ;;
    *) echo 100 ;;
  esac
}

for env in $envs; do
  fsm="$work/$env.fsm"
  "$foresight" compile "$root/data/$env/scenario.yaml" -o "$fsm" --quiet
  limit="$("$PYTHON" -c "import json,sys; print(json.load(open(sys.argv[1]))['time_limit_s'])" \
    "$root/docs/results/finding/$env-bench.json")"
  largest="$(echo $budgets | tr ' ' '\n' | sort -n | tail -1)"
  for budget in $budgets; do
    if [ "$budget" = "$largest" ] && ! echo " $big_envs " | grep -q " $env "; then continue; fi
    runs="$(runs_for "$budget")"
    log "$env: pomcp $budget simulations per decision, $runs episodes (time limit $limit s)"
    "$foresight" find-bench "$fsm" --name "$env" --runs "$runs" --seed "$seed" --time-limit "$limit" \
      --threads "$threads" --methods greedy,one-step,limited,full,pomcp --pomcp-simulations "$budget" \
      --time-decisions --json -q > "$work/out.json"
    mv "$work/out.json" "$results/$env-pomcp-$budget.json"
  done
done
# The table and the plot cover every result in the directory (this run's and earlier ones).
files=()
for f in "$results"/*-pomcp-*.json; do [ -e "$f" ] && files+=("$f"); done
log "plot"
mkdir -p "$root/docs/images"
"$foresight" find-plot --compute "${files[@]}" -o "$root/docs/images/pomcp_compute.svg" --quiet \
  --caption "POMCP points labelled by simulations per decision; the other methods from the run with the most episodes; seed $seed, calibrated time limits"
"$PYTHON" "$root/scripts/results_pomcp_to_markdown.py" --output "$output" --invocation "$invocation" \
  --benchmarks-output "${BENCHMARKS_OUTPUT:-$root/docs/benchmarks.md}" "${files[@]}"
log "wrote $output"
