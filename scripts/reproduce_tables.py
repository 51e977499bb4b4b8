#!/usr/bin/env python3
"""The thesis' tables from homesight sweeps, beside the thesis' own (scripts/reproduce.sh; docs/reproduce.md).

Subcommands (Python 3, standard library only):

  measures NAME        print the `--measure` options of sweep NAME (segmentation, knn, network)
  tables OUT [--thesis DIR]
                       read OUT/sweeps/<name>/table.csv and the thesis' tables DIR/table_<id>.csv, write
                       OUT/table_<id>.csv and .md for every thesis table (each row of ours beside the
                       thesis' row of the same configuration: ours | thesis | delta) and OUT/summary.md
  check OUT [--thesis DIR]
                       every row of ours has its thesis row (an error otherwise), the thesis' rows we did
                       not run are listed, the files under OUT are what the sweeps and DIR give now, values
                       are sane; exit 1 with one line per error (reproduce.sh runs it after `tables`)
  grid NAME            print the `--grid` options of sweep NAME, one word a line (knn: the thesis'
                       feature sizes x metrics; the other sweeps have none)

--thesis DIR defaults to <project root>/../shared/thesis; without it `tables` and `check` stop with
a message naming the path (our numbers are only meaningful beside the thesis').
"""
import csv
import glob
import io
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

# Table 6.3 (the thesis' selection, as pipelines/demo.yaml and pipelines/thesis/knn.yaml state it).
THESIS_SELECTION = ("squared_chord", 5, 16, 32)

VIEW_KEYS = ["recall", "strict_recall", "ties", "unknown", "micro.precision"]
# Beside the thesis' columns: the number of labels per answer, the ties as a count, the views and
# objects a share is of (the captions' counts) and the objects with a view recognised.
COUNT_KEYS = ["avg_labels", "counts.ties", "views", "objects", "object_recall"]
MAP_KEYS = ["map_recall", "map_precision", "correct_objects", "map_objects"]
# pipelines/demo.yaml's eval.recognition measures, for the row below Table 6.3.
DEMO_KEYS = ["views", "objects", "recall", "strict_recall", "unknown", "background", "correct_objects",
             "map_objects", "labelled_objects", "true_objects", "map_recall", "map_precision"]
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
        a.append("samples")    # the scenes (Table 4.2's caption)
        for m in SEG_METHODS:
            for measure in ["", "in_range."]:
                for kind in ["precision", "recall"]:
                    for c in SEG_CLASSES:
                        a.append("eval_%s.%s%s.%s" % (m, measure, kind, c))
            a.append("eval_%s.ms_per_frame.mean" % m)
    elif name == "knn":
        # One point per configuration (grid() below): each classifier alone, their majority and
        # its sector fusion.
        for f in KNN_FEATURES:
            for k in ["recall", "strict_recall", "ties", "unknown"] + COUNT_KEYS:
                a.append("eval_%s.%s" % (f, k))
        for k in VIEW_KEYS + COUNT_KEYS + MAP_KEYS:
            a.append("eval.%s" % k)
        a.append("sec.recall.multi_view")
    elif name == "network":
        for c in NET_COMBOS:
            n = "_".join(c)
            for k in ["recall", "views", "objects"]:
                a.append("eval_%s.%s" % (n, k))
            for k in MAP_KEYS:
                a.append("eval_%s.%s" % (n, k))
            a.append("pos_%s.recall.multi_view" % n)
    elif name == "demo":
        for k in DEMO_KEYS:
            a.append("recognition.%s" % k)
        a.append("sectors.recall.multi_view")
    else:
        raise SystemExit("unknown sweep %r" % name)
    return a


# ----------------------------------------------------------------------------------------------
# the knn sweep's grid (pipelines/thesis/knn.yaml's nodes)

KNN_FEATURES = ["sprh", "opp", "trgb"]
KNN_AXES = [("sprh.angle_bins+sprh.distance_bins", SPRH), ("opp.bins", OPP), ("trgb.bins", TRGB),
            ("knn_sprh.metric+knn_opp.metric+knn_trgb.metric", METRICS)]


def grid(name):
    """The `--grid` options of sweep NAME, as separate words (the other sweeps have none)."""
    if name != "knn":
        return []
    return [w for t, vs in KNN_AXES for w in ("--grid", "%s=%s" % (t, ",".join(str(v) for v in vs)))]


def knn_wide(rows, preset):
    """The knn sweep's points of one test set as one row, keyed as the thesis' configurations:
    eval_s<S>_o<O>_t<T>_<metric>.*, sec_s..._<metric>.*, eval_<feature><size>_<metric>.*."""
    wide = {}
    for r in rows:
        if r.get("test.preset") != preset:
            continue
        s, o, t, m = (r[a] for a, _ in KNN_AXES)
        c = combo_id(int(s), int(o), int(t), m)
        size = {"sprh": s, "opp": o, "trgb": t}
        for col, v in r.items():
            node, _, key = col.partition(".")
            if node == "eval":
                wide["eval_%s.%s" % (c, key)] = v
            elif node == "sec":
                wide["sec_%s.%s" % (c, key)] = v
            elif node.startswith("eval_") and node[5:] in size:
                wide["eval_%s%s_%s.%s" % (node[5:], size[node[5:]], m, key)] = v
            elif "." not in col and col not in wide:
                wide[col] = v
    if not wide:
        raise SystemExit("no sweep point with test.preset=%s in the knn sweep" % preset)
    return wide


# ----------------------------------------------------------------------------------------------
# reading sweeps

def read_sweep(out, name):
    """The rows (one per point) of OUT/sweeps/NAME/table.csv."""
    path = os.path.join(out, "sweeps", name, "table.csv")
    if not os.path.exists(path):
        raise SystemExit("reproduce_tables.py: %s not found: sweep %s has not run (scripts/reproduce.sh)" % (path, name))
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_optional_sweep(out, name):
    """The first row of OUT/sweeps/NAME/table.csv, or None when that sweep has not run."""
    path = os.path.join(out, "sweeps", name, "table.csv")
    if not os.path.exists(path):
        return None
    rows = read_sweep(out, name)
    return rows[0] if rows else None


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


def mean(xs):
    xs = [x for x in xs if x is not None]
    return sum(xs) / len(xs) if xs else None


# ----------------------------------------------------------------------------------------------
# the thesis' published tables (../shared/thesis: one CSV per table, README.md and NOTES.md there)

DEFAULT_THESIS = os.path.join(ROOT, "..", "shared", "thesis")
THESIS_DIST = {"l2": "L2", "chi2": "chi2", "jeffreys": "Jeffreys", "squared_chord": "squared-chord"}
# Tables 6.2 and 6.3 print the same twelve "notable" configurations (three per metric).
NOTABLE = [("l2", 3, 8, 16), ("l2", 3, 8, 32), ("l2", 4, 16, 8),
           ("chi2", 3, 16, 8), ("chi2", 3, 16, 16), ("chi2", 5, 16, 32),
           ("jeffreys", 4, 8, 8), ("jeffreys", 4, 8, 32), ("jeffreys", 5, 16, 32),
           ("squared_chord", 3, 16, 8), ("squared_chord", 5, 8, 32), ("squared_chord", 5, 16, 32)]
# Our rows the thesis has no row for, on purpose (any other unpaired row of ours is an error).
OURS_ONLY = {
    ("4_2", ("pcl_stock",)): "our baseline (the same chain in stock PCL classes); the thesis compares with the "
                             "MRF segmentation [17] instead",
    ("4_2", ("pcl_organized",)): "our baseline (PCL's organized multi-plane segmentation); the thesis compares with "
                                 "the MRF segmentation [17] instead",
    ("4_2", ("Geometric, strict",)): "our stricter measure of the same labels: every measured pixel counts, those "
                                     "beyond the 3 m range too, and an object the rejection dropped (§4.3.6) is "
                                     "missed",
}
# Thesis rows we cannot run at any scale, with the reason (others unpaired: "not run at this scale").
NOT_RUN_WHY = {"4_2": "not run: the MRF segmentation [17] is not implemented here"}
HEADLINE_COUNTS = {"offline": "offline dataset examples", "offline_objects": "offline dataset objects",
                   "online": "online dataset examples", "online_objects": "online dataset objects",
                   "segmentation": "segmentation dataset size"}


