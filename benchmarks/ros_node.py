#!/usr/bin/python3
"""foresight_node's cost beyond the session step at 10 Hz on find1 (docs/benchmarks.md, "ROS node").

Starts a roscore on 127.0.0.1 at a free port (ROS_HOME and ROS_LOG_DIR in a
temporary folder), foresight_node at ~rate_hz 10 on data/find1 (compiled with
the built CLI) on the wall clock, and ros/test/robot_client.py in `bench`
mode: a robot whose TF and detections come at 20 Hz and that drives the
node's path, with a subscriber on every output (path, goal, belief, state),
as RViz and a navigation stack would have. Two runs: a search (the person
stands at a find1 destination; reset after each find) and following (the
heuristic rule; the person walks to and fro).

Measured inside the node (RobotLoop's cycle timing, in its `state`): each
cycle's time minus the time in the session's step(), averaged over the run's
cycles, and its maximum. From /proc/<pid>/stat: the node's CPU time over the
run (after a warm-up) against the wall time, as a share of one core. Targets:
<= 1 ms per cycle beyond the step, <= 10 % of one core. With --update it
rewrites the "ros-node" section of docs/benchmarks.md.

usage: benchmarks/ros_node.py [--build-dir build] [--seconds 60] [--warmup 5]
       [--update docs/benchmarks.md] [--json]
"""
import argparse
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
PYTHON = "/usr/bin/python3"
TARGET_OVERHEAD_MS = 1.0
TARGET_CPU_PCT = 10.0


def log(*parts):
    print("ros_node:", *parts, file=sys.stderr, flush=True)


def cpu_seconds(pid):
    """utime + stime of a process, from /proc/<pid>/stat."""
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


class Processes:
    """Processes started in sessions of their own, stopped by process group (by pid), whatever happens."""

    def __init__(self):
        self.started = []

    def start(self, args, log_path, env):
        p = subprocess.Popen(args, stdout=open(log_path, "w"), stderr=subprocess.STDOUT, env=env,
                             start_new_session=True)
        self.started.append(p)
        return p

    def stop(self):
        for sig in (signal.SIGTERM, signal.SIGKILL):
            for p in self.started:
                if p.poll() is None:
                    try:
                        os.killpg(p.pid, sig)
                    except ProcessLookupError:
                        pass
            deadline = time.monotonic() + 5.0
            while time.monotonic() < deadline and any(p.poll() is None for p in self.started):
                time.sleep(0.1)


