#!/usr/bin/python3
"""Turns Google Benchmark JSON output into docs/benchmarks.md.

Usage: benchmarks_to_markdown.py --command CMD [--output FILE] RESULT.json...

Every number in the output comes from the JSON files (or /proc/cpuinfo for
the machine description); targets come from each benchmark's `target_s`
counter. Standard library only.
"""

import argparse
import json
import math
import os
import platform
import re
import sys

TIME_UNIT_S = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
# Parts of a run name that describe how it was run, not what it measures.
RUN_OPTION = re.compile(r"^(iterations|repeats|min_time|threads):|^(real_time|manual_time|process_time)$")
STAGE_KEY = re.compile(r"^stage(\d+)_(.+)_s$")


class Run:
    """One benchmark instance: its median (or only) result across repetitions."""

    def __init__(self, name):
        self.name = name
        self.iterations = []  # per-repetition entries
        self.aggregates = {}  # aggregate_name -> entry
        self.error = None

    @property
    def entry(self):
        if "median" in self.aggregates:
            return self.aggregates["median"]
        if self.iterations:
            return self.iterations[len(self.iterations) // 2]
        return None

    @property
    def repetitions(self):
        e = self.entry
        return int(e.get("repetitions", 1)) if e else 0

    @property
    def seconds(self):
        e = self.entry
        return e["real_time"] * TIME_UNIT_S[e.get("time_unit", "ns")] if e else None

    @property
    def stddev_s(self):
        e = self.aggregates.get("stddev")
        return e["real_time"] * TIME_UNIT_S[e.get("time_unit", "ns")] if e else None

    def counter(self, key, default=None):
        e = self.entry
        return e.get(key, default) if e else default

    def stages(self):
        """[(name, seconds)] in compile order."""
        e = self.entry or {}
        found = []
        for key, value in e.items():
            m = STAGE_KEY.match(key)
            if m:
                found.append((int(m.group(1)), m.group(2).replace("_", " "), value))
        return [(name, value) for _, name, value in sorted(found)]

    @property
    def label(self):
        e = self.entry
        return e.get("label", "") if e else ""


def clean_name(run_name):
    return "/".join(p for p in run_name.split("/") if not RUN_OPTION.search(p))


def load_runs(paths):
    contexts, runs, order = [], {}, []
    for path in paths:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
        contexts.append(data.get("context", {}))
        for b in data.get("benchmarks", []):
            name = clean_name(b.get("run_name", b["name"]))
            if name not in runs:
                runs[name] = Run(name)
                order.append(name)
            run = runs[name]
            if b.get("error_occurred"):
                run.error = b.get("error_message", "error")
            elif b.get("run_type") == "aggregate":
                run.aggregates[b["aggregate_name"]] = b
            else:
                run.iterations.append(b)
    return contexts, [runs[n] for n in order]


# ---------------------------------------------------------------------------
# Formatting helpers.

def fmt_time(s):
    if s is None:
        return "–"
    if s < 1e-6:
        return f"{s * 1e9:.0f} ns"
    if s < 1e-3:
        return f"{s * 1e6:.1f} µs"
    if s < 1.0:
        return f"{s * 1e3:.1f} ms"
    return f"{s:.2f} s"


def fmt_measured(run):
    if run.error:
        return "error"
    text = fmt_time(run.seconds)
    sd = run.stddev_s
    if sd is not None and run.repetitions > 1:
        text += f" ± {fmt_time(sd)}"
    return text


def fmt_int(v):
    return "–" if v is None else f"{int(round(v)):,}".replace(",", " ")


def fmt_num(v, digits=1):
    return "–" if v is None else f"{v:,.{digits}f}".replace(",", " ")


def fmt_stage(s):
    """Stage columns are in milliseconds."""
    if s is None:
        return "–"
    ms = s * 1e3
    return f"{ms:.1f}" if ms < 100 else fmt_int(ms)


def error_row(name, error, columns):
    return [f"`{name}`", f"error: {error}"] + ["–"] * (columns - 2)


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def dominant(run):
    stages = run.stages()
    total = sum(v for _, v in stages)
    if not stages or total <= 0:
        return "–"
    name, value = max(stages, key=lambda nv: nv[1])
    return f"{name} ({100.0 * value / total:.0f} %)"


def stage_names(runs):
    names = []
    for r in runs:
        for name, _ in r.stages():
            if name not in names:
                names.append(name)
    return names


def stage_cells(run, names):
    values = dict(run.stages())
    return [fmt_stage(values.get(n)) for n in names]


def loglog_slope(xs, ys):
    """Least-squares slope of log(y) over log(x); None with < 2 usable points."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x and y and x > 0 and y > 0]
    if len(pts) < 2:
        return None, len(pts)
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None, len(pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx, len(pts)


def loglog_r2(xs, ys, slope):
    """Coefficient of determination of the log-log fit with `slope`; None when undefined."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x and y and x > 0 and y > 0]
    if len(pts) < 2 or slope is None:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    ss_tot = sum((p[1] - my) ** 2 for p in pts)
    ss_res = sum((p[1] - (my + slope * (p[0] - mx))) ** 2 for p in pts)
    return None if ss_tot == 0 else 1.0 - ss_res / ss_tot


def exponent_line(runs, xkey, xname):
    ok = [r for r in runs if not r.error]
    k, n = loglog_slope([r.counter(xkey) for r in ok], [r.seconds for r in ok])
    if k is None:
        return f"Fitted growth exponent vs {xname}: not enough points."
    parts = []
    for name in stage_names(ok):
        ks, _ = loglog_slope([r.counter(xkey) for r in ok], [dict(r.stages()).get(name) for r in ok])
        if ks is not None:
            parts.append(f"{name} {ks:.2f}")
    line = (f"Fitted growth exponent (log-log least-squares slope over {n} points): "
            f"**seconds ∝ {xname}^{k:.2f}**")
    if parts:
        line += "; per stage: " + ", ".join(parts)
    return line + "."


# ---------------------------------------------------------------------------
# Machine description.

def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.lower().startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def machine_lines(ctx, nproc, build_type, scheduling=None):
    lines = [
        f"- Date: {ctx.get('date', 'unknown')}",
        f"- Machine: {nproc} cores available (nproc), {ctx.get('num_cpus', '?')} CPUs seen by Google Benchmark, "
        f"CPU `{cpu_model()}` at {ctx.get('mhz_per_cpu', '?')} MHz, host `{ctx.get('host_name', '?')}`",
    ]
    load = ctx.get("load_avg")
    if load:
        lines.append("- Load average when the run started: " + ", ".join(f"{v:.2f}" for v in load) +
                     " (concurrent work on the machine can inflate the times)")
    if scheduling:
        lines.append(f"- Scheduling of the benchmark programs: {scheduling}")
    lines.append(f"- Compiler: `{ctx.get('foresight_compiler', 'unknown')}`; foresight build type "
                 f"{build_type or '?'}, assertions {ctx.get('foresight_assertions', '?')} "
                 f"(the Google Benchmark harness library itself is a {ctx.get('library_build_type', '?')} build)")
    lines.append(f"- Compile threads (distance tables): {ctx.get('foresight_compile_threads', '?')}")
    return lines


# ---------------------------------------------------------------------------
# Sections.

DESCRIPTIONS = {
    "BM_CompileFind1": "compile `data/find1/scenario.yaml` end to end",
    "BM_CompileLargestSharedMap": "compile the largest shared map end to end",
    "BM_LoadArtifactFind1": "`load_artifact` of the compiled find1 artifact",
    "BM_PomcpDecisionFind1/100": "one POMCP decision on find1",
    "BM_PomcpDecisionFind1/1000": "one POMCP decision on find1",
    "BM_PomcpDecisionFind1/10000": "one POMCP decision on find1",
}


def describe(run):
    text = DESCRIPTIONS.get(run.name, "")
    if run.label:
        text += f" (`{run.label}`)" if text else f"`{run.label}`"
    cells = run.counter("cells")
    if cells:
        text += f", {fmt_int(run.counter('width_cells'))}×{fmt_int(run.counter('height_cells'))} cells"
    nodes = run.counter("nodes")
    if nodes:
        text += f", {fmt_int(nodes)} nodes"
    size = run.counter("bytes")
    if size:
        text += f", {fmt_num(size / 1024.0)} KiB"
    sims = run.counter("sims_per_s")
    if sims:
        text += f", {fmt_int(sims)} simulations/s"
    return text


def runs_label(run):
    if run.error:
        return "–"
    iters = run.counter("iters")
    if iters is None and not run.aggregates:
        iters = run.entry.get("iterations")
    return f"{run.repetitions} × {fmt_int(iters)}"


def targets_section(runs):
    # The finding benchmarks have their own section (finding_section).
    targeted = [r for r in runs if not is_finding(r) and (r.counter("target_s") is not None or r.name in DESCRIPTIONS)]
    if not targeted:
        return []
    rows = []
    for r in targeted:
        target = r.counter("target_s")
        within = "–"
        if target is not None and not r.error:
            within = "yes" if r.seconds < target else "**no**"
        measured = fmt_measured(r) if not r.error else f"error: {r.error}"
        rows.append([f"`{r.name}`", describe(r), measured, "< " + fmt_time(target) if target else "–", within,
                     runs_label(r)])
    out = ["## Targets", "",
           "Measured is the median wall time (± standard deviation across repetitions where repeated). "
           "Targets are reported, not asserted.", "",
           table(["benchmark", "what", "measured", "target", "within target", "repetitions × iterations"], rows)]
    compiled = [r for r in targeted if r.stages() and not r.error]
    if compiled:
        names = stage_names(compiled)
        rows = [[f"`{r.name}`", fmt_stage(r.seconds)] + stage_cells(r, names) + [dominant(r)] for r in compiled]
        out += ["", "Compile stages (milliseconds, from `CompileReport::stage_seconds`; *other* is map loading and "
                "artifact assembly):", "",
                table(["benchmark", "total ms"] + names + ["dominant stage"], rows)]
    return out


def shared_section(runs):
    shared = [r for r in runs if r.name.startswith("BM_CompileSharedMap/")]
    if not shared:
        return []
    ok = [r for r in shared if not r.error]
    names = stage_names(ok)
    rows = []
    for r in sorted(shared, key=lambda r: r.counter("cells", 0) or 0):
        name = r.name.split("/", 1)[1]
        if r.error:
            rows.append(error_row(name, r.error, 12 + len(names)))
            continue
        target = r.counter("target_s")
        within = "–" if target is None else ("yes" if r.seconds < target else "**no**")
        rows.append([f"`{name}`",
                     f"{fmt_int(r.counter('width_cells'))}×{fmt_int(r.counter('height_cells'))}",
                     fmt_num(r.counter("resolution_m"), 2),
                     fmt_num(r.counter("free_area_m2"), 0),
                     fmt_int(r.counter("components")),
                     fmt_int(r.counter("human_components")),
                     fmt_int(r.counter("regions_split")),
                     fmt_int(r.counter("nodes")),
                     fmt_int(r.counter("edges")),
                     fmt_time(r.seconds), within] + stage_cells(r, names) + [dominant(r)])
    reps = sorted({r.repetitions for r in ok})
    reps_text = "/".join(str(n) for n in reps) if reps else "?"
    out = ["## Shared building maps", "",
           "Every `*.yaml` map in the shared maps folder, compiled end to end with default scenario "
           f"parameters (`compile_file` on the bare map; median of {reps_text} runs), smallest grid first. "
           "Stage columns in milliseconds.", "",
           "*walkable regions* are the connected areas where a person fits, *human components* the "
           "components of the graph over human-passable edges, *regions split* the walkable regions whose nodes "
           "fall into more than one component (`graph_quality` in `foresight info --json`; must be 0). "
           "The target is < 10 s per map on this machine.", "",
           table(["map", "grid (cells)", "m/cell", "free m²", "walkable regions", "human components",
                  "regions split", "nodes", "edges", "compile", "< 10 s"] + names + ["dominant stage"], rows)]
    if ok:
        slow = max(ok, key=lambda r: r.seconds)
        big = max(ok, key=lambda r: r.counter("cells", 0) or 0)
        out += ["", f"Largest grid: `{big.name.split('/', 1)[1]}` ({fmt_int(big.counter('cells'))} cells, "
                f"{fmt_time(big.seconds)}). Slowest: `{slow.name.split('/', 1)[1]}` ({fmt_time(slow.seconds)}, "
                f"dominant stage: {dominant(slow)})."]
    return out


def growth_area_section(runs, ctx):
    tiled = [r for r in runs if r.name.startswith("BM_CompileTiledFind1/")]
    if not tiled:
        return []
    ok = [r for r in tiled if not r.error]
    names = stage_names(ok)
    rows = []
    for r in tiled:
        if r.error:
            rows.append(error_row(r.name, r.error, 8 + len(names)))
            continue
        rows.append([f"{fmt_int(r.counter('tiles_x'))}×{fmt_int(r.counter('tiles_y'))}",
                     fmt_int(r.counter("cells")),
                     fmt_num(r.counter("area_m2"), 0),
                     fmt_num(r.counter("free_area_m2"), 0),
                     fmt_int(r.counter("components")),
                     fmt_int(r.counter("nodes")),
                     fmt_int(r.counter("edges")),
                     fmt_time(r.seconds)] + stage_cells(r, names))
    return ["## Growth with map area", "",
            "The find1 grid tiled side by side into one building (a door "
            f"{door_text(ctx)}is opened through each shared wall; *walkable regions* counts the "
            "connected areas where a person fits), compiled with default scenario parameters "
            "via `compile_map`. Stage columns in milliseconds.", "",
            table(["tiles", "cells", "area m²", "free m²", "walkable regions", "nodes", "edges", "compile"] + names,
                  rows), "",
            exponent_line(ok, "cells", "cells"), "",
            exponent_line(ok, "nodes", "nodes")]


def door_text(ctx):
    door = ctx.get("foresight_tile_door_width_m")
    return f"{float(door):g} m wide " if door else ""


def growth_nodes_section(runs):
    spaced = [r for r in runs if r.name.startswith("BM_CompileFind1NodeSpacing/")]
    if not spaced:
        return []
    ok = [r for r in spaced if not r.error]
    names = stage_names(ok)
    rows = []
    for r in spaced:
        if r.error:
            rows.append(error_row(r.name, r.error, 4 + len(names)))
            continue
        rows.append([fmt_num(r.counter("node_spacing_m"), 2),
                     fmt_int(r.counter("nodes")),
                     fmt_int(r.counter("edges")),
                     fmt_time(r.seconds)] + stage_cells(r, names))
    return ["## Growth with node count", "",
            "find1 (`data/find1/scenario.yaml`) compiled via `compile_map` with `graph.node_spacing_m` changed. "
            "Stage columns in milliseconds.", "",
            table(["node spacing m", "nodes", "edges", "compile"] + names, rows), "",
            exponent_line(ok, "nodes", "nodes")]


# ---------------------------------------------------------------------------
# Finding (benchmarks/finding_bench.cpp).

FINDING_PREFIX = "BM_Find"
METHOD_ORDER = ["greedy", "one-step", "limited", "full"]


def is_finding(run):
    return run.name.startswith(FINDING_PREFIX)


def decision_parts(run):
    """BM_FindDecision/<method>/<env> -> (method, env); None for other runs."""
    parts = run.name.split("/")
    if len(parts) == 3 and parts[0] == "BM_FindDecision":
        return parts[1], parts[2]
    return None


def fmt_counter_time(run, key):
    v = run.counter(key)
    return fmt_time(v) if v else "–"


def describe_finding(run):
    nodes = f"{fmt_int(run.counter('nodes'))} nodes" if run.counter("nodes") else ""
    env = f"`{run.label}`" if run.label else ""
    where = ", ".join(x for x in (env, nodes) if x)
    dp = decision_parts(run)
    if dp:
        return (f"one `{dp[0]}` selector decision (`make_selector(kind)->select(...)`) on {where}; "
                f"mean over {fmt_int(run.counter('start_nodes'))} robot start nodes "
                f"(fastest {fmt_counter_time(run, 'fastest_start_s')}, "
                f"slowest {fmt_counter_time(run, 'slowest_start_s')})")
    if run.name.startswith("BM_FindHmmStep/"):
        return (f"`PersonHmm::predict` then `observe_negative` on {where}, "
                f"{fmt_int(run.counter('transition_nnz'))} non-zeros in P; FOV sets of "
                f"{fmt_int(run.counter('fov_edges'))} robot-passable edges "
                f"({fmt_num(run.counter('fov_nodes'))} nodes on average)")
    if run.name.startswith("BM_FindEpisodes/"):
        episodes, methods = run.counter("episodes"), run.counter("methods")
        limit = run.counter("time_limit_s")
        limit_text = f"switch to greedy after {fmt_num(limit, 0)} s (calibrated)" if limit else "no time limit"
        per = ""
        if episodes and methods and run.seconds and not run.error:
            per = f", {fmt_time(run.seconds / (episodes * methods))} per episode"
        found = run.counter("found_pct")
        found_text = f", {fmt_num(found)} % found" if found is not None else ""
        return (f"`run_find_benchmark` on {where}: {fmt_int(episodes)} episodes × {fmt_int(methods)} methods, "
                f"{fmt_int(run.counter('threads'))} threads, {limit_text}{found_text}{per}")
    return where


def finding_context(contexts):
    """The context of the finding_bench JSON (the first file's when none is)."""
    for c in contexts:
        if "foresight_find_start_nodes" in c:
            return c
    return contexts[0] if contexts else {}


def finding_section(runs, ctx):
    finding = [r for r in runs if is_finding(r)]
    if not finding:
        return []
    out = ["## Finding", "",
           "`benchmarks/finding_bench.cpp`. A decision is `make_selector(kind)->select(SearchContext{...})` on the "
           f"belief after the robot's first 360° look from its start node found nobody, predicted "
           f"{ctx.get('foresight_find_belief_steps', '?')} steps; the iterations cycle through "
           f"{ctx.get('foresight_find_start_nodes', '?')} fixed robot start nodes spread over the largest "
           "robot-connected component, so *measured* is the median over repetitions of the mean decision over "
           "those nodes, and *fastest*/*slowest start node* are the per-node means. Targets are reported, "
           "not asserted."]
    load = ctx.get("load_avg")
    if load:
        out += ["", "Load average when `finding_bench` started: " + ", ".join(f"{v:.2f}" for v in load) + "."]

    targeted = [r for r in finding if r.counter("target_s") is not None]
    if targeted:
        rows = []
        for r in targeted:
            target = r.counter("target_s")
            within = "–" if r.error else ("yes" if r.seconds < target else "**no**")
            measured = fmt_measured(r) if not r.error else f"error: {r.error}"
            rows.append([f"`{r.name}`", describe_finding(r), measured, "< " + fmt_time(target), within,
                         runs_label(r)])
        out += ["", "### Targets", "",
                table(["benchmark", "what", "measured", "target", "within target", "repetitions × iterations"],
                      rows)]

    decisions = [r for r in finding if decision_parts(r)]
    first_env = decision_parts(decisions[0])[1] if decisions else None
    on_first = [r for r in decisions if decision_parts(r)[1] == first_env]
    if on_first:
        on_first.sort(key=lambda r: METHOD_ORDER.index(decision_parts(r)[0])
                      if decision_parts(r)[0] in METHOD_ORDER else len(METHOD_ORDER))
        rows = []
        for r in on_first:
            method = decision_parts(r)[0]
            if r.error:
                rows.append(error_row(method, r.error, 5))
                continue
            rows.append([f"`{method}`", fmt_measured(r), fmt_counter_time(r, "fastest_start_s"),
                         fmt_counter_time(r, "slowest_start_s"), runs_label(r)])
        label = on_first[0].label or first_env
        out += ["", f"### Selectors on {first_env}", "",
                f"One decision per method on `{label}` ({fmt_int(on_first[0].counter('nodes'))} nodes), "
                "the same start nodes and beliefs for every method.", "",
                table(["method", "decision", "fastest start node", "slowest start node",
                       "repetitions × iterations"], rows)]

    growth_methods = [m for m in ("full", "limited")
                      if any(decision_parts(r)[0] == m for r in decisions)]
    envs = []
    for r in decisions:
        env = decision_parts(r)[1]
        if env not in envs and all(any(decision_parts(x) == (m, env) for x in decisions) for m in growth_methods):
            envs.append(env)
    if len(envs) > 1 and growth_methods:
        by = {decision_parts(r): r for r in decisions}

        def env_nodes(env):
            return next((by[(m, env)].counter("nodes") or 0 for m in growth_methods if not by[(m, env)].error), 0)

        envs.sort(key=env_nodes)
        rows = []
        for env in envs:
            ref = next((by[(m, env)] for m in growth_methods if not by[(m, env)].error), by[(growth_methods[0], env)])
            row = [f"`{env}`", ref.label or "–", fmt_int(ref.counter("nodes")), fmt_int(ref.counter("edges")),
                   fmt_int(ref.counter("destinations"))]
            for m in growth_methods:
                r = by[(m, env)]
                row += ([f"error: {r.error}", "–"] if r.error else
                        [fmt_time(r.seconds), fmt_counter_time(r, "slowest_start_s")])
            rows.append(row)
        header = ["environment", "source", "nodes", "edges", "destinations"]
        for m in growth_methods:
            header += [f"`{m}` decision", f"`{m}` slowest start node"]
        lines = []
        for m in growth_methods:
            ok = [by[(m, env)] for env in envs if not by[(m, env)].error]
            xs, ys = [r.counter("nodes") for r in ok], [r.seconds for r in ok]
            k, n = loglog_slope(xs, ys)
            if k is None:
                lines.append(f"`{m}`: not enough points for a growth exponent.")
            else:
                r2 = loglog_r2(xs, ys, k)
                fit = f" (R² = {r2:.2f} of the log-log fit)" if r2 is not None else ""
                lines.append(f"Fitted growth exponent of a `{m}` decision (log-log least-squares slope of the mean "
                             f"decision over nodes, {n} points): **seconds ∝ nodes^{k:.2f}**{fit}.")
        out += ["", "### Decision cost vs node count", "",
                "`full` and `limited` decisions on the finding environments, on find1 recompiled at smaller "
                "`graph.node_spacing_m`, and on the shared real map with the most graph nodes (compiled bare to "
                "count nodes, then given destinations at farthest-point-sampled free nodes that the robot and the "
                "person can reach, and compiled again with `compile_map`), fewest nodes first.", "",
                table(header, rows), ""]
        out += [lines[0]] + sum(([""] + [l] for l in lines[1:]), [])
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json", nargs="+", help="Google Benchmark JSON output files")
    ap.add_argument("--command", required=True, help="the command that produced the results")
    ap.add_argument("--bench-command", action="append", default=[], help="a benchmark command line that was run")
    ap.add_argument("--nproc", default=str(len(os.sched_getaffinity(0))))
    ap.add_argument("--source", default="", help="source revision description")
    ap.add_argument("--build-type", default="", help="CMAKE_BUILD_TYPE of the benchmark build")
    ap.add_argument("--scheduling", default="", help="how the benchmark programs were scheduled")
    ap.add_argument("--output", default="-")
    args = ap.parse_args()

    contexts, runs = load_runs(args.json)
    ctx = contexts[0] if contexts else {}
    out = ["# Benchmarks", "",
           "Generated by `scripts/run-benchmarks.sh` from Google Benchmark JSON output; do not edit by hand. "
           "Every number below is computed from that run (targets from each benchmark's `target_s` counter).", ""]
    out += machine_lines(ctx, args.nproc, args.build_type, args.scheduling)
    out.append(f"- Command: `{args.command}`")
    for c in args.bench_command:
        out.append(f"  - ran `{c}`")
    if args.source:
        out.append(f"- Source: {args.source}")
    out.append("")
    for section in (targets_section(runs), shared_section(runs), growth_area_section(runs, ctx),
                    growth_nodes_section(runs), finding_section(runs, finding_context(contexts))):
        if section:
            out += section + [""]
    errors = [r for r in runs if r.error]
    if errors:
        out += ["## Errors", ""] + [f"- `{r.name}`: {r.error}" for r in errors] + [""]

    text = "\n".join(out)
    # Sections other scripts generate into the same file (scripts/bench-building-scale.sh,
    # scripts/reproduce-pomcp.sh) are kept as they are.
    if args.output != "-" and os.path.exists(args.output):
        with open(args.output, encoding="utf-8") as f:
            old = f.read()
        kept = [m.group(0) for m in re.finditer(r"<!-- BEGIN (\S+?):.*?<!-- END \1 -->", old, re.S)]
        if kept:
            text = text.rstrip("\n") + "\n\n" + "\n\n".join(kept) + "\n"
    if args.output == "-":
        sys.stdout.write(text)
    else:
        tmp = args.output + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
