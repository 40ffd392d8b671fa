#!/usr/bin/env python3
"""Writes the fuzz fixture map and the seed corpora under tests/fixtures/fuzz/.

The outputs are committed; run this again only to change them (or after a
file format's version changes, so the seeds are current files):
    python3 fuzz/make_seeds.py --foresight build/tools/foresight

  fixture/        corridor.pgm/.yaml (two rooms and a door, 0.25 m cells), corridor_scenario.yaml
                  (three destinations, person model), room.bt / room.ot (an
                  OctoMap room, written here byte by byte)
  scenario/seed   an OctoMap scenario with a footprint string, the corridor scenario
  ros_map/seed    every map YAML of tests/fixtures/maps (+ the corridor) with its
                  image, as the ros_map target reads them: YAML with
                  `image: map.img`, the line "#IMAGE#", the image bytes
  map_image/seed  every image of tests/fixtures/maps (broken ones too), and JPEG and
                  GIF copies of grey_p5.pgm written by GraphicsMagick (`gm convert`,
                  Debian's graphicsmagick; skipped with a note when absent)
  octomap/seed    room.bt / room.ot behind the target's selector byte
  artifact/seed   `foresight compile` of the corridor scenario and of two_rooms
  q_table/seed    the manifest `foresight follow-train` writes on the corridor, with
                  small tables written here; a tiny and an empty file
  trajectories/seed, route_json/seed, follow_episode/seed, assist_episode/seed
                  the CLI's own outputs on the corridor
  walk_csv/seed   recorded walks in every layout (THÖR, headed generic, frames, obsmat)
                  behind the target's selector byte (layout and frame rate), written here
Seed files do not end in .fsm / .fsq (.gitignore ignores *.fsm).
"""
import argparse
import json
import os
import re
import shutil
import struct
import subprocess
import tempfile
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
FIXTURES = os.path.join(ROOT, "tests", "fixtures")
FUZZ = os.path.join(FIXTURES, "fuzz")
FIXTURE = os.path.join(FUZZ, "fixture")
SEPARATOR = b"#IMAGE#\n"


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def fresh(folder):
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)


# ---------------------------------------------------------------- fixture map

def corridor_map():
    # 40 x 16 cells at 0.25 m (10 m x 4 m): a 1-cell outer wall, a wall at
    # x = 5 m with a 1.5 m door at y = 1.25..2.75 m. 254 free, 0 occupied.
    # Coarse on purpose: the compiled map (an artifact seed) stays small.
    w, h = 40, 16
    rows = []
    for row in range(h):
        y = h - 1 - row  # grid row from the bottom
        line = bytearray()
        for x in range(w):
            wall = x < 1 or x >= w - 1 or y < 1 or y >= h - 1
            wall = wall or (x == 20 and not (5 <= y < 11))
            line.append(0 if wall else 254)
        rows.append(bytes(line))
    write(os.path.join(FIXTURE, "corridor.pgm"), b"P5\n# fuzz fixture: two rooms, one door\n%d %d\n255\n" % (w, h) + b"".join(rows))
    write(os.path.join(FIXTURE, "corridor.yaml"),
          "# fuzz fixture (fuzz/make_seeds.py): 10 m x 4 m, two rooms joined by a door\n"
          "image: corridor.pgm\nresolution: 0.25\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
          "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    write(os.path.join(FIXTURE, "corridor_scenario.yaml"),
          "# fuzz fixture (fuzz/make_seeds.py): the map the trajectory and episode targets read against\n"
          "map: corridor.yaml\n"
          "robot:  {radius_m: 0.25, speed_mps: 1.0, fov_deg: 90, range_m: 6.0, rotate_s: 3.0}\n"
          "human:  {radius_m: 0.2, speed_mps: [0.6, 1.0], wait_s: [2, 5], visits: 1}\n"
          "graph:  {node_spacing_m: 1.5}\n"
          "destinations:\n"
          "  - {name: west, x: 1.5, y: 2.0}\n"
          "  - {name: east, x: 8.5, y: 2.0}\n"
          "  - {name: corner, x: 8.5, y: 0.8}\n"
          "transitions:\n"
          "  west: {east: 0.6, corner: 0.4}\n"
          "  east: {west: 1.0}\n"
          "  corner: {west: 1.0}\n"
          "paths:\n"
          "  - {from: west, to: east, points: [[1.5, 2.0], [5.0, 2.0], [8.5, 2.0]]}\n"
          "  - {from: west, to: corner, points: [[1.5, 2.0], [5.0, 2.0], [8.5, 0.8]]}\n"
          "  - {from: east, to: west, points: [[8.5, 2.0], [5.0, 2.0], [1.5, 2.0]]}\n"
          "  - {from: corner, to: west, points: [[8.5, 0.8], [5.0, 2.0], [1.5, 2.0]]}\n")


