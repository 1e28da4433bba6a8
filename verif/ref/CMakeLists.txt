# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0

# test_octomap_ref: the OctoMap reference library (loaders, ray streams, Reference, compare).
# Needs no Verilator model. Tests that use shared/data skip when OMU_DATA is unset or the file is
# missing; the embedded data/scan.dat.bz2 is always there.
add_executable(test_octomap_ref test_octomap_ref.cpp)
target_link_libraries(test_octomap_ref PRIVATE omu_ref GTest::gtest GTest::gtest_main)
target_compile_definitions(test_octomap_ref PRIVATE OMU_REPO_DATA="${CMAKE_SOURCE_DIR}/data")
gtest_discover_tests(test_octomap_ref
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  PROPERTIES TIMEOUT 120 ENVIRONMENT "OMU_DATA=${OMU_DATA_DIR}"
  DISCOVERY_TIMEOUT 60)
