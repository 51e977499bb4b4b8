#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang into build-fuzz/ and runs each for SECONDS
# (default 60), two at a time. Corpora grow in build-fuzz/corpus/<target> (seeded each run by
# fuzz/make_seeds.py from pipelines/ and the test fixtures); a crash, hang (-timeout), leak,
# out-of-memory (-rss_limit_mb) or sanitizer report is saved in build-fuzz/findings/<target>/
# and makes the script exit non-zero. Replay one: build-fuzz/bin/<target> <file>.
#   scripts/fuzz.sh [SECONDS]        FUZZ_JOBS=N (parallel targets, default 2)
#   FUZZ_TARGETS="fuzz_pcd_reader"   only these
#   FUZZ_SEED=N                      fixed mutation seed
#   FUZZ_RUNS="target=N ..."         a fixed number of inputs per target instead of a time (each
#                                    still stops at 3 x SECONDS). With FUZZ_SEED, a clean clone
#                                    (CI) then tries the same inputs every run, so a red run means
#                                    the change, not luck: a time budget alone ran a different
#                                    number of inputs each run, depending on the machine's load.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
jobs="${FUZZ_JOBS:-2}"
dir=build-fuzz
targets="${FUZZ_TARGETS:-fuzz_graph_loader fuzz_pcd_reader fuzz_rgbd_readers fuzz_model_store fuzz_dataset fuzz_yaml_includes}"
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1  # -g builds: the checkout path stays out of the hash

start=$(date +%s)
if [ ! -f "$dir/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
    -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
    -DHOMESIGHT_FUZZ=ON -DHOMESIGHT_BUILD_BENCH=OFF >"$dir.log" 2>&1 || { cat "$dir.log"; echo "fuzz: configure failed"; exit 1; }
fi
ninja -C "$dir" -j2 $targets >"$dir.log" 2>&1 || { grep -vE '^\[[0-9]+/[0-9]+\] ' "$dir.log"; echo "fuzz: build failed"; exit 1; }
echo "fuzz: build took $(( $(date +%s) - start )) s"

rm -rf "$dir/seeds"
python3 fuzz/make_seeds.py "$dir/seeds"

# Leaks and UB are findings too; hangs are inputs slower than 10 s; memory is bounded at 2 GB.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export OPENCV_LOG_LEVEL=SILENT  # decoders complain about every corrupt image on stderr

run_one() {
  local t="$1" corpus="$dir/corpus/$1" found="$dir/findings/$1"
  mkdir -p "$corpus" "$found"
  local dict=()
  [ "$t" = fuzz_graph_loader ] || [ "$t" = fuzz_yaml_includes ] && dict=(-dict=fuzz/yaml.dict)
  local seed=()
  [ -n "${FUZZ_SEED:-}" ] && seed=(-seed="$FUZZ_SEED")
  local budget=(-max_total_time="$seconds") runs
  runs=$(tr ' ' '\n' <<<"${FUZZ_RUNS:-}" | sed -n "s/^$t=//p")
  [ -n "$runs" ] && budget=(-runs="$runs" -max_total_time=$((3 * seconds)))
  local rc=0
  "$dir/bin/$t" "${seed[@]}" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$found/" "${dict[@]}" "$corpus" "$dir/seeds/$t" \
    >"$dir/$t.log" 2>&1 || rc=$?
  echo "$rc" >"$dir/$t.rc"
}

run_start=$(date +%s)
running=0
for t in $targets; do
  find "$dir/findings/$t" -type f -delete 2>/dev/null || true
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
done
wait

status=0
printf '%-20s %12s %10s %8s %10s %s\n' target executions exec/s corpus "peak MB" findings
for t in $targets; do
  log="$dir/$t.log"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
  corpus=$(find "$dir/corpus/$t" -type f | wc -l)
  findings=$(find "$dir/findings/$t" -type f | wc -l)
  rc=$(cat "$dir/$t.rc")
  printf '%-20s %12s %10s %8s %10s %s\n' "$t" "${execs:-?}" "${rate:-?}" "$corpus" "${rss:-?}" "$findings"
  if [ "$findings" -gt 0 ] || [ "$rc" != 0 ]; then
    status=1
    echo "fuzz: $t found something (exit $rc); the report, from $log:"
    grep -E '==[0-9]+==|SUMMARY|fuzz check failed|runtime error|Test unit written|ParseDictionaryFile|ERROR' "$log" | head -20 ||
      tail -5 "$log"  # no sanitizer report: libFuzzer refused to start (a bad flag or dictionary)
    find "$dir/findings/$t" -type f | sed 's/^/  input: /'
  fi
done
echo "fuzz: ran $(( $(date +%s) - run_start )) s, total $(( $(date +%s) - start )) s"
exit "$status"