class Thesis:
    """The CSVs of the thesis directory, read on demand; a missing directory or file is fatal."""

    def __init__(self, path):
        self.path = os.path.normpath(os.path.abspath(path))
        if not os.path.isdir(self.path):
            raise SystemExit(
                "reproduce_tables.py: the thesis' tables are not at %s (expected one CSV per table, "
                "table_4_2.csv ... table_A_12.csv and headline.csv; give the directory with --thesis DIR). Our "
                "tables are printed beside the thesis' values and are meaningless without them." % self.path)
        self._tables = {}
        self._captions = None

    def file(self, tid):
        return os.path.join(self.path, "table_%s.csv" % tid)

    def rows(self, tid):
        """[(line number in the file, {column: cell as printed})]"""
        if tid not in self._tables:
            p = self.file(tid)
            if not os.path.exists(p):
                raise SystemExit("reproduce_tables.py: %s not found (the thesis' Table %s)" % (p, tid.replace("_", ".")))
            with open(p, newline="") as f:
                rd = csv.DictReader(f)
                # A short row's missing cells read as empty; a long row's extra cells are dropped.
                self._tables[tid] = [(i + 2, {k: (v or "").strip() for k, v in r.items() if isinstance(k, str)})
                                     for i, r in enumerate(rd)]
        return self._tables[tid]

    def caption(self, tid):
        """Table X's caption from README.md's file list, or "" when the README has none."""
        if self._captions is None:
            self._captions = {}
            p = os.path.join(self.path, "README.md")
            if os.path.exists(p):
                for line in open(p):
                    cells = [c.strip() for c in line.strip().strip("|").split("|")]
                    if len(cells) >= 3 and cells[0].startswith("`table_") and cells[0].endswith(".csv`"):
                        self._captions[cells[0][7:-5]] = cells[2]
        return self._captions.get(tid, "")

    def headline(self, key):
        """A count quoted in the thesis' text (headline.csv), or None."""
        p = os.path.join(self.path, "headline.csv")
        if not os.path.exists(p):
            return None
        for r in csv.DictReader(open(p, newline="")):
            if r.get("figure") == HEADLINE_COUNTS[key]:
                return num(r.get("value"))
        return None


def tnum(cell):
    return num(cell) if cell not in (None, "") else None


# ----------------------------------------------------------------------------------------------
# comparisons: our rows beside the thesis' rows of the same configuration

class Measure:
    """One quantity of a table. kind: pct (ours | thesis | Δ, in points; counted in the headline),
    ours (ours only), pair (ours | thesis), ties (count and share, ours | thesis), ms (ours | thesis)."""

    def __init__(self, name, label, kind, thesis=None, fmt="%.1f", of=None):
        self.name, self.label, self.kind, self.thesis, self.fmt = name, label, kind, thesis, fmt
        # Counts of objects: (our value naming the number of objects, the thesis' number), shown "k of N".
        self.of = of
        # A percentage (0-100): the compared rates and our strict recall; not avg labels, counts, ms.
        self.percent = kind == "pct" or name.endswith("strict_recall")

    def csv_header(self):
        n = self.name
        if self.kind == "pct":
            return ["ours_" + n, "thesis_" + n, "delta_" + n]
        if self.kind == "ours":
            return ["ours_" + n]
        if self.kind == "ties":
            return ["ours_" + n, "ours_%s_pct" % n, "thesis_" + n, "thesis_%s_pct" % n]
        return ["ours_" + n, "thesis_" + n]

    def md_header(self):
        if self.kind == "pct":
            return ["ours " + self.label, "thesis " + self.label, "Δ " + self.label]
        if self.kind == "ours":
            return ["ours " + self.label]
        return ["ours " + self.label, "thesis " + self.label]


class Row:
    def __init__(self, key, ours=None, status="paired"):
        self.key = key          # thesis' vocabulary, e.g. ("L2", "3x3", "8x8", "16")
        self.ours = ours        # {measure name: number or None}; None for a thesis row we did not run
        self.thesis = None      # {column: cell as printed}
        self.line = None        # its line in the thesis' CSV
        self.status = status    # paired | ours_only | no_thesis | not_run
        self.notes = []         # footnotes
        self.key_note = {}      # key column -> text shown beside our key (an unreadable thesis key cell)


class Comparison:
    def __init__(self, tid, title, key_cols, key_labels, measures, explain, scale):
        self.tid, self.title = tid, title
        self.key_cols, self.key_labels = key_cols, key_labels
        self.measures, self.explain = measures, explain
        self.scale = [text for text, _ in scale]          # the caption's lines on the scales
        self.examples = [n for _, n in scale]             # our counts of examples (views, scenes)
        self.rows = []
        self.problems = []      # errors: the check fails on them
        self.info = []          # rows not run, rows of ours only (listed, not errors)

    @property
    def label(self):
        return "Table " + self.tid.replace("_", ".")

    def thesis_value(self, m, row):
        """(cell as shown, number) of measure m in the row's thesis cells."""
        if row.thesis is None or m.thesis is None:
            return None, None
        if callable(m.thesis):
            return m.thesis(row.thesis)
        cell = row.thesis.get(m.thesis, "")
        return cell, tnum(cell)

    def deltas(self):
        """[(row, measure, ours, thesis)] for every pct cell where both have a number."""
        d = []
        for r in self.rows:
            if r.status != "paired":
                continue
            for m in self.measures:
                if m.kind != "pct":
                    continue
                o = r.ours.get(m.name)
                _, t = self.thesis_value(m, r)
                if o is not None and t is not None:
                    d.append((r, m, o, t))
        return d


def pair_rows(cmp, thesis, tid=None):
    """Match our rows (cmp.rows, keyed in the thesis' vocabulary) with the rows of the thesis' CSV
    on cmp.key_cols. A thesis row with an empty (unreadable) key cell goes to the one row of ours
    left unmatched that agrees on its other key cells — its place in the grid (NOTES.md) — and is
    footnoted; our rows left over are errors, the thesis' left over are listed as not run."""
    tid = tid or cmp.tid
    rows = thesis.rows(tid)
    path = thesis.file(tid)
    missing_cols = [c for c in cmp.key_cols if rows and c not in rows[0][1]]
    if missing_cols:
        cmp.problems.append("%s: %s has no column %s" % (cmp.label, path, ", ".join(missing_cols)))
        return
    full, partial = {}, []
    for line, r in rows:
        k = tuple(r[c] for c in cmp.key_cols)
        if "" in k:
            partial.append((line, r, k))
        elif k in full:
            cmp.problems.append("%s: %s:%d repeats the row %s of line %d" % (cmp.label, path, line, "/".join(k),
                                                                             full[k][0]))
        else:
            full[k] = (line, r)
    ours = {r.key: r for r in cmp.rows}
    used = set()
    for k, r in ours.items():
        if k in full:
            r.line, r.thesis = full[k]
            used.add(full[k][0])
    left = [k for k in ours if ours[k].thesis is None]
    unpairable = set()
    for line, tr, k in partial:
        cands = [o for o in left if all(a == "" or a == b for a, b in zip(k, o))]
        blank = [c for c, a in zip(cmp.key_cols, k) if a == ""]
        if len(cands) != 1:
            cmp.problems.append("%s: %s:%d has no readable %s and fits %d of our rows (%s): cannot pair it" % (
                cmp.label, path, line, "/".join(blank), len(cands), ", ".join("/".join(c) for c in cands) or "none"))
            unpairable.add(line)
            continue
        r = ours[cands[0]]
        r.line, r.thesis = line, tr
        used.add(line)
        left.remove(cands[0])
        for c in blank:
            r.key_note[c] = "thesis: —"
        r.notes.append("The thesis' %s cell of this row is unreadable in its source (%s line %d is empty; "
                       "NOTES.md): the row is paired by its place in the grid, the only %s missing from its "
                       "block." % (", ".join(blank), os.path.basename(path), line, " / ".join(blank)))
    for k in left:
        r = ours[k]
        why = OURS_ONLY.get((cmp.tid, k))
        if why:
            r.status = "ours_only"
            r.notes.append("No thesis row: " + why + ".")
            cmp.info.append("%s: our row %s has no thesis row: %s" % (cmp.label, "/".join(k), why))
        else:
            r.status = "no_thesis"
            r.notes.append("No thesis row for this configuration in %s: an error (reproduce_tables.py check)." %
                           os.path.basename(path))
            cmp.problems.append("%s: our row %s has no thesis row in %s" % (cmp.label, "/".join(k), path))
    for line, tr in rows:
        if line in used or line in unpairable:
            continue
        k = tuple(tr.get(c, "") for c in cmp.key_cols)
        r = Row(k, None, "not_run")
        r.line, r.thesis = line, tr
        why = NOT_RUN_WHY.get(cmp.tid, "not run at this scale")
        r.notes.append(why[0].upper() + why[1:] + ".")
        cmp.rows.append(r)
        cmp.info.append("%s: thesis row %s (%s:%d) %s" % (cmp.label, "/".join(k) or "?", path, line, why))
    # Thesis cells that could not be read.
    for r in cmp.rows:
        if r.thesis is None:
            continue
        for m in cmp.measures:
            if isinstance(m.thesis, str) and r.thesis.get(m.thesis, None) == "":
                r.notes.append("The thesis' %s cell of this row is unreadable in its source (%s line %d; NOTES.md)." %
                               (m.thesis, os.path.basename(path), r.line))


