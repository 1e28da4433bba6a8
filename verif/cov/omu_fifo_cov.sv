// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_fifo (coverage build only, docs/coverage.md), bound into every omu_fifo
// (the command FIFO, the PE queues, the FIFO testbenches; their counts add up: a point is
// covered when any instance hit it. The command FIFO and each PE queue have their own full
// points in omu_cmd_dispatch_cov and omu_core_cov). Full, empty, push and pop together, pointer
// wrap, clear while not empty, and the condition of each assertion of omu_fifo.sv.
`include "omu_cov.svh"

module omu_fifo_cov #(
  parameter int unsigned Depth = 2,
  localparam int unsigned PtrW = (Depth > 1) ? $clog2(Depth) : 1,
  localparam int unsigned CountW = $clog2(Depth + 1)
) (
  input logic              clk_i,
  input logic              rst_ni,
  input logic              clr_i,
  input logic              in_valid_i,
  input logic              in_ready_o,
  input logic              out_valid_o,
  input logic              out_ready_i,
  input logic              push,
  input logic              pop,
  input logic [PtrW-1:0]   wptr_q,
  input logic [PtrW-1:0]   rptr_q,
  input logic [CountW-1:0] count_q
);

  localparam logic [CountW-1:0] FullCount = CountW'(Depth);
  localparam logic [PtrW-1:0] LastPtr = PtrW'(Depth - 1);

  `OMU_COVER(C_Full,            count_q == FullCount)
  `OMU_COVER(C_PushPopTogether, push && pop)
  `OMU_COVER(C_PushPopFull,     push == 1'b0 && pop && count_q == FullCount)
  `OMU_COVER(C_WptrWrap,        push && !clr_i && wptr_q == LastPtr)
  `OMU_COVER(C_RptrWrap,        pop && !clr_i && rptr_q == LastPtr)
  `OMU_COVER(C_ClearNotEmpty,   clr_i && count_q != '0)

  // Conditions of the assertions of omu_fifo.sv
  `OMU_COVER(C_NoPushWhenFull,  in_valid_i && count_q == FullCount)
  `OMU_COVER(C_NoPopWhenEmpty,  out_ready_i && count_q == '0)
  `OMU_COVER(C_CountInRange,    count_q == FullCount)
  `OMU_COVER(C_CountMatchesPtrs, count_q != '0 && wptr_q == rptr_q)
  `OMU_COVER(C_PtrsInRange,     wptr_q == LastPtr || rptr_q == LastPtr)
  `OMU_COVER(C_OutHold,         out_valid_o && !out_ready_i && !clr_i)
  `OMU_COVER(C_InHold,          in_valid_i && !in_ready_o && !clr_i)

endmodule : omu_fifo_cov

bind omu_fifo omu_fifo_cov #(.Depth(Depth)) u_cov (.*);
