#!/usr/bin/env bash
# Viewer (docs/benchmarks.md, "Viewer"): how large `foresight view` pages are
# and how soon headless Chromium has them ready. One command:
#
#   scripts/bench-viewer.sh
#
# 1. The 200 x 200 m floor of scripts/generate_building.py (10 m rooms at
#    5 cm, seed SEED; as scripts/bench-building-scale.sh), compiled, and its
#    page (FLOOR=floor.fsm reuses a compiled floor: compiling takes minutes).
# 2. data/follow compiled, a policy (follow-train, 300 episodes, seed 1), one
#    episode (follow-bench --episode-json, run 0), its page with and without
#    the policy.
# 3. data/find1's page, and a page of one search episode (find-bench
#    --episode-json, full, episode 0 of seed 1).
# 4. scripts/viewer_bench.py opens every page REPEATS times in one headless
#    Chromium and writes the section. Every figure in it comes from these runs.
#
# Environment: BUILD_DIR (foresight's build, default <repo>/build), WORK
# (default $BUILD_DIR/viewer-bench), SEED (default 1), REPEATS (default 5),
# FLOOR, OUTPUT (default <repo>/docs/benchmarks.md), REALTIME (1: the openings run
# under SCHED_FIFO priority 50, `chrt -f 50`, needs root, so that other work on a
# shared machine cannot take Chromium's CPU; the section says so).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
work="${WORK:-$build_dir/viewer-bench}"
seed="${SEED:-1}"
repeats="${REPEATS:-5}"
output="${OUTPUT:-$root/docs/benchmarks.md}"
log() { echo "bench-viewer: $*" >&2; }
export PYTHONDONTWRITEBYTECODE=1

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
fs="$(foresight_binary "$build_dir" "$root" bench-viewer)"
invocation="scripts/bench-viewer.sh"
for v in SEED REPEATS FLOOR REALTIME; do
  if [ -n "${!v:-}" ]; then invocation="$v=$(printf '%q' "${!v}") $invocation"; fi
done

mkdir -p "$work"
floor="${FLOOR:-}"
if [ -z "$floor" ]; then
  log "generating and compiling the 200 x 200 m floor (seed $seed; minutes)"
  rm -rf "$work/floor_200m"
  "$PYTHON" "$root/scripts/generate_building.py" --width-m 200 --height-m 200 --seed "$seed" \
    -o "$work/floor_200m" 2>/dev/null
  floor="$work/floor_200m.fsm"
  "$fs" compile "$work/floor_200m/scenario.yaml" -o "$floor" -q
fi
start_ns=$(date +%s%N)
"$fs" view "$floor" -o "$work/floor.html" --name floor_200m -q
floor_view_ms=$(( ($(date +%s%N) - start_ns) / 1000000 ))

log "data/follow: policy, episode, pages"
"$fs" compile "$root/data/follow/scenario.yaml" -o "$work/follow.fsm" -q
"$fs" follow-train "$work/follow.fsm" -o "$work/follow.fsq" --episodes 300 --seed 1 -q > /dev/null
"$fs" follow-bench "$work/follow.fsm" --trajectories "$root/data/follow/trajectories.json" --policy "$work/follow.fsq" \
  --methods learned --runs 1 --seed 1 -q --json --episode-json "$work/follow-episode.json" > /dev/null
"$fs" view "$work/follow.fsm" -o "$work/follow-episode.html" --episode "$work/follow-episode.json" --name follow -q
"$fs" view "$work/follow.fsm" -o "$work/follow-policy.html" --episode "$work/follow-episode.json" \
  --policy "$work/follow.fsq" --name follow -q

log "data/find1: map and search episode pages"
"$fs" compile "$root/data/find1/scenario.yaml" -o "$work/find1.fsm" -q
"$fs" find-bench "$work/find1.fsm" --runs 1 --seed 1 --methods full -q --json \
  --episode-json "$work/search-episode.json" > /dev/null
"$fs" view "$work/find1.fsm" -o "$work/find1.html" -q
"$fs" view "$work/find1.fsm" -o "$work/find1-search.html" --episode "$work/search-episode.json" -q

realtime_runner bench-viewer
log "opening every page $repeats times in headless Chromium"
"${runner[@]}" "$PYTHON" "$root/scripts/viewer_bench.py" --output "$output" --command "$invocation" --repeats "$repeats" \
  --json "$work/viewer-bench.json" \
  --note "Inputs: the floor of \`scripts/generate_building.py --width-m 200 --height-m 200 --seed $seed\` (as in \"Building scale\"); data/follow with a 300-episode \`follow-train\` policy and \`follow-bench --episode-json\` run 0; data/find1 with \`find-bench --runs 1 --seed 1 --methods full --episode-json\`." \
  --note "Scheduling of the openings: $scheduling." \
  --note "Writing the floor's page (\`foresight view\`, load included) took $floor_view_ms ms (wall)." \
  "floor=$work/floor.html=200 × 200 m floor, map only" \
  "follow_episode=$work/follow-episode.html=data/follow, a follow-bench episode" \
  "follow_policy=$work/follow-policy.html=data/follow, the episode and its policy" \
  "find1=$work/find1.html=data/find1, map only" \
  "find1_search=$work/find1-search.html=data/find1, a find-bench episode"
log "done"
