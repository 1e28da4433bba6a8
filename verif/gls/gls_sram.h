// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The initial contents of the SRAM model of the gate-level simulations
// (verif/gls/omu_sram_1rw_macro.sv): its DPI-C import omu_gls_sram_init (gls_sram.cpp) gives
// each word a hash of the seed set here, the instance's path below the compared block (the
// part after "u_rtl." or "u_gl.", without the escapes of the netlist's flattened names:
// "\u_core.gen_pe[0].u_pe.gen_bank[3].u_bank.u_macro " and
// "u_core.gen_pe[0].u_pe.gen_bank[3].u_bank.u_macro" are the same SRAM) and the address. So
// the RTL side and the netlist side start with the same random contents, which follow the
// test seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace omu::gls {

// The seed of the contents; set before the model is built (its initial blocks call the DPI).
void set_sram_seed(uint64_t seed);

// Every SRAM instance initialised since the last set_sram_seed() (full Verilog path).
const std::vector<std::string>& sram_instances();

}  // namespace omu::gls
