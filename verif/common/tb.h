// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_tb: what the GoogleTest testbenches share.
//   - the stimulus types (omu/sim/stimulus.h): Dice, Gate, Throttle, Pattern and the presets
//     in omu::patterns, here under omu::tb too;
//   - seed(): the seed a randomized test uses, printed with the command that replays it;
//   - main() (main.cpp): GoogleTest's, and at every test start the run name a Dut takes by
//     default (omu::run_defaults(), its trace file) becomes the test's name.
#pragma once

#include <cstdint>
#include <string>

#include "omu/sim/stimulus.h"

namespace omu::tb {

using omu::Dice;
using omu::Gate;
using omu::Pattern;
using omu::Throttle;
namespace patterns = omu::patterns;

// The running test's full name: "Suite.Test", for a TEST_P "Prefix/Suite.Test/Param"; "" outside a test.
std::string current_test_name();

// The seed of a randomized test: OMU_SEED from the environment if set, else `fallback`, the
// test's fixed default. The first call of a test with a given value prints
//   [seed] <n>  replay: OMU_SEED=<n> <this executable> --gtest_filter='<test>'
// Every test takes its seed here, so a seed drawn per run, or Verilator's random initial state
// following the test's seed (omu::run_defaults().rand_seed, which each Dut reads), is a change
// of this function only.
uint64_t seed(uint64_t fallback);

// The command line that replays the running test with `seed` (as printed by seed()).
std::string replay(uint64_t seed);

}  // namespace omu::tb