def wait_master(env, timeout_s=20.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if subprocess.run([PYTHON, "-c", "import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)"],
                          env=env, capture_output=True).returncode == 0:
            return
        time.sleep(0.2)
    raise RuntimeError("roscore did not come up in %.0f s" % timeout_s)


def run(build_dir, fsm, mode, seconds, warmup_s, tmp):
    node_binary = os.path.join(build_dir, "ros", "package", "foresight", "foresight_node")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_IP="127.0.0.1",
               ROS_HOME=os.path.join(tmp, "home-" + mode), ROS_LOG_DIR=os.path.join(tmp, "log-" + mode),
               PYTHONDONTWRITEBYTECODE="1")
    procs = Processes()
    try:
        procs.start(["roscore", "-p", str(port)], os.path.join(tmp, "roscore-%s.log" % mode), env)
        wait_master(env)
        node_args = [node_binary, "__name:=foresight", "_artifact:=" + fsm, "_mode:=" + mode, "_rate_hz:=10"]
        if mode == "follow":
            node_args += ["_lost_after_s:=30"]
        node = procs.start(node_args, os.path.join(tmp, "node-%s.log" % mode), env)
        client_args = [PYTHON, os.path.join(ROOT, "ros", "test", "robot_client.py"), "bench", "--wall-time",
                       "--tick-hz", "20", "--seconds", str(seconds + warmup_s),
                       "--scenario", os.path.join(ROOT, "data", "find1", "scenario.yaml"),
                       "--rviz", os.path.join(ROOT, "ros", "rviz", "foresight.rviz")]
        if mode == "follow":
            client_args.append("--follow-walk")
        out_path = os.path.join(tmp, "client-%s.json" % mode)
        client = subprocess.Popen(client_args, stdout=open(out_path, "w"),
                                  stderr=open(os.path.join(tmp, "client-%s.log" % mode), "w"), env=env,
                                  start_new_session=True)
        procs.started.append(client)
        # The client's first state means the node cycles; measure after the warm-up.
        time.sleep(3.0 + warmup_s)
        cpu0, wall0 = cpu_seconds(node.pid), time.monotonic()
        rc = client.wait(timeout=seconds + warmup_s + 120)
        cpu1, wall1 = cpu_seconds(node.pid), time.monotonic()
        if rc != 0:
            raise RuntimeError("the bench client failed (%s)" % open(os.path.join(tmp, "client-%s.log" % mode)).read())
        state = json.loads(open(out_path).read().strip().splitlines()[-1])
    finally:
        procs.stop()
    cycle = state["cycle"]
    return {"mode": mode, "cycles": cycle["count"], "steps": cycle["steps"],
            "overhead_mean_ms": cycle["overhead_mean_ms"], "overhead_p99_ms": cycle["overhead_p99_ms"],
            "overhead_max_ms": cycle["overhead_max_ms"],
            "step_mean_ms": cycle["step_mean_ms"], "step_max_ms": cycle["step_max_ms"],
            "cpu_pct_one_core": round(100.0 * (cpu1 - cpu0) / (wall1 - wall0), 2),
            "measured_s": round(wall1 - wall0, 1), "found": state["bench"]["found"],
            "rejected_total": state["rejected_total"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build"))
    ap.add_argument("--seconds", type=float, default=60.0, help="measured seconds per run")
    ap.add_argument("--warmup", type=float, default=5.0)
    ap.add_argument("--update", help="the markdown file whose ros-node section to rewrite")
    ap.add_argument("--json", action="store_true", help="the figures as JSON on stdout")
    a = ap.parse_args()
    node_binary = os.path.join(a.build_dir, "ros", "package", "foresight", "foresight_node")
    if not os.access(node_binary, os.X_OK):
        log("no %s: build the node first (cmake --build %s --target foresight_node)" % (node_binary, a.build_dir))
        return 2
    load = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="foresight-ros-bench.") as tmp:
        fsm = os.path.join(tmp, "find1.fsm")
        subprocess.run([os.path.join(a.build_dir, "tools", "foresight"), "compile",
                        os.path.join(ROOT, "data", "find1", "scenario.yaml"), "-o", fsm, "-q"], check=True)
        runs = []
        for mode in ("search", "follow"):
            log("%s: %.0f s at 10 Hz (after %.0f s warm-up)" % (mode, a.seconds, a.warmup))
            r = run(a.build_dir, fsm, mode, a.seconds, a.warmup, tmp)
            log("%s: %d cycles, %.4f ms mean beyond the step (p99 %.3f ms, max %.3f ms), step %.4f ms mean, "
                "%.2f %% of one core" % (mode, r["cycles"], r["overhead_mean_ms"], r["overhead_p99_ms"],
                                         r["overhead_max_ms"], r["step_mean_ms"], r["cpu_pct_one_core"]))
            runs.append(r)
    result = {"runs": runs, "target_overhead_ms": TARGET_OVERHEAD_MS, "target_cpu_pct": TARGET_CPU_PCT,
              "seconds": a.seconds, "load_average": [round(x, 2) for x in load]}
    if a.json:
        print(json.dumps(result, indent=2))
    if a.update:
        from markdown_section import replace_section

        def within(ok):
            return "yes" if ok else "**no**"
        begin = "<!-- BEGIN ros-node: generated by benchmarks/ros_node.py, do not edit by hand -->"
        rows = []
        for r in runs:
            rows.append("| %s | %d (%d steps) | %.3f ms | %.2f ms | %.2f ms | %s | %.3f ms | %.1f %% | %s |" % (
                r["mode"], r["cycles"], r["steps"], r["overhead_mean_ms"], r["overhead_p99_ms"], r["overhead_max_ms"],
                within(r["overhead_mean_ms"] <= TARGET_OVERHEAD_MS), r["step_mean_ms"], r["cpu_pct_one_core"],
                within(r["cpu_pct_one_core"] <= TARGET_CPU_PCT)))
        text = "\n".join([
            begin, "", "## ROS node", "",
            "Generated by `benchmarks/ros_node.py --update docs/benchmarks.md`: `foresight_node` "
            "([ros.md](ros.md)) at `~rate_hz` 10 on data/find1 on the wall clock, driven by "
            "`ros/test/robot_client.py bench` (TF and detections at 20 Hz, the robot on the node's path, "
            "a subscriber on path, goal, belief and state), %.0f s per run after a %.0f s warm-up. "
            "*Beyond the step* is measured inside the node: each cycle's time (the timer callback: transforms, "
            "the loop, the messages) minus the time in the session's `step()`, over all cycles of the run "
            "(p99 from 50 µs bins). "
            "*CPU* is the node's user + system time from `/proc/<pid>/stat` over the measured seconds, as a "
            "share of one core (all of its threads: the TF listener, roscpp's I/O). Load average at the "
            "start: %.2f, %.2f, %.2f (a shared machine)." % ((a.seconds, a.warmup) + tuple(load)), "",
            "| session | cycles | beyond the step: mean | p99 | max | mean ≤ %.0f ms | `step()`, mean | CPU, one core "
            "| ≤ %.0f %% |" % (TARGET_OVERHEAD_MS, TARGET_CPU_PCT),
            "|---|---:|---:|---:|---:|---|---:|---:|---|"] + rows + ["", "<!-- END ros-node -->"])
        replace_section(a.update, "<!-- BEGIN ros-node", "<!-- END ros-node -->", text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
