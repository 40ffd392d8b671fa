#!/usr/bin/env bash
# Reproduces the following-under-occlusions results of the dissertation's
# chapter 5 (Tables 2 and 3) on data/follow and regenerates the chapter-5
# section of docs/results.md. One command:
#
#   scripts/reproduce-following.sh
#
# Steps: regenerate the 105 trajectories with their seed and check they are
# the shipped data/follow/trajectories.json (`foresight follow-trajectories`);
# train one Q-table per start destination on the 60 % training trajectories
# (`foresight follow-train`, learning curves drawn); run the paired
# evaluation on the 40 % test trajectories (`foresight follow-bench`); the
# ablation: every variant (docs/following.md, "Variants") trained with the
# same seed and run on the training and the test trajectories; the override
# margin, the intercept confidence and the filter's recovery rate swept on the
# training trajectories
# (where the default is chosen);
# the default on the validation floors data/follow_b, _c, _d with walks
# generated from their person models; draw one learned-policy episode
# (`foresight render --follow-episode`); format
# everything (scripts/results_following_to_markdown.py). Every number in the
# section comes from the JSON files written here.
#
# Environment:
#   BUILD_DIR   build directory with the foresight binary (default: <repo>/build)
#   RUNS        paired runs (default: 420 = 10 per test trajectory)
#   SEED        evaluation seed (default: 1); TRAIN_SEED learning seed (default: 1)
#   THREADS     worker threads (default: nproc; the results do not depend on it)
#   EPISODE_RUN run drawn in the episode picture (default: 0)
#   RESULTS_DIR where the JSON files go (default: <repo>/docs/results/following)
#   OUTPUT      markdown file (default: <repo>/docs/results.md; only the chapter-5 section is replaced)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
runs="${RUNS:-420}"
seed="${SEED:-1}"
train_seed="${TRAIN_SEED:-1}"
threads="${THREADS:-$(nproc)}"
episode_run="${EPISODE_RUN:-0}"
results="${RESULTS_DIR:-$root/docs/results/following}"
output="${OUTPUT:-$root/docs/results.md}"
images="$root/docs/images"
scenario="$root/data/follow/scenario.yaml"

log() { echo "reproduce-following: $*" >&2; }
invocation="scripts/reproduce-following.sh"
for v in RUNS SEED TRAIN_SEED EPISODE_RUN; do
  if [ -n "${!v:-}" ]; then invocation="$v=$(printf '%q' "${!v}") $invocation"; fi
done

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "$build_dir" "$root" reproduce-following)"
mkdir -p "$results" "$images"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

log "trajectories (seed 1) -> check against data/follow/trajectories.json"
"$foresight" follow-trajectories "$scenario" -o "$work/trajectories.json" --seed 1 --per-route 15 -q > /dev/null
if ! cmp -s "$work/trajectories.json" "$root/data/follow/trajectories.json"; then
  log "the shipped data/follow/trajectories.json differs from the generator's output; regenerate it with:"
  log "  foresight follow-trajectories data/follow/scenario.yaml -o data/follow/trajectories.json --seed 1"
  exit 1
fi

variants="dissertation replacing unstuck fallback trail prior sweep intercept recover seen shaping heuristic"
margins="500 2000 5000 10000"
confidences="0.5 0.7 0.8 0.9 0.95"
rates="0.01 0.03 0.1 0.3"
floors="follow_b follow_c follow_d"

log "training the default variant (seed $train_seed)"
"$foresight" follow-train "$scenario" -o "$work/follow.fsq" --seed "$train_seed" --threads "$threads" \
  --plot "$images/follow_learning_curves.png" --json > "$results/train.json"
log "evaluation ($runs paired runs, seed $seed)"
"$foresight" follow-bench "$scenario" --policy "$work/follow.fsq" --runs "$runs" --seed "$seed" \
  --threads "$threads" --json --episode-json "$results/episode.json" --episode-run "$episode_run" \
  --episode-method learned > "$results/bench.json"
mkdir -p "$results/ablation" "$results/floors"
for v in $variants; do
  log "ablation: variant $v (same seeds), training and test trajectories"
  "$foresight" follow-train "$scenario" -o "$work/$v.fsq" --variant "$v" --seed "$train_seed" --threads "$threads" \
    -q --json > "$results/ablation/$v-learning.json"
  for split in train test; do
    "$foresight" follow-bench "$scenario" --policy "$work/$v.fsq" --runs "$runs" --seed "$seed" --split "$split" \
      --threads "$threads" --methods learned,direct --json -q > "$results/ablation/$v-$split.json"
  done
done
for margin in $margins; do
  log "override margin $margin (default variant), training trajectories only: the default is chosen here"
  "$foresight" follow-train "$scenario" -o "$work/margin-$margin.fsq" --variant default --override-margin "$margin" \
    --seed "$train_seed" --threads "$threads" -q > /dev/null
  "$foresight" follow-bench "$scenario" --policy "$work/margin-$margin.fsq" --runs "$runs" --seed "$seed" \
    --split train --threads "$threads" --methods learned,direct --json -q > "$results/ablation/margin-$margin-train.json"
done
for confidence in $confidences; do
  log "intercept confidence $confidence (default variant), training trajectories only: the default is chosen here"
  "$foresight" follow-train "$scenario" -o "$work/confidence-$confidence.fsq" --variant default \
    --intercept-confidence "$confidence" --seed "$train_seed" --threads "$threads" -q > /dev/null
  "$foresight" follow-bench "$scenario" --policy "$work/confidence-$confidence.fsq" --runs "$runs" --seed "$seed" \
    --split train --threads "$threads" --methods learned,direct --json -q > "$results/ablation/confidence-$confidence-train.json"
done
for rate in $rates; do
  log "recovery rate $rate (default variant), training trajectories only: the default is chosen here"
  "$foresight" follow-train "$scenario" -o "$work/rate-$rate.fsq" --variant default \
    --recovery-alpha-fast "$rate" --seed "$train_seed" --threads "$threads" -q > /dev/null
  "$foresight" follow-bench "$scenario" --policy "$work/rate-$rate.fsq" --runs "$runs" --seed "$seed" \
    --split train --threads "$threads" --methods learned,direct --json -q > "$results/ablation/rate-$rate-train.json"
done
for floor in $floors; do
  log "validation floor data/$floor (walks generated from its person model, seed 1)"
  "$foresight" follow-train "$root/data/$floor/scenario.yaml" -o "$work/$floor.fsq" --seed "$train_seed" \
    --threads "$threads" -q > /dev/null
  "$foresight" follow-bench "$root/data/$floor/scenario.yaml" --policy "$work/$floor.fsq" --runs "$runs" \
    --seed "$seed" --threads "$threads" --json -q > "$results/floors/$floor.json"
done
"$foresight" compile "$scenario" -o "$work/follow.fsm" > /dev/null 2>&1
if "$foresight" render "$work/follow.fsm" --follow-episode "$results/episode.json" -o "$images/follow_episode.png" \
     > /dev/null 2> "$work/render.err"; then
  episode_image="images/follow_episode.png"
else
  log "episode picture skipped: $(cat "$work/render.err")"
  episode_image=""
fi
"$PYTHON" "$root/scripts/results_following_to_markdown.py" --bench "$results/bench.json" --train "$results/train.json" \
  --ablation-dir "$results/ablation" --variants "$variants" --margins "$margins" --confidences "$confidences" --rates "$rates" --floors-dir "$results/floors" \
  --floors "$floors" --episode "$results/episode.json" --episode-image "$episode_image" --command "$invocation" --output "$output"
log "wrote the chapter-5 section of $output"
