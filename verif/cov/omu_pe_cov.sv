// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_pe (coverage build only, docs/coverage.md), bound into every omu_pe:
// every state and every transition of the state machine, the path cache (hits through a
// filled level, write-backs on a miss, on an allocation and before a readback, a dirty row
// dropped by a prune, the leaf written into the row being filled), the allocator and the prune
// stack, refused updates and expansions, a prune at each end of the walk up and a prune
// cascade up to the PE root (depth 1), and the condition of each assertion of omu_pe.sv.
`include "omu_cov.svh"

module omu_pe_cov #(
  parameter int unsigned Rows = 4096,
  // The state encoding: the bind passes omu_pe's state_e items (an upward reference to them,
  // omu_pe.StWalk, crashes Verilator 5.006 when omu_pe has several instances). The defaults
  // are no state, so a missing override leaves the state points uncovered.
  parameter logic [2:0] StWalk = 3'd7,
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
  input logic                       rsp_valid_o,
  input logic                       rsp_ready_i,
  input logic                       q_valid,
  input logic [1:0]                 h_op,
  input logic                       walk_on,
  input logic [15:0]                wterm,
  input logic [15:0]                wmiss,
  input logic [15:0]                wreach,
  input logic [15:0]                wex,
  input logic                       t_ex,
  input logic [3:0]                 t_idx,
  input logic [3:0]                 m_idx,
  input logic                       fill_q,
  input logic [3:0]                 fill_idx_q,
  input logic                       fill_d,
  input logic [7:0]                 bank_we,
  input logic                       fl_any,
  input logic                       lf_we,
  input logic                       lpw_we,
  input logic                       lp_ok,
  input logic                       lp_same,
  input logic                       lp_gp_same,
  input logic                       lp_prune,
  input logic                       lp_max_ok,
  input logic                       p1_wdat,
  input logic                       p1_v,
  input logic                       wb_go,
  input logic [15:0]                slot_v_q,
  input logic [127:0]               slot_d_q,
  input logic [3:0]                 lvl_q,
  input logic [RowCntW-1:0]         next_unused_q,
  input logic                       stk_push,
  input logic                       stk_pop,
  input logic                       stk_empty,
  input logic                       stk_full,
  input logic                       inc_noop,
  input logic                       inc_prune,
  input logic                       inc_expand,
  input logic                       inc_refused,
  input logic                       up_early,
  input logic                       pa_same,
  input logic                       err_clear_i,
  input logic                       overflow_q
);

  localparam logic [3:0] I0 = 4'd0;    // the PE root (depth 1)
  localparam logic [3:0] I1 = 4'd1;    // depth 2: the children of the PE root
  localparam logic [3:0] I14 = 4'd14;  // depth 15: the parents of the leaves
  localparam logic [3:0] I15 = 4'd15;  // the leaves

  // Consecutive prunes of the current walk up (one level per cycle in StUp).
  logic [4:0] prune_run_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) prune_run_q <= '0;
    else         prune_run_q <= inc_prune ? prune_run_q + 5'd1 : '0;
  end

  // The slot a prune frees was dirty (dropped unwritten); the slot a miss or an allocation
  // replaces was dirty (written back).
  logic drop_dirty, alloc_evicts_dirty, miss_evicts_dirty;
  always_comb begin
    drop_dirty = inc_prune && slot_v_q[lvl_q + 4'd1] && slot_d_q[(lvl_q + 4'd1)*8 +: 8] != '0;
    alloc_evicts_dirty = state_q == StAlloc && slot_v_q[lvl_q + 4'd1] &&
                         slot_d_q[(lvl_q + 4'd1)*8 +: 8] != '0;
    miss_evicts_dirty = walk_on && wmiss != '0 && bank_we != '0;
  end

  logic go;  // the state machine follows state_d at this edge
  assign go = !clr_i;
  logic walk_end;  // the walk of the head ends this cycle at a terminal node
  assign walk_end = walk_on && wterm != '0;

  // States
  `OMU_COVER(C_StWalk,     state_q == StWalk)
  `OMU_COVER(C_StAlloc,    state_q == StAlloc)
  `OMU_COVER(C_StUp,       state_q == StUp)
  `OMU_COVER(C_StReadWait, state_q == StReadWait)
  `OMU_COVER(C_StRsp,      state_q == StRsp)

  // Transitions (every edge of the state machine in omu_pe.sv; StWalk -> StWalk by cause)
  `OMU_COVER(C_TWalkIdle,      go && state_q == StWalk && !q_valid)
  `OMU_COVER(C_TWalkClear,     go && state_q == StWalk && q_valid && h_op == omu_pkg::OpClear)
  `OMU_COVER(C_TWalkRead,      go && state_q == StWalk && fill_d)
  `OMU_COVER(C_TWalkWriteBack, go && miss_evicts_dirty && state_d == StWalk)
  `OMU_COVER(C_TWalkNoop,      go && state_q == StWalk && state_d == StWalk && inc_noop)
  `OMU_COVER(C_TWalkRefused,   go && state_q == StWalk && state_d == StWalk && inc_refused)
  `OMU_COVER(C_TWalkFlush,     go && state_q == StWalk && q_valid && h_op == omu_pkg::OpRead && fl_any)
  `OMU_COVER(C_TWalkRspQuery,  go && state_q == StWalk && state_d == StRsp && h_op == omu_pkg::OpQuery)
  `OMU_COVER(C_TWalkRspRoot,   go && state_q == StWalk && state_d == StRsp && h_op == omu_pkg::OpRead)
  `OMU_COVER(C_TWalkReadWait,  go && state_q == StWalk && state_d == StReadWait)
  `OMU_COVER(C_TWalkUp,        go && state_q == StWalk && state_d == StUp)
  `OMU_COVER(C_TWalkAlloc,     go && state_q == StWalk && state_d == StAlloc)
  `OMU_COVER(C_TAllocAlloc,    go && state_q == StAlloc && state_d == StAlloc)
  `OMU_COVER(C_TAllocUp,       go && state_q == StAlloc && state_d == StUp)
  `OMU_COVER(C_TUpUp,          go && state_q == StUp && state_d == StUp)
  `OMU_COVER(C_TUpWalkEarly,   go && state_q == StUp && state_d == StWalk && up_early)
  `OMU_COVER(C_TUpWalkRoot,    go && state_q == StUp && state_d == StWalk && !up_early && lvl_q == I0)
  // The stop predicted one level up (the parent unchanged): at depth 15, at depth 2 (the
  // parent is the PE root), after a prune below
  `OMU_COVER(C_TUpWalkPredicted, go && state_q == StUp && state_d == StWalk && !up_early && pa_same)
  `OMU_COVER(C_PredictedAtDepth15, state_q == StUp && pa_same && lvl_q == I14)
  `OMU_COVER(C_PredictedUnderRoot, state_q == StUp && pa_same && lvl_q == I1)
  `OMU_COVER(C_TReadWaitRsp,   go && state_q == StReadWait && state_d == StRsp)
  `OMU_COVER(C_TRspRsp,        go && state_q == StRsp && state_d == StRsp)
  `OMU_COVER(C_TRspWalk,       go && state_q == StRsp && state_d == StWalk)
  `OMU_COVER(C_ClearWhileBusy, clr_i && (state_q != StWalk || q_valid))

  // Path cache
  `OMU_COVER(C_NoopInCache,       inc_noop && !fill_q)
  `OMU_COVER(C_NoopAfterFill,     inc_noop && fill_q)
  `OMU_COVER(C_WalkPastFill,      walk_on && fill_q && (wterm | wmiss) != '0 &&
                                  (wterm[fill_idx_q] == 1'b0 && wmiss[fill_idx_q] == 1'b0))
  `OMU_COVER(C_TerminalAtRoot,    walk_end && t_idx == I0)
  `OMU_COVER(C_TerminalPruned,    walk_end && t_ex && t_idx != I15)
  `OMU_COVER(C_MissBelowRoot,     walk_on && wmiss[0])
  `OMU_COVER(C_MissAtDepth15,     walk_on && m_idx == I14 && wmiss != '0)
  `OMU_COVER(C_MissWriteBack,     miss_evicts_dirty)
  `OMU_COVER(C_AllocWriteBack,    alloc_evicts_dirty)
  `OMU_COVER(C_FlushWriteBack,    state_q == StWalk && q_valid && h_op == omu_pkg::OpRead && bank_we != '0)
  `OMU_COVER(C_PruneDropsDirty,   drop_dirty)
  `OMU_COVER(C_LeafIntoFill,      walk_on && fill_q && fill_idx_q == I15 && lf_we)
  // The leaf's parent decided with the leaf: unchanged, written and done (W_14 unchanged),
  // written and the walk up on at W_14; and each reason to leave it to the walk up
  `OMU_COVER(C_LeafParentSame,    lf_we && lp_ok && lp_same)
  `OMU_COVER(C_LeafParentDone,    lf_we && lp_ok && !lp_same && lp_gp_same)
  `OMU_COVER(C_LeafParentThenUp,  lf_we && lp_ok && !lp_same && !lp_gp_same)
  `OMU_COVER(C_LeafParentPrune,   lf_we && !fill_q && lp_max_ok && lp_prune)
  `OMU_COVER(C_LeafParentDecrease, lf_we && !fill_q && !lp_max_ok)
  `OMU_COVER(C_LeafParentFill,    lf_we && fill_q)
  `OMU_COVER(C_AllocCleanSlot,    state_q == StAlloc && wb_go && bank_we == '0)

  // Allocator, prune stack, memory full
  `OMU_COVER(C_AllocFromStack,    state_q == StAlloc && !stk_empty && stk_pop)
  `OMU_COVER(C_AllocNeverUsedRow, state_q == StAlloc && stk_empty)
  `OMU_COVER(C_Expand,            inc_expand)
  `OMU_COVER(C_StackFull,         stk_full)
  `OMU_COVER(C_RefusedUpdate,     inc_refused)
  `OMU_COVER(C_RefusedNewPath,    inc_refused && !t_ex)
  `OMU_COVER(C_RefusedExpansion,  inc_refused && t_ex)
  `OMU_COVER(C_UpdateAfterRefusal, overflow_q && state_q == StUp)
  `OMU_COVER(C_ErrClear,          err_clear_i && overflow_q)

  // Prunes: at the deepest level (children at depth 16), at the PE root, and cascades
  `OMU_COVER(C_PruneDepth15,      inc_prune && lvl_q == I14)
  `OMU_COVER(C_PruneDepth1,       inc_prune && lvl_q == I0)
  `OMU_COVER(C_PruneCascadeToDepth1, inc_prune && lvl_q == I0 && prune_run_q != '0)
  `OMU_COVER(C_PruneCascade15To1, inc_prune && lvl_q == I0 && prune_run_q == 5'(omu_pkg::TreeDepth - 2))

  // Conditions of the assertions of omu_pe.sv
  `OMU_COVER(C_ReqStable,         req_valid_i && !req_ready_o && !clr_i)
  `OMU_COVER(C_RspStable,         rsp_valid_o && !rsp_ready_i && !clr_i)
  `OMU_COVER(C_FillPtrInRange,    fill_q)
  `OMU_COVER(C_SlotRowUnique,     p1_wdat && p1_v)
  `OMU_COVER(C_WordIntoFilledSlot, lf_we && fill_q && fill_idx_q == I15)
  `OMU_COVER(C_LeafParentCheck,   lf_we && lp_ok)
  `OMU_COVER(C_ParentIntoValidSlot, lpw_we)
  `OMU_COVER(C_WalkEndsOnce,      walk_on)
  `OMU_COVER(C_DescendPtrInRange, walk_on && wmiss != '0)
  `OMU_COVER(C_LeafHasNoChildren, walk_on && wreach[I15] && wex[I15])
  `OMU_COVER(C_FillIntoCleanSlot, fill_q && slot_v_q[fill_idx_q])
  `OMU_COVER(C_NextUnusedInRange, next_unused_q == RowCntW'(Rows))
  `OMU_COVER(C_AllocHasRow,       state_q == StAlloc)
  `OMU_COVER(C_NoStackOverflow,   stk_push)
  `OMU_COVER(C_UpHasChildren,     state_q == StUp)
  `OMU_COVER(C_OneEventPerCycle,  state_q == StAlloc || inc_prune || inc_refused)

endmodule : omu_pe_cov

bind omu_pe omu_pe_cov #(
  .Rows(Rows), .StWalk(StWalk), .StAlloc(StAlloc), .StUp(StUp),
  .StReadWait(StReadWait), .StRsp(StRsp)
) u_cov (.*);
