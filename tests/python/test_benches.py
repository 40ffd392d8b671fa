"""Each bench function returns the CLI's --json for the same arguments, apart from timing keys."""
import os

import pytest

import foresight
from conftest import strip_timing


@pytest.fixture(scope="module")
def follow_policy(source_dir, work, cli):
    path = work / "follow.fsq"
    cli("follow-train", os.path.join(source_dir, "data/follow/scenario.yaml"), "-o", path, "--episodes", 100,
        "--particles", 50, "--seed", 1, "-q")
    return str(path)


def test_find_bench_is_the_cli_s(find1, cli):
    got = foresight.find_bench(find1.path, runs=6, seed=3, methods=["greedy", "limited", "full"], threads=2)
    want = cli("find-bench", find1.path, "--runs", 6, "--seed", 3, "--methods", "greedy,limited,full",
               "--threads", 2, "--json", "-q")
    assert strip_timing(got) == strip_timing(want)
    assert got["runs"] == 6 and list(got["methods"]) == ["greedy", "limited", "full"]
    time_limited = foresight.find_bench(find1.path, runs=3, seed=3, time_limit=30)
    assert strip_timing(time_limited) == strip_timing(
        cli("find-bench", find1.path, "--runs", 3, "--seed", 3, "--time-limit", 30, "--json", "-q"))


def test_follow_bench_is_the_cli_s(source_dir, follow_policy, cli):
    scenario = os.path.join(source_dir, "data/follow/scenario.yaml")
    got = foresight.follow_bench(scenario, policy=follow_policy, runs=4, seed=2, threads=2, particles=200)
    want = cli("follow-bench", scenario, "--policy", follow_policy, "--runs", 4, "--seed", 2, "--threads", 2,
               "--particles", 200, "--json", "-q")
    assert strip_timing(got) == strip_timing(want)


def test_assist_bench_is_the_cli_s(find1, find1_policy, cli):
    got = foresight.assist_bench(find1.path, policy=find1_policy, runs=2, seed=1, threads=2,
                                 methods=["handoff", "restart"])
    want = cli("assist-bench", find1.path, "--policy", find1_policy, "--runs", 2, "--seed", 1, "--threads", 2,
               "--methods", "handoff,restart", "--json", "-q")
    assert strip_timing(got) == strip_timing(want)


def test_known_bench_is_the_cli_s(source_dir, cli):
    env = os.path.join(source_dir, "data/known_a")
    args = dict(episodes=200, train_per_class=2, test_per_class=1)
    got = foresight.known_bench(env, runs_per_trajectory=1, seed=1, threads=2, **args)
    want = cli("known-bench", env, "--runs-per-trajectory", 1, "--seed", 1, "--threads", 2, "--episodes", 200,
               "--train-per-class", 2, "--test-per-class", 1, "--json", "-q")
    assert strip_timing(got) == strip_timing(want)


def test_bad_bench_arguments_are_input_errors(find1, work):
    with pytest.raises(foresight.InputError, match="runs"):
        foresight.find_bench(find1.path, runs=0)
    with pytest.raises(foresight.InputError, match="nope.yaml"):
        foresight.find_bench(str(work / "nope.yaml"), runs=2)
    with pytest.raises(foresight.InputError):
        foresight.find_bench(find1.path, runs=2, no_such_flag=3)
