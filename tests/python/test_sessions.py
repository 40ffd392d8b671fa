"""The three sessions from Python: options, steps, beliefs, errors, lifetimes."""
import math
import os
import threading

import numpy as np
import pytest

import foresight


def pose_of(m, node):
    x, y = m.nodes[node]
    return (float(x), float(y), 0.0)


def walk(pose, path, distance_m):
    x, y, yaw = pose
    for px, py in path[1:]:
        step = math.hypot(px - x, py - y)
        if step >= distance_m:
            f = distance_m / step if step > 0 else 0.0
            return (x + f * (px - x), y + f * (py - y), math.atan2(py - y, px - x))
        x, y, distance_m = px, py, distance_m - step
    return (x, y, yaw)


def test_observation_fields():
    o = foresight.Observation(pose=(1.0, 2.0, 0.5), elapsed_s=3.0, person=(4.0, 5.0), rotated_last_step=True,
                              observed_nodes=[1, 2])
    assert o.pose == (1.0, 2.0, 0.5) and o.elapsed_s == 3.0 and o.person == (4.0, 5.0)
    assert o.rotated_last_step and o.observed_nodes == [1, 2]
    o.person = None
    assert o.person is None
    assert foresight.Observation().pose == (0.0, 0.0, 0.0)
    with pytest.raises(ValueError):
        foresight.Observation(pose=(1.0, 2.0))
    with pytest.raises((TypeError, ValueError)):
        foresight.Observation(pose="abc")


def test_search_session_defaults_are_the_c_plus_plus_ones(find1):
    s = foresight.SearchSession(find1)
    assert s.options == foresight.SearchSession.defaults()
    assert s.options["selector"] == "limited" and s.options["seed"] == 1
    assert math.isinf(s.options["max_duration_s"])
    assert "SearchSession" in foresight.SearchSession.__doc__ and "max_duration_s" in foresight.SearchSession.__doc__


def test_search_session_steps_until_it_finds_the_person(find1):
    s = foresight.SearchSession(find1, selector="full", switch_to_greedy_after_s=600.0)
    assert s.options["selector"] == "full" and s.options["switch_to_greedy_after_s"] == 600.0
    person = tuple(find1.nodes[find1.destinations[-1][1]])
    pose, rotated = pose_of(find1, find1.destinations[0][1]), False
    step_m = find1.robot["speed_mps"] * s.step_seconds
    for k in range(2000):
        seen = math.dist(pose[:2], person) < 1.0
        d = s.step(foresight.Observation(pose=pose, elapsed_s=k * s.step_seconds, rotated_last_step=rotated,
                                         person=person if seen else None))
        assert d.mode == "searching" and d.kind in ("move", "observe", "wait")
        assert s.belief.shape == (find1.node_count,) and math.isclose(s.belief.sum(), 1.0, rel_tol=1e-9)
        if d.finished:
            break
        if d.kind == "move":
            assert d.path.shape[1] == 2 and tuple(d.path[0]) == pose[:2], "the path starts at the robot"
            assert isinstance(d.target_node, int) and d.waypoints.shape[1] == 2
        rotated = d.kind == "observe"
        pose = walk(pose, d.path, step_m) if d.kind == "move" else pose
    assert d.finished and d.reason is None and d.person_visible
    assert s.finished


def test_search_session_gives_up_and_resets(find1):
    s = foresight.SearchSession(find1, max_duration_s=3.0)
    pose = pose_of(find1, 0)
    assert not s.step(foresight.Observation(pose=pose, elapsed_s=0.0)).finished
    d = s.step(foresight.Observation(pose=pose, elapsed_s=3.0))
    assert d.finished and d.reason == "time_limit" and d.kind == "wait"
    s.reset()
    assert not s.finished
    assert not s.step(foresight.Observation(pose=pose, elapsed_s=0.0)).finished


def test_initial_belief_and_bad_options(find1):
    b = np.zeros(find1.node_count)
    b[5] = 2.0
    s = foresight.SearchSession(find1, initial_belief=b)
    assert s.belief[5] == 1.0
    with pytest.raises(foresight.SessionError, match="arrival_tolerance_m"):
        foresight.SearchSession(find1, arrival_tolerance_m=-1.0)
    with pytest.raises(foresight.SessionError, match="initial_belief"):
        foresight.SearchSession(find1, initial_belief=np.ones(3))
    with pytest.raises(TypeError, match="unknown option 'arrival_tolerance'"):
        foresight.SearchSession(find1, arrival_tolerance=1.0)
    with pytest.raises(ValueError):
        foresight.SearchSession(find1, selector="clever")


