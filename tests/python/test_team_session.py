"""foresight.TeamSession from Python: options, one decision per robot, a shared belief, robots joining and
leaving, one robot being SearchSession, errors."""
import math

import numpy as np
import pytest

import foresight

from test_sessions import pose_of, walk


def drive(m, s, poses, person, steps):
    """Steps the team: every robot drives its decision's path or turns; returns the decisions of each step."""
    step_m = m.robot["speed_mps"] * s.step_seconds
    rotated = [False] * len(poses)
    history = []
    for k in range(steps):
        obs = []
        for pose, turned in zip(poses, rotated):
            seen = math.dist(pose[:2], person) < 1.0
            obs.append(foresight.Observation(pose=pose, elapsed_s=k * s.step_seconds, rotated_last_step=turned,
                                             person=person if seen else None))
        decisions = s.step(obs)
        history.append(decisions)
        if decisions[0].finished:
            break
        rotated = [d.kind == "observe" for d in decisions]
        poses = [walk(p, d.path, step_m) if d.kind == "move" else p for p, d in zip(poses, decisions)]
    return history


def test_team_session_defaults_are_the_c_plus_plus_ones(find1):
    s = foresight.TeamSession(find1)
    assert s.options == foresight.TeamSession.defaults()
    assert s.options["method"] == "coordinated" and s.options["selector"] == "limited" and s.options["robots"] == 1
    assert s.method == foresight.TeamMethod.coordinated and s.robots == [0]
    assert "TeamSession" in foresight.TeamSession.__doc__ and "switch_to_greedy_after_s" in foresight.TeamSession.__doc__
    assert [m.name for m in (foresight.TeamMethod.coordinated, foresight.TeamMethod.shared,
                             foresight.TeamMethod.independent)] == ["coordinated", "shared", "independent"]


def test_two_robots_share_one_belief_until_one_finds_the_person(find1):
    s = foresight.TeamSession(find1, method="coordinated", robots=2, switch_to_greedy_after_s=600.0)
    person = tuple(find1.nodes[find1.destinations[-1][1]])
    poses = [pose_of(find1, find1.destinations[0][1]), pose_of(find1, find1.destinations[1][1])]
    history = drive(find1, s, poses, person, 2000)
    for decisions in history:
        assert len(decisions) == 2 and all(d.mode == "searching" for d in decisions)
    assert all(d.finished for d in history[-1]) and s.finished
    b = s.belief
    assert b.shape == (find1.node_count,) and math.isclose(b.sum(), 1.0, rel_tol=1e-9)
    assert np.array_equal(s.robot_belief(0), s.robot_belief(1)), "one shared belief"
    # The robots did not plan the same first search location (coordinated: the second discounts the first's look).
    assert history[0][0].target_node != history[0][1].target_node


def test_one_robot_makes_search_session_decisions(find1):
    team = foresight.TeamSession(find1, method="shared", robots=1)
    one = foresight.SearchSession(find1, selector="limited")
    person = tuple(find1.nodes[find1.destinations[-1][1]])
    pose = pose_of(find1, find1.destinations[0][1])
    step_m = find1.robot["speed_mps"] * one.step_seconds
    for k in range(60):
        o = foresight.Observation(pose=pose, elapsed_s=k * one.step_seconds)
        [d] = team.step([o])
        e = one.step(o)
        assert (d.kind, d.target_node, d.finished) == (e.kind, e.target_node, e.finished)
        assert np.allclose(team.belief, one.belief, rtol=0, atol=1e-12)
        if d.kind == "move":
            pose = walk(pose, d.path, step_m)
    assert team.last_decision(0).kind == e.kind


def test_robots_join_and_leave(find1):
    s = foresight.TeamSession(find1, method=foresight.TeamMethod.independent, robots=2)
    assert s.options["method"] == "independent"
    pose = pose_of(find1, 0)
    s.step([foresight.Observation(pose=pose, elapsed_s=0.0)] * 2)
    assert s.add_robot() == 2 and s.robots == [0, 1, 2]
    s.remove_robot(0)
    assert s.robots == [1, 2]
    assert len(s.step([foresight.Observation(pose=pose, elapsed_s=s.step_seconds)] * 2)) == 2
    assert s.add_robot() == 3, "ids are never reused"
    with pytest.raises(foresight.SessionError, match="no robot 0"):
        s.remove_robot(0)
    with pytest.raises(foresight.SessionError, match="observations: 1 given, the team has 3 robots"):
        s.step([foresight.Observation(pose=pose, elapsed_s=2 * s.step_seconds)])


def test_bad_options_are_errors(find1):
    with pytest.raises(foresight.SessionError, match="options.robots: -1"):
        foresight.TeamSession(find1, robots=-1)
    with pytest.raises(ValueError, match="alone"):
        foresight.TeamSession(find1, method="alone")
    with pytest.raises(TypeError, match="unknown option 'robot'"):
        foresight.TeamSession(find1, robot=2)
