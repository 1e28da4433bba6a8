// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_sram_1rw_synth: behavioural model behind omu_sram_1rw. Synchronous write, registered
// read, no reset on the array or the output register (so FPGA tools infer block RAM and
// generic flows infer one $mem). Replace this file, not the wrapper, to use a macro.
module omu_sram_1rw_synth #(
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

  logic [Width-1:0] mem_q [Depth];

  always_ff @(posedge clk_i) begin
    if (req_i) begin
      if (we_i) begin
        mem_q[addr_i] <= wdata_i;
      end else begin
        rdata_o <= mem_q[addr_i];
      end
    end
  end

endmodule : omu_sram_1rw_synth
