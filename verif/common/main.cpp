// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// main() of every testbench (omu_tb): GoogleTest, with the run name of each test set before
// the test (and its fixture) is constructed, so a Dut's trace is named after its test.
#include <gtest/gtest.h>

#include "omu/sim/run.h"
#include "tb.h"

namespace {

class RunName : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo&) override { omu::run_defaults().name = omu::tb::current_test_name(); }
  void OnTestEnd(const ::testing::TestInfo&) override { omu::run_defaults().name = "sim"; }
};

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::UnitTest::GetInstance()->listeners().Append(new RunName);  // owned by GoogleTest
  return RUN_ALL_TESTS();
}
