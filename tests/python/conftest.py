"""Fixtures of the Python suite (registered in ctest by tests/CMakeLists.txt,
which sets PYTHONPATH to build/python, FORESIGHT_BINARY and FORESIGHT_SOURCE_DIR;
run by hand, the source tree is this file's and the binary build/tools/foresight in it)."""
import json
import os
import subprocess

import pytest

import foresight

TIMING_KEYS = ("time_ms", "seconds", "_us", "elapsed", "wall", "memory")


def strip_timing(value):
    """The JSON without machine-dependent keys (the CLI's timing and memory figures)."""
    if isinstance(value, dict):
        return {k: strip_timing(v) for k, v in value.items() if not any(t in k for t in TIMING_KEYS)}
    if isinstance(value, list):
        return [strip_timing(v) for v in value]
    return value


@pytest.fixture(scope="session")
def source_dir():
    here = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    return os.environ.get("FORESIGHT_SOURCE_DIR", here)


@pytest.fixture(scope="session")
def cli(source_dir):
    """Runs the built `foresight` binary; its stdout parsed as JSON when it prints JSON."""
    binary = os.environ.get("FORESIGHT_BINARY", os.path.join(source_dir, "build", "tools", "foresight"))

    def run(*args):
        out = subprocess.run([binary] + [str(a) for a in args], check=True, capture_output=True, timeout=600).stdout
        return json.loads(out) if out.strip().startswith(b"{") else out

    return run


@pytest.fixture(scope="session")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("foresight")


@pytest.fixture(scope="session")
def find1(source_dir, work):
    """data/find1 compiled through foresight.compile."""
    return foresight.compile(os.path.join(source_dir, "data/find1/scenario.yaml"), str(work / "find1.fsm"))


@pytest.fixture(scope="session")
def find1_policy(source_dir, work, cli):
    """A short follow-train of find1 (Q-tables for the follow and assist sessions)."""
    path = work / "find1.fsq"
    cli("follow-train", os.path.join(source_dir, "data/find1/scenario.yaml"), "-o", path, "--episodes", 100,
        "--particles", 100, "--seed", 2, "-q")
    return str(path)
