// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// sram_sp_4096x64: behavioural model of a HYPOTHETICAL single-port SRAM macro, 4096 words
// x 64 bits, with the pin names typical of foundry memory compilers. EXAMPLE: it stands for
// the Verilog model a memory compiler delivers with its .lib/.lef/.gds views; it is not in
// rtl/omu.f. It lets rtl/sram/examples/omu_sram_1rw_asic.sv be simulated and checked.
//
//   CLK   clock (rising edge)
//   CEN   chip enable, active low: no access while high (Q holds)
//   WEN   write enable, active low (with CEN low): write D to A; high: read A
//   A     address, D write data, Q read data (valid after the rising edge of a read)
// A real macro has more pins (bit-write mask, extra-margin adjust EMA*, test/BIST muxes,
// retention/power-down); tie them off as its data sheet says, in the ASIC wrapper.
// After a write, Q of this model holds (some macros show D instead: write-through); the OMU
// wrapper contract leaves rdata after a write unspecified, so either is fine.
module sram_sp_4096x64 (
  input  logic        CLK,
  input  logic        CEN,
  input  logic        WEN,
  input  logic [11:0] A,
  input  logic [63:0] D,
  output logic [63:0] Q
);

  logic [63:0] mem [4096];

  always_ff @(posedge CLK) begin
    if (!CEN) begin
      if (!WEN) begin
        mem[A] <= D;
      end else begin
        Q <= mem[A];
      end
    end
  end

endmodule : sram_sp_4096x64
