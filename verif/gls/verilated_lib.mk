# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# Read after a model's own makefile (make -f V<prefix>.mk -f verilated_lib.mk libverilated.a):
# the Verilator run-time objects the model needs (VK_GLOBAL_OBJS of verilated.mk: verilated,
# verilated_dpi, verilated_fst_c, verilated_threads), compiled with the model's flags, as a
# static library for the CMake executable that links the model (verif/gls/CMakeLists.txt).
libverilated.a: $(VK_GLOBAL_OBJS)
	$(AR) rcs $@ $^
