// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_sram_1rw: single-port synchronous SRAM, the one memory wrapper of OMU.
//
// Every memory of the design (node-word banks, prune stacks, deep queues) is an instance of
// this wrapper. Technology flows replace the model behind it, never the wrapper:
//   - default:            omu_sram_1rw_synth (behavioural; Yosys infers $mem, FPGA tools
//                         infer block RAM)
//   - `OMU_SRAM_BLACKBOX: no model; the wrapper instantiates the empty module
//                         omu_sram_1rw_macro, so generic synthesis keeps each memory as one
//                         macro cell instead of Depth*Width flip-flops (see docs/synthesis.md)
//
// Ports (one access per cycle):
//   req_i  access this cycle          we_i    1 = write, 0 = read
//   addr_i row address                wdata_i write data
//   rdata_o read data, valid the cycle after a read (registered read). It holds its value
//           until the next read; after a write it is not specified (macros differ), so a
//           user must not rely on it.
// The array has no reset.
`include "omu_assert.svh"

module omu_sram_1rw #(
  parameter int unsigned Depth = 1024,
  parameter int unsigned Width = 64,
  localparam int unsigned AddrW = (Depth > 1) ? $clog2(Depth) : 1
) (
  input  logic             clk_i,
  input  logic             rst_ni,   // used by assertions only
  input  logic             req_i,
  input  logic             we_i,
  input  logic [AddrW-1:0] addr_i,
  input  logic [Width-1:0] wdata_i,
  output logic [Width-1:0] rdata_o
);

`ifdef OMU_SRAM_BLACKBOX
  omu_sram_1rw_macro #(
    .Depth(Depth),
    .Width(Width)
  ) u_macro (
    .clk_i,
    .req_i,
    .we_i,
    .addr_i,
    .wdata_i,
    .rdata_o
  );
`else
  omu_sram_1rw_synth #(
    .Depth(Depth),
    .Width(Width)
  ) u_model (
    .clk_i,
    .req_i,
    .we_i,
    .addr_i,
    .wdata_i,
    .rdata_o
  );
`endif

  `OMU_ASSERT_INIT(DepthPositive_A, Depth >= 2)
  `OMU_ASSERT(AddrInRange_A, req_i |-> (32'(addr_i) < Depth))

endmodule : omu_sram_1rw
