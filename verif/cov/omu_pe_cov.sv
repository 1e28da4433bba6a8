// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_pe (coverage build only, docs/coverage.md), bound into every omu_pe:
// every state and every transition of the state machine, the allocator and the prune stack,
// refused updates and expansions, a prune at each end of the walk up and a prune cascade up to
// the PE root (depth 1), and the condition of each assertion of omu_pe.sv.
`include "omu_cov.svh"

module omu_pe_cov #(
  parameter int unsigned Rows = 4096,
  // The state encoding: the bind passes omu_pe's state_e items (an upward reference to them,
  // omu_pe.StIdle, crashes Verilator 5.006 when omu_pe has several instances). The defaults
  // are no state, so a missing override leaves the state points uncovered.
  parameter logic [2:0] StIdle = 3'd7,
  parameter logic [2:0] StDown = 3'd7,
  parameter logic [2:0] StAlloc = 3'd7,
  parameter logic [2:0] StUp = 3'd7,
  parameter logic [2:0] StReadWait = 3'd7,
  parameter logic [2:0] StRsp = 3'd7,
  localparam int unsigned RowCntW = $clog2(Rows + 1)
) (
  input logic                       clk_i,
  input logic                       rst_ni,
  input logic                       clr_i,
  input logic [2:0]                 state_q,
  input logic [2:0]                 state_d,
  input logic                       req_valid_i,
  input logic                       req_ready_o,
  input omu_pkg::pe_req_t           req_i,
  input logic                       rsp_valid_o,
  input logic                       rsp_ready_i,
  input logic                       w_exists,
  input omu_pkg::node_t             w_cur,
  input logic [omu_pkg::DepthW-1:0] depth_q,
  input logic [RowCntW-1:0]         next_unused_q,
  input logic                       stk_push,
  input logic                       stk_pop,
  input logic                       stk_empty,
  input logic                       stk_full,
  input logic                       inc_update,
  input logic                       inc_noop,
  input logic                       inc_prune,
  input logic                       inc_expand,
  input logic                       inc_refused,
  input logic                       up_early,
  input logic                       err_clear_i,
  input logic                       overflow_q
);

  localparam logic [omu_pkg::DepthW-1:0] D1 = omu_pkg::DepthW'(1);
  localparam logic [omu_pkg::DepthW-1:0] D15 = omu_pkg::DepthW'(omu_pkg::TreeDepth - 1);
  localparam logic [omu_pkg::DepthW-1:0] D16 = omu_pkg::DepthW'(omu_pkg::TreeDepth);

  // Consecutive prunes of the current walk up (one level per cycle in StUp).
  logic [4:0] prune_run_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) prune_run_q <= '0;
    else         prune_run_q <= inc_prune ? prune_run_q + 5'd1 : '0;
  end

  logic go;  // the state machine follows state_d at this edge
  assign go = !clr_i;

  // States
  `OMU_COVER(C_StIdle,     state_q == StIdle)
  `OMU_COVER(C_StDown,     state_q == StDown)
  `OMU_COVER(C_StAlloc,    state_q == StAlloc)
  `OMU_COVER(C_StUp,       state_q == StUp)
  `OMU_COVER(C_StReadWait, state_q == StReadWait)
  `OMU_COVER(C_StRsp,      state_q == StRsp)

  // Transitions (every edge of the state machine in omu_pe.sv)
  `OMU_COVER(C_TIdleIdle,      go && state_q == StIdle && state_d == StIdle && !req_valid_i)
  `OMU_COVER(C_TIdleIdleClear, go && state_q == StIdle && req_valid_i && req_i.op == omu_pkg::OpClear && state_d == StIdle)
  `OMU_COVER(C_TIdleDownUpdate, go && state_q == StIdle && state_d == StDown && inc_update)
  `OMU_COVER(C_TIdleDownQuery, go && state_q == StIdle && state_d == StDown && !inc_update)
  `OMU_COVER(C_TIdleReadWait,  go && state_q == StIdle && state_d == StReadWait)
  `OMU_COVER(C_TDownDown,      go && state_q == StDown && state_d == StDown)
  `OMU_COVER(C_TDownRsp,       go && state_q == StDown && state_d == StRsp)
  `OMU_COVER(C_TDownIdleNoop,  go && state_q == StDown && state_d == StIdle && inc_noop)
  `OMU_COVER(C_TDownIdleRefused, go && state_q == StDown && state_d == StIdle && inc_refused)
  `OMU_COVER(C_TDownUp,        go && state_q == StDown && state_d == StUp)
  `OMU_COVER(C_TDownAlloc,     go && state_q == StDown && state_d == StAlloc)
  `OMU_COVER(C_TAllocAlloc,    go && state_q == StAlloc && state_d == StAlloc)
  `OMU_COVER(C_TAllocUp,       go && state_q == StAlloc && state_d == StUp)
  `OMU_COVER(C_TUpUp,          go && state_q == StUp && state_d == StUp)
  `OMU_COVER(C_TUpIdleEarly,   go && state_q == StUp && state_d == StIdle && up_early)
  `OMU_COVER(C_TUpIdleRoot,    go && state_q == StUp && state_d == StIdle && !up_early && depth_q == D1)
  `OMU_COVER(C_TReadWaitRsp,   go && state_q == StReadWait && state_d == StRsp)
  `OMU_COVER(C_TRspRsp,        go && state_q == StRsp && state_d == StRsp)
  `OMU_COVER(C_TRspIdle,       go && state_q == StRsp && state_d == StIdle)
  `OMU_COVER(C_ClearWhileBusy, clr_i && state_q != StIdle)

  // Allocator, prune stack, memory full
  `OMU_COVER(C_AllocFromStack,    state_q == StAlloc && !stk_empty && stk_pop)
  `OMU_COVER(C_AllocNeverUsedRow, state_q == StAlloc && stk_empty)
  `OMU_COVER(C_Expand,            inc_expand)
  `OMU_COVER(C_StackFull,         stk_full)
  `OMU_COVER(C_RefusedUpdate,     inc_refused)
  `OMU_COVER(C_RefusedNewPath,    inc_refused && !w_exists)
  `OMU_COVER(C_RefusedExpansion,  inc_refused && w_exists)
  `OMU_COVER(C_UpdateAfterRefusal, overflow_q && state_q == StUp)
  `OMU_COVER(C_ErrClear,          err_clear_i && overflow_q)

  // Prunes: at the deepest level (children at depth 16), at the PE root, and cascades
  `OMU_COVER(C_PruneDepth15,      inc_prune && depth_q == D15)
  `OMU_COVER(C_PruneDepth1,       inc_prune && depth_q == D1)
  `OMU_COVER(C_PruneCascadeToDepth1, inc_prune && depth_q == D1 && prune_run_q != '0)
  `OMU_COVER(C_PruneCascade15To1, inc_prune && depth_q == D1 && prune_run_q == 5'(omu_pkg::TreeDepth - 2))

  // Conditions of the assertions of omu_pe.sv
  `OMU_COVER(C_ReqStable,         req_valid_i && !req_ready_o && !clr_i)
  `OMU_COVER(C_RspStable,         rsp_valid_o && !rsp_ready_i && !clr_i)
  `OMU_COVER(C_DescendPtrInRange, state_q == StDown && w_exists && depth_q != D16 && w_cur.tags != '0)
  `OMU_COVER(C_LeafHasNoChildren, state_q == StDown && w_exists && depth_q == D16)
  `OMU_COVER(C_NextUnusedInRange, next_unused_q == RowCntW'(Rows))
  `OMU_COVER(C_AllocHasRow,       state_q == StAlloc)
  `OMU_COVER(C_NoStackOverflow,   stk_push)
  `OMU_COVER(C_DepthInRangeLow,   depth_q == D1 && state_q != StIdle)
  `OMU_COVER(C_DepthInRangeHigh,  depth_q == D16)
  `OMU_COVER(C_OneEventPerCycle,  state_q == StAlloc || inc_prune || inc_refused)

  logic unused;
  assign unused = ^{w_cur.ptr, w_cur.lo, req_i.hit, req_i.key};

endmodule : omu_pe_cov

bind omu_pe omu_pe_cov #(
  .Rows(Rows), .StIdle(StIdle), .StDown(StDown), .StAlloc(StAlloc), .StUp(StUp),
  .StReadWait(StReadWait), .StRsp(StRsp)
) u_cov (.*);
