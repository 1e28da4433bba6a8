// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fp_le_sq: le_o = (s <= m * m), exactly, for a float32 s >= 0 (+0, positive, +Inf;
// NaN gives 0) and a finite float32 m > 0. Combinational. This is OctoMap's max-range test
// sqrt((double)s) <= (double)m with s = the float norm_sq of (p - origin): the double square
// root of a float cannot round onto m unless s <= m * m (see docs/ray_caster.md).
module omu_fp_le_sq (
  input  logic [31:0] s_i,
  input  logic [31:0] m_i,
  output logic        le_o
);

  logic [4:0]  lzs, lzm;
  logic [23:0] ms, mm;
  logic signed [11:0] qs, qm, q2, qs48;
  logic [47:0] m2, s48;

  always_comb begin
    lzs = '0;
    lzm = '0;
    for (int k = 0; k < 23; k++) begin
      if (s_i[k]) lzs = 5'(22 - k);
      if (m_i[k]) lzm = 5'(22 - k);
    end
    if (s_i[30:23] != '0) begin
      ms = {1'b1, s_i[22:0]};
      qs = $signed({4'b0, s_i[30:23]}) - 12'sd150;
    end else begin
      ms = {s_i[22:0], 1'b0} << lzs;
      qs = -12'sd150 - $signed({7'b0, lzs});
    end
    if (m_i[30:23] != '0) begin
      mm = {1'b1, m_i[22:0]};
      qm = $signed({4'b0, m_i[30:23]}) - 12'sd150;
    end else begin
      mm = {m_i[22:0], 1'b0} << lzm;
      qm = -12'sd150 - $signed({7'b0, lzm});
    end
    m2 = mm * mm;          // [2^46, 2^48)
    q2 = qm <<< 1;
    if (!m2[47]) begin
      m2 = m2 << 1;
      q2 = q2 - 12'sd1;
    end
    s48  = {ms, 24'b0};
    qs48 = qs - 12'sd24;
    if (s_i[30:23] == 8'hff) begin
      le_o = 1'b0;         // +Inf, NaN
    end else if (s_i[30:0] == '0) begin
      le_o = 1'b1;
    end else if (qs48 != q2) begin
      le_o = qs48 < q2;
    end else begin
      le_o = s48 <= m2;
    end
  end

endmodule : omu_fp_le_sq
