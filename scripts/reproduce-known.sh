#!/usr/bin/env bash
# Reproduces the chapter-4 results of the dissertation (Table 1: following
# with known poses) on data/known_a and data/known_b and regenerates the
# chapter-4 section of docs/results.md (between <!-- chapter4:begin --> and
# <!-- chapter4:end -->, appended at the end when absent). One command:
#
#   scripts/reproduce-known.sh
#
# For every seed, both maps and both readings of the segment orientation
# (4.4.2: `--orientation literal`, [0°, 60°] counter-clockwise, and
# `--orientation symmetric`, ±60°): `foresight known-bench --json`
# (trajectories, predictor, one SARSA(λ) Q-table per start location, 250
# paired runs per test trajectory), once with ε = 0.05 at execution (Table 1)
# and once with ε = 0 (a diagnostic), into <env>-<reading>-seed<S>.json and
# <env>-<reading>-seed<S>-eps0.json; on known_a with the main seed and
# known-bench's default reading also the picture of one detour episode
# (docs/images/known_a_detour_episode.png). Every number in the section comes
# from the JSON files written here (scripts/results_known_to_markdown.py).
# Takes a few minutes.
#
# Environment:
#   BUILD_DIR   build directory with the foresight binary (default: <repo>/build;
#               configured as Release and built when the binary is missing)
#   RUNS        runs per test trajectory (default: 250, as the dissertation)
#   SEED        main seed: the detailed table and the picture (default: 1)
#   SEEDS       seeds averaged in Table 1 (default: 1 2 3 4 5 6 7 8 9 10)
#   THREADS     worker threads (default: nproc; the results do not depend on it)
#   RESULTS_DIR keep the JSON files here (default: <repo>/docs/results/known)
#   OUTPUT      markdown file (default: <repo>/docs/results.md)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
runs="${RUNS:-250}"
seed="${SEED:-1}"
seeds="${SEEDS:-1 2 3 4 5 6 7 8 9 10}"
threads="${THREADS:-$(nproc)}"
output="${OUTPUT:-$root/docs/results.md}"
image_rel="images/known_a_detour_episode.png"
image="$root/docs/$image_rel"

log() { echo "reproduce-known: $*" >&2; }

invocation="scripts/reproduce-known.sh"
for v in RUNS SEED SEEDS; do
  if [ -n "${!v:-}" ]; then invocation="$v=$(printf '%q' "${!v}") $invocation"; fi
done

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "$build_dir" "$root" reproduce-known)"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
results="${RESULTS_DIR:-$root/docs/results/known}"
mkdir -p "$results"

all_seeds="$seed"
for s in $seeds; do
  [ "$s" = "$seed" ] || all_seeds="$all_seeds $s"
done
readings="literal symmetric"
# The reading known-bench uses without --orientation (it draws the picture
# and gets the detailed tables), as the binary reports it.
default_reading="$("$foresight" known-bench "$root/data/known_a" --runs-per-trajectory 1 --episodes 1 --json -q |
  "$PYTHON" -c 'import json, sys; print(json.load(sys.stdin)["trajectories"]["segment_orientation"])')"
case " $readings " in
  *" $default_reading "*) ;;
  *) log "known-bench's default reading '$default_reading' is not one of: $readings"; exit 1 ;;
esac
for reading in $readings; do
  for env in known_a known_b; do
    for s in $all_seeds; do
      extra=()
      if [ "$env" = known_a ] && [ "$s" = "$seed" ] && [ "$reading" = "$default_reading" ]; then
        extra=(--episode-image "$work/episode.png")
      fi
      log "$env $reading seed $s"
      "$foresight" known-bench "$root/data/$env" --runs-per-trajectory "$runs" --seed "$s" --threads "$threads" \
        --orientation "$reading" --json -q "${extra[@]}" > "$results/$env-$reading-seed$s.json"
      "$foresight" known-bench "$root/data/$env" --runs-per-trajectory "$runs" --seed "$s" --threads "$threads" \
        --orientation "$reading" --execution-epsilon 0 --json -q > "$results/$env-$reading-seed$s-eps0.json"
    done
  done
done

"$PYTHON" "$root/scripts/results_known_to_markdown.py" "$results" --seeds "$seeds" --main-seed "$seed" \
  --readings "$readings" --default-reading "$default_reading" \
  --invocation "$invocation" --image "$image_rel" > "$work/section.md"

mkdir -p "$(dirname "$image")"
mv "$work/episode.png" "$image.tmp" && mv "$image.tmp" "$image"

# Replace only what lies between the markers (append them when absent);
# written to a temporary file and renamed.
"$PYTHON" - "$output" "$work/section.md" <<'PY'
import os, sys
path, section = sys.argv[1], open(sys.argv[2]).read()
begin, end = "<!-- chapter4:begin -->", "<!-- chapter4:end -->"
text = open(path).read() if os.path.exists(path) else ""
if begin not in text or end not in text:
    text = text.rstrip("\n") + "\n\n" + begin + "\n" + end + "\n"
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
tmp = path + ".tmp"
with open(tmp, "w") as f:
    f.write(head + begin + "\n" + section + end + tail)
os.replace(tmp, path)
PY
log "wrote the chapter-4 section of $output and $image"
