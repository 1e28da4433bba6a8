// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// main() of every testbench (omu_tb): GoogleTest, with the run name and the seed of each test
// set before the test (and its fixture) is constructed, so a Dut's trace is named after its
// test and its random initial state follows the test seed; a failed test prints its replay.
#include <gtest/gtest.h>

#include "tb.h"

namespace {

class RunDefaults : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo&) override { omu::tb::begin_test(); }
  void OnTestEnd(const ::testing::TestInfo& info) override { omu::tb::end_test(info.result()->Failed()); }
};

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::UnitTest::GetInstance()->listeners().Append(new RunDefaults);  // owned by GoogleTest
  return RUN_ALL_TESTS();
}
