#!/usr/bin/env bash
# Two calibrations of learn-habits on simulated walks only, never on a real
# recording (docs/habits.md, "Calibration"). One command:
#
#   scripts/calibrate-habit-clusters.sh
#
# 1. Destinations when the tracker loses people: the default of --core-share.
# For each floor (the round trip's find1 scenario with known habits, and two
# real building maps with 5 destinations picked by scripts/pick_destinations.py),
# each track-loss rate (`simulate-walks --track-loss-per-s`: the walker is lost
# for 1-5 s and comes back under a new id) and each walker count, the walks are
# simulated once (seed SEED) and learned with every core share. A cell holds
# when the learned destinations and the true ones pair up within 1 m both ways.
# The default is the smallest share at which every cell holds (the markdown,
# scripts/results_habit_clusters_to_markdown.py, names it).
#
# 2. Destinations on open floors: the defaults of --min-separation-m,
# --valley-ratio and --edge-margin-m. Synthetic open floors
# (scripts/habit_open_floor.py) with 3, 5 or 7 exits in a camera's view,
# two of them SPACING apart (1.5 to 6 m), and one exit outside the view;
# 200 walkers cross between the exits (simulate-walks --hide-waits), seen
# only inside the view (--view), each sample missed with probability 0.1,
# tracks lost at 0.01 per second, at two noise levels. Every parameter
# combination learns every cell. A cell holds when every exit in view lies
# within 0.5 m of a learned destination and every learned destination within
# 0.5 m of an exit. The rule, fixed before the run: among the combinations
# at which every cell with exits 2 m apart or more holds, the largest
# separation, then the smallest valley ratio, then the smallest margin
# (scripts/results_habit_floors_to_markdown.py).
#
# Environment: BUILD_DIR (default <repo>/build), SEED (default 11),
# RESULTS_DIR (default <repo>/docs/results/habit-clusters), FLOORS_DIR
# (default: a scratch folder removed at the end; the open floors' 1,400
# per-cell files stay out of the tree, docs/results.md holds their table;
# set it to keep them), OUTPUT (default
# <repo>/docs/results.md; only the habit-clusters and habit-floors sections
# are replaced), MAPS_DIR (default <repo>/data/maps: the real maps),
# PARTS (default "clusters floors": which calibrations to run).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seed="${SEED:-11}"
results="${RESULTS_DIR:-$root/docs/results/habit-clusters}"
output="${OUTPUT:-$root/docs/results.md}"
maps_dir="${MAPS_DIR:-$root/data/maps}"
parts="${PARTS:-clusters floors}"
# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "${BUILD_DIR:-$root/build}" "$root" calibrate-habit-clusters)"
log() { echo "calibrate-habit-clusters: $*" >&2; }
invocation="scripts/calibrate-habit-clusters.sh"
if [ -n "${SEED:-}" ]; then invocation="SEED=$(printf '%q' "$SEED") $invocation"; fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
floors_results="${FLOORS_DIR:-$work/floors}"
# learn-habits SCENARIO WALKS OPTIONS... --json into OUT. A cell where no
# destination is found is a result (none learned), not a failure of the run:
# its JSON then holds no destinations and the message.
learn_cell() {  # out scenario walks [options...]
  local out="$1" scenario="$2" walks="$3" status=0
  shift 3
  "$foresight" learn-habits "$scenario" "$walks" -o "$work/learned.yaml" --json -q "$@" > "$out" 2> "$work/learn.err" ||
    status=$?
  if [ "$status" -eq 2 ] && grep -q "no destination found" "$work/learn.err"; then
    "$PYTHON" -c 'import json, sys; print(json.dumps({"destinations": [], "no_destination": sys.argv[1]}))' \
      "$(sed "s|$work/||g" "$work/learn.err")" > "$out"
  elif [ "$status" -ne 0 ]; then
    cat "$work/learn.err" >&2
    exit "$status"
  fi
}
# The learn-*.json files of a folder cut down to the keys a calibration reads
# (not the learned transitions and paths).
keep_keys() {  # folder key...
  local folder="$1"
  shift
  "$PYTHON" - "$folder" "$@" <<'PY'
import glob, json, sys
keep = sys.argv[2:]
for path in glob.glob(sys.argv[1] + "/learn-*.json"):
    with open(path) as f:
        j = json.load(f)
    with open(path, "w") as f:
        json.dump({k: j[k] for k in keep + ["no_destination"] if k in j}, f, indent=1)
        f.write("\n")
PY
}

