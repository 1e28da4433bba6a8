#!/usr/bin/env python3
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
"""Write the GTKWave save files of verif/waves/ (or one retargeted to another PE or scope).

  scripts/gtkw.py pe  [--pe N] [--scope S] [-o FILE]   one PE: state machine, walk, banks, node
                                                       fields, walk-up/prune, prune stack, rows
  scripts/gtkw.py top [-o FILE]                        omu_top: AXI4-Lite, command FIFO, ray
                                                       caster output, scheduler, PE queues/busy
  scripts/gtkw.py all                                  regenerates verif/waves/*.gtkw

--scope is the hierarchical name of the PE: TOP.omu_top.u_core.gen_pe[N].u_pe in omu_top traces
(omu-sim, test_top), TOP.omu_core.gen_pe[N].u_pe in test_core, TOP.omu_pe in test_pe.
Signal names are those Verilator writes with --trace-structs (struct fields are separate
signals: req_i.key.x, rsp_o.lo). The test OmuSim.WaveViews checks every name against
a real omu-sim trace and that the committed files are what this script writes.
"""
import argparse
import os
import sys

HEX, BIN, DEC, SDEC, COMMENT = "@22", "@28", "@24", "@424", "@200"

# Encodings the views refer to (docs/pe.md).
STATES = "state_q: 0 Walk  1 Alloc  2 Up  3 ReadWait  4 Rsp"
TAGS = "tags: 2 bits per child, child i at [2i+1:2i]: 0 unknown  1 free  2 occupied  3 inner"
LOGODDS = "log-odds: s3.12 fixed point, signed decimal / 4096 (e000 = -8192 = -2.0)"


def pe_view(scope):
    s = scope + "."
    v = [
        ("-PE " + scope, None),
        ("-" + STATES, None),
        (BIN, "TOP.clk_i"),
        (BIN, s + "rst_ni"),
        (DEC, s + "state_q[2:0]"),
        (DEC, s + "lvl_q[3:0]"),
        (DEC, s + "tidx_q[3:0]"),
        (BIN, s + "expand_q"),
        (BIN, s + "noop"),
        (BIN, s + "refuse"),
        ("-request (op 0 update, 1 query, 2 read, 3 clear), the request queue's head, response", None),
        (BIN, s + "req_valid_i"),
        (BIN, s + "req_ready_o"),
        (DEC, s + "req_i.op[1:0]"),
        (BIN, s + "req_i.hit"),
        (HEX, s + "req_i.key.x[15:0]"),
        (HEX, s + "req_i.key.y[15:0]"),
        (HEX, s + "req_i.key.z[15:0]"),
        (BIN, s + "q_valid"),
        (BIN, s + "q_pop"),
        (DEC, s + "h_op[1:0]"),
        (HEX, s + "hk[47:0]"),
        (SDEC, s + "h_delta[16:0]"),
        (BIN, s + "rsp_valid_o"),
        (BIN, s + "rsp_ready_i"),
        (DEC, s + "rsp_o.status[1:0]"),
        (DEC, s + "rsp_o.depth[4:0]"),
        (SDEC, s + "rsp_o.lo[15:0]"),
        ("-the walk through the path cache: level index l = depth - 1, one bit per level", None),
        (BIN, s + "walk_on"),
        (HEX, s + "slot_v_q[15:0]"),
        (HEX, s + "wreach[15:0]"),
        (HEX, s + "wterm[15:0]"),
        (HEX, s + "wmiss[15:0]"),
        (DEC, s + "t_idx[3:0]"),
        (BIN, s + "t_ex"),
        (SDEC, s + "t_lo[15:0]"),
        (DEC, s + "m_idx[3:0]"),
        (DEC, s + "m_ptr[13:0]"),
        (SDEC, s + "leaf_lo[15:0]"),
        ("-bank accesses: one row address for all 8 banks; a fill is the read data of slot fill_idx_q", None),
        (HEX, s + "bank_req[7:0]"),
        (HEX, s + "bank_we[7:0]"),
        (DEC, s + "bank_addr[13:0]"),
        (BIN, s + "fill_q"),
        (DEC, s + "fill_idx_q[3:0]"),
        (DEC, s + "fill_row_q[13:0]"),
        ("-slot writes: row port (a fill, a new row, a prune's invalidation), word port (the leaf, a pointer, an ancestor), write-back (one-hot slot)", None),
        (BIN, s + "p1_we"),
        (DEC, s + "p1_idx[3:0]"),
        (BIN, s + "p1_v"),
        (BIN, s + "pw_we"),
        (DEC, s + "pw_idx[3:0]"),
        (DEC, s + "pw_bank[2:0]"),
        (BIN, s + "wb_go"),
        (HEX, s + "wb_sel[15:0]"),
        (HEX, s + "wb_dirty[7:0]"),
        ("-walk up: old and new word of the level {ptr, tags, lo}, prune decision; " + TAGS + "; " + LOGODDS, None),
        (HEX, s + "up_old[45:0]"),
        (HEX, s + "up_new[45:0]"),
        (HEX, s + "up_tags[15:0]"),
        (BIN, s + "up_all_leaf"),
        (BIN, s + "up_all_eq"),
        (BIN, s + "up_prune"),
        (SDEC, s + "up_max[15:0]"),
        (BIN, s + "up_early"),
        ("-prune-address stack and row allocation", None),
        (BIN, s + "stk_push"),
        (DEC, s + "stk_push_data[13:0]"),
        (BIN, s + "stk_pop"),
        (DEC, s + "stk_top[13:0]"),
        (BIN, s + "stk_empty"),
        (DEC, s + "stk_count[14:0]"),
        (DEC, s + "alloc_row[13:0]"),
        (DEC, s + "next_unused_q[14:0]"),
        (DEC, s + "need_rows[4:0]"),
        (DEC, s + "avail_rows[15:0]"),
        (SDEC, s + "tlo_q[15:0]"),
        (BIN, s + "overflow_o"),
        ("-event strobes (the counters count these)", None),
        (BIN, s + "inc_update"),
        (BIN, s + "inc_noop"),
        (BIN, s + "inc_prune"),
        (BIN, s + "inc_expand"),
        (BIN, s + "inc_refused"),
    ]
    return v


