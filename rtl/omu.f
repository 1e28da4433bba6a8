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
rtl/omu_ray_fround.sv
rtl/omu_ray_fadd.sv
rtl/omu_ray_fmul.sv
rtl/omu_ray_fdiv.sv
rtl/omu_ray_fsqrt.sv
rtl/omu_ray_fle_sq.sv
rtl/omu_ray_f2fix.sv
rtl/omu_ray_dda.sv
rtl/omu_ray_caster.sv
rtl/omu_axil_slave.sv
rtl/reg/omu_regs.sv
rtl/pe/omu_prune_stack.sv
rtl/pe/omu_pe.sv
rtl/omu_core.sv
rtl/omu_top.sv
