# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0

# test_ray_vs_octomap: the ray-caster model against OctoMap (plain C++, no Verilator):
# soft-float vs the host FPU, keys vs coordToKeyChecked, max range vs OctoMap's float code,
# millions of random rays by category and every ray of the real scans.
add_executable(test_ray_vs_octomap test_ray_vs_octomap.cpp test_ray_model.cpp)
target_link_libraries(test_ray_vs_octomap PRIVATE omu_model omu_ref omu_tb)
target_include_directories(test_ray_vs_octomap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(test_ray_vs_octomap
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  PROPERTIES TIMEOUT 300 ENVIRONMENT "OMU_DATA=${OMU_DATA_DIR}"
  DISCOVERY_TIMEOUT 60)

# test_ray_caster: omu_ray_caster against its bit-exact model under the handshake matrix,
# directed cases, reset, throughput; default parameters (FracW 20, TieRule 1).
omu_add_tb(test_ray_caster TOP omu_ray_caster
  SOURCES test_ray_caster.cpp
  LIBS omu_model omu_ref)
target_include_directories(test_ray_caster PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The same testbench on another parameter set: FracW 16, ties to the higher axis.
omu_add_tb(test_ray_caster_f16 TOP omu_ray_caster
  SOURCES test_ray_caster.cpp
  PARAMS FracW=16 TieRule=0
  LIBS omu_model omu_ref)
target_include_directories(test_ray_caster_f16 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
