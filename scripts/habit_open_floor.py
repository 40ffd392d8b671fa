#!/usr/bin/env python3
"""Writes a synthetic open floor for calibrating learn-habits (docs/habits.md,
"Calibration on open floors"): a walled room 26 m x 14 m that people cross
between exits, and a scenario whose destinations are those exits.

    habit_open_floor.py --out DIR --exits N --spacing S

* The room's inside is x in [0, 26], y in [0, 14] (metres), walls 0.3 m thick,
  0.1 m cells (map.pgm, map.yaml).
* N exits (3 to 7) lie where a camera watching x <= 20 sees them, 0.5 m
  inside the walls: two on the south wall S metres apart (at x = 8 and
  8 + S), the others at fixed places on the west, north and south walls,
  at least 3 m from every other.
* One more exit lies on the east wall, at (25.5, 7), outside that view: walks
  to it leave the view at x = 20, where the floor goes on for 6 m.
* The scenario (scenario.yaml) samples every 0.4 s (node spacing 1 m, robot
  speed 2.5 m/s: dt = spacing / speed), people walk 0.8-1.4 m/s, uniform
  transitions, generated paths. truth.txt lists the N exits in view, x y per line.
"""
import argparse
import os

WIDTH_M, HEIGHT_M, WALL_M, RES_M = 26.0, 14.0, 0.3, 0.1
VIEW = (-1.0, -1.0, 20.0, 15.0)  # x_min, y_min, x_max, y_max, for simulate-walks --view
OTHERS = [(0.5, 7.0), (10.0, 13.5), (4.0, 13.5), (16.0, 13.5), (18.0, 0.5)]
BEYOND_VIEW = (25.5, 7.0)


def exits(count, spacing):
    if not 3 <= count <= 7:
        raise SystemExit("habit_open_floor: --exits must be 3 to 7")
    if not 0.5 <= spacing <= 8.0:
        raise SystemExit("habit_open_floor: --spacing must be 0.5 to 8 m")
    return [(8.0, 0.5), (8.0 + spacing, 0.5)] + OTHERS[: count - 2]


def write_map(out):
    w = int(round((WIDTH_M + 2 * WALL_M) / RES_M))
    h = int(round((HEIGHT_M + 2 * WALL_M) / RES_M))
    wall = int(round(WALL_M / RES_M))
    rows = []
    for r in range(h):  # top row first
        y = h - 1 - r
        rows.append(bytes(0 if x < wall or y < wall or x >= w - wall or y >= h - wall else 254 for x in range(w)))
    with open(os.path.join(out, "map.pgm"), "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (w, h) + b"".join(rows))
    with open(os.path.join(out, "map.yaml"), "w") as f:
        f.write("# synthetic open floor (scripts/habit_open_floor.py)\nimage: map.pgm\nresolution: %.2f\n"
                "origin: [%.2f, %.2f, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
                % (RES_M, -WALL_M, -WALL_M))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--exits", type=int, required=True)
    parser.add_argument("--spacing", type=float, required=True)
    args = parser.parse_args()
    seen = exits(args.exits, args.spacing)
    os.makedirs(args.out, exist_ok=True)
    write_map(args.out)
    with open(os.path.join(args.out, "scenario.yaml"), "w") as f:
        f.write("# synthetic open floor: %d exits in view, the south pair %.2f m apart, one beyond the view\n"
                % (args.exits, args.spacing))
        f.write("map: map.yaml\nrobot: {radius_m: 0.3, speed_mps: 2.5}\n"
                "human: {radius_m: 0.2, speed_mps: [0.8, 1.4], wait_s: [10, 60], visits: 5}\n"
                "graph: {node_spacing_m: 1.0}\ndestinations:\n")
        for i, (x, y) in enumerate(seen + [BEYOND_VIEW]):
            f.write("  - {name: exit_%d, x: %.2f, y: %.2f}\n" % (i + 1, x, y))
    with open(os.path.join(args.out, "truth.txt"), "w") as f:
        f.writelines("%.2f %.2f\n" % p for p in seen)
    print("%g,%g,%g,%g" % VIEW)


if __name__ == "__main__":
    main()
