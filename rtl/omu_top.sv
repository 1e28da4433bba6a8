// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_top: the OMU accelerator. A host drives it only through AXI4-Lite
// (docs/registers.md): it configures, streams points (or voxel updates), queries voxels and
// reads the map back.
//
//   AXI4-Lite -> omu_regs -> omu_cmd_dispatch -+-> omu_ray_caster -+-> omu_core
//                  (push     (command FIFO,    |   (points)        |   (scheduler,
//                  registers) dispatcher)      +-------------------+   queues, PEs)
//                                              (voxel/query/read/clear)
//   omu_status: STATUS, ERR sources, CYCLES / POINTS_* / RAYS for the register file.
//
// Every host command (point, direct voxel update, query, readback, clear) enters one command
// FIFO in the order the host wrote it (omu_cmd_dispatch). Points go to the ray caster, whose
// voxel updates go to the scheduler; any other command waits until the ray caster is idle,
// so the core sees all commands in host order. The scheduler keeps per-PE order, hence a
// query or readback sees every update issued before it. A full FIFO holds the AXI write
// response (push registers), so back-pressure reaches the AXI write channel; nothing is
// dropped. This module only instantiates the blocks and wires them.
//
// Semantics: ray semantics (OctoMap insertRay per point, in order). CTRL.begin_scan /
// CTRL.end_scan set and clear STATUS.scan_open; the datapath does not act on them (scan
// semantics, per-scan dedup with occupied winning, would sit between the ray caster and the
// scheduler).
//
// Soft reset (CTRL.soft_reset): a synchronous clear of the datapath (command FIFO, ray caster,
// scheduler, queues, PEs: the map is emptied, the PE counters restart), driven by the
// register file's one-cycle pulse, so the datapath is in its reset state from the edge after
// that pulse on (where an asynchronous reset from that pulse would have put it too). It also
// aborts an open scan (STATUS.scan_open). The register file, its configuration and the global
// counters (omu_status) are kept. rst_ni is the only asynchronous reset.
`include "omu_assert.svh"

module omu_top #(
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

  localparam int unsigned NumPes = omu_pkg::NumPes;  // one PE per first-level octant
  localparam int unsigned CntW = 48;
  localparam int unsigned RowCntW = $clog2(Rows + 1);
  localparam int unsigned CmdCntW = $clog2(CmdDepth + 1);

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

  // Soft reset: the synchronous clear of the datapath blocks (a flop output of omu_regs).
  logic dp_clr;
  assign dp_clr = reg2hw.ctrl.soft_reset;

  // ---------------------------------------------------------------------------------------
  // Command FIFO and dispatcher
  // ---------------------------------------------------------------------------------------
  logic                idle;
  logic [CmdCntW-1:0]  cmd_count;
  logic                cmd_full, cmd_empty, rb_done;
  omu_reg_pkg::query_result_hw2reg_t query_result;
  omu_reg_pkg::rb_data_hw2reg_t      rb_data;

  logic                rc_pt_valid, rc_pt_ready, rc_vox_valid, rc_vox_ready, rc_vox_hit, rc_idle;
  logic                rc_rej_nan, rc_rej_range, rc_ray;
  omu_pkg::cmd_point_t rc_pt;
  omu_pkg::key_t       rc_vox_key;

  logic                core_valid, core_ready, core_rsp_valid, core_idle;
  omu_pkg::pe_req_t    core_cmd;
  logic [2:0]          core_pe;
  omu_pkg::pe_rsp_t    core_rsp;

  omu_cmd_dispatch #(
    .CmdDepth(CmdDepth)
  ) u_dispatch (
    .clk_i,
    .rst_ni,
    .clr_i            (dp_clr),
    .point_i          (reg2hw.point_z),
    .point_ready_o    (hw2reg.point_z.ready),
    .vox_i            (reg2hw.vox_z),
    .vox_ready_o      (hw2reg.vox_z.ready),
    .query_i          (reg2hw.query_z),
    .query_ready_o    (hw2reg.query_z.ready),
    .rb_i             (reg2hw.rb_row),
    .rb_ready_o       (hw2reg.rb_row.ready),
    .clear_map_i      (reg2hw.ctrl.clear_map),
    .rc_pt_valid_o    (rc_pt_valid),
    .rc_pt_ready_i    (rc_pt_ready),
    .rc_pt_o          (rc_pt),
    .rc_vox_valid_i   (rc_vox_valid),
    .rc_vox_ready_o   (rc_vox_ready),
    .rc_vox_key_i     (rc_vox_key),
    .rc_vox_hit_i     (rc_vox_hit),
    .rc_idle_i        (rc_idle),
    .core_valid_o     (core_valid),
    .core_ready_i     (core_ready),
    .core_cmd_o       (core_cmd),
    .core_pe_o        (core_pe),
    .core_rsp_valid_i (core_rsp_valid),
    .core_rsp_i       (core_rsp),
    .core_idle_i      (core_idle),
    .idle_o           (idle),
    .cmd_count_o      (cmd_count),
    .cmd_full_o       (cmd_full),
    .cmd_empty_o      (cmd_empty),
    .query_result_o   (query_result),
    .rb_done_o        (rb_done),
    .rb_data_o        (rb_data)
  );

  // ---------------------------------------------------------------------------------------
  // Ray caster
  // ---------------------------------------------------------------------------------------
  omu_ray_caster #(
    .FracW(RayFracW)
  ) u_ray (
    .clk_i,
    .rst_ni,
    .clr_i           (dp_clr),
    .cfg_scale_i     (reg2hw.res_scale.value),
    .cfg_origin_x_i  (reg2hw.origin_x.value),
    .cfg_origin_y_i  (reg2hw.origin_y.value),
    .cfg_origin_z_i  (reg2hw.origin_z.value),
    .cfg_max_range_i (reg2hw.max_range.value),
    .pt_valid_i      (rc_pt_valid),
    .pt_ready_o      (rc_pt_ready),
    .pt_i            (rc_pt),
    .vox_valid_o     (rc_vox_valid),
    .vox_ready_i     (rc_vox_ready),
    .vox_key_o       (rc_vox_key),
    .vox_hit_o       (rc_vox_hit),
    .idle_o          (rc_idle),
    .rej_nan_o       (rc_rej_nan),
    .rej_range_o     (rc_rej_range),
    .ray_o           (rc_ray)
  );

  // ---------------------------------------------------------------------------------------
  // Core: scheduler, voxel queues, PEs
  // ---------------------------------------------------------------------------------------
  logic                      root_valid;
  omu_pkg::logodds_t         root_lo;
  logic [NumPes-1:0]         pe_overflow, pe_root_valid;
  logic                      pe_err_clear;
  logic [CntW-1:0]           cnt_dispatched;
  logic [NumPes*CntW-1:0]    cnt_updates, cnt_noops, cnt_prunes, cnt_expands, cnt_refused;
  logic [NumPes*CntW-1:0]    cnt_busy, cnt_stall, cnt_rd_words, cnt_wr_words;
  logic [NumPes*RowCntW-1:0] rows_used, rows_hwm;

  omu_core #(
    .Rows(Rows),
    .QueueDepth(QueueDepth),
    .CntW(CntW)
  ) u_core (
    .clk_i,
    .rst_ni,
    .clr_i            (dp_clr),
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
    .err_clear_i      (pe_err_clear),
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
    .cnt_rd_words_o   (cnt_rd_words),
    .cnt_wr_words_o   (cnt_wr_words),
    .rows_used_o      (rows_used),
    .rows_hwm_o       (rows_hwm)
  );

  // ---------------------------------------------------------------------------------------
  // Status, errors, global counters
  // ---------------------------------------------------------------------------------------
  omu_status u_status (
    .clk_i,
    .rst_ni,
    .clr_i             (dp_clr),
    .begin_scan_i      (reg2hw.ctrl.begin_scan),
    .end_scan_i        (reg2hw.ctrl.end_scan),
    .err_i             (reg2hw.err),
    .cfg_qe_i          ({reg2hw.res_scale.qe, reg2hw.origin_x.qe, reg2hw.origin_y.qe,
                         reg2hw.origin_z.qe, reg2hw.max_range.qe, reg2hw.hit.qe,
                         reg2hw.miss.qe, reg2hw.clamp_min.qe, reg2hw.clamp_max.qe,
                         reg2hw.occ_thres.qe}),
    .point_valid_i     (reg2hw.point_z.valid),
    .point_ready_i     (hw2reg.point_z.ready),
    .idle_i            (idle),
    .cmd_level_i       (16'(cmd_count)),
    .cmd_full_i        (cmd_full),
    .cmd_empty_i       (cmd_empty),
    .rb_done_i         (rb_done),
    .rej_nan_i         (rc_rej_nan),
    .rej_range_i       (rc_rej_range),
    .ray_i             (rc_ray),
    .pe_overflow_i     (pe_overflow),
    .pe_err_clear_o    (pe_err_clear),
    .status_o          (hw2reg.status),
    .err_set_o         (hw2reg.err),
    .cycles_o          (hw2reg.cycles),
    .points_accepted_o (hw2reg.points_accepted),
    .points_rejected_o (hw2reg.points_rejected),
    .rays_o            (hw2reg.rays)
  );

  // ---------------------------------------------------------------------------------------
  // The rest of hw2reg: parameters, root, results, the core's counters
  // ---------------------------------------------------------------------------------------
  always_comb begin
    hw2reg.params.num_pes        = 8'(NumPes);
    hw2reg.rows.rows_per_bank    = 32'(Rows);
    hw2reg.queues.cmd_fifo_depth = 16'(CmdDepth);
    hw2reg.queues.pe_queue_depth = 16'(QueueDepth);
    hw2reg.root.pe_root_valid    = 8'(pe_root_valid);
    hw2reg.root.root_valid       = root_valid;
    hw2reg.root.root_lo          = root_lo;

    hw2reg.query_result          = query_result;
    hw2reg.rb_data               = rb_data;
    hw2reg.voxel_updates.value   = 64'(cnt_dispatched);

    hw2reg.pe_updates   = '0;
    hw2reg.pe_noops     = '0;
    hw2reg.pe_prunes    = '0;
    hw2reg.pe_expands   = '0;
    hw2reg.pe_refused   = '0;
    hw2reg.pe_busy      = '0;
    hw2reg.pe_stall     = '0;
    hw2reg.pe_rd_words  = '0;
    hw2reg.pe_wr_words  = '0;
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
      hw2reg.pe_rd_words[p*64 +: 64] = 64'(cnt_rd_words[p*CntW +: CntW]);
      hw2reg.pe_wr_words[p*64 +: 64] = 64'(cnt_wr_words[p*CntW +: CntW]);
      hw2reg.pe_rows_used[p*32 +: 32] = 32'(rows_used[p*RowCntW +: RowCntW]);
      hw2reg.pe_rows_hwm[p*32 +: 32]  = 32'(rows_hwm[p*RowCntW +: RowCntW]);
    end
  end

endmodule : omu_top
