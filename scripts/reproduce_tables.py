#!/usr/bin/env python3
"""The thesis' tables from homesight sweeps (scripts/reproduce.sh; docs/reproduce.md).

Subcommands (Python 3, standard library only):

  measures NAME        print the `--measure` options of sweep NAME (segmentation, knn, network)
  tables OUT           read OUT/sweeps/<name>/table.csv (+ each point's results.json), write
                       OUT/table_<id>.csv and .md for every thesis table, and OUT/summary.md
  check OUT            verify that every table exists with the thesis' rows and columns and sane
                       values (the ctest); exit 1 with one line per problem
  gen-knn, gen-network write pipelines/thesis/knn.yaml / network.yaml (their node lists are long
                       and regular: the grid of chapter 6, the 15 combinations of chapter 5)
"""
import csv
import itertools
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# ----------------------------------------------------------------------------------------------
# The grids (thesis §5.3, §6.3.1, §6.4)

METRICS = ["l2", "chi2", "jeffreys", "squared_chord"]
METRIC_NAMES = {"l2": "L2", "chi2": "chi-square", "jeffreys": "Jeffreys", "squared_chord": "squared chord"}
SPRH = [3, 4, 5]          # angle x distance bins (§5.3.4)
OPP = [8, 16]             # bins per axis (§6.3.1)
TRGB = [8, 16, 32]        # bins per channel (§5.3.3)
FEATURES_CH6 = ["sprh%d" % s for s in SPRH] + ["opp%d" % b for b in OPP] + ["trgb%d" % b for b in TRGB]
COMBOS = [(s, o, t) for s in SPRH for o in OPP for t in TRGB]          # 18
NET_FEATURES = ["sift", "trgb", "hue", "sprh"]
NET_COMBOS = [c for r in range(1, 5) for c in itertools.combinations(NET_FEATURES, r)]  # 15

# Appendix tables: one per metric, in METRICS order.
A_OFFLINE = {m: "A_%d" % (1 + i) for i, m in enumerate(METRICS)}
A_ONLINE = {m: "A_%d" % (5 + i) for i, m in enumerate(METRICS)}
A_MULTI = {m: "A_%d" % (9 + i) for i, m in enumerate(METRICS)}

# Table 6.3 (the thesis' selection, as the issue and pipelines/demo.yaml state it).
THESIS_SELECTION = ("squared_chord", 5, 16, 32)

VIEW_KEYS = ["recall", "strict_recall", "ties", "unknown", "micro.precision"]
MAP_KEYS = ["map_recall", "map_precision", "correct_objects", "map_objects"]
SEG_METHODS = ["geometric", "pcl_stock", "pcl_organized"]
SEG_CLASSES = ["floor", "wall", "object"]


def combo_id(s, o, t, m):
    return "s%d_o%d_t%d_%s" % (s, o, t, m)


def feature_label(f):
    if f.startswith("sprh"):
        n = int(f[4:])
        return "SPRH %dx%d" % (n, n)
    if f.startswith("opp"):
        n = int(f[3:])
        return "opponent %dx%d" % (n, n)
    return "transformed RGB %d" % int(f[4:])


def net_label(c):
    names = {"sift": "SIFT", "trgb": "TRGB", "hue": "Hue", "sprh": "SPRH"}
    return " + ".join(names[f] for f in c)


# ----------------------------------------------------------------------------------------------
# measures

def measures(name):
    a = []
    if name == "segmentation":
        for m in SEG_METHODS:
            for kind in ["precision", "recall"]:
                for c in SEG_CLASSES:
                    a.append("eval_%s.%s.%s" % (m, kind, c))
            a.append("eval_%s.ms_per_frame.mean" % m)
    elif name == "knn":
        for f in FEATURES_CH6:
            for m in METRICS:
                for k in ["recall", "strict_recall", "ties", "unknown"]:
                    a.append("eval_%s_%s.%s" % (f, m, k))
        for (s, o, t) in COMBOS:
            for m in METRICS:
                c = combo_id(s, o, t, m)
                for k in VIEW_KEYS + MAP_KEYS:
                    a.append("eval_%s.%s" % (c, k))
                a.append("sec_%s.recall.multi_view" % c)
    elif name == "network":
        for c in NET_COMBOS:
            n = "_".join(c)
            for k in ["recall", "views"]:
                a.append("eval_%s.%s" % (n, k))
            for k in MAP_KEYS:
                a.append("eval_%s.%s" % (n, k))
            a.append("pos_%s.recall.multi_view" % n)
    else:
        raise SystemExit("unknown sweep %r" % name)
    return a


