#!/usr/bin/env python3
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
"""The tables of `make coverage` (scripts/coverage.sh, docs/coverage.md) from a merged
Verilator coverage file (verilator_coverage --write).

  coverage_report.py MERGED.dat --root REPO --out DIR [--min-line 95]

Writes into DIR:
  union.dat              MERGED.dat with one point per source location and kind, summed over
                         the models and parameterizations that verilated it (below)
  line.dat, toggle.dat   the line (block and branch) points and the toggle points of
                         MERGED.dat, each a coverage file of its own (for
                         verilator_coverage --write-info, so lcov sees one kind at a time)
  points.md              per RTL file: line points, toggle points (covered / total, %)
  cover_points.md        every cover point of verif/cov/ with its count; the uncovered first
  uncovered.md           every line or branch point of an RTL file that no test reached
and prints the per-file table and the count of uncovered cover points. The lcov table
(lines) comes from coverage.sh. Exit status 0; the caller decides what fails.

A Verilator coverage point is one line `C '<fields>' <count>`; the fields are \\x01-separated
key \\x02 value pairs: f (file), l (line), S (the lines of the block), page
(v_line/<module>, v_branch/..., v_toggle/..., v_user/...), o (the comment: block kind, signal
bit or cover name), h (the hierarchy).
"""
import argparse
import collections
import os
import re
import sys

POINT = re.compile(r"^C '(.*)' (\d+)\s*$")


def parse(path):
    points = []
    with open(path, encoding="utf-8", errors="surrogateescape") as f:
        for raw in f:
            m = POINT.match(raw)
            if not m:
                continue
            fields = {}
            for kv in m.group(1).split("\x01"):
                if "\x02" in kv:
                    k, v = kv.split("\x02", 1)
                    fields[k] = v
            points.append((fields, int(m.group(2)), raw))
    return points


def union(points):
    """One point per source location and kind, summed over the models and parameterizations:
    Verilator names a module's page after its parameters (omu_fifo__D4_W33) and keeps the
    hierarchy (h), so one RTL line verilated in several configurations is several points. A
    line counts as covered when any configuration reached it."""
    merged = collections.OrderedDict()
    for fields, count, _ in points:
        f = dict(fields)
        f.pop("h", None)
        if "page" in f:
            typ, _, mod = f["page"].partition("/")
            f["page"] = typ + "/" + re.sub(r"__.*$", "", mod)
        key = tuple(f.items())
        merged[key] = merged.get(key, 0) + count
    out = []
    for key, count in merged.items():
        fields = dict(key)
        text = "".join(f"\x01{k}\x02{v}" for k, v in key)
        out.append((fields, count, f"C '{text}' {count}\n"))
    return out


def kind(fields):
    page = fields.get("page", "")
    return page.split("/", 1)[0]  # v_line, v_branch, v_toggle, v_user


def rel(path, root):
    p = os.path.normpath(path)
    r = os.path.normpath(root) + os.sep
    return p[len(r):] if p.startswith(r) else p


