// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_axil_slave: AXI4-Lite slave (32-bit data) in front of a simple register bus. It owns
// the AXI handshakes; the register file behind it (omu_regs) owns decode and storage.
//
// Behaviour
//   - Every AXI output is a flip-flop: there is no combinational path from any input to any
//     output. awready/wready and arready are registered one-cycle pulses raised after the
//     request was seen, as in verilog-axi's axil_ram.
//   - A write is accepted only when AW and W are both valid and the B slot is free: no B
//     response waiting and no write in flight. AW and W handshake in the same cycle.
//     Masters may present AW and W in either order; AXI forbids waiting for awready before
//     raising wvalid (or the reverse), so one waiting for the other never deadlocks.
//   - A read is accepted when AR is valid and the R slot will be free.
//   - One write and one read are in flight at a time, independently of each other. A
//     write takes >= 2 cycles from awvalid & wvalid to bvalid, a read 2 cycles from
//     arvalid to rvalid; back-to-back transfers of one kind run every 2 cycles (a write
//     whose reg_wack_i comes later takes that much longer).
//   - Prot bits are ignored (no secure or privileged distinction).
//
// AXI ports (a transfer is valid & ready at a rising edge of clk_i)
//   s_axil_aw*, s_axil_w*, s_axil_ar*   requests: the master holds valid and payload until
//                                       ready (AXI rule, checked by the *Hold_M_A asserts)
//   s_axil_b*, s_axil_r*                responses: bvalid/rvalid never wait for bready/rready;
//                                       valid and payload hold until ready (BHold_A, RHold_A)
//
// Register bus (to the register file; all in the clk_i domain)
//   reg_wreq_o            one-cycle write request, in the cycle of the AW/W handshake, with
//   reg_waddr_o, reg_wdata_o, reg_wstrb_o   (the AW/W payload, valid with reg_wreq_o only)
//   reg_wack_i            completes the write: in the cycle of reg_wreq_o or any later cycle
//                         (a push waiting for the hardware); the B slot stays busy until then
//   reg_werr_i            with reg_wack_i: answer SLVERR instead of OKAY
//   reg_rreq_o            one-cycle read request, in the cycle of the AR handshake, with
//   reg_raddr_o           (the AR address, valid with reg_rreq_o only)
//   reg_rdata_i, reg_rerr_i   read data and SLVERR, same cycle as reg_rreq_o (combinational
//                         in the register file; registered here into R)
`include "omu_assert.svh"

module omu_axil_slave #(
  parameter int unsigned AddrW = 12
) (
  input  logic             clk_i,
  input  logic             rst_ni,

  // AXI4-Lite slave
  input  logic [AddrW-1:0] s_axil_awaddr,
  input  logic [2:0]       s_axil_awprot,
  input  logic             s_axil_awvalid,
  output logic             s_axil_awready,
  input  logic [31:0]      s_axil_wdata,
  input  logic [3:0]       s_axil_wstrb,
  input  logic             s_axil_wvalid,
  output logic             s_axil_wready,
  output logic [1:0]       s_axil_bresp,
  output logic             s_axil_bvalid,
  input  logic             s_axil_bready,
  input  logic [AddrW-1:0] s_axil_araddr,
  input  logic [2:0]       s_axil_arprot,
  input  logic             s_axil_arvalid,
  output logic             s_axil_arready,
  output logic [31:0]      s_axil_rdata,
  output logic [1:0]       s_axil_rresp,
  output logic             s_axil_rvalid,
  input  logic             s_axil_rready,

  // Register bus
  output logic             reg_wreq_o,
  output logic [AddrW-1:0] reg_waddr_o,
  output logic [31:0]      reg_wdata_o,
  output logic [3:0]       reg_wstrb_o,
  input  logic             reg_wack_i,
  input  logic             reg_werr_i,
  output logic             reg_rreq_o,
  output logic [AddrW-1:0] reg_raddr_o,
  input  logic [31:0]      reg_rdata_i,
  input  logic             reg_rerr_i
);

  localparam logic [1:0] RespOkay   = 2'b00;
  localparam logic [1:0] RespSlvErr = 2'b10;

  // -------------------------------------------------------------------------------------------
  // Write channel
  // -------------------------------------------------------------------------------------------
  logic       wr_ready_d, wr_ready_q;    // drives awready and wready
  logic       wr_pending_d, wr_pending_q;  // accepted, waiting for reg_wack_i
  logic       bvalid_d, bvalid_q;
  logic [1:0] bresp_d, bresp_q;
  logic       wr_hs;                     // AW and W handshake now

  assign wr_hs = wr_ready_q & s_axil_awvalid & s_axil_wvalid;

  always_comb begin
    // Raise the readies for one cycle once AW and W are both waiting and the B slot is free
    // after this edge. With a write in flight (wr_ready_q, wr_pending_q) no reg_wack_i can
    // arrive from an earlier write, so the slot is free when B is idle or leaves now.
    wr_ready_d = s_axil_awvalid & s_axil_wvalid & !wr_ready_q & !wr_pending_q &
                 (!bvalid_q | s_axil_bready);
    wr_pending_d = wr_pending_q;
    bvalid_d     = bvalid_q & !s_axil_bready;
    bresp_d      = bresp_q;
    if (wr_hs) wr_pending_d = 1'b1;
    if ((wr_hs | wr_pending_q) & reg_wack_i) begin
      wr_pending_d = 1'b0;
      bvalid_d     = 1'b1;
      bresp_d      = reg_werr_i ? RespSlvErr : RespOkay;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wr_ready_q   <= 1'b0;
      wr_pending_q <= 1'b0;
      bvalid_q     <= 1'b0;
      bresp_q      <= RespOkay;
    end else begin
      wr_ready_q   <= wr_ready_d;
      wr_pending_q <= wr_pending_d;
      bvalid_q     <= bvalid_d;
      bresp_q      <= bresp_d;
    end
  end

  assign s_axil_awready = wr_ready_q;
  assign s_axil_wready  = wr_ready_q;
  assign s_axil_bvalid  = bvalid_q;
  assign s_axil_bresp   = bresp_q;

  assign reg_wreq_o  = wr_hs;
  assign reg_waddr_o = s_axil_awaddr;
  assign reg_wdata_o = s_axil_wdata;
  assign reg_wstrb_o = s_axil_wstrb;

  // -------------------------------------------------------------------------------------------
  // Read channel
  // -------------------------------------------------------------------------------------------
  logic        ar_ready_d, ar_ready_q;
  logic        rvalid_d, rvalid_q;
  logic [31:0] rdata_d, rdata_q;
  logic [1:0]  rresp_d, rresp_q;
  logic        ar_hs;

  assign ar_hs = ar_ready_q & s_axil_arvalid;

  always_comb begin
    ar_ready_d = s_axil_arvalid & !ar_ready_q & (!rvalid_q | s_axil_rready);
    rvalid_d   = rvalid_q & !s_axil_rready;
    rdata_d    = rdata_q;
    rresp_d    = rresp_q;
    if (ar_hs) begin
      rvalid_d = 1'b1;
      rdata_d  = reg_rerr_i ? 32'h0 : reg_rdata_i;
      rresp_d  = reg_rerr_i ? RespSlvErr : RespOkay;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ar_ready_q <= 1'b0;
      rvalid_q   <= 1'b0;
      rdata_q    <= '0;
      rresp_q    <= RespOkay;
    end else begin
      ar_ready_q <= ar_ready_d;
      rvalid_q   <= rvalid_d;
      rdata_q    <= rdata_d;
      rresp_q    <= rresp_d;
    end
  end

  assign s_axil_arready = ar_ready_q;
  assign s_axil_rvalid  = rvalid_q;
  assign s_axil_rdata   = rdata_q;
  assign s_axil_rresp   = rresp_q;

  assign reg_rreq_o  = ar_hs;
  assign reg_raddr_o = s_axil_araddr;

  logic unused_prot;
  assign unused_prot = ^{s_axil_awprot, s_axil_arprot};

  // -------------------------------------------------------------------------------------------
  // Assertions
  // -------------------------------------------------------------------------------------------
  // Responses: valid and payload hold until ready.
  `OMU_ASSERT(BHold_A, s_axil_bvalid && !s_axil_bready |=>
                       s_axil_bvalid && $stable(s_axil_bresp))
  `OMU_ASSERT(RHold_A, s_axil_rvalid && !s_axil_rready |=>
                       s_axil_rvalid && $stable(s_axil_rdata) && $stable(s_axil_rresp))
  // No response without a request: B only for an accepted write, R only for an accepted read.
  `OMU_ASSERT(BAfterWrite_A, $rose(s_axil_bvalid) |-> $past(wr_hs || wr_pending_q))
  `OMU_ASSERT(RAfterRead_A, $rose(s_axil_rvalid) |-> $past(ar_hs))
  // The slot is free when a response is produced; acks only for a write in flight.
  `OMU_ASSERT(BSlotFree_A, (wr_hs || wr_pending_q) |-> !bvalid_q)
  `OMU_ASSERT(RSlotFree_A, ar_hs |-> !rvalid_q)
  `OMU_ASSERT(AckOnlyInFlight_A, reg_wack_i |-> (wr_hs || wr_pending_q))
  // AW and W handshake together: the master keeps both valid while the readies are up.
  `OMU_ASSERT(AwWTogether_M_A, wr_ready_q |-> (s_axil_awvalid && s_axil_wvalid))

`ifndef SYNTHESIS
  // Transfer counts (simulation only): every B answers exactly one AW/W pair and every R
  // exactly one AR, with at most one of each outstanding.
  logic [31:0] n_aw_q, n_w_q, n_b_q, n_ar_q, n_r_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      n_aw_q <= '0;
      n_w_q  <= '0;
      n_b_q  <= '0;
      n_ar_q <= '0;
      n_r_q  <= '0;
    end else begin
      n_aw_q <= n_aw_q + 32'(s_axil_awvalid && s_axil_awready);
      n_w_q  <= n_w_q + 32'(s_axil_wvalid && s_axil_wready);
      n_b_q  <= n_b_q + 32'(s_axil_bvalid && s_axil_bready);
      n_ar_q <= n_ar_q + 32'(s_axil_arvalid && s_axil_arready);
      n_r_q  <= n_r_q + 32'(s_axil_rvalid && s_axil_rready);
    end
  end
  `OMU_ASSERT(AwEqualsW_A, n_aw_q == n_w_q)
  `OMU_ASSERT(OneWriteOutstanding_A, (n_aw_q - n_b_q) <= 32'd1)
  `OMU_ASSERT(BMatchesWrite_A, s_axil_bvalid |-> (n_aw_q - n_b_q) == 32'd1)
  `OMU_ASSERT(OneReadOutstanding_A, (n_ar_q - n_r_q) <= 32'd1)
  `OMU_ASSERT(RMatchesRead_A, s_axil_rvalid |-> (n_ar_q - n_r_q) == 32'd1)
`endif

  // Master side (AXI rules this slave relies on): requests hold until accepted.
  `OMU_ASSERT(AwHold_M_A, s_axil_awvalid && !s_axil_awready |=>
                          s_axil_awvalid && $stable(s_axil_awaddr))
  `OMU_ASSERT(WHold_M_A, s_axil_wvalid && !s_axil_wready |=>
                         s_axil_wvalid && $stable(s_axil_wdata) && $stable(s_axil_wstrb))
  `OMU_ASSERT(ArHold_M_A, s_axil_arvalid && !s_axil_arready |=>
                          s_axil_arvalid && $stable(s_axil_araddr))

endmodule : omu_axil_slave
