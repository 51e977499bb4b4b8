#!/usr/bin/env python3
"""Lines and function lengths of C++ sources: `scripts/function_lengths.py DIR [--top N]`.

Counts every line of *.cpp / *.h under DIR, and the lines of each function body (from the line
of its opening brace to that of its closing one; lambdas count in their enclosing function).
A heuristic parser (comments and strings skipped, braces matched): good for comparing a tree
before and after a change, not a compiler. `scripts/code_metrics.py` uses it on git revisions."""
import os
import re
import sys

CONTROL = re.compile(r"^\s*(if|for|while|switch|catch|do|else|try)\b")
TYPE = re.compile(r"\b(namespace|class|struct|union|enum)\b[^()]*$")


def strip(text):
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            out.append("\n" * text.count("\n", i, n if j < 0 else j))
            i = n if j < 0 else j + 2
        elif text[i] in "\"'" and not (text[i] == "'" and i > 0 and text[i - 1].isalnum()):
            q, j = text[i], i + 1
            while j < n and text[j] != q:
                j += 2 if text[j] == "\\" else 1
            out.append(q + q)
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def no_directives(text):
    """Preprocessor lines (and their continuations) blanked, so `#if defined(X)` is no head."""
    out, directive = [], False
    for ln in text.split("\n"):
        directive = directive or ln.lstrip().startswith("#")
        out.append("" if directive else ln)
        directive = directive and ln.endswith("\\")
    return "\n".join(out)


def functions(path):
    return functions_in(open(path, encoding="utf-8").read(), path)


def functions_in(source, path):
    """(lines, name, path, first line) of each function body in the C++ text `source`."""
    text = no_directives(strip(source))
    stack, found, head, line = [], [], "", 1  # stack: (kind, start line, name)
    for ch in text:
        if ch == "\n":
            line += 1
        if ch == "{":
            h = " ".join(head.split())
            inside = any(k == "fn" for k, _, _ in stack)
            is_fn = (not inside and ")" in h and not CONTROL.match(h) and not TYPE.search(h.split("(")[0])
                     and not h.endswith("=") and "](" not in h)
            name = re.findall(r"([~\w:]+)\s*\(", h)
            stack.append(("fn" if is_fn else "block", line, name[0] if name else "?"))
            head = ""
        elif ch == "}":
            if stack:
                kind, start, name = stack.pop()
                if kind == "fn":
                    found.append((line - start + 1, name, path, start))
            head = ""
        elif ch == ";":
            head = ""
        else:
            head += ch
    return found


def main():
    root = sys.argv[1]
    top = int(sys.argv[sys.argv.index("--top") + 1]) if "--top" in sys.argv else 10
    lines, fns = 0, []
    for d, _, files in os.walk(root):
        for f in sorted(files):
            if f.endswith((".cpp", ".h")):
                p = os.path.join(d, f)
                lines += sum(1 for _ in open(p, encoding="utf-8"))
                fns += functions(p)
    fns.sort(reverse=True)
    print(f"{lines} lines, {len(fns)} functions, {sum(1 for f in fns if f[0] > 40)} longer than 40 lines")
    for n, name, p, start in fns[:top]:
        print(f"{n:5d}  {name}  {os.path.relpath(p, root)}:{start}")


if __name__ == "__main__":
    main()
