#!/usr/bin/env python3
"""Generate the environments shipped in data/ (maps + scenarios).

    python3 data/generate_environments.py

Writes, for every environment, data/<name>/{map.yaml, map.pgm, scenario.yaml,
README.md} and data/README.md. Python 3 standard library only; the output is
byte-for-byte deterministic.

The dissertation's environments exist only as figures, so these are our own
floor plans built to its descriptions (4.4.1 / Fig. 7, 5.4.1 / 5.5 / Figs. 13
and 15, 6.2 / 6.5.1 / Fig. 19). Everything is drawn in metres, in the world
frame of the ROS map_server convention: x right, y up, origin at the lower-left
corner of the lower-left pixel. A map starts as solid rock; rooms, corridors,
doors and the one human-only passage are carved out of it as rectangles, and
obstacles (pillars, partition walls, furniture) are put back as rectangles.
Solid mass deeper than `solid_m` from any free cell is written as unknown
(205), as a laser scan would leave it; free cells never touch unknown ones.

Every map is checked before anything is written (the script fails loudly):
free space is one connected component, the border is wall, destinations sit
in free space >= 0.5 m from any wall, typical paths stay in free cells and keep
>= 0.25 m from walls (>= 0.2 m inside the human-only passage), every opening
except the passage is at least `min_gap_m` wide, the passage is the only place
the person can go and the robot cannot, it is a real shortcut for the person,
and the tree-like environment has no loop.
"""

import heapq
import math
import os
import sys
from collections import deque

FREE, OCCUPIED, UNKNOWN = 254, 0, 205

HERE = os.path.dirname(os.path.abspath(__file__))

DESTINATION_CLEARANCE_M = 0.5
PATH_CLEARANCE_M = 0.25
PASSAGE_PATH_CLEARANCE_M = 0.2
PATH_SAMPLE_M = 0.05
PASSAGE_WIDTH_M = 0.5
PASSAGE_MIN_LENGTH_M = 1.5


class PlanError(AssertionError):
    pass


def check(condition, message):
    if not condition:
        raise PlanError(message)


# ---------------------------------------------------------------------------
# Floor plan: an occupancy grid drawn in metres
# ---------------------------------------------------------------------------


class Rect:
    """A rectangle in cells, half-open: columns [i0, i1), rows [j0, j1)."""

    def __init__(self, i0, j0, i1, j1, kind, name=None, parent=None):
        self.i0, self.j0, self.i1, self.j1 = i0, j0, i1, j1
        self.kind, self.name, self.parent = kind, name, parent


def contact(a, b):
    """'edge' if two cell rectangles overlap or share an edge, 'corner' if they
    only meet diagonally, None if at least one cell lies between them."""
    ox = min(a.i1, b.i1) - max(a.i0, b.i0)  # > 0 overlap, 0 adjacent, < 0 gap
    oy = min(a.j1, b.j1) - max(a.j0, b.j0)
    if (ox > 0 and oy >= 0) or (ox >= 0 and oy > 0):
        return "edge"
    if ox == 0 and oy == 0:
        return "corner"
    return None


class Plan:
    def __init__(self, width_m, height_m, resolution, min_gap_m, solid_m):
        self.res = resolution
        self.width_m, self.height_m = width_m, height_m
        self.nx = self.cells(width_m)
        self.ny = self.cells(height_m)
        self.grid = bytearray([OCCUPIED]) * (self.nx * self.ny)  # row 0 = bottom
        self.min_gap_m = min_gap_m
        self.solid_m = solid_m
        self.carved = []  # Rects carved free, in drawing order
        self.passage = None  # (x0, y0, x1, y1) in metres
        self.finished = False

    # metres -> cells ------------------------------------------------------
    def cells(self, v):
        c = v / self.res
        n = round(c)
        check(abs(c - n) < 1e-6, "%r m is not a multiple of the resolution %r m" % (v, self.res))
        return n

    def _rect(self, x0, y0, x1, y1, kind, name=None, parent=None):
        r = Rect(self.cells(x0), self.cells(y0), self.cells(x1), self.cells(y1), kind, name, parent)
        check(0 <= r.i0 < r.i1 <= self.nx and 0 <= r.j0 < r.j1 <= self.ny,
              "%s %s (%g, %g)-(%g, %g) m is empty or leaves the map" % (kind, name or "", x0, y0, x1, y1))
        return r

    def _fill(self, r, value):
        for j in range(r.j0, r.j1):
            row = j * self.nx
            self.grid[row + r.i0:row + r.i1] = bytes([value]) * (r.i1 - r.i0)

    # drawing primitives -----------------------------------------------------
    def room(self, x0, y0, x1, y1, name=None, parent=None):
        """Carve a room, corridor or hall (free space)."""
        r = self._rect(x0, y0, x1, y1, "room", name, parent)
        self._fill(r, FREE)
        self.carved.append(r)
        return name

    def door(self, x0, y0, x1, y1, name=None, parent=None):
        """Carve an opening through a wall; at least min_gap_m wide."""
        check(max(x1 - x0, y1 - y0) >= self.min_gap_m - 1e-9,
              "door (%g, %g)-(%g, %g) is narrower than %g m" % (x0, y0, x1, y1, self.min_gap_m))
        r = self._rect(x0, y0, x1, y1, "door", name, parent)
        self._fill(r, FREE)
        self.carved.append(r)
        return name

    def human_passage(self, x0, y0, x1, y1, name=None, parent=None):
        """Carve the one passage only a person fits through: 0.5 m wide, >= 1.5 m long."""
        check(self.passage is None, "only one human-only passage per map")
        w, h = x1 - x0, y1 - y0
        check(abs(min(w, h) - PASSAGE_WIDTH_M) < 1e-9, "passage must be %g m wide" % PASSAGE_WIDTH_M)
        check(max(w, h) >= PASSAGE_MIN_LENGTH_M - 1e-9, "passage must be >= %g m long" % PASSAGE_MIN_LENGTH_M)
        r = self._rect(x0, y0, x1, y1, "passage", name, parent)
        self._fill(r, FREE)
        self.carved.append(r)
        self.passage = (x0, y0, x1, y1)
        return name

    def block(self, x0, y0, x1, y1):
        """Put back solid: a wall piece, pillar, counter, shelf."""
        self._fill(self._rect(x0, y0, x1, y1, "block"), OCCUPIED)

    def hwall(self, y, x0, x1, t=0.25):
        self.block(x0, y, x1, y + t)

    def vwall(self, x, y0, y1, t=0.25):
        self.block(x, y0, x + t, y1)

    # cell access ------------------------------------------------------------
    def value(self, i, j):
        if 0 <= i < self.nx and 0 <= j < self.ny:
            return self.grid[j * self.nx + i]
        return OCCUPIED

    def is_free(self, i, j):
        return 0 <= i < self.nx and 0 <= j < self.ny and self.grid[j * self.nx + i] == FREE

    def cell_of(self, x, y):
        return int(math.floor(x / self.res)), int(math.floor(y / self.res))

    def centre(self, i, j):
        return (i + 0.5) * self.res, (j + 0.5) * self.res

    def in_passage(self, x, y, margin):
        if self.passage is None:
            return False
        x0, y0, x1, y1 = self.passage
        return x0 - margin <= x <= x1 + margin and y0 - margin <= y <= y1 + margin

    def finish(self):
        """Solid mass deeper than solid_m from free space becomes unknown."""
        k = self.cells(self.solid_m)
        for idx in range(self.nx * self.ny):  # idempotent: start again from solid
            if self.grid[idx] == UNKNOWN:
                self.grid[idx] = OCCUPIED
        near = bytearray(self.nx * self.ny)  # 1 = within k cells (Chebyshev) of free
        for j in range(self.ny):
            for i in range(self.nx):
                if self.grid[j * self.nx + i] == FREE:
                    for jj in range(max(0, j - k), min(self.ny, j + k + 1)):
                        row = jj * self.nx
                        lo, hi = max(0, i - k), min(self.nx, i + k + 1)
                        near[row + lo:row + hi] = b"\x01" * (hi - lo)
        for idx in range(self.nx * self.ny):
            if self.grid[idx] != FREE and not near[idx]:
                self.grid[idx] = UNKNOWN
        self.finished = True

    # output -----------------------------------------------------------------
    def pgm_bytes(self):
        header = b"P5\n%d %d\n255\n" % (self.nx, self.ny)
        rows = [bytes(self.grid[j * self.nx:(j + 1) * self.nx]) for j in range(self.ny - 1, -1, -1)]
        return header + b"".join(rows)  # top row first, as an image is

    def map_yaml(self):
        return ("image: map.pgm\n"
                "resolution: %s\n"
                "origin: [0.0, 0.0, 0.0]\n"
                "negate: 0\n"
                "occupied_thresh: 0.65\n"
                "free_thresh: 0.196\n"
                "mode: trinary\n" % num(self.res))


# ---------------------------------------------------------------------------
# Geometry checks on the grid
# ---------------------------------------------------------------------------


def point_clearance(plan, x, y, cap):
    """Exact distance from a point to the nearest non-free cell (as a square), capped."""
    res = plan.res
    ci, cj = plan.cell_of(x, y)
    k = int(math.ceil(cap / res)) + 1
    best = cap
    for j in range(cj - k, cj + k + 1):
        dy = max(j * res - y, 0.0, y - (j + 1) * res)
        if dy >= best:
            continue
        for i in range(ci - k, ci + k + 1):
            if plan.is_free(i, j):
                continue
            dx = max(i * res - x, 0.0, x - (i + 1) * res)
            d = math.hypot(dx, dy)
            if d < best:
                best = d
    return best


def cell_clearances(plan, cap):
    """Per free cell: (edge, centre) clearance, i.e. the distance from the cell
    centre to the nearest non-free cell's square, and to its centre. Values
    >= cap are reported as cap."""
    res = plan.res
    k = int(math.ceil(cap / res)) + 1
    offsets = []
    for dj in range(-k, k + 1):
        for di in range(-k, k + 1):
            if di or dj:
                e = math.hypot(max(0.0, abs(di) - 0.5), max(0.0, abs(dj) - 0.5)) * res
                if e < cap:
                    offsets.append((e, math.hypot(di, dj) * res, di, dj))
    offsets.sort()
    n = plan.nx * plan.ny
    edge = [0.0] * n
    cent = [0.0] * n
    for j in range(plan.ny):
        for i in range(plan.nx):
            idx = j * plan.nx + i
            if plan.grid[idx] != FREE:
                continue
            be, bc = cap, cap
            for e, c, di, dj in offsets:
                if e >= bc:
                    break
                if not plan.is_free(i + di, j + dj):
                    if be == cap:
                        be = e
                    if c < bc:
                        bc = c
            edge[idx], cent[idx] = min(be, cap), min(bc, cap)
    return edge, cent


