// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "tb.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>
#include <utility>

#include "omu/sim/run.h"

namespace omu::tb {

std::string current_test_name() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (!info) return "";
  return std::string(info->test_suite_name()) + "." + info->name();
}

std::string replay(uint64_t seed) {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return "OMU_SEED=" + std::to_string(seed) + " " + (ec ? std::string("<test executable>") : exe.string()) +
         " --gtest_filter='" + current_test_name() + "'";
}

uint64_t seed(uint64_t fallback) {
  const uint64_t s = omu::seed_from_env(fallback);
  static std::set<std::pair<std::string, uint64_t>> printed;
  if (printed.emplace(current_test_name(), s).second)
    std::printf("[seed] %llu  replay: %s\n", static_cast<unsigned long long>(s), replay(s).c_str());
  return s;
}

}  // namespace omu::tb
