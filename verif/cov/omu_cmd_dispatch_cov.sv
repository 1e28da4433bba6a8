// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_cmd_dispatch (coverage build only, docs/coverage.md), bound into every
// omu_cmd_dispatch: the command FIFO full and a push waiting on it, each command kind entering
// the FIFO, voxels of the ray caster before the FIFO head, and the condition of each assertion
// of omu_cmd_dispatch.sv.
`include "omu_cov.svh"

module omu_cmd_dispatch_cov (
  input logic                         clk_i,
  input logic                         rst_ni,
  input logic                         cmd_full_o,
  input logic                         cmd_in_valid,
  input logic                         cmd_in_ready,
  input logic                         clear_pending_q,
  input omu_reg_pkg::point_z_reg2hw_t point_i,
  input omu_reg_pkg::vox_z_reg2hw_t   vox_i,
  input omu_reg_pkg::query_z_reg2hw_t query_i,
  input omu_reg_pkg::rb_row_reg2hw_t  rb_i,
  input logic                         rc_vox_valid_i,
  input logic                         head_to_core,
  input logic                         core_valid_o,
  input logic                         core_ready_i,
  input logic                         core_rsp_valid_i
);

  `OMU_COVER(C_CmdFifoFull,      cmd_full_o)
  `OMU_COVER(C_CmdPushWaitsFull, cmd_in_valid && !cmd_in_ready)
  `OMU_COVER(C_PushClear,        clear_pending_q && cmd_in_ready)
  `OMU_COVER(C_PushPoint,        point_i.valid && cmd_in_ready && !clear_pending_q)
  `OMU_COVER(C_PushVoxel,        vox_i.valid && cmd_in_ready && !clear_pending_q)
  `OMU_COVER(C_PushQuery,        query_i.valid && cmd_in_ready && !clear_pending_q)
  `OMU_COVER(C_PushRead,         rb_i.valid && cmd_in_ready && !clear_pending_q)
  `OMU_COVER(C_RayVoxelBeforeHead, rc_vox_valid_i && head_to_core)
  `OMU_COVER(C_CoreBackPressure, core_valid_o && !core_ready_i)

  // Conditions of the assertions of omu_cmd_dispatch.sv
  `OMU_COVER(C_OnePushAtATime,   point_i.valid || vox_i.valid || query_i.valid || rb_i.valid)
  `OMU_COVER(C_RspHasPending,    core_rsp_valid_i)

  logic unused;
  assign unused = ^{point_i, vox_i, query_i, rb_i};

endmodule : omu_cmd_dispatch_cov

bind omu_cmd_dispatch omu_cmd_dispatch_cov u_cov (.*);