def top_view(top="TOP.omu_top"):
    t = top + "."
    v = [
        ("-omu_top", None),
        (BIN, "TOP.clk_i"),
        (BIN, t + "rst_ni"),
        (BIN, t + "dp_clr"),
        ("-AXI4-Lite (docs/registers.md)", None),
        (BIN, t + "s_axil_awvalid"), (BIN, t + "s_axil_awready"), (HEX, t + "s_axil_awaddr[11:0]"),
        (BIN, t + "s_axil_wvalid"), (BIN, t + "s_axil_wready"), (HEX, t + "s_axil_wdata[31:0]"),
        (HEX, t + "s_axil_wstrb[3:0]"),
        (BIN, t + "s_axil_bvalid"), (BIN, t + "s_axil_bready"), (DEC, t + "s_axil_bresp[1:0]"),
        (BIN, t + "s_axil_arvalid"), (BIN, t + "s_axil_arready"), (HEX, t + "s_axil_araddr[11:0]"),
        (BIN, t + "s_axil_rvalid"), (BIN, t + "s_axil_rready"), (HEX, t + "s_axil_rdata[31:0]"),
        (DEC, t + "s_axil_rresp[1:0]"),
        ("-command FIFO (kinds: 0 point, 1 voxel, 2 query, 3 read, 4 clear) and dispatcher", None),
        (BIN, t + "u_dispatch.cmd_in_valid"), (BIN, t + "u_dispatch.cmd_in_ready"),
        (DEC, t + "cmd_count[3:0]"),
        (BIN, t + "u_dispatch.cmd_out_valid"), (BIN, t + "u_dispatch.cmd_out_ready"),
        (DEC, t + "u_dispatch.head.kind[2:0]"),
        (BIN, t + "u_dispatch.head_to_core"), (BIN, t + "u_status.scan_open_q"), (BIN, t + "idle"),
        ("-ray caster: one voxel per cycle", None),
        (BIN, t + "rc_pt_valid"), (BIN, t + "rc_pt_ready"), (BIN, t + "rc_idle"),
        (BIN, t + "rc_vox_valid"), (BIN, t + "rc_vox_ready"), (BIN, t + "rc_vox_hit"),
        (HEX, t + "rc_vox_key.x[15:0]"), (HEX, t + "rc_vox_key.y[15:0]"), (HEX, t + "rc_vox_key.z[15:0]"),
        (BIN, t + "rc_ray"), (BIN, t + "rc_rej_nan"), (BIN, t + "rc_rej_range"),
        ("-scheduler: PE of the command (first-level octant), per-PE queues, PE idle", None),
        (BIN, t + "core_valid"), (BIN, t + "core_ready"), (DEC, t + "core_pe[2:0]"),
        (DEC, t + "core_cmd.op[1:0]"),
        (HEX, t + "core_cmd.key.x[15:0]"), (HEX, t + "core_cmd.key.y[15:0]"), (HEX, t + "core_cmd.key.z[15:0]"),
        (BIN, t + "u_core.q_in_valid[7:0]"), (BIN, t + "u_core.q_in_ready[7:0]"),
        (BIN, t + "u_core.pe_idle[7:0]"), (BIN, t + "u_core.pe_rsp_valid[7:0]"),
        (BIN, t + "core_idle"), (BIN, t + "core_rsp_valid"),
        (DEC, t + "u_status.cycles_q[63:0]"),
    ]
    return v


