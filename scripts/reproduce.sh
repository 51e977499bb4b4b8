#!/usr/bin/env bash
# The thesis' experiments on simulated data (docs/reproduce.md):
#
#   scripts/reproduce.sh [--scale tiny|small|full] [--out DIR] [--threads N] [--bin HOMESIGHT]
#                        [--only segmentation|knn|network|demo] [--thesis DIR] [--no-tables]
#
# Runs four sweeps with `homesight sweep` (knn, network and demo as one plan) — pipelines/thesis/segmentation.yaml (Table 4.2),
# pipelines/thesis/knn.yaml (Tables 6.1-6.3, A.1-A.12), pipelines/thesis/network.yaml
# (Table 5.1), and pipelines/demo.yaml on knn.yaml's online room (our classifier, printed below
# Table 6.3 beside the thesis' best) — into DIR/sweeps/<name>/ (resumable: a re-run skips finished points), then
# scripts/reproduce_tables.py puts each row of ours beside the thesis' row of the same
# configuration (read from --thesis DIR, default ../shared/thesis beside the project):
# DIR/table_<id>.csv and .md, and DIR/summary.md; and `reproduce_tables.py check` fails (exit 1)
# when a row of ours has no thesis row. Default DIR: out/reproduce (tiny: out/reproduce-tiny).
# Without the thesis' tables the script stops before the sweeps; --no-tables runs the sweeps only.
#
#   small  a few minutes on two cores: 6 objects, 36 training views per angle (knn), 10 (network)
#   tiny   the ctest's: 3 objects, 40 online frames, one network per combination
#   full   what the note reports: the simulator's full scale (52 objects x 6 angles x 70 views,
#          the 23-object room, 70 segmentation scenes); hours — shard it (docs/reproduce.md)
#
# --only NAME runs one of the four sweeps (e.g. one Slurm array task each); the tables are
# made once all four sweeps have their table.csv.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
scale=small
out=""
threads=2
bin="$root/build/bin/homesight"
only=""
thesis="$root/../shared/thesis"
make_tables=1

while [ $# -gt 0 ]; do
  case "$1" in
    --scale) scale="$2"; shift 2 ;;
    --scale=*) scale="${1#*=}"; shift ;;
    --out) out="$2"; shift 2 ;;
    --out=*) out="${1#*=}"; shift ;;
    --threads) threads="$2"; shift 2 ;;
    --threads=*) threads="${1#*=}"; shift ;;
    --bin) bin="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --only=*) only="${1#*=}"; shift ;;
    --thesis) thesis="$2"; shift 2 ;;
    --thesis=*) thesis="${1#*=}"; shift ;;
    --no-tables) make_tables=0; shift ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "reproduce.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

# Per scale: simulator scale, then the --var settings of each pipeline and the objects of the
# offline and online test sets (zipped with test.preset=offline,online).
case "$only" in
  ""|segmentation|knn|network|demo) ;;
  *) echo "reproduce.sh: --only must be segmentation, knn, network or demo, not '$only'" >&2; exit 2 ;;
