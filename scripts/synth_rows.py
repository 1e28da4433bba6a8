#!/usr/bin/env python3
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
"""Memory sizing: how many rows per PE (the Rows parameter) an OctoMap map needs.

  synth_rows.py MAP.bt|MAP.ot ...
  synth_rows.py --scan SCAN [--scan SCAN ...] [--res R] [--max-range M] [--first-scans N]
                [--float-params] [--ot-dir DIR] [--build DIR]

Reads OctoMap's binary (.bt, maximum-likelihood) or full (.ot, log-odds) octree files and
counts, for every first-level octant (= one PE of omu_top, the key's top bit per axis), the
rows that octant's subtree takes in the PE's memory: one row for the PE root (row 0) plus one
row per inner node at depths 1..15 (an inner node's row holds its 8 children; docs/pe.md).
A map fits when Rows >= the largest count of the 8 (all PEs have the same Rows).

--scan builds the map first: build/omu-raymap (harness/tools/omu_raymap.cpp, a target of the
CMake build: `cmake --build build --target omu-raymap`; --build names another build directory)
feeds the scan (.graph, or x-y-z text such as OctoMap's scan.dat, .bz2 accepted) to OctoMap in
OMU's ray semantics (omu::ref::ray_updates) with the accelerator's quantised parameters, which
builds the same tree as the PEs (docs/pe.md), and tracks the rows in use per PE after every
update. Its "peak" column is what Rows must be (the PEs' rows_hwm_o: rows freed by pruning are
reused, so the peak, not the final map, counts).
The numbers are those of the PE_ROWS_USED / PE_ROWS_HWM registers (an empty PE reads 1: row
0). Checked: OctoMap's scan.dat at 0.2 m gives octant 5 = 8,384 rows at the end and a peak of
8,598, exactly the rows_used_o/rows_hwm_o of the simulated PE on the same stream; the peaks of
all 8 PEs equal omu-sim's "rows used (HWM)" for scan.dat (0.2 m) and 7-Scenes frame 0 (0.05 m).

Caveats (say them when quoting the numbers):
  - A .bt file is maximum-likelihood: OctoMap wrote it after toMaxLikelihood() and prune(),
    which merges siblings of the same class. The log-odds map OMU keeps is pruned only when
    8 siblings have exactly equal log-odds, so it has at least as many inner nodes: a .bt
    count is a LOWER bound (OctoMap's scan.dat at 0.2 m: the .bt of the tree gives 4,982
    rows in its busiest octant, the log-odds tree 8,384).
  - A .ot file holds the log-odds tree itself: its count is what OMU holds for that map at
    the end, provided the map was built with the same update sequence (ray vs. scan
    semantics and the parameter quantisation change pruning slightly). The peak during the
    build is higher (a few %); only --scan measures it.
Python 3 standard library only; .bt/.ot layouts as in OctoMap 1.9 (see
../shared/data/PROVENANCE.md).
"""

import argparse
import bz2
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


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


def raymap_path(build):
    """The omu-raymap binary of the build directory (built by CMake with the project)."""
    exe = os.path.join(build, "omu-raymap")
    if not os.access(exe, os.X_OK):
        raise SystemExit("synth_rows: %s not found; build it: cmake --build %s --target omu-raymap"
                         % (exe, build))
    return exe


def run_raymap(a, scan, workdir, index):
    """Build the ray-semantics log-odds tree of a scan; return (.ot path, peak rows, log line)."""
    path = scan
    if scan.endswith(".bz2"):
        path = os.path.join(workdir, os.path.basename(scan)[:-4])
        with bz2.open(scan, "rb") as fi, open(path, "wb") as fo:
            fo.write(fi.read())
    base = os.path.basename(path)
    ot = a.ot_dir and os.path.join(a.ot_dir, "%s_%g.ot" % (base, a.res)) or \
        os.path.join(workdir, "%d_%s.ot" % (index, base))
    cmd = [raymap_path(a.build), path, repr(a.res), ot]
    if a.max_range:
        cmd += ["--max-range", repr(a.max_range)]
    if a.first_scans:
        cmd += ["--scans", str(a.first_scans)]
    if a.float_params:
        cmd.append("--float-params")
    if a.ot_dir:
        cmd += ["--bt", ot[:-3] + ".bt"]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode:
        raise SystemExit("synth_rows: %s failed:\n%s" % (" ".join(cmd), r.stdout))
    lines = r.stdout.splitlines()
    peak = [int(x) for x in next(l for l in lines if "peak rows" in l).rsplit(":", 1)[1].split()]
    return ot, peak, next(l for l in lines if l.startswith("omu-raymap: ") and "scans" in l)


