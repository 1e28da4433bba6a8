// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_prune_stack_formal: formal testbench of rtl/pe/omu_prune_stack.sv, with the
// behavioural SRAM model (rtl/sram/omu_sram_1rw_synth.sv) behind it (docs/formal.md).
//
// Every input is free: clear_i, push_i, push_data_i and pop_i take any value in any cycle
// (overflowing pushes and underflowing pops included), rst_ni any value after the reset of
// step 0. A shadow stack (f_stack, f_count) follows the documented behaviour of the ports:
//   clear_i          empties the stack; push_i and pop_i are ignored
//   pop_i on empty   underflow: the whole operation (push included) is ignored
//   push_i on full   overflow, without pop_i: ignored
//   push_i & pop_i   the top is replaced by push_data_i
// and the DUT must agree with it in every cycle: count, flags, and top_o whenever the stack
// is not empty. The RTL's own assertions are restated ("RTL X_A") on the taps below.
//
// Taps: omu_prune_stack_formal.tcl connects the tap_* wires to the DUT's registers, its
// SRAM port and the SRAM model's words after flattening (Yosys 0.23 has no hierarchical
// references and no bind), so the RTL stays free of formal-only code.
`ifndef OMU_FORMAL_STACK_DEPTH
`define OMU_FORMAL_STACK_DEPTH 4
`endif

module omu_prune_stack_formal #(
  parameter int unsigned Depth = `OMU_FORMAL_STACK_DEPTH,
  parameter int unsigned Width = 3,
  localparam int unsigned CountW = $clog2(Depth + 1),
  localparam int unsigned SramDepth = (Depth > 2) ? Depth : 2,
  localparam int unsigned AddrW = $clog2(SramDepth)
) (
  input logic             clk_i,
  input logic             rst_ni,
  input logic             clear_i,
  input logic             push_i,
  input logic [Width-1:0] push_data_i,
  input logic             pop_i
);

  localparam logic [CountW-1:0] FullCount = CountW'(Depth);

  logic [Width-1:0]  top;
  logic              empty, full;
  logic [CountW-1:0] count;

  omu_prune_stack #(
    .Depth(Depth),
    .Width(Width)
  ) u_dut (
    .clk_i,
    .rst_ni,
    .clear_i,
    .push_i,
    .push_data_i,
    .pop_i,
    .top_o  (top),
    .empty_o(empty),
    .full_o (full),
    .count_o(count)
  );

  // Taps (driven by the Yosys script).
  (* keep *) logic [Width-1:0]           tap_top_q;
  (* keep *) logic                       tap_top_in_sram_q;
  (* keep *) logic                       tap_top_saved_q;
  (* keep *) logic                       tap_sram_req;
  (* keep *) logic                       tap_sram_we;
  (* keep *) logic [AddrW-1:0]           tap_sram_addr;
  (* keep *) logic [SramDepth*Width-1:0] tap_mem_q;  // SRAM word i at [i*Width +: Width]

  // -------------------------------------------------------------------------------------------
  // Environment: reset in step 0, anything afterwards
  // -------------------------------------------------------------------------------------------
  logic f_past_valid;
  initial f_past_valid = 1'b0;
  always_ff @(posedge clk_i) f_past_valid <= 1'b1;

  always_comb begin
    if (!f_past_valid) assume (!rst_ni);
  end

  // -------------------------------------------------------------------------------------------
  // Shadow stack: element i at f_stack[i*Width +: Width], f_count elements
  // -------------------------------------------------------------------------------------------
  logic [Depth*Width-1:0] f_stack;
  logic [CountW-1:0]      f_count;
  logic f_underflow, f_overflow;

  assign f_underflow = pop_i && (f_count == '0);
  assign f_overflow  = push_i && !pop_i && (f_count == FullCount);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_count <= '0;
    end else if (clear_i) begin
      f_count <= '0;
    end else if (!f_underflow && !f_overflow) begin
      if (push_i && !pop_i) f_count <= f_count + 1'b1;
      if (pop_i && !push_i) f_count <= f_count - 1'b1;
    end
  end

  // Elements are not reset (the count is); a push writes e[c], a push with a pop e[c-1].
  always_ff @(posedge clk_i) begin
    for (int unsigned i = 0; i < Depth; i++) begin
      if (!clear_i && !f_underflow && !f_overflow && push_i &&
          (pop_i ? (f_count == CountW'(i + 1)) : (f_count == CountW'(i)))) begin
        f_stack[i*Width +: Width] <= push_data_i;
      end
    end
  end

  // The shadow's top, f_stack[f_count-1], as a mux (narrow terms for the solver)
  logic [Width-1:0] f_top;
  always_comb begin
    f_top = '0;
    for (int unsigned i = 0; i < Depth; i++) begin
      if (f_count == CountW'(i + 1)) f_top = f_stack[i*Width +: Width];
    end
  end

  // -------------------------------------------------------------------------------------------
  // Properties on the current state
  // -------------------------------------------------------------------------------------------
  always_comb begin
    if (rst_ni) begin
      Count_A: assert (count == f_count);
      EmptyFlag_A: assert (empty == (f_count == '0));
      FullFlag_A: assert (full == (f_count == FullCount));
      Top_A: assert (empty || top == f_top);
      // RTL CountInRange_A, TopInSramNotEmpty_A, TopInSramIsSaved_A, SramAccessInRange_A
      CountInRange_A: assert (count <= FullCount);
      TopInSramNotEmpty_A: assert (!tap_top_in_sram_q || count != '0);
      TopInSramIsSaved_A: assert (!tap_top_in_sram_q || tap_top_saved_q);
      SramAccessInRange_A: assert (!tap_sram_req || (32'(tap_sram_addr) + 2 <= Depth));
      // The SRAM is written only by a push and read only by a pop (one port, one access).
      SramWriteOnPush_A: assert (!(tap_sram_req && tap_sram_we) || (push_i && !pop_i && !clear_i));
      SramReadOnPop_A: assert (!(tap_sram_req && !tap_sram_we) || (pop_i && !push_i && !clear_i));
      // Inductive strengthening: where each element lives (theory of operation in the RTL).
      //   e[0] .. e[c-2] in SRAM[0] .. SRAM[c-2]; e[c-1] in top_q, or in the read data in
      //   the cycle after a pop, and also in SRAM[c-1] when top_saved_q.
      TopReg_A: assert (empty || tap_top_in_sram_q || tap_top_q == f_top);
      TopSavedInRange_A: assert (!tap_top_saved_q || (!empty && !full));
    end
    if (!rst_ni) begin
      ResetEmpty_A: assert (count == '0 && empty && !full);
    end
  end

  // SRAM[i] holds e[i] for every element below the top, and for the top too when
  // top_saved_q (which needs c <= Depth - 1): only words 0 .. Depth-2 are ever used.
  // One bit per word, one labelled assertion each over all words.
  logic [SramDepth-1:0] f_stored_ok, f_saved_ok;
  always_comb begin
    f_stored_ok = '1;
    f_saved_ok  = '1;
    for (int unsigned i = 0; i + 1 < Depth; i++) begin
      if (f_count >= CountW'(i + 2)) begin
        f_stored_ok[i] = (tap_mem_q[i*Width +: Width] == f_stack[i*Width +: Width]);
      end
      if (tap_top_saved_q && f_count == CountW'(i + 1)) begin
        f_saved_ok[i] = (tap_mem_q[i*Width +: Width] == f_stack[i*Width +: Width]);
      end
    end
  end

  always_comb begin
    if (rst_ni) begin
      Stored_A: assert (&f_stored_ok);
      Saved_A: assert (&f_saved_ok);
    end
  end

  // -------------------------------------------------------------------------------------------
  // Properties on transitions
  // -------------------------------------------------------------------------------------------
  always @(posedge clk_i) begin
    if (f_past_valid && $past(rst_ni) && rst_ni) begin
      // RTL TopStable_A
      if ($past(!empty && !push_i && !pop_i && !clear_i)) begin
        TopStable_A: assert ($stable(top));
      end
      // The SRAM read data is used only in the cycle right after its read: the stack does
      // not rely on rdata holding (a macro may change it after a write).
      if (tap_top_in_sram_q) begin
        RdataFresh_A: assert ($past(tap_sram_req && !tap_sram_we));
      end
    end
  end

  // -------------------------------------------------------------------------------------------
  // Cover
  // -------------------------------------------------------------------------------------------
  always_comb begin
    if (rst_ni) begin
      Full_C: cover (full);
      PushPopOnFull_C: cover (full && push_i && pop_i && !clear_i);
      ClearWhileFull_C: cover (full && clear_i);
      Underflow_C: cover (empty && pop_i && !clear_i);
      Overflow_C: cover (full && push_i && !pop_i && !clear_i);
    end
  end

  // With Depth = 1 the SRAM is never used.
  if (Depth > 1) begin : gen_cover_sram
    always_comb begin
      if (rst_ni) begin
        // back-to-back pops: a pop while the top is the SRAM read data
        PopFromSramData_C: cover (tap_top_in_sram_q && pop_i && !push_i && !clear_i);
        // a push right after a pop: the top came from SRAM[c-1], no write back needed
        PushAfterPop_C: cover (tap_top_saved_q && push_i && !pop_i && !clear_i && !full);
      end
    end
  end

endmodule : omu_prune_stack_formal
