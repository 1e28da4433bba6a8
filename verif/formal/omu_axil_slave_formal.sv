// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_axil_slave_formal: formal testbench of rtl/reg/omu_axil_slave.sv (docs/formal.md).
//
// Assumed (the master's side of AXI4-Lite, the RTL's *_M_A rules): AWVALID, WVALID and
// ARVALID are low in reset, and once raised each stays high with its payload stable until
// its ready. BREADY, RREADY and the whole register bus (reg_wack_i, reg_werr_i,
// reg_rdata_i, reg_rerr_i) are free: any value in any cycle, spurious acks included.
//
// Asserted (the slave's side):
//   - AW and W handshake in the same cycle, only when both are valid
//   - one write and one read outstanding at most; B only for an accepted write, R only for
//     an accepted read (no response without request), exactly one response per request:
//     B follows the write's reg_wack_i by one cycle, R the AR handshake by one cycle
//   - BVALID/RVALID, once raised, held until BREADY/RREADY with a stable payload
//   - BRESP is SLVERR exactly when reg_werr_i came with the ack, else OKAY; RRESP is SLVERR
//     with RDATA 0 exactly when reg_rerr_i came with the read, else OKAY with reg_rdata_i.
//     The slave enforces no address rule of its own: the register file behind it decides
//     (rtl/reg/omu_regs.sv: unmapped, unaligned, read-only, partial push writes)
//   - the register bus: one request per handshake, with the AW/W/AR payload as presented;
//     WSTRB reaches the register file unchanged (the register file applies it byte by byte)
//   - progress: a request that finds its response slot free is accepted in the next cycle
//   - the RTL's own assertions, restated ("RTL X_A")
//
// Tap: omu_axil_slave_formal.ys connects tap_wr_pending_q to the DUT's register after
// flattening (Yosys 0.23 has no hierarchical references and no bind).
module omu_axil_slave_formal #(
  parameter int unsigned AddrW = 4
) (
  input logic             clk_i,
  input logic             rst_ni,
  input logic [AddrW-1:0] awaddr,
  input logic [2:0]       awprot,
  input logic             awvalid,
  input logic [31:0]      wdata,
  input logic [3:0]       wstrb,
  input logic             wvalid,
  input logic             bready,
  input logic [AddrW-1:0] araddr,
  input logic [2:0]       arprot,
  input logic             arvalid,
  input logic             rready,
  input logic             reg_wack,
  input logic             reg_werr,
  input logic [31:0]      reg_rdata,
  input logic             reg_rerr
);

  localparam logic [1:0] RespOkay   = 2'b00;
  localparam logic [1:0] RespSlvErr = 2'b10;

  logic             awready, wready, bvalid, arready, rvalid;
  logic [1:0]       bresp, rresp;
  logic [31:0]      rdata;
  logic             reg_wreq, reg_rreq;
  logic [AddrW-1:0] reg_waddr, reg_raddr;
  logic [31:0]      reg_wdata;
  logic [3:0]       reg_wstrb;

  omu_axil_slave #(
    .AddrW(AddrW)
  ) u_dut (
    .clk_i,
    .rst_ni,
    .s_axil_awaddr (awaddr),
    .s_axil_awprot (awprot),
    .s_axil_awvalid(awvalid),
    .s_axil_awready(awready),
    .s_axil_wdata  (wdata),
    .s_axil_wstrb  (wstrb),
    .s_axil_wvalid (wvalid),
    .s_axil_wready (wready),
    .s_axil_bresp  (bresp),
    .s_axil_bvalid (bvalid),
    .s_axil_bready (bready),
    .s_axil_araddr (araddr),
    .s_axil_arprot (arprot),
    .s_axil_arvalid(arvalid),
    .s_axil_arready(arready),
    .s_axil_rdata  (rdata),
    .s_axil_rresp  (rresp),
    .s_axil_rvalid (rvalid),
    .s_axil_rready (rready),
    .reg_wreq_o    (reg_wreq),
    .reg_waddr_o   (reg_waddr),
    .reg_wdata_o   (reg_wdata),
    .reg_wstrb_o   (reg_wstrb),
    .reg_wack_i    (reg_wack),
    .reg_werr_i    (reg_werr),
    .reg_rreq_o    (reg_rreq),
    .reg_raddr_o   (reg_raddr),
    .reg_rdata_i   (reg_rdata),
    .reg_rerr_i    (reg_rerr)
  );

  (* keep *) logic tap_wr_pending_q;  // the DUT's wr_pending_q (driven by the Yosys script)

  logic aw_hs, w_hs, b_hs, ar_hs, r_hs;
  assign aw_hs = awvalid && awready;
  assign w_hs  = wvalid && wready;
  assign b_hs  = bvalid && bready;
  assign ar_hs = arvalid && arready;
  assign r_hs  = rvalid && rready;

  // -------------------------------------------------------------------------------------------
  // Environment
  // -------------------------------------------------------------------------------------------
  logic f_past_valid;
  initial f_past_valid = 1'b0;
  always_ff @(posedge clk_i) f_past_valid <= 1'b1;

  always_comb begin
    if (!f_past_valid) assume (!rst_ni);
    if (!rst_ni) assume (!awvalid && !wvalid && !arvalid);
  end

  // RTL AwHold_M_A, WHold_M_A, ArHold_M_A: the master holds a request until it is accepted.
  // Assumed in the same step as the asserts that depend on them (always_comb, on registered
  // copies of the last cycle): a clocked assume would only constrain the step after.
  logic             f_aw_wait_q, f_w_wait_q, f_ar_wait_q;
  logic [AddrW-1:0] f_awaddr_q, f_araddr_q;
  logic [2:0]       f_awprot_q, f_arprot_q;
  logic [31:0]      f_wdata_q;
  logic [3:0]       f_wstrb_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_aw_wait_q <= 1'b0;
      f_w_wait_q  <= 1'b0;
      f_ar_wait_q <= 1'b0;
    end else begin
      f_aw_wait_q <= awvalid && !awready;
      f_w_wait_q  <= wvalid && !wready;
      f_ar_wait_q <= arvalid && !arready;
    end
  end

  always_ff @(posedge clk_i) begin
    f_awaddr_q <= awaddr;
    f_awprot_q <= awprot;
    f_wdata_q  <= wdata;
    f_wstrb_q  <= wstrb;
    f_araddr_q <= araddr;
    f_arprot_q <= arprot;
  end

  always_comb begin
    if (rst_ni) begin
      if (f_aw_wait_q) assume (awvalid && awaddr == f_awaddr_q && awprot == f_awprot_q);
      if (f_w_wait_q) assume (wvalid && wdata == f_wdata_q && wstrb == f_wstrb_q);
      if (f_ar_wait_q) assume (arvalid && araddr == f_araddr_q && arprot == f_arprot_q);
    end
  end

  // -------------------------------------------------------------------------------------------
  // Reference: requests outstanding and the responses they must get
  // -------------------------------------------------------------------------------------------
  logic [1:0]  f_wr_out;      // accepted writes not yet answered on B
  logic        f_wr_pending;  // accepted write waiting for reg_wack_i
  logic        f_wr_ack;      // the accepted write's reg_wack_i is now
  logic [1:0]  f_bresp;       // the B response owed
  logic [1:0]  f_rd_out;      // accepted reads not yet answered on R
  logic [31:0] f_rdata;       // the R response owed
  logic [1:0]  f_rresp;

  assign f_wr_ack = (reg_wreq || f_wr_pending) && reg_wack;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_wr_out     <= '0;
      f_wr_pending <= 1'b0;
      f_bresp      <= RespOkay;
      f_rd_out     <= '0;
      f_rdata      <= '0;
      f_rresp      <= RespOkay;
    end else begin
      f_wr_out <= f_wr_out + 2'(aw_hs) - 2'(b_hs);
      f_rd_out <= f_rd_out + 2'(ar_hs) - 2'(r_hs);
      if (reg_wreq) f_wr_pending <= 1'b1;
      if (f_wr_ack) begin
        f_wr_pending <= 1'b0;
        f_bresp      <= reg_werr ? RespSlvErr : RespOkay;
      end
      if (ar_hs) begin
        f_rdata <= reg_rerr ? 32'h0 : reg_rdata;
        f_rresp <= reg_rerr ? RespSlvErr : RespOkay;
      end
    end
  end

  // -------------------------------------------------------------------------------------------
  // Properties on the current state
  // -------------------------------------------------------------------------------------------
  always_comb begin
    if (rst_ni) begin
      // Write address and data: together, one at a time.
      ReadiesTogether_A: assert (awready == wready);
      // RTL AwWTogether_M_A (the readies rise only for AW and W both valid)
      AwWTogether_A: assert (!awready || (awvalid && wvalid));
      HandshakesTogether_A: assert (aw_hs == w_hs);
      // RTL OneWriteOutstanding_A, BMatchesWrite_A, OneReadOutstanding_A, RMatchesRead_A:
      // at most one of each outstanding, and no response without its request.
      OneWriteOutstanding_A: assert (f_wr_out <= 2'd1);
      BMatchesWrite_A: assert (!bvalid || f_wr_out == 2'd1);
      OneReadOutstanding_A: assert (f_rd_out <= 2'd1);
      RMatchesRead_A: assert (!rvalid || f_rd_out == 2'd1);
      WriteOnlyWhenFree_A: assert (!aw_hs || (f_wr_out == '0 && !bvalid));
      ReadOnlyWhenFree_A: assert (!ar_hs || (f_rd_out == '0 && !rvalid));
      // The responses owed.
      BResp_A: assert (!bvalid || bresp == f_bresp);
      RData_A: assert (!rvalid || (rdata == f_rdata && rresp == f_rresp));
      RespCodes_A: assert ((bresp == RespOkay || bresp == RespSlvErr) &&
                           (rresp == RespOkay || rresp == RespSlvErr));
      // The register bus: one request per handshake, with the payload as presented.
      WriteRequest_A: assert (reg_wreq == aw_hs);
      WritePayload_A: assert (!reg_wreq || (reg_waddr == awaddr && reg_wdata == wdata &&
                                            reg_wstrb == wstrb));
      ReadRequest_A: assert (reg_rreq == ar_hs);
      ReadPayload_A: assert (!reg_rreq || reg_raddr == araddr);
      // RTL BSlotFree_A, RSlotFree_A
      BSlotFree_A: assert (!(reg_wreq || tap_wr_pending_q) || !bvalid);
      RSlotFree_A: assert (!ar_hs || !rvalid);
      // Inductive strengthening: the slave's state as the reference sees it.
      Pending_A: assert (tap_wr_pending_q == f_wr_pending);
      WriteOutstanding_A: assert (f_wr_out == 2'(f_wr_pending || bvalid));
      ReadOutstanding_A: assert (f_rd_out == 2'(rvalid));
      WrReadyIdle_A: assert (!awready || (!f_wr_pending && !bvalid));
      ArReadyIdle_A: assert (!arready || !rvalid);
    end
    if (!rst_ni) begin
      ResetIdle_A: assert (!bvalid && !rvalid && !awready && !wready && !arready);
    end
  end

  // -------------------------------------------------------------------------------------------
  // Properties on transitions
  // -------------------------------------------------------------------------------------------
  always @(posedge clk_i) begin
    if (f_past_valid && $past(rst_ni) && rst_ni) begin
      // RTL BHold_A, RHold_A: a response holds, with its payload, until accepted.
      if ($past(bvalid && !bready)) begin
        BHold_A: assert (bvalid && $stable(bresp));
      end
      if ($past(rvalid && !rready)) begin
        RHold_A: assert (rvalid && $stable(rdata) && $stable(rresp));
      end
      // Exactly one response per request, at a fixed latency: B rises in the cycle after
      // the accepted write's reg_wack_i and only then, R in the cycle after the AR
      // handshake and only then. RTL BAfterWrite_A and RAfterRead_A are the "only then".
      BAfterAck_A: assert ($rose(bvalid) == $past(f_wr_ack));
      RAfterRead_A: assert ($rose(rvalid) == $past(ar_hs));
      // Progress: a request that finds its response slot free is taken in the next cycle.
      if ($past(awvalid && wvalid && !awready && !f_wr_pending && (!bvalid || bready))) begin
        WriteProgress_A: assert (awready && wready);
      end
      if ($past(arvalid && !arready && (!rvalid || rready))) begin
        ReadProgress_A: assert (arready);
      end
    end
  end

  // -------------------------------------------------------------------------------------------
  // Cover
  // -------------------------------------------------------------------------------------------
  logic f_b_seen_okay, f_b_seen_err;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_b_seen_okay <= 1'b0;
      f_b_seen_err  <= 1'b0;
    end else begin
      if (b_hs && bresp == RespOkay) f_b_seen_okay <= 1'b1;
      if (b_hs && bresp == RespSlvErr) f_b_seen_err <= 1'b1;
    end
  end

  always_comb begin
    if (rst_ni) begin
      WriteOkay_C: cover (b_hs && bresp == RespOkay);
      WriteSlvErr_C: cover (b_hs && bresp == RespSlvErr);
      ReadOkay_C: cover (r_hs && rresp == RespOkay && rdata != '0);
      ReadSlvErr_C: cover (r_hs && rresp == RespSlvErr);
      // a second write accepted in the cycle after the first one's B handshake
      WriteAfterOkayAndErr_C: cover (aw_hs && f_b_seen_okay && f_b_seen_err);
      // a write whose ack waits while a read completes
      ReadDuringPendingWrite_C: cover (f_wr_pending && r_hs);
      // both responses stalled at once
      BothStalled_C: cover (bvalid && !bready && rvalid && !rready);
    end
  end

  always @(posedge clk_i) begin
    if (f_past_valid && $past(rst_ni) && rst_ni) begin
      BackToBackWrites_C: cover ($past(b_hs) && aw_hs);
      BackToBackReads_C: cover ($past(r_hs) && ar_hs);
    end
  end

  logic unused_prot;
  assign unused_prot = ^{awprot, arprot};

endmodule : omu_axil_slave_formal
