// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_pe against its bit-exact C++ model (PeModel): directed cases for every path of
// updateNode (create, prune, cascade, expand, clamp no-op), queries, the readback port and
// randomized streams under idle/back-pressure patterns. Replay a random test with the
// OMU_SEED printed in its output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "Vomu_pe.h"
#include "omu/sim/events.h"
#include "pe_driver.h"

using omu::Key;
using omu::tb::Pattern;
using omu::tb::PeDriver;
using Pe = PeDriver<Vomu_pe>;

namespace {

constexpr unsigned kRows = OMU_PARAM_ROWS;

// A key in octant 0 near the middle of it.
Key base_key() { return Key{0x2000, 0x2400, 0x2800}; }

Key offset(Key k, int dx, int dy, int dz) {
  return Key{static_cast<uint16_t>(k.x + dx), static_cast<uint16_t>(k.y + dy),
             static_cast<uint16_t>(k.z + dz)};
}

size_t count_events(omu::events::Kind kind) {
  const auto& l = omu::events::log();
  return std::count_if(l.begin(), l.end(), [&](const omu::events::Event& e) { return e.kind == kind; });
}

class PeTest : public ::testing::Test {
 protected:
  void SetUp() override { omu::events::clear(); }
  omu::Dut<Vomu_pe> dut;
};

TEST_F(PeTest, LoneVoxelCreatesFullPath) {
  Pe pe(dut, kRows);
  const Key k = base_key();
  EXPECT_EQ(pe.update(k, true), omu::UpdateResult::kApplied);
  pe.drain();
  // 15 new rows (children of depths 1..15) plus the reserved row 0.
  EXPECT_EQ(dut->rows_used_o, 16u);
  EXPECT_EQ(count_events(omu::events::Kind::kCreate), 15u);
  const auto q = pe.query(k);
  EXPECT_EQ(q.status, omu::kTagOccupied);
  EXPECT_EQ(q.depth, 16);
  EXPECT_EQ(q.lo, pe.params().hit);
  // The sibling voxel is unknown at depth 16, a voxel in another depth-2 branch at depth 2.
  EXPECT_EQ(pe.query(offset(k, 1, 0, 0)).status, omu::kTagUnknown);
  EXPECT_EQ(pe.query(offset(k, 1, 0, 0)).depth, 16);
  EXPECT_EQ(pe.query(Key{0x6000, 0x2400, 0x2800}).depth, 2);
  // Every ancestor carries the max of its children (OctoMap's inner-node policy).
  EXPECT_EQ(omu::word_lo(dut->root_word_o), pe.params().hit);
  pe.expect_memory_equal();
}

TEST_F(PeTest, EightEqualSiblingsPruneAndCascade) {
  Pe pe(dut, kRows);
  const Key k = base_key();  // low 3 bits zero: the 8 siblings are k + {0,1}^3
  for (unsigned i = 0; i < 8; ++i) pe.update(offset(k, i & 1, (i >> 1) & 1, (i >> 2) & 1), true);
  pe.drain();
  EXPECT_EQ(dut->cnt_prunes_o, 1u);
  EXPECT_EQ(dut->rows_used_o, 15u);  // the depth-16 row went back on the stack
  auto q = pe.query(k);
  EXPECT_EQ(q.depth, 15);
  EXPECT_EQ(q.status, omu::kTagOccupied);
  pe.expect_memory_equal();

  // Fill the other 7 depth-15 nodes of the same depth-14 parent: the last prune cascades.
  omu::events::clear();
  for (unsigned c = 1; c < 8; ++c)
    for (unsigned i = 0; i < 8; ++i)
      pe.update(offset(k, 2 * (c & 1) + (i & 1), 2 * ((c >> 1) & 1) + ((i >> 1) & 1),
                       2 * ((c >> 2) & 1) + ((i >> 2) & 1)),
                true);
  pe.drain();
  EXPECT_EQ(dut->cnt_prunes_o, 9u);
  q = pe.query(offset(k, 3, 3, 3));
  EXPECT_EQ(q.depth, 14);
  // The cascading update pruned at depth 15 then 14 in the same walk.
  const auto& l = omu::events::log();
  ASSERT_GE(l.size(), 2u);
  EXPECT_EQ(l[l.size() - 2].kind, omu::events::Kind::kPrune);
  EXPECT_EQ(l[l.size() - 2].depth, 15);
  EXPECT_EQ(l.back().kind, omu::events::Kind::kPrune);
  EXPECT_EQ(l.back().depth, 14);
  pe.expect_memory_equal();
}

TEST_F(PeTest, UpdateInsidePrunedRegionExpands) {
  Pe pe(dut, kRows);
  const Key k = base_key();
  for (unsigned i = 0; i < 64; ++i) pe.update(offset(k, i & 3, (i >> 2) & 3, (i >> 4) & 3), false);
  pe.drain();
  ASSERT_EQ(pe.query(k).depth, 14);
  const unsigned rows_before = dut->rows_used_o;
  omu::events::clear();
  pe.update(offset(k, 2, 1, 3), true);  // expands depth 14 and 15
  pe.drain();
  EXPECT_EQ(dut->cnt_expands_o, 2u);
  EXPECT_EQ(count_events(omu::events::Kind::kExpand), 2u);
  EXPECT_EQ(dut->rows_used_o, rows_before + 2);
  const auto q = pe.query(offset(k, 2, 1, 3));
  EXPECT_EQ(q.depth, 16);
  EXPECT_EQ(q.lo, pe.params().miss + pe.params().hit);
  const auto s = pe.query(offset(k, 3, 1, 3));  // an expanded sibling keeps the old value
  EXPECT_EQ(s.depth, 16);
  EXPECT_EQ(s.lo, pe.params().miss);
  EXPECT_EQ(pe.query(offset(k, 0, 0, 0)).depth, 15);
  pe.expect_memory_equal();
}

TEST_F(PeTest, ClampAndEarlyNoop) {
  Pe pe(dut, kRows);
  const Key k = base_key();
  for (int i = 0; i < 12; ++i) pe.update(k, true);
  pe.drain();
  EXPECT_EQ(pe.query(k).lo, pe.params().clamp_max);
  EXPECT_GT(dut->cnt_noops_o, 0u);
  const uint64_t noops = dut->cnt_noops_o;
  pe.update(k, true);  // at the clamp: no-op
  pe.drain();
  EXPECT_EQ(dut->cnt_noops_o, noops + 1);
  for (int i = 0; i < 40; ++i) pe.update(k, false);
  pe.drain();
  EXPECT_EQ(pe.query(k).lo, pe.params().clamp_min);
  EXPECT_EQ(pe.query(k).status, omu::kTagFree);
  pe.expect_memory_equal();
}

TEST_F(PeTest, QueryClassesAndReadback) {
  Pe pe(dut, kRows);
  EXPECT_EQ(pe.query(base_key()).status, omu::kTagUnknown);  // empty map
  EXPECT_EQ(pe.query(base_key()).depth, 1);
  pe.update(base_key(), false);
  EXPECT_EQ(pe.query(base_key()).status, omu::kTagFree);
  pe.update(offset(base_key(), 8, 0, 0), true);
  EXPECT_EQ(pe.query(offset(base_key(), 8, 0, 0)).status, omu::kTagOccupied);
  // A threshold above the hit value turns the same voxel free: queries use the value.
  omu::PeParams p = pe.params();
  p.occ_thres = static_cast<int16_t>(p.hit + 1);
  pe.set_params(p);
  EXPECT_EQ(pe.query(offset(base_key(), 8, 0, 0)).status, omu::kTagFree);
  // Readback of a row outside the memory answers 0.
  EXPECT_EQ(pe.read_word(kRows + 5, 3), 0u);
  pe.expect_memory_equal();
}

TEST_F(PeTest, ClearEmptiesTheMap) {
  Pe pe(dut, kRows);
  for (int i = 0; i < 20; ++i) pe.update(offset(base_key(), i, 0, 0), true);
  pe.clear_map();
  pe.drain();
  EXPECT_EQ(dut->rows_used_o, 1u);
  EXPECT_FALSE(dut->root_valid_o);
  EXPECT_EQ(pe.query(base_key()).status, omu::kTagUnknown);
  pe.update(base_key(), true);
  EXPECT_EQ(pe.query(base_key()).status, omu::kTagOccupied);
  pe.expect_memory_equal();
}

// The assertion macros are live in simulation: a source that withdraws a request before it
// was accepted violates the valid/ready rule and must be caught by ReqStable_A.
TEST_F(PeTest, HandshakeViolationIsCaught) {
  Pe pe(dut, kRows);
  // A new path (about 30 cycles) in progress and a second update waiting: the PE's 2-entry
  // request queue is full, so the next request waits.
  pe.send(omu::tb::kOpUpdate, true, base_key());
  pe.send(omu::tb::kOpUpdate, true, base_key());
  dut->req_valid_i = 1;
  dut->req_i = 0x123;
  dut.tick();
  ASSERT_FALSE(dut->req_ready_o);
  EXPECT_FALSE(dut.error());
  dut->req_valid_i = 0;  // withdrawn while not ready
  dut.tick();
  dut.tick();
  EXPECT_TRUE(dut.error()) << "ReqStable_A did not fire";
}

// clr_i (soft reset) while an update is in flight: at the next edge the PE is in its reset
// state (idle, empty map and allocator, counters 0), and it builds a map from empty again.
TEST_F(PeTest, SoftClearMidUpdateResetsThePe) {
  Pe pe(dut, kRows);
  pe.update(base_key(), true);
  pe.drain();
  ASSERT_TRUE(dut->root_valid_o);
  // A new depth-2 branch: 14 rows to allocate, so the PE is still busy 5 cycles later.
  pe.update(Key{0x6000, 0x2400, 0x2800}, true);
  dut.ticks(5);
  ASSERT_FALSE(dut->idle_o);
  dut->clr_i = 1;
  dut.tick();
  dut->clr_i = 0;
  dut.eval();
  EXPECT_TRUE(dut->idle_o);
  EXPECT_FALSE(dut->root_valid_o);
  EXPECT_FALSE(dut->overflow_o);
  EXPECT_EQ(uint64_t(dut->cnt_updates_o), 0u);
  EXPECT_EQ(uint64_t(dut->cnt_busy_o), 0u);
  EXPECT_EQ(uint64_t(dut->rows_used_o), 1u);
  // From empty again: the lone voxel's full path, 16 rows, found at depth 16.
  pe.update(base_key(), true);
  pe.drain();
  EXPECT_EQ(uint64_t(dut->rows_used_o), 16u);
  EXPECT_EQ(uint64_t(dut->cnt_updates_o), 1u);
  const auto r = pe.query_raw(base_key());
  EXPECT_EQ(r.status, omu::kTagOccupied);
  EXPECT_EQ(r.depth, 16);
  EXPECT_EQ(r.lo, pe.params().hit);
  EXPECT_FALSE(dut.error());
}

// The event log can be switched on and off while the simulation runs.
TEST_F(PeTest, EventLogSwitchesAtRunTime) {
  Pe pe(dut, kRows);
  omu::events::set_record(false);
  pe.update(base_key(), true);
  pe.drain();
  EXPECT_TRUE(omu::events::log().empty());
  omu::events::set_record(true);
  omu::events::set_print(true);
  pe.update(Key{0x6000, 0x2400, 0x2800}, true);
  pe.drain();
  omu::events::set_print(false);
  const auto& l = omu::events::log();
  ASSERT_EQ(l.size(), 14u);  // a new depth-2 branch: rows for depths 2..15
  EXPECT_EQ(l.front().kind, omu::events::Kind::kCreate);
  EXPECT_EQ(l.front().depth, 2);
  EXPECT_EQ(l.back().depth, 15);
  EXPECT_NE(omu::events::to_string(l.front()).find("CREATE"), std::string::npos);
}

// Randomized streams against the model under every handshake pattern.
class PeRandom : public ::testing::TestWithParam<Pattern> {
 protected:
  void SetUp() override { omu::events::clear(); }
};

TEST_P(PeRandom, ClusteredChurnMatchesModel) {
  const uint64_t seed = omu::tb::seed(0x5eed0000 + GetParam().src.pct() * 7 + GetParam().sink.pct());
  omu::Dut<Vomu_pe> dut;
  Pe pe(dut, kRows, GetParam(), seed);
  pe.set_replay(omu::tb::replay(seed));
  std::mt19937_64 rng(seed);
  // Keys in an 8^3 box, in phases that drive whole sub-boxes to a clamp (prunes, cascades)
  // and then poke single voxels inside them (expansions).
  const Key b = base_key();
  for (int phase = 0; phase < 8; ++phase) {
    const int hit_pct = phase % 2 ? 85 : 5;
    const unsigned side = phase % 4 == 3 ? 8 : 4;
    for (int i = 0; i < 1000; ++i) {
      const Key k = offset(b, rng() % side, rng() % side, rng() % side);
      pe.update(k, int(rng() % 100) < hit_pct);
      if (i % 50 == 0) pe.query(offset(b, rng() % 10, rng() % 10, rng() % 10));
    }
  }
  pe.expect_memory_equal();
  EXPECT_GT(dut->cnt_prunes_o, 0u);
  EXPECT_GT(dut->cnt_expands_o, 0u);
}

TEST_P(PeRandom, SparseKeysMatchModel) {
  const uint64_t seed = omu::tb::seed(0xabc0000 + GetParam().src.pct() * 7 + GetParam().sink.pct());
  omu::Dut<Vomu_pe> dut;
  Pe pe(dut, kRows, GetParam(), seed);
  pe.set_replay(omu::tb::replay(seed));
  std::mt19937_64 rng(seed);
  std::vector<Key> seen;
  for (int i = 0; i < 600; ++i) {
    Key k{static_cast<uint16_t>(rng() & 0x7fff), static_cast<uint16_t>(rng() & 0x7fff),
          static_cast<uint16_t>(rng() & 0x7fff)};
    if (!seen.empty() && rng() % 3 == 0) k = seen[rng() % seen.size()];
    seen.push_back(k);
    pe.update(k, rng() & 1);
    if (i % 20 == 0) pe.query(seen[rng() % seen.size()]);
  }
  pe.expect_memory_equal();
}

// The combined clamped add with arbitrary (D, L, H), mixed with hits and misses: D over the
// whole 17-bit range (sums that leave 16 bits), L = H (constant functions), the extreme
// bounds, clustered keys (prunes and expansions of combined values). RTL against the model.
TEST_P(PeRandom, CombinedUpdatesMatchModel) {
  const uint64_t seed = omu::tb::seed(0xc0b0000 + GetParam().src.pct() * 7 + GetParam().sink.pct());
  omu::Dut<Vomu_pe> dut;
  Pe pe(dut, kRows, GetParam(), seed);
  pe.set_replay(omu::tb::replay(seed));
  std::mt19937_64 rng(seed);
  auto s16 = [&] { return static_cast<int16_t>(rng()); };
  for (int i = 0; i < 3000; ++i) {
    const Key k{static_cast<uint16_t>(0x2340 + rng() % 8), static_cast<uint16_t>(0x5670 + rng() % 8),
                static_cast<uint16_t>(0x1230 + rng() % 8)};
    switch (rng() % 6) {
      case 0: pe.update(k, rng() & 1); break;
      case 1: {  // anything
        int16_t lo = s16(), hi = s16();
        if (lo > hi) std::swap(lo, hi);
        pe.update_clamped(k, static_cast<int32_t>(rng() % 131072) - 65536, lo, hi);
        break;
      }
      case 2: {  // constant
        const int16_t v = static_cast<int16_t>(int(rng() % 5) * 1000 - 2000);
        pe.update_clamped(k, static_cast<int32_t>(rng() % 2000) - 1000, v, v);
        break;
      }
      case 3:  // extreme bounds and D
        pe.update_clamped(k, (rng() & 1) ? 65535 : -65536, -32768, 32767);
        break;
      default: {  // a short run of the default parameters, combined
        const omu::PeParams& p = pe.params();
        int32_t d = 0;
        int16_t lo = p.clamp_min, hi = p.clamp_max;
        const int n = 1 + int(rng() % 6);
        for (int j = 0; j < n; ++j) {
          const int32_t u = (rng() & 1) ? p.hit : p.miss;
          if (j == 0) {
            d = u;
          } else {
            d += u;
            lo = static_cast<int16_t>(std::clamp<int32_t>(lo + u, p.clamp_min, p.clamp_max));
            hi = static_cast<int16_t>(std::clamp<int32_t>(hi + u, p.clamp_min, p.clamp_max));
          }
        }
        pe.update_clamped(k, lo == hi ? 0 : d, lo, hi);
      }
    }
    if (i % 50 == 0) pe.query(k);
  }
  pe.expect_memory_equal();
}

INSTANTIATE_TEST_SUITE_P(Handshake, PeRandom,
                         ::testing::Values(omu::tb::patterns::none(), omu::tb::patterns::source_idle(40),
                                           omu::tb::patterns::sink_stall(60),
                                           omu::tb::patterns::both_random(30, 50)),
                         [](const auto& info) { return info.param.name; });

}  // namespace
