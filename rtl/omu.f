// OMU RTL file list: the one source of truth for what is compiled, in order.
// Read by Verilator (-f), by CMake (verilate SOURCES) and by the Yosys scripts.
// Paths are relative to the repository root. Packages first.
+incdir+rtl
rtl/omu_pkg.sv
rtl/reg/omu_reg_pkg.sv
rtl/sram/omu_sram_1rw_synth.sv
rtl/sram/omu_sram_1rw_macro.sv
rtl/sram/omu_sram_1rw.sv
rtl/omu_fifo.sv
rtl/omu_axil_slave.sv
rtl/reg/omu_regs.sv
rtl/pe/omu_prune_stack.sv
rtl/pe/omu_pe.sv
rtl/omu_core.sv
