// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The cover-point macro of the coverage build (verif/cov/, docs/coverage.md).
//
//   `OMU_COVER(C_Name, expr)   counts the rising edges of clk_i, out of reset, at which expr
//                              holds (Verilator --coverage-user: one point "C_Name")
//
// Naming: C_<Assertion> (the assertion's name without _A) covers that assertion's condition:
// the antecedent of an implication, the trigger of a "never both" check, the boundary of a
// range check. C_St* are FSM states, C_T<From><To> FSM transitions, the rest are named events.
`ifndef OMU_COV_SVH
`define OMU_COV_SVH

`define OMU_COVER(__name, __prop) \
  __name: cover property (@(posedge clk_i) disable iff (!rst_ni) (__prop));

`endif // OMU_COV_SVH
