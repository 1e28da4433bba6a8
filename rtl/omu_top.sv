// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_top: the OMU accelerator. A host drives it only through AXI4-Lite
// (docs/registers.md): it configures, streams points (or voxel updates), queries voxels and
// reads the map back.
//
//   AXI4-Lite -> omu_regs -> command FIFO -> dispatcher -+-> omu_ray_caster -+-> omu_core
//                                                        +-------------------+   (scheduler,
//                                                      (voxel/query/read/clear)  queues, PEs)
//
// Every host command (point, direct voxel update, query, readback, clear) enters one command
// FIFO in the order the host wrote it. The dispatcher hands points to the ray caster, whose
// voxel updates go to the scheduler; any other command waits until the ray caster is idle,
// so the core sees all commands in host order. The scheduler keeps per-PE order, hence a
// query or readback sees every update issued before it. A full FIFO holds the AXI write
// response (push registers), so back-pressure reaches the AXI write channel; nothing is
// dropped.
//
// Semantics: ray semantics (OctoMap insertRay per point, in order). Scan semantics (per-scan
// dedup, occupied wins) slots in between the ray caster and the scheduler, delimited by
// CTRL.begin_scan / CTRL.end_scan, which this version only records (STATUS.scan_open).
//
// Soft reset (CTRL.soft_reset): a one-cycle reset of the datapath (command FIFO, ray caster,
// scheduler, queues, PEs: the map is emptied, the PE counters restart). The register file,
// its configuration and the global counters are kept.
`include "omu_assert.svh"

module omu_top #(
  parameter int unsigned NumPes = 8,
  parameter int unsigned Rows = 4096,       // rows per bank of every PE
  parameter int unsigned QueueDepth = 4,    // per-PE voxel queue
  parameter int unsigned CmdDepth = 8,      // host command FIFO
  parameter int unsigned RayFracW = 20      // ray caster fixed point (docs/ray_caster.md)
) (
  input  logic        clk_i,
  input  logic        rst_ni,

  input  logic [11:0] s_axil_awaddr,
  input  logic [2:0]  s_axil_awprot,
  input  logic        s_axil_awvalid,
  output logic        s_axil_awready,
  input  logic [31:0] s_axil_wdata,
  input  logic [3:0]  s_axil_wstrb,
  input  logic        s_axil_wvalid,
  output logic        s_axil_wready,
  output logic [1:0]  s_axil_bresp,
  output logic        s_axil_bvalid,
  input  logic        s_axil_bready,
  input  logic [11:0] s_axil_araddr,
  input  logic [2:0]  s_axil_arprot,
  input  logic        s_axil_arvalid,
  output logic        s_axil_arready,
  output logic [31:0] s_axil_rdata,
  output logic [1:0]  s_axil_rresp,
  output logic        s_axil_rvalid,
  input  logic        s_axil_rready
);

  localparam int unsigned CntW = 48;
  localparam int unsigned RowCntW = $clog2(Rows + 1);
  localparam int unsigned CmdCntW = $clog2(CmdDepth + 1);

  // Command FIFO entry: kind + 96-bit payload.
  localparam logic [2:0] CmdPoint = 3'd0;  // payload {z, y, x} float32
  localparam logic [2:0] CmdVoxel = 3'd1;  // payload {hit, key z, key y, key x}
  localparam logic [2:0] CmdQuery = 3'd2;  // payload {key z, key y, key x}
  localparam logic [2:0] CmdRead  = 3'd3;  // payload {pe, bank, row}
  localparam logic [2:0] CmdClear = 3'd4;
  localparam int unsigned CmdW = 3 + 96;

  omu_reg_pkg::reg2hw_t reg2hw;
  omu_reg_pkg::hw2reg_t hw2reg;

  // ---------------------------------------------------------------------------------------
  // Register file and AXI4-Lite slave
  // ---------------------------------------------------------------------------------------
  omu_regs u_regs (
    .clk_i,
    .rst_ni,
    .s_axil_awaddr,
    .s_axil_awprot,
    .s_axil_awvalid,
    .s_axil_awready,
    .s_axil_wdata,
    .s_axil_wstrb,
    .s_axil_wvalid,
    .s_axil_wready,
    .s_axil_bresp,
    .s_axil_bvalid,
    .s_axil_bready,
    .s_axil_araddr,
    .s_axil_arprot,
    .s_axil_arvalid,
    .s_axil_arready,
    .s_axil_rdata,
    .s_axil_rresp,
    .s_axil_rvalid,
    .s_axil_rready,
    .reg2hw_o (reg2hw),
    .hw2reg_i (hw2reg)
  );

  // ---------------------------------------------------------------------------------------
  // Soft reset of the datapath: a registered pulse, so the reset net is glitch-free.
  // ---------------------------------------------------------------------------------------
  logic soft_rst_q, dp_rst_n;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) soft_rst_q <= 1'b0;
    else         soft_rst_q <= reg2hw.ctrl.soft_reset;
  end
  assign dp_rst_n = rst_ni & ~soft_rst_q;

  // ---------------------------------------------------------------------------------------
  // Host commands into the command FIFO (the register file serialises the writes, so at
  // most one push is pending; a clear written while a push waits cannot happen, a clear
  // waiting for room goes first).
  // ---------------------------------------------------------------------------------------
  logic              clear_pending_q;
  logic              cmd_in_valid, cmd_in_ready;
  logic [CmdW-1:0]   cmd_in_data;
  logic              cmd_out_valid, cmd_out_ready;
  logic [CmdW-1:0]   cmd_out_data;
  logic [CmdCntW-1:0] cmd_count;
  logic              cmd_full, cmd_empty;

  always_comb begin
    cmd_in_valid = 1'b0;
    cmd_in_data  = '0;
    hw2reg.point_z.ready = 1'b0;
    hw2reg.vox_z.ready   = 1'b0;
    hw2reg.query_z.ready = 1'b0;
    hw2reg.rb_row.ready  = 1'b0;
    if (clear_pending_q) begin
      cmd_in_valid = 1'b1;
      cmd_in_data  = {CmdClear, 96'b0};
    end else if (reg2hw.point_z.valid) begin
      cmd_in_valid = 1'b1;
      cmd_in_data  = {CmdPoint, reg2hw.point_z.z, reg2hw.point_z.y, reg2hw.point_z.x};
      hw2reg.point_z.ready = cmd_in_ready;
    end else if (reg2hw.vox_z.valid) begin
      cmd_in_valid = 1'b1;
      cmd_in_data  = {CmdVoxel, 47'b0, reg2hw.vox_z.hit, reg2hw.vox_z.z, reg2hw.vox_z.y,
                      reg2hw.vox_z.x};
      hw2reg.vox_z.ready = cmd_in_ready;
    end else if (reg2hw.query_z.valid) begin
      cmd_in_valid = 1'b1;
      cmd_in_data  = {CmdQuery, 48'b0, reg2hw.query_z.z, reg2hw.query_z.y, reg2hw.query_z.x};
      hw2reg.query_z.ready = cmd_in_ready;
    end else if (reg2hw.rb_row.valid) begin
      cmd_in_valid = 1'b1;
      cmd_in_data  = {CmdRead, 58'b0, reg2hw.rb_row.pe, reg2hw.rb_row.bank, reg2hw.rb_row.row};
      hw2reg.rb_row.ready = cmd_in_ready;
    end
  end

  always_ff @(posedge clk_i or negedge dp_rst_n) begin
    if (!dp_rst_n) begin
      clear_pending_q <= 1'b0;
    end else if (reg2hw.ctrl.clear_map) begin
      clear_pending_q <= 1'b1;
    end else if (clear_pending_q && cmd_in_ready) begin
      clear_pending_q <= 1'b0;
    end
  end

  omu_fifo #(
    .Depth(CmdDepth),
    .Width(CmdW)
  ) u_cmd_fifo (
    .clk_i,
    .rst_ni      (dp_rst_n),
    .clr_i       (1'b0),
    .in_valid_i  (cmd_in_valid),
    .in_ready_o  (cmd_in_ready),
    .in_data_i   (cmd_in_data),
    .out_valid_o (cmd_out_valid),
    .out_ready_i (cmd_out_ready),
    .out_data_o  (cmd_out_data),
    .count_o     (cmd_count),
    .full_o      (cmd_full),
    .empty_o     (cmd_empty)
  );

  // ---------------------------------------------------------------------------------------
  // Dispatcher and ray caster
  // ---------------------------------------------------------------------------------------
  logic [2:0]  head_kind;
  logic [95:0] head_pl;
  assign head_kind = cmd_out_data[CmdW-1 -: 3];
  assign head_pl   = cmd_out_data[95:0];

  logic          rc_pt_valid, rc_pt_ready, rc_vox_valid, rc_vox_ready, rc_vox_hit, rc_idle;
  logic          rc_rej_nan, rc_rej_range, rc_ray;
  omu_pkg::key_t rc_vox_key;

  assign rc_pt_valid = cmd_out_valid && head_kind == CmdPoint;

  omu_ray_caster #(
    .FracW(RayFracW)
  ) u_ray (
    .clk_i,
    .rst_ni          (dp_rst_n),
    .cfg_scale_i     (reg2hw.res_scale.value),
    .cfg_origin_x_i  (reg2hw.origin_x.value),
    .cfg_origin_y_i  (reg2hw.origin_y.value),
    .cfg_origin_z_i  (reg2hw.origin_z.value),
    .cfg_max_range_i (reg2hw.max_range.value),
    .pt_valid_i      (rc_pt_valid),
    .pt_ready_o      (rc_pt_ready),
    .pt_i            (head_pl),
    .vox_valid_o     (rc_vox_valid),
    .vox_ready_i     (rc_vox_ready),
    .vox_key_o       (rc_vox_key),
    .vox_hit_o       (rc_vox_hit),
    .idle_o          (rc_idle),
    .rej_nan_o       (rc_rej_nan),
    .rej_range_o     (rc_rej_range),
    .ray_o           (rc_ray)
  );

  logic             core_valid, core_ready;
  omu_pkg::pe_req_t core_cmd;
  logic [2:0]       core_pe;
  logic             head_to_core;

  // Non-point commands go to the core only once the ray caster has finished every earlier
  // point (idle and nothing left on its output), so the core sees host order.
  assign head_to_core = cmd_out_valid && head_kind != CmdPoint && rc_idle && !rc_vox_valid;

  always_comb begin
    core_valid = 1'b0;
    core_cmd   = '0;
    core_pe    = '0;
    if (rc_vox_valid) begin
      core_valid   = 1'b1;
      core_cmd.op  = omu_pkg::OpUpdate;
      core_cmd.hit = rc_vox_hit;
      core_cmd.key = rc_vox_key;
    end else if (head_to_core) begin
      core_valid = 1'b1;
      unique case (head_kind)
        CmdVoxel: begin
          core_cmd.op  = omu_pkg::OpUpdate;
          core_cmd.hit = head_pl[48];
          core_cmd.key = head_pl[47:0];
        end
        CmdQuery: begin
          core_cmd.op  = omu_pkg::OpQuery;
          core_cmd.key = head_pl[47:0];
        end
        CmdRead: begin
          core_cmd.op    = omu_pkg::OpRead;
          core_cmd.key.x = head_pl[15:0];
          core_cmd.key.y = head_pl[31:16];
          core_cmd.key.z = {13'b0, head_pl[34:32]};
          core_pe        = head_pl[37:35];
        end
        default: begin  // CmdClear
          core_cmd.op = omu_pkg::OpClear;
        end
      endcase
    end
  end
  // Handshakes back (separate from the mux above: core_ready depends on core_cmd).
  assign rc_vox_ready  = rc_vox_valid && core_ready;
  assign cmd_out_ready = rc_pt_valid ? rc_pt_ready : (head_to_core && !rc_vox_valid && core_ready);

  // ---------------------------------------------------------------------------------------
  // Core: scheduler, voxel queues, PEs
  // ---------------------------------------------------------------------------------------
  logic                      core_rsp_valid, core_idle, root_valid;
  omu_pkg::pe_rsp_t          core_rsp;
  omu_pkg::logodds_t         root_lo;
  logic [NumPes-1:0]         pe_overflow, pe_root_valid;
  logic                      err_clear;
  logic [CntW-1:0]           cnt_dispatched;
  logic [NumPes*CntW-1:0]    cnt_updates, cnt_noops, cnt_prunes, cnt_expands, cnt_refused;
  logic [NumPes*CntW-1:0]    cnt_busy, cnt_stall;
  logic [NumPes*RowCntW-1:0] rows_used, rows_hwm;

  omu_core #(
    .NumPes(NumPes),
    .Rows(Rows),
    .QueueDepth(QueueDepth),
    .CntW(CntW)
  ) u_core (
    .clk_i,
    .rst_ni           (dp_rst_n),
    .cfg_hit_i        (reg2hw.hit.value),
    .cfg_miss_i       (reg2hw.miss.value),
    .cfg_clamp_min_i  (reg2hw.clamp_min.value),
    .cfg_clamp_max_i  (reg2hw.clamp_max.value),
    .cfg_occ_thres_i  (reg2hw.occ_thres.value),
    .cmd_valid_i      (core_valid),
    .cmd_ready_o      (core_ready),
    .cmd_i            (core_cmd),
    .cmd_pe_i         (core_pe),
    .rsp_valid_o      (core_rsp_valid),
    .rsp_ready_i      (1'b1),
    .rsp_o            (core_rsp),
    .idle_o           (core_idle),
    .overflow_o       (pe_overflow),
    .err_clear_i      (err_clear),
    .root_valid_o     (root_valid),
    .root_lo_o        (root_lo),
    .pe_root_valid_o  (pe_root_valid),
    .cnt_dispatched_o (cnt_dispatched),
    .cnt_updates_o    (cnt_updates),
    .cnt_noops_o      (cnt_noops),
    .cnt_prunes_o     (cnt_prunes),
    .cnt_expands_o    (cnt_expands),
    .cnt_refused_o    (cnt_refused),
    .cnt_busy_o       (cnt_busy),
    .cnt_stall_o      (cnt_stall),
    .rows_used_o      (rows_used),
    .rows_hwm_o       (rows_hwm)
  );

  // ---------------------------------------------------------------------------------------
  // Query result and readback data (done cleared when the next one is pushed)
  // ---------------------------------------------------------------------------------------
  logic        q_done_q, rb_done_q;
  logic [1:0]  q_status_q;
  logic [4:0]  q_depth_q;
  logic [15:0] q_lo_q;
  logic [63:0] rb_word_q;

  always_ff @(posedge clk_i or negedge dp_rst_n) begin
    if (!dp_rst_n) begin
      q_done_q   <= 1'b0;
      q_status_q <= '0;
      q_depth_q  <= '0;
      q_lo_q     <= '0;
      rb_done_q  <= 1'b0;
      rb_word_q  <= '0;
    end else begin
      if (reg2hw.query_z.valid && hw2reg.query_z.ready) q_done_q <= 1'b0;
      if (reg2hw.rb_row.valid && hw2reg.rb_row.ready) rb_done_q <= 1'b0;
      if (core_rsp_valid && core_rsp.op == omu_pkg::OpQuery) begin
        q_done_q   <= 1'b1;
        q_status_q <= core_rsp.status;
        q_depth_q  <= core_rsp.depth;
        q_lo_q     <= core_rsp.lo;
      end
      if (core_rsp_valid && core_rsp.op == omu_pkg::OpRead) begin
        rb_done_q <= 1'b1;
        rb_word_q <= core_rsp.word;
      end
    end
  end

  // ---------------------------------------------------------------------------------------
  // Status, errors, counters
  // ---------------------------------------------------------------------------------------
  logic            scan_open_q, overflow_any_q, err_overflow_q;
  logic            idle;
  logic [63:0]     cycles_q, points_in_q, points_rej_q, rays_q;
  logic            cfg_write;

  assign idle = cmd_empty && rc_idle && !rc_vox_valid && core_idle && !clear_pending_q &&
                !reg2hw.point_z.valid && !reg2hw.vox_z.valid && !reg2hw.query_z.valid &&
                !reg2hw.rb_row.valid;
  assign cfg_write = reg2hw.res_scale.qe | reg2hw.origin_x.qe | reg2hw.origin_y.qe |
                     reg2hw.origin_z.qe | reg2hw.max_range.qe | reg2hw.hit.qe | reg2hw.miss.qe |
                     reg2hw.clamp_min.qe | reg2hw.clamp_max.qe | reg2hw.occ_thres.qe;
  // Software clearing ERR.overflow also clears the PEs' sticky flags, so a later refusal
  // sets ERR.overflow again.
  assign err_clear = err_overflow_q && !reg2hw.err.overflow;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      scan_open_q    <= 1'b0;
      overflow_any_q <= 1'b0;
      err_overflow_q <= 1'b0;
      cycles_q       <= '0;
      points_in_q    <= '0;
      points_rej_q   <= '0;
      rays_q         <= '0;
    end else begin
      if (reg2hw.ctrl.begin_scan) scan_open_q <= 1'b1;
      if (reg2hw.ctrl.end_scan)   scan_open_q <= 1'b0;
      overflow_any_q <= |pe_overflow;
      err_overflow_q <= reg2hw.err.overflow;
      cycles_q <= cycles_q + 64'd1;
      if (reg2hw.point_z.valid && hw2reg.point_z.ready) points_in_q <= points_in_q + 64'd1;
      if (rc_rej_nan || rc_rej_range) points_rej_q <= points_rej_q + 64'd1;
      if (rc_ray) rays_q <= rays_q + 64'd1;
    end
  end

  always_comb begin
    hw2reg.params.num_pes       = 8'(NumPes);
    hw2reg.rows.rows_per_bank   = 32'(Rows);
    hw2reg.queues.cmd_fifo_depth = 16'(CmdDepth);
    hw2reg.queues.pe_queue_depth = 16'(QueueDepth);
    hw2reg.root.pe_root_valid    = 8'(pe_root_valid);
    hw2reg.root.root_valid       = root_valid;
    hw2reg.root.root_lo          = root_lo;

    hw2reg.status.cmd_fifo_level = 16'(cmd_count);
    hw2reg.status.rb_done        = rb_done_q;
    hw2reg.status.cmd_fifo_full  = cmd_full;
    hw2reg.status.cmd_fifo_empty = cmd_empty;
    hw2reg.status.error          = |reg2hw.err;
    hw2reg.status.scan_open      = scan_open_q;
    hw2reg.status.idle           = idle;
    hw2reg.status.busy           = !idle;

    hw2reg.err.point_nan_set        = rc_rej_nan;
    hw2reg.err.point_range_set      = rc_rej_range;
    hw2reg.err.overflow_set         = (|pe_overflow) && !overflow_any_q;
    hw2reg.err.write_while_busy_set = cfg_write && !idle;

    hw2reg.query_result.done    = q_done_q;
    hw2reg.query_result.status  = q_status_q;
    hw2reg.query_result.depth   = q_depth_q;
    hw2reg.query_result.logodds = q_lo_q;

    hw2reg.rb_data.ptr  = rb_word_q[63:32];
    hw2reg.rb_data.tags = rb_word_q[31:16];
    hw2reg.rb_data.lo   = rb_word_q[15:0];

    hw2reg.cycles.value          = cycles_q;
    hw2reg.points_accepted.value = points_in_q;
    hw2reg.points_rejected.value = points_rej_q;
    hw2reg.rays.value            = rays_q;
    hw2reg.voxel_updates.value   = 64'(cnt_dispatched);

    hw2reg.pe_updates   = '0;
    hw2reg.pe_noops     = '0;
    hw2reg.pe_prunes    = '0;
    hw2reg.pe_expands   = '0;
    hw2reg.pe_refused   = '0;
    hw2reg.pe_busy      = '0;
    hw2reg.pe_stall     = '0;
    hw2reg.pe_rows_used = '0;
    hw2reg.pe_rows_hwm  = '0;
    for (int unsigned p = 0; p < NumPes; p++) begin
      hw2reg.pe_updates[p*64 +: 64] = 64'(cnt_updates[p*CntW +: CntW]);
      hw2reg.pe_noops[p*64 +: 64]   = 64'(cnt_noops[p*CntW +: CntW]);
      hw2reg.pe_prunes[p*64 +: 64]  = 64'(cnt_prunes[p*CntW +: CntW]);
      hw2reg.pe_expands[p*64 +: 64] = 64'(cnt_expands[p*CntW +: CntW]);
      hw2reg.pe_refused[p*64 +: 64] = 64'(cnt_refused[p*CntW +: CntW]);
      hw2reg.pe_busy[p*64 +: 64]    = 64'(cnt_busy[p*CntW +: CntW]);
      hw2reg.pe_stall[p*64 +: 64]   = 64'(cnt_stall[p*CntW +: CntW]);
      hw2reg.pe_rows_used[p*32 +: 32] = 32'(rows_used[p*RowCntW +: RowCntW]);
      hw2reg.pe_rows_hwm[p*32 +: 32]  = 32'(rows_hwm[p*RowCntW +: RowCntW]);
    end
  end

  `OMU_ASSERT(OnePushAtATime_A,
              $onehot0({reg2hw.point_z.valid, reg2hw.vox_z.valid, reg2hw.query_z.valid,
                        reg2hw.rb_row.valid}))
  `OMU_ASSERT(RspHasPending_A, core_rsp_valid |-> core_rsp.op == omu_pkg::OpQuery ||
                                                  core_rsp.op == omu_pkg::OpRead)

endmodule : omu_top
