// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fp_div: IEEE-754 binary32 division y = a / b, round to nearest even, sequential:
// restoring division, one quotient bit per cycle (27 bits: 24 + guard + 2), then one rounding
// step (omu_fp_round) with the remainder as sticky bit. As sf::div in the C++ model.
// Special values (NaN, 0/0, Inf/Inf -> omu_fp_pkg::QNaN; x/0, Inf/x -> Inf; 0/x, x/Inf -> 0)
// and subnormal operands (normalized first, omu_fp_pkg::normalize) are handled.
//
// Handshake: start_i (one cycle, while !busy_o) loads a_i/b_i; busy_o stays high until the
// result is in y_o, which then holds until the next start_i. busy_o is high for 28 cycles
// after start_i (27 quotient bits, 1 rounding step) for finite non-zero operands; special
// values are ready after the start_i edge (busy_o stays low). clr_i returns the unit to its
// reset state (busy_o low, y_o 0) at the next edge, a start_i in the same cycle included.
`include "omu_assert.svh"

module omu_fp_div (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        clr_i,     // synchronous clear: abandons an operation in progress
  input  logic        start_i,
  input  logic [31:0] a_i,
  input  logic [31:0] b_i,
  output logic        busy_o,
  output logic [31:0] y_o
);

  localparam int unsigned QuoBits = 27;

  // Operand decode (combinational, from the inputs at start_i; only evaluated with start_i,
  // 0 otherwise: operand isolation, the operands are only used in that cycle)
  logic              s, a_nan, b_nan, a_inf, b_inf, a_zero, b_zero;
  omu_fp_pkg::norm_t na, nb;

  always_comb begin
    s      = 1'b0;
    a_nan  = 1'b0;
    b_nan  = 1'b0;
    a_inf  = 1'b0;
    b_inf  = 1'b0;
    a_zero = 1'b0;
    b_zero = 1'b0;
    na     = '0;
    nb     = '0;
    if (start_i) begin
      s      = a_i[31] ^ b_i[31];
      a_nan  = omu_fp_pkg::is_nan(a_i);
      b_nan  = omu_fp_pkg::is_nan(b_i);
      a_inf  = omu_fp_pkg::is_inf(a_i);
      b_inf  = omu_fp_pkg::is_inf(b_i);
      a_zero = omu_fp_pkg::is_zero(a_i);
      b_zero = omu_fp_pkg::is_zero(b_i);
      na     = omu_fp_pkg::normalize(a_i);
      nb     = omu_fp_pkg::normalize(b_i);
    end
  end

  // Iteration state
  logic        busy_d, busy_q;
  logic [4:0]  cnt_d, cnt_q;
  logic [24:0] rem_d, rem_q;   // < 2 * divisor
  logic [23:0] div_d, div_q;
  logic [QuoBits-1:0] quo_d, quo_q;
  logic        sign_d, sign_q;
  logic signed [11:0] qexp_d, qexp_q;
  logic [31:0] y_d, y_q;
  logic [31:0] rounded;
  logic        bit_q;

  assign bit_q = rem_q >= {1'b0, div_q};

  // The rounding step is only used in the last cycle of an operation (busy, count 0).
  logic round_en;
  assign round_en = busy_q && (cnt_q == '0);

  omu_fp_round u_round (
    .en_i   (round_en),
    .sign_i (sign_q),
    .q_i    (qexp_q),
    .w_i    ({36'b0, quo_q, rem_q != '0}),
    .y_o    (rounded)
  );

  always_comb begin
    busy_d = busy_q;
    cnt_d  = cnt_q;
    rem_d  = rem_q;
    div_d  = div_q;
    quo_d  = quo_q;
    sign_d = sign_q;
    qexp_d = qexp_q;
    y_d    = y_q;
    if (start_i) begin
      sign_d = s;
      if (a_nan || b_nan || (a_inf && b_inf) || (a_zero && b_zero)) begin
        y_d = omu_fp_pkg::QNaN;
      end else if (a_inf || b_zero) begin
        y_d = {s, 31'h7f800000};
      end else if (b_inf || a_zero) begin
        y_d = {s, 31'b0};
      end else begin
        busy_d = 1'b1;
        cnt_d  = 5'(QuoBits);
        rem_d  = {1'b0, na.sig};
        div_d  = nb.sig;
        quo_d  = '0;
        qexp_d = na.q - nb.q - 12'sd27;
      end
    end else if (busy_q) begin
      if (cnt_q != '0) begin
        quo_d = {quo_q[QuoBits-2:0], bit_q};
        rem_d = (bit_q ? rem_q - {1'b0, div_q} : rem_q) << 1;
        cnt_d = cnt_q - 5'd1;
      end else begin
        y_d    = rounded;
        busy_d = 1'b0;
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q <= 1'b0;
      cnt_q  <= '0;
      y_q    <= '0;
    end else if (clr_i) begin
      busy_q <= 1'b0;
      cnt_q  <= '0;
      y_q    <= '0;
    end else begin
      busy_q <= busy_d;
      cnt_q  <= cnt_d;
      y_q    <= y_d;
    end
  end

  // Datapath: no reset needed.
  always_ff @(posedge clk_i) begin
    rem_q  <= rem_d;
    div_q  <= div_d;
    quo_q  <= quo_d;
    sign_q <= sign_d;
    qexp_q <= qexp_d;
  end

  assign busy_o = busy_q;
  assign y_o    = y_q;

  `OMU_ASSERT(NoStartWhileBusy_A, !(start_i && busy_q))

endmodule : omu_fp_div
