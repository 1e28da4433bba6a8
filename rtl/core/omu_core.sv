// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_core: the voxel scheduler, the per-PE voxel queues, the 8 PEs and the tree root.
//
// Commands (valid/ready; cmd_* hold while cmd_valid_i & !cmd_ready_o):
//   OpUpdate / OpQuery  routed by the key's first-level child index (the paper's octant
//                       partition, function pe_of below) into that PE's queue.
//   OpRead              node-word readback of PE cmd_pe_i (row/bank in the key, see omu_pkg).
//   OpClear             broadcast into every queue (accepted when all queues have room).
// Each PE executes its queue in order, so per-PE order is kept, a query or read sees every
// command accepted before it, and a clear lands behind all earlier updates. Updates to
// different PEs run in parallel. A command whose queue is full stalls the stream (the PE's
// stall counter counts those cycles); nothing is dropped.
// Queries and reads: one may be outstanding at a time (cmd_ready_o is low for the next query
// or read until its response was taken); the response comes back on rsp_*.
// clr_i (soft reset) is a synchronous clear of everything: queues, PEs (empty map, counters
// 0), the outstanding response, the dispatch and stall counters; a command or response
// handshaking in that cycle is dropped.
//
// The root of the octree (depth 0) is not stored: it exists when any PE root exists and its
// value is the max of the PE roots (OctoMap's inner-node rule). OctoMap would prune the root
// only if all 8 first-level nodes were pruned leaves of one value, i.e. after every one of the
// 2^48 voxels was updated to the same value; that state is unreachable in practice and not
// modelled (the PEs would keep the 8 leaves, so later updates would still be exact).
`include "omu_assert.svh"

module omu_core #(
  parameter int unsigned Rows = 4096,
  parameter int unsigned QueueDepth = 4,
  parameter int unsigned CntW = 48,
  localparam int unsigned NumPes = omu_pkg::NumPes,  // one per first-level octant
  localparam int unsigned RowCntW = $clog2(Rows + 1)
) (
  input  logic                  clk_i,
  input  logic                  rst_ni,
  input  logic                  clr_i,         // synchronous clear (soft reset)

  input  omu_pkg::logodds_t     cfg_hit_i,
  input  omu_pkg::logodds_t     cfg_miss_i,
  input  omu_pkg::logodds_t     cfg_clamp_min_i,
  input  omu_pkg::logodds_t     cfg_clamp_max_i,
  input  omu_pkg::logodds_t     cfg_occ_thres_i,

  input  logic                  cmd_valid_i,
  output logic                  cmd_ready_o,
  input  omu_pkg::pe_req_t      cmd_i,
  input  logic [2:0]            cmd_pe_i,      // OpRead only

  output logic                  rsp_valid_o,
  input  logic                  rsp_ready_i,
  output omu_pkg::pe_rsp_t      rsp_o,

  output logic                  idle_o,        // all queues empty, all PEs idle, no response
  output logic [NumPes-1:0]     overflow_o,    // sticky per PE (memory full)
  input  logic                  err_clear_i,
  output logic                  root_valid_o,
  output omu_pkg::logodds_t     root_lo_o,
  output logic [NumPes-1:0]     pe_root_valid_o,

  output logic [CntW-1:0]       cnt_dispatched_o,  // updates dispatched into PE queues
  output logic [NumPes*CntW-1:0]    cnt_updates_o,
  output logic [NumPes*CntW-1:0]    cnt_noops_o,
  output logic [NumPes*CntW-1:0]    cnt_prunes_o,
  output logic [NumPes*CntW-1:0]    cnt_expands_o,
  output logic [NumPes*CntW-1:0]    cnt_refused_o,
  output logic [NumPes*CntW-1:0]    cnt_busy_o,
  output logic [NumPes*CntW-1:0]    cnt_stall_o,
  output logic [NumPes*CntW-1:0]    cnt_rd_words_o,   // bank words read (PE path caches)
  output logic [NumPes*CntW-1:0]    cnt_wr_words_o,   // bank words written
  output logic [NumPes*RowCntW-1:0] rows_used_o,
  output logic [NumPes*RowCntW-1:0] rows_hwm_o
);

  localparam int unsigned ReqW = omu_pkg::PeReqW;
  localparam int unsigned RspW = omu_pkg::PeRspW;

  // The partition: first-level child index of the key (the paper's octant split). A
  // different partition (e.g. deeper levels interleaved over the PEs) changes only this.
  function automatic logic [2:0] pe_of(logic [2:0] key_msbs);  // {z[15], y[15], x[15]}
    pe_of = key_msbs;
  endfunction

  // ---------------------------------------------------------------------------------------
  // Scheduler
  // ---------------------------------------------------------------------------------------
  logic [NumPes-1:0] q_in_valid, q_in_ready, q_out_valid, q_out_ready;
  logic [ReqW-1:0]   q_out_data [NumPes];   // flat: see omu_pkg::PeReqW
  logic [NumPes-1:0] pe_idle, pe_rsp_valid;
  logic [RspW-1:0]   pe_rsp [NumPes];
  logic [NumPes-1:0] stall;
  logic [2:0]        target;
  logic              is_clear, is_rsp_op;
  logic              pending_d, pending_q;   // a query/read response is outstanding
  logic [2:0]        rsp_pe_d, rsp_pe_q;
  logic [CntW-1:0]   cnt_dispatched_q;

  assign is_clear  = (cmd_i.op == omu_pkg::OpClear);
  assign is_rsp_op = (cmd_i.op == omu_pkg::OpQuery) || (cmd_i.op == omu_pkg::OpRead);
  assign target    = (cmd_i.op == omu_pkg::OpRead) ? cmd_pe_i : pe_of({cmd_i.key.z[15], cmd_i.key.y[15], cmd_i.key.x[15]});

  always_comb begin
    q_in_valid  = '0;
    cmd_ready_o = 1'b0;
    stall       = '0;
    pending_d   = pending_q;
    rsp_pe_d    = rsp_pe_q;
    if (cmd_valid_i) begin
      if (is_clear) begin
        cmd_ready_o = &q_in_ready;
        q_in_valid  = cmd_ready_o ? '1 : '0;
        stall       = ~q_in_ready;
      end else if (is_rsp_op && pending_q) begin
        cmd_ready_o = 1'b0;
      end else begin
        cmd_ready_o = q_in_ready[target];
        q_in_valid[target] = 1'b1;
        stall[target] = !q_in_ready[target];
        if (cmd_ready_o && is_rsp_op) begin
          pending_d = 1'b1;
          rsp_pe_d  = target;
        end
      end
    end
    if (rsp_valid_o && rsp_ready_i) pending_d = 1'b0;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      pending_q        <= 1'b0;
      rsp_pe_q         <= '0;
      cnt_dispatched_q <= '0;
    end else if (clr_i) begin
      pending_q        <= 1'b0;
      rsp_pe_q         <= '0;
      cnt_dispatched_q <= '0;
    end else begin
      pending_q     <= pending_d;
      rsp_pe_q      <= rsp_pe_d;
      if (cmd_valid_i && cmd_ready_o && cmd_i.op == omu_pkg::OpUpdate) begin
        cnt_dispatched_q <= cnt_dispatched_q + CntW'(1);
      end
    end
  end
  assign cnt_dispatched_o = cnt_dispatched_q;

  // ---------------------------------------------------------------------------------------
  // Queues and PEs
  // ---------------------------------------------------------------------------------------
  omu_pkg::word_t    pe_root_word [NumPes];  // node_t words (Yosys: no arrays of structs)
  logic [NumPes-1:0] pe_root_valid;

  for (genvar p = 0; p < NumPes; p++) begin : gen_pe
    logic [ReqW-1:0] q_out_bits;
    omu_pkg::pe_rsp_t pe_rsp_s;
    omu_pkg::pe_event_t pe_event;
    logic [CntW-1:0] stall_q;

    omu_fifo #(
      .Depth(QueueDepth),
      .Width(ReqW)
    ) u_queue (
      .clk_i,
      .rst_ni,
      .clr_i,
      .in_valid_i  (q_in_valid[p]),
      .in_ready_o  (q_in_ready[p]),
      .in_data_i   (cmd_i),
      .out_valid_o (q_out_valid[p]),
      .out_ready_i (q_out_ready[p]),
      .out_data_o  (q_out_bits),
      .count_o     (),
      .full_o      (),
      .empty_o     ()
    );
    assign q_out_data[p] = q_out_bits;
    assign pe_rsp[p] = pe_rsp_s;

    omu_pe #(
      .Rows(Rows),
      .CntW(CntW)
    ) u_pe (
      .clk_i,
      .rst_ni,
      .clr_i,
      .cfg_hit_i,
      .cfg_miss_i,
      .cfg_clamp_min_i,
      .cfg_clamp_max_i,
      .cfg_occ_thres_i,
      .req_valid_i   (q_out_valid[p]),
      .req_ready_o   (q_out_ready[p]),
      .req_i         (q_out_data[p]),
      .req_comb_i    (1'b0),  // combined updates: sent by a combining stage, not yet here
      .req_d_i       ('0),
      .req_l_i       ('0),
      .req_h_i       ('0),
      .rsp_valid_o   (pe_rsp_valid[p]),
      .rsp_ready_i   (rsp_ready_i && rsp_pe_q == 3'(p)),
      .rsp_o         (pe_rsp_s),
      .idle_o        (pe_idle[p]),
      .overflow_o    (overflow_o[p]),
      .err_clear_i,
      .root_valid_o  (pe_root_valid[p]),
      .root_word_o   (pe_root_word[p]),
      .cnt_updates_o (cnt_updates_o[p*CntW +: CntW]),
      .cnt_noops_o   (cnt_noops_o[p*CntW +: CntW]),
      .cnt_prunes_o  (cnt_prunes_o[p*CntW +: CntW]),
      .cnt_expands_o (cnt_expands_o[p*CntW +: CntW]),
      .cnt_refused_o (cnt_refused_o[p*CntW +: CntW]),
      .cnt_busy_o    (cnt_busy_o[p*CntW +: CntW]),
      .cnt_rd_words_o (cnt_rd_words_o[p*CntW +: CntW]),
      .cnt_wr_words_o (cnt_wr_words_o[p*CntW +: CntW]),
      .rows_used_o   (rows_used_o[p*RowCntW +: RowCntW]),
      .rows_hwm_o    (rows_hwm_o[p*RowCntW +: RowCntW]),
      .event_o       (pe_event)
    );

    // The simulation event log of PE p (empty in synthesis).
    omu_pe_tracer #(
      .PeId(p)
    ) u_tracer (
      .clk_i,
      .rst_ni,
      .event_i (pe_event)
    );

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        stall_q <= '0;
      end else if (clr_i) begin
        stall_q <= '0;
      end else if (stall[p]) begin
        stall_q <= stall_q + CntW'(1);
      end
    end
    assign cnt_stall_o[p*CntW +: CntW] = stall_q;
  end : gen_pe

  assign pe_root_valid_o = pe_root_valid;

  // ---------------------------------------------------------------------------------------
  // Root (depth 0): derived from the PE roots
  // ---------------------------------------------------------------------------------------
  omu_pkg::logodds_t root_max;
  logic              root_have;
  // The log-odds of a node word: node_t.lo, its low LogOddsW bits.
  always_comb begin
    root_max = '0;
    root_have = 1'b0;
    for (int unsigned p = 0; p < NumPes; p++) begin
      if (pe_root_valid[p] &&
          (!root_have || $signed(pe_root_word[p][omu_pkg::LogOddsW-1:0]) > root_max)) begin
        root_max = pe_root_word[p][omu_pkg::LogOddsW-1:0];
        root_have = 1'b1;
      end
    end
  end
  assign root_valid_o = root_have;
  assign root_lo_o    = root_max;

  // ---------------------------------------------------------------------------------------
  // Responses
  // ---------------------------------------------------------------------------------------
  assign rsp_valid_o = pe_rsp_valid[rsp_pe_q] && pending_q;
  assign rsp_o       = pe_rsp[rsp_pe_q];

  assign idle_o = (&pe_idle) && !(|q_out_valid) && !pending_q;

  `OMU_ASSERT_INIT(ReqWidth_A, ReqW == $bits(omu_pkg::pe_req_t))
  `OMU_ASSERT_INIT(RspWidth_A, RspW == $bits(omu_pkg::pe_rsp_t))
  `OMU_ASSERT(CmdStable_A, cmd_valid_i && !cmd_ready_o && !clr_i |=>
                           cmd_valid_i && $stable(cmd_i))
  `OMU_ASSERT(RspStable_A, rsp_valid_o && !rsp_ready_i && !clr_i |=>
                           rsp_valid_o && $stable(rsp_o))
  `OMU_ASSERT(OneResponder_A, $onehot0(pe_rsp_valid))
  `OMU_ASSERT(RspOnlyWhenPending_A, |pe_rsp_valid |-> pending_q && pe_rsp_valid[rsp_pe_q])

endmodule : omu_core
