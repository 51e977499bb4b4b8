#!/bin/bash
# Refits network.yaml's 15 networks from cached features with POOL fits side by side (1: one
# after another), sampling the runnable threads (BENCHMARKS.md, "The fits of a wave side by
# side"). Needs a build with bench/fit_pool/instrument.patch applied (HOMESIGHT_FIT_POOL,
# FITDBG lines on stderr).
#   bench/fit_pool/refit.sh HOMESIGHT WORKDIR POOL TAG
# The first call makes WORKDIR/net.yaml and fills WORKDIR/cache (cold, several minutes); each
# call then removes the networks' states and fits them again into WORKDIR/TAG.
set -euo pipefail
bin=$1 work=$2 pool=$3 tag=$4
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
vars=(--var scale=full --var objects=52 --var per_angle=12 --var test_per_angle=1 --var sift_every=10)
mkdir -p "$work"
if [ ! -f "$work/net.yaml" ]; then
  sed -e 's/  truth: {type: classifiers.ground_truth, inputs/  truth: {type: classifiers.ground_truth, cache: true, inputs/' \
      -e 's/  sprh: {type: features.sprh, params:/  sprh: {type: features.sprh, cache: true, params:/' \
      "$root/pipelines/thesis/network.yaml" > "$work/net.yaml"
  "$bin" run "$work/net.yaml" "${vars[@]}" --threads 2 --cache "$work/cache" --out "$work/cold" --progress off
  mkdir -p "$work/keep"
  for f in "$work"/cache/state/*.bin; do grep -q classifiers.mlp "$f" || cp "$f" "$work/keep/"; done
fi
rm -rf "$work/cache/state" && mkdir -p "$work/cache/state" && cp "$work"/keep/*.bin "$work/cache/state/"
HOMESIGHT_FIT_POOL=$pool HOMESIGHT_FIT_DEBUG=1 "$bin" run "$work/net.yaml" "${vars[@]}" --threads 2 \
    --cache "$work/cache" --out "$work/$tag" --force --progress off > "$work/$tag.log" 2>&1 &
pid=$!
python3 "$here/runnable.py" sample $pid "$work/$tag.samples" &
sampler=$!
wait $pid
wait $sampler
grep "finish phase" "$work/$tag.log"
python3 "$here/runnable.py" phase "$work/$tag.log" "$work/$tag.samples"
