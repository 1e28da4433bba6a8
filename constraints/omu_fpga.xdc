# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# omu_fpga.xdc: Vivado constraints of omu_top in the reduced-memory FPGA configuration
# (Rows = 2048: 8 PEs x (8 banks 2048x64 + prune stack 2048x11) = 264 RAMB36E1, 59 % of an
# XC7K325T; its 205 k LUTs (Yosys's mapping) fit an XC7K410T, 0.7 % more than an XC7K325T has;
# docs/synthesis.md "Xilinx flow"). The numbers are
# ASSUMPTIONS, written down here and in docs/integration.md ("Timing constraints").
#
# Use: an out-of-context run of omu_top (omu_top is the top, its ports are not pins):
#   synth_design -top omu_top -mode out_of_context -generic Rows=2048 ...; read_xdc this file
# In a full design (omu_top under a block design or your own top) the clock comes from your
# clocking logic: keep only the reset and the notes below, and drop the port delays (Vivado
# applies them to top-level ports only).
#
# Not run in Vivado here (none on the project's machines). Checked: without its set_property
# line the file reads cleanly in OpenSTA against omu_top's netlist (every port pattern
# matches; only the constant outputs s_axil_bresp[0]/s_axil_rresp[0] are unconstrained).
#
# Assumptions
#   F1 Clock: clk_i at 40 MHz (25.0 ns) on a -1 speed grade. This is what the current RTL is
#      ESTIMATED to reach, not a goal and not a Vivado result: scripts/synth_depth.py on the
#      Yosys LUT netlist of make synth (a rough per-cell delay model, no clock-to-out, setup
#      or routing detail) gives 34.7 ns for the ray caster front end (operand mux, float32
#      add, result register, in one cycle) and 30.0 ns for the PE walk-up (the max of the 8
#      children, the compare with the old word, the bank write); a timing-driven mapping
#      (abc9) of the float adder alone brings it from 33.2 to 19.9 ns (abc9 crashes on the PE
#      in Yosys 0.23). Vivado's mapping and placement are expected nearer the better figure,
#      plus routing. The block-RAM paths are short (PE read data -> next row address ~5 ns
#      + ~2.2 ns block-RAM clock-to-out). 100 MHz needs RTL changes (pipelined float units,
#      a tree for the max; docs/synthesis.md). Replace 25.0 by what Vivado reports.
#   F2 AXI4-Lite: driven by an interconnect in the same clock (no CDC in OMU), launching
#      from and capturing into flops; 40 % of the cycle for the outside and its routing.
#      OMU's AXI outputs come from flops (omu_regs registers B, R and the readies).
#   F3 rst_ni: asynchronous, active low, asserted asynchronously and released synchronously
#      to clk_i by a reset synchronizer outside OMU (e.g. proc_sys_reset). Its assertion is
#      not timed (false path from the port below). In a full design, where the synchronizer
#      is a flop in the same clock, leave its output timed: Vivado then checks recovery and
#      removal at every CLR pin of OMU.
#   F4 The soft reset (CTRL.soft_reset) is a synchronous clear (clr_i of the datapath blocks,
#      driven by a flop of omu_regs), an ordinary timed path; rst_ni is the only signal on
#      CLR/PRE pins. It has a large fanout (most flops of OMU); Vivado replicates/buffers
#      it.
#   F5 Block RAM: the SRAM model (rtl/sram/omu_sram_1rw_synth.sv) infers RAMB36E1 with the
#      output latch only (no DO_REG, read latency 1, as the wrapper requires), so clock-to-out
#      is the slower one (~2.2 ns at -1). No constraints are needed for it.
#   F6 No multicycle paths (every path of OMU is single-cycle).

set omu_period 25.000
set omu_io_out [expr {0.4 * $omu_period}]

# --- F1 clock ---------------------------------------------------------------------------
create_clock -name clk_i -period $omu_period [get_ports clk_i]
# Out-of-context only: where the clock buffer would be (any BUFGCTRL of the part).
set_property HD.CLK_SRC BUFGCTRL_X0Y0 [get_ports clk_i]

# --- F2 AXI4-Lite ports (out-of-context / omu_top as the top) ---------------------------
set omu_axi_in  [get_ports {s_axil_awaddr[*] s_axil_awprot[*] s_axil_awvalid s_axil_wdata[*]
                            s_axil_wstrb[*] s_axil_wvalid s_axil_bready s_axil_araddr[*]
                            s_axil_arprot[*] s_axil_arvalid s_axil_rready}]
set omu_axi_out [get_ports {s_axil_awready s_axil_wready s_axil_bresp[*] s_axil_bvalid
                            s_axil_arready s_axil_rdata[*] s_axil_rresp[*] s_axil_rvalid}]
set_input_delay  -clock clk_i -max $omu_io_out $omu_axi_in
set_input_delay  -clock clk_i -min 0.500 $omu_axi_in
set_output_delay -clock clk_i -max $omu_io_out $omu_axi_out
set_output_delay -clock clk_i -min 0.000 $omu_axi_out

# --- F3 asynchronous reset --------------------------------------------------------------
# The input delay only keeps check_timing quiet (no_input_delay); the false path removes
# every path from the port.
set_input_delay -clock clk_i 0.000 [get_ports rst_ni]
set_false_path -from [get_ports rst_ni]
# F4: nothing for the soft-reset clear; it is synchronous logic and stays timed.