if [[ " $parts " == *" clusters "* ]]; then
losses=(0 0.01 0.03 0.1)
walkers=(50 200)
shares=(0 0.005 0.01 0.02 0.03 0.05)
mkdir -p "$results"
rm -f "$results"/*.json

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
        learn_cell "$results/learn-$floor-l$loss-p$people-s$share.json" "$work/$floor.yaml" "$work/walks.csv" \
          --core-share "$share"
      done
    done
  done
  # The true destinations, for the markdown.
  grep -E '^  - \{name: ' "$work/$floor.yaml" > "$results/truth-$floor.txt"
done
# The JSON names this run's temporary files; keep the results free of them,
# and of the learned transitions and paths, which this calibration does not read.
sed -i -E 's|"output": "[^"]*"|"output": "walks.csv"|' "$results"/walks-*.json
keep_keys "$results" tracks candidates censored_track_ends core_count destinations walks unmatched_walks

"$PYTHON" "$root/scripts/results_habit_clusters_to_markdown.py" --results "$results" --output "$output" \
  --invocation "$invocation" --floors "${floors[*]}" --losses "${losses[*]}" --walkers "${walkers[*]}" \
  --shares "${shares[*]}" --seed "$seed"
log "wrote $output"
fi

if [[ " $parts " == *" floors "* ]]; then
exit_counts=(3 5 7)
spacings=(1.5 2 2.5 3 4 6)
noises=("0.34,0.1" "0.5,0.15")  # AR(1) drift and white noise per axis, m
separations=(1.25 1.5 1.75)
valleys=(0.5 0.6 0.7)
margins=(0.5 1 1.5 2)
# The ablations: the method as first written (DBSCAN clusters, 5 % of the
# clustered candidates, no edge censoring), DBSCAN with edge censoring, and
# the mixture without it.
ablations=("written:--clustering dbscan --min-share 0.05 --no-edge-censor" "dbscan:--clustering dbscan"
           "uncensored:--no-edge-censor")
mkdir -p "$floors_results"
rm -f "$floors_results"/*.json "$floors_results"/*.txt
for exits in "${exit_counts[@]}"; do
  for spacing in "${spacings[@]}"; do
    floor="$work/floor-$exits-$spacing"
    view="$("$PYTHON" "$root/scripts/habit_open_floor.py" --out "$floor" --exits "$exits" --spacing "$spacing")"
    cp "$floor/truth.txt" "$floors_results/truth-e$exits-s$spacing.txt"
    for noise in "${noises[@]}"; do
      log "open floor: $exits exits, the pair $spacing m apart, noise $noise"
      tag="e$exits-s$spacing-n$noise"
      "$foresight" simulate-walks "$floor/scenario.yaml" -o "$work/walks.csv" --people 200 --visits 5 --seed "$seed" \
        --hide-waits --view "$view" --missed-detections 0.1 --track-loss-per-s 0.01 --drift-m "${noise%,*}" \
        --noise-m "${noise#*,}" --json -q > "$floors_results/walks-$tag.json"
      for sep in "${separations[@]}"; do
        for valley in "${valleys[@]}"; do
          for margin in "${margins[@]}"; do
            learn_cell "$floors_results/learn-$tag-m$sep-v$valley-e$margin.json" "$floor/scenario.yaml" \
              "$work/walks.csv" --min-separation-m "$sep" --valley-ratio "$valley" --edge-margin-m "$margin"
          done
        done
      done
      for ablation in "${ablations[@]}"; do
        # shellcheck disable=SC2086 # the ablation's options are words
        learn_cell "$floors_results/learn-$tag-${ablation%%:*}.json" "$floor/scenario.yaml" "$work/walks.csv" \
          ${ablation#*:}
      done
    done
  done
done
sed -i -E 's|"output": "[^"]*"|"output": "walks.csv"|' "$floors_results"/walks-*.json
keep_keys "$floors_results" tracks candidates censored_track_ends edge_censored_track_ends core_count dbscan_clusters \
  destinations walks
ablation_names=()
for ablation in "${ablations[@]}"; do ablation_names+=("${ablation%%:*}"); done
"$PYTHON" "$root/scripts/results_habit_floors_to_markdown.py" --results "$floors_results" --output "$output" \
  --invocation "$invocation" --exits "${exit_counts[*]}" --spacings "${spacings[*]}" --noises "${noises[*]}" \
  --separations "${separations[*]}" --valleys "${valleys[*]}" --margins "${margins[*]}" \
  --ablations "${ablation_names[*]}" --seed "$seed"
log "wrote $output"
fi
