// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_prune_stack: the per-PE prune-address stack, a LIFO of free row pointers.
//
// A prune frees a row (push); an expansion takes the most recently freed row (pop). The
// elements live in one single-port omu_sram_1rw; the top of the stack is also kept outside
// the SRAM so that a pop can be served every cycle with no read latency.
//
// Ports (all sampled at the rising edge of clk_i; no handshake, the user checks the flags)
//   clk_i, rst_ni  clock, asynchronous active-low reset (the stack resets empty)
//   clear_i        synchronous clear: empty the stack at the next edge. push_i and pop_i
//                  are ignored in a clear cycle.
//   push_i         push push_data_i. Allowed when !full_o, or when full_o together with
//                  pop_i. A push on full without pop is an overflow: OMU_ASSERT fires and
//                  the push is ignored.
//   push_data_i    the value pushed
//   pop_i          remove top_o (the value seen in this same cycle). Allowed when !empty_o.
//                  A pop on empty (with or without push_i) is an underflow: OMU_ASSERT
//                  fires and the whole operation (push included) is ignored.
//                  push_i & pop_i: top_o is taken and push_data_i becomes the new top; the
//                  count is unchanged.
//   top_o          top of stack, valid whenever !empty_o. Combinational from state only
//                  (never from push_i/pop_i/push_data_i): after a pop at edge t the next
//                  element is on top_o right after edge t, so pops may be back to back.
//   empty_o, full_o, count_o   count_o == 0, count_o == Depth, number of elements
//
// Theory of operation (c = count_q, elements e[0] .. e[c-1], e[c-1] the top)
//   e[0] .. e[c-2] are in SRAM[0] .. SRAM[c-2]. The top e[c-1] is in top_q, except in the
//   cycle right after a pop, when it is the SRAM read data (top_in_sram_q); in that cycle
//   the read data is copied into top_q, so rdata is never needed after that cycle.
//   top_saved_q says the top is also stored in SRAM[c-1] already (it came from there).
//     pop  (c >= 2):  read SRAM[c-2]; next cycle the top is the read data.
//     pop  (c == 1):  nothing to read.
//     push (c >= 1):  if !top_saved_q, write top_q to SRAM[c-1]; top_q <= push_data_i.
//     push + pop:     top_q <= push_data_i, no SRAM access.
//   A read happens only in pop cycles and a write only in push cycles, so the single port
//   never sees both in one cycle. The SRAM holds at most Depth-1 elements; it is sized
//   max(Depth, 2) so that macros see the usual power-of-two depth.
`include "omu_assert.svh"

module omu_prune_stack #(
  parameter int unsigned Depth = 4096,
  parameter int unsigned Width = 12,
  localparam int unsigned CountW = $clog2(Depth + 1)
) (
  input  logic              clk_i,
  input  logic              rst_ni,
  input  logic              clear_i,
  input  logic              push_i,
  input  logic [Width-1:0]  push_data_i,
  input  logic              pop_i,
  output logic [Width-1:0]  top_o,
  output logic              empty_o,
  output logic              full_o,
  output logic [CountW-1:0] count_o
);

  localparam int unsigned SramDepth = (Depth > 2) ? Depth : 2;
  localparam int unsigned AddrW     = $clog2(SramDepth);
  localparam logic [CountW-1:0] FullCount = CountW'(Depth);

  logic [CountW-1:0] count_d, count_q;
  logic [Width-1:0]  top_d, top_q;
  logic              top_in_sram_d, top_in_sram_q;
  logic              top_saved_d, top_saved_q;

  logic              sram_req, sram_we;
  logic [AddrW-1:0]  sram_addr;
  logic [Width-1:0]  sram_rdata;

  logic underflow, overflow, do_push, do_pop;

  assign empty_o = (count_q == '0);
  assign full_o  = (count_q == FullCount);
  assign count_o = count_q;
  assign top_o   = top_in_sram_q ? sram_rdata : top_q;

  assign underflow = pop_i && empty_o;
  assign overflow  = push_i && !pop_i && full_o;
  assign do_pop    = !clear_i && pop_i && !underflow;
  assign do_push   = !clear_i && push_i && !underflow && !overflow;

  always_comb begin
    count_d       = count_q;
    top_d         = top_q;
    top_in_sram_d = 1'b0;        // the read data is the top for one cycle at most
    top_saved_d   = top_saved_q;
    sram_req      = 1'b0;
    sram_we       = 1'b0;
    sram_addr     = '0;

    // Keep the top in a register: never rely on the SRAM read data holding.
    if (top_in_sram_q) begin
      top_d = sram_rdata;
    end

    if (clear_i) begin
      count_d     = '0;
      top_saved_d = 1'b0;
    end else if (do_push && do_pop) begin
      top_d       = push_data_i;
      top_saved_d = 1'b0;
    end else if (do_push) begin
      if (!empty_o && !top_saved_q) begin
        sram_req  = 1'b1;
        sram_we   = 1'b1;
        sram_addr = AddrW'(count_q - 1'b1);
      end
      top_d       = push_data_i;
      top_saved_d = 1'b0;
      count_d     = count_q + 1'b1;
    end else if (do_pop) begin
      if (32'(count_q) >= 2) begin  // 32 bits: no constant compare when Depth == 1
        sram_req      = 1'b1;
        sram_addr     = AddrW'(count_q - CountW'(2));
        top_in_sram_d = 1'b1;
        top_saved_d   = 1'b1;
      end else begin
        top_saved_d   = 1'b0;
      end
      count_d = count_q - 1'b1;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      count_q       <= '0;
      top_q         <= '0;
      top_in_sram_q <= 1'b0;
      top_saved_q   <= 1'b0;
    end else begin
      count_q       <= count_d;
      top_q         <= top_d;
      top_in_sram_q <= top_in_sram_d;
      top_saved_q   <= top_saved_d;
    end
  end

  omu_sram_1rw #(
    .Depth(SramDepth),
    .Width(Width)
  ) u_sram (
    .clk_i,
    .rst_ni,
    .req_i  (sram_req),
    .we_i   (sram_we),
    .addr_i (sram_addr),
    .wdata_i(top_q),
    .rdata_o(sram_rdata)
  );

  // -------------------------------------------------------------------------------------------
  // Assertions
  // -------------------------------------------------------------------------------------------
  `OMU_ASSERT_INIT(DepthAtLeastOne_A, Depth >= 1)
  `OMU_ASSERT_INIT(WidthAtLeastOne_A, Width >= 1)

  // Usage errors (the RTL ignores the operation, so the state is not corrupted).
  `OMU_ASSERT(NoUnderflow_A, !(!clear_i && underflow))
  `OMU_ASSERT(NoOverflow_A, !(!clear_i && overflow))
  // Internal consistency.
  `OMU_ASSERT(CountInRange_A, count_q <= FullCount)
  `OMU_ASSERT(TopInSramNotEmpty_A, top_in_sram_q |-> (count_q != '0))
  // A top read from SRAM[c-1] is stored there: a push need not write it back.
  `OMU_ASSERT(TopInSramIsSaved_A, top_in_sram_q |-> top_saved_q)
  // Elements 0..Depth-2 at most are ever stored in the SRAM.
  `OMU_ASSERT(SramAccessInRange_A, sram_req |-> (32'(sram_addr) + 2 <= Depth))
  // The top holds while nothing happens.
  `OMU_ASSERT(TopStable_A, !empty_o && !push_i && !pop_i && !clear_i |=> $stable(top_o))

endmodule : omu_prune_stack
