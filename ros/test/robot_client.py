#!/usr/bin/python3
"""The robot and the person for foresight_node's integration tests (ros/test/run_node_test.sh).

The client owns the clock: it publishes /clock (sim time, --speedup times faster
than real time) and the TF map -> base_link of a robot that drives the node's
`path` at 1 m/s (heading along the motion) and turns in place on `cmd_vel`. Its
detector sees the person within 3 m in line of sight on the node's latched
~map grid, all round, and publishes `detections` (geometry_msgs/PoseArray in
base_link) at every tick, empty when it sees nobody.

  bench   on the wall clock for --seconds, searching or following, then prints the node's last
          state (with its cycle timing) as JSON on stdout (benchmarks/ros_node.py).
  search  20 episodes: a person stands at a destination of the scenario, the
          robot starts at another one; `reset` before each. Passes when at least
          --min-found are found. A fake move_base action server checks that the
          node's goals arrive in the map frame. Then bad input: a detection in an
          unknown frame, a NaN pose, a person outside the map, TF stopping for two
          seconds, the clock jumping back; each must be counted in `state`, and
          the node must answer `rosnode ping` and step on afterwards. The topics
          of ros/rviz/foresight.rviz must all be published.
  follow  the person walks from one destination to another (a shortest walk on
          the grid); the node must start following at the first detection, drive
          (never closer than the stand-off to the person), and give up with
          reason person_lost once the person is gone.

Prints one line per episode and a summary on stderr; exit 0 on success, 1 on
failure.
"""
import argparse
import collections
import json
import math
import sys
import threading
import time

import actionlib
import rosgraph
import rosnode
import rospy
import tf2_ros
import yaml
from geometry_msgs.msg import Pose, PoseArray, PoseStamped, TransformStamped, Twist
from move_base_msgs.msg import MoveBaseAction
from nav_msgs.msg import OccupancyGrid, Path
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

SPEED_MPS = 1.0
DETECT_M = 3.0
NODE = "/foresight"


def log(*parts):
    print("robot_client:", *parts, file=sys.stderr, flush=True)


