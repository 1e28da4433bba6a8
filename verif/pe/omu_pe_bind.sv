// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The event log of a PE testbench (omu_pe as the top): the tracer that omu_core instantiates
// beside each of its PEs, bound to the lone PE as PE 0. Simulation only (not in rtl/omu.f);
// verif/pe/CMakeLists.txt adds it to the PE testbenches.
bind omu_pe omu_pe_tracer #(.PeId(0)) u_tracer (
  .clk_i   (clk_i),
  .rst_ni  (rst_ni),
  .event_i (event_o)
);