# ---------------------------------------------------------------- OctoMap room

RES = 0.1
DEPTH = 16


def room_voxels():
    # 20 x 16 x 4 voxels from the origin: occupied walls round free floor space.
    out = {}
    for ix in range(20):
        for iy in range(16):
            for iz in range(4):
                wall = ix in (0, 19) or iy in (0, 15)
                out[(ix + 32768, iy + 32768, iz + 32768)] = wall
    return out


def build_tree(voxels):
    root = {}
    for key, occupied in voxels.items():
        node = root
        for depth in range(DEPTH):
            bit = DEPTH - 1 - depth
            child = ((key[0] >> bit) & 1) | (((key[1] >> bit) & 1) << 1) | (((key[2] >> bit) & 1) << 2)
            if depth == DEPTH - 1:
                node[child] = occupied
            else:
                node = node.setdefault(child, {})
    return root


def count_nodes(node):
    return 1 + sum(count_nodes(c) if isinstance(c, dict) else 1 for c in node.values())


def bt_stream(node, out):
    bits = 0
    for i in range(8):
        if i in node:
            c = node[i]
            code = 3 if isinstance(c, dict) else (2 if c else 1)
            bits |= code << (2 * i)
    out += struct.pack("<BB", bits & 0xFF, bits >> 8)
    for i in range(8):
        if isinstance(node.get(i), dict):
            bt_stream(node[i], out)


LOGODDS_OCC = 0.8472978603872037   # log(0.7 / 0.3)
LOGODDS_FREE = -0.4054651081081643  # log(0.4 / 0.6)


def max_value(node):
    return max(max_value(c) if isinstance(c, dict) else (LOGODDS_OCC if c else LOGODDS_FREE) for c in node.values())


def ot_stream(node, out):
    value = max_value(node) if isinstance(node, dict) else (LOGODDS_OCC if node else LOGODDS_FREE)
    out += struct.pack("<f", value)
    if not isinstance(node, dict):
        out += b"\0"
        return
    bits = 0
    for i in node:
        bits |= 1 << i
    out += bytes([bits])
    for i in range(8):
        if i in node:
            ot_stream(node[i], out)


def octomap_room():
    tree = build_tree(room_voxels())
    n = count_nodes(tree)
    bt = bytearray(b"# Octomap OcTree binary file\n# fuzz fixture (fuzz/make_seeds.py)\nid OcTree\nsize %d\nres %g\ndata\n" % (n, RES))
    bt_stream(tree, bt)
    ot = bytearray(b"# Octomap OcTree file\n# fuzz fixture (fuzz/make_seeds.py)\nid OcTree\nsize %d\nres %g\ndata\n" % (n, RES))
    ot_stream(tree, ot)
    write(os.path.join(FIXTURE, "room.bt"), bytes(bt))
    write(os.path.join(FIXTURE, "room.ot"), bytes(ot))
    seeds = os.path.join(FUZZ, "octomap", "seed")
    fresh(seeds)
    for selector, name, data in [(0, "room_bt", bt), (2, "room_bt_band1", bt), (1, "room_ot", ot), (5, "room_ot_band2", ot)]:
        write(os.path.join(seeds, name), bytes([selector]) + bytes(data))


# ---------------------------------------------------------------- ROS maps

