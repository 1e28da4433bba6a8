#!/usr/bin/env python3
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
"""Checks and summary for scripts/synth.sh (Python 3 standard library only).

  synth_report.py analyze --flow parse|mem|generic|xilinx|depth --top TOP --rc RC --log LOG
                          --json JSON --seconds S --out RESULT.json [--report FILE]
                          [--part PART] [--params K=V,...]
      Judge one Yosys run. A failed run (RC != 0) is classified from its log (latch, missing
      module, check -assert, combinational loop, oversized memory, parse error, timeout).
      A run that finished is checked from its JSON netlist:
        - every cell type is a module of the design, a Yosys internal cell, or (generic flow
          only) the black box omu_sram_1rw_macro, or (xilinx flow only) a Xilinx primitive;
          any other black box is an error
        - no latch cells
        - mem flow: every omu_sram_1rw_synth instance holds exactly one $mem/$mem_v2 of
          Depth x Width with a registered read port, and their number equals the number of
          omu_sram_1rw instances in the hierarchy
        - generic flow: one omu_sram_1rw_macro per omu_sram_1rw instance, no behavioural
          model and no $mem left
        - xilinx flow (synth_xilinx): every omu_sram_1rw_synth instance is block RAM only:
          its RAMB36E1/RAMB18E1 cells add up to the 7-series minimum for Depth x Width
          (bram36_min) and it holds no LUT RAM and no flip-flops; there is no block RAM
          outside the SRAM model and no $mem left; the totals fit the part (--part, PARTS)
        - depth flow: logic depth per start/end kind (scripts/synth_depth.py); it reports,
          it does not judge
      Writes RESULT.json (numbers + errors) and prints one status line. Exit 1 on any error.
      The generic and xilinx flows also write a per-module table (--report FILE).

  synth_report.py scan FILE...
      Source check for constructs Yosys 0.23 accepts but gets wrong without an error
      (Verilator builds them correctly, so simulation cannot notice):
        - a packed dimension on a typedef'd type (`data_t [3:0] x;`, `pkg::word_t [7:0] p_i`,
          `typedef byte_t [3:0] w_t;`): Yosys drops the dimension, the net is only
          $bits(data_t) wide;
        - an unpacked array of a struct/union type (`pkg::node_t arr [8];`): Yosys makes one
          element-wide wire of it.
      Exit 1 if found.

  synth_report.py summary [--source-check FILE] RESULT.json...
      Print the compact summary of the given results (scripts/synth.sh saves it as
      summary.txt).
"""

import argparse
import collections
import json
import re
import sys

SRAM_WRAPPER = "omu_sram_1rw"
SRAM_MODEL = "omu_sram_1rw_synth"
SRAM_MACRO = "omu_sram_1rw_macro"

MEM_TYPES = {"$mem", "$mem_v2"}
RTL_FF_TYPES = {"$dff", "$dffe", "$adff", "$adffe", "$sdff", "$sdffe", "$sdffce", "$aldff",
                "$aldffe", "$dffsr", "$dffsre", "$ff"}
RTL_LATCH_TYPES = {"$dlatch", "$adlatch", "$dlatchsr", "$sr"}
GATE_FF_RE = re.compile(r"^\$_(DFF|DFFE|SDFF|SDFFE|SDFFCE|ALDFF|ALDFFE|DFFSR|DFFSRE|FF)_")
GATE_LATCH_RE = re.compile(r"^\$_(DLATCH|DLATCHSR|SR)_")


# ------------------------------------------------------------------------------------------
# Netlist helpers
# ------------------------------------------------------------------------------------------
def param_int(value, default=0):
    """Yosys JSON writes constants as bit strings (MSB first); x/z count as 0."""
    if isinstance(value, int):
        return value
    if isinstance(value, str) and re.fullmatch(r"[01xz]+", value):
        return int(value.replace("x", "0").replace("z", "0"), 2)
    return default


def attr_true(mod, name):
    return param_int(mod.get("attributes", {}).get(name, "0")) != 0


def base_name(name, mod=None):
    """Source-level module name of a (possibly derived, $paramod...) module."""
    if mod is not None and "hdlname" in mod.get("attributes", {}):
        return mod["attributes"]["hdlname"].lstrip("\\").split(" ")[-1]
    if name.startswith("$paramod"):
        return name.split("\\")[-1]
    return name.lstrip("\\")


def is_ff(cell_type):
    return cell_type in RTL_FF_TYPES or bool(GATE_FF_RE.match(cell_type))


def is_latch(cell_type):
    return cell_type in RTL_LATCH_TYPES or bool(GATE_LATCH_RE.match(cell_type))


def ff_bits(cell):
    if cell["type"] in RTL_FF_TYPES:
        return param_int(cell.get("parameters", {}).get("WIDTH", "1"), 1)
    return 1


