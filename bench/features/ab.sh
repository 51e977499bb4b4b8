#!/usr/bin/env bash
# bench/features/ab.sh BIN_A BIN_B [ROUNDS]: the feature nodes' mean time per frame for two
# builds on bench/features/full_scale.yaml (one thread, no cache), runs of A and B alternating
# A B A B ... (ROUNDS pairs, default 3) so that a drift of the machine's speed hits both alike;
# and whether the two builds' SPRH and SIFT-word histograms are the same, byte for byte. Figures
# go in BENCHMARKS.md ("Features and metrics").
#   bench/features/ab.sh /path/to/old/bin/homesight build/bin/homesight 3
set -euo pipefail
cd "$(dirname "$0")/../.."
[ $# -ge 2 ] || { echo "usage: bench/features/ab.sh BIN_A BIN_B [ROUNDS]" >&2; exit 2; }
bins=("$1" "$2")
rounds=${3:-3}
pipeline=bench/features/full_scale.yaml
out=${HOMESIGHT_BENCH_OUT:-out/bench-features-ab}
taps=(--tap sprh.histograms --tap tsprh.histograms --tap sift.histograms)
rm -rf "$out"
mkdir -p "$out"
for ((r = 1; r <= rounds; ++r)); do
  for k in 0 1; do
    name=run-$k-$r
    tap=()
    [ "$r" -eq 1 ] && tap=("${taps[@]}")
    "${bins[$k]}" run "$pipeline" --out "$out/$name" --threads 1 --no-cache --progress off "${tap[@]}" \
      >/dev/null 2>"$out/$name.log" || { cat "$out/$name.log" >&2; echo "bench/features/ab.sh: run $name failed" >&2; exit 1; }
  done
done
for f in sprh tsprh sift; do
  if cmp -s "$out/run-0-1/taps/$f.histograms.jsonl" "$out/run-1-1/taps/$f.histograms.jsonl"; then
    echo "$f histograms: identical"
  else
    echo "$f histograms: DIFFER"
  fi
done
python3 - "$out" "$rounds" "${bins[0]}" "${bins[1]}" <<'PY'
import json, os, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
nodes = ["normals", "sprh", "tnormals", "tsprh", "sift"]
for k, label in ((0, "A"), (1, "B")):
    runs = []
    for r in range(1, rounds + 1):
        prof = json.load(open(os.path.join(out, "run-%d-%d" % (k, r), "profile.json")))
        runs.append({p["node"]: p["mean_ms"] for p in prof})
    print("%s %s" % (label, sys.argv[3 + k]))
    for n in nodes:
        v = [x[n] for x in runs]
        print("  %-8s %s ms a frame (median %.3f)" % (n, " / ".join("%.3f" % a for a in v), statistics.median(v)))
PY
