#!/usr/bin/env bash
# ctest cluster.gnu_parallel: docs/cluster.md's GNU parallel one-liner, three
# find-bench shards side by side and their merge, must give the unsharded
# --json byte for byte. Exit 77 (skipped) only when `parallel` is missing.
# usage: parallel_shards_test.sh FORESIGHT_BINARY SCENARIO.yaml
set -euo pipefail
foresight=$1
scenario=$2
if ! command -v parallel > /dev/null; then
  echo "cluster.gnu_parallel: skipped: GNU parallel is not installed (scripts/install-deps.sh installs it)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$foresight" compile "$scenario" -o "$work/find1.fsm" --quiet
args=(find-bench "$work/find1.fsm" --name find1 --runs 9 --seed 4 --max-time 900 --quiet --threads 1)
"$foresight" "${args[@]}" --json > "$work/whole.json"
# The one-liner of docs/cluster.md, with this test's arguments.
parallel -j 3 --halt now,fail=1 "$foresight" "${args[@]}" --shard {}/3 -o "$work/part-{}.json" ::: 1 2 3
"$foresight" merge "$work"/part-*.json -o "$work/merged.json" --quiet
if ! cmp -s "$work/whole.json" "$work/merged.json"; then
  echo "cluster.gnu_parallel: the merge of 3 parallel shards differs from the unsharded run:"
  diff "$work/whole.json" "$work/merged.json" | head -20
  exit 1
fi
echo "cluster.gnu_parallel: 3 shards via parallel, merged == unsharded"
