# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# omu_tb: the GoogleTest side every testbench shares (tb.h): the stimulus types, the test seed
# and its replay line, and main() (main.cpp; link omu_tb instead of GTest::gtest_main).
# omu_tb_data: the data-set rule (data.h, OMU_REQUIRE_DATA), also for the host tests, which
# keep GoogleTest's main.
add_library(omu_tb_data STATIC data.cpp)
target_include_directories(omu_tb_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(omu_tb_data PUBLIC GTest::gtest)
target_compile_definitions(omu_tb_data PRIVATE OMU_REPO_DATA="${CMAKE_SOURCE_DIR}/data"
  OMU_DATA_DIR_DEFAULT="${OMU_DATA_DIR}")

add_library(omu_tb STATIC tb.cpp main.cpp)
target_include_directories(omu_tb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(omu_tb PUBLIC omu_vsim omu_tb_data GTest::gtest)
