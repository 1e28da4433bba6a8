// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_sram_1rw_macro: the black-box shape of a technology SRAM, used when OMU_SRAM_BLACKBOX
// is defined (generic synthesis, area estimates). Same ports as omu_sram_1rw_synth; the body
// is empty on purpose: synthesis keeps one cell per memory. Never simulated.
`ifdef OMU_SRAM_BLACKBOX
(* blackbox *)
module omu_sram_1rw_macro #(
  parameter int unsigned Depth = 1024,
  parameter int unsigned Width = 64,
  localparam int unsigned AddrW = (Depth > 1) ? $clog2(Depth) : 1
) (
  input  logic             clk_i,
  input  logic             req_i,
  input  logic             we_i,
  input  logic [AddrW-1:0] addr_i,
  input  logic [Width-1:0] wdata_i,
  output logic [Width-1:0] rdata_o
);
endmodule : omu_sram_1rw_macro
`endif
