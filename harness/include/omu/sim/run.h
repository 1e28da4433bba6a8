// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// What a simulation run takes from its surroundings: the run's name and the seed of
// Verilator's random initial state. A Dut (omu/sim/dut.h) built without a name takes these;
// a testbench library sets them per test (omu_tb sets the name to the running test's), a tool
// passes its own name. No GoogleTest here.
#pragma once

#include <cstdint>
#include <string>

namespace omu {

// OMU_SEED from the environment if set (decimal, or 0x hex), else `fallback`.
uint64_t seed_from_env(uint64_t fallback);

struct RunDefaults {
  std::string name = "sim";               // a Dut's trace: $OMU_TRACE_DIR/<name>.fst
  uint64_t rand_seed = seed_from_env(1);  // Verilator randSeed of the Dut's random initial state
};

// The process-wide defaults (read and set by the testbench library between tests).
RunDefaults& run_defaults();

}  // namespace omu
