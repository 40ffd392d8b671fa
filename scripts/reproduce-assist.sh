#!/usr/bin/env bash
# Find, follow, find again (docs/assist.md): regenerates the "find, follow,
# find again" section of docs/results.md. One command:
#
#   scripts/reproduce-assist.sh
#
# Steps, per environment (data/find1, find2, find3, follow): compile the
# scenario; train the following Q-tables (`foresight follow-train`, default
# variant and episodes, seed TRAIN_SEED); run the paired comparison of
# handoff, restart and rotate (`foresight assist-bench`, RUNS runs of 20
# simulated minutes, seed SEED). On find1 it also draws the comparison
# (--plot) and one recorded run (--episode-json, `foresight render
# --assist-episode`). Then the calibration rows on CALIBRATION_SEED, never
# the evaluation seed: the hand-off's prior mix and what it mixes with
# (find1), the loss time (every environment); and the markdown
# (scripts/results_assist_to_markdown.py). Every number in the
# section comes from the JSON files written here.
#
# Environment:
#   BUILD_DIR         build directory with the foresight binary (default: <repo>/build)
#   RUNS              paired runs per environment (default: 500)
#   SEED              evaluation seed (default: 1); TRAIN_SEED learning seed (default: 1)
#   CALIBRATION_SEED  seed of the calibration rows (default: 1001); CALIBRATION_RUNS (default: 40);
#                     STATES_RUNS runs of the hand-off ablation (default: 400); LOSS_RUNS of the loss time (default: 200)
#   THREADS           worker threads (default: nproc; the results do not depend on it)
#   ENVIRONMENTS      default: "find1 find2 find3 follow"
#   RESULTS_DIR       where the JSON files go (default: <repo>/docs/results/assist)
#   OUTPUT            markdown file (default: <repo>/docs/results.md; only the assist section is replaced)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
runs="${RUNS:-500}"
seed="${SEED:-1}"
train_seed="${TRAIN_SEED:-1}"
calibration_seed="${CALIBRATION_SEED:-1001}"
calibration_runs="${CALIBRATION_RUNS:-40}"
states_runs="${STATES_RUNS:-400}"
loss_runs="${LOSS_RUNS:-200}"
threads="${THREADS:-$(nproc)}"
environments="${ENVIRONMENTS:-find1 find2 find3 follow}"
results="${RESULTS_DIR:-$root/docs/results/assist}"
output="${OUTPUT:-$root/docs/results.md}"
images="$root/docs/images"

log() { echo "reproduce-assist: $*" >&2; }
invocation="scripts/reproduce-assist.sh"
for v in RUNS SEED TRAIN_SEED CALIBRATION_SEED CALIBRATION_RUNS STATES_RUNS LOSS_RUNS ENVIRONMENTS; do
  if [ -n "${!v:-}" ]; then invocation="$v=$(printf '%q' "${!v}") $invocation"; fi
