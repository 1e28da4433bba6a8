// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// OMU RTL file list: the one source of truth for what is compiled, in order.
// Read by Verilator (-f), by CMake (verilate SOURCES) and by the Yosys scripts.
// Paths are relative to the repository root. Packages first.
+incdir+rtl
rtl/omu_pkg.sv
rtl/fp/omu_fp_pkg.sv
rtl/reg/omu_reg_pkg.sv
rtl/sram/omu_sram_1rw_synth.sv
rtl/sram/omu_sram_1rw_macro.sv
rtl/sram/omu_sram_1rw.sv
rtl/prim/omu_fifo.sv
rtl/fp/omu_fp_round.sv
rtl/fp/omu_fp_add.sv
rtl/fp/omu_fp_mul.sv
rtl/fp/omu_fp_div.sv
rtl/fp/omu_fp_sqrt.sv
rtl/fp/omu_fp_le_sq.sv
rtl/ray/omu_ray_f2fix.sv
rtl/ray/omu_ray_dda.sv
rtl/ray/omu_ray_caster.sv
rtl/reg/omu_axil_slave.sv
rtl/reg/omu_regs.sv
rtl/pe/omu_prune_stack.sv
rtl/pe/omu_pe.sv
rtl/pe/omu_pe_tracer.sv
rtl/core/omu_core.sv
rtl/core/omu_cmd_dispatch.sv
rtl/core/omu_status.sv
rtl/omu_top.sv
