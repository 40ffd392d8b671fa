#!/usr/bin/env bash
# Fuzzes every file reader with libFuzzer (fuzz/README.md) and writes
# docs/reliability.md from the logs.
#
#   bash scripts/fuzz.sh                      # every target, 1,000,000 executions each
#   FUZZ_TARGETS="artifact q_table" FUZZ_RUNS=100000 bash scripts/fuzz.sh
#   FUZZ_TARGETS=assist_episode bash scripts/fuzz.sh   # one new target; the report keeps the others' last runs
#
# Steps: installs clang and its sanitizer/libFuzzer runtime if missing (as
# scripts/install-deps.sh installs packages; CI does not need them); configures
# BUILD_DIR (default build-fuzz) with clang, -DFORESIGHT_FUZZ=ON and every
# library compiled with -fsanitize=fuzzer-no-link,address,undefined; builds
# the targets (-j1, FUZZ_BUILD_JOBS to change); then per target, one after the
# other, one worker each:
#   <target>_fuzz -fork=1 -ignore_crashes=1 -runs=$FUZZ_RUNS -rss_limit_mb=2048
#                 -timeout=10 -report_slow_units=1 -max_len=<per target> -dict=...
#                 <fresh corpus> <seed folders>
# (-fork=1: one child process at a time that libFuzzer restarts after a crash,
# timeout or out-of-memory, so a finding does not end the run before
# FUZZ_RUNS executions; every finding is saved in the target's artifacts/).
# Afterwards every artifact is replayed with <target>_fuzz_replay (same
# sanitizers) to get its report, and the whole final corpus is replayed with
# --time: the slowest input's wall time is that replay's, one run per input.
# The report covers every target with a summary in BUILD_DIR/fuzz-run (the
# targets run now and the last run of the others, taken from the committed
# docs/reliability.md in a fresh build folder; each row names the commit and
# the date of its run). It goes to FUZZ_REPORT, default docs/reliability.md
# when every target has a run of at least 1,000,000 executions, else
# BUILD_DIR/reliability.md.
# Progress goes to stderr.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build_dir=${BUILD_DIR:-build-fuzz}
runs=${FUZZ_RUNS:-1000000}
build_jobs=${FUZZ_BUILD_JOBS:-1}
log() { echo "fuzz: $*" >&2; }

# ---------------------------------------------------------------- packages
packages=(clang libclang-rt-dev)  # clang++ and libFuzzer / ASan / UBSan runtimes
bash scripts/install-deps.sh
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# ---------------------------------------------------------------- build
sanitize="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
log "configuring $build_dir (clang, RelWithDebInfo, $sanitize)"
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFORESIGHT_FUZZ=ON \
  -DFORESIGHT_BUILD_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS=$sanitize" >&2
list="$build_dir/fuzz_targets.txt"  # "<name> <max_len> <seed folders...>" per line (fuzz/CMakeLists.txt)
all_targets=$(awk '{print $1}' "$list" | tr '\n' ' ')
targets=${FUZZ_TARGETS:-$all_targets}
binaries=()
for t in $targets; do
  grep -q "^$t " "$list" || { log "unknown target '$t' (targets: $all_targets)"; exit 2; }
  binaries+=("${t}_fuzz" "${t}_fuzz_replay")
done
log "building ${binaries[*]} (-j$build_jobs)"
cmake --build "$build_dir" -j"$build_jobs" --target "${binaries[@]}" >&2

