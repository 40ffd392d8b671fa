#!/usr/bin/python3
"""Why the ETH sequence's far side stays a learned destination (docs/habits.md, "Public recording layouts").

  scripts/eth_far_side.py [ETH_DIR]   (default: ../shared/recordings/eth_seq_eth beside the repo)

Prints, from the sequence's own files (obsmat.txt, H.txt), the two measurements the docs quote:
1. where H.txt takes the frame's far corners (pixel row 0 at columns 0 and 640 of the 640 x 480
   image, H @ (row, col, 1)): how far the camera's view reaches beyond the far-side track ends;
2. for the track ends (each track's first and last sample, walking direction over its last or first
   two steps) within 2 m of the far-side destination and of the door: the spread of the ends along
   and across their walking direction, and their median speed.
"""
import os
import sys

import numpy as np

FAR_SIDE = (-1.85, 4.75)  # the learned far-side destination (learn_habits_layouts_cli_test)
DOOR = (13.0, 5.5)  # the building's door
STEP_S = 0.4  # the annotation's time step (info.txt: 2.5 fps)


def ends(obsmat):
    out = []
    for pid in np.unique(obsmat[:, 1]):
        t = obsmat[obsmat[:, 1] == pid]
        t = t[np.argsort(t[:, 0])]
        if len(t) < 3:
            continue
        for at, before in ((t[-1], t[-3]), (t[0], t[2])):
            p, q = at[[2, 4]], before[[2, 4]]
            moved = np.linalg.norm(p - q)
            if moved > 1e-6:
                out.append((p, (p - q) / moved, moved / (2 * STEP_S)))
    return out


def spread(all_ends, centre, radius_m=2.0):
    near = [e for e in all_ends if np.linalg.norm(e[0] - np.array(centre)) < radius_m]
    p = np.array([e[0] for e in near])
    u = np.array([e[1] for e in near])
    off = p - p.mean(axis=0)
    along = (off * u).sum(axis=1)
    across = off[:, 0] * u[:, 1] - off[:, 1] * u[:, 0]
    return len(near), along.std(), across.std(), float(np.median([e[2] for e in near]))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "shared", "recordings",
                                                                "eth_seq_eth")
    try:
        obsmat = np.loadtxt(os.path.join(folder, "obsmat.txt"))
        h = np.loadtxt(os.path.join(folder, "H.txt"))
    except OSError as e:
        sys.exit(f"eth_far_side: {e}")
    for corner in ((0, 0), (0, 640)):
        w = h @ np.array([corner[0], corner[1], 1.0])
        print(f"view corner (row {corner[0]}, col {corner[1]}): ({w[0] / w[2]:.1f}, {w[1] / w[2]:.1f}) m")
    e = ends(obsmat)
    for name, centre in (("far side", FAR_SIDE), ("door", DOOR)):
        n, along, across, speed = spread(e, centre)
        print(f"{name} {centre}: {n} walking ends within 2 m; along {along:.2f} m, across {across:.2f} m, "
              f"median speed {speed:.2f} m/s")


if __name__ == "__main__":
    main()
