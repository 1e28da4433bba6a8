# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0

# omu_sim: what every testbench links: the Dut<> template, the event log (DPI), test helpers.
add_library(omu_sim STATIC src/sim/events.cpp src/sim/test_util.cpp)
target_include_directories(omu_sim PUBLIC include ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_link_libraries(omu_sim PUBLIC GTest::gtest)

# omu_model: bit-exact C++ models of the RTL (no Verilator, no OctoMap).
add_library(omu_model STATIC src/model/pe_model.cpp src/model/ray_model.cpp)
target_include_directories(omu_model PUBLIC include)
target_sources(omu_model PRIVATE src/model/core_model.cpp)

# omu_ref: OctoMap reference helpers (key streams from real scans, tree comparison).
add_library(omu_ref STATIC src/ref/octomap_ref.cpp)
target_include_directories(omu_ref PUBLIC include ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(omu_ref PUBLIC omu_model ${OCTOMAP_LIBRARIES} fmt::fmt)

# omu_driver: the host driver (AXI4-Lite register programming), no Verilator dependency.
add_library(omu_driver STATIC src/driver/driver.cpp src/driver/mmio.cpp)
target_include_directories(omu_driver PUBLIC include)
target_link_libraries(omu_driver PUBLIC omu_model)

# ---------------------------------------------------------------------------------------------
# Host tools: readers, map export, run-time checks, the omu-sim command (docs/user-guide.md).
# ---------------------------------------------------------------------------------------------
find_package(PCL 1.13 REQUIRED COMPONENTS common io)

# omu_readers: .graph / scan.dat (through omu_ref), PCD / PLY (PCL, in readers_pcl.cpp only),
# scan lists, --updates files. PCL stays private: omu/io/readers.h does not include it.
add_library(omu_readers STATIC src/io/readers.cpp src/io/readers_pcl.cpp)
target_include_directories(omu_readers PUBLIC include)
target_link_libraries(omu_readers PUBLIC omu_ref fmt::fmt PRIVATE pcl_common pcl_io)

# omu_session: Mirror (AccelModel + OctoMap on the model's keys), checks, map export, report.
add_library(omu_session STATIC src/check/sim_check.cpp src/io/map_export.cpp src/check/sim_report.cpp)
target_include_directories(omu_session PUBLIC include)
target_link_libraries(omu_session PUBLIC omu_driver omu_ref omu_model fmt::fmt)

# omu-sim: the verilated omu_top with OMU_SIM_ROWS rows per bank (a compile-time parameter:
# scan.dat at 0.2 m needs 8,384 rows in its busiest PE).
set(OMU_SIM_ROWS 16384 CACHE STRING "Rows per bank of the omu_top that omu-sim simulates (-GRows)")
add_executable(omu-sim tools/omu_sim.cpp)
target_link_libraries(omu-sim PRIVATE omu_sim omu_session omu_readers omu_driver omu_ref omu_model)
omu_verilate(omu-sim TOP omu_top PREFIX Vomu_top PARAMS Rows=${OMU_SIM_ROWS})
target_compile_definitions(omu-sim PRIVATE OMU_SIM_DEFAULT_INPUT="${CMAKE_SOURCE_DIR}/data/scan.dat.bz2")
set_target_properties(omu-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# omu-scangen: the virtual range sensor of the benchmarks (issue 6; docs/performance.md).
include(${CMAKE_CURRENT_SOURCE_DIR}/tools/omu_scangen.cmake OPTIONAL)
