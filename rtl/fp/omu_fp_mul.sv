// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fp_mul: IEEE-754 binary32 multiplication y = a * b, round to nearest even,
// combinational. NaN in, Inf * 0 -> NaN (0x7fc00000); Inf * x -> signed Inf; the exact
// 48-bit mantissa product is rounded once (omu_fp_round). As sf::mul in the C++ model.
module omu_fp_mul (
  input  logic [31:0] a_i,
  input  logic [31:0] b_i,
  output logic [31:0] y_o
);

  localparam logic [31:0] QNaN = 32'h7fc00000;

  logic        s, a_nan, b_nan, a_inf, b_inf, a_zero, b_zero;
  logic [7:0]  ea, eb;
  logic [47:0] prod;
  logic signed [11:0] q;
  logic [31:0] rounded;

  always_comb begin
    s      = a_i[31] ^ b_i[31];
    a_nan  = (a_i[30:23] == 8'hff) && (a_i[22:0] != '0);
    b_nan  = (b_i[30:23] == 8'hff) && (b_i[22:0] != '0);
    a_inf  = (a_i[30:0] == 31'h7f800000);
    b_inf  = (b_i[30:0] == 31'h7f800000);
    a_zero = (a_i[30:0] == '0);
    b_zero = (b_i[30:0] == '0);
    ea     = a_i[30:23];
    eb     = b_i[30:23];
    prod   = {ea != '0, a_i[22:0]} * {eb != '0, b_i[22:0]};
    q      = $signed({4'b0, (ea != '0) ? ea : 8'd1}) + $signed({4'b0, (eb != '0) ? eb : 8'd1})
             - 12'sd300;
  end

  omu_fp_round u_round (
    .sign_i (s),
    .q_i    (q),
    .w_i    ({16'b0, prod}),
    .y_o    (rounded)
  );

  always_comb begin
    if (a_nan || b_nan || (a_inf && b_zero) || (a_zero && b_inf)) begin
      y_o = QNaN;
    end else if (a_inf || b_inf) begin
      y_o = {s, 31'h7f800000};
    end else if (prod == '0) begin
      y_o = {s, 31'b0};
    end else begin
      y_o = rounded;
    end
  end

endmodule : omu_fp_mul