def ros_map_seeds():
    seeds = os.path.join(FUZZ, "ros_map", "seed")
    fresh(seeds)
    sources = []
    for base, _, files in os.walk(os.path.join(FIXTURES, "maps")):
        sources += [os.path.join(base, f) for f in files if f.endswith(".yaml")]
    sources.append(os.path.join(FIXTURE, "corridor.yaml"))
    for yaml_path in sorted(sources):
        text = open(yaml_path, "rb").read()
        m = re.search(rb"^image:[ \t]*(\S+)[ \t]*$", text, re.M)
        data = text
        if m:
            image = os.path.join(os.path.dirname(yaml_path), m.group(1).decode())
            data = text[:m.start()] + b"image: map.img" + text[m.end():]
            if os.path.isfile(image):
                data += SEPARATOR + open(image, "rb").read()
        name = os.path.relpath(yaml_path, FIXTURES).replace(os.sep, "_")
        write(os.path.join(seeds, name[:-len(".yaml")]), data)


def map_image_seeds():
    seeds = os.path.join(FUZZ, "map_image", "seed")
    fresh(seeds)
    maps = os.path.join(FIXTURES, "maps")
    for base, _, files in os.walk(maps):
        for f in sorted(files):
            if f.endswith(".yaml"):
                continue
            name = os.path.relpath(os.path.join(base, f), maps).replace(os.sep, "_").replace(".", "_")
            write(os.path.join(seeds, name), open(os.path.join(base, f), "rb").read())
    if not shutil.which("gm"):
        print("make_seeds: gm (GraphicsMagick) not found: no JPEG and GIF seeds")
        return
    with tempfile.TemporaryDirectory() as tmp:
        for fmt in ("jpg", "gif"):
            out = os.path.join(tmp, "grey." + fmt)
            subprocess.run(["gm", "convert", os.path.join(maps, "grey_p5.pgm"), out], check=True)
            write(os.path.join(seeds, "grey_" + fmt), open(out, "rb").read())


# ---------------------------------------------------------------- Q-tables

def fsq_strings(*items):
    return b"".join(struct.pack("<I", len(x)) + x for x in items)


def fsq_file(manifest, tables):
    payload = struct.pack("<Q", len(manifest))
    for k, v in sorted(manifest.items()):
        payload += fsq_strings(k, v)
    payload += struct.pack("<Q", len(tables))
    for name, counts in tables:
        values = [0.25 * i - 1.0 for i in range(sum(counts))]
        payload += fsq_strings(name)
        payload += struct.pack("<Q", len(counts)) + struct.pack("<%dI" % len(counts), *counts)
        payload += struct.pack("<Q", len(values)) + struct.pack("<%dd" % len(values), *values)
    header = b"FSIGHTQT" + struct.pack("<IIQ", 1, 0, len(payload))
    crc = zlib.crc32(header[:24] + b"\0\0\0\0" + payload) & 0xFFFFFFFF
    return header + struct.pack("<II", crc, 0) + payload


def fsq_manifest(data):
    # The manifest of a file follow-train wrote (its tables are too big for a seed).
    (size,) = struct.unpack_from("<Q", data, 16)
    pos = 32
    (n,) = struct.unpack_from("<Q", data, pos)
    pos += 8
    manifest = {}
    for _ in range(n):
        pair = []
        for _ in range(2):
            (length,) = struct.unpack_from("<I", data, pos)
            pair.append(data[pos + 4:pos + 4 + length])
            pos += 4 + length
        manifest[pair[0]] = pair[1]
    assert pos <= 32 + size
    return manifest


def q_table_seeds(trained, tmp):
    seeds = os.path.join(FUZZ, "q_table", "seed")
    fresh(seeds)
    manifest = fsq_manifest(trained)
    for key, value in manifest.items():  # not the temporary folder's name
        manifest[key] = value.replace(os.path.join(tmp, "").encode(), b"")
    write(os.path.join(seeds, "follow_train_manifest"),
          fsq_file(manifest, [(b"west", [2, 3, 0, 1]), (b"east", [1, 1]), (b"corner", [])]))
    write(os.path.join(seeds, "tiny"), fsq_file({b"state_space": b"test"}, [(b"t", [2, 0, 3])]))
    write(os.path.join(seeds, "empty"), fsq_file({}, []))


