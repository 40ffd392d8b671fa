#!/usr/bin/env bash
# Installs the Debian 12 packages foresight builds against. Idempotent: does
# nothing (and needs no network) when every package is already installed.
set -euo pipefail

packages=(
  build-essential cmake pkg-config python3 python3-yaml python3-scipy
  libcgal-dev liboctomap-dev libompl-dev libeigen3-dev
  libboost-graph-dev libboost-program-options-dev libboost-filesystem-dev
  libcairo2-dev nlohmann-json3-dev libyaml-cpp-dev libgraphicsmagick++1-dev zlib1g-dev
  libgtest-dev libbenchmark-dev help2man
  clang-format clang-tidy git
  python3-dev python3-numpy python3-pytest pybind11-dev
  chromium chromium-driver python3-selenium firefox-esr python3-pil
  # ROS 1 (docs/ros.md): the node's build (pkg-config), roscore and roslaunch, and the test client's rospy
  ros-core libroscpp-dev libtf2-ros-dev libtf2-dev libgeometry-msgs-dev libnav-msgs-dev libvisualization-msgs-dev
  libstd-msgs-dev libstd-srvs-dev libactionlib-dev libmove-base-msgs-dev
  python3-rospy python3-roslaunch python3-rosnode python3-tf2-ros python3-actionlib python3-geometry-msgs
  python3-nav-msgs python3-std-msgs python3-std-srvs python3-rosgraph-msgs python3-move-base-msgs
  # cluster runs (docs/cluster.md)
  parallel slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
