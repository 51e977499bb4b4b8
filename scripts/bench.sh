#!/usr/bin/env bash
# Builds the benchmarks (bench/, Google Benchmark) into build-bench/ and runs them; figures go
# in BENCHMARKS.md. `scripts/bench.sh bench_framework` runs one.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1  # -g builds: the checkout path stays out of the hash
if [ ! -f build-bench/build.ninja ]; then
  cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
    >/dev/null
fi
targets=$(for f in bench/bench_*.cpp; do basename "$f" .cpp; done)
ninja -C build-bench $targets homesight_test_testnodes >/dev/null
for b in build-bench/bin/bench_*; do
  name=$(basename "$b")
  if [ $# -eq 0 ] || [[ " $* " == *" $name "* ]]; then
    echo "== $name"
    "$b"
  fi
done
