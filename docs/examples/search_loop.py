#!/usr/bin/python3
"""A robot loop in Python (docs/python.md): a SearchSession on a compiled map,
a stand-in world in which a person waits at a destination, and a robot that
walks each decision's path until it sees them. A real robot replaces the
lines marked "stand-in" with its localisation, its detector and its
navigation stack.

usage: search_loop.py MAP.fsm [--selector limited] [--person DESTINATION]
(with PYTHONPATH=build/python, or the package installed)
"""
import argparse
import math
import sys

import numpy as np

import foresight


def walk(pose, path, distance_m):
    """Stand-in navigation stack: the pose after walking distance_m along path (row 0 is where the robot stands)."""
    x, y, yaw = pose
    for px, py in path[1:]:
        step = math.hypot(px - x, py - y)
        if step > 0.0:
            yaw = math.atan2(py - y, px - x)
        if step >= distance_m:
            f = distance_m / step if step > 0.0 else 0.0
            return (x + f * (px - x), y + f * (py - y), yaw)
        x, y, distance_m = px, py, distance_m - step
    return (x, y, yaw)


def sees(robot, person, grid_free, range_m):
    """Stand-in detector: the person is in range and nothing occupied lies on the straight line between."""
    d = math.hypot(person[0] - robot[0], person[1] - robot[1])
    if d > range_m:
        return False
    samples = max(2, int(d / 0.05))
    return all(grid_free(robot[0] + (person[0] - robot[0]) * t, robot[1] + (person[1] - robot[1]) * t)
               for t in np.linspace(0.0, 1.0, samples))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("map")
    ap.add_argument("--selector", default="limited")
    ap.add_argument("--person", help="the destination where the person waits (default: the last one)")
    ap.add_argument("--max-time-s", type=float, default=1800.0)
    a = ap.parse_args()

    m = foresight.load(a.map)  # foresight.InputError names the file when it cannot be read
    session = foresight.SearchSession(m, selector=a.selector, max_duration_s=a.max_time_s)
    names = dict(m.destinations)
    person = tuple(m.nodes[names[a.person] if a.person else m.destinations[-1][1]])  # stand-in: waits here
    start = m.nodes[m.destinations[0][1]]
    pose = (float(start[0]), float(start[1]), 0.0)  # stand-in: the robot's dock
    step_m = m.robot["speed_mps"] * session.step_seconds  # how far the robot drives in one step
    free = lambda x, y: m.node_at(x, y) is not None  # noqa: E731 (stand-in: a cell mapped to a node is free)

    rotated, t = False, 0.0
    for k in range(100000):
        t = k * session.step_seconds
        seen = sees(pose, person, free, m.robot["range_m"])
        d = session.step(foresight.Observation(pose=pose, elapsed_s=t, rotated_last_step=rotated,
                                               person=person if seen else None))
        if d.finished:
            if d.reason is None:
                print("found the person at (%.2f, %.2f) after %.1f s" % (person[0], person[1], t))
                return 0
            print("gave up after %.1f s: %s" % (t, d.reason))
            return 1
        rotated = d.kind == "observe"  # turning in place takes this step
        if d.kind == "move":
            pose = walk(pose, d.path, step_m)  # d.path starts at the robot's position
    return 1


if __name__ == "__main__":
    sys.exit(main())
