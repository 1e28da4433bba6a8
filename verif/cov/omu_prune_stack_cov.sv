// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_prune_stack (coverage build only, docs/coverage.md), bound into every
// omu_prune_stack: fill to full, push and pop together on full, pop to empty, the top of stack
// in the SRAM, clear, and the condition of each assertion of omu_prune_stack.sv.
`include "omu_cov.svh"

module omu_prune_stack_cov #(
  parameter int unsigned Depth = 16,
  localparam int unsigned CountW = $clog2(Depth + 1)
) (
  input logic              clk_i,
  input logic              rst_ni,
  input logic              clear_i,
  input logic              push_i,
  input logic              pop_i,
  input logic              empty_o,
  input logic              full_o,
  input logic [CountW-1:0] count_q,
  input logic              top_in_sram_q,
  input logic              sram_req
);

  localparam logic [CountW-1:0] FullCount = CountW'(Depth);

  `OMU_COVER(C_PushPopTogether, push_i && pop_i && !clear_i && !empty_o)
  `OMU_COVER(C_ClearNotEmpty,   clear_i && !empty_o)

  // Conditions of the assertions of omu_prune_stack.sv
  `OMU_COVER(C_NoUnderflow,     !clear_i && pop_i && count_q == CountW'(1))
  `OMU_COVER(C_NoOverflow,      !clear_i && push_i && !pop_i && count_q == FullCount - CountW'(1))
  `OMU_COVER(C_NoOverflowPushPopFull, !clear_i && push_i && pop_i && full_o)
  `OMU_COVER(C_CountInRange,    count_q == FullCount)
  `OMU_COVER(C_TopInSramNotEmpty, top_in_sram_q)
  `OMU_COVER(C_SramAccessInRange, sram_req)
  `OMU_COVER(C_TopStable,       !empty_o && !push_i && !pop_i && !clear_i)

endmodule : omu_prune_stack_cov

bind omu_prune_stack omu_prune_stack_cov #(.Depth(Depth)) u_cov (.*);
