// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fp_le_sq: le_o = (s <= m * m), exactly, for a float32 s >= 0 (+0, positive, +Inf;
// NaN gives 0) and a finite float32 m > 0. Combinational. This is OctoMap's max-range test
// sqrt((double)s) <= (double)m with s = the float norm_sq of (p - origin): the double square
// root of a float cannot round onto m unless s <= m * m (see docs/ray_caster.md).
// en_i low: le_o is 0 and the unit evaluates nothing (operand isolation: the ray caster
// enables it only in the front-end state that uses its result).
module omu_fp_le_sq (
  input  logic        en_i,
  input  logic [31:0] s_i,
  input  logic [31:0] m_i,
  output logic        le_o
);

  omu_fp_pkg::norm_t  ns, nm;
  logic signed [11:0] q2, qs48;
  logic [47:0]        m2, s48;

  always_comb begin
    ns   = '0;
    nm   = '0;
    m2   = '0;
    q2   = '0;
    s48  = '0;
    qs48 = '0;
    le_o = 1'b0;
    if (en_i) begin
      ns = omu_fp_pkg::normalize(s_i);
      nm = omu_fp_pkg::normalize(m_i);
      m2 = nm.sig * nm.sig;  // [2^46, 2^48)
      q2 = nm.q <<< 1;
      if (!m2[47]) begin
        m2 = m2 << 1;
        q2 = q2 - 12'sd1;
      end
      s48  = {ns.sig, 24'b0};
      qs48 = ns.q - 12'sd24;
      if (omu_fp_pkg::is_inf_or_nan(s_i)) begin
        le_o = 1'b0;         // +Inf, NaN
      end else if (omu_fp_pkg::is_zero(s_i)) begin
        le_o = 1'b1;
      end else if (qs48 != q2) begin
        le_o = qs48 < q2;
      end else begin
        le_o = s48 <= m2;
      end
    end
  end

endmodule : omu_fp_le_sq
