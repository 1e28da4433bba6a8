// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// System tests of omu_top, driven only through omu::Driver over AXI4-Lite: real scans through
// the ray caster, scheduler and PEs against the bit-exact AccelModel and OctoMap (every leaf
// queried through the query registers, the whole tree through the readback window), and the
// error paths: NaN/out-of-range points, illegal addresses, back-pressure, soft reset in the
// middle of a scan. Every TopHarness fails its test when an RTL assertion fires or the bus model
// sees an AXI4-Lite protocol error (top_harness.h); TopHarnessChecks.* prove that it does.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "omu/driver/omu_regs.h"
#include "tb.h"
#include "top_harness.h"

using omu::Key;
using omu::tb::TopHarness;

namespace {

constexpr unsigned kRows = OMU_PARAM_ROWS;

omu::ref::Scan load_first_scan(const std::string& path, size_t max_points = 0) {
  auto scans = omu::ref::load_scans(path, 1);
  omu::ref::Scan s = scans.at(0);
  if (max_points && s.points.size() > max_points) {
    omu::ref::Scan t;
    t.origin = s.origin;
    for (size_t i = 0; i < max_points; ++i) t.points.push_back(s.points[i]);
    return t;
  }
  return s;
}

using omu::tb::DataSet;

TEST(Top, IdentityAndParameters) {
  TopHarness h(kRows);
  const auto& info = h.drv().info();
  EXPECT_EQ(info.num_pes, 8u);
  EXPECT_EQ(info.rows, kRows);
  EXPECT_EQ(info.tree_depth, 16u);
  EXPECT_EQ(info.logodds_frac, 12u);
  EXPECT_GT(info.cmd_fifo_depth, 0u);
  EXPECT_TRUE(h.drv().idle());
  EXPECT_EQ(h.drv().errors().raw, 0u);
}

// The main system test: OctoMap's scan.dat (embedded), the first points through everything,
// against the model, OctoMap fed the model's keys, and OctoMap's own insertRay per point.
TEST(Top, RealScanMatchesModelAndOctomap) {
  OMU_REQUIRE_DATA(dat, DataSet::kRepo, "scan.dat.bz2");
  TopHarness h(kRows);
  h.mirror().keep_insert_ray_tree();  // and OctoMap's own insertRay, point by point
  const auto s = load_first_scan(dat, 10000);
  const uint64_t c0 = h.drv().counters().cycles;
  h.scan(s);
  h.drv().wait_idle();
  const auto c = h.drv().counters();
  const double cyc = double(c.cycles - c0);
  std::printf("[omu] top, scan.dat first %zu points at 0.2 m (ray semantics): %llu rays, %llu voxel updates, "
              "%.0f cycles, %.2f cycles/update; PE busy %%:",
              s.points.size(), (unsigned long long)c.rays, (unsigned long long)c.voxel_updates, cyc,
              cyc / double(c.voxel_updates));
  for (unsigned p = 0; p < 8; ++p) std::printf(" %.1f", 100.0 * double(c.pe[p].busy) / cyc);
  std::printf("; rows high-water:");
  for (unsigned p = 0; p < 8; ++p) std::printf(" %u", c.pe[p].rows_hwm);
  std::printf("\n");
  ASSERT_FALSE(h.drv().errors().overflow()) << "memory full: the test needs more rows per bank";
  h.expect_counters_equal();
  const uint64_t q = h.expect_octomap_equal();
  std::printf("[omu]   %llu OctoMap leaves queried through QUERY_*, all equal\n", (unsigned long long)q);
}

// A real scan graph through the whole top: 7-Scenes frame 0 (Kinect, 17 k points) at 0.05 m.
TEST(Top, Real7ScenesGraphFrame) {
  OMU_REQUIRE_DATA(graph, DataSet::kShared, "7scenes_tsdf_fusion/7scenes_10frames_sub4.graph");
  omu::tb::TopHarness h(kRows, {}, omu::tb::seed(), 0.05);
  h.mirror().keep_insert_ray_tree();
  const auto s = load_first_scan(graph);
  const uint64_t c0 = h.drv().counters().cycles;
  h.scan(s);
  h.drv().wait_idle();
  const auto c = h.drv().counters();
  const double cyc = double(c.cycles - c0);
  std::printf("[omu] top, 7-Scenes frame 0 at 0.05 m (ray semantics): %zu points, %llu rays, %llu voxel updates, "
              "%.0f cycles, %.2f cycles/update; PE busy %%:",
              s.points.size(), (unsigned long long)c.rays, (unsigned long long)c.voxel_updates, cyc,
              cyc / double(c.voxel_updates));
  for (unsigned p = 0; p < 8; ++p) std::printf(" %.1f", 100.0 * double(c.pe[p].busy) / cyc);
  std::printf("; rows high-water:");
  for (unsigned p = 0; p < 8; ++p) std::printf(" %u", c.pe[p].rows_hwm);
  std::printf("\n");
  ASSERT_FALSE(h.drv().errors().overflow());
  h.expect_counters_equal();
  const uint64_t q = h.expect_octomap_equal();
  std::printf("[omu]   %llu OctoMap leaves queried through QUERY_*, all equal\n", (unsigned long long)q);
}

TEST(Top, SphericalGraphFullScan) {
  OMU_REQUIRE_DATA(graph, DataSet::kShared, "octomap/spherical_scan.graph");
  TopHarness h(kRows);
  h.mirror().keep_insert_ray_tree();
  h.scan(load_first_scan(graph));
  h.expect_counters_equal();
  h.expect_memory_equal();
  h.expect_octomap_equal();
}

TEST(Top, NanInfAndOutOfRangePointsAreRejected) {
  TopHarness h(kRows);
  h.set_origin(0.5f, 0.5f, 0.5f);
  h.point(3.0f, 1.0f, 0.5f);
  h.drv().wait_idle();
  const auto before = h.drv().counters();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(h.point(nan, 1.0f, 1.0f), omu::RayResult::kRejectNan);
  EXPECT_EQ(h.point(1.0f, -inf, 1.0f), omu::RayResult::kRejectNan);
  EXPECT_EQ(h.point(1e5f, 1.0f, 1.0f), omu::RayResult::kRejectRange);   // key 532768 > 65535
  EXPECT_EQ(h.point(1.0f, -7000.0f, 1.0f), omu::RayResult::kRejectRange);
  h.drv().wait_idle();
  const auto after = h.drv().counters();
  EXPECT_EQ(after.points_rejected - before.points_rejected, 4u);
  EXPECT_EQ(after.voxel_updates, before.voxel_updates);  // nothing reached the PEs
  const auto e = h.drv().errors();
  EXPECT_TRUE(e.point_nan());
  EXPECT_TRUE(e.point_range());
  h.drv().clear_errors();
  EXPECT_EQ(h.drv().errors().raw, 0u);
  // The map is untouched and later points still work.
  h.point(-2.0f, 0.7f, 0.5f);
  h.expect_counters_equal();
  h.expect_memory_equal();
  h.expect_octomap_equal();
}

TEST(Top, IllegalAccessesAnswerSlverrAndChangeNothing) {
  TopHarness h(kRows);
  auto& bus = h.bus();
  namespace r = omu::regs;
  const uint32_t rows = bus.read32(r::kRows);
  bus.write32(r::kRows, 0x1234);  // read-only
  EXPECT_EQ(bus.last_resp(), omu::AxiResp::kSlvErr);
  EXPECT_EQ(bus.read32(r::kRows), rows);
  bus.read32(0xFFC);  // unmapped
  EXPECT_EQ(bus.last_resp(), omu::AxiResp::kSlvErr);
  bus.write32(0x0FC, 1);  // reserved
  EXPECT_EQ(bus.last_resp(), omu::AxiResp::kSlvErr);
  bus.read32(r::kHit + 2);  // unaligned
  EXPECT_EQ(bus.last_resp(), omu::AxiResp::kSlvErr);
  EXPECT_TRUE(h.drv().errors().axi_error());
  EXPECT_EQ(bus.read32(r::kHit), uint32_t(uint16_t(h.cfg().params.hit)));
  h.drv().clear_errors();
  EXPECT_FALSE(h.drv().errors().axi_error());
}

// Back-pressure everywhere: random AXI master stalls and orders, a command FIFO that fills
// (points arrive faster than the PEs drain them), full per-PE queues.
class TopBackpressure : public ::testing::TestWithParam<int> {};

TEST_P(TopBackpressure, ScanUnderRandomAxiTiming) {
  const uint64_t seed = omu::tb::seed(1000 + GetParam());
  omu::AxiLiteTiming t;
  t.order = omu::AxiLiteTiming::Order::kRandom;
  t.max_valid_delay = GetParam() % 2 ? 3 : 0;
  t.b_stall = GetParam() >= 2 ? omu::Gate::percent(60) : omu::Gate::never();
  t.r_stall = GetParam() >= 2 ? omu::Gate::percent(60) : omu::Gate::never();
  t.timeout_cycles = 10000000;
  OMU_REQUIRE_DATA(dat, DataSet::kRepo, "scan.dat.bz2");
  TopHarness h(kRows, t, seed);
  std::mt19937_64 rng(seed);
  const auto s = load_first_scan(dat, 1500);
  h.set_origin(0.0f, 0.0f, 0.0f);
  for (size_t i = 0; i < s.points.size(); ++i) {
    h.point(s.points[i].x(), s.points[i].y(), s.points[i].z());
    if (rng() % 50 == 0)
      h.voxel(Key{uint16_t(32768 + rng() % 64), uint16_t(32768 + rng() % 64), uint16_t(32768 + rng() % 8)},
              rng() & 1);
  }
  h.expect_counters_equal();
  h.expect_octomap_equal(2000);
}

INSTANTIATE_TEST_SUITE_P(Axi, TopBackpressure, ::testing::Values(0, 1, 2, 3));

TEST(Top, SoftResetInTheMiddleOfAScan) {
  OMU_REQUIRE_DATA(dat, DataSet::kRepo, "scan.dat.bz2");
  TopHarness h(kRows);
  const auto s = load_first_scan(dat, 600);
  h.set_origin(0, 0, 0);
  for (size_t i = 0; i < 300; ++i) h.drv().push_point(s.points[i].x(), s.points[i].y(), s.points[i].z());
  ASSERT_FALSE(h.drv().idle());  // still busy with the first points
  h.drv().soft_reset();
  h.drv().wait_idle();
  // The datapath restarted: empty map, PE counters back to 0, configuration kept.
  for (bool v : h.drv().pe_root_valid()) EXPECT_FALSE(v);
  const auto c = h.drv().counters();
  for (unsigned p = 0; p < 8; ++p) {
    EXPECT_EQ(c.pe[p].rows_used, 1u);
    EXPECT_EQ(c.pe[p].updates, 0u);
  }
  EXPECT_EQ(h.bus().read32(omu::regs::kHit), uint32_t(uint16_t(h.cfg().params.hit)));
  // A fresh model sees the same as the hardware from here on (the global counters kept
  // counting, so compare the map only).
  h.model() = omu::AccelModel(kRows);
  h.ref().clear();
  for (size_t i = 300; i < 600; ++i) h.point(s.points[i].x(), s.points[i].y(), s.points[i].z());
  h.drv().wait_idle();
  h.expect_memory_equal();
  h.expect_octomap_equal();
}

// Memory full at the top: direct voxel updates on disjoint paths fill PE 0's rows.
TEST(Top, MemoryFullRefusesAndFlags) {
  TopHarness h(kRows);
  std::mt19937_64 rng(3);
  int n = 0;
  while (!h.drv().errors().overflow()) {
    for (int i = 0; i < 64; ++i, ++n)
      h.voxel(Key{uint16_t(rng() & 0x7fff), uint16_t(rng() & 0x7fff), uint16_t(rng() & 0x7fff)}, true);
    h.drv().wait_idle();
    ASSERT_LT(n, 4 * int(kRows)) << "PE 0 never filled";
  }
  const auto c = h.drv().counters();
  EXPECT_GT(c.pe[0].refused, 0u);
  EXPECT_GE(c.pe[0].rows_hwm + 14, kRows);
  // Consistent and queryable; an update that needs no row still works.
  h.voxel(Key{0x0123, 0x0456, 0x0789}, false);
  h.expect_counters_equal();
  h.expect_octomap_equal(3000);
  // Clearing ERR.overflow re-arms it: the next refusal sets it again.
  h.drv().clear_errors(omu::regs::kErrOverflowMask);
  EXPECT_FALSE(h.drv().errors().overflow());
  for (int i = 0; i < 64 && !h.drv().errors().overflow(); ++i) {
    h.voxel(Key{uint16_t(rng() & 0x7fff), uint16_t(rng() & 0x7fff), uint16_t(rng() & 0x7fff)}, true);
    h.drv().wait_idle();
  }
  EXPECT_TRUE(h.drv().errors().overflow());
  h.expect_counters_equal();
}

// Keys at the ends of the key range and at the octant borders (0, 1, 0x7ffe, 0x7fff, 0x8000,
// 0x8001, 0xfffe, 0xffff per axis: 512 voxels in all 8 PEs), as direct voxel updates: hits
// until the 2x2x2 corner blocks prune, then misses on a few. Map, counters and every node word
// against the model and OctoMap; every one of the keys queried through QUERY_* against the
// model's answer.
TEST(Top, ExtremeAndOctantBorderKeys) {
  TopHarness h(kRows);
  const uint16_t v[] = {0, 1, 0x7ffe, 0x7fff, 0x8000, 0x8001, 0xfffe, 0xffff};
  std::vector<Key> keys;
  for (uint16_t x : v)
    for (uint16_t y : v)
      for (uint16_t z : v) keys.push_back(Key{x, y, z});
  for (int round = 0; round < 6; ++round)
    for (const Key& k : keys) h.voxel(k, true);
  for (size_t i = 0; i < keys.size(); i += 7) h.voxel(keys[i], false);
  h.drv().wait_idle();
  const auto c = h.drv().counters();
  for (unsigned p = 0; p < 8; ++p) EXPECT_GT(c.pe[p].updates, 0u) << "PE " << p;
  uint64_t prunes = 0;
  for (unsigned p = 0; p < 8; ++p) prunes += c.pe[p].prunes;
  EXPECT_GE(prunes, 8u);  // each PE's 2x2x2 corner block of hits prunes at least once
  for (const Key& k : keys) {
    const omu::QueryResult q = h.drv().query(k), m = h.model().query(k, h.cfg().params);
    EXPECT_TRUE(q == m) << "key (" << k.x << "," << k.y << "," << k.z << "): rtl status " << int(q.status)
                        << " depth " << int(q.depth) << " lo " << q.lo << ", model status " << int(m.status)
                        << " depth " << int(m.depth) << " lo " << m.lo << "  replay: " << omu::tb::replay();
  }
  h.expect_counters_equal();
  h.expect_memory_equal();
  h.expect_octomap_equal();
}

// A query and a readback written while points are still queued answer after those points
// (the dispatcher holds them until the ray caster has finished every earlier point), not
// when the bus write happens: the end voxel of the last point is unknown before it and known
// after it. Between them, an empty scan (begin_scan, end_scan, no point) changes nothing.
TEST(Top, QueryAndReadbackAnswerAfterQueuedPointsEmptyScanChangesNothing) {
  OMU_REQUIRE_DATA(dat, DataSet::kRepo, "scan.dat.bz2");
  TopHarness h(kRows);
  const auto s = load_first_scan(dat, 300);
  h.set_origin(0, 0, 0);
  for (const auto& p : s.points) h.point(p.x(), p.y(), p.z());
  const auto last = s.points[s.points.size() - 1];
  const Key end = h.drv().point_key(last.x(), last.y(), last.z());
  const omu::QueryResult want = h.model().query(end, h.cfg().params);
  ASSERT_NE(want.status, omu::kTagUnknown) << "the last point's end voxel must be in the model's map";
  ASSERT_TRUE(h.drv().busy()) << "the points must still be in flight for this test to mean anything";
  const omu::QueryResult got = h.drv().query(end);  // no wait_idle before it
  EXPECT_TRUE(got == want) << "query answered before the queued points: status " << int(got.status) << " depth "
                           << int(got.depth) << " lo " << got.lo << ", expected status " << int(want.status)
                           << " depth " << int(want.depth) << " lo " << want.lo;
  // A readback of the PE root of the end voxel's PE, behind more queued points.
  for (const auto& p : s.points) h.point(p.x(), p.y(), p.z());
  const unsigned pe = omu::pe_of(end);
  ASSERT_TRUE(h.drv().busy());
  EXPECT_EQ(h.drv().read_word(pe, 0, 0), h.model().read(pe, 0, 0));
  // An empty scan: no ray, no update, the map and the counters as they were.
  h.drv().wait_idle();
  const auto before = h.drv().counters();
  h.begin_scan();
  h.end_scan();
  h.drv().wait_idle();
  EXPECT_TRUE(h.drv().idle());
  const auto after = h.drv().counters();
  EXPECT_EQ(after.rays, before.rays);
  EXPECT_EQ(after.voxel_updates, before.voxel_updates);
  EXPECT_EQ(after.points_accepted, before.points_accepted);
  h.expect_counters_equal();
  h.expect_octomap_equal(2000);
}

TEST(Top, ClearMapIsOrderedWithTheStream) {
  OMU_REQUIRE_DATA(dat, DataSet::kRepo, "scan.dat.bz2");
  TopHarness h(kRows);
  const auto s = load_first_scan(dat, 400);
  h.set_origin(0, 0, 0);
  for (size_t i = 0; i < 200; ++i) h.point(s.points[i].x(), s.points[i].y(), s.points[i].z());
  h.clear_map();  // no wait: lands behind the 200 points
  for (size_t i = 200; i < 400; ++i) h.point(s.points[i].x(), s.points[i].y(), s.points[i].z());
  h.expect_counters_equal();
  h.expect_memory_equal();
  h.expect_octomap_equal();
}

TEST(Top, ConfigWriteWhileBusyIsFlagged) {
  OMU_REQUIRE_DATA(dat, DataSet::kRepo, "scan.dat.bz2");
  TopHarness h(kRows);
  const auto s = load_first_scan(dat, 100);
  h.set_origin(0, 0, 0);
  for (const auto& p : s.points) h.drv().push_point(p.x(), p.y(), p.z());
  h.bus().write32(omu::regs::kOccThres, 0);
  EXPECT_TRUE(h.drv().errors().write_while_busy());
}

// The exact effect of a configuration write that changes a parameter while the accelerator is
// busy: it takes effect at once (docs/registers.md, ERR.write_while_busy), i.e. the updates the
// PE applies before the write use the old value and every later one the new, none a mixture.
// N hits on one voxel with HIT = 10, then HIT = 200 written while updates are still queued,
// no clamping: the voxel ends at a*10 + (N-a)*200 for the a updates applied before the write,
// with 0 < a < N (some updates were still queued), and the whole memory equals the model given
// the same split.
TEST(Top, ConfigWriteWhileBusyTakesEffectAtOnce) {
  TopHarness h(kRows);
  omu::MapConfig cfg = h.cfg();
  cfg.params.hit = 10;
  cfg.params.clamp_max = 32000;
  h.configure(cfg);
  const Key k{40000, 20000, 30000};
  constexpr int kN = 60;
  constexpr int16_t kNewHit = 200;
  for (int i = 0; i < kN; ++i) h.drv().voxel_update(k, true);
  ASSERT_TRUE(h.drv().busy()) << "the PE must still have queued updates";
  h.bus().write32(omu::regs::kHit, uint32_t(kNewHit));
  EXPECT_TRUE(h.drv().errors().write_while_busy());
  h.drv().wait_idle();
  const omu::QueryResult q = h.drv().query(k);
  ASSERT_EQ(q.status, omu::kTagOccupied);
  const int lo = q.lo, total_new = kN * kNewHit;
  ASSERT_EQ((total_new - lo) % (kNewHit - cfg.params.hit), 0) << "log-odds " << lo << " is no split of old and new";
  const int a = (total_new - lo) / (kNewHit - cfg.params.hit);
  EXPECT_GT(a, 0);
  EXPECT_LT(a, kN) << "the write must act on the updates still queued";
  std::printf("[omu] HIT written while busy: %d of %d updates used the old value, %d the new (log-odds %d)\n", a, kN,
              kN - a, lo);
  omu::AccelModel m(kRows);
  omu::PeParams p = cfg.params;
  for (int i = 0; i < kN; ++i) {
    if (i == a) p.hit = kNewHit;
    m.voxel(k, true, p);
  }
  const omu::MemoryCheck mc = omu::check_memory(h.drv(), m);
  EXPECT_TRUE(mc.ok()) << mc.mismatches << " of " << mc.words << " words differ";
}

// A datapath that does not drain (here: one that drains slower than PUSH_TIMEOUT allows) cannot
// hold the AXI write channel: a push that waits PUSH_TIMEOUT cycles is dropped and answered
// SLVERR (the driver throws PushTimeoutError), ERR.push_timeout is set, and CTRL.soft_reset is
// reachable at once and recovers: idle, an empty map, and new updates work. The dropped point is
// not counted in POINTS_ACCEPTED.
TEST(Top, StuckPushTimesOutAndSoftResetRecovers) {
  TopHarness h(kRows);
  omu::Driver& d = h.drv();
  constexpr uint32_t kTimeout = 300;
  d.set_push_timeout(kTimeout);
  d.set_origin(0.05f, 0.05f, 0.05f);
  // Rays of ~2000 voxels each: the PEs need ~30 k cycles per ray, the command FIFO fills.
  uint64_t accepted = 0;
  bool timed_out = false;
  for (int i = 0; i < 4 * int(d.info().cmd_fifo_depth) + 8 && !timed_out; ++i) {
    try {
      d.push_point(400.0f, 0.05f + 0.2f * float(i % 7), 0.05f);
      ++accepted;
    } catch (const omu::PushTimeoutError& e) {
      timed_out = true;
      std::printf("[omu] push %d: %s\n", i, e.what());
    }
  }
  ASSERT_TRUE(timed_out) << "no push waited " << kTimeout << " cycles";
  EXPECT_TRUE(d.errors().push_timeout());
  EXPECT_TRUE(d.busy());
  // The write channel is free: soft reset goes through while the datapath is still busy.
  d.soft_reset();
  d.wait_idle(1000);
  EXPECT_TRUE(d.idle());
  const auto c = d.counters();
  EXPECT_EQ(c.points_accepted, accepted) << "the dropped point was counted";
  const omu::TreeStats st = d.walk_map();
  EXPECT_EQ(st.leaves, 0u) << "soft reset empties the map";
  d.clear_errors();
  EXPECT_EQ(d.errors().raw, 0u);
  // Back to normal: an update lands, and pushes wait as long as they need under the reset value.
  d.set_push_timeout(omu::regs::kPushTimeoutReset);
  d.voxel_update(Key{33000, 33000, 33000}, true);
  EXPECT_EQ(d.query(Key{33000, 33000, 33000}).status, omu::kTagOccupied);
  EXPECT_EQ(d.errors().raw, 0u);
}

// ---------------------------------------------------------------------------------------------
// STATUS against the register map (docs/registers.md): STATUS.idle is "not busy and no scan
// open", STATUS.busy is the datapath alone, CTRL.soft_reset aborts an open scan.
// ---------------------------------------------------------------------------------------------
TEST(Top, ScanOpenKeepsIdleLowAndSoftResetAbortsIt) {
  namespace r = omu::regs;
  TopHarness h(kRows);
  auto status = [&] { return h.bus().read32(r::kStatus); };
  auto bits = [&](uint32_t s) {
    return std::string("busy ") + std::to_string(bool(s & r::kStatusBusyMask)) + " idle " +
           std::to_string(bool(s & r::kStatusIdleMask)) + " scan_open " + std::to_string(bool(s & r::kStatusScanOpenMask));
  };
  auto expect_status = [&](bool busy, bool idle, bool open, const char* when) {
    const uint32_t s = status();
    EXPECT_EQ(bool(s & r::kStatusBusyMask), busy) << when << ": " << bits(s);
    EXPECT_EQ(bool(s & r::kStatusIdleMask), idle) << when << ": " << bits(s);
    EXPECT_EQ(bool(s & r::kStatusScanOpenMask), open) << when << ": " << bits(s);
  };
  expect_status(false, true, false, "after reset");
  h.set_origin(0.5f, 0.5f, 0.5f);
  h.begin_scan();
  expect_status(false, false, true, "scan open, nothing pushed");
  h.point(3.0f, 1.0f, 0.5f);
  h.point(-2.0f, 0.7f, 0.5f);
  h.set_origin(0.4f, 0.5f, 0.5f);  // waits for STATUS.busy, so it returns inside the open scan
  h.point(0.4f, 3.0f, 0.5f);
  uint64_t polls = 0;
  while (status() & r::kStatusBusyMask) ASSERT_LT(++polls, 100000u) << "the rays never finished";
  expect_status(false, false, true, "scan open, its points done");
  h.end_scan();
  expect_status(false, true, false, "after CTRL.end_scan");
  h.expect_counters_equal();
  h.expect_octomap_equal();

  // Soft reset aborts the scan; in the same write as begin_scan the new scan opens after it.
  h.begin_scan();
  expect_status(false, false, true, "second scan open");
  h.drv().soft_reset();
  expect_status(false, true, false, "after CTRL.soft_reset");
  h.bus().write32(r::kCtrl, r::kCtrlSoftResetMask | r::kCtrlBeginScanMask);
  expect_status(false, false, true, "after CTRL.soft_reset | CTRL.begin_scan");
  h.bus().write32(r::kCtrl, r::kCtrlBeginScanMask | r::kCtrlEndScanMask);
  expect_status(false, true, false, "after CTRL.begin_scan | CTRL.end_scan (end wins)");
}

// ---------------------------------------------------------------------------------------------
// The harness itself: an RTL assertion or an AXI4-Lite protocol error fails the test that owns
// the TopHarness. Each case builds and destroys a harness inside EXPECT_NONFATAL_FAILURE, which
// passes only if exactly one non-fatal failure containing the text was reported: the one of
// TopHarness's destructor.
// ---------------------------------------------------------------------------------------------
TEST(TopHarnessChecks, WithdrawnAwvalidFailsTheTest) {
  bool violated = false;
  ::testing::internal::CaptureStdout();  // Verilator prints the failing assertion here
  EXPECT_NONFATAL_FAILURE(
      {
        TopHarness h(kRows);
        auto& m = h.dut().model();
        // AWVALID with its address but no WVALID: the slave waits for W (awready stays low) ...
        m.s_axil_awaddr = omu::regs::kHit;
        m.s_axil_awvalid = 1;
        m.s_axil_wvalid = 0;
        h.dut().eval();
        violated = !m.s_axil_awready;
        h.dut().tick();
        // ... and the master withdraws AWVALID before the handshake: AXI forbids it.
        m.s_axil_awvalid = 0;
        h.dut().ticks(4);
      },
      "RTL assertion failure");
  std::fflush(stdout);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_TRUE(violated) << "awready was high: the test did not withdraw AWVALID in the middle of a handshake";
  EXPECT_NE(out.find("AwHold_M_A"), std::string::npos) << "the slave's AwHold_M_A did not fire; output:\n" << out;
}

TEST(TopHarnessChecks, BusProtocolErrorFailsTheTest) {
  uint64_t seen = 0;
  EXPECT_NONFATAL_FAILURE(
      {
        TopHarness h(kRows);
        auto& m = h.dut().model();
        // A write the bus model did not issue, driven on the ports directly with BREADY low:
        // the slave's B response is then pending when the bus model runs its next read, and
        // to the bus model that is a BVALID without a write.
        m.s_axil_awaddr = omu::regs::kHit;
        m.s_axil_wdata = 0x0d8f;
        m.s_axil_wstrb = 0xf;
        m.s_axil_awvalid = 1;
        m.s_axil_wvalid = 1;
        m.s_axil_bready = 0;
        for (int i = 0; i < 20; ++i) {
          h.dut().eval();
          const bool done = m.s_axil_awready && m.s_axil_wready;
          h.dut().tick();
          if (done) break;
        }
        m.s_axil_awvalid = 0;
        m.s_axil_wvalid = 0;
        h.dut().ticks(2);
        h.bus().read32(omu::regs::kHit);
        seen = h.bus().protocol_errors();
      },
      "AXI4-Lite protocol error");
  EXPECT_GT(seen, 0u) << "the bus model saw no protocol error";
}

// ---------------------------------------------------------------------------------------------
// Exact replay: a randomized run folded into one fingerprint. The stimulus (AXI timing and
// stalls, the junk on idle inputs, the voxel updates) follows the test seed; the contents of a
// row nothing wrote follow Verilator's random initial state, whose seed the test seed gives.
// ReplayTest.* (verif/host/test_replay.cpp) runs this test with its printed replay line and
// compares the fingerprints.
// ---------------------------------------------------------------------------------------------
TEST(TopReplay, Fingerprint) {
  const uint64_t seed = omu::tb::seed();
  omu::AxiLiteTiming t;
  t.order = omu::AxiLiteTiming::Order::kRandom;
  t.max_valid_delay = 3;
  t.b_stall = omu::Gate::percent(30);
  t.r_stall = omu::Gate::percent(30);
  TopHarness h(kRows, t, seed);
  std::mt19937_64 rng(seed);
  uint64_t fp = 0xcbf29ce484222325ull;  // FNV-1a over every value read back
  auto fold = [&](uint64_t v) {
    for (int i = 0; i < 8; ++i) fp = (fp ^ ((v >> (8 * i)) & 0xff)) * 0x100000001b3ull;
  };
  for (int i = 0; i < 300; ++i) {
    const Key k{uint16_t(32760 + rng() % 16), uint16_t(32760 + rng() % 16), uint16_t(32766 + rng() % 4)};
    h.voxel(k, rng() % 3 != 0);
    if (i % 30 == 29) {
      const omu::QueryResult q = h.drv().query(k);
      fold(uint64_t(q.status) << 32 | uint64_t(q.depth) << 16 | uint16_t(q.lo));
      fold(h.dut().cycle());
    }
  }
  h.expect_counters_equal();
  h.expect_memory_equal();
  const uint64_t stimulus = fp;
  // PE 0's last row: no update reached it, so it holds the random initial state.
  const uint64_t init = h.drv().read_word(0, kRows - 1, 0);
  std::printf("[fingerprint] stimulus %016llx init %016llx cycles %llu\n", (unsigned long long)stimulus,
              (unsigned long long)init, (unsigned long long)h.dut().cycle());
}

}  // namespace