# ---------------------------------------------------------------- CLI outputs

def run(cli, *args):
    # From the repository root with relative inputs: the compiled map records
    # the paths it was given, and a seed should not carry this checkout's.
    result = subprocess.run([cli] + list(args), check=True, stdout=subprocess.PIPE, cwd=ROOT)
    return result.stdout


def cli_seeds(cli):
    scenario = os.path.relpath(os.path.join(FIXTURE, "corridor_scenario.yaml"), ROOT)
    with tempfile.TemporaryDirectory() as tmp:
        fsm = os.path.join(tmp, "corridor.fsm")
        run(cli, "compile", scenario, "-o", fsm, "-q")
        seeds = os.path.join(FUZZ, "artifact", "seed")
        fresh(seeds)
        shutil.copy(fsm, os.path.join(seeds, "corridor_fsm"))
        two = os.path.join(tmp, "two_rooms.fsm")
        run(cli, "compile", os.path.join("tests", "fixtures", "cli", "two_rooms.yaml"), "-o", two, "-q")
        shutil.copy(two, os.path.join(seeds, "two_rooms_fsm"))

        trajectories = os.path.join(tmp, "trajectories.json")
        run(cli, "follow-trajectories", scenario, "-o", trajectories, "--seed", "1", "--per-route", "2",
            "--train-percent", "50", "-q")
        seeds = os.path.join(FUZZ, "trajectories", "seed")
        fresh(seeds)
        shutil.copy(trajectories, os.path.join(seeds, "corridor.json"))
        # A second seed with another sample period (exercises resampling).
        doc = json.load(open(trajectories))
        doc["dt_s"] = doc["dt_s"] / 2
        doc["trajectories"] = doc["trajectories"][:1]
        write(os.path.join(seeds, "corridor_half_dt.json"), json.dumps(doc, indent=1) + "\n")

        fsq = os.path.join(tmp, "policy.fsq")
        run(cli, "follow-train", scenario, "--trajectories", trajectories, "-o", fsq, "--episodes", "5",
            "--particles", "20", "-q")
        q_table_seeds(open(fsq, "rb").read(), tmp)

        seeds = os.path.join(FUZZ, "route_json", "seed")
        fresh(seeds)
        write(os.path.join(seeds, "corridor.json"),
              run(cli, "route", fsm, "--from", "1.5,2.0,0", "--to", "8.5,2.0", "--json", "-q"))

        episode = os.path.join(tmp, "episode.json")
        run(cli, "follow-bench", scenario, "--trajectories", trajectories, "--methods", "direct", "--runs", "2",
            "--seed", "1", "--particles", "10", "--episode-json", episode, "--episode-run", "0",
            "--episode-method", "direct", "-q")
        seeds = os.path.join(FUZZ, "follow_episode", "seed")
        fresh(seeds)
        shutil.copy(episode, os.path.join(seeds, "corridor.json"))

        run_json = os.path.join(tmp, "assist.json")
        run(cli, "assist-bench", fsm, "--policy", fsq, "--runs", "1", "--seed", "1", "--duration-s", "60",
            "--particles", "10", "--selector", "limited", "--episode-json", run_json, "-q", "--json")
        seeds = os.path.join(FUZZ, "assist_episode", "seed")
        fresh(seeds)
        shutil.copy(run_json, os.path.join(seeds, "corridor.json"))


# ---------------------------------------------------------------- scenarios

def scenario_seeds():
    # The scenario target also reads tests/fixtures/scenarios and cli by path;
    # these add what those do not have: an OctoMap map and a footprint string.
    seeds = os.path.join(FUZZ, "scenario", "seed")
    fresh(seeds)
    write(os.path.join(seeds, "octomap_footprint.yaml"),
          "map: map.bt\n"
          "octomap: {z_min_m: 0.0, z_max_m: 0.3}\n"
          "robot: {radius_m: 0.3, footprint: \"[[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2], [0.3, -0.2]]\", "
          "footprint_inflation_m: 0.05}\n"
          "cleanup: {speck_area_m2: 0.1, unknown: free}\n"
          "dynamic_obstacles: {count: 2, speed_mps: 0.5, radius_m: 0.3}\n"
          "destinations:\n  - {name: a, x: 0.5, y: 0.5}\n  - {name: b, x: 1.5, y: 1.0}\n"
          "transitions:\n  a: {b: 1.0}\n  b: {a: 0.5, b: 0.5}\n"
          "paths:\n  - {from: a, to: b, weight: 0.5, points: [[0.5, 0.5], [1.5, 1.0]]}\n"
          "trajectories: tracks/recorded.csv\n")
    shutil.copy(os.path.join(FIXTURE, "corridor_scenario.yaml"), os.path.join(seeds, "corridor_scenario.yaml"))


