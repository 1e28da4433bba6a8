# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# The memory wrapper (rtl/sram/).

# omu_sram_1rw: random reads/writes against a C++ array, registered-read timing.
omu_add_tb(test_sram TOP omu_sram_1rw SOURCES test_sram.cpp
  PARAMS Depth=64 Width=64 TIMEOUT 60)
