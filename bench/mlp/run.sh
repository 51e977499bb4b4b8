#!/usr/bin/env bash
# bench/mlp: wall time of the §5.6 protocol's training (classifiers.mlp, 2 folds × 2 inits) on the
# full-scale offline training set of pipelines/thesis/network.yaml, all four features. Figures go
# in BENCHMARKS.md ("Classifiers").
# Rendering and describing the 11,232 training frames takes long, so the training rows are
# captured once: a run of bench/mlp/features.yaml (network.yaml's sources and feature nodes, one
# classifiers.mlp with `export`) writes them to out/bench-mlp/training_set.bin, and the offline
# test's labelled views to training_set.bin.test. Later runs reuse the capture (--recapture
# makes it again, e.g. after a feature changed). Then build-bench/bin/bench_mlp trains on it.
#   bench/mlp/run.sh [--recapture] [--threads N]
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${HOMESIGHT_BENCH_OUT:-out/bench-mlp}
threads=2
recapture=0
while [ $# -gt 0 ]; do
  case "$1" in
    --recapture) recapture=1; shift ;;
    --threads) threads=$2; shift 2 ;;
    *) echo "bench/mlp/run.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
set_file="$out/training_set.bin"
if [ "$recapture" = 1 ] || [ ! -s "$set_file" ] || [ ! -s "$set_file.test" ]; then
  [ -x build/bin/homesight ] || { echo "bench/mlp: build first (scripts/setup.sh)" >&2; exit 2; }
  rm -rf "$out/capture"
  mkdir -p "$out"
  echo "bench/mlp: capturing the full-scale training features (long: renders the training set)" >&2
  build/bin/homesight run bench/mlp/features.yaml --var scale=full --var objects=52 --var per_angle=36 \
      --var test_per_angle=10 --var sift_descriptors=200000 --var export="$PWD/$set_file" \
      --threads "$threads" --no-cache --out "$out/capture" >"$out/capture.log" 2>&1 ||
    { tail -20 "$out/capture.log" >&2; echo "bench/mlp: capture failed" >&2; exit 1; }
fi
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
if [ ! -f build-bench/build.ninja ]; then
  cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
fi
ninja -C build-bench bench_mlp >/dev/null
HOMESIGHT_BENCH_MLP_SET="$set_file" HOMESIGHT_BENCH_THREADS="$threads" build-bench/bin/bench_mlp \
    --benchmark_counters_tabular=true
