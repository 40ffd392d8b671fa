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

# realtime_runner PREFIX: with REALTIME=1 sets the array `runner` to `chrt -f 50`
# (SCHED_FIFO priority 50, needs root) and `scheduling` to a sentence for the
# report; otherwise an empty runner and "normal (SCHED_OTHER)". The measured
# programs run as "${runner[@]}" PROGRAM ..., never the builds: on a shared
# machine other work then cannot take their CPU (the kernel's real-time
# throttle still leaves it 5 %). Exits 2 when chrt is refused.
realtime_runner() {
  runner=()
  scheduling="normal (SCHED_OTHER)"
  if [ "${REALTIME:-0}" = 1 ]; then
    chrt -f 50 true 2> /dev/null || { echo "$1: REALTIME=1: chrt -f 50 refused (needs root or CAP_SYS_NICE)" >&2; exit 2; }
    runner=(chrt -f 50)
    scheduling="SCHED_FIFO priority 50 (chrt -f 50): other work on the machine cannot take the measured programs' CPU"
  fi
}