def test_bad_observations_are_session_errors(find1):
    s = foresight.SearchSession(find1)
    pose = pose_of(find1, 0)
    s.step(foresight.Observation(pose=pose, elapsed_s=3.0))
    with pytest.raises(foresight.SessionError, match="observation.elapsed_s"):
        s.step(foresight.Observation(pose=pose, elapsed_s=1.5))
    with pytest.raises(foresight.SessionError, match="observation.pose.x_m: nan"):
        s.step(foresight.Observation(pose=(float("nan"), 0.0, 0.0), elapsed_s=4.5))
    with pytest.raises(foresight.SessionError, match="observation.person"):
        s.step(foresight.Observation(pose=pose, elapsed_s=4.5, person=(1e6, 0.0)))
    with pytest.raises(foresight.SessionError, match="observed_nodes"):
        s.step(foresight.Observation(pose=pose, elapsed_s=4.5, observed_nodes=[10 ** 12]))
    assert issubclass(foresight.SessionError, ValueError)
    assert not s.finished and s.step(foresight.Observation(pose=pose, elapsed_s=4.5)).kind in ("move", "observe")


def test_arrays_stay_valid_after_the_session_moves_on(find1):
    s = foresight.SearchSession(find1, selector="full")
    pose = pose_of(find1, 0)
    d = s.step(foresight.Observation(pose=pose, elapsed_s=0.0))
    path, belief = d.path.copy(), s.belief
    kept_path, kept_belief = d.path, s.belief
    for k in range(1, 30):
        s.step(foresight.Observation(pose=pose, elapsed_s=k * 1.5))
    del s
    assert np.array_equal(kept_path, path) and np.array_equal(kept_belief, belief)


def test_follow_session_without_a_policy_starts_at_the_first_detection(find1):
    f = foresight.FollowSession(find1, particles=200, seed=3)
    assert f.options["particles"] == 200 and f.options["seed"] == 3
    assert foresight.FollowSession.defaults()["particles"] == 1000
    robot = pose_of(find1, find1.destinations[0][1])
    d = f.step(foresight.Observation(pose=robot, elapsed_s=0.0))
    assert d.kind == "wait" and not f.started and f.particles is None and f.belief is None
    person = tuple(find1.nodes[find1.destinations[0][1]] + np.array([0.5, 0.0]))
    d = f.step(foresight.Observation(pose=robot, elapsed_s=1.5, person=person))
    assert f.started and d.mode == "following"
    assert f.particles.shape == (200, 2)
    assert math.isclose(f.belief.sum(), 1.0, rel_tol=1e-9) and f.belief.shape == (find1.node_count,)
    f.reset()
    assert not f.started


def test_follow_session_with_a_policy_and_a_start(find1, find1_policy):
    name = find1.destinations[0][0]
    f = foresight.FollowSession(find1, policy=find1_policy, start=name, particles=100, lost_after_s=4.5)
    assert f.started
    robot = pose_of(find1, find1.destinations[0][1])
    d = None
    for k in range(10):
        d = f.step(foresight.Observation(pose=robot, elapsed_s=k * f.step_seconds))
        if d.finished:
            break
    assert d.finished and d.reason == "person_lost"
    f.reset()
    assert f.started, "reset starts at `start` again"
    with pytest.raises(foresight.SessionError):
        f.start("nowhere")
    with pytest.raises(foresight.InputError, match="nope.fsq"):
        foresight.FollowSession(find1, policy="nope.fsq")


def test_assist_session_searches_then_follows(find1, find1_policy):
    a = foresight.AssistSession(find1, find1_policy, selector="limited", particles=100)
    assert a.options["selector"] == "limited" and foresight.AssistSession.defaults()["selector"] == "full"
    robot = pose_of(find1, find1.destinations[0][1])
    d = a.step(foresight.Observation(pose=robot, elapsed_s=0.0))
    assert d.mode == "searching" and a.mode == "searching"
    assert a.particles is None and math.isclose(a.belief.sum(), 1.0, rel_tol=1e-9)
    person = tuple(find1.nodes[find1.destinations[0][1]])
    d = a.step(foresight.Observation(pose=robot, elapsed_s=1.5, person=person))
    assert d.mode == "following" and a.particles.shape == (100, 2)
    assert math.isclose(a.belief.sum(), 1.0, rel_tol=1e-9)
    a.reset()
    assert a.mode == "searching"
    with pytest.raises(foresight.SessionError, match="lost_after_s"):
        foresight.AssistSession(find1, find1_policy, lost_after_s=0.0)


def test_steps_release_the_gil(find1):
    """A long command in a thread lets this thread run meanwhile."""
    done = threading.Event()

    def bench():
        foresight.find_bench(find1.path, runs=30, seed=1, methods=["full"], threads=1)
        done.set()

    t = threading.Thread(target=bench)
    t.start()
    spins = 0
    while not done.is_set():
        spins += 1
    t.join()
    assert spins > 1000


def test_twenty_thousand_steps_do_not_grow_the_resident_set(find1):
    def resident_kib():
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024

    s = foresight.SearchSession(find1, selector="limited")
    pose = pose_of(find1, 0)

    def run(first, last):
        for k in range(first, last):
            d = s.step(foresight.Observation(pose=pose, elapsed_s=k * 1.5, rotated_last_step=k % 7 == 0))
            d.path, d.waypoints, s.belief  # noqa: B018 (the arrays Python receives are freed too)

    run(0, 2000)
    before = resident_kib()
    run(2000, 20000)
    grown = resident_kib() - before
    assert grown < 2048, "resident set grew by %d KiB over 18000 steps" % grown
