// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fp_pkg: the IEEE-754 binary32 helpers shared by the float units of rtl/fp/ and their
// users: classification, the quiet NaN, the significand and exponent of an operand, and the
// normalization of subnormal operands. Functions only (combinational); every argument is a
// float32 bit pattern {sign, exponent[7:0], fraction[22:0]}.
//
// Yosys 0.23 rejects `import` and `return`: call these as omu_fp_pkg::is_nan(x), and the
// functions assign their name.
package omu_fp_pkg;

  // The NaN every unit returns for a NaN operand or an invalid operation (0/0, Inf - Inf, ...).
  localparam logic [31:0] QNaN = 32'h7fc00000;

  // An operand as value = sig * 2^q with sig normalized (sig[23] set) for every finite
  // non-zero operand, subnormals included.
  typedef struct packed {
    logic signed [11:0] q;    // weight of sig[0]
    logic [23:0]        sig;
  } norm_t;

  // Exponent all ones: +-Inf or a NaN.
  function automatic logic is_inf_or_nan(logic [31:0] x);
    is_inf_or_nan = (x[30:23] == 8'hff);
  endfunction

  // Neither Inf nor NaN.
  function automatic logic is_finite(logic [31:0] x);
    is_finite = (x[30:23] != 8'hff);
  endfunction

  function automatic logic is_nan(logic [31:0] x);
    is_nan = (x[30:23] == 8'hff) && (x[22:0] != '0);
  endfunction

  // +Inf or -Inf.
  function automatic logic is_inf(logic [31:0] x);
    is_inf = (x[30:0] == 31'h7f800000);
  endfunction

  // +0 or -0.
  function automatic logic is_zero(logic [31:0] x);
    is_zero = (x[30:0] == '0);
  endfunction

  // The significand with its hidden bit (none for a subnormal or zero).
  function automatic logic [23:0] sig(logic [31:0] x);
    sig = {x[30:23] != '0, x[22:0]};
  endfunction

  // The biased exponent of sig(x)'s scale: the weight of sig(x)[0] is 2^(exp_eff(x) - 150).
  // A subnormal has the weight of the smallest normal exponent, 1.
  function automatic logic [7:0] exp_eff(logic [31:0] x);
    exp_eff = (x[30:23] != '0) ? x[30:23] : 8'd1;
  endfunction

  // x as sig * 2^q with the significand normalized: a subnormal's fraction is shifted up
  // until its leading one is at bit 23. Zero gives sig 0. Finite operands only (the
  // exponent field of Inf/NaN is taken as a number). Returns a norm_t as a plain vector:
  // Yosys 0.23 infers a latch for the result of a struct-typed function called inside a
  // conditional branch of an always_comb (the float units call it under their enable).
  function automatic logic [35:0] normalize(logic [31:0] x);  // 36 = $bits(norm_t)
    logic [4:0]         lz;   // leading zeros of a subnormal fraction, minus 1
    logic [23:0]        s;
    logic signed [11:0] q;
    lz = '0;
    for (int k = 0; k < 23; k++) begin
      if (x[k]) lz = 5'(22 - k);
    end
    if (x[30:23] != '0) begin
      s = {1'b1, x[22:0]};
      q = $signed({4'b0, x[30:23]}) - 12'sd150;
    end else begin
      s = {x[22:0], 1'b0} << lz;
      q = -12'sd150 - $signed({7'b0, lz});
    end
    normalize = {q, s};
  endfunction

endpackage : omu_fp_pkg
