// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "tb.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "omu/sim/run.h"

namespace omu::tb {
namespace {

struct TestState {
  uint64_t seed = 0;
  bool printed = false;
};

TestState& state() {
  static TestState s;
  return s;
}

void print_seed_line() {
  const uint64_t s = state().seed;
  std::printf("[seed] %llu (Verilator randSeed %d)  replay: %s\n", static_cast<unsigned long long>(s),
              omu::verilator_seed(s), replay(s).c_str());
  std::fflush(stdout);
}

}  // namespace

std::string current_test_name() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (!info) return "";
  return std::string(info->test_suite_name()) + "." + info->name();
}

uint64_t test_seed() { return state().seed; }

std::string replay(uint64_t seed) {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return "OMU_SEED=" + std::to_string(seed) + " " + (ec ? std::string("<test executable>") : exe.string()) +
         " --gtest_filter='" + current_test_name() + "'";
}

std::string replay() { return replay(test_seed()); }

uint64_t seed(uint64_t /*documented*/) {
  if (!state().printed) {
    state().printed = true;
    print_seed_line();
  }
  return state().seed;
}

void begin_test() {
  TestState& s = state();
  s.seed = omu::seed_env().value_or(omu::fresh_seed());
  s.printed = false;
  omu::run_defaults().name = current_test_name();
  omu::run_defaults().rand_seed = s.seed;
}

void end_test(bool failed) {
  if (failed) {
    std::printf("[seed] %s failed; ", current_test_name().c_str());
    print_seed_line();
  }
  omu::run_defaults().name = "sim";
}

}  // namespace omu::tb
