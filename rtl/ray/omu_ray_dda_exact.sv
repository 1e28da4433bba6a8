// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_ray_dda_exact: the voxel walker of OctoMap's computeRayKeys, bit-exact, one voxel per
// cycle (docs/ray_exact.md; the model is omu::exact::ray_keys in harness/src/model/ray_exact.cpp).
// It takes one prepared ray at a time (the set-up's results) and emits its voxel keys: the
// origin voxel, one 6-connected step per cycle, then the end voxel as a hit (unless hit_i is
// low). Not yet part of rtl/omu.f: the set-up that feeds it is still to be written.
//
// tMax is kept per axis as an IEEE double in its order form (ord(x) = x | 2^63 for x >= 0,
// ~x for x < 0, so unsigned compares order doubles). Every cycle:
//   - if the current key is the end key: done (emit the hit if hit);
//   - else, except for the origin voxel, if min(tMax) > length: done (OctoMap's guard);
//   - else, if MaxKeys misses were emitted: done, over the KeyRay limit (over_limit_o);
//   - else emit the current key as a miss and step the axis OctoMap picks:
//     if (t0 < t1) { t0 < t2 ? 0 : 2 } else { t1 < t2 ? 1 : 2 }, key += step,
//     tMax += tDelta with OctoMap's double rounding:
//       first step of the axis: t1 from the set-up (fl(t0 + tDelta), computed there);
//       integer path (fast): tDelta aligned to tMax's binade as (q, round, sticky):
//         S0 = T + q, S1 = T + q + 1 (T = tMax's 53-bit significand); no carry out:
//         S1 if round & (sticky | S0[0]) else S0 (round half to even); carry out: the same at
//         2u, (S1 if S0[0] & (round | sticky | S0[1]) else S0) >> 1, exponent + 1 and
//         (q, round, sticky) shifted right one bit;
//       otherwise: the general double adder outside the walker (slow_*), a stall.
// The three adds are computed for all axes in parallel with the compares; the step selects.
//
// Ports
//   ray_valid_i / ray_ready_o   prepared ray in (valid/ready; the ray_* inputs hold while
//                               ray_valid_i & !ray_ready_o). ray_ready_o depends on
//                               vox_ready_i (a finishing ray frees the walker in that cycle).
//   ray_t0_i, ray_t1_i          ord(tMax) at the origin and after the axis's first step, axis i
//                               at [64*i +: 64]; an axis that never steps: ord(DBL_MAX) in t0
//   ray_q_i, ray_round_i,       tDelta aligned to t1's binade, valid where ray_fast_i
//   ray_sticky_i, ray_fast_i
//   ray_delta_i                 tDelta (double), for the general adder
//   ray_len_i                   ord((double)length)
//   slow_req_o / slow_ack_i     general double add of slow_t_o + slow_delta_o (double bits):
//                               slow_req_o holds until slow_ack_i, which returns the sum
//                               (slow_sum_i) and tDelta aligned to its binade (slow_fast_i
//                               low: the next step of that axis is slow again). The walker
//                               stalls meanwhile.
//   vox_valid_o / vox_ready_i   voxel out (valid/ready); vox_valid_o, vox_key_o, vox_hit_o are
//                               registers and hold while vox_valid_o & !vox_ready_i.
//   over_limit_o                1-cycle pulse: a ray stopped at MaxKeys keys (no hit)
//   idle_o                      no ray in the walker and no voxel in the output register
`include "omu_assert.svh"

module omu_ray_dda_exact #(
  parameter int unsigned MaxKeys = 99998,  // OctoMap's KeyRay: the longest ray it returns
  localparam int unsigned CntW   = $clog2(MaxKeys + 1)
) (
  input  logic            clk_i,
  input  logic            rst_ni,

  input  logic            ray_valid_i,
  output logic            ray_ready_o,
  input  omu_pkg::key_t   ray_origin_key_i,
  input  omu_pkg::key_t   ray_end_key_i,
  input  logic [3*64-1:0] ray_t0_i,
  input  logic [3*64-1:0] ray_t1_i,
  input  logic [3*53-1:0] ray_q_i,
  input  logic [2:0]      ray_round_i,
  input  logic [2:0]      ray_sticky_i,
  input  logic [2:0]      ray_fast_i,
  input  logic [3*64-1:0] ray_delta_i,
  input  logic [63:0]     ray_len_i,
  input  logic [2:0]      ray_step_i,       // axis i steps
  input  logic [2:0]      ray_neg_i,        // axis i steps -1 (else +1)
  input  logic            ray_hit_i,        // emit the end key as a hit

  output logic            slow_req_o,
  output logic [63:0]     slow_t_o,
  output logic [63:0]     slow_delta_o,
  input  logic            slow_ack_i,
  input  logic [63:0]     slow_sum_i,
  input  logic [52:0]     slow_q_i,
  input  logic            slow_round_i,
  input  logic            slow_sticky_i,
  input  logic            slow_fast_i,

  output logic            vox_valid_o,
  input  logic            vox_ready_i,
  output omu_pkg::key_t   vox_key_o,
  output logic            vox_hit_o,

  output logic            over_limit_o,
  output logic            idle_o
);

  // Walker state
  logic            active_d, active_q;
  logic            origin_d, origin_q;      // the current key is the origin voxel
  logic            wait_d, wait_q;          // a general add is outstanding
  logic [1:0]      wax_d, wax_q;            // its axis
  logic [47:0]     cur_d, cur_q;            // {z, y, x}
  logic [47:0]     end_d, end_q;
  logic [3*64-1:0] t_d, t_q;                // ord(tMax)
  logic [3*64-1:0] t1_d, t1_q;
  logic [3*53-1:0] q_d, q_q;
  logic [2:0]      rnd_d, rnd_q, stk_d, stk_q, fast_d, fast_q, first_d, first_q;
  logic [3*64-1:0] delta_d, delta_q;
  logic [63:0]     len_d, len_q;
  logic [2:0]      neg_d, neg_q, step_d, step_q;
  logic            hit_d, hit_q;
  logic [CntW-1:0] cnt_d, cnt_q;            // misses emitted
  // Output register
  logic            ov_d, ov_q;
  logic [47:0]     ok_d, ok_q;
  logic            oh_d, oh_q;
  logic            ol_d, ol_q;

  // -------------------------------------------------------------------------------------------
  // Per axis, every cycle: the integer step of tMax (used only if the axis is selected)
  // -------------------------------------------------------------------------------------------
  logic [3*64-1:0] ft;                      // ord(fl(tMax + tDelta)) on the integer path
  logic [3*53-1:0] fq;
  logic [2:0]      frnd, fstk;

  for (genvar i = 0; i < 3; i++) begin : gen_axis
    logic [52:0] sig;                       // T: 1.f
    logic [10:0] ex, ex1;
    logic [52:0] qa;
    logic [53:0] s0, s1;
    logic        carry, up_nc, up_c, bump;
    logic [51:0] frac;

    assign sig   = {1'b1, t_q[64*i +: 52]};
    assign ex    = t_q[64*i + 52 +: 11];
    assign ex1   = ex + 11'd1;
    assign qa    = q_q[53*i +: 53];
    assign s0    = {1'b0, sig} + {1'b0, qa};
    assign s1    = {1'b0, sig} + {1'b0, qa} + 54'd1;
    assign carry = s0[53];
    assign up_nc = rnd_q[i] && (stk_q[i] || s0[0]);
    assign up_c  = s0[0] && (rnd_q[i] || stk_q[i] || s0[1]);
    // the result is in the next binade: a carry out, or rounded up to 2^53 (S1 = 2^53)
    assign bump  = carry || (up_nc && s1[53]);
    assign frac  = carry ? (up_c ? s1[52:1] : s0[52:1]) : (up_nc ? s1[51:0] : s0[51:0]);

    assign ft[64*i +: 64] = {1'b1, bump ? ex1 : ex, frac};
    assign fq[53*i +: 53] = bump ? {1'b0, qa[52:1]} : qa;
    assign frnd[i]        = bump ? qa[0] : rnd_q[i];
    assign fstk[i]        = bump ? (rnd_q[i] || stk_q[i]) : stk_q[i];
  end : gen_axis

  // -------------------------------------------------------------------------------------------
  // Selection, guard, end
  // -------------------------------------------------------------------------------------------
  logic [63:0] t0, t1, t2;
  logic [11:0] tsel_top;                    // sign and exponent of the selected tMax
  logic        c01, c02, c12;
  logic [1:0]  sel;
  logic [2:0]  over_len;
  logic        adv, at_end, beyond, full, finish, stop_limit, step_now;
  logic [15:0] cur_axis, cur_next;

  assign t0 = t_q[0 +: 64];
  assign t1 = t_q[64 +: 64];
  assign t2 = t_q[128 +: 64];
  assign c01 = t0 < t1;
  assign c02 = t0 < t2;
  assign c12 = t1 < t2;
  assign over_len = {t2 > len_q, t1 > len_q, t0 > len_q};

  always_comb begin
    // OctoMap: if (tMax[0] < tMax[1]) { tMax[0] < tMax[2] ? 0 : 2 } else { tMax[1] < tMax[2] ? 1 : 2 }
    if (c01) begin
      sel = c02 ? 2'd0 : 2'd2;
    end else begin
      sel = c12 ? 2'd1 : 2'd2;
    end
    unique case (sel)
      2'd0:    tsel_top = t0[63:52];
      2'd1:    tsel_top = t1[63:52];
      default: tsel_top = t2[63:52];
    endcase
  end

  assign adv        = !ov_q || vox_ready_i;   // the output register can take a voxel
  assign at_end     = (cur_q == end_q);
  assign beyond     = !origin_q && over_len[sel];   // min(tMax) > length
  assign full       = cnt_q == CntW'(MaxKeys);
  assign finish     = active_q && !wait_q && adv && (at_end || beyond || full);
  assign stop_limit = finish && !at_end && !beyond;
  assign step_now   = active_q && !wait_q && adv && !finish;
  assign ray_ready_o = !active_q || finish;

  always_comb begin
    unique case (sel)
      2'd0:    cur_axis = cur_q[15:0];
      2'd1:    cur_axis = cur_q[31:16];
      default: cur_axis = cur_q[47:32];
    endcase
    cur_next = neg_q[sel] ? cur_axis - 16'd1 : cur_axis + 16'd1;
  end

  // ord(x) <-> double bits for the general adder
  logic [63:0] wait_t_ord, slow_sum_ord;
  always_comb begin
    unique case (wax_q)
      2'd0:    wait_t_ord = t_q[0 +: 64];
      2'd1:    wait_t_ord = t_q[64 +: 64];
      default: wait_t_ord = t_q[128 +: 64];
    endcase
    slow_t_o = wait_t_ord[63] ? {1'b0, wait_t_ord[62:0]} : ~wait_t_ord;
    unique case (wax_q)
      2'd0:    slow_delta_o = delta_q[0 +: 64];
      2'd1:    slow_delta_o = delta_q[64 +: 64];
      default: slow_delta_o = delta_q[128 +: 64];
    endcase
    if (!slow_sum_i[63])                slow_sum_ord = {1'b1, slow_sum_i[62:0]};
    else if (slow_sum_i[62:0] == 63'd0) slow_sum_ord = {1'b1, 63'd0};   // -0 as +0
    else                                slow_sum_ord = ~slow_sum_i;
  end
  assign slow_req_o = wait_q;

  always_comb begin
    active_d = active_q;
    origin_d = origin_q;
    wait_d   = wait_q;
    wax_d    = wax_q;
    cur_d    = cur_q;
    end_d    = end_q;
    t_d      = t_q;
    t1_d     = t1_q;
    q_d      = q_q;
    rnd_d    = rnd_q;
    stk_d    = stk_q;
    fast_d   = fast_q;
    first_d  = first_q;
    delta_d  = delta_q;
    len_d    = len_q;
    neg_d    = neg_q;
    step_d   = step_q;
    hit_d    = hit_q;
    cnt_d    = cnt_q;
    ov_d     = ov_q && !vox_ready_i;
    ok_d     = ok_q;
    oh_d     = oh_q;
    ol_d     = 1'b0;

    if (finish) begin
      active_d = 1'b0;
      ol_d     = stop_limit;
      if (hit_q && !stop_limit) begin
        ov_d = 1'b1;
        ok_d = end_q;
        oh_d = 1'b1;
      end
    end else if (step_now) begin
      // Emit the current voxel as a miss and step the axis that crosses next.
      ov_d     = 1'b1;
      ok_d     = cur_q;
      oh_d     = 1'b0;
      origin_d = 1'b0;
      cnt_d    = cnt_q + CntW'(1);
      cur_d[16*sel +: 16] = cur_next;
      if (first_q[sel]) begin
        first_d[sel]     = 1'b0;
        t_d[64*sel +: 64] = t1_q[64*sel +: 64];
      end else if (fast_q[sel]) begin
        t_d[64*sel +: 64] = ft[64*sel +: 64];
        q_d[53*sel +: 53] = fq[53*sel +: 53];
        rnd_d[sel]        = frnd[sel];
        stk_d[sel]        = fstk[sel];
      end else begin
        wait_d = 1'b1;
        wax_d  = sel;
      end
    end

    if (wait_q && slow_ack_i) begin
      wait_d              = 1'b0;
      t_d[64*wax_q +: 64] = slow_sum_ord;
      q_d[53*wax_q +: 53] = slow_q_i;
      rnd_d[wax_q]        = slow_round_i;
      stk_d[wax_q]        = slow_sticky_i;
      fast_d[wax_q]       = slow_fast_i;
    end

    if (ray_valid_i && ray_ready_o) begin
      active_d = 1'b1;
      origin_d = 1'b1;
      wait_d   = 1'b0;
      cur_d    = ray_origin_key_i;
      end_d    = ray_end_key_i;
      t_d      = ray_t0_i;
      t1_d     = ray_t1_i;
      q_d      = ray_q_i;
      rnd_d    = ray_round_i;
      stk_d    = ray_sticky_i;
      fast_d   = ray_fast_i;
      first_d  = ray_step_i;
      delta_d  = ray_delta_i;
      len_d    = ray_len_i;
      neg_d    = ray_neg_i;
      step_d   = ray_step_i;
      hit_d    = ray_hit_i;
      cnt_d    = '0;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      active_q <= 1'b0;
      wait_q   <= 1'b0;
      ov_q     <= 1'b0;
      ol_q     <= 1'b0;
    end else begin
      active_q <= active_d;
      wait_q   <= wait_d;
      ov_q     <= ov_d;
      ol_q     <= ol_d;
    end
  end

  // Datapath registers: meaningful only while active_q / ov_q, no reset.
  always_ff @(posedge clk_i) begin
    origin_q <= origin_d;
    wax_q    <= wax_d;
    cur_q    <= cur_d;
    end_q    <= end_d;
    t_q      <= t_d;
    t1_q     <= t1_d;
    q_q      <= q_d;
    rnd_q    <= rnd_d;
    stk_q    <= stk_d;
    fast_q   <= fast_d;
    first_q  <= first_d;
    delta_q  <= delta_d;
    len_q    <= len_d;
    neg_q    <= neg_d;
    step_q   <= step_d;
    hit_q    <= hit_d;
    cnt_q    <= cnt_d;
    ok_q     <= ok_d;
    oh_q     <= oh_d;
  end

  assign vox_valid_o  = ov_q;
  assign vox_key_o    = ok_q;
  assign vox_hit_o    = oh_q;
  assign over_limit_o = ol_q;
  assign idle_o       = !active_q && !ov_q;

  // -------------------------------------------------------------------------------------------
  // Assertions
  // -------------------------------------------------------------------------------------------
  // The output holds while stalled.
  `OMU_ASSERT(VoxHold_A, vox_valid_o && !vox_ready_i |=> vox_valid_o && $stable(vox_key_o) && $stable(vox_hit_o))
  // The prepared ray holds while stalled.
  `OMU_ASSERT(RayHold_A, ray_valid_i && !ray_ready_o |=> ray_valid_i && $stable(ray_t0_i) && $stable(ray_origin_key_i))
  // The integer path only ever steps a positive, finite tMax (no overflow into Inf).
  `OMU_ASSERT(FastFinite_A, step_now && !first_q[sel] && fast_q[sel] |-> tsel_top[11] && tsel_top[10:0] < 11'h7fe)
  // An axis that never steps is never selected (its tMax is DBL_MAX, above every other).
  `OMU_ASSERT(StepAxis_A, step_now |-> step_q[sel])
  // No new ray while a general add is outstanding.
  `OMU_ASSERT(NoLoadWhileWait_A, wait_q |-> !ray_ready_o)

endmodule : omu_ray_dda_exact
