// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of the iterative float units omu_fp_div and omu_fp_sqrt (coverage build only,
// docs/coverage.md), bound into every instance: the condition of their assertion
// (NoStartWhileBusy_A: the unit busy) and a clear while busy.
`include "omu_cov.svh"

module omu_fp_iter_cov (
  input logic clk_i,
  input logic rst_ni,
  input logic clr_i,
  input logic start_i,
  input logic busy_q
);

  `OMU_COVER(C_Start,            start_i)
  `OMU_COVER(C_NoStartWhileBusy, busy_q)
  `OMU_COVER(C_ClearWhileBusy,   clr_i && busy_q)

endmodule : omu_fp_iter_cov

bind omu_fp_div omu_fp_iter_cov u_cov (.*);
bind omu_fp_sqrt omu_fp_iter_cov u_cov (.*);
