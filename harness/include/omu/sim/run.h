// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// What a simulation run takes from its surroundings: the run's name and its seed. A Dut
// (omu/sim/dut.h) built without a name takes these; a testbench library sets them per test
// (omu_tb: the running test's name, and a seed drawn for the test or OMU_SEED), a tool passes
// its own name and keeps the default seed. No GoogleTest here.
//
// One seed reproduces a run: the stimulus draws from it, and the Dut seeds Verilator's random
// initial state (randReset(2), --x-assign/--x-initial unique) with verilator_seed(seed).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace omu {

// OMU_SEED from the environment (decimal, or 0x hex), if set and not empty.
std::optional<uint64_t> seed_env();
// OMU_SEED if set, else `fallback`.
uint64_t seed_from_env(uint64_t fallback);
// A fresh seed (std::random_device, 32 bits: short enough to type in a replay).
uint64_t fresh_seed();
// The Verilator randSeed of a run seed: a hash of it in 1 .. 2^31 - 1. Never 0: with 0,
// Verilator 5.006 seeds its stream from lrand48(), which follows no run seed and differs from
// one Dut of a process to the next (a run that a replay does not reproduce).
int verilator_seed(uint64_t seed);

struct RunDefaults {
  std::string name = "sim";               // a Dut's trace: $OMU_TRACE_DIR/<name>.fst
  uint64_t rand_seed = seed_from_env(1);  // the run seed; a Dut's randSeed is verilator_seed(rand_seed)
};

// The process-wide defaults (read and set by the testbench library between tests).
RunDefaults& run_defaults();

}  // namespace omu