esac
case "$scale" in
  tiny)
    sim=small
    seg_vars=(--var scenes=3)
    knn_vars=(--var objects=3 --var per_angle=36 --var test_per_angle=3 --var online_frames=40)
    knn_objects="3,3"
    net_vars=(--var objects=3 --var per_angle=4 --var test_per_angle=3 --var online_frames=40
              --var folds=1 --var inits=1 --var sift_descriptors=5000)
    net_objects="3,3"
    demo_vars=(--var objects=3)
    demo_room=(--zip test.objects=3 --zip test.frames=40 --zip test.per_angle=3)
    ;;
  small)
    sim=small
    seg_vars=()
    knn_vars=(--var objects=6 --var per_angle=36 --var test_per_angle=4 --var online_frames=120)
    knn_objects="6,6"
    net_vars=(--var objects=6 --var per_angle=10 --var test_per_angle=4 --var online_frames=120)
    net_objects="6,6"
    demo_vars=(--var objects=6)
    demo_room=(--zip test.objects=6 --zip test.frames=120 --zip test.per_angle=4)
    ;;
  full)
    sim=full
    seg_vars=()
    # 52 objects learnt, 70 views per angle (0.043 m apart); the offline test: 10 unseen views
    # per angle; the online room: the full scale's 23 objects and 150 frames.
    knn_vars=(--var objects=52 --var per_angle=70 --var test_per_angle=10)
    knn_objects="52,23"
    # The network learns the same 70 views per angle (the thesis' dataset has 21,411 / 52 / 6 ≈ 69):
    # offline, all four features, 96.3 % with 20, 97.7 % with 36, 98.3 % with 70. The vocabulary's
    # k-means takes its 200,000 descriptors from every 10th view, so that pass renders a tenth.
    net_vars=(--var objects=52 --var per_angle=70 --var test_per_angle=10 --var sift_descriptors=200000
              --var sift_every=10)
    net_objects="52,23"
    # The demo learns knn.yaml's training set (70 views per angle), so the plan renders it once.
    demo_vars=(--var objects=52 --var per_angle=70)
    demo_room=(--zip test.objects=23 --zip test.frames=-1 --zip test.per_angle=10)
    ;;
  *) echo "reproduce.sh: --scale must be tiny, small or full, not '$scale'" >&2; exit 2 ;;
esac
# The tables are our numbers beside the thesis': without its tables there is nothing to make
# them from, so say so before hours of sweeps rather than after.
if [ "$make_tables" = 1 ] && [ ! -d "$thesis" ]; then
  echo "reproduce.sh: the thesis' tables are not at $(realpath -m "$thesis") (one CSV per table, e.g. table_6_1.csv;" \
       "give the directory with --thesis DIR, or run the sweeps alone with --no-tables)" >&2
  exit 2
fi
[ -n "$out" ] || { if [ "$scale" = tiny ]; then out="$root/out/reproduce-tiny"; else out="$root/out/reproduce"; fi; }
mkdir -p "$out/sweeps"
[ -x "$bin" ] || { echo "reproduce.sh: no homesight binary at $bin (build first: scripts/test.sh)" >&2; exit 2; }

py=python3
# A bar on a terminal; in a log (nohup, Slurm) a line every 30 s with the batch, phase and ETA.
if [ -t 2 ]; then progress=auto; else progress=log; fi
tables="$here/reproduce_tables.py"
measures() {  # NAME: its --measure options, one word a line
  local list
  list=$("$py" "$tables" measures "$1") || return 1
  sed 's/^/--measure\n/' <<< "$list"
}
start=$(date +%s)
count_points() { find "$out/sweeps" -name point.json 2>/dev/null | wc -l; }
points_before=$(count_points)

