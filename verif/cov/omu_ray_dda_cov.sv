// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_ray_dda, the ray caster's walker (coverage build only, docs/coverage.md),
// bound into every instance: back-pressure on both sides, steps with a zero axis, a clear
// while walking, and the condition of each assertion of omu_ray_dda.sv.
`include "omu_cov.svh"

module omu_ray_dda_cov (
  input logic       clk_i,
  input logic       rst_ni,
  input logic       clr_i,
  input logic       vox_valid_o,
  input logic       vox_ready_i,
  input logic       ray_valid_i,
  input logic       ray_ready_o,
  input logic       active_q,
  input logic       adv,
  input logic       finish,
  input logic       at_end,
  input logic [2:0] zero_q
);

  `OMU_COVER(C_StepWithZeroAxis, active_q && adv && !finish && zero_q != '0)
  `OMU_COVER(C_ClearWhileActive, clr_i && active_q)

  // Conditions of the assertions of omu_ray_dda.sv
  `OMU_COVER(C_VoxHold,          vox_valid_o && !vox_ready_i && !clr_i)
  `OMU_COVER(C_RayHold,          ray_valid_i && !ray_ready_o && !clr_i)
  `OMU_COVER(C_NoZeroAxisStep,   active_q && adv && !finish)
  `OMU_COVER(C_TNoOverflow,      active_q && adv && !finish)
  `OMU_COVER(C_SomeAxisMoves,    active_q && !at_end)

endmodule : omu_ray_dda_cov

bind omu_ray_dda omu_ray_dda_cov u_cov (.*);
