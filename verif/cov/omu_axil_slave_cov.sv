// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Cover points of omu_axil_slave (coverage build only, docs/coverage.md), bound into every
// omu_axil_slave. The slave has no state enum: its write channel is in one of four states,
// {bvalid_q, wr_pending_q, wr_ready_q} = 000 idle, 001 ready (awready/wready up), 010 pending
// (accepted, waiting for reg_wack_i), 100 response (bvalid); its read channel in one of three,
// {rvalid_q, ar_ready_q} = 00 idle, 01 ready, 10 response. The other combinations are
// unreachable (the formal proof of the slave, docs/formal.md, keeps the slots exclusive). The
// points: each state and each transition of both channels (from the _q and _d signals),
// SLVERR on each channel, partial strobes, and the condition of each assertion of
// omu_axil_slave.sv.
`include "omu_cov.svh"

module omu_axil_slave_cov (
  input logic        clk_i,
  input logic        rst_ni,
  input logic        wr_ready_q,
  input logic        wr_ready_d,
  input logic        wr_pending_q,
  input logic        wr_pending_d,
  input logic        bvalid_q,
  input logic        bvalid_d,
  input logic        ar_ready_q,
  input logic        ar_ready_d,
  input logic        rvalid_q,
  input logic        rvalid_d,
  input logic        wr_hs,
  input logic        ar_hs,
  input logic        reg_wack_i,
  input logic        reg_werr_i,
  input logic        reg_rerr_i,
  input logic        s_axil_awvalid,
  input logic        s_axil_awready,
  input logic        s_axil_wvalid,
  input logic        s_axil_wready,
  input logic [3:0]  s_axil_wstrb,
  input logic        s_axil_bvalid,
  input logic        s_axil_bready,
  input logic        s_axil_arvalid,
  input logic        s_axil_arready,
  input logic        s_axil_rvalid,
  input logic        s_axil_rready,
  input logic [31:0] n_aw_q,
  input logic [31:0] n_b_q,
  input logic [31:0] n_ar_q,
  input logic [31:0] n_r_q
);

  localparam logic [2:0] WIdle = 3'b000, WReady = 3'b001, WPend = 3'b010, WResp = 3'b100;
  localparam logic [1:0] RIdle = 2'b00, RReady = 2'b01, RResp = 2'b10;

  logic [2:0] w_q, w_d;
  logic [1:0] r_q, r_d;
  assign w_q = {bvalid_q, wr_pending_q, wr_ready_q};
  assign w_d = {bvalid_d, wr_pending_d, wr_ready_d};
  assign r_q = {rvalid_q, ar_ready_q};
  assign r_d = {rvalid_d, ar_ready_d};

  // Write channel: states and transitions
  `OMU_COVER(C_WIdle,       w_q == WIdle)
  `OMU_COVER(C_WReady,      w_q == WReady)
  `OMU_COVER(C_WPend,       w_q == WPend)
  `OMU_COVER(C_WResp,       w_q == WResp)
  `OMU_COVER(C_TWIdleIdle,  w_q == WIdle && w_d == WIdle)
  `OMU_COVER(C_TWIdleReady, w_q == WIdle && w_d == WReady)
  `OMU_COVER(C_TWReadyResp, w_q == WReady && w_d == WResp)
  `OMU_COVER(C_TWReadyPend, w_q == WReady && w_d == WPend)
  `OMU_COVER(C_TWPendPend,  w_q == WPend && w_d == WPend)
  `OMU_COVER(C_TWPendResp,  w_q == WPend && w_d == WResp)
  `OMU_COVER(C_TWRespResp,  w_q == WResp && w_d == WResp)
  `OMU_COVER(C_TWRespIdle,  w_q == WResp && w_d == WIdle)
  `OMU_COVER(C_TWRespReady, w_q == WResp && w_d == WReady)
  // Read channel: states and transitions
  `OMU_COVER(C_RIdle,       r_q == RIdle)
  `OMU_COVER(C_RReady,      r_q == RReady)
  `OMU_COVER(C_RResp,       r_q == RResp)
  `OMU_COVER(C_TRIdleIdle,  r_q == RIdle && r_d == RIdle)
  `OMU_COVER(C_TRIdleReady, r_q == RIdle && r_d == RReady)
  `OMU_COVER(C_TRReadyResp, r_q == RReady && r_d == RResp)
  `OMU_COVER(C_TRRespResp,  r_q == RResp && r_d == RResp)
  `OMU_COVER(C_TRRespIdle,  r_q == RResp && r_d == RIdle)
  `OMU_COVER(C_TRRespReady, r_q == RResp && r_d == RReady)

  // Responses and strobes
  `OMU_COVER(C_WriteSlvErr,     (wr_hs || wr_pending_q) && reg_wack_i && reg_werr_i)
  `OMU_COVER(C_ReadSlvErr,      ar_hs && reg_rerr_i)
  `OMU_COVER(C_PartialStrobe,   wr_hs && s_axil_wstrb != 4'hf)
  `OMU_COVER(C_AwBeforeW,       s_axil_awvalid && !s_axil_wvalid)
  `OMU_COVER(C_WBeforeAw,       s_axil_wvalid && !s_axil_awvalid)
  `OMU_COVER(C_ReadAndWriteTogether, wr_hs && ar_hs)

  // Conditions of the assertions of omu_axil_slave.sv
  `OMU_COVER(C_BHold,           s_axil_bvalid && !s_axil_bready)
  `OMU_COVER(C_RHold,           s_axil_rvalid && !s_axil_rready)
  `OMU_COVER(C_BAfterWrite,     $rose(s_axil_bvalid))
  `OMU_COVER(C_RAfterRead,      $rose(s_axil_rvalid))
  `OMU_COVER(C_BSlotFree,       wr_hs || wr_pending_q)
  `OMU_COVER(C_RSlotFree,       ar_hs)
  `OMU_COVER(C_AckOnlyInFlight, reg_wack_i)
  `OMU_COVER(C_AwWTogether_M,   wr_ready_q)
  `OMU_COVER(C_AwEqualsW,       s_axil_awvalid && s_axil_awready && s_axil_wvalid && s_axil_wready)
  `OMU_COVER(C_OneWriteOutstanding, (n_aw_q - n_b_q) == 32'd1)
  `OMU_COVER(C_BMatchesWrite,   s_axil_bvalid)
  `OMU_COVER(C_OneReadOutstanding, (n_ar_q - n_r_q) == 32'd1)
  `OMU_COVER(C_RMatchesRead,    s_axil_rvalid)
  `OMU_COVER(C_AwHold_M,        s_axil_awvalid && !s_axil_awready)
  `OMU_COVER(C_WHold_M,         s_axil_wvalid && !s_axil_wready)
  `OMU_COVER(C_ArHold_M,        s_axil_arvalid && !s_axil_arready)

endmodule : omu_axil_slave_cov

bind omu_axil_slave omu_axil_slave_cov u_cov (.*);
