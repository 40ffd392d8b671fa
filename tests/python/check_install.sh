#!/usr/bin/env bash
# `cmake --install` puts the foresight package where the system's python3
# finds it: installs the build into a temporary prefix, then imports the
# package from that prefix's own site-packages folders (as Debian's python3
# lays them out for /usr or /usr/local) and runs one session step.
# usage: check_install.sh BUILD_DIR PYTHON MAP_YAML
set -euo pipefail
build_dir="$1" python="$2" scenario="$3"
prefix="$(mktemp -d)"
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build_dir" --prefix "$prefix" > /dev/null
env -u PYTHONPATH "$python" - "$prefix" "$scenario" <<'PY'
import os, site, sys, tempfile
prefix, scenario = sys.argv[1], sys.argv[2]
sys.path[:0] = site.getsitepackages([prefix])
import foresight
assert foresight.__file__.startswith(prefix), foresight.__file__
with tempfile.TemporaryDirectory() as tmp:
    m = foresight.compile(scenario, os.path.join(tmp, "map.fsm"))
    d = foresight.SearchSession(m).step(foresight.Observation(pose=(*m.nodes[0], 0.0)))
    assert d.kind in ("move", "observe", "wait")
print("installed:", os.path.dirname(foresight.__file__))
PY