def cross_check(cmp, others, columns):
    """Footnote the rows of a "notable results" table (6.2, 6.3) whose thesis cells differ from the
    appendix table's for the same configuration (the thesis disagrees with itself; NOTES.md).
    others: {our key: (appendix Comparison, its Row)}; columns: [(this table's column, appendix column)]."""
    for r in cmp.rows:
        if r.thesis is None or r.key not in others:
            continue
        acmp, ar = others[r.key]
        if ar.thesis is None:
            continue
        diff = []
        for c, ac in columns:
            a, b = tnum(r.thesis.get(c, "")), tnum(ar.thesis.get(ac, ""))
            if a is not None and b is not None and a != b:
                diff.append("%s %s (here %s)" % (ac, ar.thesis[ac], r.thesis[c]))
        if diff:
            r.notes.append("The thesis disagrees with itself: %s prints %s for this configuration (NOTES.md)." %
                           (acmp.label, ", ".join(diff)))


# ----------------------------------------------------------------------------------------------
# the comparisons, one per thesis table

def size2(n):
    return "%dx%d" % (n, n)


def combo_key(m, s, o, t):
    return (THESIS_DIST[m], size2(s), size2(o), str(t))


def uni_key(f, m):
    """Table 6.1's key (feature, size, distance) of our classifier f (sprh3, opp16, trgb8) and metric m."""
    base = f.rstrip("0123456789")
    n = int(f[len(base):])
    return ({"opp": "oppco"}.get(base, base), str(n) if base == "trgb" else size2(n), THESIS_DIST[m])


def span(xs):
    """The one count a set of evals agree on (the largest, should they differ), or None."""
    xs = sorted(set(as_int(x) for x in xs if x is not None))
    return xs[-1] if xs else None


def scale_line(what, ours_n, ours_objects, thesis_n, thesis_objects, ours_unit, thesis_unit):
    """(The caption's line on the number of examples — both counts, and whether they differ —, our count.)"""
    def phrase(n, objects, unit):
        s = "–" if n is None else "{:,}".format(int(n))
        s += " " + unit
        if objects is not None:
            s += " of %d objects" % objects
        return s
    same = ours_n is not None and thesis_n is not None and int(ours_n) == int(thesis_n) and \
        (thesis_objects is None or ours_objects == thesis_objects)
    return ("Scale%s: ours %s, the thesis %s%s." % (
        " (%s)" % what if what else "", phrase(ours_n, ours_objects, ours_unit),
        phrase(thesis_n, thesis_objects, thesis_unit),
        " (the same)" if same else " — not the same scale: compare rates, not counts"), ours_n)


def ties_of(total):
    def f(tr, col="ties"):
        c = tr.get(col, "")
        n = tnum(c)
        if n is None:
            return "—", None
        return c, (n, None if not total else 100.0 * n / total)
    return f


RECALL_EXPLAIN = (
    "**Recall** counts a view as recognised when the answer contains its label, a tie included: the thesis' "
    "measure (§6.4.2; its answers hold several labels on average — the avg labels column), so that is the "
    "column compared. **Strict** recall asks for the right label alone (ours only: the thesis does not print "
    "it). Δ = ours − thesis, in points. Ties: views answered with several labels, count (share of the views).")


