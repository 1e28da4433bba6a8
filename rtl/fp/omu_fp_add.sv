// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fp_add: IEEE-754 binary32 addition y = a + b, round to nearest even, combinational.
// Subtraction is a + (b with its sign bit flipped). Special values as IEEE: NaN in -> NaN out
// (always the quiet NaN omu_fp_pkg::QNaN), Inf + -Inf = NaN, x + (-x) = +0, -0 + -0 = -0.
// Algorithm (as sf::add in harness/src/model/ray_model.cpp): order the operands by magnitude,
// give both 26 guard bits, shift the smaller right by the exponent difference with the
// shifted-out bits jammed into bit 0, add or subtract, round once (omu_fp_round).
// en_i low: y_o is 0 and the unit evaluates nothing (operand isolation: the ray caster enables
// it only in the front-end states that use its result).
module omu_fp_add (
  input  logic        en_i,
  input  logic [31:0] a_i,
  input  logic [31:0] b_i,
  output logic [31:0] y_o
);

  logic        a_nan, b_nan, a_inf, b_inf, a_zero, b_zero, swap;
  logic [31:0] op_big, op_small;
  logic [7:0]  eb, es;        // omu_fp_pkg::exp_eff of op_big, op_small
  logic [23:0] mb, ms;        // omu_fp_pkg::sig of op_big, op_small
  logic [8:0]  diff;          // exponent difference, 0..253
  logic [63:0] wb, ws, ws_j;  // 26 guard bits
  logic [63:0] sum;
  logic signed [11:0] q;
  logic [31:0] rounded;

  always_comb begin
    swap     = 1'b0;
    op_big   = '0;
    op_small = '0;
    eb       = '0;
    es       = '0;
    mb       = '0;
    ms       = '0;
    diff     = '0;
    wb       = '0;
    ws       = '0;
    ws_j     = '0;
    sum      = '0;
    q        = '0;
    if (en_i) begin
      swap     = a_i[30:0] < b_i[30:0];
      op_big   = swap ? b_i : a_i;
      op_small = swap ? a_i : b_i;
      // Weights of the significand LSBs: 2^(e - 150); only the difference matters.
      eb       = omu_fp_pkg::exp_eff(op_big);
      es       = omu_fp_pkg::exp_eff(op_small);
      mb       = omu_fp_pkg::sig(op_big);
      ms       = omu_fp_pkg::sig(op_small);
      diff     = {1'b0, eb} - {1'b0, es};
      wb       = {14'b0, mb, 26'b0};
      ws       = {14'b0, ms, 26'b0};
      if (diff >= 9'd64) begin
        ws_j = {63'b0, ws != '0};
      end else begin
        ws_j = (ws >> diff[5:0]) | {63'b0, (ws << (7'd64 - {1'b0, diff[5:0]})) != '0};
      end
      sum = (op_big[31] == op_small[31]) ? wb + ws_j : wb - ws_j;
      q   = $signed({4'b0, eb}) - 12'sd150 - 12'sd26;
    end
  end

  omu_fp_round u_round (
    .en_i   (en_i),
    .sign_i (op_big[31]),
    .q_i    (q),
    .w_i    (sum),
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
      if (a_nan || b_nan || (a_inf && b_inf && (a_i[31] != b_i[31]))) begin
        y_o = omu_fp_pkg::QNaN;
      end else if (a_inf) begin
        y_o = a_i;
      end else if (b_inf) begin
        y_o = b_i;
      end else if (a_zero && b_zero) begin
        y_o = {a_i[31] & b_i[31], 31'b0};
      end else if (sum == '0) begin
        y_o = 32'h0;  // exact cancellation
      end else begin
        y_o = rounded;
      end
    end
  end

endmodule : omu_fp_add
