// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_sram_1rw (Depth and Width from PARAMS in CMakeLists.txt): random reads and writes against a
// C++ array.
// Checks the registered read (data the cycle after the read), that the read data holds
// through idle cycles, and that it is never relied on after a write (the wrapper's contract).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <random>

#include "Vomu_sram_1rw.h"
#include "omu/sim/dut.h"
#include "tb.h"

namespace {

constexpr unsigned kDepth = OMU_PARAM_DEPTH;
static_assert(OMU_PARAM_WIDTH == 64, "the reference array and the random data are 64-bit words");

void idle(omu::Dut<Vomu_sram_1rw>& dut) {
  dut->req_i = 0;
  dut->we_i = 0;
}

void write(omu::Dut<Vomu_sram_1rw>& dut, unsigned addr, uint64_t data) {
  dut->req_i = 1;
  dut->we_i = 1;
  dut->addr_i = addr;
  dut->wdata_i = data;
  dut.tick();
  idle(dut);
}

TEST(Sram, WriteThenReadEveryAddress) {
  omu::Dut<Vomu_sram_1rw> dut;
  idle(dut);
  dut.reset();
  std::array<uint64_t, kDepth> ref{};
  for (unsigned a = 0; a < kDepth; ++a) {
    ref[a] = 0x0123456789abcdefULL ^ (uint64_t{a} * 0x9e3779b97f4a7c15ULL);
    write(dut, a, ref[a]);
  }
  // Back-to-back reads: the data of the read issued at edge t is on rdata_o after edge t.
  for (unsigned a = 0; a < kDepth; ++a) {
    dut->req_i = 1;
    dut->we_i = 0;
    dut->addr_i = kDepth - 1 - a;
    dut.tick();
    ASSERT_EQ(dut->rdata_o, ref[kDepth - 1 - a]) << "addr " << (kDepth - 1 - a);
  }
  EXPECT_FALSE(dut.error());
}

TEST(Sram, ReadDataHoldsWhileIdle) {
  omu::Dut<Vomu_sram_1rw> dut;
  idle(dut);
  dut.reset();
  write(dut, 5, 0xfeedfacecafebeefULL);
  write(dut, 6, 0x1111222233334444ULL);
  dut->req_i = 1;
  dut->we_i = 0;
  dut->addr_i = 5;
  dut.tick();
  idle(dut);
  dut->addr_i = 6;  // address changes without req: no access
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(dut->rdata_o, 0xfeedfacecafebeefULL) << "idle cycle " << i;
    dut.tick();
  }
  EXPECT_FALSE(dut.error());
}

TEST(Sram, RandomAgainstArray) {
  const uint64_t seed = omu::tb::seed(0x5eed0001);
  std::mt19937_64 rng(seed);
  omu::Dut<Vomu_sram_1rw> dut;
  idle(dut);
  dut.reset();

  std::array<uint64_t, kDepth> ref{};
  std::array<bool, kDepth> written{};
  bool rdata_known = false;  // rdata_o holds a checked value (last access was a read)
  uint64_t rdata_exp = 0;
  unsigned reads_checked = 0;

  for (int cyc = 0; cyc < 20000; ++cyc) {
    const unsigned r = rng() % 8;
    const unsigned addr = rng() % kDepth;
    const uint64_t data = rng();
    bool read_issued = false;
    if (r < 3) {  // write
      dut->req_i = 1;
      dut->we_i = 1;
      dut->addr_i = addr;
      dut->wdata_i = data;
      ref[addr] = data;
      written[addr] = true;
      rdata_known = false;  // not specified after a write
    } else if (r < 6) {  // read
      dut->req_i = 1;
      dut->we_i = 0;
      dut->addr_i = addr;
      dut->wdata_i = data;  // must be ignored
      read_issued = true;
    } else {  // idle, random address and data that must be ignored
      dut->req_i = 0;
      dut->we_i = rng() & 1;
      dut->addr_i = addr;
      dut->wdata_i = data;
    }
    dut.tick();
    if (read_issued) {
      rdata_known = written[addr];
      rdata_exp = ref[addr];
    }
    if (rdata_known) {
      ASSERT_EQ(dut->rdata_o, rdata_exp) << "cycle " << dut.cycle() << " seed " << seed;
      ++reads_checked;
    }
  }
  EXPECT_GT(reads_checked, 1000u);
  EXPECT_FALSE(dut.error());
}

}  // namespace
