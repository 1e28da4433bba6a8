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
  pe.drain();  // the clear waits in the PE's request queue for a cycle
  EXPECT_FALSE(dut->overflow_o);
  EXPECT_EQ(pe.update(key_at(fit), true), omu::UpdateResult::kApplied);
  pe.expect_memory_equal();
}

// An update inside a pruned node expands it: one new row per level below the node. With fewer
// rows free than that, the RTL refuses the update (cnt_refused_o, overflow_o, a REFUSE event
// naming the pruned node and the rows it needs) and changes nothing; an update that needs no
// more rows than are free is still applied.
TEST(PeMemFull, ExpansionRefusedInsideAFullMap) {
  omu::Dut<Vomu_pe> dut;
  Pe pe(dut, kRows);
  // A 4x4x4 block driven to the miss clamp prunes to one node at depth 14.
  const Key b{0x1000, 0x1000, 0x1000};
  for (int r = 0; r < 6; ++r)
    for (unsigned i = 0; i < 64; ++i)
      pe.update(Key{uint16_t(b.x + (i & 3)), uint16_t(b.y + ((i >> 2) & 3)), uint16_t(b.z + (i >> 4))}, false);
  pe.drain();
  const omu::QueryResult pruned = pe.query(b);
  ASSERT_EQ(pruned.depth, 14);
  // Fill the memory to exactly one free row: disjoint paths (14 rows each) while more than 14
  // rows are free, then a path that leaves key_at(1)'s at the depth where it needs all but one
  // of the rest (flipping bit j of a key branches off at depth 16 - j: j new rows).
  unsigned i = 1;
  while (dut->rows_used_o + 14 < kRows) {
    ASSERT_EQ(pe.update(key_at(i++), true), omu::UpdateResult::kApplied);
    pe.drain();
  }
  const unsigned free_rows = kRows - dut->rows_used_o;
  ASSERT_GE(free_rows, 1u);
  ASSERT_LE(free_rows, 14u);
  if (free_rows > 1) {
    Key k = key_at(1);
    k.x ^= uint16_t(1u << (free_rows - 1));
    ASSERT_EQ(pe.update(k, true), omu::UpdateResult::kApplied);
    pe.drain();
  }
  ASSERT_EQ(kRows - dut->rows_used_o, 1u) << "the fill must leave exactly one free row";
  ASSERT_EQ(dut->cnt_refused_o, 0u);
  ASSERT_FALSE(dut->overflow_o);
  const unsigned used = dut->rows_used_o;
  const uint64_t expands = dut->cnt_expands_o;

  // A hit inside the pruned block: expanding the depth-14 node needs 2 rows, 1 is free.
  const Key inside{uint16_t(b.x + 1), b.y, b.z};
  omu::events::clear();
  pe.update(inside, true);
  pe.drain();
  EXPECT_EQ(dut->cnt_refused_o, 1u) << "the RTL did not count the refused expansion";
  EXPECT_TRUE(dut->overflow_o);
  EXPECT_EQ(dut->rows_used_o, used);
  EXPECT_EQ(dut->cnt_expands_o, expands);
  ASSERT_EQ(omu::events::log().size(), 1u);
  const omu::events::Event e = omu::events::log().front();
  EXPECT_EQ(e.kind, omu::events::Kind::kRefuse) << omu::events::to_string(e);
  EXPECT_EQ(e.depth, 14) << omu::events::to_string(e);
  EXPECT_EQ(e.row, 2) << "rows needed: " << omu::events::to_string(e);
  const omu::QueryResult after = pe.query(inside);
  EXPECT_EQ(after.depth, 14);  // still the pruned node, unchanged
  EXPECT_EQ(after.lo, pruned.lo);

  // The free row still takes an update that needs one: a new depth-15 node under key_at(1).
  Key one = key_at(1);
  one.y ^= 2;
  EXPECT_EQ(pe.update(one, true), omu::UpdateResult::kApplied);
  pe.drain();
  EXPECT_EQ(dut->cnt_refused_o, 1u);
  EXPECT_EQ(dut->rows_used_o, kRows);
  // Full now; the expansion is refused again.
  pe.update(inside, true);
  pe.drain();
  EXPECT_EQ(dut->cnt_refused_o, 2u);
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
    // End the phase with all 64 voxels at the clamp of its direction (16 sweeps reach either
    // clamp from the other): the box prunes to one depth-14 leaf, and the next phase's first
    // update expands it again, whatever the seed.
    for (int sweep = 0; sweep < 16; ++sweep)
      for (unsigned v = 0; v < 64; ++v)
        pe.update(Key{uint16_t(b.x + (v & 3)), uint16_t(b.y + ((v >> 2) & 3)), uint16_t(b.z + (v >> 4))},
                  phase % 2 == 1);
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
