#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (RelWithDebInfo build).
set -euo pipefail
cd "$(dirname "$0")/.."
export BUILD_DIR=${BUILD_DIR:-build-asan}
export FORESIGHT_CMAKE_ARGS="-DCMAKE_BUILD_TYPE=RelWithDebInfo -DFORESIGHT_SANITIZE=ON -DFORESIGHT_BUILD_BENCHMARKS=OFF"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export FORESIGHT_LINT=${FORESIGHT_LINT:-0}  # the plain CI run formats and lints
exec bash scripts/test.sh