done

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "$build_dir" "$root" reproduce-assist)"
rm -f "$results"/handoff/*.json "$results"/loss-time/*.json  # rows of earlier variants would linger
mkdir -p "$results/calibration" "$results/loss-time" "$results/handoff" "$images"
loss_times="4.5 6 9 12 15 24"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

benches=()
for env in $environments; do
  scenario="$root/data/$env/scenario.yaml"
  log "$env: compile"
  "$foresight" compile "$scenario" -o "$work/$env.fsm" -q
  log "$env: follow-train (seed $train_seed)"
  "$foresight" follow-train "$scenario" -o "$work/$env.fsq" --seed "$train_seed" --threads "$threads" -q --json \
    > "$results/$env-train.json"
  extra=()
  if [ "$env" = find1 ]; then
    extra=(--plot "$images/assist_find1.png" --episode-json "$results/$env-episode.json" --episode-run 0)
  fi
  log "$env: assist-bench ($runs paired runs, seed $seed)"
  "$foresight" assist-bench "$work/$env.fsm" --policy "$work/$env.fsq" --runs "$runs" --seed "$seed" \
    --threads "$threads" --json "${extra[@]}" > "$results/$env.json"
  benches+=("$results/$env.json")
  # The hand-off's ablation, on every environment (calibration seed; more
  # runs, since these chose the defaults): H2 (node states), then H2-legs
  # with the particles alone, with the fine forward filter, with speed
  # classes, with the view the camera really saw, with the loss time of 6 s,
  # with Eq. 39's c = 1000 (the default), and the neighbours of the chosen
  # values.
  for spec in nodes:0:1:compiled:15:2 legs:0:1:compiled:15:2 legs:0.7:1:compiled:15:2 legs:0.7:5:compiled:15:2 \
      legs:0.7:5:line-of-sight:15:2 legs:0.7:5:line-of-sight:6:2 legs:0.7:5:line-of-sight:6:1000 \
      legs:0.7:5:line-of-sight:6:4 legs:0.3:5:line-of-sight:6:1000 legs:1:5:line-of-sight:6:1000 \
      legs:0.7:3:line-of-sight:6:1000; do
    IFS=: read -r states share classes view lost gain <<< "$spec"
    log "$env: calibration, hand-off $states, fine filter share $share, $classes speed classes, view $view, lost after $lost s, c $gain ($states_runs runs)"
    "$foresight" assist-bench "$work/$env.fsm" --policy "$work/$env.fsq" --runs "$states_runs" \
      --seed "$calibration_seed" --threads "$threads" --methods handoff,restart --refind-states "$states" \
      --fine-filter-share "$share" --speed-classes "$classes" --view-report "$view" --lost-after-s "$lost" \
      --rotation-gain-c "$gain" -q --json > "$results/handoff/$env-$states-$share-$classes-$view-$lost-$gain.json"
  done
  # The loss time, on every environment (calibration seed).
  for lost in $loss_times; do
    log "$env: calibration, lost after $lost s"
    "$foresight" assist-bench "$work/$env.fsm" --policy "$work/$env.fsq" --runs "$loss_runs" \
      --seed "$calibration_seed" --threads "$threads" --lost-after-s "$lost" -q --json \
      > "$results/loss-time/$env-$lost.json"
  done
  if [ "$env" = find1 ]; then
    "$foresight" render "$work/$env.fsm" -o "$images/assist_episode_find1.png" \
      --assist-episode "$results/$env-episode.json" -q
    # Calibration rows: the hand-off's prior mix and what it mixes with, on the calibration seed.
    for mix in 0 0.01 0.05 0.2; do
      log "$env: calibration, prior mix $mix"
      "$foresight" assist-bench "$work/$env.fsm" --policy "$work/$env.fsq" --runs "$calibration_runs" \
        --seed "$calibration_seed" --threads "$threads" --prior-mix "$mix" -q --json \
        > "$results/calibration/$env-occupation-$mix.json"
    done
    for mix in 0.05 0.2 0.5; do
      log "$env: calibration, tracked alternative, prior mix $mix"
      "$foresight" assist-bench "$work/$env.fsm" --policy "$work/$env.fsq" --runs "$calibration_runs" \
        --seed "$calibration_seed" --threads "$threads" --prior-mix "$mix" --refind-states nodes --refind-alternative tracked -q --json \
        > "$results/calibration/$env-tracked-$mix.json"
    done
    for mix in 0.1 0.3; do
      log "$env: calibration, tracked alternative with a fixed share $mix"
      "$foresight" assist-bench "$work/$env.fsm" --policy "$work/$env.fsq" --runs "$calibration_runs" \
        --seed "$calibration_seed" --threads "$threads" --prior-mix "$mix" --refind-states nodes --refind-alternative tracked-fixed -q \
        --json > "$results/calibration/$env-tracked-fixed-$mix.json"
    done
  fi
done

"$PYTHON" "$root/scripts/results_assist_to_markdown.py" --bench "${benches[@]}" \
  --calibration-dir "$results/calibration" --loss-time-dir "$results/loss-time" --handoff-dir "$results/handoff" --plot-image images/assist_find1.png \
  --episode-image images/assist_episode_find1.png --command "$invocation" --output "$output"
log "wrote the assist section of $output"
