#!/usr/bin/env bash
# Habits from recorded walks (docs/habits.md): regenerates the "finding a
# person who walks as recorded" section of docs/results.md. One command:
#
#   scripts/reproduce-habits.sh
#
# Steps, on data/thor_lab (a real motion-capture recording):
#  1. `foresight learn-habits` on the hand-written scenario and the whole
#     recording (--plot draws docs/images/habits_thor.png), and again on the
#     tracks that start before SPLIT_S only (the held-out split);
#  2. for each learned scenario its twin with uniform transitions (the same
#     destinations and paths, the `transitions` block removed); on the split,
#     also the leave-one-out smoothing variant (an ablation row);
#  3. `foresight find-bench --replay`: the person replays recorded walks
#     (all of them, or those starting at SPLIT_S or later for the held-out
#     split), RUNS paired episodes on seed SEED, all four selectors, the
#     learned scenario `--against` the hand-written one and its uniform twin;
#  4. the markdown (scripts/results_habits_to_markdown.py). Every number in
#     the section comes from the JSON files written here.
#
# Environment:
#   BUILD_DIR    build directory with the foresight binary (default: <repo>/build)
#   RUNS         paired episodes (default: 500); SEED (default: 1)
#   SPLIT_S      held-out split of the recording, seconds (default: 180, 70 % of its 255 s)
#   THREADS      worker threads (default: nproc; the results do not depend on it)
#   RESULTS_DIR  where the JSON and YAML files go (default: <repo>/docs/results/habits)
#   OUTPUT       markdown file (default: <repo>/docs/results.md; only the habits section is replaced)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
runs="${RUNS:-500}"
seed="${SEED:-1}"
split_s="${SPLIT_S:-180}"
threads="${THREADS:-$(nproc)}"
results="${RESULTS_DIR:-$root/docs/results/habits}"
output="${OUTPUT:-$root/docs/results.md}"

log() { echo "reproduce-habits: $*" >&2; }
invocation="scripts/reproduce-habits.sh"
for v in RUNS SEED SPLIT_S; do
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

# The learned scenario without its transitions: uniform over the other destinations.
uniform_twin() {
  awk 'BEGIN { skip = 0 } /^transitions:/ { skip = 1; next } skip && /^[^ #]/ { skip = 0 } !skip' "$1" > "$2"
}

log "learn-habits on the whole recording"
"$foresight" learn-habits "$hand" "$recording" -o "$rel_results/thor-learned.yaml" \
  --plot docs/images/habits_thor.png --json -q > "$rel_results/learn-all.json"
uniform_twin "$rel_results/thor-learned.yaml" "$rel_results/thor-learned-uniform.yaml"
log "learn-habits on the tracks starting before ${split_s} s"
"$foresight" learn-habits "$hand" "$recording" -o "$rel_results/thor-learned-early.yaml" --until-s "$split_s" \
  --json -q > "$rel_results/learn-early.json"
uniform_twin "$rel_results/thor-learned-early.yaml" "$rel_results/thor-learned-early-uniform.yaml"
log "learn-habits on the tracks starting before ${split_s} s, leave-one-out smoothing (ablation)"
"$foresight" learn-habits "$hand" "$recording" -o "$rel_results/thor-learned-early-loo.yaml" --until-s "$split_s" \
  --smoothing leave-one-out --json -q > "$rel_results/learn-early-loo.json"

bench() {  # name learned against [extra find-bench options]
  local name="$1" learned="$2" against="$3"
  shift 3
  log "find-bench $name"
  "$foresight" find-bench "$learned" --name "$name" --runs "$runs" --seed "$seed" --threads "$threads" \
    --replay "$recording" --against "$against" --json -q "$@" > "$rel_results/$name.json"
}
bench all-vs-hand "$rel_results/thor-learned.yaml" "$hand"
bench all-vs-uniform "$rel_results/thor-learned.yaml" "$rel_results/thor-learned-uniform.yaml"
bench heldout-vs-hand "$rel_results/thor-learned-early.yaml" "$hand" --replay-from-s "$split_s"
bench heldout-vs-uniform "$rel_results/thor-learned-early.yaml" "$rel_results/thor-learned-early-uniform.yaml" \
  --replay-from-s "$split_s"
bench heldout-loo-vs-uniform "$rel_results/thor-learned-early-loo.yaml" "$rel_results/thor-learned-early-uniform.yaml" \
  --replay-from-s "$split_s"

python3 "$root/scripts/results_habits_to_markdown.py" --results "$results" --output "$output" \
  --invocation "$invocation"
log "wrote $output"
