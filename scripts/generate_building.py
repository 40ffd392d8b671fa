#!/usr/bin/python3
"""Generate a large building floor for the building-scale benchmarks (docs/benchmarks.md, "Building scale").

    python3 scripts/generate_building.py --width-m 200 --height-m 200 --seed 1 -o /tmp/floor200

Writes OUT/{map.pgm, map.yaml, scenario.yaml}: a grid of square rooms
(--room-m, default 10 m) separated by walls (--wall-m, 0.2 m), each pair of
neighbouring rooms joined by a door (--door-m, 1.0 m wide) at a seeded place
along their shared wall, and seeded furniture blocks in the rooms (up to
--furniture per room, kept clear of walls, doors and the room's centre).
--destinations rooms, drawn by the seed, hold a destination at their centre.
The scenario uses find1's robot, person, sensor and graph parameters, so the
floors differ from data/find1 in size only. Python 3 standard library only;
the same arguments give byte-identical files.
"""

import argparse
import os
import random
import sys

FREE, OCCUPIED = 254, 0


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--width-m", type=float, required=True)
    ap.add_argument("--height-m", type=float, required=True)
    ap.add_argument("--resolution-m", type=float, default=0.05)
    ap.add_argument("--room-m", type=float, default=10.0)
    ap.add_argument("--wall-m", type=float, default=0.2)
    ap.add_argument("--door-m", type=float, default=1.0)
    ap.add_argument("--furniture", type=int, default=3, help="furniture blocks per room, at most")
    ap.add_argument("--destinations", type=int, default=8)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("-o", "--output", required=True, help="output folder (created)")
    a = ap.parse_args()
    if a.width_m < a.room_m or a.height_m < a.room_m:
        sys.exit("generate_building: --width-m and --height-m must be at least --room-m")
    if not (0 < a.resolution_m <= a.wall_m and a.door_m + 2 * a.wall_m < a.room_m):
        sys.exit("generate_building: need 0 < resolution <= wall and door + 2 walls < room")
    if a.destinations < 2:
        sys.exit("generate_building: --destinations must be at least 2")
    return a


def main():
    a = parse_args()
    rng = random.Random(a.seed)
    res = a.resolution_m
    cols, rows = int(a.width_m // a.room_m), int(a.height_m // a.room_m)
    if cols * rows < a.destinations:
        sys.exit("generate_building: fewer rooms than --destinations")
    width_m, height_m = cols * a.room_m + a.wall_m, rows * a.room_m + a.wall_m
    nx, ny = int(round(width_m / res)), int(round(height_m / res))
    # Row 0 of `grid` is the bottom row (world y up); the PGM is written top row first.
    grid = [bytearray([OCCUPIED]) * nx for _ in range(ny)]

    def cells(v):
        return int(round(v / res))

    def fill(x0, y0, x1, y1, value):
        cx0, cx1 = max(0, cells(x0)), min(nx, cells(x1))
        for cy in range(max(0, cells(y0)), min(ny, cells(y1))):
            grid[cy][cx0:cx1] = bytes([value]) * max(0, cx1 - cx0)

    w, room = a.wall_m, a.room_m
    for r in range(rows):
        for c in range(cols):
            fill(c * room + w, r * room + w, (c + 1) * room, (r + 1) * room, FREE)
    margin = 1.0  # doors keep 1 m from the room's corners
    doors = []
    for r in range(rows):
        for c in range(cols):
            if c + 1 < cols:  # door in the wall to the right
                y = r * room + w + margin + rng.random() * (room - w - 2 * margin - a.door_m)
                fill((c + 1) * room - res, y, (c + 1) * room + w + res, y + a.door_m, FREE)
                doors.append(((c + 1) * room + w / 2, y + a.door_m / 2))
            if r + 1 < rows:  # door in the wall above
                x = c * room + w + margin + rng.random() * (room - w - 2 * margin - a.door_m)
                fill(x, (r + 1) * room - res, x + a.door_m, (r + 1) * room + w + res, FREE)
                doors.append((x + a.door_m / 2, (r + 1) * room + w / 2))
    keep_m = 1.5  # furniture keeps this far from the room's walls (and so from its doors)
    for r in range(rows):
        for c in range(cols):
            x_lo, y_lo = c * room + w + keep_m, r * room + w + keep_m
            x_hi, y_hi = (c + 1) * room - keep_m, (r + 1) * room - keep_m
            cx, cy = c * room + (room + w) / 2, r * room + (room + w) / 2
            for _ in range(rng.randint(0, a.furniture)):
                fw, fh = rng.uniform(0.6, 1.5), rng.uniform(0.6, 1.5)
                fx, fy = rng.uniform(x_lo, x_hi - fw), rng.uniform(y_lo, y_hi - fh)
                # The centre stays free: a destination may stand there.
                if fx < cx + 1.0 and fx + fw > cx - 1.0 and fy < cy + 1.0 and fy + fh > cy - 1.0:
                    continue
                fill(fx, fy, fx + fw, fy + fh, OCCUPIED)
    chosen = rng.sample(range(rows * cols), a.destinations)
    dests = []
    for i, k in enumerate(chosen):
        r, c = divmod(k, cols)
        dests.append((f"room_{r}_{c}", c * room + (room + w) / 2, r * room + (room + w) / 2))

    os.makedirs(a.output, exist_ok=True)
    tmp = os.path.join(a.output, "map.pgm.tmp")
    with open(tmp, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (nx, ny))
        for cy in range(ny - 1, -1, -1):
            f.write(grid[cy])
    os.replace(tmp, os.path.join(a.output, "map.pgm"))
    with open(os.path.join(a.output, "map.yaml"), "w") as f:
        f.write(f"image: map.pgm\nresolution: {res}\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")
    command = (f"scripts/generate_building.py --width-m {a.width_m:g} --height-m {a.height_m:g} "
               f"--resolution-m {res:g} --room-m {room:g} --wall-m {w:g} --door-m {a.door_m:g} "
               f"--furniture {a.furniture} --destinations {a.destinations} --seed {a.seed}")
    lines = [f"# Generated building floor: {cols} x {rows} rooms of {room:g} m, {width_m:g} x {height_m:g} m at {res:g} m",
             f"# by {command}",
             "map: map.yaml",
             "robot:  {radius_m: 0.3, speed_mps: 1.0, fov_deg: 58, range_m: 10.0, rotate_s: 6.0}",
             "human:  {radius_m: 0.2, speed_mps: [0.5, 1.2], wait_s: [10, 60], visits: 4}",
             "sensor: {false_negative: [0.05, 0.15]}",
             "dynamic_obstacles: {count: [3, 5], speed_mps: [0.5, 1.2], radius_m: 0.3}",
             "graph:  {node_spacing_m: 1.5}",
             "destinations:"]
    lines += [f"  - {{name: {n}, x: {x:g}, y: {y:g}}}" for n, x, y in dests]
    with open(os.path.join(a.output, "scenario.yaml"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"generate_building: {a.output}: {nx} x {ny} cells, {cols * rows} rooms, {len(doors)} doors, "
          f"{len(dests)} destinations", file=sys.stderr)


if __name__ == "__main__":
    main()
