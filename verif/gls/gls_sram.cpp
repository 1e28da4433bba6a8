// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_gls_sram_init, the DPI-C import of verif/gls/omu_sram_1rw_macro.sv (gls_sram.h).
#include "gls_sram.h"

#include <cstdio>
#include <cstdlib>

namespace omu::gls {
namespace {

uint64_t g_seed = 0;
std::vector<std::string> g_instances;

uint64_t mix64(uint64_t x) {  // splitmix64's finalizer
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// The path below the compared block, without escapes (gls_sram.h).
std::string below_block(const std::string& inst) {
  for (const char* side : {"u_rtl.", "u_gl."}) {
    const size_t q = inst.find(side);
    if (q == std::string::npos) continue;
    std::string s;
    for (char c : inst.substr(q + std::string(side).size()))
      if (c != '\\' && c != ' ') s += c;
    return s;
  }
  std::fprintf(stderr, "omu_gls_sram_init: SRAM instance '%s' is not below u_rtl or u_gl\n", inst.c_str());
  std::abort();
}

}  // namespace

void set_sram_seed(uint64_t seed) {
  g_seed = seed;
  g_instances.clear();
}

const std::vector<std::string>& sram_instances() { return g_instances; }

}  // namespace omu::gls

// The initial word `addr` of an SRAM instance (addr = Depth: its output register).
extern "C" unsigned long long omu_gls_sram_init(const char* inst, unsigned int addr) {
  const std::string s = omu::gls::below_block(inst);
  if (addr == 0) omu::gls::g_instances.push_back(std::string(inst));
  uint64_t h = omu::gls::mix64(omu::gls::g_seed);
  for (char c : s) h = omu::gls::mix64(h ^ static_cast<unsigned char>(c));
  return omu::gls::mix64(h ^ addr);
}
