// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_top_gls: the gate-level simulation of the whole accelerator, as omu_pe_gls does it for
// the PE (verif/gls/omu_pe_gls.sv): the RTL omu_top (u_rtl) and the generic netlist of
// make synth's generic flow of omu_top (u_gl, module omu_top_gl, scripts/gls_netlist.sh) on
// the same inputs. The outputs are the netlist's; at every rising edge of clk_i every AXI4-Lite
// output of u_rtl is compared with u_gl's, and the first cycle with a difference names each
// output that differs ($error, which fails the run). Both sides use the SRAM model
// omu_sram_1rw_macro.sv (OMU_SRAM_BLACKBOX), so their SRAMs start with the same contents.
//   gls_cycles_o      rising edges compared so far
//   gls_mismatches_o  rising edges at which at least one output differed
// Simulation only; the netlist is synthesized at omu_top's default parameters.
module omu_top_gls (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic [11:0] s_axil_awaddr,
  input  logic [2:0]  s_axil_awprot,
  input  logic        s_axil_awvalid,
  output logic        s_axil_awready,
  input  logic [31:0] s_axil_wdata,
  input  logic [3:0]  s_axil_wstrb,
  input  logic        s_axil_wvalid,
  output logic        s_axil_wready,
  output logic [1:0]  s_axil_bresp,
  output logic        s_axil_bvalid,
  input  logic        s_axil_bready,
  input  logic [11:0] s_axil_araddr,
  input  logic [2:0]  s_axil_arprot,
  input  logic        s_axil_arvalid,
  output logic        s_axil_arready,
  output logic [31:0] s_axil_rdata,
  output logic [1:0]  s_axil_rresp,
  output logic        s_axil_rvalid,
  input  logic        s_axil_rready,
  output logic [63:0] gls_cycles_o,
  output logic [63:0] gls_mismatches_o
);

  logic        rtl_s_axil_awready;
  logic        rtl_s_axil_wready;
  logic [1:0]  rtl_s_axil_bresp;
  logic        rtl_s_axil_bvalid;
  logic        rtl_s_axil_arready;
  logic [31:0] rtl_s_axil_rdata;
  logic [1:0]  rtl_s_axil_rresp;
  logic        rtl_s_axil_rvalid;

  omu_top u_rtl (
    .clk_i,
    .rst_ni,
    .s_axil_awaddr   (s_axil_awaddr),
    .s_axil_awprot   (s_axil_awprot),
    .s_axil_awvalid  (s_axil_awvalid),
    .s_axil_awready  (rtl_s_axil_awready),
    .s_axil_wdata    (s_axil_wdata),
    .s_axil_wstrb    (s_axil_wstrb),
    .s_axil_wvalid   (s_axil_wvalid),
    .s_axil_wready   (rtl_s_axil_wready),
    .s_axil_bresp    (rtl_s_axil_bresp),
    .s_axil_bvalid   (rtl_s_axil_bvalid),
    .s_axil_bready   (s_axil_bready),
    .s_axil_araddr   (s_axil_araddr),
    .s_axil_arprot   (s_axil_arprot),
    .s_axil_arvalid  (s_axil_arvalid),
    .s_axil_arready  (rtl_s_axil_arready),
    .s_axil_rdata    (rtl_s_axil_rdata),
    .s_axil_rresp    (rtl_s_axil_rresp),
    .s_axil_rvalid   (rtl_s_axil_rvalid),
    .s_axil_rready   (s_axil_rready)
  );

  omu_top_gl u_gl (
    .clk_i,
    .rst_ni,
    .s_axil_awaddr,
    .s_axil_awprot,
    .s_axil_awvalid,
    .s_axil_awready,
    .s_axil_wdata,
    .s_axil_wstrb,
    .s_axil_wvalid,
    .s_axil_wready,
    .s_axil_bresp,
    .s_axil_bvalid,
    .s_axil_bready,
    .s_axil_araddr,
    .s_axil_arprot,
    .s_axil_arvalid,
    .s_axil_arready,
    .s_axil_rdata,
    .s_axil_rresp,
    .s_axil_rvalid,
    .s_axil_rready
  );

  localparam int unsigned NumOut = 8;  // the outputs of omu_top, all compared

  logic [63:0]       cycles_q = '0;
  logic [63:0]       mismatches_q = '0;
  logic [NumOut-1:0] diff;  // bit i: output i differs now

`define OMU_GLS_CMP(i, sig) \
    diff[i] = (rtl_``sig != sig);
`define OMU_GLS_MSG(i, sig) \
    if (diff[i] && mismatches_q == '0) begin \
      $error("[gls] cycle %0d: %s differs: rtl 0x%0h, netlist 0x%0h", cycles_q + 64'd1, \
             `"sig`", rtl_``sig, sig); \
    end

  always_comb begin
    `OMU_GLS_CMP(0, s_axil_awready)
    `OMU_GLS_CMP(1, s_axil_wready)
    `OMU_GLS_CMP(2, s_axil_bresp)
    `OMU_GLS_CMP(3, s_axil_bvalid)
    `OMU_GLS_CMP(4, s_axil_arready)
    `OMU_GLS_CMP(5, s_axil_rdata)
    `OMU_GLS_CMP(6, s_axil_rresp)
    `OMU_GLS_CMP(7, s_axil_rvalid)
  end

  always_ff @(posedge clk_i) begin : compare
    `OMU_GLS_MSG(0, s_axil_awready)
    `OMU_GLS_MSG(1, s_axil_wready)
    `OMU_GLS_MSG(2, s_axil_bresp)
    `OMU_GLS_MSG(3, s_axil_bvalid)
    `OMU_GLS_MSG(4, s_axil_arready)
    `OMU_GLS_MSG(5, s_axil_rdata)
    `OMU_GLS_MSG(6, s_axil_rresp)
    `OMU_GLS_MSG(7, s_axil_rvalid)
    cycles_q <= cycles_q + 64'd1;
    if (diff != '0) mismatches_q <= mismatches_q + 64'd1;
  end

`undef OMU_GLS_CMP
`undef OMU_GLS_MSG

  assign gls_cycles_o = cycles_q;
  assign gls_mismatches_o = mismatches_q;

endmodule : omu_top_gls