def render(title, view):
    out = [
        "[*]",
        "[*] " + title,
        "[*] Generated by scripts/gtkw.py (Apache-2.0). Open: gtkwave -a <this file> TRACE.fst",
        "[*]",
        "[timestart] 0",
        "[size] 1600 1000",
        "[pos] -1 -1",
        "[sst_width] 260",
        "[signals_width] 330",
        "[sst_expanded] 1",
        "[sst_vpaned_height] 300",
    ]
    flag = None
    for f, name in view:
        if name is None:
            if flag != COMMENT:
                out.append(COMMENT)
                flag = COMMENT
            out.append(f)
            continue
        if f != flag:
            out.append(f)
            flag = f
        out.append(name)
    out.append("[pattern_trace] 1")
    out.append("[pattern_trace] 0")
    return "\n".join(out) + "\n"


def names(view):
    return [n for _, n in view if n is not None]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["pe", "top", "all", "names-pe", "names-top"])
    ap.add_argument("--pe", type=int, default=5, help="PE of omu_top (default 5, the busiest on scan.dat)")
    ap.add_argument("--scope", help="hierarchical name of the PE instead of omu_top's PE --pe")
    ap.add_argument("-o", "--output", help="file (default stdout)")
    ap.add_argument("--outdir", help="all: directory to write to (default verif/waves)")
    a = ap.parse_args()
    scope = a.scope or f"TOP.omu_top.u_core.gen_pe[{a.pe}].u_pe"
    if a.what == "all":
        root = a.outdir or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "verif", "waves")
        files = {
            "pe.gtkw": render("OMU PE 5 of omu_top: state machine, banks, node fields, prune stack", pe_view(
                "TOP.omu_top.u_core.gen_pe[5].u_pe")),
            "pe_unit.gtkw": render("OMU PE testbench (test_pe, TOP.omu_pe)", pe_view("TOP.omu_pe")),
            "top.gtkw": render("OMU omu_top: AXI4-Lite, command FIFO, ray caster, scheduler", top_view()),
        }
        for f, text in files.items():
            with open(os.path.join(root, f), "w") as fh:
                fh.write(text)
            print("wrote " + os.path.join(root, f))
        return 0
    if a.what.startswith("names-"):
        print("\n".join(names(pe_view(scope) if a.what == "names-pe" else top_view())))
        return 0
    text = render(f"OMU {a.what} view of {scope if a.what == 'pe' else 'TOP.omu_top'}",
                  pe_view(scope) if a.what == "pe" else top_view())
    if a.output:
        with open(a.output, "w") as fh:
            fh.write(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