def build(out, thesis):
    """Every comparison (in the order of the thesis), from the sweeps under OUT and the thesis' CSVs."""
    meta = {}
    mp = os.path.join(out, "reproduce.json")
    if os.path.exists(mp):
        meta = json.load(open(mp))
    th_off, th_on = thesis.headline("offline"), thesis.headline("online")
    th_off_obj, th_on_obj = thesis.headline("offline_objects"), thesis.headline("online_objects")
    th_off, th_on = th_off or 21411, th_on or 141      # the captions' counts when headline.csv lacks them
    th_on_obj = th_on_obj or 20
    cmps = {}

    def g(row, key):
        return num(row.get(key))

    # ---- Table 4.2 -----------------------------------------------------------------------------
    seg = read_sweep(out, "segmentation")[0]
    order = ["wall", "floor", "object"]   # the thesis' column order

    def thesis_ms(tr):
        v, u = tnum(tr.get("run_time_per_image", "")), tr.get("run_time_unit", "")
        if v is None:
            return "—", None
        return "%s %s" % (tr["run_time_per_image"], u), v * {"ms": 1.0, "s": 1000.0}.get(u, float("nan"))

    ms = [Measure("%s_%s" % (k, c), "%s %s" % (c, k[0].upper()), "pct", "%s_%s_pct" % (k, c))
          for k in ("precision", "recall") for c in order]
    ms.append(Measure("ms_per_frame", "ms/frame", "ms", thesis_ms, fmt="%.0f"))
    cmp = Comparison("4_2", "segmentation: pixel-wise micro-average precision (P) and recall (R) of wall, floor "
                     "and object (%), time per frame", ["method"], ["method"], ms,
                     "Ours: the in-range measure of eval.segmentation, the thesis' labels \"floor\", \"wall\" "
                     "and \"object\" over the points the distance filter keeps (§4.3.2, 3 m): every candidate, "
                     "kept or rejected, is \"object\". The thesis does not say which pixels it counted; its 65 % "
                     "object precision means clutter was labelled object, as here. The strict measure (every "
                     "measured pixel; only kept candidates are object) is the row Geometric, strict. ms/frame: "
                     "the segmentation node alone, on this machine's load; the thesis' run times are as printed "
                     "(300 ms, 2 s).",
                     [scale_line("", num(seg.get("samples")), None, thesis.headline("segmentation") or 70, None,
                                 "simulated scenes", "point clouds")])
    names = {"geometric": "Geometric"}
    def seg_row(name, m, measure):
        vals = {"%s_%s" % (k, c): pct(num(seg.get("eval_%s.%s%s.%s" % (m, measure, k, c))))
                for k in ("precision", "recall") for c in order}
        vals["ms_per_frame"] = num(seg.get("eval_%s.ms_per_frame.mean" % m))
        cmp.rows.append(Row((name,), vals))

    for m in SEG_METHODS:
        seg_row(names.get(m, m), m, "in_range.")
        if m == "geometric":
            seg_row("Geometric, strict", m, "")
    pair_rows(cmp, thesis)
    cmps["4_2"] = cmp

    # ---- Table 5.1 -----------------------------------------------------------------------------
    net = read_sweep(out, "network")
    noff = row_for(net, **{"test.preset": "offline"})
    nonl = row_for(net, **{"test.preset": "online"})
    ids = ["_".join(c) for c in NET_COMBOS]
    cmp = Comparison("5_1", "network (§5.6 protocol): recognition rate (%) per combination of features",
                     ["features"], ["features"],
                     [Measure("offline", "offline", "pct", "offline_pct"),
                      Measure("single_view_online", "single view online", "pct", "single_view_online_pct"),
                      Measure("multi_view_online", "multi-view online", "pct", "multi_view_online_pct")],
                     "A softmax answers one label, so recall = strict recall = accuracy over the views; the thesis "
                     "prints whole percentages. Multi-view: views whose object's position-fused label is right "
                     "(§5.5, multiview.position).",
                     [scale_line("offline", span([g(noff, "eval_%s.views" % n) for n in ids]),
                                 span([g(noff, "eval_%s.objects" % n) for n in ids]), th_off, th_off_obj,
                                 "test views", "point clouds"),
                      scale_line("online", span([g(nonl, "eval_%s.views" % n) for n in ids]),
                                 span([g(nonl, "eval_%s.objects" % n) for n in ids]), th_on, th_on_obj,
                                 "views", "views")])
    for c, n in zip(NET_COMBOS, ids):
        cmp.rows.append(Row(("+".join(c),), {
            "offline": pct(g(noff, "eval_%s.recall" % n)),
            "single_view_online": pct(g(nonl, "eval_%s.recall" % n)),
            "multi_view_online": pct(g(nonl, "pos_%s.recall.multi_view" % n))}))
    pair_rows(cmp, thesis)
    cmps["5_1"] = cmp

    # ---- chapter 6 -----------------------------------------------------------------------------
    knn = read_sweep(out, "knn")
    off, onl = knn_wide(knn, "offline"), knn_wide(knn, "online")

    def view_values(row, node):
        objects, orec = g(row, "%s.objects" % node), g(row, "%s.object_recall" % node)
        ties, share = g(row, "%s.counts.ties" % node), g(row, "%s.ties" % node)
        return {"recall": pct(g(row, "%s.recall" % node)), "strict_recall": pct(g(row, "%s.strict_recall" % node)),
                "avg_labels": g(row, "%s.avg_labels" % node),
                "ties": None if ties is None else (as_int(ties), pct(share)),
                "object_recall": None if objects is None or orec is None else as_int(orec * objects),
                "views": g(row, "%s.views" % node), "objects": objects}

    uni_nodes = ["eval_%s_%s" % (f, m) for f in FEATURES_CH6 for m in METRICS]
    combo_nodes = ["eval_" + combo_id(s, o, t, m) for (s, o, t) in COMBOS for m in METRICS]
    off_scale = scale_line("offline", span([g(off, n + ".views") for n in combo_nodes + uni_nodes]),
                           span([g(off, n + ".objects") for n in combo_nodes + uni_nodes]), th_off, th_off_obj,
                           "test views", "examples")
    on_scale = scale_line("online", span([g(onl, n + ".views") for n in combo_nodes]),
                          span([g(onl, n + ".objects") for n in combo_nodes]), th_on, th_on_obj,
                          "views", "views")

    def offline_measures():
        return [Measure("recall", "recall", "pct", "recall_pct"),
                Measure("strict_recall", "strict", "ours"),
                Measure("avg_labels", "avg labels", "pair", "avg_labels", fmt="%.2f"),
                Measure("ties", "ties", "ties", ties_of(th_off))]

    def online_measures():
        return [Measure("recall", "recall", "pct", "recall_pct"),
                Measure("strict_recall", "strict", "ours"),
                Measure("avg_labels", "avg labels", "ours", fmt="%.2f"),
                Measure("ties", "ties", "ties", ties_of(th_on)),
                Measure("object_recall", "object recall", "pair", "object_recall", fmt="%.0f",
                        of=("objects", th_on_obj))]

    def multi_measures():
        return [Measure("recall", "multi-view recall", "pct", "recall_pct"),
                Measure("correct_objects", "correct objects", "pair", "correct_objects", fmt="%.0f",
                        of=("objects", th_on_obj)),
                Measure("map_objects", "map objects", "ours", fmt="%.0f")]

    def multi_values(c):
        return {"recall": pct(g(onl, "sec_%s.recall.multi_view" % c)),
                "correct_objects": as_int(g(onl, "eval_%s.correct_objects" % c)),
                "map_objects": as_int(g(onl, "eval_%s.map_objects" % c)),
                "objects": as_int(g(onl, "eval_%s.objects" % c))}

    multi_explain = ("Multi-view recall: share of the online views whose object's fused label (multiview.sectors, "
                     "§6.3.4) is right — one label, so no ties to count. Correct objects: map objects labelled "
                     "right and unambiguously (the thesis' of its 20 objects); map objects: how many our map holds.")

    # Table 6.1: one feature, offline.
    cmp = Comparison("6_1", "nearest neighbour, one feature, offline: recall (%), average number of labels, ties",
                     ["feature", "size", "distance"], ["feature", "size", "distance"], offline_measures(),
                     RECALL_EXPLAIN, [off_scale])
    for base in ("sprh", "opp", "trgb"):          # the thesis' order: feature, metric, size
        for m in METRICS:
            for f in [f for f in FEATURES_CH6 if f.rstrip("0123456789") == base]:
                cmp.rows.append(Row(uni_key(f, m), view_values(off, "eval_%s_%s" % (f, m))))
    pair_rows(cmp, thesis)
    cmps["6_1"] = cmp

    # Tables A.1-A.12: the 18 combinations per metric.
    combo_cols = ["distance", "sprh", "oppco", "trgb"]
    combo_labels = ["distance", "SPRH", "OppCo", "TRGB"]
    appendix = {}   # (kind, our key) -> (Comparison, Row)
    for m in METRICS:
        for kind, tid, what, measures_, values, scale, explain in [
                ("offline", A_OFFLINE[m], "offline", offline_measures(), lambda c: view_values(off, "eval_" + c),
                 off_scale, RECALL_EXPLAIN),
                ("online", A_ONLINE[m], "online without multi-view fusion", online_measures(),
                 lambda c: view_values(onl, "eval_" + c), on_scale,
                 RECALL_EXPLAIN + " Object recall: objects with at least one view recognised."),
                ("multi", A_MULTI[m], "online with multi-view fusion", multi_measures(), multi_values, on_scale,
                 multi_explain)]:
            cmp = Comparison(tid, "majority of three nearest neighbours, %s distance, %s" % (METRIC_NAMES[m], what),
                             combo_cols, combo_labels, measures_, explain, [scale])
            for (s, o, t) in COMBOS:
                r = Row(combo_key(m, s, o, t), values(combo_id(s, o, t, m)))
                cmp.rows.append(r)
                appendix[(kind, r.key)] = (cmp, r)
            pair_rows(cmp, thesis)
            cmps[tid] = cmp

    # Table 6.2: the thesis' notable offline configurations.
    cmp = Comparison("6_2", "notable multi-modal offline results (majority of three nearest neighbours)",
                     combo_cols, combo_labels, offline_measures(), RECALL_EXPLAIN, [off_scale])
    for (m, s, o, t) in NOTABLE:
        cmp.rows.append(Row(combo_key(m, s, o, t), view_values(off, "eval_" + combo_id(s, o, t, m))))
    pair_rows(cmp, thesis)
    cross_check(cmp, {k: v for (kind, k), v in appendix.items() if kind == "offline"},
                [("recall_pct", "recall_pct"), ("avg_labels", "avg_labels"), ("ties", "ties")])
    cmps["6_2"] = cmp

    # Table 6.3: the same configurations online, single view and multi-view.
    cmp = Comparison("6_3", "notable online results: single view (without fusion) and multi-view (sectors)",
                     combo_cols, combo_labels,
                     [Measure("single_view_recall", "single-view recall", "pct", "single_view_recall_pct"),
                      Measure("single_view_strict_recall", "single-view strict", "ours"),
                      Measure("single_view_ties", "single-view ties", "ties",
                              lambda tr: ties_of(th_on)(tr, "single_view_ties")),
                      Measure("single_view_object_recall", "object recall", "pair", "single_view_object_recall",
                              fmt="%.0f", of=("objects", th_on_obj)),
                      Measure("multi_view_recall", "multi-view recall", "pct", "multi_view_recall_pct"),
                      Measure("multi_view_correct_objects", "correct objects", "pair", "multi_view_correct_objects",
                              fmt="%.0f", of=("objects", th_on_obj))],
                     RECALL_EXPLAIN + " " + multi_explain, [on_scale])
    for (m, s, o, t) in NOTABLE:
        c = combo_id(s, o, t, m)
        v = view_values(onl, "eval_" + c)
        mv = multi_values(c)
        cmp.rows.append(Row(combo_key(m, s, o, t), {
            "single_view_recall": v["recall"], "single_view_strict_recall": v["strict_recall"],
            "single_view_ties": v["ties"], "single_view_object_recall": v["object_recall"],
            "multi_view_recall": mv["recall"], "multi_view_correct_objects": mv["correct_objects"],
            "objects": v["objects"]}))
    pair_rows(cmp, thesis)
    cross_check(cmp, {k: v for (kind, k), v in appendix.items() if kind == "online"},
                [("single_view_recall_pct", "recall_pct"), ("single_view_ties", "ties"),
                 ("single_view_object_recall", "object_recall")])
    cross_check(cmp, {k: v for (kind, k), v in appendix.items() if kind == "multi"},
                [("multi_view_recall_pct", "recall_pct"), ("multi_view_correct_objects", "correct_objects")])
    cmp.demo_row = read_optional_sweep(out, "demo")
    cmp.extra = demo_section(cmp.demo_row, thesis, th_on_obj)
    cmps["6_3"] = cmp

    for tid, c in cmps.items():
        c.thesis_caption = thesis.caption(tid)
    ordered = ["4_2", "5_1", "6_1", "6_2", "6_3"] + ["A_%d" % i for i in range(1, 13)]
    return [cmps[t] for t in ordered], meta, (off, onl, noff, nonl)


# ----------------------------------------------------------------------------------------------
# rendering