# ----------------------------------------------------------------------------------------------
# reading sweeps

def read_sweep(out, name):
    """{point values dict -> row dict} from OUT/sweeps/NAME/table.csv."""
    path = os.path.join(out, "sweeps", name, "table.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


def num(v):
    if v is None or v == "" or v == "null":
        return None
    try:
        x = float(v)
    except ValueError:
        return None
    return None if math.isnan(x) else x


def row_for(rows, **values):
    for r in rows:
        if all(r.get(k) == v for k, v in values.items()):
            return r
    raise SystemExit("no sweep point with %r (have: %r)" % (values, [
        {k: r.get(k) for k in values} for r in rows]))


def as_int(x):
    return None if x is None else int(round(x))


def pct(x):
    return None if x is None else 100.0 * x


# ----------------------------------------------------------------------------------------------
# writing tables

def write_table(out, tid, title, header, rows, note=""):
    with open(os.path.join(out, "table_%s.csv" % tid), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        for r in rows:
            w.writerow(["" if v is None else (("%.4f" % v) if isinstance(v, float) else v) for v in r])
    with open(os.path.join(out, "table_%s.md" % tid), "w") as f:
        f.write("### Table %s — %s\n\n" % (tid.replace("_", "."), title))
        if note:
            f.write(note.strip() + "\n\n")
        f.write("| " + " | ".join(header) + " |\n")
        f.write("|" + "|".join("---" for _ in header) + "|\n")
        for r in rows:
            cells = []
            for v in r:
                if v is None:
                    cells.append("–")
                elif isinstance(v, float):
                    cells.append("%.1f" % v if abs(v) >= 1.5 or v == 0 else "%.3f" % v)
                else:
                    cells.append(str(v))
            f.write("| " + " | ".join(cells) + " |\n")


def tables(out):
    summary = []
    made = []

    # ---- Table 4.2 -----------------------------------------------------------------------------
    seg = read_sweep(out, "segmentation")[0]
    header = ["method"] + ["%s_%s" % (c, k) for c in SEG_CLASSES for k in ["precision", "recall"]] + ["ms_per_frame"]
    rows = []
    for m in SEG_METHODS:
        r = [m]
        for c in SEG_CLASSES:
            for k in ["precision", "recall"]:
                r.append(pct(num(seg.get("eval_%s.%s.%s" % (m, k, c)))))
        r.append(num(seg.get("eval_%s.ms_per_frame.mean" % m)))
        rows.append(r)
    write_table(out, "4_2", "segmentation: pixel-wise precision / recall (%) and time per frame", header, rows,
                "Simulated segmentation scenes (strict measure: every measured pixel, only kept candidates count "
                "as object). ms_per_frame depends on the machine's load.")
    made.append("4_2")
    t42 = rows

    # ---- chapter 6 -----------------------------------------------------------------------------
    knn = read_sweep(out, "knn")
    off = row_for(knn, **{"test.preset": "offline"})
    onl = row_for(knn, **{"test.preset": "online"})

    def g(row, key):
        return num(row.get(key))

    # Table 6.1: uni-modal offline recall, sizes x metrics.
    header = ["feature"] + [METRIC_NAMES[m] for m in METRICS]
    rows = [[feature_label(f)] + [pct(g(off, "eval_%s_%s.recall" % (f, m))) for m in METRICS] for f in FEATURES_CH6]
    write_table(out, "6_1", "nearest neighbour, one feature, offline: recall (%)", header, rows,
                "Recall = share of the test views whose answer contains the right label (§6.4.2; ties count). "
                "Strict recall and ties: table_6_1 columns in the sweep's table.csv "
                "(eval_<feature>_<metric>.strict_recall, .ties).")
    made.append("6_1")

    # Table 6.2: multi-modal offline, 18 combinations x 4 metrics.
    header = ["SPRH", "opponent", "TRGB"] + [METRIC_NAMES[m] for m in METRICS]
    rows = []
    for (s, o, t) in COMBOS:
        rows.append(["%dx%d" % (s, s), "%dx%d" % (o, o), str(t)] +
                    [pct(g(off, "eval_%s.recall" % combo_id(s, o, t, m))) for m in METRICS])
    write_table(out, "6_2", "majority of three nearest neighbours, offline: recall (%)", header, rows)
    made.append("6_2")

    def view_rows(row, m):
        rr = []
        for (s, o, t) in COMBOS:
            c = combo_id(s, o, t, m)
            rr.append(["%dx%d" % (s, s), "%dx%d" % (o, o), str(t)] +
                      [pct(g(row, "eval_%s.%s" % (c, k))) for k in VIEW_KEYS])
        return rr

    vh = ["SPRH", "opponent", "TRGB", "recall", "strict_recall", "ties", "unknown", "precision"]
    for m in METRICS:
        write_table(out, A_OFFLINE[m], "%s, multi-modal, offline (%%)" % METRIC_NAMES[m], vh, view_rows(off, m))
        write_table(out, A_ONLINE[m], "%s, multi-modal, single-view online (%%)" % METRIC_NAMES[m], vh,
                    view_rows(onl, m))
        rr = []
        for (s, o, t) in COMBOS:
            c = combo_id(s, o, t, m)
            rr.append(["%dx%d" % (s, s), "%dx%d" % (o, o), str(t),
                       pct(g(onl, "sec_%s.recall.multi_view" % c)),
                       pct(g(onl, "eval_%s.recall" % c)),
                       pct(g(onl, "eval_%s.map_recall" % c)),
                       pct(g(onl, "eval_%s.map_precision" % c)),
                       as_int(g(onl, "eval_%s.correct_objects" % c)),
                       as_int(g(onl, "eval_%s.map_objects" % c))])
        write_table(out, A_MULTI[m], "%s, multi-modal, multi-view online (sectors) (%%)" % METRIC_NAMES[m],
                    ["SPRH", "opponent", "TRGB", "multi_view_recall", "single_view_recall", "map_recall",
                     "map_precision", "correct_objects", "map_objects"], rr,
                    "multi_view_recall: share of the views whose object's fused (sector) label is right "
                    "(multiview.sectors, 50 % coverage rule); single_view_recall: the same views' own answers "
                    "(eval.recognition). correct_objects / map_objects: map objects labelled right.")
        made += [A_OFFLINE[m], A_ONLINE[m], A_MULTI[m]]

    # Table 6.3: the selection. Criterion: strict recall (the right label alone; plain recall
    # rewards ties), recall breaking ties; multi-view by the fused recall.
    def best(row, key_fn):
        cands = []
        for (s, o, t) in COMBOS:
            for m in METRICS:
                k = key_fn(combo_id(s, o, t, m))
                cands.append((k, (m, s, o, t)))
        cands.sort(key=lambda x: tuple(-(v if v is not None else -1) for v in x[0]))
        return cands[0]

    protocols = [
        ("offline", off, lambda c: (g(off, "eval_%s.strict_recall" % c), g(off, "eval_%s.recall" % c)),
         lambda c: (g(off, "eval_%s.recall" % c), g(off, "eval_%s.strict_recall" % c))),
        ("single-view online", onl, lambda c: (g(onl, "eval_%s.strict_recall" % c), g(onl, "eval_%s.recall" % c)),
         lambda c: (g(onl, "eval_%s.recall" % c), g(onl, "eval_%s.strict_recall" % c))),
        ("multi-view online", onl, lambda c: (g(onl, "sec_%s.recall.multi_view" % c), g(onl, "eval_%s.map_recall" % c)),
         lambda c: (g(onl, "sec_%s.recall.multi_view" % c), g(onl, "eval_%s.map_recall" % c))),
    ]
    rows = []
    for name, row, sel, show in protocols:
        (k, (m, s, o, t)) = best(row, sel)
        v = show(combo_id(s, o, t, m))
        rows.append([name, "best here", METRIC_NAMES[m], "%dx%d" % (s, s), "%dx%d" % (o, o), str(t),
                     pct(v[0]), pct(v[1])])
        m, s, o, t = THESIS_SELECTION
        v = show(combo_id(s, o, t, m))
        rows.append([name, "thesis' selection", METRIC_NAMES[m], "%dx%d" % (s, s), "%dx%d" % (o, o), str(t),
                     pct(v[0]), pct(v[1])])
    write_table(out, "6_3", "selected configuration per protocol", ["protocol", "row", "metric", "SPRH", "opponent",
                "TRGB", "recall", "second_measure"], rows,
                "Best here = highest strict recall (offline, single view; recall breaks ties) or highest "
                "multi-view recall (map recall breaks ties). recall / second_measure: offline and single view = "
                "recall / strict recall; multi-view = multi-view recall / map recall.")
    made.append("6_3")
    t63 = rows

    # ---- Table 5.1 -----------------------------------------------------------------------------
    net = read_sweep(out, "network")
    noff = row_for(net, **{"test.preset": "offline"})
    nonl = row_for(net, **{"test.preset": "online"})
    rows = []
    for c in NET_COMBOS:
        n = "_".join(c)
        rows.append([net_label(c), pct(num(noff.get("eval_%s.recall" % n))), pct(num(nonl.get("eval_%s.recall" % n))),
                     pct(num(nonl.get("pos_%s.recall.multi_view" % n)))])
    write_table(out, "5_1", "network (§5.6 protocol): recognition rate (%)",
                ["features", "offline", "single_view_online", "multi_view_online"], rows,
                "Softmax answers are single labels, so recall = accuracy over the views. Multi-view: views whose "
                "object's position-fused label is right (§5.5, multiview.position).")
    made.append("5_1")
    t51 = rows

    # ---- summary -------------------------------------------------------------------------------
    def mean(xs):
        xs = [x for x in xs if x is not None]
        return sum(xs) / len(xs) if xs else None

    def f1(x):
        return "–" if x is None else "%.1f" % x

    gap_recall = mean([pct(g(off, "eval_%s.recall" % combo_id(*c, m))) for c in COMBOS for m in METRICS])
    gap_recall_on = mean([pct(g(onl, "eval_%s.recall" % combo_id(*c, m))) for c in COMBOS for m in METRICS])
    strict_off = mean([pct(g(off, "eval_%s.strict_recall" % combo_id(*c, m))) for c in COMBOS for m in METRICS])
    strict_on = mean([pct(g(onl, "eval_%s.strict_recall" % combo_id(*c, m))) for c in COMBOS for m in METRICS])
    mv = mean([pct(g(onl, "sec_%s.recall.multi_view" % combo_id(*c, m))) for c in COMBOS for m in METRICS])
    sv_strict = strict_on
    uni = {}
    for f in FEATURES_CH6:
        uni[f] = (mean([pct(g(off, "eval_%s_%s.recall" % (f, m))) for m in METRICS]),
                  mean([pct(g(onl, "eval_%s_%s.recall" % (f, m))) for m in METRICS]))
    net_single = {c[0]: r for c, r in zip(NET_COMBOS, t51) if len(c) == 1}
    net_gap = mean([r[1] - r[2] for r in t51 if r[1] is not None and r[2] is not None])
    net_mv = mean([r[3] - r[2] for r in t51 if r[3] is not None and r[2] is not None])
    worst = None
    drops = {}
    for f, r in net_single.items():
        if r[1] is not None and r[2] is not None:
            drops[f] = r[1] - r[2]
    if drops:
        worst = max(drops, key=lambda f: drops[f])

    s = []
    s.append("# The thesis' experiments on simulated data — summary\n")
    meta = {}
    mp = os.path.join(out, "reproduce.json")
    if os.path.exists(mp):
        meta = json.load(open(mp))
        s.append("Scale `%s`, %s s wall time on %s thread(s); per-table details in `table_*.md`, the sweeps in "
                 "`sweeps/` (docs/reproduce.md).\n" % (meta.get("scale"), meta.get("seconds"), meta.get("threads")))
    s.append("We do not have the thesis' numbers in machine-readable form: where a thesis value is not quoted "
             "below, it reads \"thesis value: see Table X\" — put the two tables side by side (same rows and "
             "columns).\n")
    s.append("## Offline → online gap, hue transfer, multi-view gain (from our numbers)\n")
    s.append("- **Nearest neighbour, multi-modal (72 configurations = 18 sizes × 4 metrics)**: mean recall "
             "%s %% offline → %s %% single-view online (gap %s points); strict recall (right label alone) "
             "%s %% → %s %% (gap %s points)." % (f1(gap_recall), f1(gap_recall_on),
                                                  f1(None if gap_recall is None or gap_recall_on is None else gap_recall - gap_recall_on),
                                                  f1(strict_off), f1(strict_on),
                                                  f1(None if strict_off is None or strict_on is None else strict_off - strict_on)))
    s.append("- **Multi-view fusion (sectors, §6.3.4)**: mean multi-view recall %s %% against %s %% strict "
             "single-view recall of the same views (gain %s points; the fused label is one label, so the fair "
             "single-view comparison is strict recall)." % (
                 f1(mv), f1(sv_strict), f1(None if mv is None or sv_strict is None else mv - sv_strict)))
    s.append("- **Network (Table 5.1)**: mean offline → single-view online gap over the 15 combinations %s points; "
             "multi-view fusion by position adds %s points on average." % (f1(net_gap), f1(net_mv)))
    if drops:
        s.append("- **Transfer per feature (network, one feature)**: " + ", ".join(
            "%s %s → %s (−%s)" % (net_label((f,)), f1(net_single[f][1]), f1(net_single[f][2]), f1(drops[f]))
            for f in NET_FEATURES if f in drops) + ". Worst transfer: **%s**%s." % (
            net_label((worst,)), " — hue still transfers worst, as in the thesis" if worst == "hue" else
            " — not hue: the thesis found hue transfers worst"))
    else:
        s.append("- **Transfer per feature (network, one feature)**: undefined in this run (no online views "
                 "answered). Worst transfer: –.")
    s.append("- **Transfer per feature (nearest neighbour, mean over metrics, recall offline → online)**: " + ", ".join(
        "%s %s → %s" % (feature_label(f), f1(uni[f][0]), f1(uni[f][1])) for f in FEATURES_CH6) + ".")
    harder = (gap_recall is not None and gap_recall_on is not None and strict_off is not None and strict_on is not None
              and (strict_off > strict_on or gap_recall > gap_recall_on))
    s.append("- The online data %s harder than the offline data in this run.\n" % ("**is**" if harder else "is **not**"))

    s.append("## Table 4.2 — segmentation (thesis value: see Table 4.2)\n")
    s.append("| method | floor P / R | wall P / R | object P / R | ms/frame |\n|---|---|---|---|---|")
    for r in t42:
        s.append("| %s | %s / %s | %s / %s | %s / %s | %s |" % (r[0], f1(r[1]), f1(r[2]), f1(r[3]), f1(r[4]), f1(r[5]),
                                                              f1(r[6]), f1(r[7])))
    s.append("\nThesis: the geometric segmentation was the fast one; its time budget for the whole online "
             "pipeline was 500 ms per frame (issue 8 §5).\n")
    s.append("## Table 5.1 — network (thesis value: see Table 5.1)\n")
    s.append("| features | offline | single view online | multi-view online |\n|---|---|---|---|")
    for r in t51:
        s.append("| %s | %s | %s | %s |" % (r[0], f1(r[1]), f1(r[2]), f1(r[3])))
    s.append("")
    s.append("## Table 6.1 — one feature, nearest neighbour, offline recall (thesis value: see Table 6.1)\n")
    s.append("| feature | " + " | ".join(METRIC_NAMES[m] for m in METRICS) + " |\n|---|" + "---|" * len(METRICS))
    for f in FEATURES_CH6:
        s.append("| %s | %s |" % (feature_label(f), " | ".join(f1(pct(g(off, "eval_%s_%s.recall" % (f, m)))) for m in METRICS)))
    s.append("")
    s.append("## Tables 6.2, A.1–A.12 — multi-modal (thesis value: see Tables 6.2 and A.1–A.12)\n")
    s.append("Mean over the 18 size combinations, per metric:\n")
    s.append("| metric | offline recall | offline strict | online recall | online strict | online ties | multi-view recall |\n|---|---|---|---|---|---|---|")
    for m in METRICS:
        def mm(row, k):
            return mean([pct(g(row, k % combo_id(*c, m))) for c in COMBOS])
        s.append("| %s | %s | %s | %s | %s | %s | %s |" % (
            METRIC_NAMES[m], f1(mm(off, "eval_%s.recall")), f1(mm(off, "eval_%s.strict_recall")),
            f1(mm(onl, "eval_%s.recall")), f1(mm(onl, "eval_%s.strict_recall")), f1(mm(onl, "eval_%s.ties")),
            f1(mm(onl, "sec_%s.recall.multi_view"))))
    s.append("")
    s.append("## Table 6.3 — selection\n")
    s.append("Thesis' selection (quoted in issue 8 §5 and pipelines/demo.yaml): squared chord, SPRH 5×5, "
             "opponent colour 16×16, transformed RGB 32. Ours (criterion in table_6_3.md):\n")
    s.append("| protocol | row | metric | SPRH | opponent | TRGB | recall | second measure |\n|---|---|---|---|---|---|---|---|")
    for r in t63:
        s.append("| " + " | ".join(f1(v) if isinstance(v, float) or v is None else str(v) for v in r) + " |")
    s.append("")
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write("\n".join(s) + "\n")
    print("wrote %d tables and summary.md under %s" % (len(made), out))


# ----------------------------------------------------------------------------------------------
# check (the ctest)

EXPECTED = {
    "4_2": (len(SEG_METHODS), 8),
    "5_1": (15, 4),
    "6_1": (len(FEATURES_CH6), 1 + len(METRICS)),
    "6_2": (18, 3 + len(METRICS)),
    "6_3": (6, 8),
}
for _m in METRICS:
    EXPECTED[A_OFFLINE[_m]] = (18, 8)
    EXPECTED[A_ONLINE[_m]] = (18, 8)
    EXPECTED[A_MULTI[_m]] = (18, 9)


def check(out):
    problems = []
    for tid, (nrows, ncols) in sorted(EXPECTED.items()):
        for ext in ("csv", "md"):
            p = os.path.join(out, "table_%s.%s" % (tid, ext))
            if not os.path.exists(p) or os.path.getsize(p) == 0:
                problems.append("%s: missing or empty" % p)
        p = os.path.join(out, "table_%s.csv" % tid)
        if not os.path.exists(p):
            continue
        rows = list(csv.reader(open(p, newline="")))
        if len(rows) != nrows + 1:
            problems.append("%s: %d rows, expected %d" % (p, len(rows) - 1, nrows))
        for i, r in enumerate(rows):
            if len(r) != ncols:
                problems.append("%s:%d: %d columns, expected %d" % (p, i + 1, len(r), ncols))
        header = rows[0] if rows else []
        numeric = 0
        for r in rows[1:]:
            for h, v in zip(header, r):
                if v == "":
                    continue
                try:
                    x = float(v)
                except ValueError:
                    continue
                numeric += 1
                if math.isnan(x) or x < 0:
                    problems.append("%s: %s = %s is not a sane value" % (p, h, v))
                elif h not in ("ms_per_frame", "correct_objects", "map_objects") and x > 100.0 + 1e-6:
                    problems.append("%s: %s = %s is not a percentage" % (p, h, v))
        if numeric == 0:
            problems.append("%s: no numbers" % p)
    s = os.path.join(out, "summary.md")
    if not os.path.exists(s):
        problems.append("%s: missing" % s)
    else:
        text = open(s).read()
        for needle in ("Offline → online gap", "Multi-view fusion", "Worst transfer", "Table 4.2", "Table 5.1",
                       "Table 6.1", "Table 6.3"):
            if needle not in text:
                problems.append("%s: no %r" % (s, needle))
    for p in problems:
        print(p)
    if problems:
        return 1
    print("ok: %d tables (csv + md) and summary.md under %s" % (len(EXPECTED), out))
    return 0


# ----------------------------------------------------------------------------------------------
# pipeline generators

def gen_knn():
    path = os.path.join(ROOT, "pipelines", "thesis", "knn.yaml")
    text = open(path).read()
    # Keep the hand-written head (comments, vars, sources, segmentation) up to the marker.
    marker = "  # §6.3.1: the three features of chapter 6 at every size of the grid.\n"
    if marker not in text:
        raise SystemExit("%s: marker line not found" % path)
    o = [text.split(marker)[0], marker]
    for s in SPRH:
        o.append("  sprh%d:\n    type: features.sprh\n    params: {angle_bins: %d, distance_bins: %d}\n"
                 "    inputs: {frame: source.frame, segments: segment.segments, normals: normals.normals}\n" % (s, s, s))
    for b in OPP:
        o.append("  opp%d:\n    type: features.opponent_color\n    params: {bins: %d}\n"
                 "    inputs: {frame: source.frame, segments: segment.segments}\n" % (b, b))
    for b in TRGB:
        o.append("  trgb%d:\n    type: features.transformed_rgb\n    params: {bins: %d}\n"
                 "    inputs: {frame: source.frame, segments: segment.segments}\n" % (b, b))
    o.append("\n  # §6.2-6.3: one classifier per feature size and metric (eq. 6.2-6.3, Algorithms 3-4, bounded search).\n")
    for f in FEATURES_CH6:
        for m in METRICS:
            o.append("  knn_%s_%s:\n    type: classifiers.knn\n    params: {metric: %s}\n"
                     "    inputs: {histograms: %s.histograms, frame: source.frame, segments: segment.segments}\n"
                     % (f, m, m, f))
    o.append("\n  # §6.4.2, Table 6.1: each classifier alone (recall: the answer contains the right label).\n")
    for f in FEATURES_CH6:
        for m in METRICS:
            o.append("  eval_%s_%s:\n    type: eval.recognition\n"
                     "    inputs: {frame: source.frame, segments: segment.segments, scores: knn_%s_%s.scores}\n"
                     % (f, m, f, m))
    o.append("\n  # §6.3.3, figure 6-4: majority of the three features; §6.3.4, figure 6-5: views fused by sector\n"
             "  # around each map object (12 sectors, 0.30 m association); Tables 6.2, A.1-A.12.\n")
    for (s, b, t) in COMBOS:
        for m in METRICS:
            c = combo_id(s, b, t, m)
            o.append("  maj_%s:\n    type: fusion.majority\n"
                     "    inputs: {scores: [knn_sprh%d_%s.scores, knn_opp%d_%s.scores, knn_trgb%d_%s.scores]}\n"
                     % (c, s, m, b, m, t, m))
            o.append("  sec_%s:\n    type: multiview.sectors\n"
                     "    inputs: {frame: source.frame, segments: segment.segments, scores: maj_%s.scores}\n" % (c, c))
            o.append("  eval_%s:\n    type: eval.recognition\n"
                     "    inputs: {frame: source.frame, segments: segment.segments, scores: maj_%s.scores,\n"
                     "             map: sec_%s.map, detections: sec_%s.detections}\n" % (c, c, c, c))
    o.append("\nsettings:\n  fit_source: train\n  run_source: test\n")
    open(path, "w").write("".join(o))
    print("wrote", path)


def gen_network():
    path = os.path.join(ROOT, "pipelines", "thesis", "network.yaml")
    text = open(path).read()
    marker = "  # §5.4, §5.6: one network per combination (Table 5.1's rows).\n"
    if marker not in text:
        raise SystemExit("%s: marker line not found" % path)
    o = [text.split(marker)[0], marker]
    for c in NET_COMBOS:
        n = "_".join(c)
        hs = ", ".join("%s.histograms" % f for f in c)
        o.append('  mlp_%s:\n    type: classifiers.mlp\n    params: {folds: "${folds}", inits: "${inits}", seed: "${seed}"}\n'
                 "    inputs: {histograms: [%s], frame: source.frame, segments: segment.segments}\n" % (n, hs))
    o.append("\n  # §5.5: the views of an object fused by position (0.30 m association, point-count weights).\n")
    for c in NET_COMBOS:
        n = "_".join(c)
        o.append("  pos_%s:\n    type: multiview.position\n"
                 "    inputs: {frame: source.frame, segments: segment.segments, scores: mlp_%s.scores}\n" % (n, n))
    o.append("\n  # §5.6: the share of views recognised (recall = accuracy for a softmax's single answer).\n")
    for c in NET_COMBOS:
        n = "_".join(c)
        o.append("  eval_%s:\n    type: eval.recognition\n"
                 "    inputs: {frame: source.frame, segments: segment.segments, scores: mlp_%s.scores,\n"
                 "             map: pos_%s.map, detections: pos_%s.detections}\n" % (n, n, n, n))
    o.append("\nsettings:\n  fit_source: train\n  run_source: test\n")
    open(path, "w").write("".join(o))
    print("wrote", path)


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    cmd = argv[1]
    if cmd == "measures":
        print("\n".join(measures(argv[2])))
        return 0
    if cmd == "tables":
        tables(argv[2])
        return 0
    if cmd == "check":
        return check(argv[2])
    if cmd == "gen-knn":
        gen_knn()
        return 0
    if cmd == "gen-network":
        gen_network()
        return 0
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
