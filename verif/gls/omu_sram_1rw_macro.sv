// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_sram_1rw_macro: a behavioural model of the SRAM black box of the generic flow
// (rtl/sram/omu_sram_1rw_macro.sv has the same ports and an empty body), for the gate-level
// simulation only (verif/gls/). Not in rtl/omu.f, never synthesized.
//
// Behaviour: the contract of rtl/sram/README.md, as omu_sram_1rw_synth: whole-word write,
// registered read (rdata_o the cycle after a read, held until the next read, unchanged by a
// write).
//
// Initial contents: every word and the output register come from the DPI function
// omu_gls_sram_init (verif/gls/gls_sram.cpp), a hash of the test seed, the instance's
// path below the compared block (the part after u_rtl. or u_gl.) and the address. So the RTL
// side's SRAMs and the netlist's start with the same random contents, which follow the test
// seed.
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

  import "DPI-C" function longint unsigned omu_gls_sram_init(input string inst,
                                                              input int unsigned addr);

  logic [Width-1:0] mem_q [Depth];

  initial begin : init_contents
    string inst;
    inst = $sformatf("%m");
    for (int unsigned a = 0; a < Depth; a++) begin
      mem_q[a] = Width'(omu_gls_sram_init(inst, a));
    end
    rdata_o = Width'(omu_gls_sram_init(inst, Depth));  // the output register
  end

  always_ff @(posedge clk_i) begin
    if (req_i) begin
      if (we_i) begin
        mem_q[addr_i] <= wdata_i;
      end else begin
        rdata_o <= mem_q[addr_i];
      end
    end
  end

  initial begin
    if (Width > 64) $fatal(1, "omu_sram_1rw_macro model: Width %0d > 64", Width);
  end

endmodule : omu_sram_1rw_macro
