// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_cmd_dispatch: the host command FIFO and the dispatcher between the register file, the
// ray caster and the core.
//
//   push registers --> command FIFO --> head --+--> ray caster (points)
//   (omu_regs)         (CmdDepth)              +--> core (voxel update, query, read, clear)
//   ray caster voxel updates ----------------------> core (before any head command)
//
// Every host command (point, direct voxel update, query, readback, clear) enters one FIFO in
// the order the host wrote it (omu_pkg::cmd_t). Points go to the ray caster, whose voxel
// updates go to the core; any other command waits until the ray caster is idle and its
// output drained, so the core sees all commands in host order. A full FIFO holds the push
// register's ready low (and so the AXI write response): nothing is dropped.
// The register file serialises the writes, so at most one push is pending at a time. A clear
// (CTRL.clear_map) is queued from clear_pending_q; a clear written while a push waits cannot
// happen, and a clear waiting for room goes first.
//
// Query and readback results: the last response of each kind is held for the register file
// (QUERY_RESULT, RB_DATA); its done flag is cleared when the next command of that kind is
// pushed.
//
// clr_i (soft reset) is a synchronous clear: the FIFO, a queued clear and the results return
// to their reset state at the next edge; a push taken in that cycle is dropped.
//
// Ports (a transfer is valid & ready at a rising edge of clk_i)
//   point_i/vox_i/query_i/rb_i   push registers: .valid holds until the matching *_ready_o
//   clear_map_i                  CTRL.clear_map, a one-cycle pulse
//   rc_pt_*                      points to the ray caster (valid/ready, rc_pt_o holds)
//   rc_vox_*                     the ray caster's voxel updates (valid/ready)
//   core_*                       commands to the core (valid/ready; core_cmd_o, core_pe_o
//                                hold while core_valid_o & !core_ready_i), and its responses
//                                (always taken)
//   idle_o                       no command anywhere: nothing pending from the host, FIFO
//                                empty, ray caster idle and drained, core idle
`include "omu_assert.svh"

module omu_cmd_dispatch #(
  parameter int unsigned CmdDepth = 8,  // host command FIFO
  localparam int unsigned CmdCntW = $clog2(CmdDepth + 1)
) (
  input  logic                         clk_i,
  input  logic                         rst_ni,
  input  logic                         clr_i,

  // Host commands (register file)
  input  omu_reg_pkg::point_z_reg2hw_t point_i,
  output logic                         point_ready_o,
  input  omu_reg_pkg::vox_z_reg2hw_t   vox_i,
  output logic                         vox_ready_o,
  input  omu_reg_pkg::query_z_reg2hw_t query_i,
  output logic                         query_ready_o,
  input  omu_reg_pkg::rb_row_reg2hw_t  rb_i,
  output logic                         rb_ready_o,
  input  logic                         clear_map_i,

  // Ray caster
  output logic                         rc_pt_valid_o,
  input  logic                         rc_pt_ready_i,
  output omu_pkg::cmd_point_t          rc_pt_o,
  input  logic                         rc_vox_valid_i,
  output logic                         rc_vox_ready_o,
  input  omu_pkg::key_t                rc_vox_key_i,
  input  logic                         rc_vox_hit_i,
  input  logic                         rc_idle_i,

  // Core
  output logic                         core_valid_o,
  input  logic                         core_ready_i,
  output omu_pkg::pe_req_t             core_cmd_o,
  output logic [2:0]                   core_pe_o,     // OpRead only
  input  logic                         core_rsp_valid_i,
  input  omu_pkg::pe_rsp_t             core_rsp_i,
  input  logic                         core_idle_i,

  // Status and results (register file)
  output logic                         idle_o,
  output logic [CmdCntW-1:0]           cmd_count_o,
  output logic                         cmd_full_o,
  output logic                         cmd_empty_o,
  output omu_reg_pkg::query_result_hw2reg_t query_result_o,
  output logic                         rb_done_o,
  output omu_reg_pkg::rb_data_hw2reg_t rb_data_o
);

  localparam int unsigned CmdW = omu_pkg::CmdW;

  // ---------------------------------------------------------------------------------------
  // Host commands into the command FIFO
  // ---------------------------------------------------------------------------------------
  logic          clear_pending_q;
  logic          cmd_in_valid, cmd_in_ready;
  omu_pkg::cmd_t cmd_in;
  logic          cmd_out_valid, cmd_out_ready;
  omu_pkg::cmd_t head;
  omu_pkg::cmd_t cmd_clear, cmd_point, cmd_voxel, cmd_query, cmd_read;  // one per kind

  always_comb begin
    cmd_clear = '0;
    cmd_clear.kind = omu_pkg::CmdClear;

    cmd_point = '0;
    cmd_point.kind = omu_pkg::CmdPoint;
    cmd_point.payload.point.z = point_i.z;
    cmd_point.payload.point.y = point_i.y;
    cmd_point.payload.point.x = point_i.x;

    cmd_voxel = '0;
    cmd_voxel.kind = omu_pkg::CmdVoxel;
    cmd_voxel.payload.voxel.hit   = vox_i.hit;
    cmd_voxel.payload.voxel.key.z = vox_i.z;
    cmd_voxel.payload.voxel.key.y = vox_i.y;
    cmd_voxel.payload.voxel.key.x = vox_i.x;

    cmd_query = '0;
    cmd_query.kind = omu_pkg::CmdQuery;
    cmd_query.payload.query.key.z = query_i.z;
    cmd_query.payload.query.key.y = query_i.y;
    cmd_query.payload.query.key.x = query_i.x;

    cmd_read = '0;
    cmd_read.kind = omu_pkg::CmdRead;
    cmd_read.payload.read.pe   = rb_i.pe;
    cmd_read.payload.read.bank = rb_i.bank;
    cmd_read.payload.read.row  = rb_i.row;
  end

  // The push mux: a queued clear first, then the one pending push.
  always_comb begin
    cmd_in_valid  = 1'b0;
    cmd_in        = '0;
    point_ready_o = 1'b0;
    vox_ready_o   = 1'b0;
    query_ready_o = 1'b0;
    rb_ready_o    = 1'b0;
    if (clear_pending_q) begin
      cmd_in_valid  = 1'b1;
      cmd_in        = cmd_clear;
    end else if (point_i.valid) begin
      cmd_in_valid  = 1'b1;
      cmd_in        = cmd_point;
      point_ready_o = cmd_in_ready;
    end else if (vox_i.valid) begin
      cmd_in_valid  = 1'b1;
      cmd_in        = cmd_voxel;
      vox_ready_o   = cmd_in_ready;
    end else if (query_i.valid) begin
      cmd_in_valid  = 1'b1;
      cmd_in        = cmd_query;
      query_ready_o = cmd_in_ready;
    end else if (rb_i.valid) begin
      cmd_in_valid  = 1'b1;
      cmd_in        = cmd_read;
      rb_ready_o    = cmd_in_ready;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      clear_pending_q <= 1'b0;
    end else if (clr_i) begin
      clear_pending_q <= 1'b0;
    end else if (clear_map_i) begin
      clear_pending_q <= 1'b1;
    end else if (clear_pending_q && cmd_in_ready) begin
      clear_pending_q <= 1'b0;
    end
  end

  // The register file drops a push that waited PUSH_TIMEOUT cycles (ERR.push_timeout): its
  // valid may fall without a transfer.
  omu_fifo #(
    .Depth        (CmdDepth),
    .Width        (CmdW),
    .InMayWithdraw(1'b1)
  ) u_cmd_fifo (
    .clk_i,
    .rst_ni,
    .clr_i,
    .in_valid_i  (cmd_in_valid),
    .in_ready_o  (cmd_in_ready),
    .in_data_i   (cmd_in),
    .out_valid_o (cmd_out_valid),
    .out_ready_i (cmd_out_ready),
    .out_data_o  (head),
    .count_o     (cmd_count_o),
    .full_o      (cmd_full_o),
    .empty_o     (cmd_empty_o)
  );

  // ---------------------------------------------------------------------------------------
  // Dispatch of the head: points to the ray caster, the rest to the core
  // ---------------------------------------------------------------------------------------
  logic head_to_core;

  assign rc_pt_valid_o = cmd_out_valid && head.kind == omu_pkg::CmdPoint;
  assign rc_pt_o       = head.payload.point;

  // Non-point commands go to the core only once the ray caster has finished every earlier
  // point (idle and nothing left on its output), so the core sees host order.
  assign head_to_core = cmd_out_valid && head.kind != omu_pkg::CmdPoint && rc_idle_i &&
                        !rc_vox_valid_i;

  always_comb begin
    core_valid_o = 1'b0;
    core_cmd_o   = '0;
    core_pe_o    = '0;
    if (rc_vox_valid_i) begin
      core_valid_o   = 1'b1;
      core_cmd_o.op  = omu_pkg::OpUpdate;
      core_cmd_o.hit = rc_vox_hit_i;
      core_cmd_o.key = rc_vox_key_i;
    end else if (head_to_core) begin
      core_valid_o = 1'b1;
      unique case (head.kind)
        omu_pkg::CmdVoxel: begin
          core_cmd_o.op  = omu_pkg::OpUpdate;
          core_cmd_o.hit = head.payload.voxel.hit;
          core_cmd_o.key = head.payload.voxel.key;
        end
        omu_pkg::CmdQuery: begin
          core_cmd_o.op  = omu_pkg::OpQuery;
          core_cmd_o.key = head.payload.query.key;
        end
        omu_pkg::CmdRead: begin
          // OpRead: row = {key.y, key.x}, bank = key.z[2:0] (omu_pkg)
          core_cmd_o.op    = omu_pkg::OpRead;
          core_cmd_o.key.x = head.payload.read.row[15:0];
          core_cmd_o.key.y = head.payload.read.row[31:16];
          core_cmd_o.key.z = {13'b0, head.payload.read.bank};
          core_pe_o        = head.payload.read.pe;
        end
        default: begin  // CmdClear
          core_cmd_o.op = omu_pkg::OpClear;
        end
      endcase
    end
  end
  // Handshakes back (separate from the mux above: core_ready_i depends on core_cmd_o).
  assign rc_vox_ready_o = rc_vox_valid_i && core_ready_i;
  assign cmd_out_ready  = rc_pt_valid_o ? rc_pt_ready_i
                                        : (head_to_core && !rc_vox_valid_i && core_ready_i);

  assign idle_o = cmd_empty_o && rc_idle_i && !rc_vox_valid_i && core_idle_i && !clear_pending_q &&
                  !point_i.valid && !vox_i.valid && !query_i.valid && !rb_i.valid;

  // ---------------------------------------------------------------------------------------
  // Query result and readback data (done cleared when the next one is pushed)
  // ---------------------------------------------------------------------------------------
  logic              q_done_q, rb_done_q;
  logic [1:0]        q_status_q;
  logic [omu_pkg::DepthW-1:0] q_depth_q;
  omu_pkg::logodds_t q_lo_q;
  omu_pkg::node_t    rb_word_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      q_done_q   <= 1'b0;
      q_status_q <= '0;
      q_depth_q  <= '0;
      q_lo_q     <= '0;
      rb_done_q  <= 1'b0;
      rb_word_q  <= '0;
    end else if (clr_i) begin
      q_done_q   <= 1'b0;
      q_status_q <= '0;
      q_depth_q  <= '0;
      q_lo_q     <= '0;
      rb_done_q  <= 1'b0;
      rb_word_q  <= '0;
    end else begin
      if (query_i.valid && query_ready_o) q_done_q <= 1'b0;
      if (rb_i.valid && rb_ready_o) rb_done_q <= 1'b0;
      if (core_rsp_valid_i && core_rsp_i.op == omu_pkg::OpQuery) begin
        q_done_q   <= 1'b1;
        q_status_q <= core_rsp_i.status;
        q_depth_q  <= core_rsp_i.depth;
        q_lo_q     <= core_rsp_i.lo;
      end
      if (core_rsp_valid_i && core_rsp_i.op == omu_pkg::OpRead) begin
        rb_done_q <= 1'b1;
        rb_word_q <= core_rsp_i.word;
      end
    end
  end

  always_comb begin
    query_result_o.done    = q_done_q;
    query_result_o.status  = q_status_q;
    query_result_o.depth   = q_depth_q;
    query_result_o.logodds = q_lo_q;
    rb_data_o.ptr  = rb_word_q.ptr;
    rb_data_o.tags = rb_word_q.tags;
    rb_data_o.lo   = rb_word_q.lo;
  end
  assign rb_done_o = rb_done_q;

  `OMU_ASSERT_INIT(CmdWidth_A, CmdW == $bits(omu_pkg::cmd_t))
  `OMU_ASSERT(OnePushAtATime_A, $onehot0({point_i.valid, vox_i.valid, query_i.valid, rb_i.valid}))
  `OMU_ASSERT(RspHasPending_A, core_rsp_valid_i |-> core_rsp_i.op == omu_pkg::OpQuery ||
                                                    core_rsp_i.op == omu_pkg::OpRead)

endmodule : omu_cmd_dispatch
