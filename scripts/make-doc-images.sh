#!/usr/bin/env bash
# Regenerates the graph, visibility, route and team-search pictures in docs/images from
# the shipped environments and two real maps. Needs a built `foresight` (scripts/quickstart.sh builds it).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BUILD_DIR:-build}/tools/foresight
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for env in find1 find2 find3 follow known_a known_b; do
  "$bin" compile "data/$env/scenario.yaml" -o "$tmp/$env.fsm" -q
  "$bin" render "$tmp/$env.fsm" -o "docs/images/${env}_graph.png" -q
done
"$bin" render "$tmp/find1.fsm" -o docs/images/find1_node_visibility.png --node 23 -q
"$bin" compile docs/images/route_find1_cart.yaml -o "$tmp/find1_cart.fsm" -q
"$bin" route "$tmp/find1_cart.fsm" --from 4.5,2.5,0 --to 35.5,18 -o docs/images/route_find1_cart.png -q > /dev/null
# A team search (docs/team-search.md): three coordinated robots on find1, run 3 of seed 1, halfway.
"$bin" find-bench data/find1/scenario.yaml --runs 4 --seed 1 --robots 3 --episode-run 3 --episode-json "$tmp/team.json" \
  --json -q > /dev/null
"$bin" render "$tmp/find1.fsm" --team-episode "$tmp/team.json" --episode-step 12 -o docs/images/team_find1.png -q
shared=data/maps  # the real maps shipped with the repository
if [ -d "$shared" ]; then
  "$bin" compile "$shared/intel_lab/intel.yaml" -o "$tmp/intel.fsm" -q
  "$bin" render "$tmp/intel.fsm" -o docs/images/intel_lab_graph.png -q
  "$bin" compile "$shared/aws_small_house/map.yaml" -o "$tmp/house.fsm" -q
  "$bin" render "$tmp/house.fsm" -o docs/images/aws_small_house_graph.png -q
fi
ls -l docs/images >&2
