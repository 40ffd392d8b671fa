#!/usr/bin/env bash
# Following on any building map, with no hand-made scenario: picks K
# destinations spread over the map (farthest-point sampling over the charted nodes
# the robot can reach, scripts/pick_destinations.py), writes a scenario with
# the default robot, person and sensor, trains the default variant on walks
# generated from its person model and runs the paired benchmark. One command:
#
#   scripts/follow-real-map.sh data/maps/intel_lab/intel.yaml
#   BENCH=assist RUNS=100 scripts/follow-real-map.sh data/maps/intel_lab/intel.yaml
#
# Environment:
#   BUILD_DIR     build directory with the foresight binary (default: <repo>/build)
#   DESTINATIONS  K (default: 6)
#   BENCH         follow (default: `foresight follow-bench`) or assist (`foresight
#                 assist-bench`: find, follow, find again; docs/assist.md)
#   RUNS, SEED    paired runs (default: 420) and evaluation seed (default: 1)
#   OUT           where scenario.yaml, follow.fsq and bench.json go (default: a temporary folder)
#   INCLUDE_UNCHARTED  1: destinations may lie in uncharted space the map's thresholds read as
#                 free (the picking before; default 0: charted nodes only, scripts/pick_destinations.py)
# The benchmark JSON goes to stdout; progress to stderr.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -ne 1 ]; then
  echo "usage: scripts/follow-real-map.sh MAP.yaml" >&2
  exit 2
fi
map="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
if [ ! -f "$map" ]; then
  echo "follow-real-map: $1: no such map file" >&2
  exit 2
fi
build_dir="${BUILD_DIR:-$root/build}"
destinations="${DESTINATIONS:-6}"
runs="${RUNS:-420}"
seed="${SEED:-1}"
bench="${BENCH:-follow}"
case "$bench" in follow|assist) ;; *) echo "follow-real-map: BENCH=$bench must be follow or assist" >&2; exit 2 ;; esac
log() { echo "follow-real-map: $*" >&2; }

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "$build_dir" "$root" follow-real-map)"
if [ -n "${OUT:-}" ]; then
  out="$OUT"
  mkdir -p "$out"
else
  out="$(mktemp -d)"
  trap 'rm -rf "$out"' EXIT
fi

log "compiling $map without destinations"
"$foresight" compile "$map" -o "$out/bare.fsm" -q
"$foresight" export "$out/bare.fsm" --format json -o "$out/bare.json" -q
log "picking $destinations destinations"
pick_options=()
case "${INCLUDE_UNCHARTED:-0}" in
  0) ;;
  1) pick_options+=(--include-uncharted) ;;
  *) echo "follow-real-map: INCLUDE_UNCHARTED=${INCLUDE_UNCHARTED} must be 0 or 1" >&2; exit 2 ;;
esac
"$PYTHON" "$root/scripts/pick_destinations.py" --graph "$out/bare.json" --map "$map" --count "$destinations" \
  "${pick_options[@]}" > "$out/scenario.yaml"
log "training the default variant (walks generated from the person model, seed 1)"
"$foresight" follow-train "$out/scenario.yaml" -o "$out/follow.fsq" --seed 1 -q > /dev/null
log "$bench-bench: $runs paired runs, seed $seed"
"$foresight" "$bench-bench" "$out/scenario.yaml" --policy "$out/follow.fsq" --runs "$runs" --seed "$seed" --json -q \
  | tee "$out/bench.json"