def analyze_netlist(netlist, flow):
    """Return (numbers, errors) for one finished Yosys run."""
    mods = netlist["modules"]
    errors = []
    black = {n for n, m in mods.items() if attr_true(m, "blackbox") or attr_true(m, "whitebox")}
    tops = [n for n, m in mods.items() if attr_true(m, "top")]
    if len(tops) != 1:
        return {}, ["netlist has %d top modules (%s), expected 1" % (len(tops), tops)]
    top = tops[0]

    # Instance multiplicity of every non-black-box module below the top.
    inst = instance_counts(mods, top, black, errors)

    cells = collections.Counter()      # leaf cell type -> count over the whole hierarchy
    ffs = 0
    latches = []
    mems_sram = collections.Counter()  # (Depth, Width) -> count, memories inside the model
    mems_other = collections.Counter() # (module.memid, Depth, Width) -> count
    macros = collections.Counter()     # (Depth, Width) -> count
    unknown = collections.Counter()
    bad_black = collections.Counter()
    n_wrapper = 0
    n_model = 0

    for name, mult in inst.items():
        mod = mods[name]
        base = base_name(name, mod)
        if base == SRAM_WRAPPER:
            n_wrapper += mult
        if base == SRAM_MODEL:
            n_model += mult
            pdv = mod.get("parameter_default_values", {})
            depth = param_int(pdv.get("Depth", "0"))
            width = param_int(pdv.get("Width", "0"))
            mem_cells = [c for c in mod["cells"].values() if c["type"] in MEM_TYPES]
            model_ffs = sum(ff_bits(c) for c in mod["cells"].values() if is_ff(c["type"]))
            if flow == "generic":
                errors.append("behavioural model %s (%dx%d) is in the generic flow: "
                              "OMU_SRAM_BLACKBOX did not select the macro" % (name, depth, width))
            elif len(mem_cells) != 1:
                errors.append("%s %dx%d (%d instance(s)) was NOT inferred as one memory: "
                              "%d $mem cells, %d flip-flop bits"
                              % (SRAM_MODEL, depth, width, mult, len(mem_cells), model_ffs))
            else:
                p = mem_cells[0]["parameters"]
                size, mwidth = param_int(p.get("SIZE")), param_int(p.get("WIDTH"))
                if (size, mwidth) != (depth, width):
                    errors.append("%s %dx%d inferred a %dx%d memory"
                                  % (SRAM_MODEL, depth, width, size, mwidth))
                rd_clk = str(p.get("RD_CLK_ENABLE", "0"))
                if not rd_clk or "0" in rd_clk:
                    errors.append("%s %dx%d: read port is not registered inside the memory "
                                  "(RD_CLK_ENABLE=%s)" % (SRAM_MODEL, depth, width, rd_clk))
                mems_sram[(size, mwidth)] += mult
        for cname, cell in mod["cells"].items():
            t = cell["type"]
            if t in mods and t not in black:
                continue  # a submodule instance, counted through inst
            cells[t] += mult
            if t in black:
                if flow == "generic" and base_name(t, mods[t]) == SRAM_MACRO:
                    p = cell.get("parameters", {})
                    macros[(param_int(p.get("Depth", "0")), param_int(p.get("Width", "0")))] += mult
                else:
                    bad_black["%s (in %s)" % (t, base)] += mult
            elif not t.startswith("$"):
                unknown["%s (in %s)" % (t, base)] += mult
            elif is_ff(t):
                ffs += ff_bits(cell) * mult
            elif is_latch(t):
                latches.append("%s.%s (%s)" % (base, cname, t))
            elif t in MEM_TYPES and base != SRAM_MODEL:
                p = cell["parameters"]
                memid = str(p.get("MEMID", cname)).lstrip("\\")
                mems_other[("%s.%s" % (base, memid), param_int(p.get("SIZE")),
                            param_int(p.get("WIDTH")))] += mult

    for what, n in unknown.items():
        errors.append("missing module: cell type %s x%d is not defined" % (what, n))
    for what, n in bad_black.items():
        errors.append("unintended black box: %s x%d (only %s, and only in the generic flow)"
                      % (what, n, SRAM_MACRO))
    if latches:
        errors.append("latch cells: " + ", ".join(sorted(latches)))
    n_macro = sum(macros.values())
    if flow == "mem" and sum(mems_sram.values()) != n_wrapper:
        errors.append("memory inference: %d %s instances but %d inferred SRAM memories"
                      % (n_wrapper, SRAM_WRAPPER, sum(mems_sram.values())))
    if flow == "mem" and n_model != n_wrapper:
        errors.append("%d %s instances but %d %s instances"
                      % (n_wrapper, SRAM_WRAPPER, n_model, SRAM_MODEL))
    if flow == "generic":
        if n_macro != n_wrapper:
            errors.append("%d %s instances but %d %s cells"
                          % (n_wrapper, SRAM_WRAPPER, n_macro, SRAM_MACRO))
        left = [t for t in cells if t in MEM_TYPES]
        if left:
            errors.append("unmapped memories left after synth: %s" % left)

    def mem_list(counter):
        return [{"depth": d, "width": w, "count": n} for (d, w), n in sorted(counter.items())]

    numbers = {
        "top": top,
        "modules": {base_name(n, mods[n]) + ("" if n == top else " [%s]" % n): m
                    for n, m in sorted(inst.items())},
        "cells": dict(sorted(cells.items())),
        "cells_total": sum(n for t, n in cells.items()),
        "ff_bits": ffs,
        "latches": len(latches),
        "sram_wrappers": n_wrapper,
        "sram_memories": mem_list(mems_sram),
        "sram_memory_bits": sum(d * w * n for (d, w), n in mems_sram.items()),
        "other_memories": [{"name": k, "depth": d, "width": w, "count": n}
                           for (k, d, w), n in sorted(mems_other.items())],
        "macros": mem_list(macros),
        "macro_bits": sum(d * w * n for (d, w), n in macros.items()),
    }
    return numbers, errors


# ------------------------------------------------------------------------------------------
# Per-module tables (generic and xilinx flows)
# ------------------------------------------------------------------------------------------
def instance_counts(mods, top, black, errors=None):
    """Module name -> number of instances below (and including) top. A hierarchy deeper than
    64 levels (a recursion) is cut there and reported in errors, if given."""
    inst = collections.Counter()

    def walk(name, mult, depth):
        if depth > 64:
            if errors is not None and not any("hierarchy deeper" in e for e in errors):
                errors.append("hierarchy deeper than 64 levels below %s (recursion?)" % top)
            return
        inst[name] += mult
        for cell in mods[name]["cells"].values():
            t = cell["type"]
            if t in mods and t not in black:
                walk(t, mult, depth + 1)

    walk(top, 1, 0)
    return inst


