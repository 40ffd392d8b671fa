#!/usr/bin/env bash
# Following's training at building scale (docs/benchmarks.md, "Follow training
# at building scale"; issue 32, item 1: on the 200 x 200 m floor `follow-train`
# in < 30 min on 2 cores with peak RSS < 1 GB and a policy < 100 MB, on the
# 120 m floor in < 20 min). One command:
#
#   REALTIME=1 scripts/bench-follow-train-scale.sh
#
# 1. Generates the floors with scripts/generate_building.py (as
#    scripts/bench-building-scale.sh does: 10 m rooms at 5 cm, seed SEED) and
#    compiles them.
# 2. Trains the default variant on each, one Q-table per start destination,
#    on walks generated from the floor's person model:
#    `/usr/bin/time -v foresight follow-train FLOOR.fsm -o FLOOR.fsq --threads THREADS --json`
#    (wall time, CPU time and peak resident memory from /usr/bin/time).
# 3. Writes the section with scripts/follow_train_scale_to_markdown.py; every
#    number in it comes from these runs.
#
# Environment:
#   BUILD_DIR  foresight binary's build (default <repo>/build)
#   WORK       floors and results (default $BUILD_DIR/follow-train-scale)
#   SEED       generator seed (default 1)
#   THREADS    follow-train --threads (default 2)
#   EPISODES   follow-train --episodes (default: follow-train's own, 4000 per table); fewer
#              makes the section extrapolate the full run, and say so
#   FLOORS     name:side_m pairs (default "floor_120m:120 floor_200m:200")
#   OUTPUT     markdown file (default <repo>/docs/benchmarks.md)
#   REALTIME   1: follow-train runs under SCHED_FIFO priority 50 (`chrt -f 50`, needs root),
#              so that other work on a shared machine cannot take its CPU; the section says so
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
work="${WORK:-$build_dir/follow-train-scale}"
seed="${SEED:-1}"
threads="${THREADS:-2}"
episodes="${EPISODES:-}"
floors="${FLOORS:-floor_120m:120 floor_200m:200}"
output="${OUTPUT:-$root/docs/benchmarks.md}"
log() { echo "bench-follow-train-scale: $*" >&2; }

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "$build_dir" "$root" bench-follow-train-scale)"
[ -x /usr/bin/time ] || { log "/usr/bin/time not found (Debian package 'time')"; exit 2; }
realtime_runner bench-follow-train-scale
[ "${REALTIME:-0}" = 1 ] || scheduling=""

episode_args=()
[ -z "$episodes" ] || episode_args=(--episodes "$episodes")
rm -rf "$work"
mkdir -p "$work"
for spec in $floors; do
  name="${spec%%:*}"
  side="${spec##*:}"
  log "$name: generating a ${side} x ${side} m floor and compiling it"
  "$PYTHON" "$root/scripts/generate_building.py" --width-m "$side" --height-m "$side" --seed "$seed" \
    -o "$work/$name" 2> /dev/null
  "$foresight" compile "$work/$name/scenario.yaml" -o "$work/$name.fsm" --quiet
  "$foresight" info "$work/$name.fsm" --json > "$work/$name.info.json"
  log "$name: follow-train (--threads $threads${episodes:+, --episodes $episodes})"
  "${runner[@]}" /usr/bin/time -v -o "$work/$name.time.txt" "$foresight" follow-train "$work/$name.fsm" \
    -o "$work/$name.fsq" --threads "$threads" "${episode_args[@]}" --json -q > "$work/$name.train.json"
done
"$PYTHON" "$root/scripts/follow_train_scale_to_markdown.py" --work "$work" --floors "$floors" --seed "$seed" \
  --threads "$threads" --scheduling "$scheduling" --output "$output"
log "wrote $output"