def demo_section(row, thesis, th_on_obj):
    """Markdown lines: our own classifier (pipelines/demo.yaml) on the same online room, beside
    the thesis' best online results (Table 6.3's highest multi-view recall and most correct
    objects); [] when the demo sweep has not run."""
    if row is None:
        return []

    def g(k):
        return num(row.get("recognition." + k))
    rows = [r for _, r in thesis.rows("6_3")]
    best_obj = max(rows, key=lambda r: tnum(r.get("multi_view_correct_objects", "")) or -1)
    best_mv = max(rows, key=lambda r: tnum(r.get("multi_view_recall_pct", "")) or -1)

    def config(r):
        return "%s, SPRH %s, OppCo %s, TRGB %s" % (r["distance"], r["sprh"], r["oppco"], r["trgb"])
    true_obj, map_recall = g("true_objects"), g("map_recall")
    found = None if true_obj is None or map_recall is None else round(map_recall * true_obj)

    def thesis_row(what, r):
        right = tnum(r.get("multi_view_correct_objects", ""))
        return "| thesis, %s (%s) | — (recall %s, ties counted) | %s | %s of %d | %s %% | — |" % (
            what, config(r), r.get("single_view_recall_pct", "—"), r.get("multi_view_recall_pct", "—"),
            r.get("multi_view_correct_objects", "—"), th_on_obj,
            fmt_num(None if right is None else 100.0 * right / th_on_obj, "%.0f"))
    s = ["", "#### Beyond the thesis: our classifier on the same room", "",
         "`pipelines/demo.yaml` (docs/recognition-quality.md): SPRH 5×5 over every training view and its "
         "border-cut copies, Lowe's ratio test (0.8) for shape's answer, opponent colour choosing among "
         "shape's 3 nearest objects where shape cannot decide, sectors with `min_views: 2`; its own "
         "segmentation limits (4.5 m, no border margin). Learnt from the same training objects, run on "
         "the online room above. Objects labelled right: objects of the room seen by the tour with at "
         "least one map object carrying their label alone (`eval.recognition`'s map_recall × true_objects; "
         "the thesis' correct objects of its 20); map precision: labelled map objects that are right.", "",
         "| | single-view strict recall | multi-view recall | objects labelled right on the map | share | "
         "map precision |",
         "|---|---|---|---|---|---|",
         "| **ours, `pipelines/demo.yaml`** | %s | %s | **%s of %s** | **%s %%** | %s (%s of %s) |" % (
             fmt_num(pct(g("strict_recall"))), fmt_num(pct(num(row.get("sectors.recall.multi_view")))),
             fmt_num(found, "%.0f"), fmt_num(true_obj, "%.0f"), fmt_num(pct(map_recall), "%.0f"),
             fmt_num(g("map_precision"), "%.2f"), fmt_num(g("correct_objects"), "%.0f"),
             fmt_num(g("labelled_objects"), "%.0f")),
         thesis_row("most correct objects", best_obj)]
    if best_mv is not best_obj:
        s.append(thesis_row("highest multi-view recall", best_mv))
    return s


def fmt_num(x, f="%.1f"):
    return "–" if x is None else (f % x).replace("-", "−")


def fmt_delta(x):
    return "–" if x is None else ("%+.1f" % x).replace("-", "−")


def csv_num(x):
    if x is None:
        return ""
    return "%.4f" % x if isinstance(x, float) else str(x)


def render(cmp, meta):
    """(csv text, md text) of one comparison."""
    notes = []   # footnote texts, numbered in order of appearance

    def mark(texts):
        ids = []
        for t in texts:
            if t not in notes:
                notes.append(t)
            ids.append(notes.index(t) + 1)
        return " ".join("[%d]" % i for i in ids)

    header = cmp.key_cols + [h for m in cmp.measures for h in m.csv_header()] + ["status", "notes"]
    lines = [header]
    md_rows = []
    for r in cmp.rows:
        cells, md = list(r.key), []
        for c, k in zip(cmp.key_cols, r.key):
            md.append(k + (" (%s)" % r.key_note[c] if c in r.key_note else ""))
        for m in cmp.measures:
            o = None if r.ours is None else r.ours.get(m.name)
            shown, t = cmp.thesis_value(m, r)
            if r.thesis is None:
                shown = "no thesis row" if r.status == "no_thesis" else "—"
            elif shown == "":
                shown = "—"
            ours_md = "not run" if r.status == "not_run" else None
            if m.kind == "pct":
                d = o - t if o is not None and t is not None else None
                cells += [csv_num(o), "" if t is None else r.thesis.get(m.thesis, ""), csv_num(d)]
                md += [ours_md or fmt_num(o, m.fmt), shown, "–" if ours_md else fmt_delta(d)]
            elif m.kind == "ours":
                cells += [csv_num(o)]
                md += [ours_md or fmt_num(o, m.fmt)]
            elif m.kind == "ties":
                on, osh = o if o is not None else (None, None)
                tn, tsh = t if t is not None else (None, None)
                cells += [csv_num(on), csv_num(osh), "" if tn is None else shown, csv_num(tsh)]
                md += [ours_md or ("–" if on is None else "%d (%s %%)" % (on, fmt_num(osh, "%.0f"))),
                       shown if tn is None else "%s (%s %%)" % (shown, fmt_num(tsh, "%.0f"))]
            else:  # pair, ms
                tcell = "" if t is None else (csv_num(t) if m.kind == "ms" else r.thesis.get(m.thesis, ""))
                cells += [csv_num(o), tcell]
                ours_shown = fmt_num(o, m.fmt)
                if m.of and o is not None:
                    n = r.ours.get(m.of[0])
                    ours_shown += "" if n is None else " of %d" % n
                    shown += "" if t is None or m.of[1] is None else " of %d" % m.of[1]
                md += [ours_md or ours_shown, shown]
        cells += [r.status, " ".join(r.notes)]
        lines.append(cells)
        n = mark(r.notes)
        k = len(cmp.key_cols) - 1
        md[k] = md[k] + (" " + n if n else "")
        md_rows.append(md)

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    for l in lines:
        w.writerow(l)

    mdh = cmp.key_labels + [h for m in cmp.measures for h in m.md_header()]
    s = ["### %s — %s, ours beside the thesis'\n" % (cmp.label, cmp.title)]
    if getattr(cmp, "thesis_caption", ""):
        s.append("Thesis: *%s*\n" % cmp.thesis_caption)
    sc = "  \n".join(cmp.scale)
    if meta.get("scale"):
        sc = "Our run: `--scale %s`. " % meta["scale"] + sc
    s.append(sc + "\n")
    s.append(cmp.explain + "\n")
    s.append("| " + " | ".join(mdh) + " |")
    s.append("|" + "|".join("---" for _ in mdh) + "|")
    for md in md_rows:
        s.append("| " + " | ".join(md) + " |")
    if notes:
        s.append("")
        for i, t in enumerate(notes):
            s.append("[%d] %s  " % (i + 1, t) if i + 1 < len(notes) else "[%d] %s" % (i + 1, t))
    s += getattr(cmp, "extra", [])
    return buf.getvalue(), "\n".join(s) + "\n"


def row_name(r):
    return "/".join(r.key)


def run_dirs(out):
    """Every run directory of the sweeps: points, batches and shared fits."""
    dirs = []
    for pattern in ("sweeps/*/points/*", "sweeps/*/batches/*"):
        dirs += sorted(d for d in glob.glob(os.path.join(out, pattern)) if os.path.isdir(d))
    return dirs


