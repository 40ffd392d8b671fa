#!/usr/bin/env python3
"""Compares two compiled maps (.fsm) section by section (docs/artifact-format.md).

    scripts/compare_artifacts.py OLD.fsm NEW.fsm [--upgrade-grid-yaw]

Prints one line per section that differs and exits 1 if any does. With
--upgrade-grid-yaw, a version-4 OLD is compared as its version-5 upgrade
(GRID gains f64 origin_yaw_rad = 0 after origin_y_m): what a format bump
that must not move any result is checked with.
"""
import struct
import sys


def sections(path):
    data = open(path, "rb").read()
    if data[:8] != b"FSIGHTMP":
        sys.exit(f"{path}: not a foresight compiled map")
    version = struct.unpack_from("<I", data, 8)[0]
    payload = data[32:]
    out, at = {}, 0
    while at < len(payload):
        tag, length = struct.unpack_from("<IQ", payload, at)
        at += 12
        out[tag.to_bytes(4, "little").decode("ascii")] = payload[at:at + length]
        at += length
    return version, out


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(args) != 2:
        sys.exit(__doc__)
    (old_version, old), (new_version, new) = sections(args[0]), sections(args[1])
    if "--upgrade-grid-yaw" in sys.argv and old_version == 4 and "GRID" in old:
        grid = old["GRID"]
        old["GRID"] = grid[:32] + struct.pack("<d", 0.0) + grid[32:]
    differing = [tag for tag in sorted(set(old) | set(new)) if old.get(tag) != new.get(tag)]
    print(f"versions {old_version} -> {new_version}; {len(set(old) | set(new))} sections, "
          f"{len(differing)} differ{': ' + ', '.join(differing) if differing else ''}")
    sys.exit(1 if differing else 0)


if __name__ == "__main__":
    main()
