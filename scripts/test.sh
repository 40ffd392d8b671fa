#!/usr/bin/env bash
# Second command of the README (and what CI runs): install the Debian
# packages if missing, build everything, run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
bash scripts/install-deps.sh
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release ${FORESIGHT_CMAKE_ARGS:-} >&2
cmake --build "$build_dir" -j"$(nproc)"
ctest --test-dir "$build_dir" -j"$(nproc)" --output-on-failure --timeout 900