def module_label(name, mod, top):
    """Readable name of a (derived) module: base name + the parameters that derived it."""
    base = base_name(name, mod)
    if name == top:
        return base
    pdv = mod.get("parameter_default_values", {})
    ps = ",".join("%s=%d" % (k, param_int(v)) for k, v in sorted(pdv.items())
                  if re.fullmatch(r"[01xz]+", str(v)))
    return "%s(%s)" % (base, ps) if ps else base


def own_and_total(mods, top, black, classify):
    """Per module: own counters (cells directly inside) and totals including children.

    classify(cell) -> dict of counter increments for a leaf cell."""
    own = {}
    for name in instance_counts(mods, top, black):
        c = collections.Counter()
        for cell in mods[name]["cells"].values():
            t = cell["type"]
            if t in mods and t not in black:
                continue
            c.update(classify(cell))
        own[name] = c
    total = {}

    def tot(name, depth=0):
        if name in total:
            return total[name]
        c = collections.Counter(own[name])
        for cell in mods[name]["cells"].values():
            t = cell["type"]
            if t in mods and t not in black and depth < 64:
                c.update(tot(t, depth + 1))
        total[name] = c
        return c

    for name in own:
        tot(name)
    return own, total


def module_table(mods, top, black, classify, columns, title):
    """Text table: one row per module in hierarchy order (children indented under their
    first parent, the bigger first), own cells and cells including the children."""
    inst = instance_counts(mods, top, black)
    own, total = own_and_total(mods, top, black, classify)
    order = []
    seen = set()

    def dfs(name, depth):
        if name in seen or depth > 64:
            return
        seen.add(name)
        order.append((name, depth))
        kids = {c["type"] for c in mods[name]["cells"].values()
                if c["type"] in mods and c["type"] not in black}
        for k in sorted(kids, key=lambda k: (-sum(total[k].values()), k)):
            dfs(k, depth + 1)

    dfs(top, 0)
    rows = [("  " * d + module_label(n, mods[n], top), inst[n], own[n], total[n])
            for n, d in order]
    w = max([len(r[0]) for r in rows] + [len("module")])
    hdr = "%-*s %5s  " % (w, "module", "inst") + " ".join("%9s" % c for c, _ in columns)
    out = [title, "", "own cells of one instance (children not included):", hdr, "-" * len(hdr)]
    for label, n, o, _ in rows:
        out.append("%-*s %5d  " % (w, label, n) + " ".join("%9s" % fmt_num(o.get(k, 0))
                                                           for _, k in columns))
    out += ["", "one instance including its children (inst = instances in the whole design):",
            hdr, "-" * len(hdr)]
    for label, n, _, t in rows:
        out.append("%-*s %5d  " % (w, label, n) + " ".join("%9s" % fmt_num(t.get(k, 0))
                                                           for _, k in columns))
    return "\n".join(out) + "\n", {label.strip(): {"instances": n, "own": dict(o), "total": dict(t)}
                                    for label, n, o, t in rows}


def fmt_num(v):
    if isinstance(v, float) and not v.is_integer():
        return "%.1f" % v
    return "%d" % v


def generic_classify(cell):
    t = cell["type"]
    c = {"cells": 1}
    if is_ff(t):
        c["ff_bits"] = ff_bits(cell)
    elif t.lstrip("\\") == SRAM_MACRO or t.endswith("\\" + SRAM_MACRO):
        p = cell.get("parameters", {})
        c["sram_macros"] = 1
        c["sram_bits"] = param_int(p.get("Depth", "0")) * param_int(p.get("Width", "0"))
    elif t.startswith("$_"):
        c["gates"] = 1
    return c


GENERIC_COLUMNS = [("cells", "cells"), ("gates", "gates"), ("FF bits", "ff_bits"),
                   ("macros", "sram_macros"), ("SRAM bits", "sram_bits")]


# ------------------------------------------------------------------------------------------
# Xilinx 7-series flow
# ------------------------------------------------------------------------------------------
# Resources of the parts the reduced-memory configuration is sized for (7-series data
# sheets DS180 table 2/3: slice LUTs, flip-flops, 36 Kb block RAMs, DSP48E1 slices).
PARTS = {
    "xc7a200t": {"luts": 133800, "ffs": 267600, "bram36": 365, "dsps": 740},
    "xc7k325t": {"luts": 203800, "ffs": 407600, "bram36": 445, "dsps": 840},
    "xc7k410t": {"luts": 254200, "ffs": 508400, "bram36": 795, "dsps": 1540},
}
XILINX_LUT = re.compile(r"^LUT[1-6]$")
XILINX_FF = re.compile(r"^FD(RE|SE|CE|PE)(_1)?$")
XILINX_LATCH = re.compile(r"^(LD|LDC|LDP|LDCE|LDPE|LDCPE)(_1)?$")
# LUT RAM / SRL primitives and the LUTs each one occupies.
XILINX_LUTMEM = {"RAM16X1S": 1, "RAM32X1S": 1, "RAM64X1S": 1, "RAM128X1S": 2, "RAM256X1S": 4,
                 "RAM16X1D": 2, "RAM32X1D": 2, "RAM64X1D": 2, "RAM128X1D": 4, "RAM32M": 4,
                 "RAM64M": 4, "RAM32M16": 8, "RAM64M8": 8, "SRL16E": 1, "SRLC32E": 1,
                 "SRLC16E": 1}


