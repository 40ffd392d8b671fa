#!/usr/bin/env python3
"""`foresight view` pages in headless Chromium, through Selenium (ctest render.viewer_browser).

Writes three pages with the CLI and drives each through window.foresight:
  * find1's map: select(k) for every node against `foresight export --format json`
    (visibility set of k, the FOV entries whose `from` is k, in export order), and
    route(a, b) against a Dijkstra over the export's robot-passable edges;
  * data/follow with a follow-bench episode and a follow-train policy: setStep over
    every step (the belief sums to 1 at each);
  * find1 with a find-bench episode: setStep over every step;
  * find1 with an assist-bench episode: setStep over every step (the belief, where
    the file records one, that is from the first hand-off on, sums to 1).
On every page: no console error and no request but the page itself. Screenshots go
to --screenshots (docs/viewer.md shows the ones made with --screenshots docs/images).

Skips (exit 77, one line) only where Chromium or chromedriver is missing. Every
browser and driver it starts runs in a process group of its own, bounded in time,
and is stopped on the way out, also on failure.

Usage: viewer_browser_test.py --foresight BIN --source-dir REPO --work DIR [--screenshots DIR]
"""
import argparse
import heapq
import json
import os
import subprocess
import sys
import time

SKIP = 77
TIME_LIMIT_S = 240  # the whole test; ctest's TIMEOUT is above it


def run(cmd, deadline):
    left = deadline - time.monotonic()
    if left <= 0:
        raise TimeoutError("time limit reached before: " + " ".join(cmd))
    subprocess.run(cmd, check=True, timeout=left, stdout=subprocess.DEVNULL)


def export_reference(path):
    with open(path) as f:
        j = json.load(f)
    fov_by_node = {}
    for entry in j["fov"]:  # in export order
        fov_by_node.setdefault(entry["from"], []).append(entry["nodes"])
    return j, fov_by_node


def dijkstra(export, source):
    """robot distances from `source` over the export's robot-passable edges"""
    adj = {}
    for e in export["edges"]:
        if e["robot"]:
            adj.setdefault(e["u"], []).append((e["v"], e["length_m"]))
            adj.setdefault(e["v"], []).append((e["u"], e["length_m"]))
    dist = {source: 0.0}
    heap = [(0.0, source)]
    while heap:
        d, k = heapq.heappop(heap)
        if d > dist[k]:
            continue
        for v, w in adj.get(k, []):
            if d + w < dist.get(v, float("inf")):
                dist[v] = d + w
                heapq.heappush(heap, (d + w, v))
    return dist


def check_select(browser, export, fov_by_node, failures):
    n = len(export["nodes"])
    got = browser.js("const out = []; for (let k = 0; k < arguments[0]; k++) out.push(window.foresight.select(k));"
                     " return out;", n)
    if len(got) != n:
        failures.append(f"select: {len(got)} answers for {n} nodes")
        return 0
    for k in range(n):
        want_visible = export["visibility"][str(k)]
        want_fov = fov_by_node.get(k, [])
        if got[k]["visible"] != want_visible:
            failures.append(f"select({k}).visible {got[k]['visible']} != export {want_visible}")
        if got[k]["fov"] != want_fov:
            failures.append(f"select({k}).fov {got[k]['fov']} != export {want_fov}")
    for bad in (-1, n, 1.5):
        if not browser.js("try { window.foresight.select(arguments[0]); return false; } catch (e) "
                          "{ return e instanceof RangeError; }", bad):
            failures.append(f"select({bad}) did not throw a RangeError")
    return n


