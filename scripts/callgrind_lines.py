#!/usr/bin/env python3
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
"""Self cost per source line of a callgrind profile of a verilated model, per clock edge.

callgrind_annotate gives functions; a verilated model's functions are thousands of lines long
and shared by every instance, so docs/simulator-speed.md attributes cost by line instead:

  callgrind_lines.py signals CALLGRIND.OUT VLDIR EDGES [N]
      Groups the self cost of every line of VLDIR's generated C++ by the signal the line
      assigns or tests (the nearest signal name at or above it: omu_top.u_core.gen_pe[3]...,
      or a PE-local __PVT__ name), divides by EDGES (the rising edges simulated inside the
      measured region) and prints the N largest groups; host code is grouped by file.
  callgrind_lines.py lines CALLGRIND.OUT FILE FIRST LAST EDGES [MIN]
      Prints the lines FIRST..LAST of the generated FILE that cost at least MIN instructions
      per edge, and their total (e.g. one function of the model).

EDGES: the model's _eval_nba calls in the region (callgrind_annotate --inclusive=yes shows
the call count), one per rising edge with scripts/simspeed.sh's builds.
"""
import collections
import os
import re
import sys

POS = re.compile(r'^(fl|fi|fe)=\((\d+)\)(?: (.*))?$')
CALLED = re.compile(r'^(cfi|cfl)=\((\d+)\)(?: (.*))?$')
SIGNAL = re.compile(r'(omu_top__DOT__[A-Za-z0-9_]+|__PVT__[A-Za-z0-9_]+|__V[A-Za-z0-9_]+)')


def self_costs(path):
    """{(file, line): Ir} of the lines' own cost (calls' inclusive costs left out)."""
    names, costs = {}, collections.Counter()
    cur, last, in_call = None, 0, False
    for raw in open(path, errors='replace'):
        line = raw.rstrip('\n')
        m = CALLED.match(line)
        if m:
            if m.group(3):
                names[m.group(2)] = m.group(3)
            continue
        m = POS.match(line)
        if m:
            if m.group(3):
                names[m.group(2)] = m.group(3)
            cur = names[m.group(2)]
            continue
        if line.startswith('calls='):
            in_call = True
            continue
        if not line or not (line[0].isdigit() or line[0] in '+-*'):
            continue
        parts = line.split()
        p = parts[0]
        if p[0] == '+':
            ln = last + int(p[1:])
        elif p[0] == '-':
            ln = last - int(p[1:])
        elif p == '*':
            ln = last
        else:
            ln = int(p)
        last = ln
        if in_call:  # the line after calls= is the call's inclusive cost
            in_call = False
            continue
        costs[(cur, ln)] += int(parts[1]) if len(parts) > 1 else 0
    return costs


def generated(f):
    """The file name of a line's file if it is the model's generated C++, else None."""
    if f and '/vl/' in f:
        return f.split('/vl/')[-1]
    if f and f.startswith('vl/'):
        return f[3:]
    if f and re.search(r'_vl/V[^/]*\.cpp$', f):
        return os.path.basename(f)
    return None


def cmd_signals(cg, vldir, edges, top):
    groups, sources = collections.Counter(), {}
    for (f, ln), c in self_costs(cg).items():
        g = generated(f)
        if g is None:
            groups['host: ' + (os.path.basename(f) if f else '?')] += c
            continue
        if g not in sources:
            p = os.path.join(vldir, g)
            sources[g] = open(p).read().split('\n') if os.path.exists(p) else []
        src = sources[g]
        key = '?'
        for j in range(min(ln, len(src)) - 1, max(ln - 40, 0) - 1, -1):
            m = SIGNAL.search(src[j])
            if m:
                key = m.group(1).replace('__DOT__', '.').replace('__BRA__', '[').replace('__KET__', ']')
                break
        if key.startswith('omu_top'):
            key = '.'.join(key.split('.')[:3])
        module = g.split('__DepSet')[0].split('.cpp')[0]
        groups[f'{module}: {key}'] += c
    total = sum(groups.values())
    print(f'{total / edges:9.1f}  total per edge')
    for k, c in groups.most_common(top):
        print(f'{c / edges:9.1f}  {k}')


def cmd_lines(cg, path, first, last, edges, minimum):
    name = os.path.basename(path)
    costs = {ln: c for (f, ln), c in self_costs(cg).items() if f and os.path.basename(f) == name}
    src = open(path).read().split('\n')
    total = 0.0
    for ln in range(first, last + 1):
        v = costs.get(ln, 0) / edges
        total += v
        if v >= minimum and ln <= len(src):
            print(f'{v:7.1f} {ln:6d}  {src[ln - 1][:120]}')
    print(f'{total:7.1f}  total of lines {first}..{last} per edge')


def main(argv):
    if len(argv) >= 5 and argv[1] == 'signals':
        cmd_signals(argv[2], argv[3], float(argv[4]), int(argv[5]) if len(argv) > 5 else 60)
    elif len(argv) >= 7 and argv[1] == 'lines':
        cmd_lines(argv[2], argv[3], int(argv[4]), int(argv[5]), float(argv[6]),
                  float(argv[7]) if len(argv) > 7 else 0.5)
    else:
        sys.stderr.write(__doc__)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
