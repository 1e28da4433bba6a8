// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_regs (generated, rtl/reg/; coverage build only, docs/coverage.md), bound
// into every omu_regs: each push register waiting for its ready, each command pulse and
// qualifier strobe, SLVERR, and the condition of each assertion of omu_regs.sv.
`include "omu_cov.svh"

module omu_regs_cov (
  input logic                  clk_i,
  input logic                  rst_ni,
  input logic                  reg_wreq,
  input logic                  push_pending,
  input logic                  slverr,
  input omu_reg_pkg::reg2hw_t  reg2hw_o,
  input omu_reg_pkg::hw2reg_t  hw2reg_i,
  input logic                  ctrl_soft_reset_q,
  input logic                  ctrl_begin_scan_q,
  input logic                  ctrl_end_scan_q,
  input logic                  ctrl_clear_map_q,
  input logic                  res_scale_qe_q,
  input logic                  origin_x_qe_q,
  input logic                  origin_y_qe_q,
  input logic                  origin_z_qe_q,
  input logic                  max_range_qe_q,
  input logic                  hit_qe_q,
  input logic                  miss_qe_q,
  input logic                  clamp_min_qe_q,
  input logic                  clamp_max_qe_q,
  input logic                  occ_thres_qe_q
);

  `OMU_COVER(C_SlvErr, slverr)

  // Conditions of the assertions of omu_regs.sv
  `OMU_COVER(C_NoWriteWhilePush, push_pending)
  `OMU_COVER(C_OnePushPending,   push_pending)
  `OMU_COVER(C_PointZHold,       reg2hw_o.point_z.valid && !hw2reg_i.point_z.ready)
  `OMU_COVER(C_VoxZHold,         reg2hw_o.vox_z.valid && !hw2reg_i.vox_z.ready)
  `OMU_COVER(C_QueryZHold,       reg2hw_o.query_z.valid && !hw2reg_i.query_z.ready)
  `OMU_COVER(C_RbRowHold,        reg2hw_o.rb_row.valid && !hw2reg_i.rb_row.ready)
  `OMU_COVER(C_CtrlPulseSoftReset, ctrl_soft_reset_q)
  `OMU_COVER(C_CtrlPulseBeginScan, ctrl_begin_scan_q)
  `OMU_COVER(C_CtrlPulseEndScan,   ctrl_end_scan_q)
  `OMU_COVER(C_CtrlPulseClearMap,  ctrl_clear_map_q)
  `OMU_COVER(C_ResScaleQeOneCycle, res_scale_qe_q)
  `OMU_COVER(C_OriginXQeOneCycle,  origin_x_qe_q)
  `OMU_COVER(C_OriginYQeOneCycle,  origin_y_qe_q)
  `OMU_COVER(C_OriginZQeOneCycle,  origin_z_qe_q)
  `OMU_COVER(C_MaxRangeQeOneCycle, max_range_qe_q)
  `OMU_COVER(C_HitQeOneCycle,      hit_qe_q)
  `OMU_COVER(C_MissQeOneCycle,     miss_qe_q)
  `OMU_COVER(C_ClampMinQeOneCycle, clamp_min_qe_q)
  `OMU_COVER(C_ClampMaxQeOneCycle, clamp_max_qe_q)
  `OMU_COVER(C_OccThresQeOneCycle, occ_thres_qe_q)
  `OMU_COVER(C_WriteWhileNoPush,   reg_wreq && !push_pending)

  logic unused;
  assign unused = ^{reg2hw_o, hw2reg_i};

endmodule : omu_regs_cov

bind omu_regs omu_regs_cov u_cov (.*);
