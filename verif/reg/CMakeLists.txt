# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# Register file and AXI4-Lite slave (omu_regs, generated from rtl/reg/omu_regs.json).

# The committed generated files (RTL package and module, C++ header, docs) match the JSON.
add_test(NAME regmap_generated_files_up_to_date
  COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/regtool.py --check)
set_tests_properties(regmap_generated_files_up_to_date PROPERTIES TIMEOUT 60)

# omu_regs: directed tests of every access type and random AXI traffic against a C++ model
# of the register file under a matrix of master-side stall patterns.
omu_add_tb(test_regs TOP omu_regs SOURCES test_regs.cpp TIMEOUT 120)