def components(nx, ny, member, eight):
    """Label connected components of cells where member[idx] is true."""
    label = [-1] * (nx * ny)
    sizes = []
    steps = [(1, 0), (-1, 0), (0, 1), (0, -1)]
    if eight:
        steps += [(1, 1), (1, -1), (-1, 1), (-1, -1)]
    for start in range(nx * ny):
        if not member[start] or label[start] >= 0:
            continue
        c = len(sizes)
        label[start] = c
        queue = deque([start])
        size = 0
        while queue:
            idx = queue.popleft()
            size += 1
            i, j = idx % nx, idx // nx
            for di, dj in steps:
                ii, jj = i + di, j + dj
                if 0 <= ii < nx and 0 <= jj < ny:
                    nidx = jj * nx + ii
                    if member[nidx] and label[nidx] < 0:
                        label[nidx] = c
                        queue.append(nidx)
        sizes.append(size)
    return label, sizes


def geodesic(plan, member, a, b):
    """Shortest 8-connected path length (m) between two points over member cells,
    no corner cutting. Returns math.inf if b is unreachable."""
    nx, ny, res = plan.nx, plan.ny, plan.res
    ai, aj = plan.cell_of(*a)
    bi, bj = plan.cell_of(*b)
    start, goal = aj * nx + ai, bj * nx + bi
    check(member[start] and member[goal], "geodesic endpoints %s, %s not in the cell set" % (a, b))
    dist = {start: 0.0}
    heap = [(0.0, start)]
    diag = math.sqrt(2.0) * res
    while heap:
        d, idx = heapq.heappop(heap)
        if idx == goal:
            return d
        if d > dist.get(idx, math.inf):
            continue
        i, j = idx % nx, idx // nx
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                if not (di or dj):
                    continue
                ii, jj = i + di, j + dj
                if not (0 <= ii < nx and 0 <= jj < ny):
                    continue
                nidx = jj * nx + ii
                if not member[nidx]:
                    continue
                if di and dj and not (member[j * nx + ii] and member[jj * nx + i]):
                    continue
                nd = d + (diag if di and dj else res)
                if nd < dist.get(nidx, math.inf):
                    dist[nidx] = nd
                    heapq.heappush(heap, (nd, nidx))
    return math.inf


def narrow_cells(plan):
    """Free cells whose horizontal and vertical free runs are both shorter than
    min_gap_m: openings narrower than allowed."""
    nx, ny = plan.nx, plan.ny
    need = int(math.ceil(plan.min_gap_m / plan.res - 1e-6))
    hrun = [0] * (nx * ny)
    vrun = [0] * (nx * ny)
    for j in range(ny):
        i = 0
        while i < nx:
            if plan.grid[j * nx + i] != FREE:
                i += 1
                continue
            k = i
            while k < nx and plan.grid[j * nx + k] == FREE:
                k += 1
            for m in range(i, k):
                hrun[j * nx + m] = k - i
            i = k
    for i in range(nx):
        j = 0
        while j < ny:
            if plan.grid[j * nx + i] != FREE:
                j += 1
                continue
            k = j
            while k < ny and plan.grid[k * nx + i] == FREE:
                k += 1
            for m in range(j, k):
                vrun[m * nx + i] = k - j
            j = k
    bad = []
    for idx in range(nx * ny):
        if plan.grid[idx] == FREE and min(hrun[idx], vrun[idx]) < need:
            x, y = plan.centre(idx % nx, idx // nx)
            if not plan.in_passage(x, y, 0.0):
                bad.append((round(x, 3), round(y, 3)))
    return bad


def sample_polyline(points, step):
    out = [tuple(points[0])]
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        n = max(1, int(math.ceil(math.hypot(x1 - x0, y1 - y0) / step)))
        for s in range(1, n + 1):
            t = s / n
            out.append((x0 + t * (x1 - x0), y0 + t * (y1 - y0)))
    return out


def polyline_length(points):
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(points, points[1:]))


