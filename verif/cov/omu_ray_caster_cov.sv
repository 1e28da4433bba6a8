// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_ray_caster (coverage build only, docs/coverage.md), bound into every
// omu_ray_caster: every state and every transition of the front-end state machine (fe_q),
// the three outcomes of a point, the prepared-ray slot, and the condition of each assertion of
// omu_ray_caster.sv.
`include "omu_cov.svh"

module omu_ray_caster_cov #(
  // The state encoding: the bind passes omu_ray_caster's fe_state_e items (an upward
  // reference to them crashes Verilator 5.006 when the module has several instances). The
  // defaults are no state, so a missing override leaves the state points uncovered.
  parameter logic [3:0] FeIdle = 4'hf,
  parameter logic [3:0] FeCheck = 4'hf,
  parameter logic [3:0] FeSq = 4'hf,
  parameter logic [3:0] FeSum1 = 4'hf,
  parameter logic [3:0] FeSum2 = 4'hf,
  parameter logic [3:0] FeCmp = 4'hf,
  parameter logic [3:0] FeSqrt = 4'hf,
  parameter logic [3:0] FeDiv = 4'hf,
  parameter logic [3:0] FeScale = 4'hf,
  parameter logic [3:0] FeNewEnd = 4'hf,
  parameter logic [3:0] FeEnd = 4'hf,
  parameter logic [3:0] FeMul1 = 4'hf,
  parameter logic [3:0] FeMul2 = 4'hf
) (
  input logic       clk_i,
  input logic       rst_ni,
  input logic       clr_i,
  input logic [3:0] fe_q,
  input logic [3:0] fe_d,
  input logic       pt_valid_i,
  input logic       pt_ready_o,
  input logic       rej_nan_d,
  input logic       rej_range_d,
  input logic       rej_nan_o,
  input logic       rej_range_o,
  input logic       ray_o,
  input logic       sqrt_start,
  input logic       sqrt_busy,
  input logic       div_start,
  input logic [2:0] div_busy,
  input logic       prep_valid_q,
  input logic       prep_take,
  input logic       trunc_q
);

  logic go;  // the state machine follows fe_d at this edge
  assign go = !clr_i;

  // States
  `OMU_COVER(C_FeIdle,   fe_q == FeIdle)
  `OMU_COVER(C_FeCheck,  fe_q == FeCheck)
  `OMU_COVER(C_FeSq,     fe_q == FeSq)
  `OMU_COVER(C_FeSum1,   fe_q == FeSum1)
  `OMU_COVER(C_FeSum2,   fe_q == FeSum2)
  `OMU_COVER(C_FeCmp,    fe_q == FeCmp)
  `OMU_COVER(C_FeSqrt,   fe_q == FeSqrt)
  `OMU_COVER(C_FeDiv,    fe_q == FeDiv)
  `OMU_COVER(C_FeScale,  fe_q == FeScale)
  `OMU_COVER(C_FeNewEnd, fe_q == FeNewEnd)
  `OMU_COVER(C_FeEnd,    fe_q == FeEnd)
  `OMU_COVER(C_FeMul1,   fe_q == FeMul1)
  `OMU_COVER(C_FeMul2,   fe_q == FeMul2)

  // Transitions (every edge of the front end in omu_ray_caster.sv)
  `OMU_COVER(C_TIdleIdle,       go && fe_q == FeIdle && fe_d == FeIdle)
  `OMU_COVER(C_TIdleCheck,      go && fe_q == FeIdle && fe_d == FeCheck)
  `OMU_COVER(C_TCheckIdleNan,   go && fe_q == FeCheck && fe_d == FeIdle && rej_nan_d)
  `OMU_COVER(C_TCheckIdleRange, go && fe_q == FeCheck && fe_d == FeIdle && rej_range_d)
  `OMU_COVER(C_TCheckEnd,       go && fe_q == FeCheck && fe_d == FeEnd)
  `OMU_COVER(C_TCheckSq,        go && fe_q == FeCheck && fe_d == FeSq)
  `OMU_COVER(C_TSqSum1,         go && fe_q == FeSq && fe_d == FeSum1)
  `OMU_COVER(C_TSum1Sum2,       go && fe_q == FeSum1 && fe_d == FeSum2)
  `OMU_COVER(C_TSum2Cmp,        go && fe_q == FeSum2 && fe_d == FeCmp)
  `OMU_COVER(C_TCmpEnd,         go && fe_q == FeCmp && fe_d == FeEnd)
  `OMU_COVER(C_TCmpSqrt,        go && fe_q == FeCmp && fe_d == FeSqrt)
  `OMU_COVER(C_TSqrtSqrt,       go && fe_q == FeSqrt && fe_d == FeSqrt)
  `OMU_COVER(C_TSqrtDiv,        go && fe_q == FeSqrt && fe_d == FeDiv)
  `OMU_COVER(C_TDivDiv,         go && fe_q == FeDiv && fe_d == FeDiv)
  `OMU_COVER(C_TDivScale,       go && fe_q == FeDiv && fe_d == FeScale)
  `OMU_COVER(C_TScaleNewEnd,    go && fe_q == FeScale && fe_d == FeNewEnd)
  `OMU_COVER(C_TNewEndEnd,      go && fe_q == FeNewEnd && fe_d == FeEnd)
  `OMU_COVER(C_TEndIdleRange,   go && fe_q == FeEnd && fe_d == FeIdle && rej_range_d)
  `OMU_COVER(C_TEndMul1,        go && fe_q == FeEnd && fe_d == FeMul1)
  `OMU_COVER(C_TMul1Mul2,       go && fe_q == FeMul1 && fe_d == FeMul2)
  `OMU_COVER(C_TMul2Mul2,       go && fe_q == FeMul2 && fe_d == FeMul2)
  `OMU_COVER(C_TMul2Idle,       go && fe_q == FeMul2 && fe_d == FeIdle)
  `OMU_COVER(C_ClearWhileBusy,  clr_i && fe_q != FeIdle)

  // Outcomes and the prepared-ray slot
  `OMU_COVER(C_RayTruncated,    ray_o && trunc_q)
  `OMU_COVER(C_PrepSlotWaits,   prep_valid_q && !prep_take)
  `OMU_COVER(C_PrepTakeAndRefill, go && fe_q == FeMul2 && prep_valid_q && prep_take)

  // Conditions of the assertions of omu_ray_caster.sv
  `OMU_COVER(C_PtHold,          pt_valid_i && !pt_ready_o && !clr_i)
  `OMU_COVER(C_OnePulseNan,     rej_nan_o)
  `OMU_COVER(C_OnePulseRange,   rej_range_o)
  `OMU_COVER(C_OnePulseRay,     ray_o)
  `OMU_COVER(C_NoSqrtWhileBusy, sqrt_busy)
  `OMU_COVER(C_NoDivWhileBusy,  div_busy != '0)
  `OMU_COVER(C_ScaleAfterDiv,   fe_q == FeScale)
  `OMU_COVER(C_SqrtStart,       sqrt_start)
  `OMU_COVER(C_DivStart,        div_start)

endmodule : omu_ray_caster_cov

bind omu_ray_caster omu_ray_caster_cov #(
  .FeIdle(FeIdle), .FeCheck(FeCheck), .FeSq(FeSq), .FeSum1(FeSum1), .FeSum2(FeSum2),
  .FeCmp(FeCmp), .FeSqrt(FeSqrt), .FeDiv(FeDiv), .FeScale(FeScale), .FeNewEnd(FeNewEnd),
  .FeEnd(FeEnd), .FeMul1(FeMul1), .FeMul2(FeMul2)
) u_cov (.*);
