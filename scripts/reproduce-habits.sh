#!/usr/bin/env bash
# Habits from recorded walks (docs/habits.md): regenerates the "finding a
# person who walks as recorded" section of docs/results.md. One command:
#
#   scripts/reproduce-habits.sh
#
# Steps, on data/thor_lab (a real motion-capture recording):
#  1. `foresight learn-habits` on the hand-written scenario and the whole
#     recording (--plot draws docs/images/habits_thor.png), and again on the
#     tracks that start before SPLIT_S only (the held-out split); each with
#     the default transitions (auto: counted or balanced, chosen on the walks)
#     and, as ablations, `--transitions counted` (the issue's rule as written)
#     and `--transitions balanced`; on the split also leave-one-out smoothing;
#  2. for each learned scenario its twin with uniform transitions (the same
#     destinations and paths, the `transitions` block removed);
#  3. `foresight find-bench --replay`: the person replays recorded walks
#     (all of them, or those starting at SPLIT_S or later for the held-out
#     split), RUNS paired episodes on seed SEED, all four selectors, the
#     learned scenario `--against` the hand-written one and its uniform twin
#     (the robot's start drawn by position, so both graphs start it at one place);
#  4. on the tracks before SPLIT_S only: INNER_FOLDS blocks, each replayed
#     against counted and balanced transitions learned from the other blocks;
#  5. blocked cross-validation by time: FOLDS blocks of the whole recording,
#     each replayed against the scenario learned from the other blocks;
#     pooled over the blocks in the markdown;
#  6. stable habits (simulated): `foresight simulate-walks` of a scenario with
#     known habits makes learning and held-out walks; both transition forms
#     against the uniform twin on the held-out walks;
#  7. another layout of the lab (data/thor_lab/exp3, experiment 3; nothing
#     was tuned on it): learn-habits on it, and as ablations without
#     censoring, with a fixed core count of 3, with DBSCAN's clusters as
#     they are, without edge-of-view censoring, with the method before those
#     two, and with the method of the first run on it (also on experiment
#     1); its walks replayed on the scenario
#     learned from experiment 1 against that scenario's uniform twin; and
#     FOLDS-block cross-validation on it, as in step 5; and the learned
#     destinations of both recordings against --censor-s and the core count;
#  8. the markdown (scripts/results_habits_to_markdown.py). Every number in
#     the section comes from the JSON files written here.
#
# Environment:
#   BUILD_DIR    build directory with the foresight binary (default: <repo>/build)
#   RUNS         paired episodes (default: 500); SEED (default: 1)
#   SPLIT_S      held-out split of the recording, seconds (default: 180, 70 % of its 255 s)
#   FOLDS        blocks of the blocked cross-validation by time (default: 5)
#   INNER_FOLDS  blocks of the tracks before SPLIT_S on which the default transitions were chosen (default: 4)
#   GUARD_S      seconds around a replayed block also kept out of learning (default: 5)
#   STABLE_PEOPLE, STABLE_REPLAY_PEOPLE, STABLE_RUNS
#                stable habits (simulated): learning walkers (200), replayed walkers (1000), episodes (4000)
#   THREADS      worker threads (default: nproc; the results do not depend on it)
#   RESULTS_DIR  where the JSON and YAML files go (default: <repo>/docs/results/habits)
#   OUTPUT       markdown file (default: <repo>/docs/results.md; only the habits section is replaced)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
runs="${RUNS:-500}"
seed="${SEED:-1}"
split_s="${SPLIT_S:-180}"
folds="${FOLDS:-5}"
inner_folds="${INNER_FOLDS:-4}"
stable_people="${STABLE_PEOPLE:-200}"
stable_replay_people="${STABLE_REPLAY_PEOPLE:-1000}"
stable_runs="${STABLE_RUNS:-4000}"
guard_s="${GUARD_S:-5}"
threads="${THREADS:-$(nproc)}"
results="${RESULTS_DIR:-$root/docs/results/habits}"
output="${OUTPUT:-$root/docs/results.md}"

log() { echo "reproduce-habits: $*" >&2; }
invocation="scripts/reproduce-habits.sh"
for v in RUNS SEED SPLIT_S FOLDS INNER_FOLDS GUARD_S STABLE_PEOPLE STABLE_REPLAY_PEOPLE STABLE_RUNS; do
  if [ -n "${!v:-}" ]; then invocation="$v=$(printf '%q' "${!v}") $invocation"; fi
