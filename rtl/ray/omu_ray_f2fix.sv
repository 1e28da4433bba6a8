// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_ray_f2fix: one coordinate to voxel units, exactly. fix_o = floor(c * scale * 2^FracW)
// as a two's complement fixed-point number with FracW fractional bits, computed from the
// 24-bit mantissas (their 48-bit product is exact, as in OctoMap's double product of two
// float32 values), and key_o = floor(c * scale) + 32768 = OctoMap's coordToKey.
// ok_o is low when c or scale is NaN/Inf or the key falls outside [0, 65535]
// (OctoMap's coordToKeyChecked fails). Combinational. As ray_to_fixed in the C++ model.
// en_i low: ok_o, fix_o and key_o are 0 and the unit evaluates nothing (operand isolation: the
// ray caster enables it only in the front-end states that use its result).
module omu_ray_f2fix #(
  parameter int unsigned FracW = 20,
  localparam int unsigned FixW = 17 + FracW
) (
  input  logic             en_i,
  input  logic [31:0]      c_i,
  input  logic [31:0]      scale_i,
  output logic             ok_o,
  output logic [FixW-1:0]  fix_o,
  output logic [15:0]      key_o
);

  // The product is placed K bits up so that every in-range result is a right shift of it.
  localparam int unsigned K  = 16 + FracW;
  localparam int unsigned XW = 48 + K;
  localparam logic [XW-1:0] Lim = XW'(1) << (15 + FracW);  // 32768 voxels, in fixed point

  logic [47:0] prod;
  logic signed [11:0] k;   // value * 2^FracW = prod * 2^k
  logic signed [11:0] r;   // right shift of prod << K
  logic [XW-1:0] x, q, qc;
  logic        sticky, finite, neg;

  always_comb begin
    finite = 1'b0;
    neg    = 1'b0;
    prod   = '0;
    k      = '0;
    r      = '0;
    x      = '0;
    q      = '0;
    qc     = '0;
    sticky = 1'b0;
    ok_o   = 1'b0;
    fix_o  = '0;
    key_o  = '0;
    if (en_i) begin
      finite = omu_fp_pkg::is_finite(c_i) && omu_fp_pkg::is_finite(scale_i);
      neg    = c_i[31] ^ scale_i[31];
      prod   = omu_fp_pkg::sig(c_i) * omu_fp_pkg::sig(scale_i);
      k      = $signed({4'b0, omu_fp_pkg::exp_eff(c_i)}) +
               $signed({4'b0, omu_fp_pkg::exp_eff(scale_i)}) - 12'sd300 + 12'(FracW);
      r      = 12'(K) - k;
      x      = {prod, K'(0)};
      ok_o   = finite;
      if (r < 0) begin
        ok_o = finite && (prod == '0);  // |value| >= 2^(16 + FracW): out of range
      end else if (r >= 12'(XW)) begin
        sticky = prod != '0;
      end else begin
        q      = x >> r;
        sticky = (x << (13'(XW) - 13'(r))) != '0;
      end
      qc = q + XW'(sticky);
      if (neg) begin
        ok_o  = ok_o && (qc <= Lim);
        fix_o = FixW'(-qc);
      end else begin
        ok_o  = ok_o && (q < Lim);
        fix_o = FixW'(q);
      end
      key_o = {~fix_o[15 + FracW], fix_o[14 + FracW:FracW]};
    end
  end

endmodule : omu_ray_f2fix
