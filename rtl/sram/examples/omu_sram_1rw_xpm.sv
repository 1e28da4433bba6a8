// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_sram_1rw_synth for Vivado: the behavioural model replaced by a Xilinx XPM single-port
// RAM (xpm_memory_spram, Vivado 2017.3 or later). EXAMPLE, synthesis with Vivado only: it is
// NOT in rtl/omu.f (Verilator and Yosys have no xpm_memory_spram). Use it by putting this
// file in place of rtl/sram/omu_sram_1rw_synth.sv in the file list:
//
//     python3 scripts/export_filelist.py --format tcl-vivado --sram xpm > omu_files.tcl
//
// Same module name and ports as rtl/sram/omu_sram_1rw_synth.sv, so the wrapper
// omu_sram_1rw and everything above it stay unchanged. Do not define OMU_SRAM_BLACKBOX.
//
// Behaviour, against the wrapper's contract (rtl/sram/omu_sram_1rw.sv):
//   - one access per cycle (ena = req_i), word-wide write enable (wea = we_i);
//   - READ_LATENCY_A = 1: rdata_o is valid the cycle after a read, straight from the block
//     RAM output latch (no extra output register, so the timing matches the model);
//   - WRITE_MODE_A = "no_change": rdata_o holds its value during writes, exactly like the
//     behavioural model (and the lowest-power mode of the block RAM);
//   - no reset of the array or of the output (rsta tied low), no ECC, no sleep.
// MEMORY_PRIMITIVE "block" asks for RAMB36E1/RAMB18E1 (7-series) or RAMB36E2 (UltraScale);
// "auto" lets Vivado choose; "ultra" is UltraRAM (UltraScale+, 4K x 72 blocks).
// A Depth x Width bank takes the block RAMs given in docs/synthesis.md ("Xilinx flow"):
// e.g. 2048 x 64 = 4 RAMB36E1, 2048 x 11 = 1 RAMB36E1.
// The file name differs from the module name on purpose: this file stands in for
// rtl/sram/omu_sram_1rw_synth.sv. (Not in `make lint`; for Verilator -Wall use this waiver.)
/* verilator lint_off DECLFILENAME */
module omu_sram_1rw_synth #(
  parameter int unsigned Depth = 1024,
  parameter int unsigned Width = 64,
  localparam int unsigned AddrW = (Depth > 1) ? $clog2(Depth) : 1
) (
  input  logic             clk_i,
  input  logic             req_i,
  input  logic             we_i,
  input  logic [AddrW-1:0] addr_i,
  input  logic [Width-1:0] wdata_i,
  output logic [Width-1:0] rdata_o
);

  xpm_memory_spram #(
    .ADDR_WIDTH_A        (AddrW),
    .AUTO_SLEEP_TIME     (0),
    .BYTE_WRITE_WIDTH_A  (Width),          // word-wide writes: wea is 1 bit
    .ECC_MODE            ("no_ecc"),
    .MEMORY_INIT_FILE    ("none"),
    .MEMORY_INIT_PARAM   ("0"),
    .MEMORY_OPTIMIZATION ("true"),
    .MEMORY_PRIMITIVE    ("block"),
    .MEMORY_SIZE         (Depth * Width),  // bits
    .MESSAGE_CONTROL     (0),
    .READ_DATA_WIDTH_A   (Width),
    .READ_LATENCY_A      (1),
    .READ_RESET_VALUE_A  ("0"),
    .USE_MEM_INIT        (0),
    .WAKEUP_TIME         ("disable_sleep"),
    .WRITE_DATA_WIDTH_A  (Width),
    .WRITE_MODE_A        ("no_change")
  ) u_xpm (
    .sleep          (1'b0),
    .clka           (clk_i),
    .rsta           (1'b0),
    .ena            (req_i),
    .regcea         (1'b1),
    .wea            (we_i),
    .addra          (addr_i),
    .dina           (wdata_i),
    .injectsbiterra (1'b0),
    .injectdbiterra (1'b0),
    .douta          (rdata_o),
    .sbiterra       (),
    .dbiterra       ()
  );

endmodule : omu_sram_1rw_synth
