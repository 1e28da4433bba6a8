// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_pe_tracer: the simulation event log of one PE. Every cycle with event_i.valid, at the
// rising edge of clk_i (out of reset), it calls the DPI-C function omu_pe_event() of the
// harness (harness/src/sim/events.cpp) with the PE index and the event's fields. Simulation
// only: the body is empty under SYNTHESIS, so the PE itself holds no simulation code (as ibex
// keeps its instruction trace in ibex_tracer).
//
// Instantiated next to each PE in omu_core (PeId = the PE's index); a PE testbench binds one
// to omu_pe (verif/pe/omu_pe_bind.sv).
module omu_pe_tracer #(
  parameter int unsigned PeId = 0  // first-level octant of the PE, reported with each event
) (
  input  logic                clk_i,
  input  logic                rst_ni,
  input  omu_pkg::pe_event_t  event_i
);

`ifndef SYNTHESIS
  import "DPI-C" function void omu_pe_event(input int pe, input int kind, input int depth,
                                           input int row, input int value);
  always_ff @(posedge clk_i) begin
    if (rst_ni && event_i.valid) begin
      omu_pe_event(PeId, 32'(event_i.kind), 32'(event_i.depth), 32'(event_i.row),
                   32'($signed(event_i.value)));
    end
  end
`endif

endmodule : omu_pe_tracer