def pct(c, t):
    return "-" if t == 0 else f"{100.0 * c / t:.1f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("merged")
    ap.add_argument("--root", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    points = union(parse(args.merged))
    header = "# SystemC::Coverage-3\n"
    with open(os.path.join(args.out, "union.dat"), "w", encoding="utf-8", errors="surrogateescape") as fu:
        fu.write(header)
        for _, _, raw in points:
            fu.write(raw)
    with open(os.path.join(args.out, "line.dat"), "w", encoding="utf-8", errors="surrogateescape") as fl, \
         open(os.path.join(args.out, "toggle.dat"), "w", encoding="utf-8", errors="surrogateescape") as ft:
        fl.write(header)
        ft.write(header)
        for fields, _, raw in points:
            k = kind(fields)
            if k in ("v_line", "v_branch"):
                fl.write(raw)
            elif k == "v_toggle":
                ft.write(raw)

    per_file = collections.defaultdict(lambda: {"line": [0, 0], "toggle": [0, 0]})
    uncovered = collections.defaultdict(list)
    covers = []
    for fields, count, _ in points:
        f = rel(fields.get("f", "?"), args.root)
        k = kind(fields)
        if k == "v_user":
            covers.append((fields.get("page", "").split("/", 1)[-1], fields.get("o", "?"), f,
                           int(fields.get("l", "0")), count))
            continue
        if not f.startswith("rtl/"):
            continue
        slot = "toggle" if k == "v_toggle" else "line"
        per_file[f][slot][1] += 1
        if count > 0:
            per_file[f][slot][0] += 1
        elif slot == "line":
            uncovered[f].append((int(fields.get("l", "0")), fields.get("S", fields.get("l", "")),
                                 k[2:], fields.get("o", "")))

    # Per-file table of points
    lines = ["| RTL file | line points covered | line % (points) | toggle points covered | toggle % |",
             "|---|---|---|---|---|"]
    tot = {"line": [0, 0], "toggle": [0, 0]}
    for f in sorted(per_file):
        d = per_file[f]
        for s in tot:
            tot[s][0] += d[s][0]
            tot[s][1] += d[s][1]
        lines.append(f"| `{f}` | {d['line'][0]} / {d['line'][1]} | {pct(*d['line'])} | "
                     f"{d['toggle'][0]} / {d['toggle'][1]} | {pct(*d['toggle'])} |")
    for dirpath, _, names in sorted(os.walk(os.path.join(args.root, "rtl"))):
        for name in sorted(names):
            f = rel(os.path.join(dirpath, name), args.root)
            if name.endswith(".sv") and f not in per_file and "/examples/" not in f:
                lines.append(f"| `{f}` | no points (no code, or in no model) | - | - | - |")
    lines.append(f"| total | {tot['line'][0]} / {tot['line'][1]} | {pct(*tot['line'])} | "
                 f"{tot['toggle'][0]} / {tot['toggle'][1]} | {pct(*tot['toggle'])} |")
    with open(os.path.join(args.out, "points.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    # Cover points: every OMU_COVER of verif/cov/ is listed, also one whose module no
    # testbench instantiated (it is in no coverage file: count 0, "in no model").
    seen = {(re.sub(r"__.*$", "", c[0]), c[1]) for c in covers}
    cov_dir = os.path.join(args.root, "verif", "cov")
    for name in sorted(os.listdir(cov_dir)) if os.path.isdir(cov_dir) else []:
        if not name.endswith(".sv"):
            continue
        mod = None
        with open(os.path.join(cov_dir, name)) as src:
            for lineno, text in enumerate(src, 1):
                m = re.match(r"\s*module\s+(\w+)", text)
                if m:
                    mod = m.group(1)
                m = re.match(r"\s*`OMU_COVER\((\w+)\s*,", text)
                if m and mod and (mod, m.group(1)) not in seen:
                    covers.append((mod + " (in no model)", m.group(1), "verif/cov/" + name, lineno, 0))
    covers = [(re.sub(r"__.*$", "", c[0]),) + tuple(c[1:]) for c in covers]
    covers.sort(key=lambda c: (c[4] != 0, c[0], c[3]))
    zero = [c for c in covers if c[4] == 0]
    out = [f"{len(covers)} cover points, {len(covers) - len(zero)} covered, {len(zero)} not covered", "",
           "| module | cover point | count | source |", "|---|---|---|---|"]
    for mod, name, f, l, count in covers:
        out.append(f"| {mod} | {name} | {count} | `{f}:{l}` |")
    with open(os.path.join(args.out, "cover_points.md"), "w") as f:
        f.write("\n".join(out) + "\n")
    print()
    print(out[0])
    for mod, name, f, l, _ in zero:
        print(f"  not covered: {mod}.{name} ({f}:{l})")

    # Uncovered line and branch points
    out = []
    for f in sorted(uncovered):
        out.append(f"## {f}")
        out.append("")
        for l, span, k, o in sorted(set(uncovered[f])):
            out.append(f"- line {l} (block lines {span}): {k} `{o}`")
        out.append("")
    with open(os.path.join(args.out, "uncovered.md"), "w") as f:
        f.write("\n".join(out) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
