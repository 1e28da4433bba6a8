// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fifo: synchronous FIFO in flip-flops, the one queue primitive of OMU (small queues:
// request/response buffers, skid stages). Deep queues belong in omu_sram_1rw instead.
//
// Behaviour
//   - First-word fall-through: out_data_o is the oldest entry whenever out_valid_o is high;
//     a word written at edge t is visible on the output after that edge (latency 1).
//   - Depth is any value >= 1 (1 and non-powers of two included); pointers wrap explicitly.
//   - When full, a read and a write in the same cycle are NOT merged: in_ready_o = !full_o.
//     This keeps in_ready_o a function of the FIFO state only, so there is no combinational
//     path from out_ready_i to in_ready_o (nor from in_valid_i to out_valid_o); chaining
//     FIFOs never builds a long ready chain. The price is one bubble on the input side of a
//     full FIFO; pick Depth one larger if a full-rate path must also absorb a stall.
//   - clr_i is a synchronous flush with priority over both ports: a transfer that
//     handshakes in the same cycle as clr_i is dropped. Storage is not reset (only the
//     pointers and the count are), so out_data_o is undefined while empty_o is high.
//
// Ports and handshakes (a transfer is valid & ready at a rising edge of clk_i)
//   clk_i, rst_ni   clock, asynchronous active-low reset (pointers and count)
//   clr_i           synchronous flush: empties the FIFO at the next edge
//   in_valid_i      write request. The source must not wait for in_ready_o before raising
//                   it, and while in_valid_i & !in_ready_o it must hold in_valid_i and
//                   in_data_i stable (checked by InHold_A), unless InMayWithdraw is set: then
//                   it may drop a waiting request (the register file's push timeout does).
//   in_ready_o      = !full_o, registered state only (independent of every input)
//   in_data_i       write data
//   out_valid_o     = !empty_o, registered state only; never waits for out_ready_i. While
//                   out_valid_o & !out_ready_i the FIFO holds out_valid_o and out_data_o
//                   stable (checked by OutHold_A).
//   out_ready_i     read acknowledge from the sink (may depend on out_valid_o)
//   out_data_o      oldest entry (first-word fall-through)
//   count_o         number of entries, 0..Depth
//   full_o, empty_o count_o == Depth, count_o == 0
`include "omu_assert.svh"

module omu_fifo #(
  parameter int unsigned Depth = 4,
  parameter int unsigned Width = 8,
  // 1: the source may withdraw in_valid_i before in_ready_o (InHold_A is off); the FIFO's own
  // behaviour does not depend on it.
  parameter bit InMayWithdraw = 1'b0,
  // Bits of in_data_i below HoldLsb may change while a write waits (what is written is their
  // value at the transfer): the PE's request queue samples the configuration inputs with each
  // request. 0: all of in_data_i must hold. The FIFO's own behaviour does not depend on it.
  parameter int unsigned HoldLsb = 0,
  localparam int unsigned CountW = $clog2(Depth + 1)
) (
  input  logic              clk_i,
  input  logic              rst_ni,
  input  logic              clr_i,
  // write side
  input  logic              in_valid_i,
  output logic              in_ready_o,
  input  logic [Width-1:0]  in_data_i,
  // read side
  output logic              out_valid_o,
  input  logic              out_ready_i,
  output logic [Width-1:0]  out_data_o,
  // status
  output logic [CountW-1:0] count_o,
  output logic              full_o,
  output logic              empty_o
);

  localparam int unsigned PtrW = (Depth > 1) ? $clog2(Depth) : 1;
  localparam logic [PtrW-1:0] LastPtr = PtrW'(Depth - 1);
  localparam logic [CountW-1:0] FullCount = CountW'(Depth);

  // Storage: plain flops, not reset (only the control state is). Entry i is
  // mem_q[i*Width +: Width]. A flat vector on purpose: Yosys 0.23 silently drops the outer
  // dimension of `data_t [Depth-1:0]` (a typedef'd element with a packed array dimension).
  logic [Depth*Width-1:0] mem_q;
  logic [PtrW-1:0]   wptr_d, wptr_q;
  logic [PtrW-1:0]   rptr_d, rptr_q;
  logic [CountW-1:0] count_d, count_q;

  logic push, pop;

  assign full_o      = (count_q == FullCount);
  assign empty_o     = (count_q == '0);
  assign count_o     = count_q;
  assign in_ready_o  = !full_o;
  assign out_valid_o = !empty_o;

  // The head: an AND-OR select by the read pointer. (A variable part-select,
  // mem_q[rptr_q*Width +: Width], makes Yosys build a barrel shifter over the whole vector
  // with a multiplier for the index: 2.6 k LUTs for a 2 x 116 FIFO.)
  always_comb begin
    out_data_o = '0;
    for (int unsigned i = 0; i < Depth; i++) begin
      out_data_o = out_data_o | ({Width{rptr_q == PtrW'(i)}} & mem_q[i*Width +: Width]);
    end
  end

  assign push = in_valid_i & in_ready_o;
  assign pop  = out_valid_o & out_ready_i;

  always_comb begin
    wptr_d  = wptr_q;
    rptr_d  = rptr_q;
    count_d = count_q;
    if (clr_i) begin
      wptr_d  = '0;
      rptr_d  = '0;
      count_d = '0;
    end else begin
      if (push) begin
        wptr_d = (wptr_q == LastPtr) ? '0 : wptr_q + 1'b1;
      end
      if (pop) begin
        rptr_d = (rptr_q == LastPtr) ? '0 : rptr_q + 1'b1;
      end
      if (push && !pop) begin
        count_d = count_q + 1'b1;
      end else if (pop && !push) begin
        count_d = count_q - 1'b1;
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wptr_q  <= '0;
      rptr_q  <= '0;
      count_q <= '0;
    end else begin
      wptr_q  <= wptr_d;
      rptr_q  <= rptr_d;
      count_q <= count_d;
    end
  end

  // The entry at the write pointer is written on a push (not in a clr_i cycle); the others
  // hold. Written here rather than as a whole next-state vector, so a cycle-based simulator
  // does not copy the storage every cycle.
  always_ff @(posedge clk_i) begin
    for (int unsigned i = 0; i < Depth; i++) begin
      if (push && !clr_i && wptr_q == PtrW'(i)) mem_q[i*Width +: Width] <= in_data_i;
    end
  end

  // -------------------------------------------------------------------------------------------
  // Assertions
  // -------------------------------------------------------------------------------------------
  `OMU_ASSERT_INIT(DepthAtLeastOne_A, Depth >= 1)
  `OMU_ASSERT_INIT(WidthAtLeastOne_A, Width >= 1)

  // The handshake makes these impossible; they guard the internal conditions.
  `OMU_ASSERT(NoPushWhenFull_A, !(push && count_q == FullCount))
  `OMU_ASSERT(NoPopWhenEmpty_A, !(pop && count_q == '0))
  // Count consistency: within range, and equal to the pointer distance (mod Depth).
  `OMU_ASSERT(CountInRange_A, count_q <= FullCount)
  `OMU_ASSERT(CountMatchesPtrs_A,
              ((32'(wptr_q) + Depth - 32'(rptr_q)) % Depth) == (32'(count_q) % Depth))
  `OMU_ASSERT(PtrsInRange_A, (32'(wptr_q) < Depth) && (32'(rptr_q) < Depth))
  // Read side: valid and data hold while stalled.
  `OMU_ASSERT(OutHold_A, out_valid_o && !out_ready_i && !clr_i |=>
                         out_valid_o && $stable(out_data_o))
  // Write side: the source holds valid and data while stalled (protocol of the upstream),
  // unless it may withdraw a request; then valid and data still hold while valid stays high.
  `OMU_ASSERT(InHold_A, in_valid_i && !in_ready_o && !clr_i |=>
                        (in_valid_i || InMayWithdraw) &&
                        (!in_valid_i || $stable(in_data_i[Width-1:HoldLsb])))
  `OMU_ASSERT_INIT(HoldLsbRange_A, HoldLsb < Width)

endmodule : omu_fifo
