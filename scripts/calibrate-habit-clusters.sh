#!/usr/bin/env bash
# Destinations when the tracker loses people (docs/habits.md, "Calibration:
# the core share"): chooses the default of `learn-habits --core-share` on
# simulated walks only, never on the THÖR recordings. One command:
#
#   scripts/calibrate-habit-clusters.sh
#
# For each floor (the round trip's find1 scenario with known habits, and two
# real building maps with 5 destinations picked by scripts/pick_destinations.py),
# each track-loss rate (`simulate-walks --track-loss-per-s`: the walker is lost
# for 1-5 s and comes back under a new id) and each walker count, the walks are
# simulated once (seed SEED) and learned with every core share. A cell holds
# when the learned destinations and the true ones pair up within 1 m both ways.
# The default is the smallest share at which every cell holds (the markdown,
# scripts/results_habit_clusters_to_markdown.py, names it).
#
# Environment: BUILD_DIR (default <repo>/build), SEED (default 11),
# RESULTS_DIR (default <repo>/docs/results/habit-clusters), OUTPUT (default
# <repo>/docs/results.md; only the habit-clusters section is replaced),
# MAPS_DIR (default <repo>/data/maps: the real maps).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seed="${SEED:-11}"
results="${RESULTS_DIR:-$root/docs/results/habit-clusters}"
output="${OUTPUT:-$root/docs/results.md}"
maps_dir="${MAPS_DIR:-$root/data/maps}"
# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "${BUILD_DIR:-$root/build}" "$root" calibrate-habit-clusters)"
log() { echo "calibrate-habit-clusters: $*" >&2; }
invocation="scripts/calibrate-habit-clusters.sh"
if [ -n "${SEED:-}" ]; then invocation="SEED=$(printf '%q' "$SEED") $invocation"; fi

losses=(0 0.01 0.03 0.1)
walkers=(50 200)
shares=(0 0.005 0.01 0.02 0.03 0.05)
mkdir -p "$results"
rm -f "$results"/*.json
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The floors: name and scenario. Real maps get 5 picked destinations.
floors=(find1)
cp "$root/tests/fixtures/habits/find1_habits.yaml" "$work/find1.yaml"
sed -i "s|^map: .*|map: $root/data/find1/map.yaml|" "$work/find1.yaml"
for pair in "intel:intel_lab/intel.yaml" "willow:willow_garage/willow-2010-02-18-0.10.yaml"; do
  name="${pair%%:*}"
  map="$maps_dir/${pair#*:}"
  if [ ! -f "$map" ]; then
    log "no $map: $name left out"
    continue
  fi
  log "$name: compiling, picking 5 destinations"
  "$foresight" compile "$map" -o "$work/$name.fsm" -q
  "$foresight" export "$work/$name.fsm" --format json -o "$work/$name.json" -q
  "$PYTHON" "$root/scripts/pick_destinations.py" --graph "$work/$name.json" --map "$(realpath "$map")" --count 5 \
    > "$work/$name.yaml"
  floors+=("$name")
done

for floor in "${floors[@]}"; do
  for loss in "${losses[@]}"; do
    for people in "${walkers[@]}"; do
      log "$floor: $people walkers, track loss $loss per s"
      "$foresight" simulate-walks "$work/$floor.yaml" -o "$work/walks.csv" --people "$people" --visits 5 \
        --seed "$seed" --track-loss-per-s "$loss" --json -q > "$results/walks-$floor-l$loss-p$people.json"
      for share in "${shares[@]}"; do
        "$foresight" learn-habits "$work/$floor.yaml" "$work/walks.csv" -o "$work/learned.yaml" --core-share "$share" \
          --json -q > "$results/learn-$floor-l$loss-p$people-s$share.json"
      done
    done
  done
  # The true destinations, for the markdown.
  grep -E '^  - \{name: ' "$work/$floor.yaml" > "$results/truth-$floor.txt"
done
# The JSON names this run's temporary files; keep the results free of them,
# and of the learned transitions and paths, which this calibration does not read.
sed -i -E 's|"output": "[^"]*"|"output": "walks.csv"|' "$results"/walks-*.json
"$PYTHON" - "$results" <<'PY'
import glob, json, sys
keep = ["tracks", "candidates", "censored_track_ends", "core_count", "destinations", "walks", "unmatched_walks"]
for path in glob.glob(sys.argv[1] + "/learn-*.json"):
    with open(path) as f:
        j = json.load(f)
    with open(path, "w") as f:
        json.dump({k: j[k] for k in keep}, f, indent=1)
        f.write("\n")
PY

"$PYTHON" "$root/scripts/results_habit_clusters_to_markdown.py" --results "$results" --output "$output" \
  --invocation "$invocation" --floors "${floors[*]}" --losses "${losses[*]}" --walkers "${walkers[*]}" \
  --shares "${shares[*]}" --seed "$seed"
log "wrote $output"
