#!/usr/bin/env python3
"""`foresight view` pages drawn by headless Firefox (ctest render.viewer_firefox).

Debian 12 has no geckodriver, so Firefox cannot be driven through window.foresight
as Chromium is (viewer_browser_test.py). This test checks what Firefox can be
asked without a driver: it opens find1's page and a page of one find-bench episode
from file:// (`firefox-esr --headless --screenshot`, a fresh profile, no network)
and reads the screenshots. The map pane must show find1's walls (cells of the
occupied grey); the map page its six destinations (the destination red); the
episode page its overlay (belief colours, the robot and its view cone: many
pixels of the pane differ from the map page's). A script that fails in Firefox,
or a page that draws nothing, fails the test.

Skips (exit 77, one line) only where firefox-esr is missing. Firefox runs in a
process group of its own, bounded in time, and is killed on the way out.

Usage: viewer_firefox_test.py --foresight BIN --source-dir REPO --work DIR
"""
import argparse
import os
import shutil
import signal
import subprocess
import sys
import time

from PIL import Image, ImageChops

SKIP = 77
TIME_LIMIT_S = 240  # the whole test; ctest's TIMEOUT is above it
OCCUPIED = (0x3C, 0x3C, 0x3C)  # render/include/foresight/render/palette.hpp: kOccupiedGrey
DESTINATION = (0xC6, 0x28, 0x28)  # kColorDestination
PANE_W = 560  # the map pane of a 900 px window (the panel takes the rest)


def run(cmd, deadline):
    left = deadline - time.monotonic()
    if left <= 0:
        raise TimeoutError("time limit reached before: " + " ".join(cmd))
    subprocess.run(cmd, check=True, timeout=left, stdout=subprocess.DEVNULL)


def screenshot(firefox, page, png, profile, deadline):
    """Firefox's own headless screenshot of `page`, in a process group of its own."""
    os.makedirs(profile, exist_ok=True)
    cmd = [firefox, "--headless", "--no-remote", "--profile", profile, "--window-size=900,700",
           "--screenshot", png, "file://" + os.path.abspath(page)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        proc.wait(timeout=max(1.0, min(120.0, deadline - time.monotonic())))
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    if not os.path.exists(png):
        raise RuntimeError("firefox wrote no screenshot of " + page)


def pane_counts(png):
    img = Image.open(png).convert("RGB")
    w, h = img.size
    occupied = destination = 0
    for c in img.crop((0, 0, min(PANE_W, w), h)).getdata():
        occupied += c == OCCUPIED
        destination += c == DESTINATION
    return occupied, destination


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--foresight", required=True)
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--work", required=True)
    args = ap.parse_args()
    firefox = shutil.which("firefox-esr") or shutil.which("firefox")
    if not firefox:
        print("viewer_firefox_test: skipped: firefox-esr is not installed (scripts/install-deps.sh)")
        return SKIP
    deadline = time.monotonic() + TIME_LIMIT_S
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    fs, w = args.foresight, args.work
    run([fs, "compile", os.path.join(args.source_dir, "data/find1/scenario.yaml"), "-o", w + "/find1.fsm", "-q"],
        deadline)
    run([fs, "find-bench", w + "/find1.fsm", "--runs", "1", "--seed", "1", "--methods", "full", "-q", "--json",
         "--episode-json", w + "/search.json"], deadline)
    run([fs, "view", w + "/find1.fsm", "-o", w + "/find1.html", "-q"], deadline)
    run([fs, "view", w + "/find1.fsm", "-o", w + "/find1-search.html", "--episode", w + "/search.json", "-q"],
        deadline)
    ok = True
    for name in ("find1", "find1-search"):
        png = os.path.join(w, name + ".png")
        screenshot(firefox, os.path.join(w, name + ".html"), png, os.path.join(w, "profile-" + name), deadline)
        occupied, destination = pane_counts(png)
        good = occupied >= 1000 and (destination >= 60 or name != "find1")
        print(f"viewer_firefox_test: {name}: {occupied} wall pixels, {destination} destination pixels in the map "
              f"pane: {'ok' if good else 'FAIL (the page drew no map)'}")
        ok = ok and good
    pane = lambda png: Image.open(os.path.join(w, png)).convert("RGB").crop((0, 0, PANE_W, 700))  # noqa: E731
    changed = sum(1 for c in ImageChops.difference(pane("find1.png"), pane("find1-search.png")).getdata() if any(c))
    print(f"viewer_firefox_test: the episode page differs from the map page in {changed} pixels of the pane: "
          f"{'ok' if changed >= 2000 else 'FAIL (no episode drawn)'}")
    return 0 if ok and changed >= 2000 else 1


if __name__ == "__main__":
    sys.exit(main())
