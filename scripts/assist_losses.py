#!/usr/bin/python3
"""Per-loss diagnosis of recorded assist runs (docs/assist.md, "Why re-finds are slow").

For each follow -> re-find hand-off in one or more episode files written by
`foresight assist-bench ... --episode-json FILE --episode-run K`, prints the
seconds until the person was seen again, the share of the handed-over belief
within RADIUS metres of the person's true position, whether the person was
walking, and the robot-person distance; then summaries by those classes and
the shares of re-finding steps and of unseen following steps spent turning
in place.

  foresight export MAP.fsm --format json -o graph.json
  scripts/assist_losses.py --graph graph.json ep0.json ep1.json ...
"""
import argparse
import json
import math
import statistics
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--graph", required=True, help="`foresight export --format json` of the same map")
    ap.add_argument("--radius-m", type=float, default=3.0, help="'near the person' (default 3 m)")
    ap.add_argument("--quiet", action="store_true", help="summaries only")
    ap.add_argument("episodes", nargs="+")
    a = ap.parse_args()
    try:
        nodes = json.load(open(a.graph))["nodes"]
    except (OSError, ValueError, KeyError) as e:
        print(f"assist_losses: {a.graph}: not a graph export ({e})", file=sys.stderr)
        return 2
    pos = [(n["x"], n["y"]) for n in nodes]
    rows = []
    refinding = turning = unseen = unseen_turning = 0
    for path in a.episodes:
        try:
            e = json.load(open(path))
            steps, snapshots = e["steps"], e["snapshots"]
        except (OSError, ValueError, KeyError) as err:
            print(f"assist_losses: {path}: not an assist episode ({err})", file=sys.stderr)
            return 2
        if e.get("nodes") != len(pos):
            print(f"assist_losses: {path}: {e.get('nodes')} nodes, the graph {len(pos)}", file=sys.stderr)
            return 2
        for s in steps:
            if s["mode"] == "refinding":
                refinding += 1
                turning += s["kind"] == "observe"
            if s["mode"] == "following" and not s["visible"]:
                unseen += 1
                unseen_turning += s["kind"] == "observe"
        for sn in snapshots:
            if sn["to"] != "refinding":
                continue
            t0, (px, py), w = sn["t"], sn["person"][:2], sn["node_weight"]
            total = sum(w)
            near = sum(v for i, v in enumerate(w) if math.hypot(pos[i][0] - px, pos[i][1] - py) <= a.radius_m)
            walking, found = None, None
            for s in steps:
                if abs(s["t"] - t0) < 1e-6:
                    walking = not s["waiting"]
                if s["t"] > t0 + 1e-6 and s["visible"]:
                    found = s["t"] - t0
                    break
            robot_d = math.hypot(sn["robot"][0] - px, sn["robot"][1] - py)
            rows.append((path, t0, found, near / total if total > 0 else 0.0, walking, robot_d))
    if not a.quiet:
        for path, t0, found, near, walking, d in rows:
            f = "open at the end" if found is None else f"{found:.1f} s"
            print(f"{path} t={t0:.1f} s: re-found {f}, belief near {near:.2f}, "
                  f"{'walking' if walking else 'waiting'}, robot {d:.1f} m away")

    def summary(name, keep):
        v = [r[2] for r in rows if keep(r) and r[2] is not None]
        if v:
            print(f"{name}: {len(v)} losses re-found, mean {statistics.mean(v):.1f} s, median {statistics.median(v):.1f} s")
    summary("all", lambda r: True)
    summary(f"belief near the person >= 0.1", lambda r: r[3] >= 0.1)
    summary(f"belief near the person < 0.1", lambda r: r[3] < 0.1)
    summary("person walking", lambda r: r[4])
    summary("person waiting", lambda r: not r[4])
    print(f"open at the end: {sum(r[2] is None for r in rows)}")
    if refinding:
        print(f"re-finding steps turning in place: {turning} of {refinding} ({100.0 * turning / refinding:.0f} %)")
    if unseen:
        print(f"following steps with the person unseen, turning in place: {unseen_turning} of {unseen} "
              f"({100.0 * unseen_turning / unseen:.0f} %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
