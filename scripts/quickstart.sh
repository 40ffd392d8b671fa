#!/usr/bin/env bash
# First command of the README: install the Debian packages (if missing),
# build foresight, compile the shipped find1 environment and render it.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
bash scripts/install-deps.sh
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >&2
cmake --build "$build_dir" -j"$(nproc)" --target foresight >&2
"$build_dir/tools/foresight" compile data/find1/scenario.yaml -o "$build_dir/find1.fsm"
"$build_dir/tools/foresight" info "$build_dir/find1.fsm"
"$build_dir/tools/foresight" render "$build_dir/find1.fsm" -o "$build_dir/find1.png"
"$build_dir/tools/foresight" render "$build_dir/find1.fsm" -o "$build_dir/find1_node23.png" --node 23
echo "open $build_dir/find1.png and $build_dir/find1_node23.png" >&2
