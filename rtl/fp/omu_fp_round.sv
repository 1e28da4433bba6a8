// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fp_round: rounds w_i * 2^q_i (sign sign_i) to IEEE-754 binary32, round to nearest
// even, with gradual underflow (subnormals) and overflow to Inf. Combinational. The one
// rounding step of the float units (omu_fp_add, _mul, _div, _sqrt); the C++ model's
// sf::round_pack (harness/src/model/ray_model.cpp) is the same algorithm.
//
//   w_i == 0 gives a signed zero. The caller passes an exact value or one whose bits below
//   the rounding position carry a sticky bit ("jamming"), which rounds the same.
//   q_i is the weight of w_i[0]; its range in OMU is about [-420, 320].
//   en_i low: y_o is 0 and nothing else is evaluated (operand isolation: the caller enables the
//   unit only in the cycles that use its result, so a cycle-based simulator skips it and in
//   silicon it does not toggle).
module omu_fp_round (
  input  logic               en_i,
  input  logic               sign_i,
  input  logic signed [11:0] q_i,
  input  logic [63:0]        w_i,
  output logic [31:0]        y_o
);

  logic [5:0]         msb;      // position of the leading one of w_i
  logic signed [12:0] q13;
  logic signed [12:0] p;        // weight of the leading one
  logic signed [12:0] lsb;      // weight of the result's last mantissa bit (>= -149)
  logic signed [12:0] r;        // right shift that brings lsb to bit 0 (<= 0: left shift)
  logic [24:0]        mant;     // result mantissa before rounding (<= 24 bits)
  logic               guard, sticky, round_up;
  logic [24:0]        mant_r;
  logic [35:0]        packed_v; // {biased exponent, fraction}; >= 0x7f800000: overflow
  logic [63:0]        lz_s;     // w_i with every bit below its leading one set
  logic [63:0]        lz_oh;    // the leading one of w_i alone

  // One process, enabled as a whole: outside en_i everything is 0. Of its variables only y_o
  // leaves the process, so in synthesis the enable gates y_o alone, not each intermediate.
  always_comb begin
    msb      = '0;
    lz_s     = '0;
    lz_oh    = '0;
    q13      = '0;
    p        = '0;
    lsb      = '0;
    r        = '0;
    guard    = 1'b0;
    sticky   = 1'b0;
    mant     = '0;
    round_up = 1'b0;
    mant_r   = '0;
    packed_v = '0;
    y_o      = '0;
    if (en_i) begin
      // Leading one without a loop: smear it down to bit 0 (6 shift-ORs), keep it alone,
      // encode its position (6 masked ORs). The same result as a scan over the 64 bits (0 for
      // w_i == 0) in ~30 word operations instead of a 64-step loop that a cycle-based
      // simulator runs through at every evaluation.
      lz_s  = w_i;
      lz_s  = lz_s | (lz_s >> 1);
      lz_s  = lz_s | (lz_s >> 2);
      lz_s  = lz_s | (lz_s >> 4);
      lz_s  = lz_s | (lz_s >> 8);
      lz_s  = lz_s | (lz_s >> 16);
      lz_s  = lz_s | (lz_s >> 32);
      lz_oh = lz_s & ~(lz_s >> 1);
      msb[0] = |(lz_oh & 64'haaaa_aaaa_aaaa_aaaa);
      msb[1] = |(lz_oh & 64'hcccc_cccc_cccc_cccc);
      msb[2] = |(lz_oh & 64'hf0f0_f0f0_f0f0_f0f0);
      msb[3] = |(lz_oh & 64'hff00_ff00_ff00_ff00);
      msb[4] = |(lz_oh & 64'hffff_0000_ffff_0000);
      msb[5] = |(lz_oh & 64'hffff_ffff_0000_0000);

      q13 = $signed({q_i[11], q_i});
      p   = q13 + $signed({7'b0, msb});
      lsb = (p - 13'sd23 > -13'sd149) ? p - 13'sd23 : -13'sd149;
      r   = lsb - q13;
      if (r <= 0) begin
        mant    = 25'(w_i << 6'(-r));            // -r <= 23: no bit is lost
      end else if (r > 13'sd64) begin
        sticky  = |w_i;
      end else if (r == 13'sd64) begin
        guard   = w_i[63];
        sticky  = |w_i[62:0];
      end else begin
        mant    = 25'(w_i >> 6'(r));             // <= 24 bits left
        guard   = w_i[6'(r - 13'sd1)];
        sticky  = |(w_i << 7'(13'sd65 - r));     // bits below the guard bit
      end
      round_up = guard & (sticky | mant[0]);
      mant_r   = mant + 25'(round_up);
      // {biased exponent, fraction} = (lsb + 149) << 23 + mant_r: a normal mantissa carries
      // its hidden bit into the exponent field, a rounding carry moves to the next binade, and
      // a subnormal that rounds up to 2^23 becomes the smallest normal, all by this one
      // addition.
      packed_v = (36'(11'(lsb + 13'sd149)) << 23) + 36'(mant_r);
      if (w_i == '0) begin
        y_o = {sign_i, 31'b0};
      end else if (packed_v >= 36'h07f800000) begin
        y_o = {sign_i, 8'hff, 23'b0};
      end else begin
        y_o = {sign_i, packed_v[30:0]};
      end
    end
  end

endmodule : omu_fp_round
