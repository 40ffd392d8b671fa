#!/usr/bin/env bash
# The results table of docs/team-search.md: `foresight find-bench --robots K`
# (K = 2 and 3) on the finding floors and the following validation floors,
# RUNS paired runs each, seed 1, no time limit; prints a markdown table
# (mean search time per method, speed-up over one `limited` robot on the
# same episodes, paired p values of coordinated against shared and
# independent, and the share of episodes in which a robot saw the person
# from its start). The JSON files stay in OUT.
#
# Usage: scripts/team-results.sh
# Environment: BUILD_DIR (default <repo>/build), RUNS (default 1000),
#   ENVS (default "find1 find2 find3 follow_b follow_c follow_d"),
#   OUT (default /tmp/foresight-team-results), THREADS (default 2).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/lib.sh"
fs="${BUILD_DIR:-$root/build}/tools/foresight"
[ -x "$fs" ] || { echo "team-results: $fs not built" >&2; exit 2; }
runs="${RUNS:-1000}"
envs="${ENVS:-find1 find2 find3 follow_b follow_c follow_d}"
out="${OUT:-/tmp/foresight-team-results}"
threads="${THREADS:-2}"
mkdir -p "$out"
for e in $envs; do
  for k in 2 3; do
    echo "team-results: $e, $k robots, $runs runs" >&2
    "$fs" find-bench "$root/data/$e/scenario.yaml" --runs "$runs" --seed 1 --robots "$k" --threads "$threads" \
      --json -q > "$out/$e-k$k.json.tmp"
    mv "$out/$e-k$k.json.tmp" "$out/$e-k$k.json"
  done
done
"$PYTHON" - "$out" $envs <<'PY'
import json, sys
out, envs = sys.argv[1], sys.argv[2:]
print("| environment | robots | coordinated s | shared s | independent s | one robot (limited) s "
      "| coordinated vs one robot | p coord.-shared | p coord.-indep. | found at the start |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for e in envs:
    for k in (2, 3):
        j = json.load(open(f"{out}/{e}-k{k}.json"))
        m = j["methods"]
        p = {(t["a"], t["b"]): t["p"] for t in j["paired_t_tests"]}
        print(f"| {e} | {k} | {m['coordinated']['mean_search_s']:.1f} | {m['shared']['mean_search_s']:.1f} "
              f"| {m['independent']['mean_search_s']:.1f} | {m['limited']['mean_search_s']:.1f} "
              f"| {m['coordinated']['speedup_vs_one_robot']:.2f}× "
              f"| {p[('coordinated', 'shared')]:.2g} | {p[('coordinated', 'independent')]:.2g} "
              f"| {m['coordinated']['found_at_start_pct']:.1f} % |")
print(f"\n{j['runs']} paired runs per row, seed 1, no switch to greedy; every method meets the same person "
      "walks, robot 0 starts where the one robot starts.")
PY
