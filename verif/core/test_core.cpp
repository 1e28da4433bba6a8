// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_core (voxel scheduler, per-PE queues, 8 PEs, root) against CoreModel and OctoMap:
// routing by first-level octant, per-PE order, queries and reads ordered after earlier
// updates, clear broadcast, stall counters, back-pressure on both ports.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "Vomu_core.h"
#include "core_driver.h"
#include "omu/ref/octomap_ref.h"

using omu::Key;
using omu::tb::Pattern;
using Core = omu::tb::CoreDriver<Vomu_core>;

namespace {

constexpr unsigned kRows = OMU_PARAM_ROWS;

Key near_centre(std::mt19937_64& rng, unsigned spread) {
  auto c = [&] { return static_cast<uint16_t>(32768 - spread / 2 + rng() % spread); };
  return Key{c(), c(), c()};
}

// Compares the RTL tree (read back) with OctoMap run on the same stream with the quantised
// parameters: whole-tree node and leaf counts and every leaf of every octant.
void expect_octomap_equal(Core& core, const omu::ref::Reference& ref) {
  std::vector<omu::Leaf> leaves;
  const omu::TreeStats st = omu::CoreModel::walk(core.rtl_fetch(), core.rtl_root_valid(), kRows,
                                                 [&](const omu::Leaf& l) { leaves.push_back(l); });
  EXPECT_EQ(st.nodes, ref.size());
  EXPECT_EQ(st.leaves, ref.leaves());
  for (int oct = 0; oct < 8; ++oct) {
    std::vector<omu::Leaf> mine;
    uint64_t nodes = 0;
    for (const auto& l : leaves)
      if (int(omu::pe_of(l.key)) == oct) mine.push_back(l);
    const auto s = ref.octant_stats(oct);
    const auto& pm = core.model().pe(oct);
    if (pm.root_valid())
      nodes = omu::walk_pe_tree([&](unsigned r, unsigned b) { return pm.word(r, b); }, true, oct, kRows).nodes;
    const auto rep = omu::ref::compare_leaves(ref, oct, mine, nodes, core.params().occ_thres);
    EXPECT_TRUE(rep.ok()) << "octant " << oct << ": " << rep.summary();
    EXPECT_EQ(s.nodes, nodes);
  }
}

class CoreRandom : public ::testing::TestWithParam<Pattern> {};

TEST_P(CoreRandom, AllOctantsMatchModelAndOctomap) {
  const uint64_t seed = omu::tb::seed(0xc0de + GetParam().src.pct() * 11 + GetParam().sink.pct());
  omu::Dut<Vomu_core> dut;
  Core core(dut, kRows, GetParam(), seed);
  core.set_replay(omu::tb::replay(seed));
  auto ref = omu::ref::Reference::quantized(0.2, core.params());
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 6000; ++i) {
    const Key k = near_centre(rng, i % 3 ? 64 : 1024);
    const bool hit = rng() % 100 < 35;
    core.update(k, hit);
    ref.apply({k, hit});
    if (i % 97 == 0) core.query(near_centre(rng, 64));
  }
  core.expect_state_equal();
  expect_octomap_equal(core, ref);
}

INSTANTIATE_TEST_SUITE_P(Handshake, CoreRandom,
                         ::testing::Values(omu::tb::patterns::none(), omu::tb::patterns::source_idle(50),
                                           omu::tb::patterns::sink_stall(70), omu::tb::patterns::both_random(30, 50)),
                         [](const auto& info) { return info.param.name; });

TEST(Core, OnePeBurstStallsAndCounts) {
  omu::Dut<Vomu_core> dut;
  Core core(dut, kRows);
  // 200 updates to PE 6 back to back: its queue fills, the stream stalls, nothing is lost.
  // Every update creates a voxel (the decision, then at least one level of the walk up: two
  // cycles or more), so a stream of one update per cycle waits at least once per update.
  for (int i = 0; i < 200; ++i) core.update(Key{uint16_t(0x1000 + i), uint16_t(0x9000), uint16_t(0x9000)}, true);
  core.drain();
  EXPECT_GE(core.blocked(6), 200u);
  EXPECT_EQ(core.counter(dut->cnt_updates_o, 6), 200u);
  EXPECT_EQ(core.counter(dut->cnt_updates_o, 0), 0u);
  core.expect_state_equal();
}

TEST(Core, QueriesSeeEarlierUpdatesAndClearIsOrdered) {
  omu::Dut<Vomu_core> dut;
  Core core(dut, kRows);
  std::mt19937_64 rng(5);
  // A query right behind an update in the same queue must see it (no drain in between).
  for (int i = 0; i < 50; ++i) {
    const Key k = near_centre(rng, 4096);
    core.update(k, true);
    const auto q = core.query(k);
    EXPECT_NE(q.status, omu::kTagUnknown);
    EXPECT_EQ(q.depth, 16);
  }
  // Updates, then a clear, then more updates, without draining: per-PE order is kept.
  for (int i = 0; i < 100; ++i) core.update(near_centre(rng, 256), false);
  core.clear_map();
  std::vector<Key> after;
  for (int i = 0; i < 40; ++i) {
    after.push_back(near_centre(rng, 256));
    core.update(after.back(), true);
  }
  core.expect_state_equal();
  for (const Key& k : after) EXPECT_EQ(core.query(k).status, omu::kTagOccupied);
}

TEST(Core, RealScanAllOctants) {
  // OctoMap's scan.dat (embedded), ray semantics at 0.2 m, first 400 k updates in order.
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto scans = omu::ref::load_scan_dat(dat);
  const auto ups = omu::ref::ray_updates(scans, 0.2, -1, -1, 400000);
  omu::Dut<Vomu_core> dut;
  Core core(dut, kRows);
  auto ref = omu::ref::Reference::quantized(0.2, core.params());
  const uint64_t c0 = dut.cycle();
  for (const auto& u : ups) {
    core.update(u.key, u.hit);
    ref.apply(u);
  }
  core.drain();
  const uint64_t cycles = dut.cycle() - c0;
  std::printf("[omu] core, scan.dat 0.2 m, first %zu ray updates: %llu cycles, %.2f cycles/update; PE busy %%:",
              ups.size(), (unsigned long long)cycles, double(cycles) / double(ups.size()));
  for (unsigned p = 0; p < 8; ++p)
    std::printf(" %.1f", 100.0 * double(core.counter(dut->cnt_busy_o, p)) / double(cycles));
  std::printf("\n");
  core.expect_state_equal();
  expect_octomap_equal(core, ref);
}

}  // namespace
