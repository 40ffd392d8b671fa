# Shared by the reproduce scripts (sourced, not run).

# The Python the scripts run: Debian's, which has python3-yaml and
# python3-scipy (scripts/install-deps.sh). A python3 earlier on PATH (pyenv, a
# virtualenv) may lack them; PYTHON=... picks another interpreter.
PYTHON="${PYTHON:-/usr/bin/python3}"

# foresight_binary BUILD_DIR ROOT LOG_PREFIX: prints the path of the
# foresight binary, configuring (Release) and building it first when missing.
foresight_binary() {
  local build_dir="$1" root="$2" prefix="$3"
  local binary="$build_dir/tools/foresight"
  if [ ! -x "$binary" ]; then
    if [ ! -f "$build_dir/CMakeCache.txt" ]; then
      echo "$prefix: configuring $build_dir (Release)" >&2
      cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >&2
    fi
    echo "$prefix: building foresight in $build_dir" >&2
    cmake --build "$build_dir" -j"$(nproc)" --target foresight >&2
  fi
  echo "$binary"
}
