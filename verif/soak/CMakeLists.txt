# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# The soak (make soak, scripts/soak.sh): voxel updates by the million through omu_pe, omu_core
# and omu_top against the bit-exact models and OctoMap (soak.h). Under ctest each runs a slice
# (its default size, label soak-slice); OMU_SOAK_UPDATES sizes a full run.

# One PE with 2048 rows (the paper has 4096): the floods of the memory-full episodes fill it
# within a few hundred uniform keys.
omu_add_tb(test_soak_pe TOP omu_pe
  SOURCES test_soak_pe.cpp soak.cpp
  PARAMS Rows=2048
  ARGS ${CMAKE_SOURCE_DIR}/verif/pe/omu_pe_bind.sv
  LIBS omu_model omu_ref
  TIMEOUT 300)
target_include_directories(test_soak_pe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/verif/pe)

# omu_core with 1024 rows per PE.
omu_add_tb(test_soak_core TOP omu_core
  SOURCES test_soak_core.cpp soak.cpp
  PARAMS Rows=1024
  LIBS omu_model omu_ref
  TIMEOUT 300)
target_include_directories(test_soak_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/verif/core
  ${CMAKE_SOURCE_DIR}/verif/pe)

# omu_top with 512 rows per PE, through the driver over AXI4-Lite only.
omu_add_tb(test_soak_top TOP omu_top
  SOURCES test_soak_top.cpp soak.cpp
  PARAMS Rows=512
  LIBS omu_check omu_driver omu_model omu_ref
  TIMEOUT 300)
target_include_directories(test_soak_top PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/verif/top)

# Label the discovered tests soak-slice (ctest -L soak-slice). gtest_discover_tests adds them
# through TEST_INCLUDE_FILES at ctest time; this file is included after those.
set(_soak_labels ${CMAKE_CURRENT_BINARY_DIR}/soak_labels.cmake)
file(WRITE ${_soak_labels}
  "set_tests_properties(SoakPe.UpdatesAgainstModelAndOctomap SoakCore.UpdatesAgainstModelAndOctomap\n"
  "  SoakTop.UpdatesAgainstModelAndOctomap PROPERTIES LABELS soak-slice)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_soak_labels})