def validate(env):
    """All assertions on one environment; returns a dict of facts for the summary."""
    plan, sc, name = env.plan, env.scenario, env.name
    nx, ny = plan.nx, plan.ny
    facts = {}
    check(plan.finished, name + ": plan not finished")

    # border is wall; free cells never touch unknown
    for i in range(nx):
        check(plan.grid[i] != FREE and plan.grid[(ny - 1) * nx + i] != FREE, name + ": free cell on the map border")
    for j in range(ny):
        check(plan.grid[j * nx] != FREE and plan.grid[j * nx + nx - 1] != FREE, name + ": free cell on the map border")
    for j in range(ny):
        for i in range(nx):
            if plan.grid[j * nx + i] == UNKNOWN:
                for di in (-1, 0, 1):
                    for dj in (-1, 0, 1):
                        check(not plan.is_free(i + di, j + dj), name + ": unknown cell next to free space")

    # free space is one 4-connected component
    free = [v == FREE for v in plan.grid]
    label, sizes = components(nx, ny, free, eight=False)
    check(len(sizes) == 1, "%s: free space has %d components %s" % (name, len(sizes), sizes))
    facts["free_fraction"] = sum(free) / float(nx * ny)

    # openings
    bad = narrow_cells(plan)
    check(not bad, "%s: %d free cells in openings narrower than %g m, e.g. %s"
          % (name, len(bad), plan.min_gap_m, bad[:5]))

    # destinations
    names = [d["name"] for d in sc["destinations"]]
    check(len(set(names)) == len(names), name + ": duplicate destination names")
    pos = {}
    for d in sc["destinations"]:
        x, y = d["x"], d["y"]
        check(plan.is_free(*plan.cell_of(x, y)), "%s: destination %s (%g, %g) not in free space" % (name, d["name"], x, y))
        c = point_clearance(plan, x, y, 1.0)
        check(c >= DESTINATION_CLEARANCE_M - 1e-9, "%s: destination %s (%g, %g) only %.3f m from a wall"
              % (name, d["name"], x, y, c))
        pos[d["name"]] = (x, y)

    # transitions
    for src, row in sc.get("transitions", {}).items():
        check(src in pos, "%s: transitions from unknown destination %s" % (name, src))
        for dst, p in row.items():
            check(dst in pos and dst != src, "%s: transition %s -> %s" % (name, src, dst))
            check(0.0 < p <= 1.0, "%s: transition %s -> %s probability %g" % (name, src, dst, p))
        check(abs(sum(row.values()) - 1.0) < 1e-9, "%s: transitions from %s do not sum to 1" % (name, src))

    # paths
    through_passage = 0
    for k, path in enumerate(sc.get("paths", [])):
        tag = "%s: path %d (%s -> %s)" % (name, k + 1, path["from"], path["to"])
        check(path["from"] in pos and path["to"] in pos and path["from"] != path["to"], tag + ": bad endpoints")
        pts = path["points"]
        check(math.hypot(pts[0][0] - pos[path["from"]][0], pts[0][1] - pos[path["from"]][1]) < 1e-9,
              tag + ": does not start at its origin")
        check(math.hypot(pts[-1][0] - pos[path["to"]][0], pts[-1][1] - pos[path["to"]][1]) < 1e-9,
              tag + ": does not end at its destination")
        uses = False
        for x, y in sample_polyline(pts, PATH_SAMPLE_M):
            check(plan.is_free(*plan.cell_of(x, y)), "%s: sample (%.2f, %.2f) not free" % (tag, x, y))
            in_passage = plan.in_passage(x, y, 0.5)
            uses = uses or plan.in_passage(x, y, 0.0)
            need = PASSAGE_PATH_CLEARANCE_M if in_passage else PATH_CLEARANCE_M
            c = point_clearance(plan, x, y, 1.0)
            check(c >= need - 1e-9, "%s: sample (%.2f, %.2f) only %.3f m from a wall" % (tag, x, y, c))
        through_passage += uses
        path["_uses_passage"] = uses
    if sc.get("paths"):
        check(through_passage == (1 if plan.passage else 0),
              "%s: %d paths use the human-only passage" % (name, through_passage))

    # robot / human passability
    rr = sc["robot"]["radius_m"]
    hr = sc["human"]["radius_m"]
    cap = max(rr, hr) + 2 * plan.res
    edge, cent = cell_clearances(plan, cap)
    robot_strict = [free[i] and edge[i] >= rr - 1e-9 for i in range(nx * ny)]  # whole disk in free cells
    robot_lenient = [free[i] and cent[i] >= rr - 1e-9 for i in range(nx * ny)]  # centre-to-centre
    human = [free[i] and cent[i] >= hr - 1e-9 for i in range(nx * ny)]
    rlabel, rsizes = components(nx, ny, robot_strict, eight=True)
    dest_comps = set(rlabel[plan.cell_of(*p)[1] * nx + plan.cell_of(*p)[0]] for p in pos.values())
    check(len(dest_comps) == 1 and -1 not in dest_comps,
          "%s: the robot cannot reach every destination" % name)

    # where only the person fits: human cells farther than robot radius (+1 cell)
    # from any cell the robot's centre may occupy; small corner slivers ignored
    reach = rr + plan.res + 1e-9
    k = int(math.ceil(reach / plan.res))
    covered = bytearray(nx * ny)
    disk = [(di, dj) for di in range(-k, k + 1) for dj in range(-k, k + 1)
            if math.hypot(di, dj) * plan.res <= reach]
    for idx in range(nx * ny):
        if robot_lenient[idx]:
            i, j = idx % nx, idx // nx
            for di, dj in disk:
                ii, jj = i + di, j + dj
                if 0 <= ii < nx and 0 <= jj < ny:
                    covered[jj * nx + ii] = 1
    only_human = [human[i] and not covered[i] for i in range(nx * ny)]
    hlabel, hsizes = components(nx, ny, only_human, eight=True)
    min_area = 0.2
    big = [c for c, s in enumerate(hsizes) if s * plan.res * plan.res >= min_area]
    if plan.passage is None:
        check(not big, "%s: places only the person fits: %d regions" % (name, len(big)))
        facts["passage"] = None
    else:
        check(len(big) == 1, "%s: %d human-only regions (want exactly 1)" % (name, len(big)))
        for idx in range(nx * ny):
            if hlabel[idx] == big[0]:
                x, y = plan.centre(idx % nx, idx // nx)
                check(plan.in_passage(x, y, 0.0), "%s: human-only region outside the passage at (%g, %g)" % (name, x, y))
        # the passage is a shortcut: ends 0.75 m outside its two mouths
        x0, y0, x1, y1 = plan.passage
        if x1 - x0 > y1 - y0:
            yc = (y0 + y1) / 2
            a, b = (x0 - 0.75, yc), (x1 + 0.75, yc)
        else:
            xc = (x0 + x1) / 2
            a, b = (xc, y0 - 0.75), (xc, y1 + 0.75)
        dh = geodesic(plan, human, a, b)
        dr = geodesic(plan, robot_strict, a, b)
        drl = geodesic(plan, robot_lenient, a, b)
        check(dh < 1.5 * max(x1 - x0, y1 - y0) + 2.0, "%s: person cannot use the passage (%.1f m)" % (name, dh))
        check(math.isfinite(dr), "%s: the robot has no way round the passage" % name)
        check(drl >= dh + 5.0 and dr >= 2 * dh, "%s: passage is no shortcut (person %.1f m, robot %.1f m)"
              % (name, dh, dr))
        facts["passage"] = (a, b, dh, dr)
        facts["passage_ends"] = (
            ((x0, (y0 + y1) / 2), (x1, (y0 + y1) / 2)) if x1 - x0 > y1 - y0
            else (((x0 + x1) / 2, y0), ((x0 + x1) / 2, y1)))

    # loops: holes in the robot's free space (non-robot cells not joined to the border)
    not_robot = [not v for v in robot_strict]
    olabel, osizes = components(nx, ny, not_robot, eight=True)
    facts["robot_loops"] = len(osizes) - 1
    nf = [v != FREE for v in plan.grid]
    flabel, fsizes = components(nx, ny, nf, eight=True)
    facts["free_loops"] = len(fsizes) - 1
    if env.loops == "none":
        check(len(fsizes) == 1, "%s: free space has %d loops (want a tree)" % (name, len(fsizes) - 1))
        check_rect_tree(plan, name)
    elif env.loops == "several":
        check(facts["robot_loops"] >= 2, "%s: only %d loops for the robot" % (name, facts["robot_loops"]))
    return facts


def check_rect_tree(plan, name):
    """The carved rectangles touch exactly along the declared parent links,
    which form a tree: each rectangle touches its parent and nothing else."""
    rects = plan.carved
    by_name = {}
    for r in rects:
        check(r.name and r.name not in by_name, "%s: tree rectangles need unique names" % name)
        by_name[r.name] = r
    declared = set()
    for r in rects[1:]:
        check(r.parent in by_name, "%s: %s has no parent" % (name, r.name))
        declared.add(frozenset((r.name, r.parent)))
    check(rects[0].parent is None, "%s: the root has a parent" % name)
    found = set()
    for a_idx in range(len(rects)):
        for b_idx in range(a_idx + 1, len(rects)):
            a, b = rects[a_idx], rects[b_idx]
            c = contact(a, b)
            check(c != "corner", "%s: %s and %s meet at a corner" % (name, a.name, b.name))
            if c == "edge":
                found.add(frozenset((a.name, b.name)))
    check(found == declared, "%s: rectangles touch as %s, declared %s"
          % (name, sorted(map(sorted, found - declared)), sorted(map(sorted, declared - found))))
    check(len(found) == len(rects) - 1, "%s: not a tree" % name)


# ---------------------------------------------------------------------------
# Output
# ---------------------------------------------------------------------------


def num(v):
    if isinstance(v, bool):
        raise TypeError(v)
    if isinstance(v, int):
        return str(v)
    r = round(float(v), 6)
    return repr(r)


def flow(d):
    parts = []
    for k, v in d.items():
        if isinstance(v, (list, tuple)):
            parts.append("%s: [%s]" % (k, ", ".join(num(x) for x in v)))
        elif isinstance(v, str):
            parts.append("%s: %s" % (k, v))
        else:
            parts.append("%s: %s" % (k, num(v)))
    return "{" + ", ".join(parts) + "}"


def scenario_yaml(env):
    sc = env.scenario
    out = ["# %s: %s" % (env.name, env.title),
           "# Generated by data/generate_environments.py; edit that script, not this file.",
           "map: map.yaml"]
    for key in ("robot", "human", "sensor", "dynamic_obstacles", "graph"):
        out.append("%s %s" % ((key + ":").ljust(7), flow(sc[key])))
    out.append("destinations:")
    width = max(len(d["name"]) for d in sc["destinations"]) + 1
    for d in sc["destinations"]:
        out.append("  - {name: %s x: %s, y: %s}" % ((d["name"] + ",").ljust(width), num(d["x"]), num(d["y"])))
    if sc.get("transitions"):
        out.append("transitions:")
        for src, row in sc["transitions"].items():
            out.append("  %s: {%s}" % (src, ", ".join("%s: %s" % (k, num(v)) for k, v in row.items())))
    if sc.get("paths"):
        out.append("paths:")
        for k, p in enumerate(sc["paths"]):
            out.append("  # %d: %s" % (k + 1, p["note"]))
            pts = ", ".join("[%s, %s]" % (num(x), num(y)) for x, y in p["points"])
            out.append("  - {from: %s, to: %s, weight: %s, points: [%s]}" % (p["from"], p["to"], num(p["weight"]), pts))
    return "\n".join(out) + "\n"


def fmt_pt(p):
    return "(%s, %s)" % (num(p[0]), num(p[1]))


def env_readme(env, facts):
    plan, sc = env.plan, env.scenario
    lines = ["# %s — %s" % (env.name, env.title), ""]
    lines += [env.description, ""]
    lines += ["* Dissertation: %s." % env.figure,
              "* Size: %s m × %s m, resolution %s m → %d × %d cells; %.1f %% free."
              % (num(plan.width_m), num(plan.height_m), num(plan.res), plan.nx, plan.ny, 100 * facts["free_fraction"]),
              "* Robot radius %s m, person radius %s m, graph node spacing %s m."
              % (num(sc["robot"]["radius_m"]), num(sc["human"]["radius_m"]), num(sc["graph"]["node_spacing_m"])),
              ""]
    lines += ["## Destinations", "", "| name | x (m) | y (m) | where |", "|---|---|---|---|"]
    for d in sc["destinations"]:
        lines.append("| %s | %s | %s | %s |" % (d["name"], num(d["x"]), num(d["y"]), d.get("where", "")))
    lines.append("")
    lines += ["## Human-only passage", ""]
    if plan.passage is None:
        lines += [env.passage_text or "None.", ""]
    else:
        (ax, ay), (bx, by) = facts["passage_ends"]
        a, b, dh, dr = facts["passage"]
        x0, y0, x1, y1 = plan.passage
        lines += ["%s Its ends are at %s and %s (the rectangle x %s–%s, y %s–%s m): %s m wide, %s m long. "
                  "Along its centre line the walls are 0.25 m away, enough for the person (radius %s m) but not "
                  "for the robot (radius %s m). From %s to %s the person walks %.1f m through it; "
                  "the robot's shortest way round is %.1f m."
                  % (env.passage_text, fmt_pt((ax, ay)), fmt_pt((bx, by)), num(x0), num(x1), num(y0), num(y1),
                     num(min(x1 - x0, y1 - y0)), num(max(x1 - x0, y1 - y0)), num(sc["human"]["radius_m"]),
                     num(sc["robot"]["radius_m"]), fmt_pt(a), fmt_pt(b), dh, dr), ""]
    if sc.get("paths"):
        lines += ["## Typical paths", "", "| # | from | to | length (m) | kind |", "|---|---|---|---|---|"]
        for k, p in enumerate(sc["paths"]):
            lines.append("| %d | %s | %s | %.1f | %s |" % (k + 1, p["from"], p["to"], polyline_length(p["points"]), p["note"]))
        lines.append("")
    if env.notes:
        lines += ["## Notes", ""] + ["* " + n for n in env.notes] + [""]
    lines += ["Regenerate with `python3 data/generate_environments.py` (do not edit the files by hand).", ""]
    return "\n".join(lines)


def index_readme(envs, facts):
    lines = ["# Environments", "",
             "Maps and scenarios shipped with foresight. The dissertation's environments exist only as figures;",
             "these are our own floor plans built to its descriptions (sizes, resolutions, node spacing,",
             "human-only passages, one cluttered and one tree-like environment). Each folder holds `map.yaml` +",
             "`map.pgm` (ROS map_server, trinary: 254 free, 0 occupied, 205 unknown; origin at the lower-left",
             "pixel, y up), `scenario.yaml` (destinations, typical paths, robot/person/sensor parameters) and a",
             "README with the destinations and the human-only passage.", "",
             "| environment | models | dissertation | size (m) | resolution (m) | cells | destinations | human-only passage |",
             "|---|---|---|---|---|---|---|---|"]
    for env in envs:
        f = facts[env.name]
        if env.plan.passage:
            (ax, ay), (bx, by) = f["passage_ends"]
            passage = "%s – %s" % (fmt_pt((ax, ay)), fmt_pt((bx, by)))
        else:
            passage = "none"
        lines.append("| [%s](%s/) | %s | %s | %s × %s | %s | %d × %d | %d | %s |"
                     % (env.name, env.name, env.title, env.figure, num(env.plan.width_m), num(env.plan.height_m),
                        num(env.plan.res), env.plan.nx, env.plan.ny, len(env.scenario["destinations"]), passage))
    validation = [env.name for env in envs if env.figure == VALIDATION_FIGURE]
    if validation:
        lines += ["", "%s are validation floors for following (chapter 5): built with the same rules and parameters"
                  % ", ".join("`%s`" % n for n in validation),
                  "as `follow`, but with their own layouts, to check that a following policy generalises. Nothing",
                  "is tuned or chosen on them (no learning parameter, default or heuristic), and they ship no",
                  "trajectory file (`foresight follow-trajectories` generates one from the typical paths)."]
    lines += ["", "All files are generated: regenerate with `python3 data/generate_environments.py`.",
              "The script checks every map before writing it (connected free space, wall border, destinations",
              ">= 0.5 m from walls, typical paths in free space >= 0.25 m from walls, openings wide enough for",
              "the robot except the one human-only passage, which must be a shortcut, and no loop in the",
              "tree-like map) and fails loudly otherwise.", "",
              "Note for map compilers: each human-only passage is exactly 2 cells (0.5 m) wide. Its centre line",
              "(the medial axis of the free-space polygon) is 0.25 m from both walls, as is a passage cell centre",
              "from the nearest occupied cell centre: the person (radius 0.2 m) passes, the robot (0.3 m) does not.",
              "Measuring from a cell centre to the nearest occupied cell's edge gives only 0.125 m and would block",
              "the person too, and boundary simplification must not move the passage walls inwards.", ""]
    return "\n".join(lines)


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(path, mode, **({} if mode == "wb" else {"encoding": "utf-8", "newline": "\n"})) as f:
        f.write(data)


# ---------------------------------------------------------------------------
# The environments
# ---------------------------------------------------------------------------


class Env:
    def __init__(self, name, title, figure, description, plan, scenario,
                 passage_text=None, loops="any", notes=()):
        self.name, self.title, self.figure, self.description = name, title, figure, description
        self.plan, self.scenario = plan, scenario
        self.passage_text, self.loops, self.notes = passage_text, loops, list(notes)


def dest(name, x, y, where=""):
    return {"name": name, "x": x, "y": y, "where": where}


def chapter4_parameters():
    # 4.4.1: Robotino, 45 cm diameter; poses known from motion capture (no
    # occlusions, no false negatives); robot and person at about the same speed.
    return {
        "robot": {"radius_m": 0.225, "speed_mps": 1.0, "fov_deg": 58, "range_m": 10.0, "rotate_s": 6.0},
        "human": {"radius_m": 0.2, "speed_mps": [0.9, 1.1], "wait_s": [10, 60], "visits": 1},
        "sensor": {"false_negative": [0.0, 0.0]},
        "dynamic_obstacles": {"count": [0, 0], "speed_mps": [0.5, 1.2], "radius_m": 0.3},
        "graph": {"node_spacing_m": 0.6},
    }


def large_parameters(visits, obstacles):
    # 5.5.1 / 6.5.1: 58° FOV (ASUS Xtion), 10 m range, false negatives 0.05..0.15
    # growing with distance, 1.5 m node spacing, robot radius 0.3 m so that the
    # 0.5 m passage is passable only for the person (radius 0.2 m).
    return {
        "robot": {"radius_m": 0.3, "speed_mps": 1.0, "fov_deg": 58, "range_m": 10.0, "rotate_s": 6.0},
        "human": {"radius_m": 0.2, "speed_mps": [0.5, 1.2], "wait_s": [10, 60], "visits": visits},
        "sensor": {"false_negative": [0.05, 0.15]},
        "dynamic_obstacles": {"count": list(obstacles), "speed_mps": [0.5, 1.2], "radius_m": 0.3},
        "graph": {"node_spacing_m": 1.5},
    }


def known_a():
    # 4.8 m x 3.6 m motion-capture lab, 3 cm cells; 2-cell (6 cm) walls.
    p = Plan(4.8, 3.6, 0.03, min_gap_m=0.75, solid_m=0.15)
    p.room(0.06, 0.06, 4.74, 3.54)     # the lab
    p.block(0.9, 1.2, 1.5, 1.8)        # the obstacle on the left (a 0.6 m cabinet), walkable all round
    sc = chapter4_parameters()
    sc["destinations"] = [
        dest("start", 2.7, 0.9, "fixed start, bottom middle"),
        dest("d1", 0.9, 2.7, "top left, beyond the obstacle"),
        dest("d2", 2.7, 2.7, "top middle"),
        dest("d3", 3.9, 2.7, "top right"),
    ]
    return Env("known_a", "lab with a fixed start and three destinations", "Sec. 4.4.1, Fig. 7a",
               "A 4.8 m × 3.6 m lab (motion capture, chapter 4). The person always starts at `start` (bottom "
               "middle) and walks to one of three destinations in the upper part of the room; the trajectories "
               "overlap at first, which makes the destination hard to predict. A 0.6 m × 0.6 m obstacle on the "
               "left (x 0.9–1.5, y 1.2–1.8 m) leaves at least 0.84 m on every side, so test trajectories with "
               "detours can loop around it (Figs. 9, 10). At the 0.6 m planning grid of chapter 4 the room is "
               "8 × 6 = 48 cells; destinations sit at 0.6 m cell centres.",
               p, sc, passage_text="None (chapter 4 has no narrow passage).",
               notes=["Poses are known (motion capture), so the sensor has no false negatives and there are no "
                      "dynamic obstacles; `visits: 1` because each trajectory ends at its destination.",
                      "Walls are 2 cells (6 cm) thick; the inside of the obstacle is unknown (205), as a scan "
                      "would leave it."])


def known_b():
    p = Plan(4.8, 3.6, 0.03, min_gap_m=0.75, solid_m=0.15)
    p.room(0.06, 0.06, 4.74, 3.54)     # the lab
    p.block(1.5, 2.1, 1.8, 2.4)        # small box, upper left
    p.block(3.0, 1.2, 3.3, 1.5)        # small box, lower right
    p.block(3.3, 2.4, 3.6, 2.7)        # small box, upper right
    p.block(1.2, 0.9, 1.5, 1.2)        # small box, lower left
    sc = chapter4_parameters()
    sc["destinations"] = [
        dest("door", 0.6, 0.6, "lower left corner"),
        dest("desk", 4.2, 0.6, "lower right corner"),
        dest("shelf", 4.2, 3.0, "upper right corner"),
        dest("sofa", 0.6, 3.0, "upper left corner"),
        dest("table", 2.4, 1.8, "centre"),
    ]
    return Env("known_b", "lab with five designated locations", "Sec. 4.4.1, Fig. 7b",
               "A 4.8 m × 3.6 m lab (motion capture, chapter 4) in which the person walks between five "
               "designated locations (four near the corners, one in the centre). Four small 0.3 m boxes stand "
               "between the locations, so straight lines are not always possible; every gap is at least "
               "0.75 m wide, so the 45 cm robot fits everywhere.",
               p, sc, passage_text="None (chapter 4 has no narrow passage).",
               notes=["Poses are known (motion capture): no false negatives, no dynamic obstacles, "
                      "`visits: 1`. Transitions default to uniform over the other locations (4.4.2 trains on "
                      "every combination of designated locations)."])


def follow():
    p = Plan(41.0, 20.5, 0.25, min_gap_m=1.0, solid_m=0.5)
    # Outer walls 0.5 m; inner walls 0.25 m. A 2 m corridor runs west-east.
    p.room(0.5, 9.0, 40.5, 11.0)                 # main corridor; west end: entrance
    # north side (y 11.25 .. 20.0)
    p.room(0.5, 11.25, 7.75, 20.0)               # open office
    p.door(5.0, 11.0, 6.25, 11.25)
    p.block(1.5, 14.0, 5.5, 14.75)               # desk row
    p.block(1.5, 17.0, 5.5, 17.75)               # desk row
    p.room(8.0, 11.25, 14.0, 20.0)               # office (the person's desk)
    p.door(9.0, 11.0, 10.25, 11.25)
    # x 14..18: service core (stairs, shafts), solid, with the narrow service passage
    p.human_passage(14.0, 16.5, 18.0, 17.0)
    p.room(18.0, 11.25, 26.0, 20.0)              # lab
    p.door(24.0, 11.0, 25.25, 11.25)
    p.block(19.5, 12.75, 21.0, 15.0)             # lab bench
    p.room(26.25, 11.25, 33.0, 20.0)             # seminar room
    p.door(29.0, 11.0, 30.25, 11.25)
    p.room(33.25, 11.25, 40.5, 20.0)             # library
    p.door(34.5, 11.0, 35.75, 11.25)
    for x in (35.0, 37.25):                      # shelves
        p.block(x, 13.5, x + 0.5, 18.5)
    # south side (y 0.5 .. 8.75)
    p.room(0.5, 0.5, 9.0, 8.75)                  # kitchen
    p.door(6.5, 8.75, 7.75, 9.0)
    p.block(0.5, 1.5, 1.25, 6.5)                 # kitchen counter on the west wall
    p.room(9.25, 0.5, 19.0, 8.75)                # workshop
    p.door(16.5, 8.75, 17.75, 9.0)
    p.block(11.0, 3.0, 16.0, 4.5)                # workbench
    p.room(19.25, 0.5, 21.25, 9.0)               # side corridor to the stairs (south end)
    p.room(21.5, 0.5, 30.0, 8.75)                # meeting room
    p.door(21.25, 3.0, 21.5, 4.25)               # west door, from the side corridor
    p.door(28.0, 8.75, 29.25, 9.0)               # north door, from the main corridor
    p.room(30.25, 0.5, 40.5, 8.75)               # copy room
    p.door(31.0, 8.75, 32.25, 9.0)
    p.block(38.5, 2.0, 40.5, 6.0)                # printers and paper store
    p.finish()

    sc = large_parameters(visits=1, obstacles=(0, 0))
    sc["destinations"] = [
        dest("entrance", 1.5, 10.0, "west end of the main corridor"),
        dest("office", 11.0, 16.5, "office, north side"),
        dest("lab", 22.5, 16.5, "lab, north side, east of the service core"),
        dest("kitchen", 4.0, 4.5, "kitchen, south-west"),
        dest("meeting", 25.75, 4.5, "meeting room, south side"),
        dest("printer", 36.0, 4.5, "copy room, south-east"),
    ]
    sc["transitions"] = {
        "entrance": {"office": 0.4, "kitchen": 0.3, "meeting": 0.3},
        "office": {"lab": 0.4, "printer": 0.3, "kitchen": 0.3},
        "meeting": {"entrance": 1.0},
    }
    door_office, door_kitchen = 9.625, 7.125  # door centre lines (x)
    sc["paths"] = [
        {"from": "office", "to": "kitchen", "weight": 1.0,
         "note": "detour: down the side corridor to the stairs and back, then to the kitchen (Fig. 12, path 1)",
         "points": [[11.0, 16.5], [door_office, 12.5], [door_office, 10.0], [20.0, 10.0], [20.0, 1.75],
                    [20.5, 1.75], [20.5, 10.0], [door_kitchen, 10.0], [door_kitchen, 7.5], [4.0, 4.5]]},
        {"from": "office", "to": "printer", "weight": 1.0,
         "note": "shortest (shares its start with path 1; Fig. 12, path 2)",
         "points": [[11.0, 16.5], [door_office, 12.5], [door_office, 10.0], [31.625, 10.0], [31.625, 7.5],
                    [36.0, 4.5]]},
        {"from": "office", "to": "lab", "weight": 1.0,
         "note": "shortest for the person, through the human-only passage",
         "points": [[11.0, 16.5], [13.0, 16.75], [19.0, 16.75], [22.5, 16.5]]},
        {"from": "entrance", "to": "office", "weight": 1.0,
         "note": "shortest",
         "points": [[1.5, 10.0], [door_office, 10.0], [door_office, 12.5], [11.0, 16.5]]},
        {"from": "entrance", "to": "kitchen", "weight": 1.0,
         "note": "shortest",
         "points": [[1.5, 10.0], [door_kitchen, 10.0], [door_kitchen, 7.5], [4.0, 4.5]]},
        {"from": "entrance", "to": "meeting", "weight": 1.0,
         "note": "detour (+3 m): past the side corridor, in by the north door",
         "points": [[1.5, 10.0], [28.625, 10.0], [28.625, 7.5], [25.75, 4.5]]},
        {"from": "meeting", "to": "entrance", "weight": 1.0,
         "note": "shortest: west door, side corridor, main corridor",
         "points": [[25.75, 4.5], [22.5, 3.625], [20.25, 3.625], [20.25, 10.0], [1.5, 10.0]]},
    ]
    return Env("follow", "office floor for following under occlusions", "Secs. 5.4.1, 5.5.1, 5.5.2, Figs. 13 and 15",
               "An office floor (chapter 5): a 2 m main corridor from west to east, five rooms on the north side "
               "and four on the south, a 2 m side corridor south to the stairs, and one narrow service passage "
               "through the solid service core (x 14–18 m) that links the office and the lab. Doors are 1.25 m, "
               "walls 0.25 m (outer walls 0.5 m). The meeting room has two doors, so at room level there is one "
               "loop (side corridor – meeting room – main corridor); furniture (desk rows, benches, shelves) "
               "stands free in several rooms. Seven typical routes as in Fig. 15: four "
               "shortest, two with detours, one through the human-only passage.",
               p, sc,
               passage_text="A 0.5 m × 4 m service passage through the service core, between the office "
                            "(west) and the lab (east).",
               notes=["Transitions follow the seven routes (one route per pair); destinations without routes "
                      "(lab, kitchen, printer) default to uniform transitions with generated paths.",
                      "Section 5.5 uses no dynamic obstacles, hence `count: [0, 0]`; `visits: 1` because each "
                      "simulated trajectory is one route."])


VALIDATION_FIGURE = "none (validation floor for Ch. 5, built like Sec. 5.5.1; not used to choose any default)"

VALIDATION_NOTE = ("Validation floor for following (chapter 5), built with the same rules, parameters and checks as "
                   "`data/follow` but with its own layout. It exists to check that a following policy generalises: "
                   "nothing (learning parameters, defaults, heuristics) may be tuned or chosen on it.")

FOLLOW_NOTES = ["No trajectory file is shipped: `foresight follow-trajectories` generates one from the typical "
                "paths (the person model), and `follow-train` / `follow-bench` read it with `--trajectories`.",
                "Section 5.5 uses no dynamic obstacles, hence `count: [0, 0]`; `visits: 1` because each simulated "
                "trajectory is one route."]


def follow_b():
    p = Plan(41.0, 20.5, 0.25, min_gap_m=1.0, solid_m=0.5)
    # An L-shaped 2 m corridor: west-east along y 8..10, then north along x 27..29
    # to the north wall. Rooms on both sides of both legs.
    p.room(0.5, 8.0, 29.0, 10.0)                 # west-east leg; west end: reception
    p.room(27.0, 10.0, 29.0, 20.0)               # south-north leg, to the north wall
    # south of the west-east leg (y 0.5 .. 7.75)
    p.room(0.5, 0.5, 8.0, 7.75)                  # canteen
    p.door(5.0, 7.75, 6.25, 8.0)
    p.block(0.5, 1.5, 1.25, 5.5)                 # counter on the west wall
    p.block(2.5, 2.5, 6.0, 3.25)                 # table
    p.room(8.25, 0.5, 19.0, 7.75)                # open-plan office, two doors
    p.door(9.5, 7.75, 10.75, 8.0)                # west door
    p.door(16.5, 7.75, 17.75, 8.0)               # east door
    p.block(10.0, 2.0, 17.5, 2.75)               # desk rows
    p.block(10.0, 4.5, 17.5, 5.25)
    p.room(19.25, 0.5, 29.0, 7.75)               # store
    p.door(21.0, 7.75, 22.25, 8.0)
    p.block(25.5, 2.0, 26.0, 6.0)                # shelves
    p.block(27.0, 2.0, 27.5, 6.0)
    # east of the south-north leg (x 29.25 .. 40.5)
    p.room(29.25, 0.5, 40.5, 11.0)               # workshop, door at the corner of the L
    p.door(29.0, 8.25, 29.25, 9.75)
    p.block(32.0, 3.0, 38.0, 4.5)                # workbench
    p.room(29.25, 11.25, 40.5, 20.0)             # lab
    p.door(29.0, 16.0, 29.25, 17.25)
    p.block(31.5, 12.75, 39.0, 13.5)             # lab benches
    p.block(31.5, 18.0, 39.0, 18.75)
    # north of the west-east leg, west of the south-north leg (y 10.25 .. 20.0)
    p.room(0.5, 10.25, 8.5, 20.0)                # meeting room
    p.door(3.0, 10.0, 4.25, 10.25)
    p.block(2.5, 14.0, 6.5, 16.0)                # meeting table
    p.room(8.75, 10.25, 17.75, 20.0)             # office (the person's desk)
    p.door(12.0, 10.0, 13.25, 10.25)
    p.block(10.0, 17.5, 16.5, 18.25)             # desk row
    # x 18..26.75, y 10..12.5: solid service strip (shafts, stores) under the
    # library, with the narrow service passage from the corridor
    p.room(18.0, 12.5, 26.75, 20.0)              # library, door on the south-north leg
    p.door(26.75, 18.0, 27.0, 19.25)
    p.block(19.5, 14.0, 20.0, 18.5)              # shelves
    p.block(24.0, 14.0, 24.5, 18.5)
    p.human_passage(22.0, 10.0, 22.5, 12.5)
    p.finish()

    sc = large_parameters(visits=1, obstacles=(0, 0))
    sc["destinations"] = [
        dest("reception", 1.5, 9.0, "west end of the west-east corridor"),
        dest("canteen", 4.0, 5.5, "canteen, south-west"),
        dest("office", 13.0, 15.0, "office, north of the west-east corridor"),
        dest("library", 22.5, 16.0, "library in the inner corner of the L (door on the south-north corridor)"),
        dest("lab", 35.75, 15.75, "lab, east of the south-north corridor"),
        dest("workshop", 35.0, 7.0, "workshop, south-east, door at the corner of the L"),
        dest("store", 24.0, 4.0, "store, south of the corridor"),
    ]
    sc["transitions"] = {
        "reception": {"office": 0.4, "lab": 0.3, "workshop": 0.3},
        "office": {"library": 0.5, "canteen": 0.5},
        "lab": {"canteen": 1.0},
        "workshop": {"reception": 1.0},
        "canteen": {"store": 1.0},
    }
    yc, xl = 9.0, 28.0  # corridor centre lines
    office_door, canteen_door, store_door = 12.625, 5.625, 21.625
    sc["paths"] = [
        {"from": "reception", "to": "office", "weight": 1.0,
         "note": "shortest",
         "points": [[1.5, yc], [office_door, yc], [office_door, 11.0], [13.0, 15.0]]},
        {"from": "reception", "to": "lab", "weight": 1.0,
         "note": "shortest: along the west-east corridor, then north (shares its start with path 3)",
         "points": [[1.5, yc], [xl, yc], [xl, 16.625], [30.0, 16.625], [35.75, 15.75]]},
        {"from": "reception", "to": "workshop", "weight": 1.0,
         "note": "shortest: straight on at the corner of the L (splits from path 2 there)",
         "points": [[1.5, yc], [30.0, yc], [35.0, 7.0]]},
        {"from": "office", "to": "library", "weight": 1.0,
         "note": "shortest for the person, through the human-only passage",
         "points": [[13.0, 15.0], [office_door, 11.0], [office_door, yc], [22.25, yc], [22.25, 13.0], [22.5, 16.0]]},
        {"from": "office", "to": "canteen", "weight": 1.0,
         "note": "shortest (shares its start with path 4, then turns west)",
         "points": [[13.0, 15.0], [office_door, 11.0], [office_door, yc], [canteen_door, yc], [canteen_door, 7.0],
                    [4.0, 5.5]]},
        {"from": "lab", "to": "canteen", "weight": 1.0,
         "note": "detour: through the open-plan office, in by its east door and out by its west door",
         "points": [[35.75, 15.75], [30.0, 16.625], [xl, 16.625], [xl, yc], [17.125, yc], [17.125, 6.5],
                    [10.125, 6.5], [10.125, yc], [canteen_door, yc], [canteen_door, 7.0], [4.0, 5.5]]},
        {"from": "workshop", "to": "reception", "weight": 1.0,
         "note": "shortest",
         "points": [[35.0, 7.0], [30.0, yc], [1.5, yc]]},
        {"from": "canteen", "to": "store", "weight": 1.0,
         "note": "shortest",
         "points": [[4.0, 5.5], [canteen_door, 7.0], [canteen_door, yc], [store_door, yc], [store_door, 7.0],
                    [24.0, 4.0]]},
    ]
    return Env("follow_b", "validation floor for following: L-shaped corridor", VALIDATION_FIGURE,
               VALIDATION_NOTE + " An L-shaped 2 m corridor runs from the reception at the west end eastwards "
               "(y 8–10 m) and turns north at x 27–29 m up to the north wall. South of it lie the canteen, an "
               "open-plan office with two doors (at room level the one loop) and a store; east of the north leg a workshop "
               "(door at the corner of the L) and a lab; north of the west leg a meeting room, an office and, in "
               "the inner corner of the L, the library, whose door is on the north leg near its end. A solid "
               "2.5 m service strip under the library carries the narrow service passage from the corridor into "
               "the library. Doors are 1.25 m (1.5 m at the workshop), walls 0.25 m (outer walls 0.5 m); "
               "furniture stands free in most rooms. Eight typical routes: six shortest, one detour, one through "
               "the human-only passage.",
               p, sc,
               passage_text="A 0.5 m × 2.5 m service passage through the solid strip under the library, from "
                            "the west-east corridor (south) into the library (north).",
               notes=["Transitions follow the eight routes (one route per pair); destinations without a row "
                      "(library, store) default to uniform transitions with generated paths."] + FOLLOW_NOTES)


def follow_c():
    p = Plan(40.0, 20.0, 0.25, min_gap_m=1.0, solid_m=0.5)
    # A T-shaped 2 m corridor: the main corridor along the south facade (rooms on
    # its north side only) and a stem north from its middle to the north wall.
    p.room(0.5, 0.5, 39.5, 2.5)                  # main corridor; west end: reception
    p.room(19.0, 2.5, 21.0, 19.5)                # stem
    # west wing (x 0.5 .. 18.75)
    p.room(0.5, 2.75, 9.0, 10.0)                 # kitchen
    p.door(6.0, 2.5, 7.25, 2.75)
    p.block(0.5, 4.0, 1.25, 8.5)                 # counter on the west wall
    p.block(5.75, 5.0, 7.75, 6.5)                # table
    p.room(9.25, 2.75, 18.75, 10.0)              # office
    p.door(14.0, 2.5, 15.25, 2.75)
    p.block(10.5, 5.0, 13.0, 6.0)                # desks
    p.block(15.0, 5.0, 17.5, 6.0)
    # y 10 .. 12: solid archive band (compact shelving, shafts) with the narrow passage
    p.human_passage(4.0, 10.0, 4.5, 12.0)
    p.room(0.5, 12.0, 18.75, 19.5)               # studio, door on the stem only
    p.door(18.75, 16.0, 19.0, 17.25)
    p.block(9.0, 12.0, 9.25, 16.5)               # partition wall from the south wall
    p.block(13.0, 14.0, 15.0, 15.0)              # work table
    # east wing (x 21.25 .. 39.5)
    p.room(21.25, 2.75, 30.0, 11.0)              # lab, doors onto the main corridor and the stem
    p.door(23.0, 2.5, 24.25, 2.75)
    p.door(21.0, 8.0, 21.25, 9.25)
    p.block(24.5, 5.0, 28.5, 6.0)                # lab bench
    p.room(30.25, 2.75, 39.5, 11.0)              # copy room
    p.door(32.0, 2.5, 33.25, 2.75)
    p.block(37.5, 6.0, 39.5, 9.0)                # printers
    p.room(21.25, 11.25, 39.5, 19.5)             # meeting room
    p.door(21.0, 14.5, 21.25, 15.75)
    p.block(27.0, 14.0, 34.0, 16.5)              # conference table
    p.finish()

    sc = large_parameters(visits=1, obstacles=(0, 0))
    sc["destinations"] = [
        dest("reception", 2.0, 1.5, "west end of the main corridor"),
        dest("kitchen", 3.25, 6.0, "kitchen, west wing"),
        dest("office", 14.0, 8.0, "office, west wing"),
        dest("studio", 4.5, 15.5, "studio, north-west (door on the stem, behind a partition)"),
        dest("lab", 26.5, 8.5, "lab, east wing (two doors)"),
        dest("copy", 34.5, 7.0, "copy room, east wing"),
        dest("meeting", 25.0, 15.25, "meeting room, north-east"),
    ]
    sc["transitions"] = {
        "reception": {"meeting": 0.5, "copy": 0.5},
        "kitchen": {"studio": 1.0},
        "studio": {"copy": 1.0},
        "meeting": {"reception": 1.0},
        "copy": {"office": 1.0},
        "lab": {"kitchen": 1.0},
    }
    yc, xs = 1.5, 20.0  # corridor centre lines
    kitchen_door, office_door, lab_door, copy_door = 6.625, 14.625, 23.625, 32.625
    sc["paths"] = [
        {"from": "reception", "to": "meeting", "weight": 1.0,
         "note": "shortest: along the main corridor, up the stem (shares its start with path 2)",
         "points": [[2.0, yc], [xs, yc], [xs, 15.125], [22.0, 15.125], [25.0, 15.25]]},
        {"from": "reception", "to": "copy", "weight": 1.0,
         "note": "shortest: straight on past the stem (splits from path 1 there)",
         "points": [[2.0, yc], [copy_door, yc], [copy_door, 3.5], [34.5, 7.0]]},
        {"from": "kitchen", "to": "studio", "weight": 1.0,
         "note": "shortest for the person, through the human-only passage",
         "points": [[3.25, 6.0], [4.25, 9.0], [4.25, 13.0], [4.5, 15.5]]},
        {"from": "studio", "to": "copy", "weight": 1.0,
         "note": "shortest: round the partition, down the stem, along the main corridor",
         "points": [[4.5, 15.5], [9.125, 18.0], [17.5, 16.625], [xs, 16.625], [xs, yc], [copy_door, yc],
                    [copy_door, 3.5], [34.5, 7.0]]},
        {"from": "meeting", "to": "reception", "weight": 1.0,
         "note": "detour: through the lab, in by its stem door and out by its corridor door",
         "points": [[25.0, 15.25], [22.0, 15.125], [xs, 15.125], [xs, 8.625], [22.5, 8.625], [lab_door, 4.0],
                    [lab_door, yc], [2.0, yc]]},
        {"from": "copy", "to": "office", "weight": 1.0,
         "note": "shortest",
         "points": [[34.5, 7.0], [copy_door, 3.5], [copy_door, yc], [office_door, yc], [office_door, 3.5],
                    [14.0, 8.0]]},
        {"from": "lab", "to": "kitchen", "weight": 1.0,
         "note": "shortest",
         "points": [[26.5, 8.5], [23.75, 7.5], [lab_door, 4.0], [lab_door, yc], [kitchen_door, yc],
                    [kitchen_door, 3.5], [3.25, 6.0]]},
    ]
    return Env("follow_c", "validation floor for following: T-shaped corridor", VALIDATION_FIGURE,
               VALIDATION_NOTE + " A T-shaped 2 m corridor: the main corridor runs along the south facade "
               "(rooms on its north side only) and a stem leaves its middle (x 19–21 m) northwards to the north "
               "wall. West of the stem lie the kitchen and an office on the main corridor and, behind a solid "
               "2 m archive band, a studio whose only door is on the stem, half divided by a partition "
               "wall; east of the stem a lab with doors onto both corridors (at room level the one loop), a copy room and a "
               "meeting room. The narrow passage through the archive band links the kitchen and the studio. "
               "Doors are 1.25 m, walls 0.25 m (outer walls 0.5 m). Seven typical routes: five shortest, one "
               "detour, one through the human-only passage.",
               p, sc,
               passage_text="A 0.5 m × 2 m passage through the archive band, from the kitchen (south) to the "
                            "studio (north).",
               notes=["Transitions follow the seven routes (one route per pair); the office, which has no row, "
                      "defaults to uniform transitions with generated paths."] + FOLLOW_NOTES)


def follow_d():
    p = Plan(42.0, 20.0, 0.25, min_gap_m=1.0, solid_m=0.5)
    # A 2 m ring corridor (x 8..34, y 5..15) round a core of two rooms; rooms
    # outside the ring on all four sides.
    p.room(8.0, 5.0, 34.0, 7.0)                  # south leg
    p.room(8.0, 13.0, 34.0, 15.0)                # north leg
    p.room(8.0, 7.0, 10.0, 13.0)                 # west leg
    p.room(32.0, 7.0, 34.0, 13.0)                # east leg
    # core (y 7.25 .. 12.75)
    p.room(10.25, 7.25, 20.75, 12.75)            # seminar room
    p.door(14.0, 12.75, 15.25, 13.0)
    p.block(12.5, 9.25, 18.5, 10.75)             # seminar table
    p.room(21.0, 7.25, 31.75, 12.75)             # canteen, a through-room between the legs
    p.door(25.0, 12.75, 26.25, 13.0)
    p.door(25.0, 7.0, 26.25, 7.25)
    p.block(22.5, 9.5, 24.0, 10.5)               # tables
    p.block(27.5, 9.5, 29.0, 10.5)
    # west: the lobby, the full height of the floor
    p.room(0.5, 0.5, 7.75, 19.5)                 # lobby
    p.door(7.75, 9.0, 8.0, 11.0)
    p.block(3.0, 12.5, 6.0, 13.25)               # reception desk
    # north (y 15.25 .. 19.5)
    p.room(8.0, 15.25, 20.0, 19.5)               # office
    p.door(13.0, 15.0, 14.25, 15.25)
    p.block(9.5, 17.0, 12.5, 17.75)              # desks
    p.block(15.0, 17.0, 18.5, 17.75)
    p.room(20.25, 15.25, 34.0, 19.5)             # studio
    p.door(28.0, 15.0, 29.25, 15.25)
    p.block(22.0, 17.0, 26.0, 18.0)              # drawing table
    # east (x 34.25 .. 41.5)
    p.room(34.25, 9.25, 41.5, 19.5)              # lab
    p.door(34.0, 11.0, 34.25, 12.25)
    p.block(36.5, 12.0, 37.0, 17.5)              # shelves
    p.room(34.25, 0.5, 41.5, 9.0)                # workshop
    p.door(34.0, 7.25, 34.25, 8.75)
    p.block(37.0, 4.0, 40.0, 5.5)                # workbench
    # south (y 0.5 .. 4.75)
    p.room(8.0, 0.5, 20.0, 4.75)                 # store
    p.door(11.5, 4.75, 12.75, 5.0)
    p.block(14.0, 1.5, 18.5, 2.0)                # shelves
    p.room(20.25, 0.5, 31.75, 4.75)              # kitchen
    p.door(22.0, 4.75, 23.25, 5.0)
    p.block(24.0, 0.5, 29.0, 1.25)               # counter on the south wall
    # x 31.75 .. 34.25: solid plant room with the narrow service passage
    p.human_passage(31.75, 2.0, 34.25, 2.5)
    p.finish()

    sc = large_parameters(visits=1, obstacles=(0, 0))
    sc["destinations"] = [
        dest("lobby", 4.0, 10.0, "lobby, west of the ring"),
        dest("office", 13.75, 17.5, "office, north-west"),
        dest("studio", 30.0, 17.5, "studio, north-east"),
        dest("seminar", 15.5, 11.75, "seminar room, inside the ring"),
        dest("kitchen", 27.0, 3.0, "kitchen, south"),
        dest("workshop", 37.5, 7.0, "workshop, south-east"),
        dest("store", 10.5, 2.5, "store, south-west"),
    ]
    sc["transitions"] = {
        "lobby": {"studio": 0.5, "workshop": 0.5},
        "kitchen": {"workshop": 1.0},
        "office": {"kitchen": 1.0},
        "studio": {"seminar": 1.0},
        "seminar": {"lobby": 1.0},
        "workshop": {"store": 1.0},
        "store": {"office": 1.0},
    }
    ys, yn, xw, xe = 6.0, 14.0, 9.0, 33.0  # ring centre lines
    office_door, studio_door, seminar_door, store_door, kitchen_door = 13.625, 28.625, 14.625, 12.125, 22.625
    sc["paths"] = [
        {"from": "lobby", "to": "studio", "weight": 1.0,
         "note": "shortest: north on the west leg, east on the north leg (shares its start with path 2)",
         "points": [[4.0, 10.0], [xw, 10.0], [xw, yn], [studio_door, yn], [studio_door, 16.0], [30.0, 17.5]]},
        {"from": "lobby", "to": "workshop", "weight": 1.0,
         "note": "shortest: south on the west leg (splits from path 1 there), east on the south leg",
         "points": [[4.0, 10.0], [xw, 10.0], [xw, ys], [xe, ys], [xe, 8.0], [35.5, 8.0], [37.5, 7.0]]},
        {"from": "kitchen", "to": "workshop", "weight": 1.0,
         "note": "shortest for the person, through the human-only passage",
         "points": [[27.0, 3.0], [30.5, 2.25], [35.5, 2.25], [35.75, 6.25], [37.5, 7.0]]},
        {"from": "office", "to": "kitchen", "weight": 1.0,
         "note": "detour: the long way round the ring (north leg, east leg, south leg) instead of through the "
                 "canteen",
         "points": [[13.75, 17.5], [office_door, 15.75], [office_door, yn], [xe, yn], [xe, ys], [kitchen_door, ys],
                    [kitchen_door, 4.0], [27.0, 3.0]]},
        {"from": "studio", "to": "seminar", "weight": 1.0,
         "note": "shortest",
         "points": [[30.0, 17.5], [studio_door, 16.0], [studio_door, yn], [seminar_door, yn], [seminar_door, 12.0],
                    [15.5, 11.75]]},
        {"from": "seminar", "to": "lobby", "weight": 1.0,
         "note": "shortest",
         "points": [[15.5, 11.75], [seminar_door, 12.5], [seminar_door, yn], [xw, yn], [xw, 10.0], [4.0, 10.0]]},
        {"from": "workshop", "to": "store", "weight": 1.0,
         "note": "shortest: east leg, south leg",
         "points": [[37.5, 7.0], [35.5, 8.0], [xe, 8.0], [xe, ys], [store_door, ys], [store_door, 4.0],
                    [10.5, 2.5]]},
        {"from": "store", "to": "office", "weight": 1.0,
         "note": "shortest: west leg, north leg",
         "points": [[10.5, 2.5], [store_door, 4.0], [store_door, ys], [xw, ys], [xw, yn], [office_door, yn],
                    [office_door, 15.75], [13.75, 17.5]]},
    ]
    return Env("follow_d", "validation floor for following: ring corridor", VALIDATION_FIGURE,
               VALIDATION_NOTE + " A 2 m ring corridor (x 8–34 m, y 5–15 m) runs round a core of two rooms: a "
               "seminar room and a canteen with doors onto both the north and the south leg, so besides the ring "
               "itself there is a second loop through the canteen. Outside the ring: a lobby the full height of "
               "the floor in the west (door onto the west leg), an office and a studio in the north, a lab and a "
               "workshop in the east, a store and a kitchen in the south. Between the kitchen and the workshop a "
               "solid 2.5 m plant room carries the narrow service passage. Doors are 1.25 m (2 m at the lobby), "
               "walls 0.25 m (outer walls 0.5 m). Eight typical routes: six shortest, one detour (the long way "
               "round the ring), one through the human-only passage.",
               p, sc,
               passage_text="A 0.5 m × 2.5 m service passage through the plant room in the south-east, from the "
                            "kitchen (west) to the workshop (east).",
               notes=["Every destination has a transition row and every transition one route."] + FOLLOW_NOTES)


def find1():
    p = Plan(41.0, 20.5, 0.25, min_gap_m=1.0, solid_m=0.5)
    # Two west-east corridors joined by three north-south ones: two loops, plus
    # a room with two doors (a third way between the corridors).
    p.room(0.5, 5.0, 40.5, 7.0)                  # south corridor
    p.room(0.5, 13.5, 40.5, 15.5)                # north corridor
    p.room(0.5, 7.0, 2.5, 13.5)                  # west corridor
    p.room(38.5, 7.0, 40.5, 13.5)                # east corridor
    p.room(19.5, 7.0, 21.5, 13.5)                # middle corridor
    # central block, west half (x 2.75 .. 19.25, y 7.25 .. 13.25)
    p.room(2.75, 7.25, 10.0, 13.25)              # kitchen, doors to both corridors
    p.door(5.0, 7.0, 6.25, 7.25)
    p.door(7.5, 13.25, 8.75, 13.5)
    p.block(4.5, 9.5, 8.0, 11.0)                 # kitchen island
    p.room(10.25, 7.25, 19.25, 13.25)            # seminar room
    p.door(14.0, 13.25, 15.25, 13.5)
    # central block, east half (x 21.75 .. 38.25); a narrow passage between two rooms
    p.room(21.75, 7.25, 29.75, 13.25)            # workshop
    p.door(24.0, 7.0, 25.25, 7.25)
    p.human_passage(30.0, 7.0, 30.5, 13.5)       # between workshop and lounge, corridor to corridor
    p.room(30.75, 7.25, 38.25, 13.25)            # lounge
    p.door(34.0, 13.25, 35.25, 13.5)
    # south rooms (y 0.5 .. 4.75), doors onto the south corridor
    p.room(0.5, 0.5, 9.0, 4.75)                  # office
    p.door(6.0, 4.75, 7.25, 5.0)
    p.room(9.25, 0.5, 19.0, 4.75)                # store
    p.door(12.0, 4.75, 13.25, 5.0)
    p.room(19.25, 0.5, 29.0, 4.75)               # copy room
    p.door(22.0, 4.75, 23.25, 5.0)
    p.room(29.25, 0.5, 40.5, 4.75)               # lab
    p.door(36.0, 4.75, 37.25, 5.0)
    # north rooms (y 15.75 .. 20.0), doors onto the north corridor
    p.room(0.5, 15.75, 10.0, 20.0)               # library
    p.door(4.0, 15.5, 5.25, 15.75)
    p.room(10.25, 15.75, 20.0, 20.0)             # studio
    p.door(16.0, 15.5, 17.25, 15.75)
    p.room(20.25, 15.75, 30.0, 20.0)             # meeting room
    p.door(23.0, 15.5, 24.25, 15.75)
    p.room(30.25, 15.75, 40.5, 20.0)             # board room
    p.door(32.0, 15.5, 33.25, 15.75)
    p.finish()
    sc = large_parameters(visits=4, obstacles=(3, 5))
    sc["destinations"] = [
        dest("office", 4.5, 2.5, "south-west room"),
        dest("studio", 15.0, 18.0, "north room, west half"),
        dest("kitchen", 6.0, 8.5, "central block, west (two doors)"),
        dest("copy", 24.0, 2.5, "south room, east of the middle corridor"),
        dest("lounge", 34.5, 10.25, "central block, east"),
        dest("board", 35.5, 18.0, "north-east room"),
    ]
    return Env("find1", "office floor with loops", "Secs. 6.2, 6.5.1, Fig. 19 (left)",
               "An office floor for finding (chapter 6): two west-east corridors (y 5–7 and 13.5–15.5 m) "
               "joined by three north-south corridors (west, middle, east), so there are several alternative "
               "paths between most destinations; the kitchen in the central block has doors onto both "
               "corridors, a further alternative. Rooms line the outer walls. A 6.5 m narrow passage between "
               "the workshop and the lounge joins the two corridors for the person only (the dotted line of "
               "orange nodes in Fig. 19).",
               p, sc,
               passage_text="A 0.5 m × 6.5 m passage between the workshop and the lounge, from the south "
                            "corridor to the north corridor.",
               loops="several",
               notes=["Transitions default to uniform (6.5.1: all destinations equally likely); typical paths "
                      "are generated by the compiler.",
                      "3–5 dynamic obstacles and `visits: 4` as in 6.5.1."])


def find2():
    p = Plan(41.0, 20.5, 0.25, min_gap_m=1.0, solid_m=0.5)
    # Three open-plan halls, heavily cluttered with partitions and pillars.
    p.room(0.5, 0.5, 40.5, 20.0)                 # the whole floor, then walls go back in
    # divider 1: a thin wall at x 13.0 with three wide openings
    p.vwall(13.0, 0.5, 2.5)
    p.vwall(13.0, 4.0, 9.0)
    p.vwall(13.0, 10.5, 15.5)
    p.vwall(13.0, 17.0, 20.0)
    # divider 2: a 2 m service core at x 26..28 (toilets, shafts), open at both
    # ends for the robot, with a narrow slot through its middle for the person
    p.block(26.0, 0.5, 28.0, 1.25)
    p.block(26.0, 2.75, 28.0, 10.0)
    p.block(26.0, 10.5, 28.0, 17.75)
    p.block(26.0, 19.25, 28.0, 20.0)
    p.human_passage(26.0, 10.0, 28.0, 10.5)
    # west hall (x 0.5 .. 13.0): L-shaped cubicle partitions
    for cx in (2.0, 7.0):
        for cy in (2.0, 7.5, 13.0):
            p.hwall(cy, cx, cx + 3.0)            # desk partition
            p.vwall(cx, cy, cy + 2.5)            # side partition
    for cx in (2.0, 7.0):
        p.hwall(17.5, cx, cx + 3.0)              # desk row along the north wall
    p.block(11.0, 17.5, 11.5, 18.0)              # pillar
    p.block(11.0, 5.75, 11.5, 6.25)              # pillar
    # middle hall (x 13.25 .. 26.0): a 3 x 4 grid of pillars, some joined by walls
    for px in (16.0, 19.25, 22.5):
        for py in (3.25, 7.5, 11.75, 16.0):
            p.block(px, py, px + 0.5, py + 0.5)
    p.vwall(16.25, 3.75, 7.5)                    # wall between two pillars
    p.hwall(12.0, 19.75, 22.5)                   # wall between two pillars
    p.vwall(22.75, 12.25, 16.0)                  # wall between two pillars
    p.hwall(3.5, 19.75, 22.5)
    p.hwall(17.75, 13.25, 15.0)                  # stub from the divider
    p.vwall(24.5, 5.0, 9.5)                      # free-standing screen
    # east hall (x 28.0 .. 40.5): a glass-less meeting box with two doors, screens, pillars
    p.hwall(12.0, 31.0, 36.0)                    # meeting box, south wall
    p.hwall(17.0, 31.0, 33.0)                    # north wall, door 33.0..34.5
    p.hwall(17.0, 34.5, 36.0)
    p.vwall(31.0, 12.0, 17.25)                   # west wall
    p.vwall(35.75, 12.25, 14.0)                  # east wall, door 14.0..15.25
    p.vwall(35.75, 15.25, 17.25)
    p.hwall(4.0, 29.5, 33.0)                     # screens
    p.vwall(35.0, 2.0, 6.0)
    p.hwall(8.5, 31.5, 38.0)
    p.vwall(38.5, 10.0, 13.5)
    p.vwall(29.5, 9.0, 12.5)                     # screen in front of the slot
    p.vwall(33.5, 18.5, 20.0)                    # stub from the north wall
    p.block(29.5, 6.0, 30.0, 6.5)                # pillars
    p.block(38.25, 16.25, 38.75, 16.75)
    p.block(30.0, 18.5, 30.5, 19.0)
    p.finish()
    sc = large_parameters(visits=4, obstacles=(3, 5))
    sc["destinations"] = [
        dest("desk", 4.5, 4.0, "west hall, in a cubicle"),
        dest("lab", 9.5, 15.0, "west hall, north cubicles"),
        dest("coffee", 18.0, 9.5, "middle hall, among the pillars"),
        dest("printer", 24.0, 18.0, "middle hall, north-east"),
        dest("meeting", 33.5, 14.5, "east hall, meeting box"),
        dest("stores", 37.5, 3.0, "east hall, south-east"),
    ]
    return Env("find2", "cluttered open-plan floor", "Secs. 6.2, 6.5.1, Fig. 19 (middle)",
               "A cluttered open-plan floor (chapter 6): three halls separated by a thin wall with three "
               "openings (x 13 m) and a 2 m service core (x 26–28 m) that the robot can pass only at its two "
               "ends. Cubicle partitions, a grid of pillars partly joined by walls, free-standing screens and a "
               "meeting box with two doors break every line of sight; there are many alternative paths. A "
               "narrow slot through the middle of the service core is the human-only passage.",
               p, sc,
               passage_text="A 0.5 m × 2 m slot through the middle of the service core, between the middle and "
                            "the east hall.",
               loops="several",
               notes=["Every gap between clutter is at least 1.0 m, so the robot fits everywhere except the slot.",
                      "Transitions default to uniform; typical paths are generated by the compiler. "
                      "3–5 dynamic obstacles and `visits: 4` as in 6.5.1."])


def find3():
    p = Plan(41.0, 20.5, 0.25, min_gap_m=1.0, solid_m=0.5)
    # A tree of rectangles: every rectangle touches exactly its parent.
    p.room(0.5, 9.25, 40.5, 11.25, "spine")                            # main corridor
    p.room(8.0, 11.25, 10.0, 20.0, "north1", "spine")                  # branch corridor
    p.room(10.0, 15.0, 20.0, 17.0, "north1east", "north1")             # sub-branch
    p.room(19.5, 0.5, 21.5, 9.25, "south1", "spine")                   # branch corridor
    p.room(9.0, 4.0, 19.5, 6.0, "south1west", "south1")                # sub-branch
    p.room(30.0, 11.25, 32.0, 20.0, "north2", "spine")                 # branch corridor
    p.room(33.0, 0.5, 35.0, 9.25, "south2", "spine")                   # branch corridor
    # rooms (leaves), each reached through one door
    p.door(3.0, 11.25, 4.25, 11.5, "d_office", "spine")
    p.room(0.5, 11.5, 7.75, 20.0, "office", "d_office")
    p.door(14.0, 17.0, 15.25, 17.25, "d_lab", "north1east")
    p.room(10.25, 17.25, 20.0, 20.0, "lab", "d_lab")
    p.door(14.0, 14.75, 15.25, 15.0, "d_library", "north1east")
    p.room(10.25, 11.5, 20.0, 14.75, "library", "d_library")
    p.door(24.0, 11.25, 25.25, 11.5, "d_meeting", "spine")
    p.room(20.25, 11.5, 29.75, 20.0, "meeting", "d_meeting")
    p.door(32.0, 13.0, 32.25, 14.25, "d_studio", "north2")
    p.room(32.25, 11.5, 40.5, 15.5, "studio", "d_studio")
    p.door(32.0, 17.5, 32.25, 18.75, "d_lounge", "north2")
    p.room(32.25, 15.75, 40.5, 20.0, "lounge", "d_lounge")
    p.door(4.0, 9.0, 5.25, 9.25, "d_workshop", "spine")
    p.room(0.5, 0.5, 8.75, 9.0, "workshop", "d_workshop")
    p.door(12.0, 6.0, 13.25, 6.25, "d_store", "south1west")
    p.room(9.0, 6.25, 19.25, 9.0, "store", "d_store")
    p.door(15.0, 3.75, 16.25, 4.0, "d_kitchen", "south1west")
    p.room(9.0, 0.5, 19.25, 3.75, "kitchen", "d_kitchen")
    p.door(21.5, 5.0, 21.75, 6.25, "d_copy", "south1")
    p.room(21.75, 0.5, 32.75, 9.0, "copy", "d_copy")
    p.door(35.0, 4.0, 35.25, 5.25, "d_archive", "south2")
    p.room(35.25, 0.5, 40.5, 9.0, "archive", "d_archive")
    p.finish()
    sc = large_parameters(visits=4, obstacles=(3, 5))
    sc["destinations"] = [
        dest("office", 4.0, 15.5, "north-west room, off the main corridor"),
        dest("lab", 15.0, 18.625, "north room at the end of a sub-branch"),
        dest("kitchen", 14.0, 2.0, "south room off the south-west sub-branch"),
        dest("meeting", 25.0, 16.0, "north room, off the main corridor"),
        dest("lounge", 36.5, 18.0, "north-east room off the east branch"),
        dest("archive", 38.0, 4.5, "south-east room off the east branch"),
    ]
    return Env("find3", "tree-like office floor", "Secs. 6.2, 6.5.1, Fig. 19 (right)",
               "A tree-like floor (chapter 6): a 2 m main corridor from west to east with four 2 m branch "
               "corridors (two north, two south), two of them with a sub-branch; every room is a leaf with one "
               "door. There is exactly one path between any two places, for the robot and the person alike. "
               "The script builds the free space from a tree of rectangles (each touches only its parent) and "
               "asserts that the free space has no loop.",
               p, sc, passage_text="None: the tree-like environment has no human-only passage.",
               loops="none",
               notes=["Transitions default to uniform; typical paths are generated by the compiler. "
                      "3–5 dynamic obstacles and `visits: 4` as in 6.5.1."])


ENVIRONMENTS = [known_a, known_b, follow, follow_b, follow_c, follow_d, find1, find2, find3]


def main():
    envs = []
    facts = {}
    for make in ENVIRONMENTS:
        env = make()
        if not env.plan.finished:
            env.plan.finish()
        try:
            facts[env.name] = validate(env)
        except PlanError as e:
            sys.stderr.write("generate_environments.py: %s\n" % e)
            raise
        envs.append(env)
    for env in envs:
        folder = os.path.join(HERE, env.name)
        write(os.path.join(folder, "map.pgm"), env.plan.pgm_bytes())
        write(os.path.join(folder, "map.yaml"), env.plan.map_yaml())
        write(os.path.join(folder, "scenario.yaml"), scenario_yaml(env))
        write(os.path.join(folder, "README.md"), env_readme(env, facts[env.name]))
        f = facts[env.name]
        passage = "none"
        if f["passage"]:
            (ax, ay), (bx, by) = f["passage_ends"]
            passage = "%s-%s (person %.1f m, robot %.1f m)" % (fmt_pt((ax, ay)), fmt_pt((bx, by)), f["passage"][2], f["passage"][3])
        sys.stderr.write("%s: %dx%d cells at %s m, %.1f%% free, %d destinations, %d paths, %d loops, "
                         "human-only passage %s\n"
                         % (env.name, env.plan.nx, env.plan.ny, num(env.plan.res), 100 * f["free_fraction"],
                            len(env.scenario["destinations"]), len(env.scenario.get("paths", [])),
                            f["robot_loops"], passage))
    write(os.path.join(HERE, "README.md"), index_readme(envs, facts))


if __name__ == "__main__":
    main()
