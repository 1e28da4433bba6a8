# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0

# omu_top system tests: only through the driver over AXI4-Lite.
omu_add_tb(test_top TOP omu_top
  SOURCES test_top.cpp
  PARAMS Rows=8192
  LIBS omu_check omu_driver omu_model omu_ref
  TIMEOUT 900)
target_include_directories(test_top PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