def count_file(path):
    """(header, rows per octant, nodes, kind) of a .bt or .ot file."""
    with open(path, "rb") as f:
        if path.endswith(".bt"):
            hdr = read_header(f, "# Octomap OcTree binary file")
            rows, nodes = count_bt(f.read())
            return hdr, rows, nodes, "bt"
        hdr = read_header(f, "# Octomap OcTree file")
        if hdr.get("id") != "OcTree":
            raise SystemExit("%s: id %s, only OcTree is supported" % (path, hdr.get("id")))
        rows, nodes = count_ot(f.read())
        return hdr, rows, nodes, "ot"


def pow2(n):
    return 1 << max(1, math.ceil(math.log2(max(n, 2))))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("maps", nargs="*", help=".bt or .ot files")
    ap.add_argument("--scan", action="append", default=[], metavar="FILE",
                    help="build the map of a .graph or x-y-z text scan (.bz2 ok) first")
    ap.add_argument("--res", type=float, default=0.2, help="--scan: resolution in m (0.2)")
    ap.add_argument("--max-range", type=float, default=0.0, metavar="M",
                    help="--scan: maximum range in m (default: none)")
    ap.add_argument("--first-scans", type=int, default=0, metavar="N",
                    help="--scan: only the first N scans of a .graph")
    ap.add_argument("--float-params", action="store_true",
                    help="--scan: OctoMap's float parameters instead of the quantised ones")
    ap.add_argument("--ot-dir", metavar="DIR", help="--scan: keep the .ot (and its .bt) here")
    ap.add_argument("--build", metavar="DIR", default=os.path.join(ROOT, "build"),
                    help="--scan: the CMake build directory with omu-raymap (default: build/)")
    a = ap.parse_args()
    if not a.maps and not a.scan:
        ap.error("give map files or --scan FILE")
    with tempfile.TemporaryDirectory(prefix="omu-rows-") as workdir:
        items = [(p, None, None) for p in a.maps]
        for i, scan in enumerate(a.scan):
            ot, peak, log = run_raymap(a, scan, workdir, i)
            print("# " + log)
            items.append((ot, peak, scan))
        print("%-34s %5s %10s %9s %9s  %-50s %s" % (
            "map", "res", "nodes", "max rows", "peak", "rows per PE (octant 0..7)",
            "Rows (power of 2)"))
        for path, peak, scan in items:
            hdr, rows, nodes, kind = count_file(path)
            # Row 0 is the PE root's row even while the PE is empty: PE_ROWS_USED and
            # PE_ROWS_HWM of an empty PE read 1.
            rows = [max(1, r) for r in rows]
            if peak is not None:
                peak = [max(1, r) for r in peak]
            if "size" in hdr and int(hdr["size"]) != nodes:
                print("warning: %s: header says %s nodes, read %d" % (path, hdr["size"], nodes),
                      file=sys.stderr)
            m = max(rows)
            res = hdr.get("res", "?")
            name = os.path.basename(scan or path)
            note = " (lower bound: ML map)" if kind == "bt" else ""
            if peak is not None:
                if peak[rows.index(m)] < m:
                    raise SystemExit("%s: peak below the final count (raymap bug)" % name)
                note = " (of the peak)"
            print("%-34s %5s %10d %9d %9s  %-50s %d%s" % (
                name, res, nodes, m, max(peak) if peak else "-", " ".join(str(r) for r in rows),
                pow2(max(peak) if peak else m), note))
            if peak is not None:
                print("%-34s %5s %10s %9s %9s  %-50s" % ("", "", "", "", "peak:",
                                                         " ".join(str(r) for r in peak)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
