# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0

# omu_sim: what every testbench links: the Dut<> template, the event log (DPI), test helpers.
add_library(omu_sim STATIC src/events.cpp src/test_util.cpp)
target_include_directories(omu_sim PUBLIC include ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_link_libraries(omu_sim PUBLIC GTest::gtest)

# omu_model: bit-exact C++ models of the RTL (no Verilator, no OctoMap).
add_library(omu_model STATIC src/pe_model.cpp src/ray_model.cpp)
target_include_directories(omu_model PUBLIC include)
target_sources(omu_model PRIVATE src/core_model.cpp)

# omu_ref: OctoMap reference helpers (key streams from real scans, tree comparison).
add_library(omu_ref STATIC src/octomap_ref.cpp)
target_include_directories(omu_ref PUBLIC include ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(omu_ref PUBLIC omu_model ${OCTOMAP_LIBRARIES} fmt::fmt)

# omu_driver: the host driver (AXI4-Lite register programming), no Verilator dependency.
add_library(omu_driver STATIC src/driver.cpp)
target_include_directories(omu_driver PUBLIC include)
target_link_libraries(omu_driver PUBLIC omu_model)
