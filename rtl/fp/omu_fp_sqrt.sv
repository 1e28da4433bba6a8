// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fp_sqrt: IEEE-754 binary32 square root, round to nearest even, sequential:
// digit-by-digit integer square root of the (normalized, exponent-even) mantissa shifted up
// by 28 bits, one result bit per cycle (27 bits), then one rounding step (omu_fp_round)
// with the remainder as sticky bit. As sf::sqrt in the C++ model. Equal to OctoMap's
// (float)sqrt((double)x): double rounding is innocuous for sqrt (53 >= 2 * 24 + 2).
// Special values: NaN and negative non-zero -> omu_fp_pkg::QNaN, +-0 -> +-0, +Inf -> +Inf.
//
// Handshake: start_i (one cycle, while !busy_o) loads a_i; busy_o stays high until the result
// is in y_o, which then holds until the next start_i: 28 cycles (27 root bits, 1 rounding
// step) for positive finite operands; special values are ready after the start_i edge.
// clr_i returns the unit to its reset state (busy_o low, y_o 0) at the next edge, a start_i
// in the same cycle included.
`include "omu_assert.svh"

module omu_fp_sqrt (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        clr_i,     // synchronous clear: abandons an operation in progress
  input  logic        start_i,
  input  logic [31:0] a_i,
  output logic        busy_o,
  output logic [31:0] y_o
);

  localparam int unsigned RootBits = 27;

  logic               a_nan, a_inf, a_zero;
  omu_fp_pkg::norm_t  na;
  logic [24:0]        m_even;       // significand with the exponent made even
  logic signed [11:0] q_even;

  // Operand decode: only evaluated with start_i, 0 otherwise (operand isolation: the operand
  // is only used in that cycle).
  always_comb begin
    a_nan  = 1'b0;
    a_inf  = 1'b0;
    a_zero = 1'b0;
    na     = '0;
    m_even = '0;
    q_even = '0;
    if (start_i) begin
      a_nan  = omu_fp_pkg::is_nan(a_i);
      a_inf  = omu_fp_pkg::is_inf(a_i);
      a_zero = omu_fp_pkg::is_zero(a_i);
      na     = omu_fp_pkg::normalize(a_i);
      if (na.q[0]) begin
        m_even = {na.sig, 1'b0};
        q_even = na.q - 12'sd1;
      end else begin
        m_even = {1'b0, na.sig};
        q_even = na.q;
      end
    end
  end

  logic        busy_d, busy_q;
  logic [4:0]  cnt_d, cnt_q;
  logic [53:0] x_d, x_q;      // radicand, consumed two bits per step from the top
  logic [29:0] rem_d, rem_q;   // <= 2 * root < 2^28
  logic [RootBits-1:0] root_d, root_q;
  logic signed [11:0] qexp_d, qexp_q;
  logic [31:0] y_d, y_q;
  logic [31:0] rounded;
  logic [31:0] rem_sh, trial;  // 4 * rem + next two radicand bits, 4 * root + 1

  assign rem_sh = {rem_q, x_q[53:52]};
  assign trial  = {3'b0, root_q, 2'b01};

  // The rounding step is only used in the last cycle of an operation (busy, count 0).
  logic round_en;
  assign round_en = busy_q && (cnt_q == '0);

  omu_fp_round u_round (
    .en_i   (round_en),
    .sign_i (1'b0),
    .q_i    (qexp_q),
    .w_i    ({36'b0, root_q, rem_q != '0}),
    .y_o    (rounded)
  );

  always_comb begin
    busy_d = busy_q;
    cnt_d  = cnt_q;
    x_d    = x_q;
    rem_d  = rem_q;
    root_d = root_q;
    qexp_d = qexp_q;
    y_d    = y_q;
    if (start_i) begin
      if (a_nan || (a_i[31] && !a_zero)) begin
        y_d = omu_fp_pkg::QNaN;
      end else if (a_zero || a_inf) begin
        y_d = a_i;
      end else begin
        busy_d = 1'b1;
        cnt_d  = 5'(RootBits);
        x_d    = {1'b0, m_even, 28'b0};
        rem_d  = '0;
        root_d = '0;
        // root = floor(sqrt(m_even * 2^28)); value = root * 2^((q_even - 28) / 2)
        qexp_d = (q_even - 12'sd28) >>> 1;
        qexp_d = qexp_d - 12'sd1;  // the sticky bit below the root's LSB
      end
    end else if (busy_q) begin
      if (cnt_q != '0) begin
        x_d = {x_q[51:0], 2'b00};
        if (rem_sh >= trial) begin
          rem_d  = 30'(rem_sh - trial);
          root_d = {root_q[RootBits-2:0], 1'b1};
        end else begin
          rem_d  = 30'(rem_sh);
          root_d = {root_q[RootBits-2:0], 1'b0};
        end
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

  always_ff @(posedge clk_i) begin
    x_q    <= x_d;
    rem_q  <= rem_d;
    root_q <= root_d;
    qexp_q <= qexp_d;
  end

  assign busy_o = busy_q;
  assign y_o    = y_q;

  `OMU_ASSERT(NoStartWhileBusy_A, !(start_i && busy_q))

endmodule : omu_fp_sqrt
