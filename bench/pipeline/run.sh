#!/usr/bin/env bash
# bench/pipeline: per-frame time of the online nearest-neighbour pipeline (bench/pipeline/
# online_knn.yaml: segmentation, three features, three searches, majority, multi-view by sector)
# on simulated online frames, with the fast nodes and with segmentation.pcl_stock + exact-scan
# search, in the same invocation; then the fast pipeline's throughput on 2 threads against 1.
# Per-frame time = the sum of the nodes' process() times for the frame (results.json
# timing.sample_ms; the simulator's rendering is not counted). Throughput = frames per second of
# the whole run phase, rendering included. Figures go in BENCHMARKS.md ("End-to-end pipeline").
#   bench/pipeline/run.sh [extra homesight run options, e.g. --var per_angle=12]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=build/bin/homesight
out=${HOMESIGHT_BENCH_OUT:-out/bench-pipeline}
cache="$out/cache"
rm -rf "$out"
mkdir -p "$out"
run() {
  local name=$1
  shift
  "$bin" run bench/pipeline/online_knn.yaml --out "$out/$name" --cache "$cache" "$@" >/dev/null 2>"$out/$name.log" ||
    { cat "$out/$name.log" >&2; echo "bench/pipeline: run $name failed" >&2; exit 1; }
}
stock=(--var segmenter=segmentation.pcl_stock --var search=scan)
# Two threads first: they fit the classifiers (cached), so the one-thread runs only time the tour.
run fast-t2 --threads 2 "$@"
run stock-t2 --threads 2 "${stock[@]}" "$@"
run fast-t1 --threads 1 "$@"
run stock-t1 --threads 1 "${stock[@]}" "$@"
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
t = {n: json.load(open(os.path.join(out, n, "results.json")))["timing"] for n in ("fast-t1", "stock-t1", "fast-t2", "stock-t2")}
def node_means(n):
    return {r["node"]: r["mean_ms"] for r in json.load(open(os.path.join(out, n, "profile.json"))) if not r.get("source")}
f, s = t["fast-t1"]["sample_ms"], t["stock-t1"]["sample_ms"]
failed = {n: len(json.load(open(os.path.join(out, n, "errors.json")))) for n in ("fast-t1", "stock-t1")}
print(f"failed samples: fast {failed['fast-t1']}, stock {failed['stock-t1']}")
print(f"per frame, one thread (median / p95 ms): fast {f['median']:.2f} / {f['p95']:.2f}, "
      f"stock {s['median']:.2f} / {s['p95']:.2f}")
print(f"speed-up stock / fast (median): {s['median'] / f['median']:.1f}x")
print(f"throughput fast: 1 thread {t['fast-t1']['samples_per_s']:.2f} frames/s, 2 threads {t['fast-t2']['samples_per_s']:.2f} "
      f"frames/s = {t['fast-t2']['samples_per_s'] / t['fast-t1']['samples_per_s']:.2f}x")
for name in ("fast-t1", "stock-t1"):
    m = node_means(name)
    print(f"{name} mean ms per call: " + ", ".join(f"{k} {v:.2f}" for k, v in m.items()))
PY
