# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# Checks of files that no testbench compiles, so they cannot rot unnoticed (label `checks`;
# `ctest -L checks` runs only these):
#   checks.sram_asic_example  rtl/sram/examples/check/run.sh: the ASIC SRAM example over its
#                             macro model equals the behavioural model (Verilator, 7 shapes)
#   checks.sta_asic_sdc       constraints/check/run_sta.sh: constraints/omu_asic.sdc read by
#                             OpenSTA against omu_top's generic netlist. It takes the netlist of
#                             `make synth` (<build>/synth/) when that is newer than the RTL, else
#                             synthesizes its own into <build>/checks/sta/synth/ (minutes). It
#                             fails if any flop has an asynchronous reset other than rst_ni
#   checks.docs_paths         scripts/check_doc_paths.py: every repository path written in
#                             backticks in README.md and docs/*.md exists
# Each writes its files under <build>/checks/.
# The scripts find yosys, sta and python3 on PATH (make deps installs them) and fail with a
# message naming what is missing.
find_program(OMU_VERILATOR_PROGRAM verilator HINTS ${VERILATOR_ROOT}/bin)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(_omu_checks_dir ${CMAKE_BINARY_DIR}/checks)

add_test(NAME checks.sram_asic_example
  COMMAND ${CMAKE_SOURCE_DIR}/rtl/sram/examples/check/run.sh ${_omu_checks_dir}/sram)
# COST: the two long checks start first under ctest -j, instead of trailing the test run.
set_tests_properties(checks.sram_asic_example PROPERTIES
  LABELS checks TIMEOUT 1200 COST 1000
  ENVIRONMENT "VERILATOR=${OMU_VERILATOR_PROGRAM}")

add_test(NAME checks.sta_asic_sdc
  COMMAND ${CMAKE_SOURCE_DIR}/constraints/check/run_sta.sh
          ${CMAKE_BINARY_DIR}/synth/omu_top_generic.json ${_omu_checks_dir}/sta)
set_tests_properties(checks.sta_asic_sdc PROPERTIES
  LABELS checks TIMEOUT 2400 COST 2000
  ENVIRONMENT "OMU_STA_SYNTH_DIR=${_omu_checks_dir}/sta/synth;OMU_STA_ONLY_RST_NI=1")

add_test(NAME checks.docs_paths
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_doc_paths.py
          --root ${CMAKE_SOURCE_DIR})
set_tests_properties(checks.docs_paths PROPERTIES LABELS checks TIMEOUT 60)
