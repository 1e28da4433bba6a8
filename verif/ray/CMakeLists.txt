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

# test_ray_exact: omu::exact (OctoMap's ray casting in integer arithmetic) against OctoMap,
# demanding equality: binary64 ops and the integer step vs the host FPU, keys, max range,
# rays by category at 0.05/0.1/0.15/0.2/0.3 m, a resolution sweep, every ray of the real data.
add_executable(test_ray_exact test_ray_exact.cpp)
target_link_libraries(test_ray_exact PRIVATE omu_model omu_ref omu_tb)
target_include_directories(test_ray_exact PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(test_ray_exact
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

# test_ray_dda_exact: omu_ray_dda_exact (the bit-exact walker of OctoMap's computeRayKeys)
# against omu::exact. The module is not in rtl/omu.f yet (its set-up is still to be written),
# so its file is added to this testbench's Verilator run.
omu_add_tb(test_ray_dda_exact TOP omu_ray_dda_exact
  SOURCES test_ray_dda_exact.cpp
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/test_ray_dda_exact.vlt
  RTL ${CMAKE_SOURCE_DIR}/rtl/ray/omu_ray_dda_exact.sv
  LIBS omu_model omu_ref TIMEOUT 300)
target_include_directories(test_ray_dda_exact PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# omu_ray_dda_exact is not in rtl/omu.f yet, so `make lint` and `make synth` do not read it:
# the Verilator build above lints it (-Wall), and Yosys reads and elaborates it here (proc,
# opt, check -assert, no latches). docs/ray_exact.md gives its depth-flow measurement.
find_program(OMU_YOSYS_PROGRAM yosys)
add_test(NAME checks.yosys_omu_ray_dda_exact
  COMMAND ${OMU_YOSYS_PROGRAM} -q -p "read_verilog -sv -I${CMAKE_SOURCE_DIR}/rtl ${CMAKE_SOURCE_DIR}/rtl/omu_pkg.sv ${CMAKE_SOURCE_DIR}/rtl/ray/omu_ray_dda_exact.sv; hierarchy -check -top omu_ray_dda_exact; proc; opt; check -assert; select -assert-none t:$dlatch t:$adlatch t:$dlatchsr")
set_tests_properties(checks.yosys_omu_ray_dda_exact PROPERTIES LABELS checks TIMEOUT 120)
