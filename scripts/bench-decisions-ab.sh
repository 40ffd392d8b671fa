#!/usr/bin/env bash
# Search decisions, an older revision against this one (docs/benchmarks.md,
# "Search decisions against an older revision"; issue 37's check). One command:
#
#   REALTIME=1 scripts/bench-decisions-ab.sh
#
# 1. Builds OLD_REV's `foresight` in a git worktree (or takes OLD_FORESIGHT).
# 2. Each binary compiles data/find1 and the 200 x 200 m floor of "Building
#    scale" (scripts/generate_building.py --width-m 200 --height-m 200 --seed 1)
#    itself: the artifact formats differ between revisions.
# 3. ROUNDS rounds; in each, for `full` and then `limited`, the old binary and
#    then this one run `find-bench MAP.fsm --runs R --seed 1 --threads 1
#    --methods M --time-decisions --json` (find1 300 runs, the floor 20 runs),
#    alternating, so that a busy spell hits both. The section reports each
#    binary's best `mean_decision_us` (what a user sees: the whole decision,
#    timed inside find-bench), every run, the ratio of the bests, the machine's
#    load average, and whether both gave the same mean search time.
#
# Environment:
#   OLD_REV        revision to compare with (default 3d271fe, before issue 37)
#   OLD_FORESIGHT  an already built foresight binary of OLD_REV (skips the build)
#   BUILD_DIR      this revision's build (default <repo>/build)
#   WORK           worktree, maps and results (default <repo>/build-bench/decisions-ab)
#   ROUNDS         alternating rounds (default 5)
#   OUTPUT         markdown file (default <repo>/docs/benchmarks.md)
#   REALTIME       1: the find-bench runs (not the builds or compiles) run under
#                  SCHED_FIFO priority 50 (`chrt -f 50`, needs root)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
work="${WORK:-$root/build-bench/decisions-ab}"
old_rev="${OLD_REV:-3d271fe}"
rounds="${ROUNDS:-5}"
output="${OUTPUT:-$root/docs/benchmarks.md}"
log() { echo "bench-decisions-ab: $*" >&2; }

# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { log "ROUNDS must be a positive integer, not '$rounds'"; exit 2; }
new="$(foresight_binary "$build_dir" "$root" bench-decisions-ab)"
mkdir -p "$work"
if [ -n "${OLD_FORESIGHT:-}" ]; then
  old="$OLD_FORESIGHT"
  [ -x "$old" ] || { log "OLD_FORESIGHT: $old is not an executable"; exit 2; }
else
  git -C "$root" rev-parse --verify --quiet "$old_rev^{commit}" > /dev/null ||
    { log "OLD_REV: $old_rev is not a commit of $root"; exit 2; }
  if [ ! -d "$work/old-src" ]; then
    log "checking out $old_rev in $work/old-src"
    git -C "$root" worktree add --detach "$work/old-src" "$old_rev" >&2
  fi
  old="$(foresight_binary "$work/old-src/build" "$work/old-src" bench-decisions-ab)"
fi
new_rev="$(git -C "$root" rev-parse --short HEAD)"
old_label="$(git -C "$root" rev-parse --short "$old_rev" 2> /dev/null || echo "$old_rev")"
[ -n "${OLD_FORESIGHT:-}" ] && old_label="$old_rev ($OLD_FORESIGHT)"

realtime_runner bench-decisions-ab
[ "${REALTIME:-0}" = 1 ] || scheduling=""

if [ ! -f "$work/floor_200m/scenario.yaml" ]; then
  log "generating the 200 x 200 m floor"
  "$PYTHON" "$root/scripts/generate_building.py" --width-m 200 --height-m 200 --seed 1 -o "$work/floor_200m" 2> /dev/null
fi
for which in old new; do
  bin="$old"
  [ "$which" = new ] && bin="$new"
  log "compiling the maps with the $which binary"
  "$bin" compile "$root/data/find1/scenario.yaml" -o "$work/find1.$which.fsm" --quiet
  "$bin" compile "$work/floor_200m/scenario.yaml" -o "$work/floor_200m.$which.fsm" --quiet
done

runs_file="$work/runs.tsv"
printf 'round\tmap\tmethod\tbinary\tmean_decision_us\tmean_search_s\tload1\n' > "$runs_file.tmp"
for round in $(seq 1 "$rounds"); do
  for method in full limited; do
    for which in old new; do
      bin="$old"
      [ "$which" = new ] && bin="$new"
      for spec in find1:300 floor_200m:20; do
        map="${spec%%:*}"
        runs="${spec##*:}"
        log "round $round/$rounds: $map $method ($which)"
        load1="$(cut -d' ' -f1 /proc/loadavg)"
        "${runner[@]}" "$bin" find-bench "$work/$map.$which.fsm" --runs "$runs" --seed 1 --threads 1 \
          --methods "$method" --time-decisions --json --quiet > "$work/run.json"
        "$PYTHON" - "$work/run.json" "$round" "$map" "$method" "$which" "$load1" >> "$runs_file.tmp" <<'PY'
import json, sys
path, rnd, m, method, which, load1 = sys.argv[1:]
r = json.load(open(path))["methods"][method]
print(f"{rnd}\t{m}\t{method}\t{which}\t{r['mean_decision_us']}\t{r['mean_search_s']}\t{load1}")
PY
      done
    done
  done
done
mv "$runs_file.tmp" "$runs_file"
"$PYTHON" "$root/scripts/decisions_ab_to_markdown.py" --runs "$runs_file" --old "$old_label" --new "$new_rev" \
  --scheduling "$scheduling" --output "$output"
log "wrote $output"