# ---------------------------------------------------------------- recorded walks

def walk_csv_seeds():
    seeds = os.path.join(FUZZ, "walk_csv", "seed")
    fresh(seeds)
    # The target's first byte: layout = byte % 5 (0 detected, 1 thor, 2 generic, 3 frames, 4 obsmat),
    # a frame rate given when (byte // 5) % 2 == 1.
    detected, detected_fps, frames_fps, obsmat_fps = b"\x00", b"\x05", b"\x08", b"\x09"
    thor = []
    for track, (x0, y0, x1, y1) in enumerate([(0.5, 0.5, 4.0, 1.0), (4.0, 1.0, 0.5, 0.5)]):
        for k in range(12):
            f = k / 11.0
            thor.append(f"{(track * 12 + k) * 0.4:.2f},{12001 + track},{x0 + f * (x1 - x0):.3f},"
                        f"{y0 + f * (y1 - y0):.3f},{0.8 if 0 < k < 11 else 0.0},1.571")
    write(os.path.join(seeds, "thor.csv"), detected + ("\n".join(thor) + "\n").encode())
    generic = ["# two people, interleaved rows", "t,person_id,x,y"]
    for k in range(10):
        generic.append(f"{k * 0.5},alice,{1.0 + 0.3 * k:.2f},2.0")
        generic.append(f"{k * 0.5},bob,3.0,{0.5 + 0.2 * k:.2f}")
    write(os.path.join(seeds, "generic.csv"), detected + ("\n".join(generic) + "\n").encode())
    write(os.path.join(seeds, "columns.csv"), detected + b"x_m, y_m, track_id, time_s, speed\n1.0, 2.0, 7, 0.0, 0\n\n"
          b"1.5, 2.0, 7, 0.5, 1\r\n2.0, 2.0, 7, 1.0, 1\n")
    frames = [f"{k * 6},{1 + k % 2},{1.0 + 0.2 * k:.2f},{2.0 - 0.1 * k:.2f}" for k in range(10)]
    write(os.path.join(seeds, "frames.csv"), frames_fps + ("\n".join(frames) + "\n").encode())
    write(os.path.join(seeds, "frames_detected.csv"), detected_fps + ("\n".join(frames) + "\n").encode())
    write(os.path.join(seeds, "frames_header.tsv"), detected_fps + b"frame_id\tped_id\tx\ty\n0.0\t1.0\t1.0\t1.0\n"
          b"10.0\t1.0\t1.5\t1.0\n")
    obsmat = [f"   {780 + 6 * k:.7e}   {1 + k % 3:.7e}   {8.4 + 0.6 * k:.7e}   0.0000000e+00   {3.5 + 0.1 * k:.7e}"
              f"   1.6e+00   0.0000000e+00   1.7e-01" for k in range(9)]
    write(os.path.join(seeds, "obsmat.txt"), obsmat_fps + ("\n".join(obsmat) + "\n").encode())


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--foresight", required=True, help="the foresight CLI (e.g. build/tools/foresight)")
    args = parser.parse_args()
    corridor_map()
    octomap_room()
    ros_map_seeds()
    map_image_seeds()
    scenario_seeds()
    walk_csv_seeds()
    cli_seeds(os.path.abspath(args.foresight))
    for base, _, files in sorted(os.walk(FUZZ)):
        for f in sorted(files):
            p = os.path.join(base, f)
            print(f"{os.path.getsize(p):8d} {os.path.relpath(p, ROOT)}")


if __name__ == "__main__":
    main()
