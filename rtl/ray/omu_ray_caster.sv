// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_ray_caster: turns (sensor origin, end point) into the voxel keys of OctoMap's
// insertRay(origin, end, maxrange) in ray semantics, one voxel per cycle. See
// docs/ray_caster.md for the algorithm, the widths, the latency and the measured agreement
// with OctoMap; the C++ model omu::RayCasterModel (harness/) is bit-exact with this RTL.
//
// For an accepted point, in order:
//   1. NaN/Inf in the point or the origin          -> rej_nan_o pulse, nothing emitted
//   2. origin key outside [0, 65535]               -> rej_range_o pulse
//   3. max range m > 0 (finite; NaN, <= 0 and +Inf mean no limit) and OctoMap's float test
//      |p - o| <= m fails: the ray ends at OctoMap's float32 new_end = o + normalized(p - o) * m,
//      computed with the same IEEE float32 operations as OctoMap (sub, mul, add, sqrt, div),
//      and no hit is emitted. A point outside the key range may still be cast this way
//      (OctoMap does).
//   4. end key outside [0, 65535] (also a NaN new_end) -> rej_range_o pulse
//   5. ray_o pulse; one miss (vox_hit_o = 0) per key of computeRayKeys(origin, end): origin
//      voxel first, end voxel excluded, 6-connected, none if the origin key equals the end key;
//      then one hit (vox_hit_o = 1) for the end key unless truncated.
// Keys: floor(c * scale) + 32768 per axis, exact (integer datapath on the float mantissas).
// The walk is exact rational arithmetic on FracW-bit fixed-point coordinates (see
// omu_ray_dda); it differs from OctoMap only where OctoMap's own float/double rounding
// decides a near-tie.
//
// Structure: a front end (FSM, float units, fixed-point conversion, DDA set-up) prepares
// one ray while the walker (omu_ray_dda) walks the previous one, so rays longer than the
// set-up time stream at one voxel per cycle.
//
// Ports (a transfer is valid & ready at a rising edge of clk_i)
//   clr_i        synchronous clear: the next edge drops every point in progress (front end,
//                prepared slot, walker, output register) and returns to the reset state
//   cfg_*_i      sampled with each accepted point (float32 bit patterns)
//   pt_valid_i   point in. The source must not wait for pt_ready_o, and holds pt_valid_i
//                and pt_i stable while pt_valid_i & !pt_ready_o (checked by PtHold_A).
//   pt_ready_o   the front end is free (a register, independent of the inputs)
//   pt_i         {z, y, x} float32, metres, world frame
//   vox_valid_o  voxel update out; never waits for vox_ready_i; vox_valid_o, vox_key_o and
//                vox_hit_o are registers and hold while vox_valid_o & !vox_ready_i
//                (checked by VoxHold_A in omu_ray_dda)
//   idle_o       no point in progress anywhere (front end, prepared slot, walker, output)
//   rej_nan_o, rej_range_o, ray_o   one-cycle pulses, exactly one per accepted point
//
// Parameters
//   FracW     fractional bits of the fixed-point voxel coordinates (8..26). 20 by default:
//             beyond it OctoMap's own float32 direction dominates the differences.
//   TieRule   exact ties between two axes: 0 = higher axis first (z, y, x; OctoMap's if/else
//             on equal tMax), 1 = larger |d| first, then higher axis (OctoMap at resolutions
//             where (float)(res/2) > res/2, e.g. 0.2, 0.1, 0.05 m), 2 = smaller |d| first
//             ((float)(res/2) < res/2). See omu::TieRule in harness/include/omu/model/ray_model.h.
`include "omu_assert.svh"

module omu_ray_caster #(
  parameter int unsigned FracW   = 20,
  parameter int unsigned TieRule = 1
) (
  input  logic          clk_i,
  input  logic          rst_ni,
  input  logic          clr_i,
  input  logic [31:0]   cfg_scale_i,        // float32: 1/resolution (5.0 for 0.2 m)
  input  logic [31:0]   cfg_origin_x_i,     // float32 metres, world frame
  input  logic [31:0]   cfg_origin_y_i,
  input  logic [31:0]   cfg_origin_z_i,
  input  logic [31:0]   cfg_max_range_i,    // float32 metres; <= 0, NaN (or +Inf): no limit
  input  logic          pt_valid_i,
  output logic          pt_ready_o,
  input  logic [95:0]   pt_i,               // {z, y, x} float32
  output logic          vox_valid_o,
  input  logic          vox_ready_i,
  output omu_pkg::key_t vox_key_o,
  output logic          vox_hit_o,          // 1 = end point (occupied), 0 = ray voxel (free)
  output logic          idle_o,
  output logic          rej_nan_o,
  output logic          rej_range_o,
  output logic          ray_o
);

  localparam int unsigned FixW   = 17 + FracW;
  localparam int unsigned DeltaW = 16 + FracW;
  localparam int unsigned ProdW  = 2 * DeltaW;
  localparam int unsigned DW     = 3 * DeltaW;
  localparam int unsigned IncW   = ProdW + FracW;
  localparam int unsigned TW     = DW + 1;
  localparam int unsigned NW     = FracW + 1;  // distance to the first border, <= 1 voxel

  typedef enum logic [3:0] {
    FeIdle, FeCheck, FeSq, FeSum1, FeSum2, FeCmp, FeSqrt, FeDiv, FeScale, FeNewEnd, FeEnd,
    FeMul1, FeMul2
  } fe_state_e;

  fe_state_e fe_d, fe_q;

  // Point registers (float32 per axis at [32*i +: 32])
  logic [95:0] org_d, org_q;     // origin
  logic [95:0] end_d, end_q;     // the point, then new_end if truncated
  logic [31:0] scale_d, scale_q, mr_d, mr_q;
  logic [95:0] dif_d, dif_q;     // p - o
  logic [95:0] sq_d, sq_q;       // (p - o)^2, then dir * m
  logic [31:0] ns_d, ns_q;       // norm_sq
  logic        trunc_d, trunc_q;
  // Fixed point and DDA set-up
  logic [3*FixW-1:0]   org_fix_d, org_fix_q;   // origin in fixed point (s.FracW per axis)
  logic [47:0]         org_key_d, org_key_q;   // key of the origin voxel {z, y, x}
  logic [47:0]         end_key_d, end_key_q;   // key of the end voxel
  logic [3*DeltaW-1:0] dp_d, dp_q;   // |d_i|, 1 for a zero axis
  logic [3*NW-1:0]     n_d, n_q;
  logic [2:0]          neg_d, neg_q, zero_d, zero_q, pri_d, pri_q;
  logic [3*ProdW-1:0]  prod_d, prod_q;   // prod_{j != i} |d_j|
  // Prepared ray (the walker's input slot)
  logic                prep_valid_d, prep_valid_q;
  logic [47:0]         prep_org_key_d, prep_org_key_q, prep_end_key_d, prep_end_key_q;  // keys
  logic [3*TW-1:0]     prep_t_d, prep_t_q;       // first crossing per axis (tMax, scaled)
  logic [3*IncW-1:0]   prep_inc_d, prep_inc_q;   // crossing increment per axis (tDelta)
  logic [DW-1:0]       prep_dd_d, prep_dd_q;     // D = prod |d_i|: t = 1 on the crossings' scale
  logic [2:0]          prep_neg_d, prep_neg_q, prep_zero_d, prep_zero_q, prep_pri_d, prep_pri_q;
  logic                prep_hit_d, prep_hit_q;
  logic                prep_take;

  // Pulses (registered)
  logic rej_nan_d, rej_nan_q, rej_range_d, rej_range_q, ray_d, ray_q;

  // ---------------------------------------------------------------------------------------------
  // Float units: 3 adders, 3 multipliers, 3 dividers, 1 square root; operands chosen by state
  // ---------------------------------------------------------------------------------------------
  logic [95:0] add_a, add_b, add_y, mul_a, mul_b, mul_y, div_y;
  logic [2:0]  div_busy;
  logic        div_start, sqrt_start, sqrt_busy;
  logic [31:0] sqrt_y;
  logic        no_limit, le;
  // Operand isolation: each combinational unit is enabled only in the front-end states that
  // use its result (outside them its output is 0 and it evaluates nothing). Adder lane 0 also
  // sums the squares (FeSum1, FeSum2); lanes 1 and 2 work in FeCheck and FeNewEnd only.
  logic [2:0]  add_en;
  logic        mul_en, le_en, fx_en;
  assign add_en[0]   = (fe_q == FeCheck) || (fe_q == FeSum1) || (fe_q == FeSum2) ||
                       (fe_q == FeNewEnd);
  assign add_en[2:1] = {2{(fe_q == FeCheck) || (fe_q == FeNewEnd)}};
  assign mul_en      = (fe_q == FeSq) || (fe_q == FeScale);
  assign le_en       = (fe_q == FeCmp);
  assign fx_en       = (fe_q == FeCheck) || (fe_q == FeEnd);

  always_comb begin
    add_a = end_q;                                   // FeCheck: p - o
    add_b = org_q ^ {1'b1, 31'b0, 1'b1, 31'b0, 1'b1, 31'b0};
    unique case (fe_q)
      FeSum1:   begin add_a = {64'b0, sq_q[31:0]}; add_b = {64'b0, sq_q[63:32]}; end
      FeSum2:   begin add_a = {64'b0, ns_q};       add_b = {64'b0, sq_q[95:64]}; end
      FeNewEnd: begin add_a = org_q;               add_b = sq_q; end       // o + dir * m
      default:  ;
    endcase
    mul_a = dif_q;                                   // FeSq: (p - o)^2
    mul_b = dif_q;
    if (fe_q == FeScale) begin
      mul_a = div_y;                                 // direction * (float)maxrange
      mul_b = {mr_q, mr_q, mr_q};
    end
  end

  for (genvar i = 0; i < 3; i++) begin : gen_fp
    omu_fp_add u_add (
      .en_i (add_en[i]),
      .a_i  (add_a[32*i +: 32]),
      .b_i  (add_b[32*i +: 32]),
      .y_o  (add_y[32*i +: 32])
    );
    omu_fp_mul u_mul (
      .en_i (mul_en),
      .a_i  (mul_a[32*i +: 32]),
      .b_i  (mul_b[32*i +: 32]),
      .y_o  (mul_y[32*i +: 32])
    );
    omu_fp_div u_div (
      .clk_i   (clk_i),
      .rst_ni  (rst_ni),
      .clr_i   (clr_i),
      .start_i (div_start),
      .a_i     (dif_q[32*i +: 32]),
      .b_i     (sqrt_y),
      .busy_o  (div_busy[i]),
      .y_o     (div_y[32*i +: 32])
    );
  end : gen_fp

  omu_fp_sqrt u_sqrt (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .clr_i   (clr_i),
    .start_i (sqrt_start),
    .a_i     (ns_q),
    .busy_o  (sqrt_busy),
    .y_o     (sqrt_y)
  );

  omu_fp_le_sq u_le (
    .en_i (le_en),
    .s_i  (ns_q),
    .m_i  (mr_q),
    .le_o (le)
  );

  // NaN, a sign bit (m <= 0 incl. -0), +0 and +Inf: no limit
  assign no_limit = omu_fp_pkg::is_inf_or_nan(mr_q) || mr_q[31] || omu_fp_pkg::is_zero(mr_q);

  // ---------------------------------------------------------------------------------------------
  // Fixed-point conversion: the origin in FeCheck, the end in FeEnd
  // ---------------------------------------------------------------------------------------------
  logic [95:0]        fx_in;
  logic [2:0]         fx_ok;
  logic [3*FixW-1:0]  fx;
  logic [47:0]        fx_key;
  logic               nan_in;

  assign fx_in = (fe_q == FeCheck) ? org_q : end_q;

  for (genvar i = 0; i < 3; i++) begin : gen_fix
    omu_ray_f2fix #(.FracW(FracW)) u_f2fix (
      .en_i    (fx_en),
      .c_i     (fx_in[32*i +: 32]),
      .scale_i (scale_q),
      .ok_o    (fx_ok[i]),
      .fix_o   (fx[FixW*i +: FixW]),
      .key_o   (fx_key[16*i +: 16])
    );
  end : gen_fix

  assign nan_in = omu_fp_pkg::is_inf_or_nan(end_q[31:0])  || omu_fp_pkg::is_inf_or_nan(end_q[63:32]) ||
                  omu_fp_pkg::is_inf_or_nan(end_q[95:64]) ||
                  omu_fp_pkg::is_inf_or_nan(org_q[31:0])  || omu_fp_pkg::is_inf_or_nan(org_q[63:32]) ||
                  omu_fp_pkg::is_inf_or_nan(org_q[95:64]);

  // DDA set-up from the end point's fixed-point value (FeEnd; 0 in the other states: operand
  // isolation, as the float units)
  logic [3*(FixW+1)-1:0] dfix;       // end - origin, axis i at [(FixW+1)*i +: FixW+1]
  logic [2:0]          s_neg, s_zero;
  logic [3*DeltaW-1:0] s_delta, s_dp;
  logic [3*NW-1:0]     s_n;
  logic [2:0]          s_pri;
  // Priority on equal T: bit 0 x over y, bit 1 x over z, bit 2 y over z (else the higher axis).
  logic [DeltaW-1:0] dlx, dly, dlz;

  always_comb begin
    dfix    = '0;
    s_neg   = '0;
    s_zero  = '0;
    s_delta = '0;
    s_dp    = '0;
    s_n     = '0;
    s_pri   = '0;
    dlx     = '0;
    dly     = '0;
    dlz     = '0;
    if (fe_q == FeEnd) begin
      for (int i = 0; i < 3; i++) begin
        dfix[(FixW+1)*i +: FixW+1] = {fx[FixW*i + FixW - 1], fx[FixW*i +: FixW]} -
                                     {org_fix_q[FixW*i + FixW - 1], org_fix_q[FixW*i +: FixW]};
        s_neg[i]  = dfix[(FixW+1)*i + FixW];
        s_zero[i] = dfix[(FixW+1)*i +: FixW+1] == '0;
        s_delta[DeltaW*i +: DeltaW] = s_neg[i] ? DeltaW'(-dfix[(FixW+1)*i +: FixW+1])
                                               : DeltaW'(dfix[(FixW+1)*i +: FixW+1]);
        s_dp[DeltaW*i +: DeltaW]    = s_zero[i] ? DeltaW'(1) : s_delta[DeltaW*i +: DeltaW];
        // Distance from the origin to its first border in the step direction, in voxels << FracW
        s_n[NW*i +: NW] = s_neg[i] ? {1'b0, org_fix_q[FixW*i +: FracW]}
                                   : (NW'(1) << FracW) - {1'b0, org_fix_q[FixW*i +: FracW]};
      end
      dlx = s_delta[0 +: DeltaW];
      dly = s_delta[DeltaW +: DeltaW];
      dlz = s_delta[2*DeltaW +: DeltaW];
      if (TieRule == 1) begin
        s_pri = {dly > dlz, dlx > dlz, dlx > dly};
      end else if (TieRule == 2) begin
        s_pri = {dly < dlz, dlx < dlz, dlx < dly};
      end else begin
        s_pri = 3'b000;
      end
    end
  end

  // ---------------------------------------------------------------------------------------------
  // Front-end FSM
  // ---------------------------------------------------------------------------------------------
  logic pt_fire;
  assign pt_ready_o = (fe_q == FeIdle);
  assign pt_fire    = pt_valid_i && pt_ready_o;

  always_comb begin
    fe_d    = fe_q;
    org_d   = org_q;
    end_d   = end_q;
    scale_d = scale_q;
    mr_d    = mr_q;
    dif_d   = dif_q;
    sq_d    = sq_q;
    ns_d    = ns_q;
    trunc_d = trunc_q;
    org_fix_d    = org_fix_q;
    org_key_d    = org_key_q;
    end_key_d    = end_key_q;
    dp_d    = dp_q;
    n_d     = n_q;
    neg_d   = neg_q;
    zero_d  = zero_q;
    pri_d   = pri_q;
    prod_d  = prod_q;
    sqrt_start  = 1'b0;
    div_start   = 1'b0;
    rej_nan_d   = 1'b0;
    rej_range_d = 1'b0;
    ray_d       = 1'b0;
    prep_valid_d = prep_valid_q && !prep_take;
    prep_org_key_d   = prep_org_key_q;
    prep_end_key_d   = prep_end_key_q;
    prep_t_d    = prep_t_q;
    prep_inc_d  = prep_inc_q;
    prep_dd_d   = prep_dd_q;
    prep_neg_d  = prep_neg_q;
    prep_zero_d = prep_zero_q;
    prep_pri_d  = prep_pri_q;
    prep_hit_d  = prep_hit_q;

    unique case (fe_q)
      FeIdle: begin
        if (pt_fire) begin
          end_d   = pt_i;
          org_d   = {cfg_origin_z_i, cfg_origin_y_i, cfg_origin_x_i};
          scale_d = cfg_scale_i;
          mr_d    = cfg_max_range_i;
          trunc_d = 1'b0;
          fe_d    = FeCheck;
        end
      end
      FeCheck: begin
        // NaN/Inf first, then the origin key range; p - o for the max-range test
        org_fix_d  = fx;
        org_key_d  = fx_key;
        dif_d = add_y;
        if (nan_in) begin
          rej_nan_d = 1'b1;
          fe_d = FeIdle;
        end else if (fx_ok != 3'b111) begin
          rej_range_d = 1'b1;
          fe_d = FeIdle;
        end else if (no_limit) begin
          fe_d = FeEnd;
        end else begin
          fe_d = FeSq;
        end
      end
      FeSq: begin
        sq_d = mul_y;                         // x*x, y*y, z*z (float)
        fe_d = FeSum1;
      end
      FeSum1: begin
        ns_d = add_y[31:0];                   // x*x + y*y
        fe_d = FeSum2;
      end
      FeSum2: begin
        ns_d = add_y[31:0];                   // (x*x + y*y) + z*z = Vector3::norm_sq()
        fe_d = FeCmp;
      end
      FeCmp: begin
        if (le) begin                         // norm() <= maxrange: a normal measurement
          fe_d = FeEnd;
        end else begin
          trunc_d    = 1'b1;
          sqrt_start = 1'b1;                  // len = (float)sqrt(norm_sq)
          fe_d       = FeSqrt;
        end
      end
      FeSqrt: begin
        if (!sqrt_busy) begin
          div_start = 1'b1;                   // direction = (p - o) / len
          fe_d      = FeDiv;
        end
      end
      FeDiv: begin
        if (div_busy == '0) fe_d = FeScale;
      end
      FeScale: begin
        sq_d = mul_y;                         // direction * (float)maxrange
        fe_d = FeNewEnd;
      end
      FeNewEnd: begin
        end_d = add_y;                        // new_end = origin + direction * maxrange
        fe_d  = FeEnd;
      end
      FeEnd: begin
        end_key_d   = fx_key;
        neg_d  = s_neg;
        zero_d = s_zero;
        dp_d   = s_dp;
        n_d    = s_n;
        pri_d  = s_pri;
        if (fx_ok != 3'b111) begin
          rej_range_d = 1'b1;
          fe_d = FeIdle;
        end else begin
          fe_d = FeMul1;
        end
      end
      FeMul1: begin
        for (int i = 0; i < 3; i++) begin
          prod_d[ProdW*i +: ProdW] = dp_q[DeltaW*((i + 1) % 3) +: DeltaW] *
                                     dp_q[DeltaW*((i + 2) % 3) +: DeltaW];
        end
        fe_d = FeMul2;
      end
      FeMul2: begin
        if (!prep_valid_q || prep_take) begin
          prep_valid_d = 1'b1;
          ray_d        = 1'b1;
          prep_org_key_d   = org_key_q;
          prep_end_key_d   = end_key_q;
          for (int i = 0; i < 3; i++) begin
            prep_t_d[TW*i +: TW]       = TW'(n_q[NW*i +: NW] * prod_q[ProdW*i +: ProdW]);
            prep_inc_d[IncW*i +: IncW] = {prod_q[ProdW*i +: ProdW], FracW'(0)};
          end
          prep_dd_d   = dp_q[0 +: DeltaW] * prod_q[0 +: ProdW];
          prep_neg_d  = neg_q;
          prep_zero_d = zero_q;
          prep_pri_d  = pri_q;
          prep_hit_d  = !trunc_q;
          fe_d    = FeIdle;
        end
      end
      default: fe_d = FeIdle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      fe_q         <= FeIdle;
      prep_valid_q <= 1'b0;
      rej_nan_q    <= 1'b0;
      rej_range_q  <= 1'b0;
      ray_q        <= 1'b0;
    end else if (clr_i) begin
      fe_q         <= FeIdle;
      prep_valid_q <= 1'b0;
      rej_nan_q    <= 1'b0;
      rej_range_q  <= 1'b0;
      ray_q        <= 1'b0;
    end else begin
      fe_q         <= fe_d;
      prep_valid_q <= prep_valid_d;
      rej_nan_q    <= rej_nan_d;
      rej_range_q  <= rej_range_d;
      ray_q        <= ray_d;
    end
  end

  // Datapath registers: meaningful only in the states that use them, no reset.
  always_ff @(posedge clk_i) begin
    org_q   <= org_d;
    end_q   <= end_d;
    scale_q <= scale_d;
    mr_q    <= mr_d;
    dif_q   <= dif_d;
    sq_q    <= sq_d;
    ns_q    <= ns_d;
    trunc_q <= trunc_d;
    org_fix_q    <= org_fix_d;
    org_key_q    <= org_key_d;
    end_key_q    <= end_key_d;
    dp_q    <= dp_d;
    n_q     <= n_d;
    neg_q   <= neg_d;
    zero_q  <= zero_d;
    pri_q   <= pri_d;
    prod_q  <= prod_d;
    prep_org_key_q   <= prep_org_key_d;
    prep_end_key_q   <= prep_end_key_d;
    prep_t_q    <= prep_t_d;
    prep_inc_q  <= prep_inc_d;
    prep_dd_q   <= prep_dd_d;
    prep_neg_q  <= prep_neg_d;
    prep_zero_q <= prep_zero_d;
    prep_pri_q  <= prep_pri_d;
    prep_hit_q  <= prep_hit_d;
  end

  // ---------------------------------------------------------------------------------------------
  // Walker
  // ---------------------------------------------------------------------------------------------
  logic dda_ready, dda_idle;
  assign prep_take = prep_valid_q && dda_ready;

  omu_ray_dda #(.FracW(FracW)) u_dda (
    .clk_i            (clk_i),
    .rst_ni           (rst_ni),
    .clr_i            (clr_i),
    .ray_valid_i      (prep_valid_q),
    .ray_ready_o      (dda_ready),
    .ray_origin_key_i (prep_org_key_q),
    .ray_end_key_i    (prep_end_key_q),
    .ray_t_i          (prep_t_q),
    .ray_inc_i        (prep_inc_q),
    .ray_d_i          (prep_dd_q),
    .ray_neg_i        (prep_neg_q),
    .ray_zero_i       (prep_zero_q),
    .ray_pri_i        (prep_pri_q),
    .ray_hit_i        (prep_hit_q),
    .vox_valid_o      (vox_valid_o),
    .vox_ready_i      (vox_ready_i),
    .vox_key_o        (vox_key_o),
    .vox_hit_o        (vox_hit_o),
    .idle_o           (dda_idle)
  );

  assign idle_o      = (fe_q == FeIdle) && !prep_valid_q && dda_idle;
  assign rej_nan_o   = rej_nan_q;
  assign rej_range_o = rej_range_q;
  assign ray_o       = ray_q;

  // ---------------------------------------------------------------------------------------------
  // Assertions
  // ---------------------------------------------------------------------------------------------
  `OMU_ASSERT_INIT(FracWRange_A, FracW >= 8 && FracW <= 26)
  `OMU_ASSERT_INIT(TieRuleRange_A, TieRule <= 2)
  // The source holds the point while stalled (a clear empties the source too).
  `OMU_ASSERT(PtHold_A, pt_valid_i && !pt_ready_o && !clr_i |=> pt_valid_i && $stable(pt_i))
  // One outcome per point.
  `OMU_ASSERT(OnePulse_A, $onehot0({rej_nan_o, rej_range_o, ray_o}))
  // The dividers and the square root finish before their results are used.
  `OMU_ASSERT(NoSqrtWhileBusy_A, !(sqrt_start && sqrt_busy))
  `OMU_ASSERT(NoDivWhileBusy_A, !(div_start && (div_busy != '0)))
  `OMU_ASSERT(ScaleAfterDiv_A, !(fe_q == FeScale && (div_busy != '0)))

endmodule : omu_ray_caster
