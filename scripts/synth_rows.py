#!/usr/bin/env python3
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
"""Memory sizing: how many rows per PE (the Rows parameter) an OctoMap map needs.

  synth_rows.py MAP.bt|MAP.ot ... [--pes 8]

Reads OctoMap's binary (.bt, maximum-likelihood) or full (.ot, log-odds) octree files and
counts, for every first-level octant (= one PE of omu_top, the key's top bit per axis), the
rows that octant's subtree takes in the PE's memory: one row for the PE root (row 0) plus one
row per inner node at depths 1..15 (an inner node's row holds its 8 children; docs/pe.md).
A map fits when Rows >= the largest count of the 8 (all PEs have the same Rows).

Caveats (say them when quoting the numbers):
  - A .bt file is maximum-likelihood: OctoMap wrote it after toMaxLikelihood() and prune(),
    which merges siblings of the same class. The log-odds map OMU keeps is pruned only when
    8 siblings have exactly equal log-odds, so it has at least as many inner nodes: a .bt
    count is a LOWER bound (typically several times too low; compare the .ot numbers).
  - A .ot file holds the log-odds tree itself: its count is what OMU needs for that map,
    provided the map was built with the same update sequence (ray vs. scan semantics and
    the parameter quantisation change pruning slightly).
Python 3 standard library only; .bt/.ot layouts as in OctoMap 1.9 (see
../shared/data/PROVENANCE.md).
"""

import argparse
import math
import struct
import sys


def read_header(f, magic):
    first = f.readline().decode("ascii", "replace")
    if not first.startswith(magic):
        raise ValueError("not a %s file (first line %r)" % (magic, first.strip()))
    fields = {}
    while True:
        line = f.readline()
        if not line:
            raise ValueError("no 'data' line")
        t = line.decode("ascii", "replace").strip()
        if t.startswith("#") or not t:
            continue
        if t == "data":
            return fields
        k, _, v = t.partition(" ")
        fields[k] = v.strip()


def count_bt(data):
    """Rows per first-level octant of a .bt stream: [8 counts], total nodes."""
    pos = 0
    rows = [0] * 8
    nodes = 1
    # stack of (octant, depth) for the inner-node records still to read, in preorder
    b0, b1 = data[0], data[1]
    pos = 2
    stack = []
    codes = [(b0 >> (2 * i)) & 3 for i in range(4)] + [(b1 >> (2 * i)) & 3 for i in range(4)]
    for i in range(7, -1, -1):
        if codes[i]:
            nodes += 1
            rows[i] += 1  # the PE root: row 0 (exists, inner or leaf)
        if codes[i] == 3:
            stack.append((i, 1))
    while stack:
        octant, depth = stack.pop()
        rows[octant] += 1  # an inner node at depth 1..15: one row for its children
        b0, b1 = data[pos], data[pos + 1]
        pos += 2
        codes = [(b0 >> (2 * i)) & 3 for i in range(4)] + [(b1 >> (2 * i)) & 3 for i in range(4)]
        for i in range(7, -1, -1):
            if codes[i]:
                nodes += 1
            if codes[i] == 3:
                stack.append((octant, depth + 1))
    return rows, nodes


def count_ot(data):
    """The same for an .ot stream (OcTree: float32 log-odds + child bitmask per node)."""
    pos = 0
    rows = [0] * 8
    nodes = 0
    # (octant, depth); the root is depth 0, octant -1
    stack = [(-1, 0)]
    while stack:
        octant, depth = stack.pop()
        pos += 4  # float32 value
        mask = data[pos]
        pos += 1
        nodes += 1
        if depth == 1:
            rows[octant] += 1  # the PE root
        if depth >= 1 and mask:
            rows[octant] += 1  # inner node: a row for its children
        for i in range(7, -1, -1):
            if mask & (1 << i):
                stack.append((i if depth == 0 else octant, depth + 1))
    return rows, nodes


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("maps", nargs="+")
    a = ap.parse_args()
    print("%-28s %5s %10s %9s  %-56s %s" % ("map", "res", "nodes", "max rows", "rows per PE (octant 0..7)",
                                            "Rows (power of 2)"))
    for path in a.maps:
        with open(path, "rb") as f:
            if path.endswith(".bt"):
                hdr = read_header(f, "# Octomap OcTree binary file")
                rows, nodes = count_bt(f.read())
                kind = "bt"
            else:
                hdr = read_header(f, "# Octomap OcTree file")
                if hdr.get("id") != "OcTree":
                    raise SystemExit("%s: id %s, only OcTree is supported" % (path, hdr.get("id")))
                rows, nodes = count_ot(f.read())
                kind = "ot"
        if "size" in hdr and int(hdr["size"]) != nodes:
            print("warning: %s: header says %s nodes, read %d" % (path, hdr["size"], nodes),
                  file=sys.stderr)
        m = max(rows)
        p2 = 1 << max(1, math.ceil(math.log2(max(m, 2))))
        print("%-28s %5s %10d %9d  %-56s %d%s" % (path.split("/")[-1], hdr.get("res", "?"), nodes, m,
                                                 " ".join(str(r) for r in rows), p2,
                                                 " (lower bound: ML map)" if kind == "bt" else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
