// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_sram_1rw (coverage build only, docs/coverage.md), bound into every
// instance (the PE banks, the prune stacks, the SRAM testbench): reads and writes, the last row,
// and the condition of its assertion (AddrInRange_A: a request).
`include "omu_cov.svh"

module omu_sram_1rw_cov #(
  parameter int unsigned Depth = 1024,
  localparam int unsigned AddrW = (Depth > 1) ? $clog2(Depth) : 1
) (
  input logic             clk_i,
  input logic             rst_ni,
  input logic             req_i,
  input logic             we_i,
  input logic [AddrW-1:0] addr_i
);

  `OMU_COVER(C_Read,          req_i && !we_i)
  `OMU_COVER(C_Write,         req_i && we_i)
  `OMU_COVER(C_LastRow,       req_i && 32'(addr_i) == Depth - 1)

  // Condition of the assertion of omu_sram_1rw.sv
  `OMU_COVER(C_AddrInRange,   req_i)

endmodule : omu_sram_1rw_cov

bind omu_sram_1rw omu_sram_1rw_cov #(.Depth(Depth)) u_cov (.*);
