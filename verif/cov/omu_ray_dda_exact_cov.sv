// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_ray_dda_exact, the bit-exact walker of its own testbench (coverage build
// only, docs/coverage.md): the condition of each assertion of omu_ray_dda_exact.sv.
`include "omu_cov.svh"

module omu_ray_dda_exact_cov (
  input logic       clk_i,
  input logic       rst_ni,
  input logic       vox_valid_o,
  input logic       vox_ready_i,
  input logic       ray_valid_i,
  input logic       ray_ready_o,
  input logic       step_now,
  input logic [1:0] sel,
  input logic [2:0] first_q,
  input logic [2:0] fast_q,
  input logic       wait_q
);

  // Conditions of the assertions of omu_ray_dda_exact.sv
  `OMU_COVER(C_VoxHold,      vox_valid_o && !vox_ready_i)
  `OMU_COVER(C_RayHold,      ray_valid_i && !ray_ready_o)
  `OMU_COVER(C_FastFinite,   step_now && !first_q[sel] && fast_q[sel])
  `OMU_COVER(C_StepAxis,     step_now)
  `OMU_COVER(C_NoLoadWhileWait, wait_q)

endmodule : omu_ray_dda_exact_cov

bind omu_ray_dda_exact omu_ray_dda_exact_cov u_cov (.*);
