// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fifo_formal: formal testbench of rtl/prim/omu_fifo.sv (yosys-smtbmc, docs/formal.md).
//
// Every input of this module is free: the solver drives clr_i, in_valid_i, in_data_i and
// out_ready_i with any value in any cycle, and rst_ni with any value after the reset of step
// 0. The source is not held to InHold_A (the FIFO must be correct for any source), so the
// properties below hold for every input sequence.
//
// What is checked (each assert names the rule; "RTL X_A" marks a restated RTL assertion)
//   - the RTL's own assertions on the FIFO state (through the taps below)
//   - flags: full_o/empty_o/in_ready_o/out_valid_o agree with count_o
//   - count: next count = 0 after clr_i or reset, else count + push - pop
//   - data order, with a tracked word: the push whose sequence number equals the anyconst
//     f_tag is followed; its data and the number of words in front of it are recorded; it
//     must reach the head after exactly those words left, with its data unchanged
//   - out_data_o and out_valid_o hold while the sink stalls
//
// Taps: the Yosys script (omu_fifo_formal.ys) connects the tap_* wires to the DUT's
// internal registers after flattening (Yosys 0.23 has no hierarchical references and no
// bind), so the RTL stays free of formal-only code.
`ifndef OMU_FORMAL_FIFO_DEPTH
`define OMU_FORMAL_FIFO_DEPTH 4
`endif

module omu_fifo_formal #(
  parameter int unsigned Depth = `OMU_FORMAL_FIFO_DEPTH,
  parameter int unsigned Width = 4,
  localparam int unsigned CountW = $clog2(Depth + 1),
  localparam int unsigned PtrW = (Depth > 1) ? $clog2(Depth) : 1,
  localparam int unsigned SeqW = 5
) (
  input logic             clk_i,
  input logic             rst_ni,
  input logic             clr_i,
  input logic             in_valid_i,
  input logic [Width-1:0] in_data_i,
  input logic             out_ready_i
);

  localparam logic [CountW-1:0] FullCount = CountW'(Depth);

  logic              in_ready, out_valid, full, empty;
  logic [Width-1:0]  out_data;
  logic [CountW-1:0] count;

  omu_fifo #(
    .Depth(Depth),
    .Width(Width)
  ) u_dut (
    .clk_i,
    .rst_ni,
    .clr_i,
    .in_valid_i,
    .in_ready_o (in_ready),
    .in_data_i,
    .out_valid_o(out_valid),
    .out_ready_i,
    .out_data_o (out_data),
    .count_o    (count),
    .full_o     (full),
    .empty_o    (empty)
  );

  // Taps on the DUT's registers (driven by the Yosys script).
  (* keep *) logic [PtrW-1:0]        tap_wptr_q;
  (* keep *) logic [PtrW-1:0]        tap_rptr_q;
  (* keep *) logic [Depth*Width-1:0] tap_mem_q;

  // -------------------------------------------------------------------------------------------
  // Environment: reset in step 0, anything afterwards
  // -------------------------------------------------------------------------------------------
  logic f_past_valid;
  initial f_past_valid = 1'b0;
  always_ff @(posedge clk_i) f_past_valid <= 1'b1;

  always_comb begin
    if (!f_past_valid) assume (!rst_ni);
  end

  logic push, pop;
  assign push = in_valid_i && in_ready;
  assign pop  = out_valid && out_ready_i;

  // -------------------------------------------------------------------------------------------
  // Tracked word
  // -------------------------------------------------------------------------------------------
  (* anyconst *) logic [SeqW-1:0] f_tag;
  // f_seq saturates: with f_tag all-ones every later push is tracked anew, equally valid.
  logic [SeqW-1:0]   f_seq;       // accepted pushes so far
  logic              f_tracking;  // the tagged word is in the FIFO
  logic [CountW-1:0] f_ahead;     // words in front of it
  logic [Width-1:0]  f_data;      // its data
  logic              f_take;      // the tagged push is accepted now

  assign f_take = push && !clr_i && (f_seq == f_tag);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_seq      <= '0;
      f_tracking <= 1'b0;
      f_ahead    <= '0;
      f_data     <= '0;
    end else begin
      if (push && !clr_i && f_seq != '1) f_seq <= f_seq + 1'b1;
      if (clr_i) begin
        f_tracking <= 1'b0;
      end else if (f_take) begin
        f_tracking <= 1'b1;
        f_data     <= in_data_i;
        f_ahead    <= count - CountW'(pop);  // a word popped now was in front of it
      end else if (f_tracking && pop) begin
        if (f_ahead == '0) f_tracking <= 1'b0;  // the tracked word leaves
        else f_ahead <= f_ahead - 1'b1;
      end
    end
  end

  // Narrow arithmetic (no 32-bit modulo or multiply) keeps the solver's terms small.
  // Pointer distance wptr - rptr (mod Depth), and the slot of the tracked word,
  // rptr + ahead (mod Depth).
  logic [PtrW:0] f_dist, f_slot_sum;
  logic [PtrW-1:0] f_slot;
  assign f_dist     = (tap_wptr_q >= tap_rptr_q) ? {1'b0, tap_wptr_q} - {1'b0, tap_rptr_q}
                                                 : {1'b0, tap_wptr_q} + (PtrW+1)'(Depth) -
                                                   {1'b0, tap_rptr_q};
  assign f_slot_sum = {1'b0, tap_rptr_q} + (PtrW+1)'(f_ahead);
  assign f_slot     = (f_slot_sum >= (PtrW+1)'(Depth)) ? PtrW'(f_slot_sum - (PtrW+1)'(Depth))
                                                       : PtrW'(f_slot_sum);

  logic [Width-1:0] f_slot_word;  // mem_q[f_slot]
  always_comb begin
    f_slot_word = '0;
    for (int unsigned i = 0; i < Depth; i++) begin
      if (f_slot == PtrW'(i)) f_slot_word = tap_mem_q[i*Width +: Width];
    end
  end

  // -------------------------------------------------------------------------------------------
  // Properties on the current state (every step out of reset)
  // -------------------------------------------------------------------------------------------
  always_comb begin
    if (rst_ni) begin
      // RTL CountInRange_A, PtrsInRange_A, CountMatchesPtrs_A
      CountInRange_A: assert (count <= FullCount);
      PtrsInRange_A: assert ((tap_wptr_q <= PtrW'(Depth - 1)) && (tap_rptr_q <= PtrW'(Depth - 1)));
      CountMatchesPtrs_A: assert ((count == FullCount) ? (f_dist == '0)
                                                       : (f_dist == (PtrW+1)'(count)));
      // RTL NoPushWhenFull_A, NoPopWhenEmpty_A: the handshake makes both impossible.
      NoPushWhenFull_A: assert (!(push && count == FullCount));
      NoPopWhenEmpty_A: assert (!(pop && count == '0));
      // Flags.
      FullFlag_A: assert (full == (count == FullCount));
      EmptyFlag_A: assert (empty == (count == '0));
      InReady_A: assert (in_ready == !full);
      OutValid_A: assert (out_valid == !empty);
      // Data order: the tracked word is inside, and is the head once nothing is in front.
      TrackedInside_A: assert (!f_tracking || (f_ahead < count));
      TrackedAtHead_A: assert (!(f_tracking && f_ahead == '0) ||
                               (out_valid && out_data == f_data));
      // Inductive strengthening: the tracked word is stored at rptr + ahead.
      TrackedStored_A: assert (!f_tracking || (f_slot_word == f_data));
    end
    if (!rst_ni) begin
      ResetEmpty_A: assert (count == '0 && empty && !out_valid && in_ready);
    end
  end

  // -------------------------------------------------------------------------------------------
  // Properties on transitions
  // -------------------------------------------------------------------------------------------
  always @(posedge clk_i) begin
    if (f_past_valid && $past(rst_ni) && rst_ni) begin
      if ($past(clr_i)) begin
        ClrEmpties_A: assert (count == '0);
      end else begin
        CountStep_A: assert (count == $past(count) + CountW'($past(push)) -
                                      CountW'($past(pop)));
      end
      // RTL OutHold_A: valid and data hold while the sink stalls.
      if ($past(out_valid && !out_ready_i && !clr_i)) begin
        OutHold_A: assert (out_valid && $stable(out_data));
      end
      // A word pushed into an empty FIFO is on the output after the edge (latency 1).
      if ($past(push && count == '0 && !clr_i)) begin
        FallThrough_A: assert (out_valid && out_data == $past(in_data_i));
      end
    end
  end

  // -------------------------------------------------------------------------------------------
  // Cover: the proof is not vacuous (checked with yosys-smtbmc -c)
  // -------------------------------------------------------------------------------------------
  always_comb begin
    if (rst_ni) begin
      Full_C: cover (full);
      ClrWhileFull_C: cover (full && clr_i);
      // A tracked word queued behind Depth-1 others (it filled the FIFO) moves up.
      TrackedBehindFull_C: cover (f_tracking && f_ahead == CountW'(Depth - 1) && pop);
      TrackedLeaves_C: cover (f_tracking && f_ahead == '0 && pop);
      PtrWrap_C: cover (tap_rptr_q == PtrW'(Depth - 1) && pop);
    end
  end

  // With Depth = 1 the FIFO is full whenever it can pop, so a push never meets a pop.
  if (Depth > 1) begin : gen_cover_push_pop
    always_comb begin
      if (rst_ni) begin
        PushPopSameCycle_C: cover (push && pop);
      end
    end
  end

endmodule : omu_fifo_formal
