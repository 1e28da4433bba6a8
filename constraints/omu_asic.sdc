# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# omu_asic.sdc: timing constraints of omu_top for an ASIC flow (SDC 2.x: Design Compiler,
# Genus, OpenSTA/OpenROAD, PrimeTime). The numbers are ASSUMPTIONS, written down here and in
# docs/integration.md ("Timing constraints"); adjust them to the library and the SoC.
# Checked with OpenSTA 2.0.17 (Debian 12) on the generic netlist of make synth over a
# unit-delay library: constraints/check/run_sta.sh (reads cleanly, every endpoint but the
# two constant outputs constrained, no path from rst_ni).
#
# Assumptions
#   A1 Clock: one clock, clk_i, 1 GHz (period 1.000 ns), as the OMU paper (12 nm, 0.8 V,
#      typical corner). Before clock-tree synthesis the clock is ideal; the uncertainty below
#      covers jitter plus a skew allowance (setup) and the hold margin the library flow asks.
#   A2 AXI4-Lite: the s_axil_* ports connect to an on-chip interconnect clocked by clk_i
#      (same clock, no CDC in OMU). The interconnect launches from and captures into flops;
#      half of the cycle is given to it and its wires, half to OMU. omu_regs registers B and R
#      (rdata/rresp/rvalid/bresp/bvalid come from flops) and the ready outputs are flops too,
#      so the OMU half of an output path is a clock-to-Q and a wire.
#   A3 rst_ni is asynchronous, active low. It must be ASSERTED asynchronously and RELEASED
#      synchronously to clk_i by a reset synchronizer outside OMU (two flops clocked by
#      clk_i, reset by the raw reset). Assertion is not a timing path: false path from the
#      port. The release is then a path from the synchronizer's last flop to every flop of
#      OMU with an asynchronous reset pin (recovery/removal): in a flat SoC run it is timed
#      from the synchronizer; when OMU is hardened on its own, replace the false path by the
#      input delay given at the end of this file, so recovery/removal are checked at the
#      OMU boundary.
#   A4 The soft reset (CTRL.soft_reset) is a synchronous clear, not a reset: the register
#      file's one-cycle pulse (a flop in omu_regs) drives the clr_i inputs of the datapath
#      blocks as ordinary logic, timed like any other path (setup/hold, one cycle). It fans
#      out to most flops of OMU: let the tool buffer it. rst_ni is the only signal on
#      asynchronous reset pins.
#   A5 SRAM macros (omu_sram_1rw behind the wrapper, e.g. rtl/sram/examples/
#      omu_sram_1rw_asic.sv): their timing comes from the macro's liberty model, no SDC
#      needed. Budget assumed for the estimate in docs/synthesis.md: clock-to-Q (access time)
#      <= 0.35 ns, setup of A/D/CEN/WEN <= 0.10 ns at the signoff corner of a 4096x64
#      single-port macro in a 12 nm-class process. That leaves ~0.45 ns of logic for the
#      read data -> next row address path of the PE (the walk down, one level per cycle).
#   A6 No multicycle paths: every path of OMU is single-cycle. The configuration registers
#      are sampled by the PEs and the ray caster when a request/point is accepted, possibly
#      the cycle after a write, so they are not quasi-static for STA.
#   A7 Drive and load: library specific; placeholders below (commented) name a typical
#      buffer. Without them the tool assumes ideal drivers and no load on the ports.

set OMU_CLK_PERIOD    1.000  ;# ns, A1
set OMU_CLK_UNC_SETUP 0.080  ;# ns, jitter 0.03 + pre-CTS skew allowance 0.05
set OMU_CLK_UNC_HOLD  0.030  ;# ns
set OMU_CLK_TRAN      0.040  ;# ns, ideal clock transition before CTS
set OMU_IO_FRACTION   0.50   ;# A2: share of the cycle used outside OMU
set OMU_IN_MIN        0.050  ;# ns, earliest input change after the edge (clock-to-Q of the sender)
set OMU_OUT_MIN       0.000  ;# ns, hold requirement of the receiver

# --- A1 clock ---------------------------------------------------------------------------
create_clock -name clk_i -period $OMU_CLK_PERIOD [get_ports clk_i]
set_clock_uncertainty -setup $OMU_CLK_UNC_SETUP [get_clocks clk_i]
set_clock_uncertainty -hold  $OMU_CLK_UNC_HOLD  [get_clocks clk_i]
set_clock_transition $OMU_CLK_TRAN [get_clocks clk_i]

# --- A2 AXI4-Lite ports -----------------------------------------------------------------
set omu_axi_in [get_ports {s_axil_awaddr* s_axil_awprot* s_axil_awvalid s_axil_wdata*
                           s_axil_wstrb* s_axil_wvalid s_axil_bready s_axil_araddr*
                           s_axil_arprot* s_axil_arvalid s_axil_rready}]
set omu_axi_out [get_ports {s_axil_awready s_axil_wready s_axil_bresp* s_axil_bvalid
                            s_axil_arready s_axil_rdata* s_axil_rresp* s_axil_rvalid}]
set_input_delay  -clock clk_i -max [expr {$OMU_IO_FRACTION * $OMU_CLK_PERIOD}] $omu_axi_in
set_input_delay  -clock clk_i -min $OMU_IN_MIN $omu_axi_in
set_output_delay -clock clk_i -max [expr {$OMU_IO_FRACTION * $OMU_CLK_PERIOD}] $omu_axi_out
set_output_delay -clock clk_i -min $OMU_OUT_MIN $omu_axi_out
# s_axil_bresp[0] and s_axil_rresp[0] are constant 0 (OKAY = 0, SLVERR = 2): STA lists them as
# unconstrained endpoints (no path reaches them); that is expected.

# --- A3 asynchronous reset --------------------------------------------------------------
# The input delay only keeps check_setup quiet about an unconstrained input; the false path
# removes every path from the port.
set_input_delay -clock clk_i 0.000 [get_ports rst_ni]
set_false_path -from [get_ports rst_ni]
# A4: nothing to add: the soft-reset clear is synchronous logic, timed by the clock above.

# --- A7 drive and load (library specific; example names) --------------------------------
# set_driving_cell -lib_cell BUFFD4 [remove_from_collection [all_inputs] [get_ports clk_i]]
# set_load 0.005 [all_outputs]
# set_max_transition 0.150 [current_design]

# --- A3 alternative: OMU hardened on its own, reset released by a synchronizer outside ---
# Replace the false path above by a timed reset input, so the release meets recovery and
# removal at every asynchronous-reset flop inside OMU:
#   set_input_delay -clock clk_i -max 0.300 [get_ports rst_ni]   ;# synchronizer clock-to-Q + wire
#   set_input_delay -clock clk_i -min 0.050 [get_ports rst_ni]
