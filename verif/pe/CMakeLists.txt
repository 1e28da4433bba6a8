# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0

# The PE testbenches log the PE's events through a tracer bound to it (omu_pe_bind.sv).
set(OMU_PE_BIND ${CMAKE_CURRENT_SOURCE_DIR}/omu_pe_bind.sv)

# The PE against its C++ model and OctoMap, 16384 rows per bank (room for the busiest
# octant of the real scans in ray semantics).
omu_add_tb(test_pe TOP omu_pe
  SOURCES test_pe.cpp test_pe_octomap.cpp
  PARAMS Rows=16384
  ARGS ${OMU_PE_BIND}
  LIBS omu_model omu_ref)
target_include_directories(test_pe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The PE with a tiny memory: memory-full behaviour and row reuse.
omu_add_tb(test_pe_memfull TOP omu_pe
  SOURCES test_pe_memfull.cpp
  PARAMS Rows=64
  ARGS ${OMU_PE_BIND}
  LIBS omu_model)
target_include_directories(test_pe_memfull PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# omu_prune_stack at a small depth: random push/pop against a std::vector golden model.
omu_add_tb(test_stack TOP omu_prune_stack SOURCES test_prune_stack.cpp
  PARAMS Depth=16 Width=12 TIMEOUT 60)
