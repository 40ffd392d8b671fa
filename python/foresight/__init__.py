"""foresight: find a person who moves between known places, and follow them.

The compiled core (`_foresight`) holds maps and the robot-side sessions; this
package adds the commands of the `foresight` CLI as functions. Everything a
robot loop needs (docs/python.md):

    import foresight
    m = foresight.load("find1.fsm")              # or foresight.compile("scenario.yaml", "find1.fsm")
    s = foresight.SearchSession(m, selector="limited")
    d = s.step(foresight.Observation(pose=(x, y, yaw), elapsed_s=t))
    # d.kind: "move" (drive d.path), "observe" (turn 360 degrees) or "wait"

Errors: foresight.InputError (a ValueError) names the file, the field and the
problem of a bad map, policy or scenario; foresight.SessionError (a
ValueError) names the field and value of an observation a session refuses.
"""
import json as _json

from ._foresight import (  # noqa: F401  (the public names)
    AssistSession,
    Decision,
    FollowSession,
    InputError,
    Map,
    Observation,
    SearchSession,
    SessionError,
    TeamMethod,
    TeamSession,
    __version__,
    _cli,
    load,
)

__all__ = [
    "AssistSession", "Decision", "FollowSession", "InputError", "Map", "Observation", "SearchSession",
    "SessionError", "TeamMethod", "TeamSession", "__version__", "assist_bench", "compile", "find_bench", "follow_bench", "known_bench",
    "load",
]


def _flags(options):
    """CLI flags from keyword options: name_with_underscores=value -> --name-with-underscores value.

    True gives the bare flag, False and None leave it out, a list or tuple is joined with commas.
    """
    args = []
    for name, value in options.items():
        if value is None or value is False:
            continue
        flag = "--" + name.replace("_", "-")
        if value is True:
            args.append(flag)
        elif isinstance(value, (list, tuple)):
            args += [flag, ",".join(str(v) for v in value)]
        else:
            args += [flag, str(value)]
    return args


def _run(command, positional, options, progress=False):
    """Runs one CLI command in-process; its stdout as text, or InputError / RuntimeError."""
    args = [command] + [str(p) for p in positional] + _flags(options)
    if not progress:
        args.append("--quiet")
    code, out, err = _cli(args, progress)
    if code == 2:
        lines = [line for line in err.decode("utf-8", "replace").splitlines() if line.strip()]
        raise InputError(lines[-1] if lines else "foresight %s: bad input" % command)
    if code != 0:
        raise RuntimeError("foresight %s failed (exit %d): %s" % (command, code, err.decode("utf-8", "replace").strip()))
    return out.decode("utf-8")


def _bench(command, positional, options, progress):
    return _json.loads(_run(command, positional, dict(options, json=True), progress))


def compile(input_yaml, output_fsm, progress=False, **options):
    """Compiles a map into an artifact and loads it: what `foresight compile INPUT -o OUTPUT` does.

    input_yaml: a scenario.yaml, a bare map_server map.yaml, or an OctoMap (.bt/.ot, with z_min/z_max).
    options: the command's flags with underscores (threads=2, strict=True, distance_tables="dense", ...;
    `foresight compile --help` lists them). Returns the compiled Map. InputError for a bad input.
    """
    _run("compile", [input_yaml, "-o", output_fsm], options, progress)
    return load(output_fsm)


def find_bench(scenario, runs=None, seed=None, methods=None, threads=None, progress=False, **options):
    """The paired finding evaluation: the dictionary `foresight find-bench SCENARIO --json` prints.

    scenario: a scenario.yaml or a compiled .fsm. runs, seed, methods (a list such as ["greedy", "full"]),
    threads and every other flag of the command (time_limit=300, replay="walks.csv", ...) as keywords;
    left out, the CLI's defaults apply. Equal to the CLI's output for the same arguments, apart from timing.
    """
    return _bench("find-bench", [scenario],
                  dict(options, runs=runs, seed=seed, methods=methods, threads=threads), progress)


def follow_bench(scenario, policy=None, runs=None, seed=None, methods=None, threads=None, progress=False,
                 **options):
    """Following under occlusions, paired (Tables 2/3): the dictionary `foresight follow-bench --json` prints.

    policy: the .fsq of `foresight follow-train`. Other flags of the command as keywords.
    """
    return _bench("follow-bench", [scenario],
                  dict(options, policy=policy, runs=runs, seed=seed, methods=methods, threads=threads), progress)


def assist_bench(scenario, policy=None, runs=None, seed=None, methods=None, threads=None, progress=False,
                 **options):
    """Find, follow, find again, paired: the dictionary `foresight assist-bench --json` prints."""
    return _bench("assist-bench", [scenario],
                  dict(options, policy=policy, runs=runs, seed=seed, methods=methods, threads=threads), progress)


def known_bench(environment, runs_per_trajectory=None, seed=None, threads=None, progress=False, **options):
    """Following with known poses (Table 1): the dictionary `foresight known-bench --json` prints.

    environment: an environment folder (data/known_a) or its scenario.yaml.
    """
    return _bench("known-bench", [environment],
                  dict(options, runs_per_trajectory=runs_per_trajectory, seed=seed, threads=threads), progress)
