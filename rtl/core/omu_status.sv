// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_status: the global status, error sources and counters of omu_top for the register file
// (docs/registers.md): STATUS, the ERR set pulses, CYCLES,
// POINTS_ACCEPTED, POINTS_REJECTED, RAYS, and the PEs' overflow-flag clear when software
// clears ERR.overflow. A soft reset (clr_i) aborts an open scan and keeps everything else:
// the counters and flags here are reset by rst_ni only.
//
// STATUS.idle is "not busy and no scan open" (docs/registers.md): between CTRL.begin_scan and
// CTRL.end_scan the scan is not complete, so STATUS.idle stays 0 even while the datapath has
// nothing to do; STATUS.busy is the datapath alone.
//
// Ports (all in the clk_i domain, sampled at its rising edge)
//   clr_i                       CTRL.soft_reset pulse: clears STATUS.scan_open (a begin_scan
//                               in the same write opens a new scan after it)
//   begin_scan_i, end_scan_i    CTRL pulses; STATUS.scan_open records them (end_scan wins
//                               over a begin_scan in the same write)
//   err_i                       ERR as the register file holds it
//   cfg_qe_i                    one bit per configuration register, its write pulse
//   point_valid_i, point_ready_i   the POINT_Z push handshake (a point accepted)
//   idle_i                      the datapath is idle (omu_cmd_dispatch)
//   cmd_level_i, cmd_full_i, cmd_empty_i, rb_done_i   passed to STATUS
//   rej_nan_i, rej_range_i, ray_i   the ray caster's outcome pulses, one per point
//   pe_overflow_i               the PEs' sticky memory-full flags
//   pe_err_clear_o              clears those flags: software cleared ERR.overflow, so a later
//                               refusal sets ERR.overflow again
module omu_status #(
  parameter int unsigned NumCfg = 10,
  localparam int unsigned NumPes = omu_pkg::NumPes
) (
  input  logic                                  clk_i,
  input  logic                                  rst_ni,
  input  logic                                  clr_i,

  input  logic                                  begin_scan_i,
  input  logic                                  end_scan_i,
  input  omu_reg_pkg::err_reg2hw_t              err_i,
  input  logic [NumCfg-1:0]                     cfg_qe_i,
  input  logic                                  point_valid_i,
  input  logic                                  point_ready_i,

  input  logic                                  idle_i,
  input  logic [15:0]                           cmd_level_i,
  input  logic                                  cmd_full_i,
  input  logic                                  cmd_empty_i,
  input  logic                                  rb_done_i,
  input  logic                                  rej_nan_i,
  input  logic                                  rej_range_i,
  input  logic                                  ray_i,
  input  logic [NumPes-1:0]                     pe_overflow_i,
  output logic                                  pe_err_clear_o,

  output omu_reg_pkg::status_hw2reg_t           status_o,
  output omu_reg_pkg::err_hw2reg_t              err_set_o,
  output omu_reg_pkg::cycles_hw2reg_t           cycles_o,
  output omu_reg_pkg::points_accepted_hw2reg_t  points_accepted_o,
  output omu_reg_pkg::points_rejected_hw2reg_t  points_rejected_o,
  output omu_reg_pkg::rays_hw2reg_t             rays_o
);

  logic        scan_open_q, overflow_any_q, err_overflow_q;
  logic [63:0] cycles_q, points_in_q, points_rej_q, rays_q;
  logic        cfg_write;

  assign cfg_write = |cfg_qe_i;
  assign pe_err_clear_o = err_overflow_q && !err_i.overflow;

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
      if (clr_i)        scan_open_q <= 1'b0;
      if (begin_scan_i) scan_open_q <= 1'b1;
      if (end_scan_i)   scan_open_q <= 1'b0;
      overflow_any_q <= |pe_overflow_i;
      err_overflow_q <= err_i.overflow;
      cycles_q <= cycles_q + 64'd1;
      if (point_valid_i && point_ready_i) points_in_q <= points_in_q + 64'd1;
      if (rej_nan_i || rej_range_i) points_rej_q <= points_rej_q + 64'd1;
      if (ray_i) rays_q <= rays_q + 64'd1;
    end
  end

  always_comb begin
    status_o.cmd_fifo_level = cmd_level_i;
    status_o.rb_done        = rb_done_i;
    status_o.cmd_fifo_full  = cmd_full_i;
    status_o.cmd_fifo_empty = cmd_empty_i;
    status_o.error          = |err_i;
    status_o.scan_open      = scan_open_q;
    status_o.idle           = idle_i && !scan_open_q;
    status_o.busy           = !idle_i;

    err_set_o.point_nan_set        = rej_nan_i;
    err_set_o.point_range_set      = rej_range_i;
    err_set_o.overflow_set         = (|pe_overflow_i) && !overflow_any_q;
    err_set_o.write_while_busy_set = cfg_write && !idle_i;

    cycles_o.value          = cycles_q;
    points_accepted_o.value = points_in_q;
    points_rejected_o.value = points_rej_q;
    rays_o.value            = rays_q;
  end

endmodule : omu_status
