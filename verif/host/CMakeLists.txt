# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0

# Host-software tests (no Verilator model of their own): the OctoMap reference library, the
# readers, map export, MMIO, the scene generator, and the omu-sim command run as a process.
# omu-sim on the whole embedded dataset is not a unit test (CI runs `build/omu-sim`).
function(omu_add_host_test name)
  cmake_parse_arguments(HT "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${HT_SOURCES})
  target_link_libraries(${name} PRIVATE omu_tb_data GTest::gtest GTest::gtest_main ${HT_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT HT_TIMEOUT)
    set(HT_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    PROPERTIES TIMEOUT ${HT_TIMEOUT} ENVIRONMENT "OMU_DATA=${OMU_DATA_DIR}"
    DISCOVERY_TIMEOUT 60)
endfunction()

omu_add_host_test(test_mmio SOURCES test_mmio.cpp LIBS omu_driver)
omu_add_host_test(test_readers SOURCES test_readers.cpp LIBS omu_io)
omu_add_host_test(test_map_export SOURCES test_map_export.cpp LIBS omu_check omu_io)
omu_add_host_test(test_omu_sim SOURCES test_omu_sim.cpp LIBS omu_io nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(test_omu_sim omu-sim)
if(TARGET omu-sim-fast)  # not in coverage builds (their host tests are not built)
  add_dependencies(test_omu_sim omu-sim-fast)
endif()
target_compile_definitions(test_omu_sim PRIVATE OMU_SIM_BIN="$<TARGET_FILE:omu-sim>"
  OMU_SIM_ROWS=$<TARGET_PROPERTY:omu-sim,OMU_PARAM_ROWS>
  OMU_REPO_ROOT="${CMAKE_SOURCE_DIR}")

# The OctoMap reference library (loaders, ray streams, Reference, compare). Tests that read a
# data set follow verif/common/data.h: skipped with the reason when it is missing, a failure
# with CI=true.
omu_add_host_test(test_octomap_ref SOURCES test_octomap_ref.cpp LIBS omu_ref TIMEOUT 120)

# The virtual range sensor of the benchmarks (harness/src/scangen/scangen.cpp, omu-scangen).
# Fast: a synthetic corridor map, plus one real-map test on fr_079.bt (skipped without the data).
if(TARGET omu_scangen)
  omu_add_host_test(test_scangen SOURCES test_scangen.cpp LIBS omu_scangen TIMEOUT 60)
endif()

# Exact replay: runs test_top's TopReplay.Fingerprint with the replay line it prints and
# compares the fingerprints (the test seed reproduces the stimulus and Verilator's initial state).
omu_add_host_test(test_replay SOURCES test_replay.cpp TIMEOUT 300)
add_dependencies(test_replay test_top)
target_compile_definitions(test_replay PRIVATE OMU_TEST_TOP_BIN="$<TARGET_FILE:test_top>")

# omu::check_insert_ray on the bit-exact model's map (scan.dat, every point): the end-to-end
# comparison with OctoMap's own insertRay that omu-sim and the system tests run on the RTL's map.
omu_add_host_test(test_insert_ray_check SOURCES test_insert_ray_check.cpp LIBS omu_check TIMEOUT 300)
