#!/usr/bin/python3
"""Writes a scenario.yaml with COUNT destinations spread over a compiled map.

Reads `foresight export --format json` of a map compiled without
destinations. Destinations are graph nodes of the largest component of
robot- and human-passable edges, chosen by farthest-point sampling
(Euclidean): the first is the candidate farthest from the candidates' centroid,
each next one the node farthest from those chosen. Deterministic: ties go to
the lower node id. Used by scripts/follow-real-map.sh.

Only charted nodes are candidates: nodes whose map cell is free by the value
map_saver writes for free space, not just by the map's thresholds. A map whose
free_thresh lies above the occupancy of map_saver's unknown grey (205, occupancy
0.196) reads its uncharted margin as free, as nav2 does; farthest-point
sampling then goes for that margin's far corners, outside the building's walls,
where nobody starts or stops a walk (docs/following-analysis.md, "aws_hospital:
destinations outside the building").
"""
import argparse
import json
import math
import os
import sys

import yaml

# The occupancy of map_saver's unknown grey 205: a cell at or above it was not
# seen free, whatever the map's free_thresh says.
UNCHARTED_OCCUPANCY = 1.0 - 205.0 / 255.0


def charted_test(map_yaml):
    """A function (x, y) -> whether the map shows the cell as seen free."""
    with open(map_yaml) as f:
        meta = yaml.safe_load(f)
    from PIL import Image  # python3-pil, installed by scripts/install-deps.sh

    image = Image.open(os.path.join(os.path.dirname(map_yaml), meta["image"]))
    mode = meta.get("mode", "trinary")
    has_alpha = image.mode in ("RGBA", "LA", "PA") or (image.mode == "P" and "transparency" in image.info)
    image = image.convert("RGBA")
    width, height = image.size
    pixels = image.load()
    resolution = float(meta["resolution"])
    origin_x, origin_y = float(meta["origin"][0]), float(meta["origin"][1])
    yaw = float(meta["origin"][2]) if len(meta["origin"]) > 2 else 0.0
    negate = int(meta.get("negate", 0))

    def charted(x, y):
        # The inverse of the origin's rotation about the lower-left corner.
        dx, dy = x - origin_x, y - origin_y
        u = math.cos(yaw) * dx + math.sin(yaw) * dy
        v = -math.sin(yaw) * dx + math.cos(yaw) * dy
        col, row = int(u / resolution), height - 1 - int(v / resolution)
        if not (0 <= col < width and 0 <= row < height):
            return False
        r, g, b, alpha = pixels[col, row]
        if mode == "raw":
            return round((r + g + b) / 3.0) == 0
        channels = [r, g, b] + ([alpha] if has_alpha and mode == "trinary" else [])
        shade = sum(channels) / (255.0 * len(channels))
        occupancy = shade if negate else 1.0 - shade
        return occupancy < UNCHARTED_OCCUPANCY - 1e-9
    return charted


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--graph", required=True, help="foresight export --format json of the bare map")
    ap.add_argument("--map", required=True, help="the map file the scenario names")
    ap.add_argument("--count", type=int, default=6)
    ap.add_argument("--include-uncharted", action="store_true",
                    help="pick over every node, as before the charted rule (to reproduce older scenarios)")
    a = ap.parse_args()
    if a.count < 2:
        sys.exit("pick_destinations: --count must be at least 2")
    g = json.load(open(a.graph))
    nodes = {n["id"]: (n["x"], n["y"]) for n in g["nodes"]}
    adjacent = {k: [] for k in nodes}
    for e in g["edges"]:
        if e["robot"] and e["human"]:
            adjacent[e["u"]].append(e["v"])
            adjacent[e["v"]].append(e["u"])
    seen, best = set(), []
    for start in sorted(nodes):
        if start in seen:
            continue
        component, stack = [], [start]
        seen.add(start)
        while stack:
            k = stack.pop()
            component.append(k)
            for j in adjacent[k]:
                if j not in seen:
                    seen.add(j)
                    stack.append(j)
        if len(component) > len(best):
            best = sorted(component)
    if len(best) < a.count:
        sys.exit(f"pick_destinations: {a.graph}: the largest drivable component has {len(best)} nodes, fewer than {a.count}")
    charted = charted_test(a.map)
    candidates = best if a.include_uncharted else [k for k in best if charted(*nodes[k])]
    charted_only = not a.include_uncharted
    if len(candidates) < a.count:
        print(f"pick_destinations: {a.map}: only {len(candidates)} charted nodes of {len(best)}; picking over all",
              file=sys.stderr)
        candidates, charted_only = best, False
    elif len(candidates) < len(best):
        print(f"pick_destinations: {a.map}: {len(best) - len(candidates)} of {len(best)} nodes lie in uncharted "
              "space the map's thresholds read as free; destinations are picked from the other "
              f"{len(candidates)}", file=sys.stderr)
    best = candidates
    cx = sum(nodes[k][0] for k in best) / len(best)
    cy = sum(nodes[k][1] for k in best) / len(best)
    far = lambda p, q: math.hypot(p[0] - q[0], p[1] - q[1])
    chosen = [max(best, key=lambda k: (far(nodes[k], (cx, cy)), -k))]
    while len(chosen) < a.count:
        chosen.append(max((k for k in best if k not in chosen),
                          key=lambda k: (min(far(nodes[k], nodes[c]) for c in chosen), -k)))
    print(f"# Generated by scripts/pick_destinations.py from {a.graph}: {a.count} destinations by farthest-point")
    which = "charted nodes" if charted_only else "nodes"
    print(f"# sampling over the {which} of the largest drivable component; defaults for everything else.")
    print(f"map: {a.map}")
    print("destinations:")
    for i, k in enumerate(chosen):
        x, y = nodes[k]
        print(f"  - {{name: d{i}, x: {x:.3f}, y: {y:.3f}}}")


if __name__ == "__main__":
    main()
