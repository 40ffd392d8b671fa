#!/usr/bin/env bash
# Reproduces the people-finding results of the dissertation's chapter 6
# (Fig. 21/22, Table 4) on data/find1, find2, find3 and regenerates the
# chapter-6 section of docs/results.md. One command:
#
#   scripts/reproduce-finding.sh
#
# Per environment: compile the scenario; calibrate the switch-to-greedy time
# limit (`foresight find-calibrate`, its own seed); run the paired evaluation
# with that limit (`foresight find-bench`, 5000 runs) and, beside it, the
# readings of one-step (greedy and one-step with --one-step-move /
# --one-step-target variants, same runs and limit); then draw the bars
# (`foresight find-plot`), a Fig. 20-style picture (`foresight render
# --belief`) and format everything (scripts/results_finding_to_markdown.py).
# Every number in the section comes from the JSON files written here.
#
# Environment:
#   BUILD_DIR   build directory with the foresight binary (default: <repo>/build;
#               configured as Release and built when the binary is missing)
#   RUNS        paired episodes per environment (default: 5000, as the dissertation)
#   SEED        master seed of the evaluation (default: 1)
#   CAL_RUNS    episodes per method and candidate limit in the calibration (default: 1000)
#   CAL_SEED    master seed of the calibration (default: 2; differs from SEED so the
#               limit is not fitted to the evaluated episodes)
#   CANDIDATES  candidate limits in seconds (default: 30,60,90,120,180,240,300,420,600)
#   THREADS     worker threads (default: nproc; the results do not depend on it)
#   ENVS        environments (default: "find1 find2 find3")
#   RESULTS_DIR where the JSON files go (default: <repo>/docs/results/finding)
#   OUTPUT      markdown file (default: <repo>/docs/results.md; only the chapter-6 section is replaced)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
runs="${RUNS:-5000}"
seed="${SEED:-1}"
cal_runs="${CAL_RUNS:-1000}"
cal_seed="${CAL_SEED:-2}"
candidates="${CANDIDATES:-30,60,90,120,180,240,300,420,600}"
threads="${THREADS:-$(nproc)}"
envs="${ENVS:-find1 find2 find3}"
results="${RESULTS_DIR:-$root/docs/results/finding}"
output="${OUTPUT:-$root/docs/results.md}"
images="$root/docs/images"

log() { echo "reproduce-finding: $*" >&2; }

invocation="scripts/reproduce-finding.sh"
for v in RUNS SEED CAL_RUNS CAL_SEED CANDIDATES ENVS; do
  if [ -n "${!v:-}" ]; then invocation="$v=$(printf '%q' "${!v}") $invocation"; fi
done

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "$build_dir" "$root" reproduce-finding)"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$results" "$images"

now() { date +%s.%N; }
elapsed() { "$PYTHON" -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.2f}')" "$1" "$2"; }

timings="$results/timings.json"
echo '{"environments": {' > "$work/timings.json"
bench_files=()
calibration_files=()
one_step_files=()
first=1
for env in $envs; do
  scenario="$root/data/$env/scenario.yaml"
  [ -f "$scenario" ] || { log "no $scenario"; exit 2; }
  fsm="$work/$env.fsm"
  log "$env: compile"
  t0=$(now)
  "$foresight" compile "$scenario" -o "$fsm" --quiet
  t1=$(now)
  log "$env: calibrate the time limit ($cal_runs runs per method and candidate, seed $cal_seed)"
  "$foresight" find-calibrate "$fsm" --name "$env" --runs "$cal_runs" --seed "$cal_seed" \
    --candidates "$candidates" --threads "$threads" --json > "$work/$env-calibration.json"
  t2=$(now)
  limit=$("$PYTHON" -c 'import json, sys; print(json.load(open(sys.argv[1]))["chosen_time_limit_s"])' \
    "$work/$env-calibration.json")
  log "$env: find-bench ($runs runs, seed $seed, time limit $limit s)"
  "$foresight" find-bench "$fsm" --name "$env" --runs "$runs" --seed "$seed" --time-limit "$limit" \
    --threads "$threads" --json > "$work/$env-bench.json"
  t3=$(now)
  # Fig. 20-style picture: the full version's first selection of episode 0.
  "$foresight" render "$fsm" -o "$images/finding_belief_$env.png" --belief --seed "$seed" --episode 0 \
    --episode-step 1 --method full --time-limit "$limit" --quiet
  # Readings of one-step (docs/finding.md, "Readings of one-step"): the variants beside the default.
  for reading in "edge node" "time-step neighbourhood" "time-step off-destinations"; do
    set -- $reading
    log "$env: one-step, move $1, target $2"
    "$foresight" find-bench "$fsm" --name "$env" --runs "$runs" --seed "$seed" --time-limit "$limit" \
      --threads "$threads" --methods greedy,one-step --one-step-move "$1" --one-step-target "$2" --json \
      > "$results/$env-one-step-$1-$2.json"
    one_step_files+=("$results/$env-one-step-$1-$2.json")
  done
  mv "$work/$env-calibration.json" "$results/$env-calibration.json"
  mv "$work/$env-bench.json" "$results/$env-bench.json"
  bench_files+=("$results/$env-bench.json")
  calibration_files+=("$results/$env-calibration.json")
  [ $first -eq 1 ] || echo "," >> "$work/timings.json"
  first=0
  printf '  "%s": {"compile_s": %s, "calibration_s": %s, "bench_s": %s}' "$env" \
    "$(elapsed "$t0" "$t1")" "$(elapsed "$t1" "$t2")" "$(elapsed "$t2" "$t3")" >> "$work/timings.json"
done
printf '\n}, "threads": %s, "cpus": %s}\n' "$threads" "$(nproc)" >> "$work/timings.json"
mv "$work/timings.json" "$timings"

log "plots"
"$foresight" find-plot "${bench_files[@]}" --baseline greedy -o "$images/finding_vs_greedy.svg" --quiet
"$foresight" find-plot "${bench_files[@]}" --baseline one-step -o "$images/finding_vs_one_step.svg" --quiet

log "writing the chapter-6 section of $output"
"$PYTHON" "$root/scripts/results_finding_to_markdown.py" --command "$invocation" --output "$output" \
  --timings "$timings" --images-relative images --calibration "${calibration_files[@]}" \
  --bench "${bench_files[@]}" --one-step "${one_step_files[@]}"
log "done"