def fits_made(out, node_type):
    """Wall time (ms) of each fit of a node of `node_type` in this reproduction, by node name: the
    profile row of the run that fitted it (a state from the cache is not a fit). The run's own
    types come from its config.resolved.yaml."""
    fitted = {}
    for d in run_dirs(out):
        path = os.path.join(d, "profile.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            rows = json.load(f)
        for r in rows:
            if r.get("type") == node_type and r.get("state") == "fit" and r.get("fit_ms"):
                fitted[(d, r["node"])] = r["fit_ms"]
    return fitted


def state_bytes(out, sweep, prefix, want=None):
    """Bytes of the trained states (state/<node>.bin) of nodes named `prefix`* in one finished
    point of `sweep`, by node: the first whose parameters include every value of `want`
    (axis target -> value), else the first."""
    root = os.path.join(out, "sweeps", sweep)
    try:
        with open(os.path.join(root, "sweep.json")) as f:
            points = json.load(f).get("points", [])
    except (OSError, ValueError):
        points = []
    chosen = [p for p in points if want and all(p.get("params", {}).get(k) == v for k, v in want.items())]
    dirs = [os.path.join(root, "points", p["id"], "state") for p in chosen + points if "id" in p]
    dirs = [d for d in dirs if os.path.isdir(d)]
    if not dirs:
        return {}
    return {os.path.basename(f)[:-4]: os.path.getsize(f) for f in glob.glob(os.path.join(dirs[0], prefix + "*.bin"))}


def fmt_bytes(n):
    for unit, size in (("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= size:
            return "%.1f %s" % (n / size, unit)
    return "%d B" % n


def headline_block(by, meta, thesis, out=None):
    """The summary's lead: per headline figure of the thesis, ours, the thesis' and the difference."""
    def best(tid, key, thesis_col):
        rows = [r for r in by[tid].rows if r.ours is not None and r.ours.get(key) is not None]
        ours = max((r.ours[key] for r in rows), default=None)
        th = max((tnum(r.thesis.get(thesis_col, "")) or -1 for r in by[tid].rows if r.thesis is not None),
                 default=None)
        return ours, (None if th is None or th < 0 else th)

    def line(what, ours, th, unit="%", fmt="%.1f", note=""):
        d = None if ours is None or th is None else ours - th
        return "| %s | %s | %s | %s | %s |" % (
            what, "—" if ours is None else fmt_num(ours, fmt) + (" " + unit if unit else ""),
            "—" if th is None else fmt_num(th, fmt) + (" " + unit if unit else ""),
            "—" if d is None else fmt_delta(d), note)
    s = ["## Headline: ours, the thesis', the difference\n",
         "| figure | ours | thesis | Δ | how |", "|---|---|---|---|---|"]
    geo = [r for r in by["4_2"].rows if r.key == ("Geometric",) and r.ours is not None]
    if geo:
        r = geo[0]
        th = tnum((r.thesis or {}).get("recall_object_pct", "")) if r.thesis else None
        strict = [x for x in by["4_2"].rows if x.key == ("Geometric, strict",) and x.ours is not None]
        strict_note = ("; strict (every measured pixel, only kept candidates): %s %%" %
                       fmt_num(strict[0].ours.get("recall_object"))) if strict else ""
        s.append(line("segmentation, object recall (geometric)", r.ours.get("recall_object"), th, note=(
            "Table 4.2; ours pixel-wise within the 3 m range, every candidate counts" + strict_note)))
        _, th_ms = by["4_2"].thesis_value([m for m in by["4_2"].measures if m.name == "ms_per_frame"][0], r)
        s.append(line("segmentation, time per frame (geometric)", r.ours.get("ms_per_frame"), th_ms, "ms", "%.0f",
                      "Table 4.2; the segmentation node alone, on this run's machine and load"))
    for key, col, what in [("offline", "offline_pct", "network, offline (best combination)"),
                           ("single_view_online", "single_view_online_pct", "network, single view online (best)"),
                           ("multi_view_online", "multi_view_online_pct", "network, multi-view online (best)")]:
        o, t = best("5_1", key, col)
        s.append(line(what, o, t, note="Table 5.1, the best row of each side"))
    th_obj = thesis.headline("online_objects") or 20
    knn_best = max((r.ours.get("correct_objects") for tid in A_MULTI.values() for r in by[tid].rows
                    if r.ours is not None and r.ours.get("correct_objects") is not None), default=None)
    th_knn = max((tnum(r.thesis.get("correct_objects", "")) or -1 for tid in A_MULTI.values() for r in by[tid].rows
                  if r.thesis is not None), default=None)
    s.append(line("nearest neighbour (thesis' algorithm), objects labelled right on the map (best)", knn_best,
                  None if th_knn is None or th_knn < 0 else th_knn, "", "%.0f",
                  "Tables A.9–A.12 (of the thesis' %d objects); ours: map objects right" % th_obj))
    demo = getattr(by["6_3"], "demo_row", None)
    if demo is not None:
        seen, rec = num(demo.get("recognition.true_objects")), num(demo.get("recognition.map_recall"))
        right = None if seen is None or rec is None else round(rec * seen)
        s.append(line("our classifier (pipelines/demo.yaml), objects labelled right on the map", right,
                      None if th_knn is None or th_knn < 0 else th_knn, "", "%.0f",
                      "below Table 6.3: of the %s objects the tour sees (the thesis: of %d)" % (
                          fmt_num(seen, "%.0f"), th_obj)))
    if out is not None:
        mlp = fits_made(out, "classifiers.mlp")
        if mlp:
            slowest, total = max(mlp.values()) / 1000.0, sum(mlp.values()) / 1000.0
            s.append("| network training, one combination's networks (§5.6: 2 folds × 2 initialisations) | %.1f s "
                     "(slowest of %d; all: %.1f s) | 1 day a network | — | wall time of each fit on this run's "
                     "machine and load, the fits of a wave side by side (up to --threads at once, so a fit "
                     "shares the cores with another); alone, the four networks of the largest input take 2.7–2.9 s "
                     "on two threads (BENCHMARKS.md, bench_mlp); the thesis on one core (§5.6.4) |" % (slowest, len(mlp), total))
        nets = state_bytes(out, "network", "mlp_")
        # Table 6.3's selection: SPRH 5x5, opponent colour 16x16, transformed RGB 32, squared chord.
        knn = state_bytes(out, "knn", "knn_", {"sprh.angle_bins+sprh.distance_bins": 5, "opp.bins": 16,
                                               "trgb.bins": 32,
                                               "knn_sprh.metric+knn_opp.metric+knn_trgb.metric": "squared_chord"})
        demo = state_bytes(out, "demo", "knn_")
        parts = []
        if nets:
            parts.append("networks %s each (mean of %d)" % (fmt_bytes(sum(nets.values()) / len(nets)), len(nets)))
        if knn:
            parts.append("nearest neighbour, thesis' selection %s (%d features)" % (
                fmt_bytes(sum(knn.values())), len(knn)))
        if demo:
            parts.append("our classifier %s" % fmt_bytes(sum(demo.values())))
        if parts:
            s.append("| model memory (trained state on disk) | %s | — | — | state/*.bin of the first point of "
                     "each sweep |" % "; ".join(parts))
    if meta.get("seconds") is not None:
        s.append("| the whole reproduction, wall time | %s s on %s thread(s) | — | — | the thesis trained one network "
                 "in about a day on one core (§5.6.4) |" % (meta.get("seconds"), meta.get("threads")))
    s.append("| online pipeline, time per frame | — | 500 ms | — | not measured by the sweeps: "
             "`bench/pipeline/run.sh --pipeline demo` (BENCHMARKS.md); the thesis §7.7 |")
    s.append("")
    return s


def headline(cmps):
    """The summary's first block: per thesis table, how many of our recall-type cells are within
    5 points of the thesis or above, and the worst gaps."""
    s = ["## Ours against the thesis\n",
         "Per thesis table: the percentage cells both have (recall counting ties — the thesis' measure —, "
         "multi-view recall, the network's rates, segmentation P/R), how many of ours are **within 5 points of "
         "the thesis or above** (ours ≥ thesis − 5), and the three worst gaps (ours − thesis, points). Our "
         "scale is not the thesis' (each table's caption gives both counts).\n",
         "| thesis table | cells | within 5 points or above | mean Δ | worst gaps | thesis rows not run | "
         "our rows without thesis row |",
         "|---|---|---|---|---|---|---|"]
    tot, tot_ok = 0, 0
    for c in cmps:
        d = c.deltas()
        ok = [x for x in d if x[2] >= x[3] - 5.0]
        tot += len(d)
        tot_ok += len(ok)
        worst = sorted(d, key=lambda x: x[2] - x[3])[:3]
        ws = "; ".join("%s %s %s (%s vs %s)" % (row_name(r), m.label, fmt_delta(o - t), fmt_num(o), r.thesis[m.thesis]
                                                if isinstance(m.thesis, str) else fmt_num(t))
                       for r, m, o, t in worst if o - t < 0) or ("none below the thesis" if d else "–")
        not_run = sum(1 for r in c.rows if r.status == "not_run")
        extra = sum(1 for r in c.rows if r.status in ("ours_only", "no_thesis"))
        s.append("| %s | %d | %s | %s | %s | %d | %d |" % (
            c.label, len(d), "%d (%s %%)" % (len(ok), fmt_num(100.0 * len(ok) / len(d), "%.0f")) if d else "–",
            fmt_delta(mean([o - t for _, _, o, t in d])), ws, not_run, extra))
    s.append("| **all** | %d | %s | | | | |" % (
        tot, "%d (%s %%)" % (tot_ok, fmt_num(100.0 * tot_ok / tot, "%.0f")) if tot else "–"))
    s.append("")
    return s


def summary(cmps, meta, sweeps, thesis, out=None):
    off, onl = sweeps[0], sweeps[1]
    by = {c.tid: c for c in cmps}

    def g(row, key):
        return num(row.get(key))

    def f1(x):
        return fmt_num(x)

    s = ["# The thesis' experiments on simulated data — summary\n"]
    if meta:
        s.append("Scale `%s`, %s s wall time on %s thread(s); per-table details (every row of ours beside the "
                 "thesis' row of the same configuration) in `table_*.md`, the sweeps in `sweeps/` "
                 "(docs/reproduce.md). Thesis values: `%s`.\n" % (meta.get("scale"), meta.get("seconds"),
                                                                 meta.get("threads"), thesis.path))
    else:
        s.append("Per-table details (every row of ours beside the thesis' row of the same configuration) in "
                 "`table_*.md`. Thesis values: `%s`.\n" % thesis.path)
    s += headline_block(by, meta, thesis, out)
    s += headline(cmps)

    # ---- our observations, with the thesis' equivalent computed from its tables ---------------
    def tmean(tids, col):
        return mean([tnum(r.thesis.get(col, "")) for t in tids for r in by[t].rows if r.thesis is not None])

    def omean(tids, name):
        return mean([r.ours.get(name) for t in tids for r in by[t].rows if r.ours is not None])

    offA, onA, mvA = [A_OFFLINE[m] for m in METRICS], [A_ONLINE[m] for m in METRICS], [A_MULTI[m] for m in METRICS]
    o_off, o_on = omean(offA, "recall"), omean(onA, "recall")
    so_off, so_on = omean(offA, "strict_recall"), omean(onA, "strict_recall")
    t_off, t_on = tmean(offA, "recall_pct"), tmean(onA, "recall_pct")
    o_mv, t_mv = omean(mvA, "recall"), tmean(mvA, "recall_pct")

    def diff(a, b):
        return None if a is None or b is None else a - b

    s.append("## Offline → online gap, hue transfer, multi-view gain\n")
    s.append("- **Nearest neighbour, multi-modal (72 configurations = 18 sizes × 4 metrics, Tables A.1–A.8)**: "
             "mean recall %s %% offline → %s %% single-view online (gap %s points; thesis %s → %s, gap %s); our "
             "strict recall (right label alone) %s %% → %s %% (gap %s points)." % (
                 f1(o_off), f1(o_on), f1(diff(o_off, o_on)), f1(t_off), f1(t_on), f1(diff(t_off, t_on)),
                 f1(so_off), f1(so_on), f1(diff(so_off, so_on))))
    s.append("- **Multi-view fusion (sectors, §6.3.4, Tables A.9–A.12)**: mean multi-view recall %s %% against "
             "%s %% strict single-view recall of the same views (gain %s points; the fused label is one label, so "
             "the fair single-view comparison is strict recall); thesis: %s %% multi-view against %s %% "
             "single-view recall (gain %s)." % (f1(o_mv), f1(so_on), f1(diff(o_mv, so_on)), f1(t_mv), f1(t_on),
                                                  f1(diff(t_mv, t_on))))
    t51 = by["5_1"]
    pairs = [(r.ours, r.thesis) for r in t51.rows if r.ours is not None]
    net_gap = mean([diff(o["offline"], o["single_view_online"]) for o, _ in pairs])
    net_mv = mean([diff(o["multi_view_online"], o["single_view_online"]) for o, _ in pairs])
    tgap = mean([diff(tnum(t.get("offline_pct")), tnum(t.get("single_view_online_pct"))) for _, t in pairs if t])
    tmv = mean([diff(tnum(t.get("multi_view_online_pct")), tnum(t.get("single_view_online_pct")))
                for _, t in pairs if t])
    s.append("- **Network (Table 5.1)**: mean offline → single-view online gap over the 15 combinations %s points "
             "(thesis %s); multi-view fusion by position adds %s points on average (thesis %s)." % (
                 f1(net_gap), f1(tgap), f1(net_mv), f1(tmv)))
    singles = {r.key[0]: r for r in t51.rows if r.ours is not None and "+" not in r.key[0]}
    drops = {f: diff(r.ours["offline"], r.ours["single_view_online"]) for f, r in singles.items()}
    drops = {f: d for f, d in drops.items() if d is not None}
    tdrops = {f: diff(tnum(r.thesis.get("offline_pct")), tnum(r.thesis.get("single_view_online_pct")))
              for f, r in singles.items() if r.thesis}
    tdrops = {f: d for f, d in tdrops.items() if d is not None}
    tworst = max(tdrops, key=lambda f: tdrops[f]) if tdrops else None
    if drops:
        worst = max(drops, key=lambda f: drops[f])
        s.append("- **Transfer per feature (network, one feature, offline → single-view online)**: " + ", ".join(
            "%s %s → %s (%s; thesis %s)" % (net_label((f,)), f1(singles[f].ours["offline"]),
                                          f1(singles[f].ours["single_view_online"]), fmt_delta(-drops[f]),
                                          fmt_delta(None if f not in tdrops else -tdrops[f]))
            for f in NET_FEATURES if f in drops) +
            ". Worst transfer: **%s**%s." % (
                net_label((worst,)), "" if tworst is None else (" — as in the thesis' table" if worst == tworst else
                                                                " — the thesis' table: %s" % net_label((tworst,)))))
    else:
        s.append("- **Transfer per feature (network, one feature)**: undefined in this run (no online views "
                 "answered). Worst transfer: –.")
    uni = {}
    for f in FEATURES_CH6:
        uni[f] = (mean([pct(g(off, "eval_%s_%s.recall" % (f, m))) for m in METRICS]),
                  mean([pct(g(onl, "eval_%s_%s.recall" % (f, m))) for m in METRICS]))
    s.append("- **Transfer per feature (nearest neighbour, mean over metrics, recall offline → online; the "
             "thesis has no online Table 6.1)**: " + ", ".join(
                 "%s %s → %s" % (feature_label(f), f1(uni[f][0]), f1(uni[f][1])) for f in FEATURES_CH6) + ".")
    harder = (o_off is not None and o_on is not None and so_off is not None and so_on is not None
              and (so_off > so_on or o_off > o_on))
    s.append("- The online data %s harder than the offline data in this run.\n" % ("**is**" if harder else "is **not**"))

    # ---- per table -----------------------------------------------------------------------------
    def brief(c):
        d = c.deltas()
        ok = sum(1 for _, _, o, t in d if o >= t - 5)
        return "%d of %d cells within 5 points of the thesis or above, mean Δ %s points" % (
            ok, len(d), fmt_delta(mean([o - t for _, _, o, t in d])))

    s.append("## Table 4.2 — segmentation\n")
    s.append("%s (`table_4_2.md`).\n" % brief(by["4_2"]))
    s.append("| method | wall P / R | floor P / R | object P / R | ms/frame |\n|---|---|---|---|---|")
    for r in by["4_2"].rows:
        def pr(c):
            if r.ours is None:
                o = "not run"
            else:
                o = "%s / %s" % (f1(r.ours["precision_" + c]), f1(r.ours["recall_" + c]))
            t = "" if r.thesis is None else " (thesis %s / %s)" % (r.thesis.get("precision_%s_pct" % c) or "—",
                                                                   r.thesis.get("recall_%s_pct" % c) or "—")
            return o + t
        tm = "" if r.thesis is None else " (thesis %s %s)" % (r.thesis.get("run_time_per_image"),
                                                              r.thesis.get("run_time_unit"))
        s.append("| %s | %s | %s | %s | %s%s |" % (r.key[0], pr("wall"), pr("floor"), pr("object"),
                                                   "–" if r.ours is None else fmt_num(r.ours["ms_per_frame"], "%.0f"),
                                                   tm))
    s.append("")
    s.append("## Table 5.1 — network\n")
    s.append("%s (`table_5_1.md`).\n" % brief(t51))
    s.append("| features | offline (thesis) | single view online (thesis) | multi-view online (thesis) |\n"
             "|---|---|---|---|")
    for r in t51.rows:
        s.append("| %s | %s |" % (r.key[0], " | ".join(
            "%s (%s)" % ("not run" if r.ours is None else f1(r.ours[m.name]),
                         "—" if r.thesis is None else r.thesis.get(m.thesis) or "—") for m in t51.measures)))
    s.append("")
    s.append("## Table 6.1 — one feature, nearest neighbour, offline recall\n")
    s.append("%s (`table_6_1.md`; recall counts ties, as the thesis').\n" % brief(by["6_1"]))
    s.append("| feature | " + " | ".join("%s ours (thesis)" % METRIC_NAMES[m] for m in METRICS) + " |\n|---|" +
             "---|" * len(METRICS))
    rows61 = {r.key: r for r in by["6_1"].rows}
    for f in FEATURES_CH6:
        cells = []
        for m in METRICS:
            r = rows61.get(uni_key(f, m))
            cells.append("–" if r is None else "%s (%s)" % (f1(r.ours.get("recall")) if r.ours else "not run",
                                                            (r.thesis or {}).get("recall_pct") or "—"))
        s.append("| %s | %s |" % (feature_label(f), " | ".join(cells)))
    s.append("")
    s.append("## Tables 6.2, A.1–A.12 — multi-modal\n")
    for t in ["6_2"] + ["A_%d" % i for i in range(1, 13)]:
        s.append("- %s: %s." % (by[t].label, brief(by[t])))
    s.append("\nMean over the 18 size combinations, per metric, ours (thesis):\n")
    s.append("| metric | offline recall | offline strict | online recall | online strict | online ties | "
             "multi-view recall |\n|---|---|---|---|---|---|---|")
    for m in METRICS:
        def om(tid, name):
            return mean([r.ours.get(name) for r in by[tid].rows if r.ours is not None])

        def ot(tid, col):
            return mean([tnum(r.thesis.get(col, "")) for r in by[tid].rows if r.thesis is not None])

        ties_on = mean([r.ours["ties"][1] for r in by[A_ONLINE[m]].rows if r.ours and r.ours.get("ties")])
        tties_on = mean([100.0 * tnum(r.thesis["ties"]) / (thesis.headline("online") or 141)
                         for r in by[A_ONLINE[m]].rows if r.thesis and tnum(r.thesis.get("ties", ""))
                         is not None])
        s.append("| %s | %s (%s) | %s | %s (%s) | %s | %s %% (%s %%) | %s (%s) |" % (
            METRIC_NAMES[m], f1(om(A_OFFLINE[m], "recall")), f1(ot(A_OFFLINE[m], "recall_pct")),
            f1(om(A_OFFLINE[m], "strict_recall")), f1(om(A_ONLINE[m], "recall")), f1(ot(A_ONLINE[m], "recall_pct")),
            f1(om(A_ONLINE[m], "strict_recall")), f1(ties_on), f1(tties_on), f1(om(A_MULTI[m], "recall")),
            f1(ot(A_MULTI[m], "recall_pct"))))
    s.append("")

    # Table 6.3: the thesis' notable rows are in table_6_3.md; here our best configuration per
    # protocol and the thesis' value for that configuration (from the appendix).
    s.append("## Table 6.3 — selection\n")
    s.append("%s (`table_6_3.md`: the thesis' twelve notable configurations).\n" % brief(by["6_3"]))
    s.append("Our best configuration per protocol (offline, single view: highest strict recall, recall breaking "
             "ties; multi-view: highest multi-view recall, correct objects breaking ties), with the thesis' value "
             "for the same configuration (Tables A.1–A.12), and the thesis' selection (Table 6.3) as in "
             "pipelines/demo.yaml (squared chord, SPRH 5×5, opponent colour 16×16, transformed RGB 32):\n")
    s.append("| protocol | row | metric | SPRH | OppCo | TRGB | ours recall | thesis recall | ours strict / "
             "correct objects |\n|---|---|---|---|---|---|---|---|---|")
    for name, tids, sel in [("offline", A_OFFLINE, ("strict_recall", "recall")),
                            ("single-view online", A_ONLINE, ("strict_recall", "recall")),
                            ("multi-view online", A_MULTI, ("recall", "correct_objects"))]:
        rows = [(m, r) for m in METRICS for r in by[tids[m]].rows if r.ours is not None]
        if not rows:
            continue
        best = max(rows, key=lambda x: tuple(-1 if x[1].ours.get(k) is None else x[1].ours.get(k) for k in sel))
        pick = [("best here", best)]
        m_, s_, o_, t_ = THESIS_SELECTION
        pick += [("thesis' selection", (m_, r)) for r in by[tids[m_]].rows if r.key == combo_key(m_, s_, o_, t_)]
        for label, (m, r) in pick:
            second = r.ours.get(sel[0] if sel[0] != "recall" else sel[1])
            s.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                name, label, METRIC_NAMES[m], r.key[1], r.key[2], r.key[3], f1(r.ours.get("recall")),
                (r.thesis or {}).get("recall_pct") or "—", fmt_num(second, "%.1f" if sel[0] != "recall" else "%.0f")))
    s += [l.replace("#### ", "### ") for l in getattr(by["6_3"], "extra", [])]
    s.append("")
    nr = [i for c in cmps for i in c.info]
    if nr:
        s.append("## Rows on one side only\n")
        for i in nr:
            s.append("- " + i)
        s.append("")
    return "\n".join(s) + "\n"


def make(out, thesis):
    """{file name: text} of every output: table_<id>.csv/.md and summary.md; and the comparisons."""
    cmps, meta, sweeps = build(out, thesis)
    files = {}
    for c in cmps:
        files["table_%s.csv" % c.tid], files["table_%s.md" % c.tid] = render(c, meta)
    files["summary.md"] = summary(cmps, meta, sweeps, thesis, out)
    return files, cmps


def tables(out, thesis_dir):
    thesis = Thesis(thesis_dir)
    files, cmps = make(out, thesis)
    for name, text in files.items():
        with open(os.path.join(out, name), "w") as f:
            f.write(text)
    problems = [p for c in cmps for p in c.problems]
    print("wrote %d tables and summary.md under %s (thesis: %s)" % (len(cmps), out, thesis.path))
    if problems:
        print("reproduce_tables.py: %d problem(s) pairing our rows with the thesis' (reproduce_tables.py check "
              "fails):" % len(problems), file=sys.stderr)
        for p in problems:
            print("  " + p, file=sys.stderr)
    return 0


# ----------------------------------------------------------------------------------------------
# check (reproduce.sh runs it after the tables; the ctest too)

def check(out, thesis_dir):
    """Every row of ours has the thesis' row of the same configuration beside it (an error
    otherwise); the thesis' rows we did not run are listed; the files under OUT are the ones the
    sweeps and the thesis give now, with sane values. Exit 1 on any error."""
    thesis = Thesis(thesis_dir)
    files, cmps = make(out, thesis)
    errors = [p for c in cmps for p in c.problems]
    info = [i for c in cmps for i in c.info]
    for name, text in files.items():
        p = os.path.join(out, name)
        if not os.path.exists(p):
            errors.append("%s: missing (reproduce_tables.py tables)" % p)
        elif open(p).read() != text:
            errors.append("%s: not what the sweeps and %s give now (stale or edited: re-run "
                          "reproduce_tables.py tables)" % (p, thesis.path))
    for c in cmps:
        numbers = 0
        for r in c.rows:
            for m in c.measures:
                o = None if r.ours is None else r.ours.get(m.name)
                if m.kind == "ties" and o is not None:
                    o = o[1]
                if o is not None:
                    numbers += 1
                    if math.isnan(o) or o < 0 or (m.percent and o > 100 + 1e-6):
                        errors.append("%s, row %s: our %s = %s is not a sane value" % (c.label, row_name(r),
                                                                                      m.label, o))
                if m.kind == "pct" and r.thesis is not None:
                    cell, t = c.thesis_value(m, r)
                    if cell and (t is None or t < 0 or t > 100):
                        errors.append("%s, row %s: the thesis' %s = %r is not a percentage (%s:%d)" % (
                            c.label, row_name(r), m.label, cell, thesis.file(c.tid), r.line))
        if numbers == 0:
            if 0 in c.examples:   # e.g. --scale tiny's online tour: no view shows an object
                info.append("%s: none of our cells has a number: no example at this scale" % c.label)
            else:
                errors.append("%s: none of our cells has a number" % c.label)
    for i in info:
        print("note: " + i)
    for e in errors:
        print("error: " + e)
    if errors:
        print("check: %d error(s) in the tables under %s" % (len(errors), out))
        return 1
    paired = sum(1 for c in cmps for r in c.rows if r.status == "paired")
    print("ok: %d tables under %s, %d rows of ours each beside the thesis' row (%s); %d note(s)" % (
        len(cmps), out, paired, thesis.path, len(info)))
    return 0


def main(argv):
    args = argv[1:]
    thesis = DEFAULT_THESIS
    if "--thesis" in args:
        i = args.index("--thesis")
        if i + 1 >= len(args):
            print("reproduce_tables.py: --thesis needs a directory", file=sys.stderr)
            return 2
        thesis = args[i + 1]
        del args[i:i + 2]
    for a in list(args):
        if a.startswith("--thesis="):
            thesis = a.split("=", 1)[1]
            args.remove(a)
    if not args:
        print(__doc__)
        return 2
    cmd = args[0]
    if cmd == "measures" and len(args) == 2:
        print("\n".join(measures(args[1])))
        return 0
    if cmd == "tables" and len(args) == 2:
        return tables(args[1], thesis)
    if cmd == "check" and len(args) == 2:
        return check(args[1], thesis)
    if cmd == "grid" and len(args) == 2:
        for w in grid(args[1]):
            print(w)
        return 0
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
