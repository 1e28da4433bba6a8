# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# Primitive testbenches: one verilated model per executable.

# omu_sram_1rw: random reads/writes against a C++ array, registered-read timing.
omu_add_tb(test_sram TOP omu_sram_1rw SOURCES test_sram.cpp
  ARGS -GDepth=64 -GWidth=64 TIMEOUT 60)

# omu_fifo at a non-power-of-two depth: scoreboard under source-idle x sink-stall patterns.
omu_add_tb(test_fifo TOP omu_fifo SOURCES test_fifo.cpp
  ARGS -GDepth=3 -GWidth=16 TIMEOUT 60)
target_compile_definitions(test_fifo PRIVATE OMU_FIFO_DEPTH=3 OMU_FIFO_WIDTH=16)

# omu_fifo at Depth = 1, the corner where the pointers never move.
omu_add_tb(test_fifo_d1 TOP omu_fifo SOURCES test_fifo.cpp
  ARGS -GDepth=1 -GWidth=8 TIMEOUT 60)
target_compile_definitions(test_fifo_d1 PRIVATE OMU_FIFO_DEPTH=1 OMU_FIFO_WIDTH=8)

# omu_prune_stack at a small depth: random push/pop against a std::vector golden model.
omu_add_tb(test_stack TOP omu_prune_stack SOURCES test_stack.cpp
  ARGS -GDepth=16 -GWidth=12 TIMEOUT 60)
target_compile_definitions(test_stack PRIVATE OMU_STACK_DEPTH=16 OMU_STACK_WIDTH=12)
