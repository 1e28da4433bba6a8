# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0

# omu_core: scheduler + queues + 8 PEs against CoreModel and OctoMap.
omu_add_tb(test_core TOP omu_core
  SOURCES test_core.cpp
  PARAMS Rows=4096
  LIBS omu_model omu_ref)
target_include_directories(test_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/verif/pe)