class Grid:
    """The node's ~map (nav_msgs/OccupancyGrid): line of sight and shortest walks."""

    def __init__(self, msg):
        self.res = msg.info.resolution
        self.w, self.h = msg.info.width, msg.info.height
        self.x0, self.y0 = msg.info.origin.position.x, msg.info.origin.position.y
        self.data = msg.data

    def cell(self, x, y):
        return int(math.floor((x - self.x0) / self.res)), int(math.floor((y - self.y0) / self.res))

    def free(self, cx, cy):
        return 0 <= cx < self.w and 0 <= cy < self.h and self.data[cy * self.w + cx] == 0

    def line_of_sight(self, a, b):
        n = max(1, int(math.hypot(b[0] - a[0], b[1] - a[1]) / (self.res / 2)))
        return all(self.free(*self.cell(a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n))
                   for i in range(n + 1))

    def walk(self, a, b, step_cells=4):
        """A shortest 8-connected walk between two free points on a coarser lattice, as metric points."""
        s = step_cells
        start = tuple(c // s for c in self.cell(*a))
        goal = tuple(c // s for c in self.cell(*b))

        def ok(c):
            return self.free(c[0] * s + s // 2, c[1] * s + s // 2)
        prev = {start: None}
        queue = collections.deque([start])
        while queue:
            c = queue.popleft()
            if c == goal:
                break
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    n = (c[0] + dx, c[1] + dy)
                    if n not in prev and ok(n) and self.line_of_sight(self.centre(c, s), self.centre(n, s)):
                        prev[n] = c
                        queue.append(n)
        if goal not in prev:
            raise RuntimeError("no walk from %s to %s on the grid" % (a, b))
        cells = []
        c = goal
        while c is not None:
            cells.append(c)
            c = prev[c]
        return [a] + [self.centre(c, s) for c in reversed(cells[1:-1])] + [b]

    def centre(self, c, s):
        return (self.x0 + (c[0] * s + s / 2) * self.res, self.y0 + (c[1] * s + s / 2) * self.res)


class Client:
    def __init__(self, args):
        self.args = args
        self.lock = threading.Lock()
        self.state = None
        self.path = []
        self.path_stamp = -1.0
        # While set: the paths and state records of each cycle, by the cycle's stamp (they
        # arrive on two topics, so the latest of each can belong to different cycles).
        self.paths_by_stamp = None
        self.states_by_stamp = None
        self.episode_start = 0.0
        self.turn_rate = 0.0
        self.grid = None
        self.goals = []  # (x, y, frame) of the goal topic
        self.action_goals = []  # (x, y, frame) received by the fake move_base
        self.sim_t = 1000.0
        self.tick_index = 0
        self.wall0 = time.monotonic()
        self.robot = [0.0, 0.0, 0.0]
        self.person = None
        self.publish_tf = True
        rospy.init_node("foresight_test_client", disable_signals=True)
        self.clock_pub = rospy.Publisher("/clock", Clock, queue_size=10)
        self.tf_pub = tf2_ros.TransformBroadcaster()
        self.detections_pub = rospy.Publisher("/detections", PoseArray, queue_size=10)
        rospy.Subscriber("/state", String, self.on_state, queue_size=10)
        rospy.Subscriber("/path", Path, self.on_path, queue_size=10)
        rospy.Subscriber("/cmd_vel", Twist, self.on_cmd_vel, queue_size=10)
        rospy.Subscriber("/goal", PoseStamped, self.on_goal, queue_size=10)
        rospy.Subscriber(NODE + "/map", OccupancyGrid, self.on_map, queue_size=1)
        self.beliefs = 0  # belief marker arrays received (RViz's display)
        rospy.Subscriber("/belief", MarkerArray, self.on_belief, queue_size=10)
        if args.wall_time:
            self.sim_t = rospy.Time.now().to_sec()
        self.move_base = None
        if args.fake_move_base:
            self.move_base = actionlib.SimpleActionServer("/move_base", MoveBaseAction, auto_start=False)
            self.move_base.register_goal_callback(self.on_action_goal)
            self.move_base.register_preempt_callback(lambda: self.move_base.set_preempted())
            self.move_base.start()

    # ---- callbacks (rospy threads)
    def on_state(self, msg):
        with self.lock:
            self.state = json.loads(msg.data)
            if self.states_by_stamp is not None:
                self.states_by_stamp[round(self.state["stamp_s"], 6)] = self.state

    def on_path(self, msg):
        with self.lock:
            self.path = [(p.pose.position.x, p.pose.position.y) for p in msg.poses]
            self.path_stamp = msg.header.stamp.to_sec()
            self.path_frame = msg.header.frame_id
            if self.paths_by_stamp is not None:
                self.paths_by_stamp[round(self.path_stamp, 6)] = self.path

    def on_cmd_vel(self, msg):
        with self.lock:
            self.turn_rate = msg.angular.z

    def on_goal(self, msg):
        with self.lock:
            self.goals.append((msg.pose.position.x, msg.pose.position.y, msg.header.frame_id))

    def on_belief(self, msg):
        with self.lock:
            self.beliefs += 1

    def on_map(self, msg):
        with self.lock:
            self.grid = Grid(msg)

    def on_action_goal(self):
        goal = self.move_base.accept_new_goal()
        p = goal.target_pose
        with self.lock:
            self.action_goals.append((p.pose.position.x, p.pose.position.y, p.header.frame_id))

    def current_state(self):
        with self.lock:
            return dict(self.state) if self.state else None

    # ---- the world, one tick
    def tick(self, detect=True, extra=None):
        """Advances the clock one tick, moves the robot, publishes clock (sim time), TF and a detection."""
        period = 1.0 / self.args.tick_hz
        self.tick_index += 1
        wait = self.wall0 + self.tick_index * period - time.monotonic()
        if wait > 0:
            time.sleep(wait)
        if self.args.wall_time:  # real time: the node's clock is the wall clock
            stamp = rospy.Time.now()
            dt = stamp.to_sec() - self.sim_t
            self.sim_t = stamp.to_sec()
        else:
            dt = period * self.args.speedup
            self.sim_t += dt
            stamp = rospy.Time.from_sec(self.sim_t)
            self.clock_pub.publish(Clock(clock=stamp))
        self.move(dt)
        if self.publish_tf:
            t = TransformStamped()
            t.header.stamp = stamp
            t.header.frame_id = "map"
            t.child_frame_id = "base_link"
            t.transform.translation.x, t.transform.translation.y = self.robot[0], self.robot[1]
            t.transform.rotation.z = math.sin(self.robot[2] / 2)
            t.transform.rotation.w = math.cos(self.robot[2] / 2)
            self.tf_pub.sendTransform(t)
        if detect:
            msg = PoseArray()
            msg.header.stamp = stamp
            msg.header.frame_id = "base_link"
            if self.sees_person():
                dx, dy = self.person[0] - self.robot[0], self.person[1] - self.robot[1]
                c, s = math.cos(-self.robot[2]), math.sin(-self.robot[2])
                p = Pose()
                p.position.x, p.position.y = c * dx - s * dy, s * dx + c * dy
                p.orientation.w = 1.0
                msg.poses.append(p)
            self.detections_pub.publish(msg)
        if extra:
            extra(stamp)

    def sees_person(self):
        if self.person is None or self.grid is None:
            return False
        d = math.hypot(self.person[0] - self.robot[0], self.person[1] - self.robot[1])
        return d <= DETECT_M and self.grid.line_of_sight(self.robot[:2], self.person)

    def move(self, dt):
        with self.lock:
            path = list(self.path) if self.path_stamp >= self.episode_start else []
            turn = self.turn_rate
        if len(path) < 2:
            self.robot[2] = math.remainder(self.robot[2] + turn * dt, 2 * math.pi)
            return
        # From the nearest segment on, SPEED_MPS * dt along the path.
        def seg_dist(i):
            (ax, ay), (bx, by) = path[i], path[i + 1]
            vx, vy = bx - ax, by - ay
            L2 = vx * vx + vy * vy
            t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((self.robot[0] - ax) * vx + (self.robot[1] - ay) * vy) / L2))
            return math.hypot(ax + t * vx - self.robot[0], ay + t * vy - self.robot[1])
        best = min(range(len(path) - 1), key=seg_dist)
        left = SPEED_MPS * dt
        x, y = self.robot[0], self.robot[1]
        for px, py in path[best + 1:]:
            d = math.hypot(px - x, py - y)
            if d <= left:
                x, y, left = px, py, left - d
                continue
            x, y = x + (px - x) * left / d, y + (py - y) * left / d
            break
        if math.hypot(x - self.robot[0], y - self.robot[1]) > 1e-6:
            self.robot[2] = math.atan2(y - self.robot[1], x - self.robot[0])
        self.robot[0], self.robot[1] = x, y

    def wait_for(self, what, predicate, sim_s, detect=True):
        """Ticks until predicate(state) holds (True) or sim_s pass (False)."""
        end = self.sim_t + sim_s
        while self.sim_t < end:
            self.tick(detect)
            s = self.current_state()
            if s is not None and predicate(s):
                return True
        log("timed out waiting for", what)
        return False

    def start_episode(self, robot, person):
        """Places the robot and the person, then asks the node for a fresh session."""
        self.robot = [robot[0], robot[1], 0.0]
        self.person = person
        self.episode_start = float("inf")  # no path until the fresh session has one
        with self.lock:
            self.turn_rate = 0.0
        for _ in range(3):
            self.tick(detect=False)  # the new pose into TF first
        resets = (self.current_state() or {}).get("resets", 0)
        rospy.wait_for_service("/reset", timeout=30)
        answer = rospy.ServiceProxy("/reset", Trigger)()
        if not answer.success:
            raise RuntimeError("reset failed: " + answer.message)
        self.episode_start = self.sim_t
        return resets + 1


def destinations(scenario):
    with open(scenario) as f:
        s = yaml.safe_load(f)
    return [(d["name"], (float(d["x"]), float(d["y"]))) for d in s["destinations"]]


def node_pid_alive():
    return rosnode.rosnode_ping(NODE, max_count=1, verbose=False)


def episodes(args):
    """Episode k: the person at destination k mod n, the robot at another one."""
    places = destinations(args.scenario)
    k = 0
    while True:
        p = k % len(places)
        r = (p + 1 + (k // len(places)) % (len(places) - 1)) % len(places)
        yield k, places[p], places[r]
        k += 1


def walk_of(c, args):
    """The follow walk (a shortest walk on the grid between two destinations), its length, and its point at s m."""
    places = dict(destinations(args.scenario))
    walk = c.grid.walk(places[args.walk_from], places[args.walk_to])
    lengths = [math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(walk, walk[1:])]

    def on_walk(s_m):
        for (a, b), L in zip(zip(walk, walk[1:]), lengths):
            if s_m <= L:
                return (a[0] + (b[0] - a[0]) * s_m / L, a[1] + (b[1] - a[1]) * s_m / L)
            s_m -= L
        return walk[-1]
    return walk, sum(lengths), on_walk


def run_bench(c, args):
    """On the wall clock for --seconds: searches (reset after each find), or following a person who walks
    to and fro (--follow-walk); then prints the node's last state."""
    if not c.wait_for("the node's map", lambda s: c.grid is not None, 60.0, detect=False):
        return False
    end = time.monotonic() + args.seconds
    found = started = 0
    if args.follow_walk:
        walk, length, on_walk = walk_of(c, args)
        along, direction = 2.0, 1.0
        c.start_episode(walk[0], on_walk(along))
        started = 1
        while time.monotonic() < end:
            along += direction * 0.8 / args.tick_hz
            if not 0.0 <= along <= length:
                direction, along = -direction, min(max(along, 0.0), length)
            c.person = on_walk(along)
            c.tick()
        found = int(c.current_state()["found"])
    else:
        for k, person, robot in episodes(args):
            if time.monotonic() >= end:
                break
            resets = c.start_episode(robot[1], person[1])
            started += 1
            while time.monotonic() < end:
                c.tick()
                s = c.current_state()
                if s["resets"] >= resets and s["finished"]:
                    found += s["found"]
                    break
    s = c.current_state()
    s["bench"] = {"episodes_started": started, "found": found, "seconds": args.seconds}
    print(json.dumps(s))
    log("bench: %d of %d found in %.0f s" % (found, started, args.seconds))
    return True


def run_search(c, args):
    if not c.wait_for("the node's map and state", lambda s: c.grid is not None, 60.0, detect=False):
        return False
    found = 0
    results = []
    for k, person, robot in episodes(args):
        if k == args.episodes:
            break
        resets = c.start_episode(robot[1], person[1])
        wall0 = time.monotonic()
        ok = c.wait_for("episode %d to finish" % k,
                        lambda s: s["resets"] >= resets and s["steps_taken"] > 0 and s["finished"],
                        args.max_duration_s + 30.0)
        s = c.current_state()
        hit = ok and s["reason"] == "" and s["found"]
        found += hit
        results.append(s["elapsed_s"])
        log("episode %2d: person at %-8s robot from %-8s %s after %6.1f s sim (%4.1f s wall)%s" % (
            k, person[0], robot[0], "found" if hit else "NOT found", s["elapsed_s"],
            time.monotonic() - wall0, "" if hit else " (reason %r)" % s["reason"]))
    ok = found >= args.min_found
    log("search: found %d of %d (need %d), mean %.1f s sim" % (found, args.episodes, args.min_found,
                                                               sum(results) / max(1, len(results))))
    # move_base: the node sent its goals to the action server, in the map frame, as on `goal`.
    if args.fake_move_base:
        with c.lock:
            sent, published = list(c.action_goals), list(c.goals)
        frames = {g[2] for g in sent}
        if not sent or frames != {"map"} or len(published) == 0:
            log("FAIL: move_base goals %d (frames %s), goal topic %d" % (len(sent), frames, len(published)))
            ok = False
        else:
            log("move_base: %d goals, all in frame map (goal topic: %d)" % (len(sent), len(published)))
    if c.beliefs == 0:
        log("FAIL: no belief markers received")
        ok = False
    return bad_input(c) and rviz_topics(args) and ok


def bad_input(c):
    """Each kind of bad input is counted, and the node keeps going."""
    c.start_episode(c.robot[:2], None)
    ok = True

    def expect(kind, action, sim_s=3.0):
        nonlocal ok
        before = c.current_state()["rejected"][kind]
        action()
        if not c.wait_for(kind, lambda s: s["rejected"][kind] > before, sim_s):
            ok = False
            log("FAIL: %s not counted" % kind)
        else:
            log("bad input: %s counted (%d)" % (kind, c.current_state()["rejected"][kind]))

    def publish(frame, x, y):
        msg = PoseArray()
        msg.header.stamp = rospy.Time.from_sec(c.sim_t)
        msg.header.frame_id = frame
        p = Pose()
        p.position.x, p.position.y = x, y
        p.orientation.w = 1.0
        msg.poses.append(p)
        c.detections_pub.publish(msg)

    expect("unknown_frame", lambda: publish("no_such_frame", 1.0, 0.0))
    expect("non_finite", lambda: publish("map", float("nan"), 1.0))
    expect("outside_map", lambda: publish("map", 1.0e4, 1.0e4))

    def stop_tf():
        c.publish_tf = False
    expect("stale_transform", stop_tf)
    c.publish_tf = True

    def jump_back():
        c.sim_t -= 60.0  # a bag restarting
    expect("time_backwards", jump_back)
    # Still alive, and still stepping.
    if not node_pid_alive():
        log("FAIL: rosnode ping %s" % NODE)
        ok = False
    else:
        log("rosnode ping %s: alive" % NODE)
    steps = c.current_state()["steps_taken"]
    if not c.wait_for("steps after the bad input", lambda s: s["steps_taken"] >= steps + 2, 10.0):
        ok = False
    return ok


def rviz_topics(args):
    """Every topic the RViz config shows is published by the node."""
    with open(args.rviz) as f:
        config = yaml.safe_load(f)
    wanted = set()
    for d in config["Visualization Manager"]["Displays"]:
        for key in ("Topic", "Marker Topic"):
            if key in d:
                wanted.add(d[key])
    published = {t for t, _ in rospy.get_published_topics()}
    missing = sorted(wanted - published)
    if missing:
        log("FAIL: the RViz config shows topics nobody publishes: %s" % missing)
        return False
    log("rviz: all %d topics published (%s)" % (len(wanted), ", ".join(sorted(wanted))))
    return True


def run_follow(c, args):
    if not c.wait_for("the node's map", lambda s: c.grid is not None, 60.0, detect=False):
        return False
    walk, length, on_walk = walk_of(c, args)
    # The robot stands at the walk's start, the person 2 m on; then they walk on at 0.8 m/s.
    along = 2.0
    c.start_episode(walk[0], on_walk(along))
    moves = 0
    followed_m = 0.0
    last = list(c.robot)
    ok = c.wait_for("the first detection", lambda s: s["found"], 20.0)
    # The person sets off once the node has started following (its first move
    # after the detection). When they walked off at once, the outcome depended
    # on the walk's phase against the node's 1.5 s steps and on the node's lag
    # behind a clock 15x faster than real time: on a loaded machine the robot
    # sometimes lost the person early and drove only to where it had seen them
    # (3.0 m; 3 of 66 stressed runs, none of 48 with this wait).
    ok = ok and c.wait_for("the node's first move toward the person", lambda s: s["kind"] == "move", 10.0)
    with c.lock:
        c.paths_by_stamp, c.states_by_stamp = {}, {}
    while ok and along < length:
        along += 0.8 * args.speedup / args.tick_hz
        c.person = on_walk(along)
        c.tick()
        followed_m += math.hypot(c.robot[0] - last[0], c.robot[1] - last[1])
        last = list(c.robot)
        moves += c.current_state()["kind"] == "move"
    # Each cycle's path against the person of the same cycle's record.
    with c.lock:
        paths, states = c.paths_by_stamp, c.states_by_stamp
        c.paths_by_stamp = c.states_by_stamp = None
    checked = too_close = 0
    for stamp, s in states.items():
        path = paths.get(stamp)
        if path is None or len(path) < 2 or not s["person_visible"] or not s["person"]:
            continue
        checked += 1
        gap = math.hypot(path[-1][0] - s["person"][0], path[-1][1] - s["person"][1])
        if gap < args.standoff_m - 0.05:
            too_close += 1
            log("follow: the path at %.3f s ends %.2f m from the person" % (stamp, gap))
    log("follow: the robot drove %.1f m behind a %.1f m walk; %d ticks moving; of %d cycles with a path and the "
        "person in view, %d paths ending inside the stand-off" % (followed_m, length, moves, checked, too_close))
    ok = ok and checked >= 5 and followed_m > 3.0 and too_close == 0
    if not ok:  # each cycle, for the log
        for stamp in sorted(states):
            s, path = states[stamp], paths.get(stamp)
            log("follow: cycle %.2f: elapsed %.2f step %d %s %s, person %s %s, path of %s" % (
                stamp, s["elapsed_s"], s["step"], s["mode"], s["kind"],
                "seen" if s["person_visible"] else "unseen", s["person"], "-" if path is None else len(path)))
    # The person leaves the map: no more detections; the node gives up after lost_after_s.
    c.person = None
    gone = c.sim_t
    lost = c.wait_for("person_lost", lambda s: s["finished"] and s["reason"] == "person_lost",
                      args.lost_after_s + 10.0)
    if lost:
        log("follow: gave up (person_lost) %.1f s after the last detection" % (c.sim_t - gone))
    return ok and lost and node_pid_alive()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=["search", "follow", "bench"])
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--rviz", required=True)
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--min-found", type=int, default=18)
    ap.add_argument("--speedup", type=float, default=15.0)
    ap.add_argument("--tick-hz", type=float, default=50.0, help="wall-clock ticks per second")
    ap.add_argument("--max-duration-s", type=float, default=600.0, help="the node's ~max_duration_s")
    ap.add_argument("--lost-after-s", type=float, default=10.0, help="the node's ~lost_after_s")
    ap.add_argument("--standoff-m", type=float, default=1.0, help="the node's ~standoff_m")
    ap.add_argument("--walk-from", default="office")
    ap.add_argument("--walk-to", default="kitchen")
    ap.add_argument("--fake-move-base", action="store_true")
    ap.add_argument("--wall-time", action="store_true", help="no /clock: the node runs on the wall clock")
    ap.add_argument("--seconds", type=float, default=60.0, help="bench: how long to run")
    ap.add_argument("--follow-walk", action="store_true", help="bench: the person walks to and fro (follow mode)")
    args = ap.parse_args()
    c = Client(args)
    # The node is up when it publishes its state (it starts on the first /clock).
    if not c.wait_for("the node's first state", lambda s: True, 120.0, detect=False):
        return 1
    ok = {"search": run_search, "follow": run_follow, "bench": run_bench}[args.mode](c, args)
    log("PASS" if ok else "FAIL")
    rospy.signal_shutdown("done")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
