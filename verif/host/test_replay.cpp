// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Exact replay of a randomized testbench run. TopReplay.Fingerprint (verif/top/test_top.cpp)
// folds a randomized run of omu_top into a fingerprint: the stimulus part (AXI timing, stalls,
// junk on idle inputs, voxel updates: the test seed) and a row no update wrote (Verilator's
// random initial state: the Verilator seed derived from the test seed), and the cycle count.
// Here it runs as a process: without OMU_SEED it draws a fresh seed and prints the replay line;
// that line, run as printed, must reproduce the fingerprint exactly; another run draws another
// seed; another seed gives another stimulus and another initial state.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "sim_test_util.h"

#ifndef OMU_TEST_TOP_BIN
#error "OMU_TEST_TOP_BIN (path of test_top) must be defined"
#endif

namespace {

struct TopRun {
  int status = -1;
  std::string seed, verilator_seed, replay;  // from the "[seed]" line
  std::string stimulus, init, cycles;        // from the "[fingerprint]" line
  std::string out;
};

// Runs a shell command line (the replay line, or test_top with an environment) and reads the
// two lines back.
TopRun run_cmd(const omu::test::TempDir& dir, const std::string& cmd, const std::string& tag) {
  const auto r = omu::test::run(cmd, dir.path(tag));
  TopRun x;
  x.status = r.status;
  x.out = r.out;
  std::smatch m;
  if (std::regex_search(r.out, m, std::regex(R"(\[seed\] (\d+) \(Verilator randSeed (\d+)\)  replay: ([^\n]+))"))) {
    x.seed = m[1];
    x.verilator_seed = m[2];
    x.replay = m[3];
  }
  if (std::regex_search(r.out, m, std::regex(R"(\[fingerprint\] stimulus ([0-9a-f]+) init ([0-9a-f]+) cycles (\d+))"))) {
    x.stimulus = m[1];
    x.init = m[2];
    x.cycles = m[3];
  }
  return x;
}

TopRun run(const omu::test::TempDir& dir, const std::string& env, const std::string& tag) {
  return run_cmd(dir, env + " '" OMU_TEST_TOP_BIN "' --gtest_filter='TopReplay.Fingerprint'", tag);
}

void expect_complete(const TopRun& r, const char* what) {
  EXPECT_EQ(r.status, 0) << what << ":\n" << r.out;
  EXPECT_FALSE(r.seed.empty()) << what << ": no [seed] line:\n" << r.out;
  EXPECT_FALSE(r.stimulus.empty()) << what << ": no [fingerprint] line:\n" << r.out;
}

TEST(ReplayTest, PrintedLineReproducesTheRunCycleForCycle) {
  omu::test::TempDir dir;
  const TopRun first = run(dir, "env -u OMU_SEED", "first");
  expect_complete(first, "first run");
  ASSERT_FALSE(first.replay.empty());
  EXPECT_NE(first.replay.find("OMU_SEED=" + first.seed + " "), std::string::npos) << first.replay;

  // The replay line exactly as printed (a shell command line).
  const TopRun again = run_cmd(dir, first.replay, "replay");
  expect_complete(again, "replay");
  EXPECT_EQ(again.seed, first.seed);
  EXPECT_EQ(again.verilator_seed, first.verilator_seed);
  EXPECT_EQ(again.stimulus, first.stimulus) << "the replay did not reproduce the stimulus";
  EXPECT_EQ(again.init, first.init) << "the replay did not reproduce Verilator's random initial state";
  EXPECT_EQ(again.cycles, first.cycles) << "the replay took another number of cycles";
}

TEST(ReplayTest, EachRunDrawsAFreshSeed) {
  omu::test::TempDir dir;
  const TopRun a = run(dir, "env -u OMU_SEED", "a");
  const TopRun b = run(dir, "env -u OMU_SEED", "b");
  expect_complete(a, "run a");
  expect_complete(b, "run b");
  EXPECT_NE(a.seed, b.seed) << "two runs without OMU_SEED used the same seed";
  EXPECT_NE(a.stimulus, b.stimulus);
}

TEST(ReplayTest, TheSeedDecidesStimulusAndInitialState) {
  omu::test::TempDir dir;
  const TopRun a = run(dir, "OMU_SEED=4242", "a");
  const TopRun b = run(dir, "OMU_SEED=4243", "b");
  const TopRun a2 = run(dir, "OMU_SEED=4242", "a2");
  expect_complete(a, "OMU_SEED=4242");
  expect_complete(b, "OMU_SEED=4243");
  expect_complete(a2, "OMU_SEED=4242 again");
  EXPECT_EQ(a.seed, "4242");
  EXPECT_NE(a.verilator_seed, b.verilator_seed);
  EXPECT_NE(a.stimulus, b.stimulus) << "the stimulus does not follow the seed";
  EXPECT_NE(a.init, b.init) << "Verilator's initial state does not follow the seed";
  EXPECT_EQ(a.stimulus, a2.stimulus);
  EXPECT_EQ(a.init, a2.init);
  EXPECT_EQ(a.cycles, a2.cycles);
}

}  // namespace
