// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_pe with a tiny memory (OMU_PARAM_ROWS rows per bank): memory-full refusal, the sticky
// overflow flag, consistency of the map after refusals, and row reuse through the prune
// stack under prune/expand churn.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "Vomu_pe.h"
#include "omu/sim/events.h"
#include "pe_driver.h"

using omu::Key;
using omu::tb::PeDriver;
using Pe = PeDriver<Vomu_pe>;

namespace {

constexpr unsigned kRows = OMU_PARAM_ROWS;

Key key_at(unsigned i) {
  // Paths that share only the PE root: differ at depth 1.
  return Key{static_cast<uint16_t>((i & 1) << 14 | 0x123), static_cast<uint16_t>(((i >> 1) & 1) << 14 | 0x456),
             static_cast<uint16_t>(((i >> 2) & 1) << 14 | 0x789)};
}

TEST(PeMemFull, RefusesWhenFullAndKeepsTheMap) {
  omu::events::clear();
  omu::Dut<Vomu_pe> dut;
  Pe pe(dut, kRows);
  // The first path takes 15 rows, each further disjoint path 14 rows.
  const unsigned fit = 1 + (kRows - 1 - 15) / 14;
  for (unsigned i = 0; i < fit; ++i) EXPECT_EQ(pe.update(key_at(i), true), omu::UpdateResult::kApplied);
  pe.drain();
  EXPECT_FALSE(dut->overflow_o);
  const unsigned used = dut->rows_used_o;
  // The next disjoint path does not fit: refused, nothing changes, flag and counter set.
  EXPECT_EQ(pe.update(key_at(fit), true), omu::UpdateResult::kRefused);
  pe.drain();
  EXPECT_TRUE(dut->overflow_o);
  EXPECT_EQ(dut->cnt_refused_o, 1u);
  EXPECT_EQ(dut->rows_used_o, used);
  EXPECT_EQ(pe.query(key_at(fit)).status, omu::kTagUnknown);
  ASSERT_FALSE(omu::events::log().empty());
  EXPECT_EQ(omu::events::log().back().kind, omu::events::Kind::kRefuse);
  // Existing voxels still update (no new row needed) and answer queries.
  for (int r = 0; r < 3; ++r)
    for (unsigned i = 0; i < fit; ++i) EXPECT_EQ(pe.update(key_at(i), false), omu::UpdateResult::kApplied);
  EXPECT_EQ(pe.query(key_at(0)).lo, pe.params().hit + 3 * pe.params().miss);
  EXPECT_TRUE(dut->overflow_o);  // sticky
  pe.expect_memory_equal();
  // A sibling of an existing leaf needs no new row either.
  Key sib = key_at(0);
  sib.x ^= 1;
  EXPECT_EQ(pe.update(sib, true), omu::UpdateResult::kApplied);
  // Clearing the flag; the refused update is still refused.
  pe.pulse_err_clear();
  EXPECT_FALSE(dut->overflow_o);
  EXPECT_EQ(pe.update(key_at(fit), true), omu::UpdateResult::kRefused);
  pe.drain();
  EXPECT_TRUE(dut->overflow_o);
  pe.expect_memory_equal();
  // After clearing the map everything fits again.
  pe.clear_map();
  EXPECT_FALSE(dut->overflow_o);
  EXPECT_EQ(pe.update(key_at(fit), true), omu::UpdateResult::kApplied);
  pe.expect_memory_equal();
}

TEST(PeMemFull, ExpansionRefusedInsideAFullMap) {
  omu::Dut<Vomu_pe> dut;
  Pe pe(dut, kRows);
  // Prune a depth-14 block to one leaf, then fill the rest of the memory.
  const Key b{0x1000, 0x1000, 0x1000};
  for (int r = 0; r < 6; ++r)
    for (unsigned i = 0; i < 64; ++i)
      pe.update(Key{uint16_t(b.x + (i & 3)), uint16_t(b.y + ((i >> 2) & 3)), uint16_t(b.z + (i >> 4))}, false);
  pe.drain();
  ASSERT_EQ(pe.query(b).depth, 14);
  unsigned i = 1;
  while (dut->rows_used_o + 14 <= kRows) {
    pe.update(key_at(i++), true);
    pe.drain();
  }
  const unsigned free_rows = kRows - dut->rows_used_o;
  ASSERT_LT(free_rows, 14u);
  // Expanding the pruned depth-14 node needs 2 rows.
  const auto res = pe.update(Key{uint16_t(b.x + 1), b.y, b.z}, true);
  EXPECT_EQ(res, free_rows >= 2 ? omu::UpdateResult::kApplied : omu::UpdateResult::kRefused);
  pe.expect_memory_equal();
}

TEST(PeMemFull, StackReuseKeepsRowsBoundedUnderChurn) {
  const uint64_t seed = omu::tb::seed(77);
  omu::Dut<Vomu_pe> dut;
  Pe pe(dut, kRows, omu::tb::patterns::none(), seed);
  pe.set_replay(omu::tb::replay(seed));
  std::mt19937_64 rng(seed);
  const Key b{0x3000, 0x3000, 0x3000};
  unsigned max_used = 0;
  for (int phase = 0; phase < 40; ++phase) {
    const int hit_pct = phase % 2 ? 90 : 5;
    for (int n = 0; n < 400; ++n) {
      const Key k{uint16_t(b.x + rng() % 4), uint16_t(b.y + rng() % 4), uint16_t(b.z + rng() % 4)};
      pe.update(k, int(rng() % 100) < hit_pct);
    }
    pe.drain();
    max_used = std::max<unsigned>(max_used, dut->rows_used_o);
  }
  // 64 voxels need at most 13 + 1 + 8 rows (path to depth 14, its row, 8 depth-15 rows)
  // plus row 0: churn must reuse freed rows instead of leaking them.
  EXPECT_LE(max_used, 23u);
  EXPECT_EQ(dut->cnt_refused_o, 0u);
  EXPECT_GE(dut->cnt_prunes_o, 20u);
  EXPECT_GE(dut->cnt_expands_o, 20u);
  pe.expect_memory_equal();
}

}  // namespace
