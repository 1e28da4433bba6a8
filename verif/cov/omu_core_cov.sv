// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_core (coverage build only, docs/coverage.md), bound into every omu_core:
// each PE queue full (one point per PE), a command stalled on it, a clear waiting for the
// queues, a query/read waiting for the pending response, and the condition of each assertion
// of omu_core.sv.
`include "omu_cov.svh"

module omu_core_cov (
  input logic                   clk_i,
  input logic                   rst_ni,
  input logic                   clr_i,
  input logic                   cmd_valid_i,
  input logic                   cmd_ready_o,
  input logic                   rsp_valid_o,
  input logic                   rsp_ready_i,
  input logic                   is_clear,
  input logic                   is_rsp_op,
  input logic                   pending_q,
  input logic [omu_pkg::NumPes-1:0] q_in_ready,
  input logic [omu_pkg::NumPes-1:0] stall,
  input logic [omu_pkg::NumPes-1:0] pe_rsp_valid
);

  // Each PE queue full (in_ready low), and a command waiting for that full queue
  `OMU_COVER(C_PeQueueFull0, !q_in_ready[0])
  `OMU_COVER(C_PeQueueFull1, !q_in_ready[1])
  `OMU_COVER(C_PeQueueFull2, !q_in_ready[2])
  `OMU_COVER(C_PeQueueFull3, !q_in_ready[3])
  `OMU_COVER(C_PeQueueFull4, !q_in_ready[4])
  `OMU_COVER(C_PeQueueFull5, !q_in_ready[5])
  `OMU_COVER(C_PeQueueFull6, !q_in_ready[6])
  `OMU_COVER(C_PeQueueFull7, !q_in_ready[7])
  `OMU_COVER(C_PeStall0, stall[0])
  `OMU_COVER(C_PeStall1, stall[1])
  `OMU_COVER(C_PeStall2, stall[2])
  `OMU_COVER(C_PeStall3, stall[3])
  `OMU_COVER(C_PeStall4, stall[4])
  `OMU_COVER(C_PeStall5, stall[5])
  `OMU_COVER(C_PeStall6, stall[6])
  `OMU_COVER(C_PeStall7, stall[7])
  `OMU_COVER(C_AllPeQueuesFull, q_in_ready == '0)
  `OMU_COVER(C_ClearWaitsForQueues, cmd_valid_i && is_clear && !cmd_ready_o)
  `OMU_COVER(C_RspOpWaitsForPending, cmd_valid_i && is_rsp_op && pending_q)

  // Conditions of the assertions of omu_core.sv
  `OMU_COVER(C_CmdStable,         cmd_valid_i && !cmd_ready_o && !clr_i)
  `OMU_COVER(C_RspStable,         rsp_valid_o && !rsp_ready_i && !clr_i)
  `OMU_COVER(C_OneResponder,      pe_rsp_valid != '0)
  `OMU_COVER(C_RspOnlyWhenPending, pe_rsp_valid != '0 && pending_q)

endmodule : omu_core_cov

bind omu_core omu_core_cov u_cov (.*);
