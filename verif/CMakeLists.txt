# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# RTL testbenches, one folder per RTL block (mirroring rtl/), and the host-software tests
# apart in host/. common/ is what the testbenches share (omu_tb).
add_subdirectory(common)
add_subdirectory(sram)
add_subdirectory(prim)
add_subdirectory(fp)
add_subdirectory(ray)
add_subdirectory(reg)
add_subdirectory(pe)
add_subdirectory(core)
add_subdirectory(top)
add_subdirectory(soak)
add_subdirectory(gls)
add_subdirectory(host)
add_subdirectory(formal)
