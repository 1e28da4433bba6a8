# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0

# omu_vsim: support for the verilated simulations, no GoogleTest: the Dut<> template and the
# run defaults (omu/sim/dut.h, run.h), the event log (DPI), the stimulus types (stimulus.h),
# and the header-only AXI4-Lite bus model (omu/driver/axil.h) and SimSession (sim_session.h,
# which also needs omu_check and omu_driver). Testbenches add omu_tb (verif/common).
add_library(omu_vsim STATIC src/sim/events.cpp src/sim/run.cpp)
target_include_directories(omu_vsim PUBLIC include ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)

# omu_model: bit-exact C++ models of the RTL (no Verilator, no OctoMap).
add_library(omu_model STATIC src/model/pe_model.cpp src/model/ray_model.cpp src/model/ray_exact.cpp)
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

# omu_io: the readers (.graph / scan.dat through omu_ref, PCD / PLY through PCL in
# readers_pcl.cpp only, scan lists, --updates files) and the map export (.ot / .bt). PCL stays
# private: omu/io/readers.h does not include it.
add_library(omu_io STATIC src/io/readers.cpp src/io/readers_pcl.cpp src/io/map_export.cpp)
target_include_directories(omu_io PUBLIC include)
target_link_libraries(omu_io PUBLIC omu_driver omu_ref fmt::fmt PRIVATE pcl_common pcl_io)

# omu_check: the Mirror (AccelModel + OctoMap on the model's keys), the checks against it and
# the report of omu-sim; no Verilator.
add_library(omu_check STATIC src/check/sim_check.cpp src/check/sim_report.cpp)
target_include_directories(omu_check PUBLIC include)
target_link_libraries(omu_check PUBLIC omu_driver omu_ref omu_model fmt::fmt PRIVATE nlohmann_json::nlohmann_json)

# omu-sim: the verilated omu_top with OMU_SIM_ROWS rows per bank (a compile-time parameter:
# scan.dat at 0.2 m needs 8,598 rows in its busiest PE, its high-water mark PE_ROWS_HWM).
set(OMU_SIM_ROWS 16384 CACHE STRING "Rows per bank of the omu_top that omu-sim simulates (-GRows)")
add_executable(omu-sim tools/omu_sim.cpp)
target_link_libraries(omu-sim PRIVATE omu_vsim omu_check omu_io omu_driver omu_ref omu_model CLI11::CLI11)
omu_verilate(omu-sim TOP omu_top PREFIX Vomu_top PARAMS Rows=${OMU_SIM_ROWS})
target_compile_definitions(omu-sim PRIVATE OMU_SIM_DEFAULT_INPUT="${CMAKE_SOURCE_DIR}/data/scan.dat.bz2")
set_target_properties(omu-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# omu-sim-fast: the same program on the speed build of the same RTL (omu_verilate FAST: no
# SystemVerilog assertions, no waveform support; same cycles and map). `omu-sim --fast` runs it
# (it must sit next to omu-sim). Not in coverage builds.
# OMU_SIM_PGO (GCC, off by default): omu-sim-fast is built with profile-guided optimisation.
# With the path-cached PE it no longer pays: measured on the main job (--check none), 26.5 s of
# user CPU with PGO against 25.3 s at -O3 without, and it costs the build a second model
# (docs/simulator-speed.md, "The path-cached PE in simulation"). When on, the build links
# omu-sim-fast-train (the same program and model, instrumented), runs it on the first
# OMU_SIM_PGO_POINTS lines of the embedded scan.dat (harness/cmake/pgo_train.cmake, a few
# seconds), and compiles omu-sim-fast from the same sources with the profile it wrote; an RTL
# or harness source change trains again. Same cycles and map as without: only the compiler's
# code layout, inlining and branch order change (docs/simulator-speed.md).
option(OMU_SIM_PGO "Profile-guided optimisation of omu-sim-fast (GCC)" OFF)
set(OMU_SIM_PGO_POINTS 2000 CACHE STRING "Lines of scan.dat in omu-sim-fast's PGO training run")
if(NOT OMU_COVERAGE)
  set(_sim_libs omu_vsim omu_check omu_io omu_driver omu_ref omu_model CLI11::CLI11)
  set(_sim_input "${CMAKE_SOURCE_DIR}/data/scan.dat.bz2")
  # The program and its model: omu-sim-fast itself, or with PGO its instrumented training twin.
  set(_fast omu-sim-fast)
  set(_pgo_args "")
  set(_pgo_dir ${CMAKE_CURRENT_BINARY_DIR}/omu-sim-fast-profile)
  if(OMU_SIM_PGO AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set(_fast omu-sim-fast-train)
    set(_pgo_args PGO_GENERATE ${_pgo_dir}/data DIRECTORY omu-sim-fast)
  endif()
  add_executable(${_fast} tools/omu_sim.cpp)
  target_link_libraries(${_fast} PRIVATE ${_sim_libs})
  omu_verilate(${_fast} TOP omu_top PREFIX Vomu_top PARAMS Rows=${OMU_SIM_ROWS} FAST ${_pgo_args})
  target_compile_definitions(${_fast} PRIVATE OMU_SIM_DEFAULT_INPUT="${_sim_input}" OMU_SIM_FAST_BUILD=1)
  if(_pgo_args)
    add_custom_command(
      OUTPUT ${_pgo_dir}/trained.stamp
      COMMAND ${CMAKE_COMMAND} -DTRAIN=$<TARGET_FILE:omu-sim-fast-train> -DINPUT=${_sim_input}
              -DPOINTS=${OMU_SIM_PGO_POINTS} -DPROFILE_DIR=${_pgo_dir}/data -DWORK=${_pgo_dir}
              -DSTAMP=${_pgo_dir}/trained.stamp -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/pgo_train.cmake
      DEPENDS omu-sim-fast-train ${_sim_input} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/pgo_train.cmake
      COMMENT "omu-sim-fast: PGO training run (${OMU_SIM_PGO_POINTS} lines of scan.dat)"
      VERBATIM)
    add_custom_target(omu-sim-fast-profile DEPENDS ${_pgo_dir}/trained.stamp)
    add_executable(omu-sim-fast)
    omu_pgo_use(omu-sim-fast FROM omu-sim-fast-train PROFILE ${_pgo_dir}/data)
    add_dependencies(omu-sim-fast omu-sim-fast-profile)
  endif()
  set_target_properties(omu-sim-fast PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

# omu-scangen: the virtual range sensor of the benchmarks (docs/performance.md).
include(${CMAKE_CURRENT_SOURCE_DIR}/tools/omu_scangen.cmake OPTIONAL)

# omu-raymap: the rows per PE a scan needs (OctoMap in OMU's ray semantics with the quantised
# parameters; scripts/synth_rows.py --scan runs it).
add_executable(omu-raymap tools/omu_raymap.cpp)
target_link_libraries(omu-raymap PRIVATE omu_ref omu_model CLI11::CLI11)
set_target_properties(omu-raymap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
