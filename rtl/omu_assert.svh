// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Assertion macros. Live in simulation (Verilator --assert), empty for synthesis
// (Yosys defines SYNTHESIS). Default clock clk_i, default reset rst_ni (active low).
//
//   `OMU_ASSERT(Name_A, prop)              concurrent, checked every cycle out of reset
//   `OMU_ASSERT(Name_A, prop, clk, rst_n)  explicit clock and reset
//   `OMU_ASSERT_INIT(Name_A, expr)         elaboration-time check of parameters
//
// A failing assertion prints its name and the failing property; the harness turns it
// into a test failure (contextp->gotError()).
`ifndef OMU_ASSERT_SVH
`define OMU_ASSERT_SVH

`ifndef SYNTHESIS
`define OMU_ASSERT(__name, __prop, __clk = clk_i, __rst_n = rst_ni) \
  __name: assert property (@(posedge __clk) disable iff (!(__rst_n)) (__prop)) \
    else $error("[%m] assertion %s failed: %s", `"__name`", `"__prop`");

`define OMU_ASSERT_INIT(__name, __expr) \
  initial begin : __name \
    if (!(__expr)) $fatal(1, "[%m] parameter check %s failed: %s", `"__name`", `"__expr`"); \
  end
`else
`define OMU_ASSERT(__name, __prop, __clk = clk_i, __rst_n = rst_ni)
`define OMU_ASSERT_INIT(__name, __expr)
`endif

`endif // OMU_ASSERT_SVH
