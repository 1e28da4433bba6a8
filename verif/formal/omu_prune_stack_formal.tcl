# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# omu_prune_stack formal model: writes model.smt2 for yosys-smtbmc (verif/formal/run.sh).
# Run with `yosys -c` from a directory that holds rtl/ and verif/formal/ (run.sh prepares
# one per job). A Tcl script rather than a .ys because the taps on the SRAM model's words
# depend on the depth (environment OMU_FORMAL_STACK_DEPTH, default 4) and a .ys has no loop.
# -DSYNTHESIS empties the RTL's OMU_ASSERT macros (Yosys cannot parse their SVA); the
# testbench restates them as immediate assertions.
set depth 4
if {[info exists ::env(OMU_FORMAL_STACK_DEPTH)]} {
  set depth $::env(OMU_FORMAL_STACK_DEPTH)
}
set sram_depth [expr {$depth > 2 ? $depth : 2}]
set width 3

yosys read_verilog -sv -formal -DSYNTHESIS -I rtl \
  rtl/sram/omu_sram_1rw_synth.sv rtl/sram/omu_sram_1rw.sv rtl/pe/omu_prune_stack.sv
yosys read_verilog -sv -formal -DOMU_FORMAL_STACK_DEPTH=$depth \
  verif/formal/omu_prune_stack_formal.sv
yosys hierarchy -check -top omu_prune_stack_formal
yosys proc
yosys flatten
# The SRAM model's array becomes one register per word: u_dut.u_sram.u_model.mem_q[i]
yosys memory -nomap
yosys memory_map
# Taps: the testbench's tap_* wires see the DUT's registers, SRAM port and SRAM words.
yosys connect -set tap_top_q u_dut.top_q
yosys connect -set tap_top_in_sram_q u_dut.top_in_sram_q
yosys connect -set tap_top_saved_q u_dut.top_saved_q
yosys connect -set tap_sram_req u_dut.sram_req
yosys connect -set tap_sram_we u_dut.sram_we
yosys connect -set tap_sram_addr u_dut.sram_addr
for {set i 0} {$i < $sram_depth} {incr i} {
  set lsb [expr {$i * $width}]
  set msb [expr {$lsb + $width - 1}]
  yosys connect -set "tap_mem_q\[$msb:$lsb\]" "u_dut.u_sram.u_model.mem_q\[$i\]"
}
yosys opt_clean
yosys opt -keepdc -fast
# At a depth that is not a power of two the model's read mux has rows past Depth: any
# value (the stack never reads there: SramAccessInRange_A). Only those wires: an undriven
# tap must still fail the check below.
yosys setundef -undriven -anyseq {w:$memory*}
yosys async2sync
yosys dffunmap
yosys check -assert
yosys write_smt2 -wires model.smt2
