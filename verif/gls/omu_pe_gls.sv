// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_pe_gls: the gate-level simulation of the PE. The RTL omu_pe (u_rtl) and the generic
// netlist that make synth's generic flow makes of it (u_gl, module omu_pe_gl, written by
// scripts/gls_netlist.sh) side by side, on the same inputs. Simulation only (verif/gls/).
//
// The outputs of this module are the netlist's: the testbench drives and checks the netlist
// (handshakes, responses, counters, node words against the PE model). At every rising edge
// of clk_i (in reset too) every output of u_rtl is compared with the same output of u_gl;
// each output that differs is reported by $error with the cycle, the name and both values
// (the first cycle with a difference only: later ones are counted), which the harness turns
// into a test failure (omu::Dut::error()).
//   gls_cycles_o      rising edges compared so far (= omu::Dut::cycle() after the edge)
//   gls_mismatches_o  rising edges at which at least one output differed
//
// Both sides start in the same state: the reset the testbench applies, and the same initial
// SRAM contents (verif/gls/omu_sram_1rw_macro.sv, the one SRAM model both sides use: the
// testbench is verilated with OMU_SRAM_BLACKBOX). Flops without reset (the PE's path
// registers) start with different random values on the two sides (--x-initial unique): no
// output may depend on them before they are written.
//
// The netlist is synthesized at omu_pe's default parameters (what make synth reports), so
// Rows and CntW here must be those (checked against the netlist's port widths by Verilator's
// WIDTH warnings, which -Wall makes errors).
module omu_pe_gls #(
  parameter int unsigned Rows = 4096,
  parameter int unsigned CntW = 48,
  localparam int unsigned RowCntW = $clog2(Rows + 1)
) (
  input  logic                  clk_i,
  input  logic                  rst_ni,
  input  logic                  clr_i,
  input  omu_pkg::logodds_t     cfg_hit_i,
  input  omu_pkg::logodds_t     cfg_miss_i,
  input  omu_pkg::logodds_t     cfg_clamp_min_i,
  input  omu_pkg::logodds_t     cfg_clamp_max_i,
  input  omu_pkg::logodds_t     cfg_occ_thres_i,
  input  logic                  req_valid_i,
  output logic                  req_ready_o,
  input  omu_pkg::pe_req_t      req_i,
  input  logic                  req_comb_i,
  input  logic signed [omu_pkg::LogOddsW:0] req_d_i,
  input  omu_pkg::logodds_t     req_l_i,
  input  omu_pkg::logodds_t     req_h_i,
  output logic                  rsp_valid_o,
  input  logic                  rsp_ready_i,
  output omu_pkg::pe_rsp_t      rsp_o,
  output logic                  idle_o,
  output logic                  overflow_o,
  input  logic                  err_clear_i,
  output logic                  root_valid_o,
  output omu_pkg::word_t        root_word_o,
  output logic [CntW-1:0]       cnt_updates_o,
  output logic [CntW-1:0]       cnt_noops_o,
  output logic [CntW-1:0]       cnt_prunes_o,
  output logic [CntW-1:0]       cnt_expands_o,
  output logic [CntW-1:0]       cnt_refused_o,
  output logic [CntW-1:0]       cnt_busy_o,
  output logic [CntW-1:0]       cnt_rd_words_o,
  output logic [CntW-1:0]       cnt_wr_words_o,
  output logic [RowCntW-1:0]    rows_used_o,
  output logic [RowCntW-1:0]    rows_hwm_o,
  output omu_pkg::pe_event_t    event_o,
  output logic [63:0]           gls_cycles_o,
  output logic [63:0]           gls_mismatches_o
);

  // The outputs of the RTL PE (the reference).
  logic                  rtl_req_ready_o, rtl_rsp_valid_o, rtl_idle_o, rtl_overflow_o;
  logic                  rtl_root_valid_o;
  omu_pkg::pe_rsp_t      rtl_rsp_o;
  omu_pkg::word_t        rtl_root_word_o;
  logic [CntW-1:0]       rtl_cnt_updates_o, rtl_cnt_noops_o, rtl_cnt_prunes_o;
  logic [CntW-1:0]       rtl_cnt_expands_o, rtl_cnt_refused_o, rtl_cnt_busy_o;
  logic [CntW-1:0]       rtl_cnt_rd_words_o, rtl_cnt_wr_words_o;
  logic [RowCntW-1:0]    rtl_rows_used_o, rtl_rows_hwm_o;
  omu_pkg::pe_event_t    rtl_event_o;

  omu_pe #(
    .Rows (Rows),
    .CntW (CntW)
  ) u_rtl (
    .clk_i,
    .rst_ni,
    .clr_i,
    .cfg_hit_i,
    .cfg_miss_i,
    .cfg_clamp_min_i,
    .cfg_clamp_max_i,
    .cfg_occ_thres_i,
    .req_valid_i,
    .req_ready_o   (rtl_req_ready_o),
    .req_i,
    .req_comb_i,
    .req_d_i,
    .req_l_i,
    .req_h_i,
    .rsp_valid_o   (rtl_rsp_valid_o),
    .rsp_ready_i,
    .rsp_o         (rtl_rsp_o),
    .idle_o        (rtl_idle_o),
    .overflow_o    (rtl_overflow_o),
    .err_clear_i,
    .root_valid_o  (rtl_root_valid_o),
    .root_word_o   (rtl_root_word_o),
    .cnt_updates_o (rtl_cnt_updates_o),
    .cnt_noops_o   (rtl_cnt_noops_o),
    .cnt_prunes_o  (rtl_cnt_prunes_o),
    .cnt_expands_o (rtl_cnt_expands_o),
    .cnt_refused_o (rtl_cnt_refused_o),
    .cnt_busy_o    (rtl_cnt_busy_o),
    .cnt_rd_words_o (rtl_cnt_rd_words_o),
    .cnt_wr_words_o (rtl_cnt_wr_words_o),
    .rows_used_o   (rtl_rows_used_o),
    .rows_hwm_o    (rtl_rows_hwm_o),
    .event_o       (rtl_event_o)
  );

  // The netlist: flat ports (structs are plain vectors of the same width and bit order).
  omu_pe_gl u_gl (
    .clk_i,
    .rst_ni,
    .clr_i,
    .cfg_hit_i,
    .cfg_miss_i,
    .cfg_clamp_min_i,
    .cfg_clamp_max_i,
    .cfg_occ_thres_i,
    .req_valid_i,
    .req_ready_o,
    .req_i,
    .req_comb_i,
    .req_d_i,
    .req_l_i,
    .req_h_i,
    .rsp_valid_o,
    .rsp_ready_i,
    .rsp_o,
    .idle_o,
    .overflow_o,
    .err_clear_i,
    .root_valid_o,
    .root_word_o,
    .cnt_updates_o,
    .cnt_noops_o,
    .cnt_prunes_o,
    .cnt_expands_o,
    .cnt_refused_o,
    .cnt_busy_o,
    .cnt_rd_words_o,
    .cnt_wr_words_o,
    .rows_used_o,
    .rows_hwm_o,
    .event_o
  );

  // ---------------------------------------------------------------------------------------
  // The comparison, at every rising edge
  // ---------------------------------------------------------------------------------------
  localparam int unsigned NumOut = 18;  // the outputs of omu_pe, all compared

  logic [63:0]       cycles_q = '0;
  logic [63:0]       mismatches_q = '0;
  logic [NumOut-1:0] diff;  // bit i: output i differs now

  // Output i, `sig` (u_gl) against rtl_`sig` (u_rtl).
