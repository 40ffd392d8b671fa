#!/usr/bin/env bash
# Building scale (docs/benchmarks.md, "Building scale"): how compile, load and
# the runtime's steps grow from find1's size to a 200 x 200 m floor. One command:
#
#   scripts/bench-building-scale.sh
#
# 1. Generates the floors with scripts/generate_building.py (10 m rooms at
#    5 cm, seed SEED): about 1, 4, 16 and 64 times data/find1's area
#    (30, 60, 120, 230 m square), and the 200 x 200 m floor.
# 2. Compiles each in a fresh process (`foresight compile --json`: seconds per
#    stage, peak memory, artifact size) and loads it three times
#    (`foresight info --json`: load seconds, peak memory).
# 3. Runs benchmarks/building_bench on the compiled floors (load, a limited
#    and a full decision, an HMM step, a FollowSession step; Google Benchmark,
#    REPETITIONS repetitions).
# 4. Writes the section with scripts/building_scale_to_markdown.py (growth
#    exponents fitted there). Every number in it comes from these runs.
#
# Environment:
#   BUILD_DIR        foresight binary's build (default <repo>/build)
#   BENCH_BUILD_DIR  Release build with benchmarks (default <repo>/build-bench; configured and built if needed)
#   WORK             floors and results (default $BENCH_BUILD_DIR/building)
#   SEED             generator seed (default 1); REPETITIONS (default 3)
#   OUTPUT           markdown file (default <repo>/docs/benchmarks.md)
#   REALTIME         1: compile, info and building_bench run under SCHED_FIFO priority 50
#                    (`chrt -f 50`, needs root), so that other work on a shared machine
#                    cannot take their CPU; the section says so
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
bench_dir="${BENCH_BUILD_DIR:-$root/build-bench}"
work="${WORK:-$bench_dir/building}"
seed="${SEED:-1}"
repetitions="${REPETITIONS:-3}"
output="${OUTPUT:-$root/docs/benchmarks.md}"
log() { echo "bench-building-scale: $*" >&2; }

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "$build_dir" "$root" bench-building-scale)"
if [ ! -x "$bench_dir/benchmarks/building_bench" ]; then
  log "building benchmarks/building_bench in $bench_dir (Release)"
  cmake -S "$root" -B "$bench_dir" -DCMAKE_BUILD_TYPE=Release -DFORESIGHT_BUILD_TESTS=OFF \
    -DFORESIGHT_BUILD_BENCHMARKS=ON > /dev/null
  cmake --build "$bench_dir" -j"$(nproc)" --target building_bench >&2
fi

realtime_runner bench-building-scale
[ "${REALTIME:-0}" = 1 ] || scheduling=""  # the section names the scheduling only when it was real-time

rm -rf "$work"
mkdir -p "$work/floors" "$work/compiled"
# name:side_m (square floors)
floors="floor_1x:30 floor_4x:60 floor_16x:120 floor_64x:230 floor_200m:200"
for spec in $floors; do
  name="${spec%%:*}"
  side="${spec##*:}"
  log "$name: generating a ${side} x ${side} m floor"
  "$PYTHON" "$root/scripts/generate_building.py" --width-m "$side" --height-m "$side" --seed "$seed" \
    -o "$work/floors/$name" 2>/dev/null
  log "$name: compiling"
  "${runner[@]}" "$foresight" compile "$work/floors/$name/scenario.yaml" -o "$work/compiled/$name.fsm" --quiet --json \
    > "$work/$name.compile.json"
  for k in 1 2 3; do
    "${runner[@]}" "$foresight" info "$work/compiled/$name.fsm" --json > "$work/$name.info$k.json"
  done
done
log "running building_bench (REPETITIONS=$repetitions)"
FORESIGHT_BUILDING_DIR="$work/compiled" "${runner[@]}" "$bench_dir/benchmarks/building_bench" \
  --benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true \
  --benchmark_out_format=json --benchmark_out="$work/building_bench.json" >&2
"$PYTHON" "$root/scripts/building_scale_to_markdown.py" --work "$work" --floors "$floors" --seed "$seed" \
  --foresight "$foresight" --scheduling "$scheduling" --output "$output"
log "wrote $output"
