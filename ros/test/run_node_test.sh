#!/usr/bin/env bash
# One integration test of foresight_node (ctest ros.search, ros.follow,
# ros.parameters): a real roscore on 127.0.0.1 at a free port (ROS_HOME and
# ROS_LOG_DIR in a temporary folder), the node started by roslaunch from
# ros/launch/MODE.launch on data/find1 (compiled here with the built CLI) on
# simulated time, and the client ros/test/robot_client.py playing the robot,
# the person and the clock at 15x real time; ros.parameters starts the node
# with bad parameters, each of which must give one fatal line and exit code
# 2. Every process it started is stopped by process id (each one's process
# group), also when the test fails or is interrupted.
# Exit 77 (ctest: skipped) only when roscore, roslaunch, the Python ROS
# modules or the node are missing.
#
# usage: run_node_test.sh search|follow|parameters BUILD_DIR SOURCE_DIR [client options...]
set -uo pipefail
mode="$1" build="$2" src="$3"
shift 3
name="ros.$mode"
skip() { echo "$name: skipped: $*"; exit 77; }
command -v roscore > /dev/null || skip "roscore not found (Debian's ros-core; scripts/install-deps.sh)"
command -v roslaunch > /dev/null || skip "roslaunch not found (python3-roslaunch; scripts/install-deps.sh)"
python=/usr/bin/python3
"$python" -c "import rospy, rosnode, tf2_ros, actionlib, yaml, geometry_msgs.msg, nav_msgs.msg, std_srvs.srv, \
rosgraph_msgs.msg, move_base_msgs.msg" 2> /dev/null ||
  skip "the Python ROS modules are missing (python3-rospy, python3-tf2-ros, ...; scripts/install-deps.sh)"
package="$build/ros/package"
[ -x "$package/foresight/foresight_node" ] || skip "foresight_node was not built (roscpp not found at configure time)"

tmp="$(mktemp -d "${TMPDIR:-/tmp}/foresight-$name.XXXXXX")"
pids=()
stop_all() {
  local p alive i
  for p in "${pids[@]}"; do kill -TERM -- "-$p" 2> /dev/null || kill -TERM "$p" 2> /dev/null; done
  for i in $(seq 50); do
    alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2> /dev/null && alive=1; done
    [ "$alive" = 0 ] && break
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL -- "-$p" 2> /dev/null || kill -KILL "$p" 2> /dev/null; done
  pids=()
}
finish() {
  local rc=$?
  stop_all
  if [ "$rc" != 0 ]; then
    for f in "$tmp"/*.log; do [ -f "$f" ] && { echo "---- $(basename "$f") (last lines)"; tail -n 25 "$f"; }; done
  fi
  rm -rf "$tmp"
  exit "$rc"
}
trap finish EXIT
trap 'exit 130' INT TERM

port="$("$python" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_IP=127.0.0.1 ROS_HOME="$tmp/home" ROS_LOG_DIR="$tmp/log"
export ROS_PACKAGE_PATH="$package" PYTHONDONTWRITEBYTECODE=1
echo "$name: roscore on port $port, logs in $tmp" >&2
setsid roscore -p "$port" > "$tmp/roscore.log" 2>&1 &
pids+=($!)
# The master's and rosout's own process ids too (roslaunch starts them in sessions of their own).
node_pids() {
  "$python" - "$@" << 'PY'
import sys, xmlrpc.client, rosgraph, rosnode
master = rosgraph.Master("/run_node_test")
pids = [master.getPid()]
for node in sys.argv[1:]:
    pids.append(xmlrpc.client.ServerProxy(rosnode.get_api_uri(master, node)).getPid("/run_node_test")[2])
print(" ".join(str(p) for p in pids))
PY
}
for i in $(seq 200); do
  "$python" -c "import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)" 2> /dev/null && break
  sleep 0.1
done
"$python" -c "import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)" || {
  echo "$name: roscore did not come up in 20 s"
  exit 1
}

"$build/tools/foresight" compile "$src/data/find1/scenario.yaml" -o "$tmp/find1.fsm" -q || exit 1

if [ "$mode" = parameters ]; then
  # Bad parameters at start: one fatal line naming the parameter, exit code 2.
  for i in $(seq 300); do
    more="$(node_pids /rosout 2> /dev/null)" && break
    sleep 0.1
  done
  read -r -a extra <<< "${more:-}"
  pids+=("${extra[@]}")
  echo "not a compiled map" > "$tmp/corrupt.fsm"
  node="$package/foresight/foresight_node"
  failed=0 case=0
  expect_fatal() { # expected-text node-arguments...
    local want="$1" rc
    shift
    case=$((case + 1)) # a name of its own: private parameters stay on the master
    timeout 30 "$node" __name:=foresight_bad_$case "$@" > "$tmp/bad.out" 2>&1
    rc=$?
    if [ "$rc" = 2 ] && grep -q "FATAL.*$want" "$tmp/bad.out" && [ "$(grep -c FATAL "$tmp/bad.out")" = 1 ]; then
      echo "$name: exit 2: $(grep FATAL "$tmp/bad.out" | head -n 1)"
    else
      echo "$name: FAIL: $* gave exit code $rc, expected 2 and one fatal line with '$want':"
      cat "$tmp/bad.out"
      failed=1
    fi
  }
  expect_fatal "~artifact: required" _mode:=search
  expect_fatal "~artifact: .*missing.fsm" _artifact:="$tmp/missing.fsm"
  expect_fatal "~artifact: .*corrupt.fsm" _artifact:="$tmp/corrupt.fsm"
  expect_fatal "~mode: 'walk' is not search, follow or assist" _artifact:="$tmp/find1.fsm" _mode:=walk
  expect_fatal "~rate_hz: .* must be > 0" _artifact:="$tmp/find1.fsm" _rate_hz:=0.0
  expect_fatal "~policy: required for mode assist" _artifact:="$tmp/find1.fsm" _mode:=assist
  [ "$failed" = 0 ] && echo "$name: PASS"
  exit "$failed"
fi
launch_args=(artifact:="$tmp/find1.fsm" use_sim_time:=true)
client_args=()
if [ "$mode" = search ]; then
  launch_args+=(max_duration_s:=600 rotate_with_cmd_vel:=true use_move_base:=true)
  client_args+=(--max-duration-s 600 --fake-move-base)
else
  launch_args+=(lost_after_s:=10 standoff_m:=1.0)
  client_args+=(--lost-after-s 10 --standoff-m 1.0)
fi
setsid roslaunch --wait foresight "$mode.launch" "${launch_args[@]}" > "$tmp/roslaunch.log" 2>&1 &
pids+=($!)
for i in $(seq 300); do
  more="$(node_pids /rosout /foresight 2> /dev/null)" && break
  sleep 0.1
done
[ -n "${more:-}" ] || { echo "$name: the node did not register in 30 s"; exit 1; }
read -r -a extra <<< "$more"
pids+=("${extra[@]}")

# In the background, so a TERM to this script runs the traps at once (bash waits for a
# foreground child before it handles a signal).
: > "$tmp/client.log" # there before tail opens it
setsid timeout --kill-after=10 600 "$python" "$src/ros/test/robot_client.py" "$mode" \
  --scenario "$src/data/find1/scenario.yaml" --rviz "$src/ros/rviz/foresight.rviz" "${client_args[@]}" "$@" \
  2> "$tmp/client.log" &
client=$!
pids+=("$client")
tail -n +1 -f "$tmp/client.log" --pid "$client" >&2 &
pids+=($!)
wait "$client"