`define OMU_GLS_CMP(i, sig) \
    diff[i] = (rtl_``sig != sig);
  // Output i named with both values, at the first rising edge with a difference.
`define OMU_GLS_MSG(i, sig) \
    if (diff[i] && mismatches_q == '0) begin \
      $error("[gls] cycle %0d: %s differs: rtl 0x%0h, netlist 0x%0h", cycles_q + 64'd1, \
             `"sig`", rtl_``sig, sig); \
    end

  always_comb begin
    `OMU_GLS_CMP(0, req_ready_o)
    `OMU_GLS_CMP(1, rsp_valid_o)
    `OMU_GLS_CMP(2, rsp_o)
    `OMU_GLS_CMP(3, idle_o)
    `OMU_GLS_CMP(4, overflow_o)
    `OMU_GLS_CMP(5, root_valid_o)
    `OMU_GLS_CMP(6, root_word_o)
    `OMU_GLS_CMP(7, cnt_updates_o)
    `OMU_GLS_CMP(8, cnt_noops_o)
    `OMU_GLS_CMP(9, cnt_prunes_o)
    `OMU_GLS_CMP(10, cnt_expands_o)
    `OMU_GLS_CMP(11, cnt_refused_o)
    `OMU_GLS_CMP(12, cnt_busy_o)
    `OMU_GLS_CMP(13, rows_used_o)
    `OMU_GLS_CMP(14, rows_hwm_o)
    `OMU_GLS_CMP(15, event_o)
    `OMU_GLS_CMP(16, cnt_rd_words_o)
    `OMU_GLS_CMP(17, cnt_wr_words_o)
  end

  always_ff @(posedge clk_i) begin : compare
    `OMU_GLS_MSG(0, req_ready_o)
    `OMU_GLS_MSG(1, rsp_valid_o)
    `OMU_GLS_MSG(2, rsp_o)
    `OMU_GLS_MSG(3, idle_o)
    `OMU_GLS_MSG(4, overflow_o)
    `OMU_GLS_MSG(5, root_valid_o)
    `OMU_GLS_MSG(6, root_word_o)
    `OMU_GLS_MSG(7, cnt_updates_o)
    `OMU_GLS_MSG(8, cnt_noops_o)
    `OMU_GLS_MSG(9, cnt_prunes_o)
    `OMU_GLS_MSG(10, cnt_expands_o)
    `OMU_GLS_MSG(11, cnt_refused_o)
    `OMU_GLS_MSG(12, cnt_busy_o)
    `OMU_GLS_MSG(13, rows_used_o)
    `OMU_GLS_MSG(14, rows_hwm_o)
    `OMU_GLS_MSG(15, event_o)
    `OMU_GLS_MSG(16, cnt_rd_words_o)
    `OMU_GLS_MSG(17, cnt_wr_words_o)
    cycles_q <= cycles_q + 64'd1;
    if (diff != '0) mismatches_q <= mismatches_q + 64'd1;
  end

`undef OMU_GLS_CMP
`undef OMU_GLS_MSG

  assign gls_cycles_o = cycles_q;
  assign gls_mismatches_o = mismatches_q;

endmodule : omu_pe_gls
