# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# Primitive testbenches (rtl/prim/): one verilated model per executable.

# omu_fifo at a non-power-of-two depth: scoreboard under source-idle x sink-stall patterns.
omu_add_tb(test_fifo TOP omu_fifo SOURCES test_fifo.cpp
  PARAMS Depth=3 Width=16 TIMEOUT 60)

# omu_fifo at Depth = 1, the corner where the pointers never move.
omu_add_tb(test_fifo_d1 TOP omu_fifo SOURCES test_fifo.cpp
  PARAMS Depth=1 Width=8 TIMEOUT 60)
