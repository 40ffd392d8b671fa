#!/usr/bin/env bash
# Second command of the README (and what CI runs): install the Debian
# packages if missing, check the formatting, build everything with warnings
# as errors, lint runtime/ and planning/, and run the whole test suite with
# ctest. FORESIGHT_CMAKE_ARGS adds CMake options; FORESIGHT_LINT=0 skips the
# format check and the linter (scripts/sanitize.sh does).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
bash scripts/install-deps.sh
lint=${FORESIGHT_LINT:-1}
if [ "$lint" != 0 ]; then bash scripts/check-format.sh; fi
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DFORESIGHT_WERROR=ON ${FORESIGHT_CMAKE_ARGS:-} >&2
cmake --build "$build_dir" -j"$(nproc)"
if [ "$lint" != 0 ]; then BUILD_DIR="$build_dir" bash scripts/lint.sh; fi
# The count, so a clone that silently runs fewer tests shows it (the real-map
# tests need nothing outside the repository: data/maps).
tests=$(ctest --test-dir "$build_dir" -N | sed -n 's/^Total Tests: //p')
echo "test.sh: running $tests tests" >&2
ctest --test-dir "$build_dir" -j"$(nproc)" --output-on-failure --timeout 900
echo "test.sh: $tests tests passed" >&2
