#!/usr/bin/env bash
# bench/pipeline/ab.sh BIN_A BIN_B [ROUNDS]: is build B slower than build A on the online
# nearest-neighbour pipeline (bench/pipeline/online_knn.yaml)? Per-frame time on one thread (the
# sum of the nodes' process() times, results.json timing.sample_ms; rendering not counted) and
# the segmentation node's mean, for runs of A and B alternating A B A B ... (ROUNDS pairs,
# default 3), so a drift of the machine's speed hits both alike. Each build warms its own cache
# with the training views once; every timed run starts from a copy of it, so the timed tour
# computes every node of every frame. Figures go in BENCHMARKS.md ("End-to-end pipeline").
#   bench/pipeline/ab.sh /path/to/old/bin/homesight build/bin/homesight 3
set -euo pipefail
cd "$(dirname "$0")/../.."
[ $# -ge 2 ] || { echo "usage: bench/pipeline/ab.sh BIN_A BIN_B [ROUNDS]" >&2; exit 2; }
bins=("$1" "$2")
rounds=${3:-3}
pipeline=bench/pipeline/online_knn.yaml
out=${HOMESIGHT_BENCH_OUT:-out/bench-pipeline-ab}
rm -rf "$out"
mkdir -p "$out"
run() {  # run BIN NAME CACHE_DIR [options]
  local bin=$1 name=$2 dir=$3
  shift 3
  "$bin" run "$pipeline" --out "$out/$name" --cache "$dir" --progress off "$@" >/dev/null 2>"$out/$name.log" ||
    { cat "$out/$name.log" >&2; echo "bench/pipeline/ab.sh: run $name failed" >&2; exit 1; }
}
for k in 0 1; do run "${bins[$k]}" "warm-$k" "$out/cache-$k" --threads 2 --var frames=1; done
for ((r = 1; r <= rounds; ++r)); do
  for k in 0 1; do
    rm -rf "$out/cache-run"
    cp -r "$out/cache-$k" "$out/cache-run"
    run "${bins[$k]}" "run-$k-$r" "$out/cache-run" --threads 1
  done
done
rm -rf "$out/cache-run"
python3 - "$out" "$rounds" "${bins[0]}" "${bins[1]}" <<'PY'
import json, os, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
def figures(name):
    d = os.path.join(out, name)
    t = json.load(open(os.path.join(d, "results.json")))["timing"]["sample_ms"]
    seg = [r["mean_ms"] for r in json.load(open(os.path.join(d, "profile.json"))) if r["node"] == "segment"]
    return t["median"], (seg[0] if seg else float("nan"))
for k, label in ((0, "A"), (1, "B")):
    rows = [figures("run-%d-%d" % (k, r)) for r in range(1, rounds + 1)]
    print("%s %s: per frame median %s ms (median of runs %.2f); segment mean %s ms" % (
        label, sys.argv[3 + k], " / ".join("%.2f" % a for a, _ in rows),
        statistics.median(a for a, _ in rows), " / ".join("%.2f" % b for _, b in rows)))
PY