# ---------------------------------------------------------------- fuzz
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:allocator_may_return_null=0:max_allocation_size_mb=2048}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/scripts/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
out="$(cd "$build_dir" && pwd)/fuzz-run"
mkdir -p "$out"
# The targets that read a path write each input to a scratch folder under
# TMPDIR: on tmpfs when there is one (on ext4, rewriting a truncated file
# forces a disk flush per input, which made them 20 times slower).
scratch_root="$out"
if [ -d /dev/shm ] && [ -w /dev/shm ]; then scratch_root=$(mktemp -d /dev/shm/foresight-fuzz.XXXXXX); fi
cleanup() { [ "$scratch_root" = "$out" ] || rm -rf "$scratch_root"; }
trap cleanup EXIT
n_targets=$(echo $targets | wc -w)
# The commit the targets were built from ("-dirty": with uncommitted changes).
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git status --porcelain --untracked-files=no 2>/dev/null)" ]; then commit="$commit-dirty"; fi
i=0
for t in $targets; do
  i=$((i + 1))
  read -r _ max_len seeds < <(grep "^$t " "$list")
  dir="$out/$t"
  scratch="$scratch_root/$t.scratch"
  rm -rf "$dir"
  mkdir -p "$dir/corpus" "$dir/artifacts" "$dir/replays" "$scratch"
  dict=()
  if [ -f "fuzz/dict/$t.dict" ]; then dict=("-dict=$root/fuzz/dict/$t.dict"); fi
  fuzzer="$out/../fuzz/${t}_fuzz"
  replay="$out/../fuzz/${t}_fuzz_replay"
  log "[$i/$n_targets] $t: $runs executions, max_len $max_len, seeds: $seeds"
  start=$(date +%s)
  # shellcheck disable=SC2086  # $seeds is a list of folders
  TMPDIR="$scratch" "$fuzzer" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -runs="$runs" -rss_limit_mb=2048 -timeout=10 -report_slow_units=1 -max_len="$max_len" "${dict[@]}" \
    -artifact_prefix="$dir/artifacts/" "$dir/corpus" $seeds > "$dir/fuzz.log" 2>&1 &
  pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    sleep 30 &
    wait $! || true
    status=$(grep -a '^#[0-9]' "$dir/fuzz.log" | tail -n 1 || true)
    [ -n "$status" ] && log "[$i/$n_targets] $t: $status"
  done
  rc=0
  wait "$pid" || rc=$?
  seconds=$(($(date +%s) - start))
  executions=$(grep -a -o 'fuzzed for [0-9]* iterations' "$dir/fuzz.log" | tail -n 1 | awk '{print $3}')
  if [ -z "$executions" ]; then
    executions=$(grep -a -o '^#[0-9]*' "$dir/fuzz.log" | tail -n 1 | tr -d '#')
  fi
  cov=$(grep -a '^#[0-9]' "$dir/fuzz.log" | tail -n 1 | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
  log "[$i/$n_targets] $t: ${executions:-?} executions in ${seconds}s (libFuzzer exit $rc)"

  # Replay every finding for its report and a one-line signature.
  : > "$dir/findings.tsv"
  for a in "$dir"/artifacts/*; do
    [ -f "$a" ] || continue
    name=$(basename "$a")
    kind=${name%%-*}
    [ "$kind" = slow ] && kind=slow-unit
    replay_log="$dir/replays/$name.log"
    if [ "$kind" = slow-unit ]; then
      us=$( (TMPDIR="$scratch" timeout 60 "$replay" --time "$a" 2> /dev/null || true) | awk '/^slowest /{print $2}')
      sig="slow: ${us:-?} us in one replay"
      printf '%s\t%s\t%s\n' "$kind" "$a" "$sig" >> "$dir/findings.tsv"
      continue
    fi
    (TMPDIR="$scratch" timeout 60 "$replay" "$a") > "$replay_log" 2>&1 && rrc=0 || rrc=$?
    # First line of the report, then the first stack frame in the project's
    # own code (not the harness): "problem @ file:line".
    sig=$(grep -a -m1 -E 'runtime error:|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|uncaught exception|fuzz finding:|^SUMMARY: ' "$replay_log" || true)
    [ -z "$sig" ] && [ "$rrc" -eq 124 ] && sig="replay timed out (60 s)"
    [ -z "$sig" ] && [ "$rrc" -eq 0 ] && sig="does not reproduce in replay"
    [ -z "$sig" ] && sig="replay exit code $rrc"
    frame=$(grep -a -E '^ *#[0-9]+ ' "$replay_log" | grep -a -E " $root/(runtime|preprocess|planning|tools)/" | head -n 1 |
      sed -E "s|.* in (.*) $root/([^ ]*).*|\\2|" || true)
    sig=$(echo "$sig" | sed -E 's/==[0-9]+==//; s/0x[0-9a-f]+/0x.../g; s/replay: [^:]*: //; s|'"$root"'/||g; s/ \(0x\.\.\. after adjustments[^)]*\)//; s/ \(thread T[0-9]+\)//; s/[[:space:]]+/ /g; s/^ //' | cut -c1-200)
    [ -n "$frame" ] && sig="$sig @ $frame"
    printf '%s\t%s\t%s\n' "$kind" "$a" "$sig" >> "$dir/findings.tsv"
  done
  n_findings=$(grep -c -v '^slow-unit' "$dir/findings.tsv" || true)
  log "[$i/$n_targets] $t: $n_findings finding(s) in $dir/artifacts"

  # The slowest input: the final corpus, the seeds and every slow unit, one run each.
  slow_units=()
  for a in "$dir"/artifacts/slow-unit-*; do [ -f "$a" ] && slow_units+=("$a"); done
  # shellcheck disable=SC2086
  TMPDIR="$scratch" timeout 1800 "$replay" --time "$dir/corpus" $seeds "${slow_units[@]}" \
    > "$dir/timing.log" 2> "$dir/timing.err" || log "[$i/$n_targets] $t: timing replay failed (see $dir/timing.err)"
  slowest=$(grep -a '^slowest ' "$dir/timing.log" | tail -n 1 || true)
  inputs=$(grep -a '^inputs ' "$dir/timing.log" | awk '{print $2}' | tail -n 1)
  rm -rf "$scratch"
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$t" "${executions:-0}" "$seconds" "${cov:-?}" "$n_findings" \
    "${inputs:-0}" "$(echo "$slowest" | awk '{print $2}')" "$(echo "$slowest" | cut -d' ' -f3-)" "$commit" \
    "$(date -u +%Y-%m-%d)" > "$dir/summary.tsv"
  log "[$i/$n_targets] $t: slowest input $(echo "$slowest" | awk '{printf "%.1f ms", $2 / 1000}') of ${inputs:-0}"
done

# ---------------------------------------------------------------- report
# Every target with a summary: the ones run now and the last run of the others.
# A target never run in this build folder (a fresh clone) takes its last run
# from the committed docs/reliability.md, which these summaries generated, as
# long as that run had no finding (a finding's details live only in the logs).
for t in $all_targets; do
  [ -f "$out/$t/summary.tsv" ] && continue
  row=$(grep -E "^\| $t \|" "$root/docs/reliability.md" 2>/dev/null || true)
  [ -n "$row" ] || continue
  python3 - "$out/$t" "$row" <<'PY' || log "$t: could not take its last run from docs/reliability.md"
import os, sys
d, row = sys.argv[1], sys.argv[2]
c = [x.strip() for x in row.strip().strip("|").split("|")]
name, execs, secs, cov, n_find, _distinct, inputs, slow, slow_file, commit, day = c[:11]
if int(n_find) != 0:
    sys.exit(1)
ms = slow.replace(" ms", "")
slow_us = str(int(round(float(ms) * 1000))) if ms.replace(".", "").isdigit() else "-1"
os.makedirs(d, exist_ok=True)
with open(os.path.join(d, "summary.tsv"), "w") as f:
    f.write("\t".join([name, execs.replace(",", ""), secs, cov, n_find, inputs, slow_us, slow_file.strip("`"),
                       commit, day]) + "\n")
open(os.path.join(d, "findings.tsv"), "w").close()
PY
done
reported=""
full=1
for t in $all_targets; do
  if [ -f "$out/$t/summary.tsv" ]; then
    reported="$reported $t"
    executions=$(cut -f2 "$out/$t/summary.tsv")
    [ "${executions:-0}" -ge 1000000 ] || full=0
  else
    full=0
  fi
done
if [ "$full" -eq 1 ]; then report=${FUZZ_REPORT:-docs/reliability.md}; else report=${FUZZ_REPORT:-$build_dir/reliability.md}; fi
targets=$reported
python3 - "$root" "$out" "$runs" "$report" $targets <<'PY'
import datetime, os, subprocess, sys

root, out_dir, runs, report = sys.argv[1:5]
targets = sys.argv[5:]

def rel(p):
    return os.path.relpath(os.path.join(root, p) if not os.path.isabs(p) else p, root)

def first_line(cmd):
    try:
        return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout.splitlines()[0]
    except Exception:
        return "?"

rows, findings = [], []
for t in targets:
    with open(os.path.join(out_dir, t, "summary.tsv")) as f:
        name, execs, secs, cov, n_find, inputs, slow_us, slow_path, commit, day = (
            f.read().rstrip("\n").split("\t") + [""] * 10)[:10]
    sigs = {}
    with open(os.path.join(out_dir, t, "findings.tsv")) as f:
        for line in f:
            kind, path, sig = line.rstrip("\n").split("\t", 2)
            if kind == "slow-unit":
                continue
            sigs.setdefault(sig, []).append((kind, rel(path)))
    findings.append((t, sigs))
    slow = "%.1f ms" % (int(slow_us) / 1000.0) if slow_us.strip().lstrip("-").isdigit() and int(slow_us) >= 0 else "?"
    rows.append((t, int(execs or 0), int(secs or 0), cov, int(n_find or 0), len(sigs), inputs, slow,
                 os.path.basename(slow_path.strip()), commit or "?", day or "?"))

fixtures = []
base = os.path.join(root, "tests", "fixtures", "fuzz")
for t in targets:
    for state in ("crash", "open"):
        d = os.path.join(base, t, state)
        if os.path.isdir(d):
            for f in sorted(os.listdir(d)):
                fixtures.append((t, state, os.path.relpath(os.path.join(d, f), root)))

L = []
L.append("# Reliability: fuzzing the file readers")
L.append("")
L.append("Generated by `bash scripts/fuzz.sh` from its logs (%s); do not edit by hand." % rel(out_dir))
L.append("Every reader of a user's file is a libFuzzer target (`fuzz/`, one `<reader>_fuzz.cpp` each;")
L.append("[fuzz/README.md](../fuzz/README.md) says what each target feeds the reader). A target")
L.append("catches exactly the reader's documented bad-input exception; anything else (another")
L.append("exception, a crash, an AddressSanitizer or UndefinedBehaviorSanitizer report, a hang")
L.append("over 10 s, an allocation over 2048 MB) is a finding.")
L.append("")
L.append("- report: %s UTC, %s, %s; each row is the last run of its target, built from the commit" %
         (datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), first_line(["clang++", "--version"]),
          first_line(["uname", "-m"])))
L.append("  and on the day it names")
L.append("- per target: `-fork=1 -ignore_crashes=1 -runs=%s -rss_limit_mb=2048 -timeout=10 -report_slow_units=1`," % runs)
L.append("  one worker, libraries built with `-fsanitize=fuzzer-no-link,address,undefined`, seeds from")
L.append("  `tests/fixtures` (the target's `tests/fixtures/fuzz/<target>/seed` and folders named in `fuzz/CMakeLists.txt`)")
L.append("- *findings*: the crash, leak, timeout and out-of-memory inputs libFuzzer saved, each replayed with")
L.append("  `<target>_fuzz_replay` for its report; *distinct*: different first report line or first stack")
L.append("  frame in the project's code (the line after `@` below)")
L.append("- *slowest input*: wall time of one run of the slowest input when the final corpus, the seeds")
L.append("  and any slow unit are replayed once each by `<target>_fuzz_replay --time` (the same")
L.append("  sanitizer build, so several times slower than a release build)")
L.append("")
L.append("| target | executions | time (s) | coverage (edges) | findings | distinct | corpus + seeds | slowest input | slowest file | commit | day |")
L.append("|---|---:|---:|---:|---:|---:|---:|---:|---|---|---|")
for t, execs, secs, cov, n_find, n_dist, inputs, slow, slow_file, commit, day in rows:
    L.append("| %s | %s | %d | %s | %d | %d | %s | %s | `%s` | %s | %s |" % (
        t, format(execs, ","), secs, cov, n_find, n_dist, inputs, slow, slow_file, commit, day))
L.append("")
L.append("## Findings of this run")
L.append("")
any_finding = False
for t, sigs in findings:
    for sig, items in sorted(sigs.items()):
        any_finding = True
        kinds = sorted(set(k for k, _ in items))
        L.append("- **%s** (%d input(s), %s): `%s`" % (t, len(items), "/".join(kinds), sig.replace("`", "'")))
        for kind, path in items[:3]:
            L.append("  - `%s`" % path)
        if len(items) > 3:
            L.append("  - ... %d more in `%s`" % (len(items) - 3, os.path.dirname(items[0][1])))
if not any_finding:
    L.append("None: no crash, sanitizer report, uncaught exception, timeout or out-of-memory in any target.")
L.append("")
L.append("## Regression fixtures")
L.append("")
L.append("Inputs that crashed a reader once are kept under `tests/fixtures/fuzz/<target>/`:")
L.append("`crash/` (fixed; replayed by ctest's `fuzz_<target>_replay` in every build) and `open/`")
L.append("(not fixed yet; `fuzz_<target>_open_<file>`, disabled in a regular build and expected to")
L.append("fail in the fuzz build until the reader is fixed and the file moves to `crash/`).")
L.append("")
if fixtures:
    L.append("| target | state | fixture |")
    L.append("|---|---|---|")
    for t, state, path in fixtures:
        L.append("| %s | %s | `%s` |" % (t, "fixed" if state == "crash" else "open", path))
else:
    L.append("None.")
L.append("")
os.makedirs(os.path.dirname(os.path.join(root, report)) or ".", exist_ok=True)
with open(os.path.join(root, report), "w") as f:
    f.write("\n".join(L))
print(report)
PY
log "wrote $report"
