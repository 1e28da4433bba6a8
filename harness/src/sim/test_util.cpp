// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "omu/sim/dut.h"

namespace omu {

std::string current_test_name() {
  const auto* ut = ::testing::UnitTest::GetInstance();
  const auto* info = ut ? ut->current_test_info() : nullptr;
  if (!info) return "sim";
  return std::string(info->test_suite_name()) + "." + info->name();
}

uint64_t test_seed(uint64_t fallback) {
  if (const char* s = std::getenv("OMU_SEED")) return std::strtoull(s, nullptr, 0);
  return fallback;
}

}  // namespace omu