def bram36_min(depth, width):
    """Fewest 36 Kb block RAMs (a RAMB18E1 counts 0.5) that hold depth x width on 7-series.

    Aspect ratios of RAMB36E1 / RAMB18E1 (UG473 tables 1-7/1-8): 32Kx1 ... 1Kx36 (TDP) and
    512x72 (SDP); RAMB18E1: 16Kx1 ... 1Kx18 and 512x36. Banks are tiled in depth and width
    with one aspect ratio."""
    shapes = [(1.0, d, w) for d, w in ((32768, 1), (16384, 2), (8192, 4), (4096, 9),
                                       (2048, 18), (1024, 36), (512, 72))]
    shapes += [(0.5, d, w) for d, w in ((16384, 1), (8192, 2), (4096, 4), (2048, 9),
                                        (1024, 18), (512, 36))]
    return min(cost * -(-depth // d) * -(-width // w) for cost, d, w in shapes)


def xilinx_classify(cell):
    t = cell["type"]
    c = {"cells": 1}
    if XILINX_LUT.match(t):
        c["luts"] = 1
    elif XILINX_FF.match(t):
        c["ffs"] = 1
    elif t in XILINX_LUTMEM:
        c["lutram_cells"] = 1
        c["lutram_luts"] = XILINX_LUTMEM[t]
    elif t == "RAMB36E1":
        c["ramb36"] = 1
        c["bram36"] = 1.0
    elif t == "RAMB18E1":
        c["ramb18"] = 1
        c["bram36"] = 0.5
    elif t.startswith("DSP48"):
        c["dsps"] = 1
    elif t == "CARRY4":
        c["carry4"] = 1
    elif t in ("MUXF7", "MUXF8"):
        c["muxf"] = 1
    elif XILINX_LATCH.match(t):
        c["latches"] = 1
    return c


XILINX_COLUMNS = [("cells", "cells"), ("LUTs", "luts"), ("FFs", "ffs"), ("LUTRAM", "lutram_luts"),
                  ("CARRY4", "carry4"), ("MUXF7/8", "muxf"), ("RAMB36", "ramb36"),
                  ("RAMB18", "ramb18"), ("BRAM36eq", "bram36"), ("DSP48", "dsps")]


def is_vendor_cell(mod):
    """A Xilinx primitive: a black box that synth_xilinx read from its cell library."""
    src = str(mod.get("attributes", {}).get("src", ""))
    return (attr_true(mod, "blackbox") or attr_true(mod, "whitebox")) and "/xilinx/cells_" in src


def analyze_xilinx(netlist, part):
    mods = netlist["modules"]
    errors = []
    black = {n for n, m in mods.items() if attr_true(m, "blackbox") or attr_true(m, "whitebox")}
    tops = [n for n, m in mods.items() if attr_true(m, "top")]
    if len(tops) != 1:
        return {}, ["netlist has %d top modules (%s), expected 1" % (len(tops), tops)], ""
    top = tops[0]
    inst = instance_counts(mods, top, black)
    own, total = own_and_total(mods, top, black, xilinx_classify)
    design = total[top]

    bad_black = collections.Counter()
    unknown = collections.Counter()
    leftovers = collections.Counter()
    for name, mult in inst.items():
        for cell in mods[name]["cells"].values():
            t = cell["type"]
            if t in mods and t not in black:
                continue
            if t in mods:
                if not is_vendor_cell(mods[t]):
                    bad_black["%s (in %s)" % (t, base_name(name, mods[name]))] += mult
            elif t.startswith("$"):
                leftovers[t] += mult
            else:
                unknown["%s (in %s)" % (t, base_name(name, mods[name]))] += mult
    for what, n in unknown.items():
        errors.append("missing module: cell type %s x%d is not defined" % (what, n))
    for what, n in bad_black.items():
        errors.append("unintended black box: %s x%d (only Xilinx primitives may be black boxes "
                      "in the xilinx flow)" % (what, n))
    if leftovers:
        errors.append("Yosys cells left after synth_xilinx (not mapped to primitives): %s"
                      % dict(leftovers))
    if design.get("latches"):
        errors.append("latch primitives: %d (LDCE/LDPE)" % design["latches"])

    # Every SRAM model instance: block RAM only, the 7-series minimum.
    banks = []
    bram_in_models = 0.0
    n_wrapper = 0
    for name, mult in inst.items():
        base = base_name(name, mods[name])
        if base == SRAM_WRAPPER:
            n_wrapper += mult
        if base != SRAM_MODEL:
            continue
        pdv = mods[name].get("parameter_default_values", {})
        depth = param_int(pdv.get("Depth", "0"))
        width = param_int(pdv.get("Width", "0"))
        o = own[name]
        expect = bram36_min(depth, width)
        got = o.get("bram36", 0.0)
        bram_in_models += got * mult
        banks.append({"depth": depth, "width": width, "count": mult, "bram36": got,
                      "ramb36": o.get("ramb36", 0), "ramb18": o.get("ramb18", 0),
                      "expected_bram36": expect, "luts": o.get("luts", 0),
                      "ffs": o.get("ffs", 0), "lutram_luts": o.get("lutram_luts", 0)})
        what = "%s %dx%d (%d instance(s))" % (SRAM_MODEL, depth, width, mult)
        if got == 0:
            errors.append("%s was NOT mapped to block RAM: 0 RAMB36E1/RAMB18E1, %d LUT RAM "
                          "LUTs, %d flip-flops" % (what, o.get("lutram_luts", 0), o.get("ffs", 0)))
        elif got != expect:
            errors.append("%s: %s block RAM (36 Kb units: %d RAMB36E1 + %d RAMB18E1), expected "
                          "%s (the 7-series minimum for this shape)"
                          % (what, fmt_num(got), o.get("ramb36", 0), o.get("ramb18", 0),
                             fmt_num(expect)))
        if got and (o.get("lutram_luts") or o.get("ffs")):
            errors.append("%s is not block RAM only: %d LUT RAM LUTs, %d flip-flops beside its "
                          "block RAMs" % (what, o.get("lutram_luts", 0), o.get("ffs", 0)))
    n_model = sum(b["count"] for b in banks)
    if n_model != n_wrapper:
        errors.append("%d %s instances but %d %s instances" % (n_wrapper, SRAM_WRAPPER, n_model,
                                                               SRAM_MODEL))
    outside = design.get("bram36", 0.0) - bram_in_models
    if outside:
        where = ["%s x%d: %s" % (module_label(n, mods[n], top), inst[n], fmt_num(own[n]["bram36"]))
                 for n in inst if own[n].get("bram36") and base_name(n, mods[n]) != SRAM_MODEL]
        errors.append("block RAM outside %s: %s x 36 Kb in %s (every memory belongs behind "
                      "%s)" % (SRAM_MODEL, fmt_num(outside), ", ".join(where), SRAM_WRAPPER))

    fit = {}
    use = {"luts": design.get("luts", 0) + design.get("lutram_luts", 0),
           "ffs": design.get("ffs", 0), "bram36": design.get("bram36", 0.0),
           "dsps": design.get("dsps", 0)}
    for pname, res in PARTS.items():
        fit[pname] = {k: round(100.0 * use[k] / res[k], 1) for k in res}
    if part:
        if part not in PARTS:
            errors.append("unknown part %s (known: %s)" % (part, ", ".join(PARTS)))
        else:
            over = ["%s %s > %s" % (k, fmt_num(use[k]), PARTS[part][k]) for k in PARTS[part]
                    if use[k] > PARTS[part][k]]
            if over:
                errors.append("does not fit %s: %s" % (part, ", ".join(over)))

    table, per_module = module_table(mods, top, black, xilinx_classify, XILINX_COLUMNS,
                                     "synth_xilinx (7-series) of %s: Xilinx primitives per module"
                                     % base_name(top, mods[top]))
    numbers = {
        "top": top,
        "cells": {t: n for t, n in sorted(collections.Counter(
            {t: n for t, n in count_leaf_types(mods, inst, black).items()}).items())},
        "cells_total": design.get("cells", 0),
        "luts": design.get("luts", 0),
        "lutram_luts": design.get("lutram_luts", 0),
        "ffs": design.get("ffs", 0),
        "ff_bits": design.get("ffs", 0),
        "carry4": design.get("carry4", 0),
        "muxf": design.get("muxf", 0),
        "ramb36": design.get("ramb36", 0),
        "ramb18": design.get("ramb18", 0),
        "bram36": design.get("bram36", 0.0),
        "dsps": design.get("dsps", 0),
        "banks": banks,
        "sram_wrappers": n_wrapper,
        "fit_percent": fit,
        "part": part,
        "modules": per_module,
    }
    return numbers, errors, table


def count_leaf_types(mods, inst, black):
    c = collections.Counter()
    for name, mult in inst.items():
        for cell in mods[name]["cells"].values():
            t = cell["type"]
            if t in mods and t not in black:
                continue
            c[t] += mult
    return c


# ------------------------------------------------------------------------------------------
# Log classification for a failed run
# ------------------------------------------------------------------------------------------
def classify_failure(log_text, rc, timeout):
    lines = log_text.splitlines()
    if rc == 124:
        return ["timeout: Yosys ran longer than %s s (a memory mapped to flip-flops?)" % timeout]
    err_idx = next((i for i, l in enumerate(lines) if re.match(r"^(\S+:\d+: )?ERROR:", l)), None)
    if err_idx is None:
        tail = " | ".join(l for l in lines[-5:] if l.strip())
        return ["yosys exited with status %d and no ERROR line (killed? out of memory?): %s"
                % (rc, tail or "empty log")]
    err = lines[err_idx]
    before = lines[:err_idx]
    m = re.match(r"^(\S+:\d+): ERROR: (.*)", err)
    if m:  # front-end error with a source location: that is the whole story
        hint = ""
        if "USER_TYPE" in m.group(2):
            hint = (" (Yosys 0.23 takes no type name where it expects an expression, e.g. "
                    "$bits(type_t) or type_t'(x): use $bits(a_signal) or a package localparam; "
                    "see docs/style.md)")
        elif "TOK_IMPORT" in m.group(2) or "import" in m.group(2):
            hint = " (Yosys 0.23 rejects import: write pkg::name)"
        elif "Can't find object for defparam" in m.group(2):
            hint = (" (chparam of the xilinx flow: the top has no such parameter; set "
                    "SYNTH_XILINX_PARAMS to the top's parameters, or empty for its defaults)")
        return ["yosys error: %s: %s%s" % (m.group(1), m.group(2), hint)]

    def last_pass_lines(marker):
        start = max((i for i, l in enumerate(before) if marker in l), default=None)
        return [] if start is None else before[start:]

    if "is not part of the design" in err:
        return ["missing module: " + err[len("ERROR: "):]]
    if "Latch inferred" in err:  # Yosys itself rejects a latch in always_comb
        return ["latch inferred: " + err[len("ERROR: "):]]
    if "selection is not empty" in err:
        # synth.sh logs "synth-check: NAME" before each select -assert-none; Yosys lists the
        # offending objects after the ERROR line ("Selection contains:").
        check = next((l.split(":", 1)[1].strip() for l in reversed(before)
                      if l.startswith("synth-check:")), "")
        objs = []
        for l in lines[err_idx + 1:]:
            if l.startswith("Selection contains:"):
                continue
            if not l.strip() or l.startswith(("End of script", "Warning:", "Yosys ", "Time spent")):
                break
            objs.append(l.strip())
        listed = ", ".join(objs[:12]) + (" ..." if len(objs) > 12 else "")
        if check == "latch" or "dlatch" in err:
            found = [l.strip() for l in before if "Latch inferred for signal" in l]
            return ["latch inferred: " + (" | ".join(found[:8]) if found else listed or err)]
        if check == "big-memory" or "SIZE" in err:
            return ["memory would become flip-flops (a $mem with >= %s rows before memory_map; "
                    "is OMU_SRAM_BLACKBOX in effect? every big memory must be an %s): %s"
                    % (re.search(r"SIZE>=(\d+)", err).group(1) if "SIZE>=" in err else "?",
                       SRAM_WRAPPER, listed or err)]
        return ["%s: %s" % (check or "select -assert-none", listed or err)]
    if "check -assert" in err or "problems in 'check" in err or "problems during" in err:
        body = last_pass_lines("Executing CHECK pass")
        msgs = []
        for i, l in enumerate(body):
            if l.startswith("Warning:"):
                msgs.append(l[len("Warning: "):].strip())
                for extra in body[i + 1:i + 6]:
                    if extra.startswith("    ") and extra.strip():
                        msgs[-1] += " " + extra.strip()
                    else:
                        break
        loop = any("loop" in m for m in msgs)
        kind = "combinational loop" if loop else "check -assert"
        return ["%s: %s" % (kind, " | ".join(msgs[:8]) if msgs else err)]
    if "SCC" in err or "scc" in err:
        body = last_pass_lines("Executing SCC pass")
        found = [l.strip() for l in body if "Found an SCC" in l or "Cell" in l][:12]
        return ["combinational loop (scc): %s%s" % (err, (" | " + " | ".join(found)) if found else "")]
    # Parse/elaboration error: keep the ERROR line and the few lines before it.
    ctx = [l.strip() for l in before[-3:] if l.strip() and not l.startswith("-- ")]
    return ["yosys error: " + err[len("ERROR: "):] + ((" (after: " + " | ".join(ctx) + ")") if ctx else "")]


# ------------------------------------------------------------------------------------------
# Commands
# ------------------------------------------------------------------------------------------
def warnings_of(log_text):
    return sorted({l.strip() for l in log_text.splitlines() if l.startswith("Warning:")})


def cmd_analyze(a):
    try:
        with open(a.log, encoding="utf-8", errors="replace") as f:
            log_text = f.read()
    except OSError:
        log_text = ""
    # CPU time of the Yosys run (the sum of the CPU lines its log has).
    cpu = re.findall(r"CPU: user ([0-9.]+)s system ([0-9.]+)s", log_text)
    result = {"top": a.top, "flow": a.flow, "seconds": a.seconds, "rc": a.rc,
              "cpu_seconds": round(sum(float(u) + float(s) for u, s in cpu), 1) if cpu else None,
              "params": a.params or "", "part": a.part or "",
              "warnings": warnings_of(log_text), "errors": [], "numbers": {}}
    table = ""
    if a.rc != 0:
        result["errors"] = classify_failure(log_text, a.rc, a.timeout)
    elif a.flow != "parse":
        try:
            with open(a.json, encoding="utf-8") as f:
                netlist = json.load(f)
            if a.flow == "xilinx":
                result["numbers"], result["errors"], table = analyze_xilinx(netlist, a.part)
            elif a.flow == "depth":
                result["numbers"], result["errors"] = analyze_depth(netlist)
            else:
                result["numbers"], result["errors"] = analyze_netlist(netlist, a.flow)
                if a.flow == "generic" and result["numbers"]:
                    mods = netlist["modules"]
                    black = {n for n, m in mods.items()
                             if attr_true(m, "blackbox") or attr_true(m, "whitebox")}
                    top = [n for n, m in mods.items() if attr_true(m, "top")][0]
                    table, result["numbers"]["modules"] = module_table(
                        mods, top, black, generic_classify, GENERIC_COLUMNS,
                        "generic synth of %s (-DOMU_SRAM_BLACKBOX): Yosys gates per module"
                        % a.top)
        except (OSError, ValueError) as e:
            result["errors"] = ["cannot read the netlist %s: %s" % (a.json, e)]
    if a.report:
        with open(a.report, "w", encoding="utf-8") as f:
            if table:
                f.write(table)
            elif a.flow == "depth" and result["numbers"]:
                f.write(depth_report(result["numbers"], a.top))
            else:
                f.write("no report: %s\n" % "; ".join(result["errors"] or ["no netlist"]))
    with open(a.out, "w", encoding="utf-8") as f:
        json.dump(result, f, indent=1)
    status = "ok" if not result["errors"] else "FAIL"
    print("synth %-16s %-8s %-4s %6.1f s" % (a.top, a.flow, status, a.seconds))
    for e in result["errors"]:
        print("  error: " + e)
    return 1 if result["errors"] else 0


def analyze_depth(netlist):
    import synth_depth  # scripts/synth_depth.py, next to this file
    try:
        r = synth_depth.analyze(netlist, paths=3)
    except ValueError as e:
        return {}, ["depth flow: %s" % e]
    errors = []
    if r["unknown"]:
        errors.append("depth flow: cells that are neither gates, flip-flops nor SRAM macros: %s"
                      % r["unknown"])
    pairs = [{k: v for k, v in p.items()} for p in r["pairs"]]
    return {"top": r["top"], "gates": r["gates"], "pairs": pairs,
            "max_levels": max([p["levels"] for p in pairs] or [0])}, errors


def depth_report(n, top):
    out = ["logic depth of %s (ESTIMATE): 2-input AND levels of the flattened AIG" % top,
           "(synth -flatten -noabc; abc -g AND with a delay-oriented script; inverters count 0;",
           " start/end kinds: in = module input, reg = flip-flop, sram = SRAM macro port, "
           "out = module output)", "", "%d AND gates" % n["gates"], ""]
    for p in n["pairs"]:
        out.append("%-4s -> %-4s %4d levels" % (p["from"], p["to"], p["levels"]))
        for q in p["paths"]:
            out.append("    %4d  end %s" % (q["levels"], q["end"]))
            out.append("          through " + (" > ".join(q["through"]) or "-"))
    return "\n".join(out) + "\n"


def fmt_mems(mems):
    return ", ".join("%dx %dx%d" % (m["count"], m["depth"], m["width"]) for m in mems) or "none"


def fmt_cells(cells, limit=None):
    items = sorted(cells.items(), key=lambda kv: (-kv[1], kv[0]))
    if limit is not None and len(items) > limit:
        rest = sum(n for _, n in items[limit:])
        items = items[:limit] + [("(%d more types)" % (len(items) - limit), rest)]
    return ", ".join("%s %d" % (t, n) for t, n in items)


def strip_comments(text):
    """Blank out comments and strings, keeping line numbers and columns."""
    def blank(m):
        return re.sub(r"[^\n]", " ", m.group(0))
    return re.sub(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"', blank, text, flags=re.S)


def typedef_names(text):
    """Return (all typedef names, struct/union typedef names)."""
    names = set()
    structs = set()
    for m in re.finditer(r"\btypedef\b", text):
        rest = text[m.end():]
        kw = re.match(r"\s*(struct|union|enum)\b", rest)
        if kw:
            start = rest.find("{")
            if start < 0:
                continue
            depth = 0
            for i in range(start, len(rest)):
                depth += {"{": 1, "}": -1}.get(rest[i], 0)
                if depth == 0:
                    n = re.match(r"\s*(\w+)", rest[i + 1:])
                    if n:
                        names.add(n.group(1))
                        if kw.group(1) != "enum":
                            structs.add(n.group(1))
                    break
        else:
            n = re.match(r"[^;]*?(\w+)\s*(?:\[[^\]]*\]\s*)*;", rest)
            if n:
                names.add(n.group(1))
    return names, structs


def cmd_scan(a):
    texts = {}
    for path in a.files:
        with open(path, encoding="utf-8", errors="replace") as f:
            texts[path] = strip_comments(f.read())
    names = set()
    structs = set()
    for t in texts.values():
        n, st = typedef_names(t)
        names |= n
        structs |= st
    problems = []
    if structs:
        # `pkg::node_t arr_q [8];`: Yosys 0.23 makes one element-wide wire of it (no memory,
        # no list of registers); the other elements vanish, only `check` notices undriven bits.
        arr = re.compile(r"(?<![\w$'])(?:\w+::)?(%s)\s+(\w+)\s*\[" % "|".join(
            sorted(map(re.escape, structs), key=len, reverse=True)))
        for path, t in texts.items():
            for m in arr.finditer(t):
                line = t.count("\n", 0, m.start()) + 1
                problems.append("%s:%d: `%s [`: unpacked array of the struct type %s; Yosys "
                                "0.23 turns it into ONE element-wide wire (elements lost); use "
                                "an array of a vector type (logic [$bits-1:0] or a word_t "
                                "typedef) and convert per element"
                                % (path, line, " ".join(m.group(0).rstrip("[").split()),
                                   m.group(1)))
    if names:
        use = re.compile(r"(?<![\w$'])(?:\w+::)?(%s)\s*(\[[^\]]*\](?:\s*\[[^\]]*\])*)"
                         % "|".join(sorted(map(re.escape, names), key=len, reverse=True)))
        for path, t in texts.items():
            for m in use.finditer(t):
                after = t[m.end():]
                stmt_start = max(t.rfind(";", 0, m.start()), t.rfind("\n\n", 0, m.start()))
                stmt = t[stmt_start + 1:m.start()]
                # `typedef logic [7:0] mem_t [16];` declares mem_t with an unpacked dimension.
                if re.search(r"\btypedef\b", stmt) and re.match(r"\s*;", after):
                    continue
                line = t.count("\n", 0, m.start()) + 1
                problems.append("%s:%d: `%s`: Yosys 0.23 silently drops a packed dimension on "
                                "the typedef'd type %s (the signal becomes $bits(%s) wide); "
                                "write a flat vector logic [N*W-1:0] with [i*W +: W], or an "
                                "unpacked array" % (path, line, " ".join(m.group(0).split()),
                                                     m.group(1), m.group(1)))
    for p in problems:
        print("  error: " + p)
    print("synth source check: %d file(s), %s" % (len(texts), "ok" if not problems
                                                    else "%d problem(s)" % len(problems)))
    return 1 if problems else 0


def fmt_cpu(r):
    return "%.1fs" % r["cpu_seconds"] if r.get("cpu_seconds") is not None else "-"


def xilinx_line(n):
    fit = n.get("fit_percent", {})
    fits = "; ".join("%s: LUT %s%%, BRAM %s%%, DSP %s%%" % (p, f["luts"], f["bram36"], f["dsps"])
                     for p, f in fit.items() if p in ("xc7a200t", "xc7k325t", "xc7k410t"))
    return ("LUT %d + LUTRAM %d, FF %d, BRAM36 %s (RAMB36E1 %d + RAMB18E1 %d), DSP48E1 %d, "
            "CARRY4 %d (%s)" % (n["luts"], n["lutram_luts"], n["ffs"], fmt_num(n["bram36"]),
                                n["ramb36"], n["ramb18"], n["dsps"], n["carry4"], fits))


def depth_line(n):
    inner = ["%s->%s %s" % (p["from"], p["to"], fmt_num(p["levels"])) for p in n["pairs"]
             if p["from"] != "in" and p["to"] != "out"]
    ports = ["%s->%s %s" % (p["from"], p["to"], fmt_num(p["levels"])) for p in n["pairs"]
             if p["from"] == "in" or p["to"] == "out"]
    return "levels (2-input AND): " + "; ".join(
        x for x in (", ".join(inner), "ports: " + ", ".join(ports) if ports else "") if x)


def cmd_summary(a):
    results = []
    for path in a.results:
        with open(path, encoding="utf-8") as f:
            results.append(json.load(f))
    # Warnings raised while reading the sources appear in every run: show them once (parse).
    read_warnings = set()
    for r in results:
        if r["flow"] == "parse":
            read_warnings |= set(r["warnings"])
    for r in results:
        if r["flow"] != "parse":
            r["warnings"] = [w for w in r["warnings"] if w not in read_warnings]
    out = []
    out.append("OMU synthesis summary (Yosys 0.23; generic cells are not an ASIC area)")
    out.append("mem flow: behavioural SRAM model, proc/opt/memory -nomap (memories kept as $mem)")
    out.append("generic flow: -DOMU_SRAM_BLACKBOX, synth (each SRAM is one omu_sram_1rw_macro cell)")
    out.append("xilinx flow: synth_xilinx -family xc7, behavioural SRAM model -> block RAM, "
               "reduced-memory parameters")
    out.append("depth flow: -DOMU_SRAM_BLACKBOX, flat AIG, longest paths in 2-input AND levels "
               "(an ESTIMATE)")
    out.append("column yosys: CPU seconds of the Yosys processes (ABC, a child process, not "
               "included; the last line of synth.sh gives the total)")
    out.append("")
    if a.source_check:
        with open(a.source_check, encoding="utf-8") as f:
            out.extend(l.rstrip() for l in f if l.strip())
        out.append("")
    hdr = "%-16s %-8s %-6s %8s %8s %7s  %s" % ("top", "flow", "status", "cells", "FF bits",
                                              "yosys", "memories / macros / resources")
    out.append(hdr)
    out.append("-" * len(hdr))
    for r in results:
        n = r["numbers"]
        status = "ok" if not r["errors"] else "FAIL"
        if r["flow"] == "parse" and not r["errors"]:
            continue
        if not n:
            out.append("%-16s %-8s %-6s %8s %8s %7s  -" % (r["top"], r["flow"], status, "-",
                                                        "-", fmt_cpu(r)))
            continue
        if r["flow"] == "mem":
            mem = "SRAM $mem: " + (fmt_mems(n["sram_memories"]) + " = %d bits" % n["sram_memory_bits"]
                                   if n["sram_memories"] else "none")
        elif r["flow"] == "generic":
            mem = "macros: " + (fmt_mems(n["macros"]) + " = %d bits" % n["macro_bits"]
                                if n["macros"] else "none")
        elif r["flow"] == "xilinx":
            mem = "%s: LUT %d, FF %d, BRAM36 %s, DSP %d" % (
                r.get("params") or "default parameters", n["luts"] + n["lutram_luts"], n["ffs"],
                fmt_num(n["bram36"]), n["dsps"])
        else:
            mem = "max %d levels (%d AND gates)" % (n["max_levels"], n["gates"])
        cells = n.get("cells_total", n.get("gates", 0))
        ffb = n.get("ff_bits", 0)
        out.append("%-16s %-8s %-6s %8d %8s %7s  %s" % (r["top"], r["flow"], status, cells,
                                                     ffb if r["flow"] != "depth" else "-",
                                                     fmt_cpu(r), mem))
    out.append("")
    for r in results:
        n = r["numbers"]
        if r["flow"] == "parse" and not r["errors"] and not r["warnings"]:
            continue
        out.append("%s / %s" % (r["top"], r["flow"]) if r["flow"] != "parse"
                   else "reading the sources (all runs)")
        if n and r["flow"] in ("mem", "generic"):
            out.append("  cells: " + (fmt_cells(n["cells"], None if r["flow"] == "mem" else 24)
                                      or "none"))
            if n["other_memories"]:
                out.append("  other $mem (not SRAM; flip-flops after synth): " + ", ".join(
                    "%s %dx%d%s" % (m["name"], m["depth"], m["width"],
                                    "" if m["count"] == 1 else " x%d" % m["count"])
                    for m in n["other_memories"]))
            out.append("  omu_sram_1rw instances: %d" % n["sram_wrappers"])
        elif n and r["flow"] == "xilinx":
            out.append("  parameters: %s; part checked: %s" % (r.get("params") or "default",
                                                           r.get("part") or "none"))
            out.append("  " + xilinx_line(n))
            out.append("  banks: " + ", ".join(
                "%dx %dx%d -> %s BRAM36 each (expected %s)" % (
                    b["count"], b["depth"], b["width"], fmt_num(b["bram36"]),
                    fmt_num(b["expected_bram36"])) for b in n["banks"]))
            out.append("  cells: " + fmt_cells(n["cells"], 24))
        elif n and r["flow"] == "depth":
            out.append("  " + depth_line(n))
            if n["pairs"]:
                p = n["pairs"][0]["paths"][0]
                out.append("  longest: %d levels, end %s, through %s" % (
                    p["levels"], p["end"], " > ".join(p["through"]) or "-"))
        if r["warnings"]:
            out.append("  yosys warnings (%d unique): %s" % (len(r["warnings"]),
                                                            " | ".join(r["warnings"][:4])
                                                            + (" | ..." if len(r["warnings"]) > 4 else "")))
        for e in r["errors"]:
            out.append("  ERROR: " + e)
    print("\n".join(out))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    an = sub.add_parser("analyze")
    an.add_argument("--flow", choices=["parse", "mem", "generic", "xilinx", "depth"], required=True)
    an.add_argument("--top", required=True)
    an.add_argument("--rc", type=int, required=True)
    an.add_argument("--log", required=True)
    an.add_argument("--json", required=True)
    an.add_argument("--seconds", type=float, default=0.0)
    an.add_argument("--timeout", default="?")
    an.add_argument("--out", required=True)
    an.add_argument("--report", help="per-module table (generic, xilinx) or depth report")
    an.add_argument("--part", default="", help="xilinx flow: part the design must fit (PARTS)")
    an.add_argument("--params", default="", help="parameters the top was synthesized with")
    sc = sub.add_parser("scan")
    sc.add_argument("files", nargs="+")
    su = sub.add_parser("summary")
    su.add_argument("--source-check")
    su.add_argument("results", nargs="+")
    a = ap.parse_args()
    return {"analyze": cmd_analyze, "scan": cmd_scan, "summary": cmd_summary}[a.cmd](a)


if __name__ == "__main__":
    sys.exit(main())
