#!/usr/bin/env bash
# Learned habits on a real building map (docs/habits.md, "On real maps"):
# picks 5 destinations (scripts/pick_destinations.py), gives them non-uniform
# habits (seeded, P(b | a) proportional to u^3 + 0.02), simulates 200 walkers
# to learn from and 500 others to replay, and compares each transition form
# (auto, counted, balanced) with the uniform twin on the replayed walkers.
#
#   scripts/habits-real-map.sh data/maps/intel_lab/intel.yaml
#
# Environment: BUILD_DIR (default <repo>/build), RUNS (default 2000), OUT
# (default a temporary folder). Prints one line per form; JSON files in OUT.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
map="$(realpath "${1:?usage: scripts/habits-real-map.sh MAP.yaml}")"
runs="${RUNS:-2000}"
# shellcheck source=lib.sh
source "$root/scripts/lib.sh"
foresight="$(foresight_binary "${BUILD_DIR:-$root/build}" "$root" habits-real-map)"
if [ -n "${OUT:-}" ]; then out="$OUT"; mkdir -p "$out"; else out="$(mktemp -d)"; trap 'rm -rf "$out"' EXIT; fi
log() { echo "habits-real-map: $*" >&2; }

log "compiling $map, picking 5 destinations"
"$foresight" compile "$map" -o "$out/bare.fsm" -q
"$foresight" export "$out/bare.fsm" --format json -o "$out/bare.json" -q
"$PYTHON" "$root/scripts/pick_destinations.py" --graph "$out/bare.json" --map "$map" --count 5 > "$out/base.yaml"
"$PYTHON" - "$out/base.yaml" "$out/truth.yaml" <<'PY'
import random, re, sys
import yaml
text = open(sys.argv[1]).read()
names = [d["name"] for d in yaml.safe_load(text)["destinations"]]
rnd = random.Random(5)
rows = []
for a in names:
    w = {b: rnd.random() ** 3 + 0.02 for b in names if b != a}
    total = sum(w.values())
    ps = [round(v / total, 6) for v in w.values()]
    ps[-1] = round(1 - sum(ps[:-1]), 6)
    rows.append(f"  {a}: {{" + ", ".join(f"{b}: {p:.6f}" for b, p in zip(w, ps)) + "}")
text = re.sub(r"(?ms)^transitions:.*?(?=^\S|\Z)", "", text)
open(sys.argv[2], "w").write(text.rstrip("\n") + "\ntransitions:\n" + "\n".join(rows) + "\n")
PY
log "simulating walkers: 200 to learn from (seed 11), 500 to replay (seed 21)"
"$foresight" simulate-walks "$out/truth.yaml" -o "$out/learn.csv" --people 200 --visits 5 --seed 11 -q > /dev/null
"$foresight" simulate-walks "$out/truth.yaml" -o "$out/replay.csv" --people 500 --visits 5 --seed 21 -q > /dev/null
for form in auto counted balanced; do
  "$foresight" learn-habits "$out/truth.yaml" "$out/learn.csv" -o "$out/$form.yaml" --transitions "$form" --json -q \
    > "$out/learn-$form.json"
done
awk 'BEGIN { skip = 0 } /^transitions:/ { skip = 1; next } skip && /^[^ #]/ { skip = 0 } !skip' "$out/auto.yaml" \
  > "$out/uniform.yaml"
for form in auto counted balanced; do
  log "find-bench $form against uniform transitions, $runs episodes"
  "$foresight" find-bench "$out/$form.yaml" --runs "$runs" --seed 1 --replay "$out/replay.csv" \
    --against "$out/uniform.yaml" --json -q > "$out/$form-vs-uniform.json"
done
"$PYTHON" - "$out" "$map" <<'PY'
import json, math, sys
import yaml
out, source = sys.argv[1], sys.argv[2]
with open(out + "/truth.yaml") as f:
    truth = [(float(d["x"]), float(d["y"])) for d in yaml.safe_load(f)["destinations"]]
learned = json.load(open(out + "/learn-auto.json"))
far = max(min(math.dist(t, (d["x"], d["y"])) for d in learned["destinations"]) for t in truth)
print(f"{source}: {len(truth)} destinations, {len(learned['destinations'])} learned, the farthest true one "
      f"{far:.2f} m from a learned one; {learned['walks']} walks; auto chose {learned['transitions_form']}")
for form in ["auto", "counted", "balanced"]:
    d = json.load(open(f"{out}/{form}-vs-uniform.json"))
    print(f"  {form} vs uniform: " + "; ".join(
        f"{m} {d['methods'][m]['mean_search_s']:.1f} s vs {d['against']['methods'][m]['mean_search_s']:.1f} s "
        f"(Δ {d['against']['methods'][m]['mean_difference_s']:+.2f} s, p {d['against']['methods'][m]['by_start_walk']['p']:.2g})"
        for m in d["methods"]))
PY
