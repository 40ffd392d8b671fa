#!/usr/bin/env python3
"""The architecture rules of docs/design.md ("Layout"), checked on the sources.

Every project #include is an arrow from the including file's module to the
included file's module. An arrow is allowed only if the target is listed for
the source below; the runtime includes no third-party library but Eigen; and
no chain of project includes leads back to the file it started from.

Usage: check_layers.py REPO_ROOT   (exit 1 and one line per violation)
"""
import pathlib
import re
import sys

# module -> modules it may include (itself always)
ALLOWED = {
    "runtime/core": [],
    "runtime/sim": ["runtime/core"],
    "runtime/search": ["runtime/core", "runtime/sim"],
    "runtime/known": ["runtime/core", "runtime/sim"],
    "runtime/follow": ["runtime/core", "runtime/sim", "runtime/search"],
    "runtime/assist": ["runtime/core", "runtime/sim", "runtime/search", "runtime/follow"],
    "planning/routes": ["runtime/*"],
    "planning/learning": ["runtime/*"],
    "planning/evaluation": ["runtime/*", "planning/learning"],
    "preprocess": ["runtime/*", "planning/routes"],
}
RUNTIME_FORBIDDEN = re.compile(r"#include\s*<(CGAL|ompl|octomap|yaml-cpp|boost|png|cairo|nlohmann)")
INCLUDE = re.compile(r'#include\s*"([^"]+)"')


def module_of_path(rel):
    """module of a source file given its path relative to the repository"""
    parts = rel.split("/")
    if parts[0] == "runtime":
        # runtime/include/foresight/runtime/<feature>/... or runtime/src/<feature>/...
        feature = parts[4] if parts[1] == "include" else parts[2]
        return "runtime/" + feature
    if parts[0] == "planning":
        return "planning/" + parts[1]
    if parts[0] == "preprocess":
        return "preprocess"
    return None


def resolve(root, including, target):
    """the file an #include "target" names, or None for a non-project header"""
    m = re.match(r"foresight/runtime/(.+)", target)
    if m:
        return root / "runtime/include/foresight/runtime" / m.group(1)
    m = re.match(r"foresight/planning/(\w+)/(.+)", target)
    if m:
        return root / "planning" / m.group(1) / "include/foresight/planning" / m.group(1) / m.group(2)
    m = re.match(r"foresight/preprocess/(.+)", target)
    if m:
        return root / "preprocess/include/foresight/preprocess" / m.group(1)
    for base in (including.parent, root / "runtime/src"):  # private headers
        if (base / target).exists():
            return base / target
    return None


def allowed(src, dst):
    if src == dst:
        return True
    for a in ALLOWED[src]:
        if a == dst or (a.endswith("/*") and dst.startswith(a[:-1])):
            return True
    return False


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    files = [p for d in ("runtime", "planning", "preprocess") for p in (root / d).rglob("*")
             if p.suffix in (".hpp", ".cpp")]
    problems = []
    edges = {}
    for f in files:
        rel = f.relative_to(root).as_posix()
        src = module_of_path(rel)
        if src not in ALLOWED:
            problems.append(f"{rel}: not in a known module (add it to ALLOWED)")
            continue
        text = f.read_text()
        if src.startswith("runtime/") and RUNTIME_FORBIDDEN.search(text):
            problems.append(f"{rel}: the runtime includes a third-party library other than Eigen")
        for target in INCLUDE.findall(text):
            dst_file = resolve(root, f, target)
            if dst_file is None:
                continue
            if not dst_file.exists():
                problems.append(f"{rel}: includes \"{target}\", which does not exist")
                continue
            dst = module_of_path(dst_file.relative_to(root).as_posix())
            if not allowed(src, dst):
                problems.append(f"{rel}: {src} may not include {dst} (\"{target}\")")
            edges.setdefault(f, []).append(dst_file.resolve())
    # include cycles: depth-first search with colours
    colour = {}
    def visit(node, stack):
        colour[node] = 1
        stack.append(node)
        for nxt in edges.get(node, []):
            if colour.get(nxt) == 1:
                cycle = stack[stack.index(nxt):] + [nxt]
                problems.append("include cycle: " + " -> ".join(p.relative_to(root).as_posix() for p in cycle))
            elif colour.get(nxt) is None:
                visit(nxt, stack)
        stack.pop()
        colour[node] = 2
    for f in files:
        if colour.get(f.resolve()) is None:
            visit(f.resolve(), [])
    for p in problems:
        print(p)
    print(f"check_layers: {len(files)} files, {sum(map(len, edges.values()))} project includes, "
          f"{len(problems)} problems", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
