#!/usr/bin/env bash
# bench/ros: what the ROS 1 side costs (BENCHMARKS.md, "ROS 1").
#  1. Frames per second ros.bag reads from a bag (bench_rosbag, Google Benchmark, 1 and 2 threads).
#  2. End-to-end latency of the live node: `homesight ros` on pipelines/real_livingroom.yaml with an
#     ros.bag source (the topics), fed by `rosbag play` of a 50-frame bag at 10 Hz (the five
#     joinMap views cycled), on 1 and 2 threads; latency = message receipt (the colour image) to
#     the frame's markers published (live.json: median, p95), plus frames dropped when behind.
# A roscore of its own on a free loopback port; everything is torn down at exit.
#   bench/ros/run.sh [BENCH_BIN_DIR (default build-bench/bin)] [--queue N (default 1)]
set -euo pipefail
cd "$(dirname "$0")/../.."
bench_bin=${1:-build-bench/bin}
shift || true
bin=${HOMESIGHT_BIN:-build/bin/homesight}
out=${HOMESIGHT_BENCH_OUT:-out/bench-ros}
rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)

echo "== ros.bag: frames read per second"
"$bench_bin/bench_rosbag" --benchmark_counters_tabular=true

bag="$out/joinMap50.bag"
"$bench_bin/bench_rosbag" --write-bag "$bag" 50
# The living-room pipeline with its source swapped for ros.bag on that bag.
python3 - "$bag" "$out/livingroom_bag.yaml" <<'PY'
import re, sys
bag, dst = sys.argv[1], sys.argv[2]
y = open("pipelines/real_livingroom.yaml").read()
y, n = re.subn(r"    type: io.rgbd\n(?:    #.*\n)*    params: .*\n",
           "    type: ros.bag\n    params: {path: '%s', color_topic: /camera/rgb/image_color, "
           "depth_topic: /camera/depth_registered/image_raw, info_topic: /camera/rgb/camera_info, "
           "world_frame: world}\n" % bag, y)
assert n == 1, "bench/ros: the io.rgbd source of pipelines/real_livingroom.yaml was not found"
open(dst, "w").write(y)
PY

port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME="$out/ros_home" ROS_LOG_DIR="$out/ros_log"
unset ROS_HOSTNAME
pids=()
cleanup() { for p in "${pids[@]}"; do kill -INT -- "-$p" 2>/dev/null || kill -INT "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
setsid roscore -p "$port" >"$out/roscore.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do rostopic list >/dev/null 2>&1 && break; sleep 0.2; done

for threads in 1 2; do
  run="$out/live-t$threads"
  "$bin" ros "$out/livingroom_bag.yaml" --out "$run" --threads "$threads" --no-cache "$@" >"$run.out" 2>"$run.log" &
  node=$!
  # rosbag play waits until homesight subscribed to every topic it publishes.
  rosbag play --quiet --wait-for-subscribers "$bag" >"$out/play-t$threads.log" 2>&1 &
  play=$!
  while kill -0 "$play" 2>/dev/null; do
    if ! kill -0 "$node" 2>/dev/null; then
      kill -INT "$play" 2>/dev/null || true
      cat "$run.log" >&2
      echo "bench/ros: homesight ros ended before the bag was played" >&2
      exit 1
    fi
    sleep 0.2
  done
  wait "$play"
  sleep 3  # the frames still in the pipeline
  kill -INT "$node"
  wait "$node" || { cat "$run.log" >&2; echo "bench/ros: homesight ros failed" >&2; exit 1; }
done

echo "== homesight ros: latency from message receipt to published markers (50 frames at 10 Hz)"
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
print("threads  received  processed  dropped  latency median ms  p95 ms  per-frame node time median ms")
for t in (1, 2):
    live = json.load(open(os.path.join(out, f"live-t{t}", "live.json")))
    timing = json.load(open(os.path.join(out, f"live-t{t}", "results.json")))["timing"]
    l = live["latency_ms"]
    print(f"{t:7d}  {live['frames_received']:8d}  {live['frames_processed']:9d}  {live['frames_dropped']:7d}  "
          f"{l['median']:17.1f}  {l['p95']:6.1f}  {timing['sample_ms']['median']:.1f}")
PY
