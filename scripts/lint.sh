#!/usr/bin/env bash
# clang-tidy (Debian's clang-tidy 14, the root .clang-tidy) over the sources
# of runtime/ and planning/ and the project headers they include. Needs a
# configured build (compile_commands.json): BUILD_DIR, default build. Any
# warning fails (WarningsAsErrors: '*'). CI runs it (scripts/test.sh).
# (GCC-only -W flags in the compile commands are not clang-tidy findings.)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
clang_tidy=${CLANG_TIDY:-clang-tidy}
jobs=${JOBS:-$(nproc)}
command -v "$clang_tidy" > /dev/null || { echo "lint: $clang_tidy not found (scripts/install-deps.sh)" >&2; exit 2; }
[ -f "$build_dir/compile_commands.json" ] || { echo "lint: no $build_dir/compile_commands.json (configure first)" >&2; exit 2; }
mapfile -t files < <(git ls-files 'runtime/src/*.cpp' 'planning/*.cpp')
echo "lint: clang-tidy over ${#files[@]} files, $jobs at a time" >&2
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
printf '%s\0' "${files[@]}" | xargs -0 -P "$jobs" -n 1 "$clang_tidy" -p "$build_dir" --quiet --extra-arg=-Wno-unknown-warning-option > "$log" 2>&1 || status=$?
warnings=$(grep -c 'warning:\|error:' "$log" || true)
if [ "$status" -ne 0 ] || [ "$warnings" -ne 0 ]; then
  grep -A3 'warning:\|error:' "$log" >&2 || cat "$log" >&2
  echo "lint: $warnings findings" >&2
  exit 1
fi
echo "lint: no findings in ${#files[@]} files" >&2
