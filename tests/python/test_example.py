"""docs/examples/search_loop.py, the robot loop of docs/python.md, runs and finds the person."""
import os
import subprocess
import sys


def test_search_loop_finds_the_person(source_dir, find1):
    script = os.path.join(source_dir, "docs/examples/search_loop.py")
    for selector in ("limited", "full"):
        done = subprocess.run([sys.executable, script, find1.path, "--selector", selector], capture_output=True,
                              text=True, timeout=300, env=dict(os.environ))
        assert done.returncode == 0, done.stderr
        assert "found the person" in done.stdout


def test_help_reads_well():
    import foresight
    for thing in (foresight.SearchSession, foresight.FollowSession, foresight.AssistSession, foresight.Map,
                  foresight.Observation, foresight.Decision, foresight.load, foresight.compile,
                  foresight.find_bench, foresight.follow_bench, foresight.assist_bench, foresight.known_bench):
        assert thing.__doc__ and len(thing.__doc__) > 40, thing
    for name in ("step", "reset"):
        assert getattr(foresight.SearchSession, name).__doc__
