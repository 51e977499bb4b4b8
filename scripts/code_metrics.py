#!/usr/bin/env python3
"""Code metrics of a git revision: `scripts/code_metrics.py [REV] [--compare BASE] [--top N]`.

For REV (default HEAD): lines of C++ (*.cpp, *.h) per area (framework/, plugins/<each>/, tests/,
bench/, examples/, the rest), the number of functions, the N longest functions (default 15;
file:function:lines) and the median and 90th percentile of function length. With `--compare
BASE` it prints BASE and REV side by side with the difference. Output is Markdown.

Revisions are read with `git archive`, so any commit can be measured without touching the
checkout (uncommitted changes are not seen). Function lengths come from
scripts/function_lengths.py (a heuristic parser: from the line of a body's opening brace to
that of its closing one, lambdas counted in their enclosing function)."""
import argparse
import io
import os
import subprocess
import sys
import tarfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from function_lengths import functions_in  # noqa: E402

AREAS = ["framework", "plugins", "tests", "bench", "examples"]


def area(path):
    parts = path.split("/")
    if parts[0] == "plugins" and len(parts) > 2:
        return "plugins/" + parts[1]
    return parts[0] if parts[0] in AREAS and len(parts) > 1 else "other"


def area_order(name):
    if name == "other":
        return (len(AREAS) + 1, name)
    return (AREAS.index(name.split("/")[0]), name)


def measure(rev):
    """{'rev', 'commit', 'lines': {area: n}, 'fns': {area: n}, 'all': [(len, name, path, line)]}."""
    commit = subprocess.run(["git", "rev-parse", "--short", rev + "^{commit}"], check=True,
                            capture_output=True, text=True).stdout.strip()
    tar = subprocess.run(["git", "archive", "--format=tar", commit], check=True,
                         capture_output=True).stdout
    lines, fns, found = {}, {}, []
    with tarfile.open(fileobj=io.BytesIO(tar)) as t:
        for m in t:
            if not m.isfile() or not m.name.endswith((".cpp", ".h")):
                continue
            text = t.extractfile(m).read().decode("utf-8", errors="replace")
            a = area(m.name)
            ends = text.endswith("\n") or not text
            lines[a] = lines.get(a, 0) + text.count("\n") + (0 if ends else 1)
            f = functions_in(text, m.name)
            fns[a] = fns.get(a, 0) + len(f)
            found += f
    found.sort(key=lambda f: (-f[0], f[2], f[3]))
    return {"rev": rev, "commit": commit, "lines": lines, "fns": fns, "all": found}


def percentile(sorted_values, q):
    """Nearest rank: the smallest value with at least q of the values at or below it."""
    if not sorted_values:
        return 0
    k = max(0, -(-len(sorted_values) * q // 100) - 1)
    return sorted_values[int(k)]


def summary(m):
    lengths = sorted(f[0] for f in m["all"])
    return [
        ("lines of C++", sum(m["lines"].values())),
        ("functions", len(lengths)),
        ("functions longer than 40 lines", sum(1 for n in lengths if n > 40)),
        ("median function length (lines)", percentile(lengths, 50)),
        ("p90 function length (lines)", percentile(lengths, 90)),
        ("longest function (lines)", lengths[-1] if lengths else 0),
    ]


def diff(a, b):
    d = b - a
    return "0" if d == 0 else f"{d:+,}"


def longest(m, top):
    return [f"`{p}:{name}`: {n}" for n, name, p, _ in m["all"][:top]]


def name(m):
    same = m["commit"].startswith(m["rev"]) or m["rev"].startswith(m["commit"])
    return f"`{m['commit']}`" if same else f"`{m['rev']}` (`{m['commit']}`)"


def report_one(m, top):
    print(f"Revision {name(m)}\n")
    print("| area | lines of C++ | functions |\n|---|---:|---:|")
    for a in sorted(m["lines"], key=area_order):
        print(f"| {a}/ | {m['lines'][a]:,} | {m['fns'].get(a, 0):,} |" if a != "other"
              else f"| other | {m['lines'][a]:,} | {m['fns'].get(a, 0):,} |")
    print("\n| measure | value |\n|---|---:|")
    for label, v in summary(m):
        print(f"| {label} | {v:,} |")
    print(f"\nThe {top} longest functions (file:function: lines):\n")
    for i, row in enumerate(longest(m, top), 1):
        print(f"{i}. {row}")


def report_compare(base, new, top):
    hb, hn = name(base), name(new)
    print(f"| area | lines: {hb} | lines: {hn} | Δ | functions: base | functions: new | Δ |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for a in sorted(set(base["lines"]) | set(new["lines"]), key=area_order):
        lb, ln = base["lines"].get(a, 0), new["lines"].get(a, 0)
        fb, fn = base["fns"].get(a, 0), new["fns"].get(a, 0)
        label = a if a == "other" else a + "/"
        print(f"| {label} | {lb:,} | {ln:,} | {diff(lb, ln)} | {fb:,} | {fn:,} | {diff(fb, fn)} |")
    print(f"\n| measure | {hb} | {hn} | Δ |\n|---|---:|---:|---:|")
    for (label, vb), (_, vn) in zip(summary(base), summary(new)):
        print(f"| {label} | {vb:,} | {vn:,} | {diff(vb, vn)} |")
    print(f"\nThe {top} longest functions (file:function: lines):\n")
    print(f"| # | {hb} | {hn} |\n|---|---|---|")
    lb, ln = longest(base, top), longest(new, top)
    for i in range(max(len(lb), len(ln))):
        print(f"| {i + 1} | {lb[i] if i < len(lb) else ''} | {ln[i] if i < len(ln) else ''} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rev", nargs="?", default="HEAD", help="revision to measure (default HEAD)")
    ap.add_argument("--compare", metavar="BASE", help="also measure BASE and print the difference")
    ap.add_argument("--top", type=int, default=15, help="how many of the longest functions (15)")
    args = ap.parse_args()
    os.chdir(subprocess.run(["git", "rev-parse", "--show-toplevel"], check=True,
                            capture_output=True, text=True).stdout.strip())
    new = measure(args.rev)
    if args.compare:
        report_compare(measure(args.compare), new, args.top)
    else:
        report_one(new, args.top)


if __name__ == "__main__":
    main()
