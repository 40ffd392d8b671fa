#!/usr/bin/env python3
"""The architecture rules of docs/design.md ("Layout"), checked on the sources.

Every project #include is an arrow from the including file's module to the
included file's module. An arrow is allowed only if the target is listed for
the source below; the runtime includes no third-party library but Eigen; and
no chain of project includes leads back to the file it started from.

Drawing (render/) may use the runtime and the planning layers and is used by
the front ends only: nothing in runtime/, planning/ or preprocess/ includes it.

The front ends (tools/, and render/, which draws their reports) compute no statistics: the paired tests, intervals
and Student t live in planning/evaluation's paired_statistics.hpp, so no
file under tools/ includes Boost.Math or calls one of its test, interval or
summary functions; the tools print the evaluation layer's finished reports.

Usage: check_layers.py REPO_ROOT   (exit 1 and one line per violation)
       check_layers.py --self-test (the front-end check on made-up sources)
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
    "runtime/robot": ["runtime/core", "runtime/sim", "runtime/search", "runtime/follow", "runtime/assist"],
    "planning/routes": ["runtime/*"],
    "planning/learning": ["runtime/*"],
    "planning/evaluation": ["runtime/*", "planning/learning"],
    "preprocess": ["runtime/*", "planning/routes"],
    "render": ["runtime/*", "planning/*"],
    "ros": ["runtime/*"],  # the ROS node: a shell over the runtime, no planning or preprocess
}
RUNTIME_FORBIDDEN = re.compile(r"#include\s*<(CGAL|ompl|octomap|yaml-cpp|boost|png|cairo|nlohmann|Magick|magick)")
INCLUDE = re.compile(r'#include\s*"([^"]+)"')
# Statistics stay out of the front ends: the functions of paired_statistics.hpp
# that compute a test, an interval, a distribution or a summary of a sample.
STATISTICS_FUNCTIONS = ["paired_t_test", "clustered_paired_t_test", "paired_z_test", "wilson_interval_pct",
                        "student_t_975", "two_tailed_p", "ci95_half_width", "relative_mean", "relative_percent",
                        "sample_stddev", "mean", "median"]
# A call (or a declaration of a function of that name), not a member access
# such as `summary.ci95_half_width`.
STATISTICS_CALL = re.compile(r"(?<![\w.])(?<!->)(" + "|".join(STATISTICS_FUNCTIONS) + r")\s*\(")
BOOST_MATH = re.compile(r"#\s*include\s*[<\"]boost/math/")
# Comments and string and character literals, blanked before looking for calls.
COMMENT_OR_LITERAL = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'', re.S)


def module_of_path(rel):
    """module of a source file given its path relative to the repository"""
    parts = rel.split("/")
    if parts[0] == "runtime":
        # runtime/include/foresight/runtime/<feature>/... or runtime/src/<feature>/...
        feature = parts[4] if parts[1] == "include" else parts[2]
        return "runtime/" + feature
    if parts[0] == "planning":
        return "planning/" + parts[1]
    if parts[0] in ("preprocess", "render", "ros"):
        return parts[0]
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
    m = re.match(r"foresight/render/(.+)", target)
    if m:
        return root / "render/include/foresight/render" / m.group(1)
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


def front_end_problems(rel, text):
    """a tools/ file's statistics: a Boost.Math include, or a call of a statistics function"""
    problems = []
    if BOOST_MATH.search(text):
        problems.append(f"{rel}: the front ends include no Boost.Math (statistics live in planning/evaluation)")
    code = COMMENT_OR_LITERAL.sub(" ", text)
    for name in sorted(set(m.group(1) for m in STATISTICS_CALL.finditer(code))):
        problems.append(f"{rel}: calls {name}(): the front ends print the evaluation layer's reports "
                        "(planning/evaluation) and compute no statistics")
    return problems


def self_test():
    """front_end_problems flags what it should and nothing else"""
    flagged = {
        "#include <boost/math/distributions/students_t.hpp>\n": "Boost.Math",
        "const PairedTTest t = paired_t_test(a, b);\n": "paired_t_test",
        "auto c = foresight::clustered_paired_t_test(a, b, walks);\n": "clustered_paired_t_test",
        "j[\"m\"] = fixed_number(mean (b));\n": "mean",
        "const auto [lo, hi] = wilson_interval_pct(k, n);\n": "wilson_interval_pct",
        "double q = student_t_975(n - 1.0), p = two_tailed_p(t, n - 1.0);\n": "two_tailed_p",
        "double ci95_half_width(const std::vector<double>& v) { return 0; }\n": "ci95_half_width",
    }
    clean = [
        "e[\"ci95_s\"] = fixed_number(m.search_s.ci95_half_width);\n",  # a member, not a call
        "x = s->relative_mean(a);\n",
        "const FindBenchmarkSummary summary = summarize(result);\n",  # the evaluation layer's report
        "out << fmt(s.refind_s.mean, 1) << fmt(s.refind_s.median, 1);\n",
        "std::vector<double> moving_average(const std::vector<double>& v);\n",
        "// the tool used to call paired_t_test(a, b) here\n",
        "out << \"paired_t_tests [{a, b, mean(d)}]\";\n",
        "#include \"foresight/planning/evaluation/paired_statistics.hpp\"\n",
    ]
    failures = []
    for text, what in flagged.items():
        found = front_end_problems("tools/x.cpp", text)
        if not any(what in p for p in found):
            failures.append(f"not flagged ({what}): {text.strip()}")
    for text in clean:
        if front_end_problems("tools/x.cpp", text):
            failures.append(f"flagged but clean: {text.strip()}")
    for f in failures:
        print(f)
    print(f"check_layers --self-test: {len(flagged) + len(clean)} cases, {len(failures)} failures", file=sys.stderr)
    return 1 if failures else 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = pathlib.Path(sys.argv[1]).resolve()
    files = [p for d in ("runtime", "planning", "preprocess", "render", "ros") for p in (root / d).rglob("*")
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
    # the front ends: no statistics
    front_ends = sorted(p for d in ("tools", "render") for p in (root / d).rglob("*") if p.suffix in (".hpp", ".cpp"))
    for f in front_ends:
        problems += front_end_problems(f.relative_to(root).as_posix(), f.read_text())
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
          f"{len(front_ends)} front-end files, {len(problems)} problems", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
