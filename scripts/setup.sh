#!/usr/bin/env bash
# Installs what the build needs (Debian 12 packages) when it is missing, then configures and
# builds into build/. Idempotent: on a built tree it only checks and runs a no-op ninja.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake ninja-build pkg-config ccache
  libpcl-dev libopencv-dev libyaml-cpp-dev libboost-dev libboost-filesystem-dev libflann-dev
  doctest-dev libeigen3-dev libbenchmark-dev nlohmann-json3-dev
  chromium  # headless, for tests/framework/test_report_browser.cpp (skipped without it)
  # ROS 1 (plugins/ros: ros.bag, `homesight bag`, `homesight ros`; tests/plugins/ros skip without it)
  ros-core-dev librosbag-dev libsensor-msgs-dev libvisualization-msgs-dev libnav-msgs-dev
  libtf2-msgs-dev libtf2-dev libtf2-ros-dev libpcl-conversions-dev python3-rosbag python3-roslaunch)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# ccache with base_dir = this checkout: a fresh clone elsewhere reuses what earlier builds compiled.
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1  # -g builds: the checkout path stays out of the hash
build_dir=${HOMESIGHT_BUILD_DIR:-build}
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
    -DHOMESIGHT_BUILD_BENCH=OFF ${HOMESIGHT_CMAKE_ARGS:-} >"$build_dir.configure.log" 2>&1 ||
    { cat "$build_dir.configure.log" >&2; exit 1; }
  rm -f "$build_dir.configure.log"
fi
log=$(mktemp)
if ! ninja -C "$build_dir" ${HOMESIGHT_NINJA_ARGS:-} >"$log" 2>&1; then
  grep -vE '^\[[0-9]+/[0-9]+\] ' "$log" >&2 || true
  rm -f "$log"
  echo "setup: build failed" >&2
  exit 1
fi
grep -E 'warning:' "$log" >&2 || true
rm -f "$log"
