#!/usr/bin/python3
"""scripts/pick_destinations.py against the built CLI.

A building of seen-free space (254) inside walls, surrounded by an uncharted
margin (205) that the map's free_thresh 0.25 reads as free, as nav2 does
(aws_hospital ships such a map). Farthest-point sampling over every node
picks the margin's far corners; the script must pick only charted nodes, and
with --include-uncharted it must pick as before. Then the same on the
shipped aws_hospital map, and a rotated copy of the synthetic map (the
origin's yaw). Exit 0 on success, 1 with one line per failure.
"""
import argparse
import json
import math
import os
import subprocess
import sys

RESOLUTION_M = 0.05
MARGIN_PX = 30      # 1.5 m of uncharted margin round the building
BUILDING_PX = 160   # 8 m square building
WALL_PX = 4


def write_map(folder, yaw):
    """Writes map.pgm and map.yaml; returns the pixel grid (rows top first)."""
    size = BUILDING_PX + 2 * MARGIN_PX
    grid = [[205] * size for _ in range(size)]
    lo, hi = MARGIN_PX, MARGIN_PX + BUILDING_PX
    for r in range(lo, hi):
        for c in range(lo, hi):
            wall = r < lo + WALL_PX or r >= hi - WALL_PX or c < lo + WALL_PX or c >= hi - WALL_PX
            grid[r][c] = 0 if wall else 254
    # Two doors to the margin, on the left and the right wall, so the margin
    # joins the building's drivable component.
    for r in range(size // 2 - 12, size // 2 + 12):
        for c in list(range(lo, lo + WALL_PX)) + list(range(hi - WALL_PX, hi)):
            grid[r][c] = 254
    # An inner wall with a wide gap, so the building is not one room.
    for r in range(lo, hi - 60):
        for c in range(size // 2 - 2, size // 2 + 2):
            grid[r][c] = 0
    with open(os.path.join(folder, "map.pgm"), "wb") as f:
        f.write(f"P5\n{size} {size}\n255\n".encode())
        f.write(bytes(v for row in grid for v in row))
    with open(os.path.join(folder, "map.yaml"), "w") as f:
        f.write("image: map.pgm\nmode: trinary\nresolution: %.3f\norigin: [-2.0, 3.0, %.6f]\n"
                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n" % (RESOLUTION_M, yaw))
    return grid


def pixel_value(grid, x, y, yaw):
    dx, dy = x + 2.0, y - 3.0
    u = math.cos(yaw) * dx + math.sin(yaw) * dy
    v = -math.sin(yaw) * dx + math.cos(yaw) * dy
    return grid[len(grid) - 1 - int(v / RESOLUTION_M)][int(u / RESOLUTION_M)]


def pick(args, map_yaml, work, extra):
    fsm, graph = os.path.join(work, "bare.fsm"), os.path.join(work, "bare.json")
    subprocess.run([args.foresight, "compile", map_yaml, "-o", fsm, "-q"], check=True)
    subprocess.run([args.foresight, "export", fsm, "--format", "json", "-o", graph, "-q"], check=True)
    out = subprocess.run([sys.executable, os.path.join(args.source_dir, "scripts", "pick_destinations.py"),
                          "--graph", graph, "--map", map_yaml, "--count", "4"] + extra,
                         check=True, capture_output=True, text=True)
    points = []
    for line in out.stdout.splitlines():
        if line.strip().startswith("- {name:"):
            fields = dict(part.split(": ") for part in line.strip()[3:-1].split(", "))
            points.append((float(fields["x"]), float(fields["y"])))
    return points, out.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--foresight", required=True)
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--work", required=True)
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    failures = []
    for yaw in (0.0, 0.5):
        folder = os.path.join(args.work, f"yaw{yaw}")
        os.makedirs(folder, exist_ok=True)
        grid = write_map(folder, yaw)
        map_yaml = os.path.join(folder, "map.yaml")
        charted, message = pick(args, map_yaml, folder, [])
        values = [pixel_value(grid, x, y, yaw) for x, y in charted]
        if len(charted) != 4 or any(v != 254 for v in values):
            failures.append(f"yaw {yaw}: destinations {charted} on pixels {values}, expected 4 on seen-free (254)")
        if "uncharted" not in message:
            failures.append(f"yaw {yaw}: no stderr line about the uncharted nodes left out: {message!r}")
        every, _ = pick(args, map_yaml, folder, ["--include-uncharted"])
        if not any(pixel_value(grid, x, y, yaw) == 205 for x, y in every):
            failures.append(f"yaw {yaw}: --include-uncharted picked no margin node ({every}): the map no longer "
                            "tests the rule")
    hospital = os.path.join(args.source_dir, "data", "maps", "aws_hospital", "hospital.yaml")
    if os.path.exists(hospital):
        from PIL import Image
        folder = os.path.join(args.work, "hospital")
        os.makedirs(folder, exist_ok=True)
        points, _ = pick(args, hospital, folder, [])
        image = Image.open(os.path.join(os.path.dirname(hospital), "hospital.pgm"))
        width, height = image.size
        for x, y in points:
            value = image.getpixel((int((x + 13.4) / 0.05), height - 1 - int((y + 35.7) / 0.05)))
            if value != 254:
                failures.append(f"aws_hospital: destination ({x}, {y}) on pixel {value}, not seen-free")
    for line in failures:
        print("pick_destinations_test:", line)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
