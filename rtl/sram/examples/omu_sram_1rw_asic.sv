// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_sram_1rw_synth for an ASIC flow: the behavioural model replaced by instances of a
// (HYPOTHETICAL) compiled single-port SRAM macro, sram_sp_4096x64 (CEN/WEN active low, A, D,
// Q; see rtl/sram/examples/sram_sp_4096x64.sv for its pins and a simulation model).
// EXAMPLE: not in rtl/omu.f. Use it by putting this file in place of
// rtl/sram/omu_sram_1rw_synth.sv in the file list, and give the synthesis tool the macro's
// timing/physical views (.lib/.db, .lef) instead of a Verilog model:
//
//     python3 scripts/export_filelist.py --sram asic               # synthesis file list
//     python3 scripts/export_filelist.py --sram asic --macro-model # + the macro's model (simulation)
//
// Same module name and ports as rtl/sram/omu_sram_1rw_synth.sv, so the wrapper omu_sram_1rw
// and everything above it stay unchanged. Do not define OMU_SRAM_BLACKBOX.
//
// Any Depth x Width is built from a grid of 4096 x 64 macros:
//   - wider: NumCols = ceil(Width / 64) macros side by side share address and enables; the
//     unused top bits of the last column are written 0 and not read;
//   - deeper: NumRows = ceil(Depth / 4096) macro rows; the address bits above bit 11 select
//     the row, only that row is enabled (CEN), so one macro row is active per access, and a
//     register of the row read (rd_row_q) selects its Q in the cycle after the read (Q of the
//     other rows holds their last value, so the mux is needed);
//   - shallower (Depth < 4096): the macro is used partly (wasted area).
// For production, prefer one macro compiled to the exact bank shape (e.g. 4096 x 64 for the
// paper's Rows = 4096, or 2048 x 64): no waste, no output mux, and the SRAM -> SRAM path of
// the PE (read data -> next row address, docs/synthesis.md "Logic depth") stays short. A mux
// after Q adds about log2(NumRows) + 1 gate levels to that path. Split a very wide or deep
// bank for speed or power only after checking the macro data sheet (access time grows with
// words per bit line; many compilers offer column-mux options that trade width for depth).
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

  localparam int unsigned MacroDepth = 4096;
  localparam int unsigned MacroAddrW = 12;
  localparam int unsigned MacroWidth = 64;
  localparam int unsigned NumRows = (Depth + MacroDepth - 1) / MacroDepth;
  localparam int unsigned NumCols = (Width + MacroWidth - 1) / MacroWidth;
  localparam int unsigned PadW = NumCols * MacroWidth;

  logic [PadW-1:0]       wdata_pad;
  logic [MacroAddrW-1:0] a_low;
  logic [PadW-1:0]       q_row [NumRows];   // Q of every macro row
  logic [NumRows-1:0]    row_sel;           // macro row addressed by addr_i

  always_comb begin
    wdata_pad = '0;
    wdata_pad[Width-1:0] = wdata_i;
  end
  assign a_low = MacroAddrW'(addr_i);       // the low 12 bits (zero-extended when Depth < 4096)

  if (NumRows == 1) begin : gen_one_row
    assign row_sel = 1'b1;
    assign rdata_o = q_row[0][Width-1:0];
  end else begin : gen_rows
    localparam int unsigned RowW = $clog2(NumRows);
    logic [RowW-1:0] row, rd_row_q;
    assign row = RowW'(addr_i >> MacroAddrW);
    for (genvar r = 0; r < NumRows; r++) begin : gen_sel
      assign row_sel[r] = (row == RowW'(r));
    end
    // The row of the last read: selects the macro row whose Q holds the read data.
    always_ff @(posedge clk_i) begin
      if (req_i && !we_i) rd_row_q <= row;
    end
    always_comb begin
      rdata_o = '0;
      for (int unsigned r = 0; r < NumRows; r++) begin
        if (rd_row_q == RowW'(r)) rdata_o = q_row[r][Width-1:0];
      end
    end
  end

  for (genvar r = 0; r < NumRows; r++) begin : gen_row
    for (genvar c = 0; c < NumCols; c++) begin : gen_col
      sram_sp_4096x64 u_macro (
        .CLK (clk_i),
        .CEN (!(req_i && row_sel[r])),
        .WEN (!we_i),
        .A   (a_low),
        .D   (wdata_pad[c*MacroWidth +: MacroWidth]),
        .Q   (q_row[r][c*MacroWidth +: MacroWidth])
      );
    end : gen_col
  end : gen_row

endmodule : omu_sram_1rw_synth