def check_routes(browser, export, failures):
    n = len(export["nodes"])
    pairs = [(a, (a * 97 + 31) % n) for a in range(0, n, max(1, n // 12))]
    edges = {}
    for e in export["edges"]:
        if e["robot"]:
            key = (min(e["u"], e["v"]), max(e["u"], e["v"]))
            edges[key] = min(edges.get(key, float("inf")), e["length_m"])
    for a, b in pairs:
        r = browser.js("return window.foresight.route(arguments[0], arguments[1]);", a, b)
        d = dijkstra(export, a).get(b)
        if d is None:
            if r is not None:
                failures.append(f"route({a}, {b}) found a route the export has none for")
            continue
        if r is None or r["nodes"][0] != a or r["nodes"][-1] != b:
            failures.append(f"route({a}, {b}) = {r}, the export's graph joins them ({d:.3f} m)")
            continue
        length = 0.0
        for u, v in zip(r["nodes"], r["nodes"][1:]):
            w = edges.get((min(u, v), max(u, v)))
            if w is None:
                failures.append(f"route({a}, {b}): {u} -> {v} is no robot-passable edge")
                break
            length += w
        if abs(length - d) > 1e-3 + 1e-6 * d or abs(r["length_m"] - d) > 1e-3 + 1e-6 * d:
            failures.append(f"route({a}, {b}): {length:.4f} m (reported {r['length_m']:.4f}), shortest {d:.4f} m")
    return len(pairs)


def check_episode(browser, what, failures, belief_from_handoff=False):
    info = browser.js("return window.foresight.info();")
    steps = info["steps"]
    if steps < 2:
        failures.append(f"{what}: info().steps = {steps}")
        return 0
    answers = browser.js("const out = []; for (let i = 0; i < arguments[0]; i++) out.push(window.foresight.setStep(i));"
                         " return out;", steps)
    with_belief = 0
    for i, a in enumerate(answers):
        if a["step"] != i:
            failures.append(f"{what}: setStep({i}).step = {a['step']}")
        s = a["belief_sum"]
        if s is None and belief_from_handoff and with_belief == 0:
            continue  # an assist run records no belief before its first hand-off
        with_belief += 1
        if s is None or abs(s - 1.0) > 1e-4:
            failures.append(f"{what}: setStep({i}).belief_sum = {s}")
        for key, fields in (("robot", ("x", "y", "heading")), ("person", ("x", "y"))):
            if any(not isinstance(a[key].get(f), (int, float)) for f in fields):
                failures.append(f"{what}: setStep({i}).{key} = {a[key]}")
    if with_belief == 0:
        failures.append(f"{what}: no step shows a belief")
    if not browser.js("try { window.foresight.setStep(arguments[0]); return false; } catch (e) "
                      "{ return e instanceof RangeError; }", steps):
        failures.append(f"{what}: setStep({steps}) did not throw a RangeError")
    return steps


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--foresight", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--screenshots")
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(args.source_dir, "scripts"))
    import headless_chromium  # scripts/headless_chromium.py, shared with scripts/bench-viewer.sh
    missing = headless_chromium.missing()
    if missing:
        print("viewer_browser_test: SKIPPED: " + " and ".join(missing) +
              " not installed (scripts/install-deps.sh installs chromium and chromium-driver)")
        return SKIP
    import selenium  # noqa: F401  (python3-selenium; a missing module is a failure, not a skip)

    deadline = time.monotonic() + TIME_LIMIT_S
    fs, data, work = args.foresight, os.path.join(args.source_dir, "data"), args.work
    shots = args.screenshots or work
    os.makedirs(work, exist_ok=True)
    os.makedirs(shots, exist_ok=True)
    w = lambda name: os.path.join(work, name)  # noqa: E731
    # The inputs: both maps, find1's export, a follow episode and policy, a search and an assist episode.
    run([fs, "compile", os.path.join(data, "find1/scenario.yaml"), "-o", w("find1.fsm"), "-q"], deadline)
    run([fs, "compile", os.path.join(data, "follow/scenario.yaml"), "-o", w("follow.fsm"), "-q"], deadline)
    run([fs, "export", w("find1.fsm"), "--format", "json", "-o", w("find1.json"), "-q"], deadline)
    run([fs, "follow-train", w("follow.fsm"), "-o", w("follow.fsq"), "--episodes", "40", "--seed", "1",
         "--threads", "2", "-q"], deadline)
    run([fs, "follow-bench", w("follow.fsm"), "--trajectories", os.path.join(data, "follow/trajectories.json"),
         "--policy", w("follow.fsq"), "--methods", "learned", "--runs", "1", "--seed", "1", "--threads", "2", "-q",
         "--json", "--episode-json", w("follow-episode.json")], deadline)
    run([fs, "find-bench", w("find1.fsm"), "--runs", "3", "--seed", "2", "--threads", "2", "--methods", "full", "-q",
         "--json", "--episode-json", w("search-episode.json"), "--episode-run", "2"], deadline)
    run([fs, "follow-train", w("find1.fsm"), "-o", w("find1.fsq"), "--episodes", "40", "--seed", "1",
         "--threads", "2", "-q"], deadline)
    run([fs, "assist-bench", w("find1.fsm"), "--policy", w("find1.fsq"), "--runs", "1", "--duration-s", "300",
         "--particles", "200", "--seed", "1", "--threads", "2", "-q", "--json", "--episode-json",
         w("assist-episode.json"), "--episode-method", "handoff"], deadline)
    run([fs, "view", w("find1.fsm"), "-o", w("find1.html"), "-q"], deadline)
    run([fs, "view", w("follow.fsm"), "-o", w("follow.html"), "--episode", w("follow-episode.json"),
         "--policy", w("follow.fsq"), "-q"], deadline)
    run([fs, "view", w("find1.fsm"), "-o", w("search.html"), "--episode", w("search-episode.json"), "-q"], deadline)
    run([fs, "view", w("find1.fsm"), "-o", w("assist.html"), "--episode", w("assist-episode.json"), "-q"], deadline)
    export, fov_by_node = export_reference(w("find1.json"))

    failures = []
    counts = {}
    browser = headless_chromium.Browser(deadline - time.monotonic())
    try:
        url, _ = browser.open(w("find1.html"))
        info = browser.js("return window.foresight.info();")
        want = {"nodes": len(export["nodes"]), "edges": len(export["edges"]), "steps": 0, "map": "find1"}
        if info != want:
            failures.append(f"find1: info() = {info}, want {want}")
        counts["select"] = check_select(browser, export, fov_by_node, failures)
        counts["routes"] = check_routes(browser, export, failures)
        browser.js("window.foresight.select(5);")
        browser.driver.save_screenshot(os.path.join(shots, "viewer_find1.png"))
        failures += ["find1: " + p for p in browser.problems(url)]

        url, _ = browser.open(w("follow.html"))
        counts["follow steps"] = check_episode(browser, "follow episode", failures)
        step = browser.js("return Math.floor(window.foresight.info().steps / 2);")
        robot_node = browser.js("return window.foresight.setStep(arguments[0]).robot.node;", step)
        browser.js("window.foresight.select(arguments[0]);", robot_node)  # the policy at the robot's node
        browser.driver.save_screenshot(os.path.join(shots, "viewer_follow.png"))
        failures += ["follow: " + p for p in browser.problems(url)]

        url, _ = browser.open(w("search.html"))
        counts["search steps"] = check_episode(browser, "search episode", failures)
        browser.js("window.foresight.setStep(Math.floor(window.foresight.info().steps / 2));")
        browser.driver.save_screenshot(os.path.join(shots, "viewer_search.png"))
        failures += ["search: " + p for p in browser.problems(url)]

        url, _ = browser.open(w("assist.html"))
        counts["assist steps"] = check_episode(browser, "assist episode", failures, belief_from_handoff=True)
        failures += ["assist: " + p for p in browser.problems(url)]
    finally:
        browser.stop()
    for f in failures[:40]:
        print(f)
    summary = ", ".join(f"{v} {k}" for k, v in counts.items())
    print(f"viewer_browser_test: {summary}; {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
