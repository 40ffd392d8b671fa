#!/usr/bin/env bash
# Builds the Google Benchmark programs (Release, no tests), runs every
# benchmarks/*_bench.cpp program with JSON output and regenerates
# docs/benchmarks.md from the JSON (scripts/benchmarks_to_markdown.py):
# compile_bench -> Targets, Shared building maps, Growth sections;
# finding_bench -> Finding section.
#
# Usage: scripts/run-benchmarks.sh [extra Google Benchmark flags...]
#   e.g. scripts/run-benchmarks.sh --benchmark_filter=Find1
#   (a program whose benchmarks the filter skips contributes nothing)
# Environment:
#   BENCHES      programs to run, space-separated (default: every benchmarks/*_bench.cpp),
#                e.g. BENCHES=finding_bench (the report then holds only their sections:
#                set OUTPUT elsewhere to keep docs/benchmarks.md whole)
#   BUILD_DIR    build directory (default: <repo>/build-bench)
#   REPETITIONS  repetitions per benchmark (default: 3)
#   JOBS         parallel build jobs (default: nproc)
#   OUTPUT       markdown file (default: <repo>/docs/benchmarks.md)
#   REALTIME     1: run the programs (not the build) under SCHED_FIFO priority 50
#                (`chrt -f 50`, needs root), so that other work on a shared machine
#                cannot take their CPU (the kernel's real-time throttle still leaves
#                it 5 %); the report says so. Default 0: normal scheduling.
# Progress goes to stderr; the JSON results stay in $BUILD_DIR/benchmark-results/.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build-bench}"
repetitions="${REPETITIONS:-3}"
jobs="${JOBS:-$(nproc)}"
output="${OUTPUT:-$root/docs/benchmarks.md}"

log() { echo "run-benchmarks: $*" >&2; }

# The command line as the user would type it again (for the report).
invocation="scripts/run-benchmarks.sh"
for a in "$@"; do invocation+=" $(printf '%q' "$a")"; done
for v in BENCHES BUILD_DIR REPETITIONS JOBS OUTPUT REALTIME; do
  if [ -n "${!v:-}" ]; then invocation="$v=$(printf '%q' "${!v}") $invocation"; fi
done

benches=()
if [ -n "${BENCHES:-}" ]; then
  for b in $BENCHES; do
    if [ ! -e "$root/benchmarks/$b.cpp" ]; then
      log "BENCHES: no benchmarks/$b.cpp"
      exit 2
    fi
    benches+=("$b")
  done
else
  for src in "$root"/benchmarks/*_bench.cpp; do
    [ -e "$src" ] || continue
    benches+=("$(basename "$src" .cpp)")
  done
fi
if [ ${#benches[@]} -eq 0 ]; then
  log "no benchmarks/*_bench.cpp found"
  exit 1
fi

cached_type=""
if [ -f "$build_dir/CMakeCache.txt" ]; then
  cached_type="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build_dir/CMakeCache.txt")"
fi
if [ "$cached_type" != "Release" ]; then
  log "configuring $build_dir (Release, no tests)"
fi
# Always (re)configure: the benchmark programs are globbed, so a new one needs it.
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DFORESIGHT_BUILD_TESTS=OFF \
  -DFORESIGHT_BUILD_BENCHMARKS=ON > /dev/null
log "building ${benches[*]} in $build_dir (-j$jobs)"
cmake --build "$build_dir" -j"$jobs" --target "${benches[@]}" >&2

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
realtime_runner run-benchmarks

results="$build_dir/benchmark-results"
mkdir -p "$results"
rm -f "$results"/*.json
json_files=()
bench_commands=()
for b in "${benches[@]}"; do
  bin="$build_dir/benchmarks/$b"
  json="$results/$b.json"
  args=(--benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true
        --benchmark_out_format=json --benchmark_out="$json" "$@")
  log "running $b (console progress below, JSON to $json)"
  # Console table on stderr for progress; the JSON file is what the report uses.
  "${runner[@]}" "$bin" --benchmark_format=console "${args[@]}" >&2
  # Google Benchmark leaves the file empty when the filter matched nothing.
  if [ ! -s "$json" ]; then
    log "$b ran no benchmark; left out of the report"
    continue
  fi
  json_files+=("$json")
  bench_commands+=(--bench-command "benchmarks/$b ${args[*]/#--benchmark_out=*/--benchmark_out=$b.json}")
done

if [ ${#json_files[@]} -eq 0 ]; then
  log "no benchmark ran; $output left unchanged"
  exit 1
fi

source_rev=""
if rev="$(git -C "$root" rev-parse --short HEAD 2>/dev/null)"; then
  source_rev="git commit $rev (working tree may differ)"
fi

log "writing $output"
python3 "$root/scripts/benchmarks_to_markdown.py" \
  --command "$invocation" "${bench_commands[@]}" \
  --nproc "$(nproc)" --build-type Release --source "$source_rev" --scheduling "$scheduling" \
  --output "$output" "${json_files[@]}"
log "done"
