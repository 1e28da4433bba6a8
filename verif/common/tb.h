// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_tb: what the GoogleTest testbenches share.
//   - the stimulus types (omu/sim/stimulus.h): Dice, Gate, Throttle, Pattern and the presets
//     in omu::patterns, here under omu::tb too;
//   - the test seed: one per test, OMU_SEED if set, else drawn fresh when the test starts, so
//     every run (and every CI run) tries new stimulus. It seeds both the stimulus (seed()) and
//     Verilator's random initial state (each Dut built in the test, omu/sim/run.h), so the
//     printed replay line reproduces the test cycle for cycle;
//   - main() (main.cpp): GoogleTest's; at every test start the run name a Dut takes by default
//     (omu::run_defaults(), its trace file) becomes the test's name and the test seed is
//     chosen; a failed test prints its replay line;
//   - the data-set rule of data.h (OMU_REQUIRE_DATA).
#pragma once

#include <cstdint>
#include <string>

#include "data.h"
#include "omu/sim/stimulus.h"

namespace omu::tb {

using omu::Dice;
using omu::Gate;
using omu::Pattern;
using omu::Throttle;
namespace patterns = omu::patterns;

// The running test's full name: "Suite.Test", for a TEST_P "Prefix/Suite.Test/Param"; "" outside a test.
std::string current_test_name();

// The seed of the running test (OMU_SEED if set, else drawn when the test started).
uint64_t test_seed();

// The seed a randomized test draws its stimulus from: test_seed(). `documented` is the seed
// the test's figures in docs/ were measured with (OMU_SEED=<documented> reproduces them); it
// is not used otherwise. The first call in a test prints
//   [seed] <n> (Verilator randSeed <v>)  replay: OMU_SEED=<n> <this executable> --gtest_filter='<test>'
uint64_t seed(uint64_t documented = 0);

// The command line that replays the running test with `seed` (test_seed(): as printed).
std::string replay(uint64_t seed);
std::string replay();

// Called by main()'s listener at the start and the end of every test.
void begin_test();
void end_test(bool failed);

}  // namespace omu::tb
