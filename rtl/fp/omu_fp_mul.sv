// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fp_mul: IEEE-754 binary32 multiplication y = a * b, round to nearest even,
// combinational. NaN in, Inf * 0 -> NaN (omu_fp_pkg::QNaN); Inf * x -> signed Inf; the exact
// 48-bit significand product is rounded once (omu_fp_round). As sf::mul in the C++ model.
// en_i low: y_o is 0 and the unit evaluates nothing (operand isolation: the ray caster enables
// it only in the front-end states that use its result).
module omu_fp_mul (
  input  logic        en_i,
  input  logic [31:0] a_i,
  input  logic [31:0] b_i,
  output logic [31:0] y_o
);

  logic        s, a_nan, b_nan, a_inf, b_inf, a_zero, b_zero;
  logic [7:0]  ea, eb;        // omu_fp_pkg::exp_eff of a, b
  logic [23:0] ma, mb;        // omu_fp_pkg::sig of a, b
  logic [47:0] prod;
  logic signed [11:0] q;
  logic [31:0] rounded;

  always_comb begin
    s      = 1'b0;
    ma     = '0;
    mb     = '0;
    ea     = '0;
    eb     = '0;
    prod   = '0;
    q      = '0;
    if (en_i) begin
      s      = a_i[31] ^ b_i[31];
      ma     = omu_fp_pkg::sig(a_i);
      mb     = omu_fp_pkg::sig(b_i);
      ea     = omu_fp_pkg::exp_eff(a_i);
      eb     = omu_fp_pkg::exp_eff(b_i);
      prod   = ma * mb;
      q      = $signed({4'b0, ea}) + $signed({4'b0, eb}) - 12'sd300;
    end
  end

  omu_fp_round u_round (
    .en_i   (en_i),
    .sign_i (s),
    .q_i    (q),
    .w_i    ({16'b0, prod}),
    .y_o    (rounded)
  );

  // The special operands are decoded here, where they are used, so that of the first
  // process only the rounding unit's operands are gated.
  always_comb begin
    a_nan  = 1'b0;
    b_nan  = 1'b0;
    a_inf  = 1'b0;
    b_inf  = 1'b0;
    a_zero = 1'b0;
    b_zero = 1'b0;
    y_o    = '0;
    if (en_i) begin
      a_nan  = omu_fp_pkg::is_nan(a_i);
      b_nan  = omu_fp_pkg::is_nan(b_i);
      a_inf  = omu_fp_pkg::is_inf(a_i);
      b_inf  = omu_fp_pkg::is_inf(b_i);
      a_zero = omu_fp_pkg::is_zero(a_i);
      b_zero = omu_fp_pkg::is_zero(b_i);
      if (a_nan || b_nan || (a_inf && b_zero) || (a_zero && b_inf)) begin
        y_o = omu_fp_pkg::QNaN;
      end else if (a_inf || b_inf) begin
        y_o = {s, 31'h7f800000};
      end else if (prod == '0) begin
        y_o = {s, 31'b0};
      end else begin
        y_o = rounded;
      end
    end
  end

endmodule : omu_fp_mul