done

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "$build_dir" "$root" reproduce-habits)"
mkdir -p "$results" "$root/docs/images"
# Paths relative to the repository, so that the files written do not name this machine.
cd "$root"
rel_results="$(realpath --relative-to="$root" "$results")"
hand="data/thor_lab/scenario.yaml"
recording="data/thor_lab/recording.csv"
exp3_hand="data/thor_lab/exp3/scenario.yaml"
exp3_recording="data/thor_lab/exp3/recording.csv"

# The learned scenario without its transitions: uniform over the other destinations.
uniform_twin() {
  awk 'BEGIN { skip = 0 } /^transitions:/ { skip = 1; next } skip && /^[^ #]/ { skip = 0 } !skip' "$1" > "$2"
}

# Every file here is this script's: files of an earlier run (more folds,
# renamed variants) must not be read as this run's, nor linger.
rm -f "$results"/*.json "$results"/*.yaml "$results"/*.csv

# The recording learned from and replayed: experiment 1 unless a step sets them (step 7).
learn_hand="$hand"
learn_recording="$recording"
learn() {  # name [extra learn-habits options]: thor-learned-NAME.yaml, learn-NAME.json, its uniform twin
  local name="$1"
  shift
  "$foresight" learn-habits "$learn_hand" "$learn_recording" -o "$rel_results/thor-learned-$name.yaml" --json -q "$@" \
    > "$rel_results/learn-$name.json"
  uniform_twin "$rel_results/thor-learned-$name.yaml" "$rel_results/thor-learned-$name-uniform.yaml"
}
bench() {  # name learned against [extra find-bench options]
  local name="$1" learned="$2" against="$3"
  shift 3
  log "find-bench $name"
  "$foresight" find-bench "$learned" --name "$name" --runs "$runs" --seed "$seed" --threads "$threads" \
    --replay "$learn_recording" --against "$against" --json -q "$@" > "$rel_results/$name.json"
}
# The latest track start of a THÖR CSV plus 1 s: the end of the last cross-validation block.
last_track_start() {
  awk -F, 'NF >= 4 && $1 ~ /^[0-9.eE+-]+$/ { if (!($2 in seen)) { seen[$2] = 1; if ($1 > m) m = $1 } } END { printf "%.3f", m + 1 }' "$1"
}
# Block k of n over [0, END_S): "FROM UNTIL LEARN_FROM LEARN_UNTIL", the learning window widened by GUARD_S
# (people walking together start within seconds of each other: a group-mate of a replayed walk is not learned from).
block() {  # k n end_s
  awk -v k="$1" -v n="$2" -v end="$3" -v g="$guard_s" \
    'BEGIN { len = end / n; a = k * len; b = (k + 1) * len; lf = a - g; if (lf < 0) lf = 0;
             printf "%.3f %.3f %.3f %.3f\n", a, b, lf, b + g }'
}

log "learn-habits on the whole recording"
learn all --plot docs/images/habits_thor.png
# The method as it stood before each change, for the ablation rows (step 7).
before_clusters=(--clustering dbscan --min-share 0.05 --no-edge-censor)
learn all-first --no-censor --core-share 0 "${before_clusters[@]}"
learn all-before-mixture "${before_clusters[@]}"
learn all-dbscan --clustering dbscan
learn all-no-edge --no-edge-censor
learn all-counted --transitions counted
learn all-balanced --transitions balanced
log "learn-habits on the tracks starting before ${split_s} s"
learn early --until-s "$split_s"
learn early-counted --until-s "$split_s" --transitions counted
learn early-balanced --until-s "$split_s" --transitions balanced
learn early-loo --until-s "$split_s" --smoothing leave-one-out
# The scenario names of earlier runs (thor-learned.yaml) stay for the docs' links.
cp "$rel_results/thor-learned-all.yaml" "$rel_results/thor-learned.yaml"

bench all-vs-hand "$rel_results/thor-learned-all.yaml" "$hand"
bench all-vs-uniform "$rel_results/thor-learned-all.yaml" "$rel_results/thor-learned-all-uniform.yaml"
bench all-counted-vs-uniform "$rel_results/thor-learned-all-counted.yaml" "$rel_results/thor-learned-all-uniform.yaml"
bench all-balanced-vs-uniform "$rel_results/thor-learned-all-balanced.yaml" "$rel_results/thor-learned-all-uniform.yaml"
late=(--replay-from-s "$split_s")
bench heldout-vs-hand "$rel_results/thor-learned-early.yaml" "$hand" "${late[@]}"
bench heldout-vs-uniform "$rel_results/thor-learned-early.yaml" "$rel_results/thor-learned-early-uniform.yaml" "${late[@]}"
bench heldout-counted-vs-uniform "$rel_results/thor-learned-early-counted.yaml" \
  "$rel_results/thor-learned-early-uniform.yaml" "${late[@]}"
bench heldout-balanced-vs-uniform "$rel_results/thor-learned-early-balanced.yaml" \
  "$rel_results/thor-learned-early-uniform.yaml" "${late[@]}"
bench heldout-loo-vs-uniform "$rel_results/thor-learned-early-loo.yaml" "$rel_results/thor-learned-early-uniform.yaml" \
  "${late[@]}"

# Counted against balanced on the tracks before the split only (the
# training part): INNER_FOLDS blocks of [0, SPLIT_S), each replayed against
# the scenario learned from the other blocks (counted and balanced) and its twin.
for ((k = 0; k < inner_folds; k++)); do
  read -r from_s until_s learn_from learn_until < <(block "$k" "$inner_folds" "$split_s")
  log "calibration block $((k + 1)) of $inner_folds: [$from_s s, $until_s s)"
  learn "inner$k" --until-s "$split_s" --exclude-s "$learn_from,$learn_until" --transitions balanced
  learn "inner$k-counted" --until-s "$split_s" --exclude-s "$learn_from,$learn_until" --transitions counted
  window=(--replay-from-s "$from_s" --replay-until-s "$until_s")
  bench "inner$k-vs-uniform" "$rel_results/thor-learned-inner$k.yaml" "$rel_results/thor-learned-inner$k-uniform.yaml" \
    "${window[@]}"
  bench "inner$k-counted-vs-uniform" "$rel_results/thor-learned-inner$k-counted.yaml" \
    "$rel_results/thor-learned-inner$k-uniform.yaml" "${window[@]}"
done

# Blocked cross-validation by time: FOLDS blocks of the whole recording by
# track start, each replayed against the scenario learned from the others.
last_start_s="$(last_track_start "$recording")"
for ((k = 0; k < folds; k++)); do
  read -r from_s until_s learn_from learn_until < <(block "$k" "$folds" "$last_start_s")
  log "fold $((k + 1)) of $folds: replay tracks starting in [$from_s s, $until_s s), learn from the others"
  learn "cv$k" --exclude-s "$learn_from,$learn_until"
  learn "cv$k-counted" --exclude-s "$learn_from,$learn_until" --transitions counted
  learn "cv$k-balanced" --exclude-s "$learn_from,$learn_until" --transitions balanced
  window=(--replay-from-s "$from_s" --replay-until-s "$until_s")
  bench "cv$k-vs-uniform" "$rel_results/thor-learned-cv$k.yaml" "$rel_results/thor-learned-cv$k-uniform.yaml" "${window[@]}"
  bench "cv$k-counted-vs-uniform" "$rel_results/thor-learned-cv$k-counted.yaml" \
    "$rel_results/thor-learned-cv$k-uniform.yaml" "${window[@]}"
  bench "cv$k-balanced-vs-uniform" "$rel_results/thor-learned-cv$k-balanced.yaml" \
    "$rel_results/thor-learned-cv$k-uniform.yaml" "${window[@]}"
  bench "cv$k-vs-hand" "$rel_results/thor-learned-cv$k.yaml" "$hand" "${window[@]}"
  # Diagnostics: the counted prior without the counted preferences; and the
  # comparison with the hand-written scenario (another graph) with the robot's
  # start drawn as a node index, as before `--robot-start position`.
  "$PYTHON" "$root/scripts/habits_prior_only.py" "$rel_results/thor-learned-cv$k-counted.yaml" \
    "$rel_results/thor-learned-cv$k-prior-only.yaml"
  bench "cv$k-prior-only-vs-uniform" "$rel_results/thor-learned-cv$k-prior-only.yaml" \
    "$rel_results/thor-learned-cv$k-uniform.yaml" "${window[@]}"
  bench "cv$k-vs-hand-by-node" "$rel_results/thor-learned-cv$k.yaml" "$hand" "${window[@]}" --robot-start node
done

# Another layout (experiment 3), held out from every choice of the method.
learn_hand="$exp3_hand"
learn_recording="$exp3_recording"
log "another layout (experiment 3): learn-habits, transfer, cross-validation"
learn exp3-all --plot docs/images/habits_thor_exp3.png
# Ablations, one per change since the first run: no censoring, a fixed core
# count of 3, DBSCAN's clusters as they are, no edge-of-view censoring; the
# method before the last two (issue 36), and the first run.
learn exp3-all-uncensored --no-censor
learn exp3-all-fixed-core --core-share 0
learn exp3-all-dbscan --clustering dbscan
learn exp3-all-no-edge --no-edge-censor
learn exp3-all-before-mixture "${before_clusters[@]}"
learn exp3-all-first --no-censor --core-share 0 "${before_clusters[@]}"
# What a robot that learned experiment 1's habits meets after the move.
bench exp3-transfer-vs-uniform "$rel_results/thor-learned-all.yaml" "$rel_results/thor-learned-all-uniform.yaml"
exp3_last_start_s="$(last_track_start "$exp3_recording")"
for ((k = 0; k < folds; k++)); do
  read -r from_s until_s learn_from learn_until < <(block "$k" "$folds" "$exp3_last_start_s")
  log "experiment 3, fold $((k + 1)) of $folds: [$from_s s, $until_s s)"
  learn "exp3-cv$k" --exclude-s "$learn_from,$learn_until"
  window=(--replay-from-s "$from_s" --replay-until-s "$until_s")
  bench "exp3-cv$k-vs-uniform" "$rel_results/thor-learned-exp3-cv$k.yaml" \
    "$rel_results/thor-learned-exp3-cv$k-uniform.yaml" "${window[@]}"
  bench "exp3-cv$k-vs-hand" "$rel_results/thor-learned-exp3-cv$k.yaml" "$exp3_hand" "${window[@]}"
done
learn_hand="$hand"
learn_recording="$recording"
# How much the destinations hang on censoring and on DBSCAN's core count:
# both recordings, every --censor-s (or --no-censor) with fixed core counts
# of 3, 4 and 5 (--core-share 0 --min-count N) and with the default share.
log "destinations against --censor-s and the core count"
for rec in exp1 exp3; do
  if [ "$rec" = exp1 ]; then pair=("$hand" "$recording"); else pair=("$exp3_hand" "$exp3_recording"); fi
  for core in 3 4 5 share; do
    if [ "$core" = share ]; then core_opt=(); else core_opt=(--core-share 0 --min-count "$core"); fi
    for censor in off 0 0.5 1 2; do
      if [ "$censor" = off ]; then censor_opt=(--no-censor); else censor_opt=(--censor-s "$censor"); fi
      "$foresight" learn-habits "${pair[@]}" -o "$rel_results/sensitivity.yaml" --json -q ${core_opt[@]+"${core_opt[@]}"} \
        "${censor_opt[@]}" > "$rel_results/sensitivity-$rec-core$core-c$censor.json"
    done
  done
done
rm -f "$rel_results/sensitivity.yaml"

# Stable habits (simulated): walkers of a scenario with known, non-uniform
# habits (tests/fixtures/habits/find1_habits.yaml) make the learning walks and,
# with another seed, the replayed ones: what the balanced default gives up
# where habits do not change.
stable="tests/fixtures/habits/find1_habits.yaml"
log "stable habits: simulate-walks, learn-habits, find-bench --replay"
"$foresight" simulate-walks "$stable" -o "$rel_results/stable-learn.csv" --people "$stable_people" --visits 5 \
  --seed 11 --json -q > "$rel_results/stable-learn-walks.json"
"$foresight" simulate-walks "$stable" -o "$rel_results/stable-replay.csv" --people "$stable_replay_people" \
  --visits 5 --seed 21 --json -q > "$rel_results/stable-replay-walks.json"
for form in auto balanced counted; do
  "$foresight" learn-habits "$stable" "$rel_results/stable-learn.csv" -o "$rel_results/stable-$form.yaml" \
    --transitions "$form" --json -q > "$rel_results/learn-stable-$form.json"
done
uniform_twin "$rel_results/stable-auto.yaml" "$rel_results/stable-uniform.yaml"
for form in auto balanced counted; do
  log "find-bench stable-$form-vs-uniform"
  "$foresight" find-bench "$rel_results/stable-$form.yaml" --name "stable-$form-vs-uniform" --runs "$stable_runs" \
    --seed "$seed" --threads "$threads" --replay "$rel_results/stable-replay.csv" \
    --against "$rel_results/stable-uniform.yaml" --json -q > "$rel_results/stable-$form-vs-uniform.json"
done
# 4 MB of regenerable rows, and the scenarios that name them.
rm -f "$rel_results/stable-learn.csv" "$rel_results/stable-replay.csv" "$rel_results"/stable-*.yaml

"$PYTHON" "$root/scripts/results_habits_to_markdown.py" --results "$results" --output "$output" \
  --invocation "$invocation" --folds "$folds" --inner-folds "$inner_folds" --guard-s "$guard_s" \
  --exp3-hand "$exp3_hand"
log "wrote $output"
