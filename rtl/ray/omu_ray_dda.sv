// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_ray_dda: the voxel walker of the ray caster. It takes one prepared ray at a time and
// emits its voxel keys, one per cycle: the origin voxel, then one 6-connected step per cycle
// (OctoMap's computeRayKeys order), then the end voxel as a hit (unless hit_en is low).
//
// Exact arithmetic. With D = prod_j |d_j| (a zero axis counts as 1 and never steps), axis i's
// next border crossing is at t_i = T_i / D, t in [0, 1] along the segment. A step of axis i
// adds inc_i = prod_{j != i} |d_j| << FracW (one voxel) to T_i. Every cycle:
//   - if the current key is the end key: done (emit the hit if hit_en);
//   - else, except for the origin voxel, if the current voxel's exit T_min > D (OctoMap's
//     overshoot guard, min(tMax) > length): done (emit the hit if hit_en);
//   - else emit the current key as a miss and step the axis with the smallest T; on equal T
//     the static priority bits pri_* decide (see omu_ray_caster's TieRule).
// A finished ray frees the walker in the same cycle, so the next prepared ray's origin voxel
// follows the hit without a bubble. A ray of n misses takes n + 1 cycles (the last one emits
// the hit, or nothing for a ray truncated at max range).
//
// Ports
//   clr_i                       synchronous clear: the next edge drops the ray in the walker
//                               and the voxel in the output register
//   ray_valid_i / ray_ready_o   prepared ray in (valid/ready; the ray_* inputs hold while
//                               ray_valid_i & !ray_ready_o). ray_ready_o depends on
//                               vox_ready_i (a finishing ray frees the walker).
//   vox_valid_o / vox_ready_i   voxel out (valid/ready); vox_valid_o, vox_key_o, vox_hit_o are
//                               registers and hold while vox_valid_o & !vox_ready_i.
//   idle_o                      no ray in the walker and no voxel in the output register
`include "omu_assert.svh"

module omu_ray_dda #(
  parameter int unsigned FracW = 20,
  localparam int unsigned DeltaW = 16 + FracW,      // |d_i| in fixed point
  localparam int unsigned DW     = 3 * DeltaW,      // D
  localparam int unsigned IncW   = 2 * DeltaW + FracW,
  localparam int unsigned TW     = DW + 1           // T_i <= D + inc_i < 2^(DW+1)
) (
  input  logic            clk_i,
  input  logic            rst_ni,
  input  logic            clr_i,

  input  logic            ray_valid_i,
  output logic            ray_ready_o,
  input  omu_pkg::key_t   ray_origin_key_i,
  input  omu_pkg::key_t   ray_end_key_i,
  input  logic [3*TW-1:0] ray_t_i,          // T_i at the origin, axis i at [i*TW +: TW]
  input  logic [3*IncW-1:0] ray_inc_i,
  input  logic [DW-1:0]   ray_d_i,
  input  logic [2:0]      ray_neg_i,        // axis i steps -1 (else +1)
  input  logic [2:0]      ray_zero_i,       // axis i never steps
  input  logic [2:0]      ray_pri_i,        // {y over z, x over z, x over y} on equal T
  input  logic            ray_hit_i,        // emit the end key as a hit

  output logic            vox_valid_o,
  input  logic            vox_ready_i,
  output omu_pkg::key_t   vox_key_o,
  output logic            vox_hit_o,

  output logic            idle_o
);

  // Walker state
  logic            active_d, active_q;
  logic            first_d, first_q;
  logic [47:0]     cur_d, cur_q;            // {z, y, x}
  logic [47:0]     end_d, end_q;
  logic [3*TW-1:0] t_d, t_q;
  logic [3*IncW-1:0] inc_d, inc_q;
  logic [DW-1:0]   dd_d, dd_q;
  logic [2:0]      neg_d, neg_q, zero_d, zero_q, pri_d, pri_q;
  logic            hit_d, hit_q;
  // Output register
  logic            out_valid_d, out_valid_q;  // a voxel key is on vox_key_o
  logic [47:0]     out_key_d, out_key_q;      // the voxel key {z, y, x}
  logic            out_hit_d, out_hit_q;      // it is the end voxel of a hit ray

  logic [TW-1:0] tx, ty, tz, tsel;
  logic          bxy, bxz, byz;           // axis a crosses before axis b
  logic [1:0]    sel;
  logic          adv, at_end, beyond, finish;
  logic [15:0]   cur_axis, cur_next;

  assign tx = t_q[0 +: TW];
  assign ty = t_q[TW +: TW];
  assign tz = t_q[2*TW +: TW];

  always_comb begin
    bxy = !zero_q[0] && (zero_q[1] || (pri_q[0] ? tx <= ty : tx < ty));
    bxz = !zero_q[0] && (zero_q[2] || (pri_q[1] ? tx <= tz : tx < tz));
    byz = !zero_q[1] && (zero_q[2] || (pri_q[2] ? ty <= tz : ty < tz));
    // OctoMap: if (tMax[0] < tMax[1]) { tMax[0] < tMax[2] ? 0 : 2 } else { tMax[1] < tMax[2] ? 1 : 2 }
    if (bxy) begin
      sel = bxz ? 2'd0 : 2'd2;
    end else begin
      sel = byz ? 2'd1 : 2'd2;
    end
    unique case (sel)
      2'd0:    tsel = tx;
      2'd1:    tsel = ty;
      default: tsel = tz;
    endcase
  end

  assign adv    = !out_valid_q || vox_ready_i;               // the output register can take a voxel
  assign at_end = (cur_q == end_q);
  assign beyond = tsel > TW'(dd_q);
  assign finish = active_q && adv && (at_end || (!first_q && beyond));
  assign ray_ready_o = !active_q || finish;

  always_comb begin
    unique case (sel)
      2'd0:    cur_axis = cur_q[15:0];
      2'd1:    cur_axis = cur_q[31:16];
      default: cur_axis = cur_q[47:32];
    endcase
    cur_next = neg_q[sel] ? cur_axis - 16'd1 : cur_axis + 16'd1;
  end

  always_comb begin
    active_d = active_q;
    first_d  = first_q;
    cur_d    = cur_q;
    end_d    = end_q;
    t_d      = t_q;
    inc_d    = inc_q;
    dd_d     = dd_q;
    neg_d    = neg_q;
    zero_d   = zero_q;
    pri_d    = pri_q;
    hit_d    = hit_q;
    out_valid_d     = out_valid_q && !vox_ready_i;
    out_key_d     = out_key_q;
    out_hit_d     = out_hit_q;

    if (active_q && adv) begin
      if (finish) begin
        active_d = 1'b0;
        if (hit_q) begin
          out_valid_d = 1'b1;
          out_key_d = end_q;
          out_hit_d = 1'b1;
        end
      end else begin
        // Emit the current voxel as a miss and step the axis that crosses next.
        out_valid_d    = 1'b1;
        out_key_d    = cur_q;
        out_hit_d    = 1'b0;
        first_d = 1'b0;
        cur_d[16*sel +: 16] = cur_next;
        t_d[TW*sel +: TW]   = tsel + TW'(inc_q[IncW*sel +: IncW]);
      end
    end

    if (ray_valid_i && ray_ready_o) begin
      active_d = 1'b1;
      first_d  = 1'b1;
      cur_d    = ray_origin_key_i;
      end_d    = ray_end_key_i;
      t_d      = ray_t_i;
      inc_d    = ray_inc_i;
      dd_d     = ray_d_i;
      neg_d    = ray_neg_i;
      zero_d   = ray_zero_i;
      pri_d    = ray_pri_i;
      hit_d    = ray_hit_i;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      active_q <= 1'b0;
      out_valid_q     <= 1'b0;
    end else if (clr_i) begin
      active_q <= 1'b0;
      out_valid_q     <= 1'b0;
    end else begin
      active_q <= active_d;
      out_valid_q     <= out_valid_d;
    end
  end

  // Datapath registers: meaningful only while active_q / out_valid_q, no reset.
  always_ff @(posedge clk_i) begin
    first_q <= first_d;
    cur_q   <= cur_d;
    end_q   <= end_d;
    t_q     <= t_d;
    inc_q   <= inc_d;
    dd_q    <= dd_d;
    neg_q   <= neg_d;
    zero_q  <= zero_d;
    pri_q   <= pri_d;
    hit_q   <= hit_d;
    out_key_q    <= out_key_d;
    out_hit_q    <= out_hit_d;
  end

  assign vox_valid_o = out_valid_q;
  assign vox_key_o   = out_key_q;
  assign vox_hit_o   = out_hit_q;
  assign idle_o      = !active_q && !out_valid_q;

  // -------------------------------------------------------------------------------------------
  // Assertions
  // -------------------------------------------------------------------------------------------
  // The output holds while stalled.
  `OMU_ASSERT(VoxHold_A, vox_valid_o && !vox_ready_i && !clr_i |=>
                         vox_valid_o && $stable(vox_key_o) && $stable(vox_hit_o))
  // The ray input holds while stalled (protocol of the front end).
  `OMU_ASSERT(RayHold_A, ray_valid_i && !ray_ready_o && !clr_i |=>
                         ray_valid_i && $stable(ray_t_i) &&
                         $stable(ray_origin_key_i) && $stable(ray_end_key_i))
  // A walking ray never steps a zero axis, and T never overflows TW bits.
  `OMU_ASSERT(NoZeroAxisStep_A, !(active_q && adv && !finish && zero_q[sel]))
  `OMU_ASSERT(TNoOverflow_A, !(active_q && adv && !finish &&
                               ({1'b0, tsel} + (TW + 1)'(inc_q[IncW*sel +: IncW])) >> TW != '0))
  // Not every axis is zero in a ray that walks.
  `OMU_ASSERT(SomeAxisMoves_A, !(active_q && !at_end && (zero_q == 3'b111)))

endmodule : omu_ray_dda
