#!/usr/bin/env python3
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
"""Yosys script that turns the generic netlist of make synth (omu_top_generic.json) into a
flat Verilog netlist of the cells of constraints/check/omu_unit.lib, for OpenSTA.

  unit_netlist.py GENERIC.json OUT.v [COUNTDIR] > convert.ys; yosys -s convert.ys

Yosys gates become the library's gates of the same function and port names; flip-flops with
enables or synchronous resets are legalized into plain, async-reset or async-set flops plus
logic (dfflegalize); each omu_sram_1rw_macro black box becomes SRAM_<Depth>X<Width>.
With COUNTDIR, Yosys also writes there the number of flops with an asynchronous reset or set
(async_resets_all.txt) and of those whose reset pin is the rst_ni port itself
(async_resets_rst_ni.txt), as "N objects." lines.
"""
import os
import json
import sys

GATES = [("$_BUF_", "BUF"), ("$_NOT_", "INV"), ("$_AND_", "AND2"), ("$_NAND_", "NAND2"),
         ("$_OR_", "OR2"), ("$_NOR_", "NOR2"), ("$_XOR_", "XOR2"), ("$_XNOR_", "XNOR2"),
         ("$_ANDNOT_", "ANDNOT2"), ("$_ORNOT_", "ORNOT2"), ("$_MUX_", "MUX2"),
         ("$_NMUX_", "NMUX2"), ("$_AOI3_", "AOI3"), ("$_OAI3_", "OAI3"), ("$_AOI4_", "AOI4"),
         ("$_OAI4_", "OAI4"), ("$_DFF_P_", "DFF"), ("$_DFF_PN0_", "DFFR"), ("$_DFF_PN1_", "DFFS")]


def main():
    if len(sys.argv) not in (3, 4):
        raise SystemExit(__doc__)
    src, out = sys.argv[1], sys.argv[2]
    countdir = sys.argv[3] if len(sys.argv) == 4 else None
    with open(src, encoding="utf-8") as f:
        netlist = json.load(f)
    shapes = set()
    for m in netlist["modules"].values():
        for c in m["cells"].values():
            if c["type"] == "omu_sram_1rw_macro":
                p = c["parameters"]
                shapes.add((int(p["Depth"], 2), int(p["Width"], 2)))
    lines = ["read_json %s" % src, "hierarchy -top omu_top", "flatten"]
    for d, w in sorted(shapes):
        lines.append("chtype -set SRAM_%dX%d t:omu_sram_1rw_macro r:Depth=%d %%i r:Width=%d %%i"
                     % (d, w, d, w))
    lines += ["setparam -unset Depth -unset Width t:SRAM_*",
              "select -assert-none t:omu_sram_1rw_macro",
              "dfflegalize -cell $_DFF_P_ 01 -cell $_DFF_PN0_ 01 -cell $_DFF_PN1_ 01",
              "opt_clean -purge"]
    lines += ["chtype -map %s %s" % g for g in GATES]
    lines += ["hierarchy -top omu_top"]
    if countdir:
        # DFFR and DFFS have their reset/set on pin R; %x:+[R] follows the rst_ni wire to the
        # cells that have it on R (the library cells have no port directions here, so %x).
        lines += ["tee -q -o %s select -count t:DFFR t:DFFS"
                  % os.path.join(countdir, "async_resets_all.txt"),
                  "tee -q -o %s select -count w:rst_ni %%x:+[R] t:DFFR t:DFFS %%u %%i"
                  % os.path.join(countdir, "async_resets_rst_ni.txt")]
    lines += ["insbuf -buf BUF A Y",
              "select -assert-none t:$*",  # every cell is a library cell now
              "stat",
              "write_verilog -noexpr -noattr %s" % out]
    print("\n".join(lines))
    print("# SRAM shapes: %s" % ", ".join("%dx%d" % s for s in sorted(shapes)))


if __name__ == "__main__":
    main()
