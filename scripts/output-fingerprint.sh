#!/usr/bin/env bash
# Runs a fixed, small set of foresight commands (every subcommand that writes
# a result: compile of every data/ scenario, info, export, render, route,
# find-bench, find-calibrate, follow-trajectories, follow-train, follow-bench,
# assist-bench, known-bench, learn-habits, simulate-walks) and prints one
# sha256 per output file. A refactoring that must not change results runs it
# before and after and diffs the two listings:
#
#   scripts/output-fingerprint.sh > before.txt   # on the old commit
#   scripts/output-fingerprint.sh > after.txt    # on the new one
#   diff before.txt after.txt
#
# Small run counts keep it to a few minutes; the code paths are those of
# scripts/reproduce-*.sh. Timing fields are removed from JSON before hashing.
#
# Environment: BUILD_DIR (default <repo>/build), KEEP (directory to copy the
# outputs to; by default they stay in /tmp/foresight-fingerprint/out).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
fs="${BUILD_DIR:-$root/build}/tools/foresight"
[ -x "$fs" ] || { echo "output-fingerprint: $fs not built" >&2; exit 2; }
log() { echo "output-fingerprint: $*" >&2; }
# Artifacts and JSON record the paths they were made from, so every checkout
# runs on a copy of data/ at one fixed place; a lock keeps two runs apart.
stage=/tmp/foresight-fingerprint
exec 9>"$stage.lock"
flock 9
rm -rf "$stage"
mkdir -p "$stage/out"
cp -r "$root/data" "$stage/data"
out="$stage/out"

log "compile"
for scenario in $(cd "$stage/data" && ls -d */scenario.yaml */*/scenario.yaml 2>/dev/null | sort); do
  name="$(dirname "$scenario" | tr / _)"
  "$fs" compile "$stage/data/$scenario" -o "$out/$name.fsm" -q
done
"$fs" info "$out/find1.fsm" --json > "$out/info.json"
"$fs" export "$out/find1.fsm" --format json -o "$out/export.json"
"$fs" export "$out/find1.fsm" --format graphml -o "$out/export.graphml"
log "render"
"$fs" render "$out/find1.fsm" -o "$out/map.png" -q
"$fs" render "$out/find1.fsm" -o "$out/belief.svg" --belief --seed 1 --episode 0 -q
log "route"
"$fs" route "$out/follow.fsm" --from 2,2 --to 5 --json > "$out/route.json" || true
log "find"
"$fs" find-calibrate "$out/find1.fsm" --runs 20 --seed 3 --json -q > "$out/find-calibrate.json"
"$fs" find-bench "$out/find1.fsm" --runs 40 --seed 1 --threads 2 --json -q > "$out/find-bench.json"
log "follow"
"$fs" follow-trajectories "$stage/data/follow/scenario.yaml" -o "$out/traj.json" --seed 1 --per-route 2 -q > /dev/null
"$fs" follow-train "$stage/data/follow/scenario.yaml" -o "$out/policy.fsq" --episodes 300 --seed 1 --threads 2 --json -q \
  > "$out/follow-train.json"
"$fs" follow-bench "$stage/data/follow/scenario.yaml" --policy "$out/policy.fsq" --runs 30 --seed 1 --threads 2 --json -q \
  --episode-json "$out/episode.json" --episode-run 0 > "$out/follow-bench.json"
"$fs" render "$out/follow.fsm" --follow-episode "$out/episode.json" -o "$out/episode.png" -q
log "assist"
"$fs" follow-train "$stage/data/find1/scenario.yaml" -o "$out/find1-policy.fsq" --episodes 200 --seed 2 --threads 2 -q \
  > /dev/null
"$fs" assist-bench "$out/find1.fsm" --policy "$out/find1-policy.fsq" --runs 6 --seed 1 --threads 2 --json -q \
  --episode-json "$out/assist-episode.json" --episode-run 0 > "$out/assist-bench.json"
log "habits"
"$fs" learn-habits "$stage/data/thor_lab/scenario.yaml" "$stage/data/thor_lab/recording.csv" -o "$out/thor-learned.yaml" \
  --json -q > "$out/learn-habits.json"
"$fs" simulate-walks "$out/find1.fsm" -o "$out/walks.csv" --people 5 --visits 3 --seed 4 -q > /dev/null
"$fs" find-bench "$out/find1.fsm" --runs 10 --seed 2 --threads 2 --methods greedy,limited,full,pomcp --json -q \
  > "$out/find-bench-pomcp.json"
log "known"
"$fs" known-bench "$stage/data/known_a" --runs-per-trajectory 2 --episodes 300 --train-per-class 2 --test-per-class 1 \
  --seed 1 --threads 2 --json -q > "$out/known-bench.json"

# Timing fields differ run to run; everything else must not.
python3 - "$out" <<'EOF'
import json, pathlib, sys
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items()
                if not any(t in k for t in ("time_ms", "seconds", "_us", "elapsed", "wall", "memory"))}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
for p in pathlib.Path(sys.argv[1]).glob("*.json"):
    try:
        data = json.loads(p.read_text())
    except ValueError:
        continue
    p.with_suffix(".stripped").write_text(json.dumps(strip(data), sort_keys=True))
EOF
cd "$out" && sha256sum $(ls | grep -v '\.json$' | sort)
if [ -n "${KEEP:-}" ]; then
  mkdir -p "$KEEP" && cp -r "$out"/. "$KEEP"/
fi