# The sweeps of one plan (`homesight sweep A ... --and B ...`, docs/sweeps.md): points of the
# three chapter-6/5 sweeps that stream the same frames run as one plan, and the classifiers of
# all of them are fitted in one pass over the training set they share.
parts=()
names=()
part() {  # NAME PIPELINE (under pipelines/) ARGS...: adds one sweep to the plan
  local name="$1" pipeline="$2"; shift 2
  if [ -n "$only" ] && [ "$only" != "$name" ]; then return 0; fi
  local m=() g=() text
  # Not `mapfile < <(...)`: a failing reproduce_tables.py must stop here, not sweep without axes.
  text=$(measures "$name") || { echo "reproduce.sh: reproduce_tables.py measures $name failed" >&2; exit 1; }
  [ -z "$text" ] || mapfile -t m <<< "$text"
  text=$("$py" "$tables" grid "$name") || { echo "reproduce.sh: reproduce_tables.py grid $name failed" >&2; exit 1; }
  [ -z "$text" ] || mapfile -t g <<< "$text"
  echo "== $name: $pipeline ${g[*]} $* (scale $scale)" >&2
  [ ${#parts[@]} -eq 0 ] || parts+=(--and)
  parts+=("$root/pipelines/$pipeline" --var scale="$sim" "${g[@]}" "$@" "${m[@]}" --out "$out/sweeps/$name")
  names+=("$name")
}
run_plan() {  # runs the sweeps added since the last run_plan as one `homesight sweep`
  [ ${#parts[@]} -gt 0 ] || return 0
  local t0=$(date +%s)
  set +e
  # --force: after a pipeline was edited its sweep runs again, from the cache where nothing changed.
  "$bin" sweep --threads "$threads" --cache "$out/cache" --progress "$progress" --force "${parts[@]}"
  local rc=$?
  set -e
  # 3 = some samples failed (recorded per point in errors.json): the tables are still made.
  if [ $rc -ne 0 ] && [ $rc -ne 3 ]; then echo "reproduce.sh: sweep ${names[*]} failed (exit $rc)" >&2; exit $rc; fi
  echo "== ${names[*]}: $(( $(date +%s) - t0 )) s" >&2
  parts=()
  names=()
}

# Table 4.2 (chapter 4).
part segmentation thesis/segmentation.yaml "${seg_vars[@]}" --grid test.seed=1
run_plan
# Chapter 6: the thesis' grid (feature sizes x metrics, §6.4) on the offline test set and on the
# online tour (each with its own object count).
part knn thesis/knn.yaml "${knn_vars[@]}" --zip test.preset=offline,online --zip test.seed=1,2 --zip test.objects="$knn_objects"
# Table 5.1 (chapter 5).
part network thesis/network.yaml "${net_vars[@]}" --zip test.preset=offline,online --zip test.seed=1,2 --zip test.objects="$net_objects"
# Our classifier (pipelines/demo.yaml: shape's ratio test, colour among shape's candidates,
# sectors), learning the objects knn.yaml learns (training seed 1) and run on its online room
# (seed 2, its objects and frames), for the row below Table 6.3. Its own segmentation limits
# (4.5 m, no border margin) see more of the room's views. Its tour source is spelled as
# knn.yaml's online one (view_seed, per_angle), so the plan renders the tour once for all three.
part demo demo.yaml "${demo_vars[@]}" --zip test.seed=2 --zip test.view_seed=2 "${demo_room[@]}"
run_plan

seconds=$(( $(date +%s) - start ))
for name in segmentation knn network demo; do
  if [ ! -f "$out/sweeps/$name/table.csv" ]; then
    echo "reproduce.sh: sweep $name has not run yet ($out/sweeps/$name): tables not made" >&2
    exit 0
  fi
done
# reproduce.json keeps the wall time of the invocation that ran the points (a resumed run that
# had nothing left to do does not overwrite it).
if [ -z "$only" ] && { [ "$(count_points)" -gt "$points_before" ] || [ ! -f "$out/reproduce.json" ]; }; then
  printf '{"scale": "%s", "threads": %s, "seconds": %s}\n' "$scale" "$threads" "$seconds" > "$out/reproduce.json"
fi
if [ "$make_tables" = 0 ]; then
  echo "reproduce.sh: scale $scale, $seconds s; sweeps under $out/sweeps (--no-tables: no tables made)" >&2
  exit 0
fi
"$py" "$tables" tables "$out" --thesis "$thesis"
# Every row of ours beside its thesis row, the files current, the values sane: exit 1 otherwise.
if ! "$py" "$tables" check "$out" --thesis "$thesis" > "$out/check.txt" 2>&1; then
  cat "$out/check.txt" >&2
  echo "reproduce.sh: reproduce_tables.py check failed ($out/check.txt)" >&2
  exit 1
fi
echo "reproduce.sh: scale $scale, $seconds s; $out/summary.md ($(tail -n 1 "$out/check.txt"))" >&2
