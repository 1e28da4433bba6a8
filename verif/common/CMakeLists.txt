# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# omu_tb: the GoogleTest side every testbench shares (tb.h): the stimulus types, the seed
# helper, and main() (main.cpp; link omu_tb instead of GTest::gtest_main).
add_library(omu_tb STATIC tb.cpp main.cpp)
target_include_directories(omu_tb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(omu_tb PUBLIC omu_vsim GTest::gtest)
