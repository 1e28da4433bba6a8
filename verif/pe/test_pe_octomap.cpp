// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_pe against OctoMap itself (octomap::OcTree::updateNode on the same key stream):
//   - OctoMap run with the hardware's quantised parameters (value / 4096 as float) must give
//     the identical tree: same leaves, depths, values and node count;
//   - OctoMap run with its own float defaults must give the same structure, node count and
//     classification of every touched voxel; the largest log-odds difference is reported.
// Streams: random keys, clustered keys (prune/expand cascades), saturating runs, and the voxel
// keys of real scans (ray semantics, computeRayKeys) restricted to one first-level octant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <unordered_map>
#include <unordered_set>

#include "Vomu_pe.h"
#include "omu/sim/events.h"
#include "omu/ref/octomap_ref.h"
#include "pe_driver.h"

using omu::Key;
using omu::ref::Reference;
using omu::ref::VoxelUpdate;
using omu::tb::PeDriver;
using Pe = PeDriver<Vomu_pe>;

namespace {

constexpr unsigned kRows = OMU_PARAM_ROWS;
constexpr double kRes = 0.2;

uint64_t pack(const Key& k) { return uint64_t(k.x) | uint64_t(k.y) << 16 | uint64_t(k.z) << 32; }

struct RunResult {
  uint64_t updates = 0, distinct = 0, cycles = 0;
  uint64_t svc_min = 0, svc_median = 0, svc_max = 0;
  double svc_mean = 0;
  unsigned rows_used = 0, rows_hwm = 0;
  uint64_t busy = 0, rd_words = 0, wr_words = 0;  // PE counters at the end of the stream
  omu::ref::CompareReport vs_quant, vs_float;
  uint64_t touched_class_mismatch = 0, touched_depth_mismatch = 0;
};

// Streams `ups` (all in `octant`) through the RTL PE (mirrored in the model), OctoMap with
// the quantised parameters and OctoMap with its defaults, then compares everything.
RunResult run_and_compare(const std::vector<VoxelUpdate>& ups, int octant, const std::string& what,
                          double res = kRes) {
  omu::events::set_record(false);
  omu::Dut<Vomu_pe> dut;
  Pe pe(dut, kRows);
  pe.set_replay(what);
  Reference quant = Reference::quantized(res, pe.params());
  Reference flt = Reference::octomap_defaults(res);
  std::unordered_set<uint64_t> touched;
  std::vector<Key> touched_keys;
  const uint64_t c0 = dut.cycle();
  for (const auto& u : ups) {
    pe.update(u.key, u.hit);
    quant.apply(u);
    flt.apply(u);
    if (touched.insert(pack(u.key)).second) touched_keys.push_back(u.key);
  }
  pe.drain();
  RunResult r;
  r.cycles = dut.cycle() - c0;
  r.updates = ups.size();
  r.distinct = touched_keys.size();
  // Service time per update = cycles between consecutive acceptances (the source never idles).
  std::vector<uint64_t> svc;
  auto& acc = pe.accepts();
  for (size_t i = 1; i < acc.size(); ++i) svc.push_back(acc[i] - acc[i - 1]);
  if (!svc.empty()) {
    std::sort(svc.begin(), svc.end());
    r.svc_min = svc.front();
    r.svc_max = svc.back();
    r.svc_median = svc[svc.size() / 2];
    double s = 0;
    for (auto v : svc) s += double(v);
    r.svc_mean = s / double(svc.size());
  }
  r.rows_used = dut->rows_used_o;
  r.rows_hwm = dut->rows_hwm_o;
  // Before the readbacks below (an OpRead flushes the path cache and reads).
  r.busy = dut->cnt_busy_o;
  r.rd_words = dut->cnt_rd_words_o;
  r.wr_words = dut->cnt_wr_words_o;

  // Oracle 1: the model, bit for bit.
  pe.expect_memory_equal();

  // Oracle 2: OctoMap. The RTL's tree, read back through the readback port.
  std::vector<omu::Leaf> leaves;
  const omu::TreeStats st = omu::walk_pe_tree(pe.rtl_fetch(), dut->root_valid_o, octant, kRows,
                                              [&](const omu::Leaf& l) { leaves.push_back(l); });
  r.vs_quant = omu::ref::compare_leaves(quant, octant, leaves, st.nodes, pe.params().occ_thres);
  r.vs_float = omu::ref::compare_leaves(flt, octant, leaves, st.nodes, pe.params().occ_thres);

  // Every touched voxel through the query port against OctoMap's search().
  for (const Key& k : touched_keys) {
    const auto q = pe.query(k);
    const auto f = flt.query(k);
    if (q.status != f.status) {
      if (++r.touched_class_mismatch <= 5)
        ADD_FAILURE() << what << ": class mismatch at key " << omu::ref::to_string(k) << ": omu status "
                      << int(q.status) << " lo " << omu::to_double(q.lo) << ", octomap status "
                      << int(f.status) << " lo " << f.lo;
    }
    if (q.depth != f.depth) ++r.touched_depth_mismatch;
  }
  omu::events::set_record(true);

  std::printf(
      "[omu] %s: %llu updates (%llu distinct voxels), %llu cycles; PE cycles/update min %llu "
      "median %llu mean %.2f max %llu; rows used %u (high-water %u of %u)\n",
      what.c_str(), (unsigned long long)r.updates, (unsigned long long)r.distinct,
      (unsigned long long)r.cycles, (unsigned long long)r.svc_min, (unsigned long long)r.svc_median,
      r.svc_mean, (unsigned long long)r.svc_max, r.rows_used, r.rows_hwm, kRows);
  const double n = r.updates ? double(r.updates) : 1.0;
  std::printf("[omu]   busy cycles/update %.3f; bank words per update: %.2f read, %.2f written (path cache "
              "not flushed)\n",
              double(r.busy) / n, double(r.rd_words) / n, double(r.wr_words) / n);
  std::printf("[omu]   vs OctoMap quantised params: %s\n", r.vs_quant.summary().c_str());
  std::printf("[omu]   vs OctoMap float defaults:   %s\n", r.vs_float.summary().c_str());
  std::printf("[omu]   touched voxels queried: %llu, class mismatches %llu, depth mismatches %llu\n",
              (unsigned long long)r.distinct, (unsigned long long)r.touched_class_mismatch,
              (unsigned long long)r.touched_depth_mismatch);
  return r;
}

void expect_agreement(const RunResult& r) {
  // Same numbers: the identical tree.
  EXPECT_TRUE(r.vs_quant.ok()) << r.vs_quant.summary();
  // OctoMap's float defaults: same structure, node count and classes.
  EXPECT_EQ(r.vs_float.structure_mismatches, 0u) << r.vs_float.summary();
  EXPECT_EQ(r.vs_float.class_mismatches, 0u) << r.vs_float.summary();
  EXPECT_EQ(r.vs_float.ref_nodes, r.vs_float.dut_nodes) << r.vs_float.summary();
  EXPECT_EQ(r.touched_class_mismatch, 0u);
  EXPECT_EQ(r.touched_depth_mismatch, 0u);
  // Quantisation error: hit/miss are within 2^-13 of OctoMap's, clamps bound the drift.
  EXPECT_LT(r.vs_float.max_abs_logodds_diff, 0.01);
}

Key octant_key(int octant, uint16_t x, uint16_t y, uint16_t z) {
  return Key{static_cast<uint16_t>((octant & 1) << 15 | (x & 0x7fff)),
             static_cast<uint16_t>(((octant >> 1) & 1) << 15 | (y & 0x7fff)),
             static_cast<uint16_t>(((octant >> 2) & 1) << 15 | (z & 0x7fff))};
}

TEST(PeOctomap, RandomKeys) {
  const uint64_t seed = omu::tb::seed(2024);
  std::mt19937_64 rng(seed);
  std::vector<VoxelUpdate> ups;
  for (int i = 0; i < 4000; ++i) {
    // Half spread over a 256^3 region, half over a 32^3 region: shared ancestors and misses.
    const uint16_t m = (i & 1) ? 255 : 31;
    ups.push_back({octant_key(5, 0x4000 + (rng() & m), 0x4000 + (rng() & m), 0x4000 + (rng() & m)),
                   (rng() % 100) < 40});
  }
  expect_agreement(run_and_compare(ups, 5, "random keys seed " + std::to_string(seed)));
}

TEST(PeOctomap, ClusteredCascades) {
  const uint64_t seed = omu::tb::seed(99);
  std::mt19937_64 rng(seed);
  std::vector<VoxelUpdate> ups;
  // Sweep whole 16^3 blocks to a clamp (prunes cascade up to depth 12), then poke them.
  for (int phase = 0; phase < 6; ++phase) {
    const bool hit_phase = phase % 2;
    for (int rep = 0; rep < 6; ++rep)
      for (uint16_t z = 0; z < 16; ++z)
        for (uint16_t y = 0; y < 16; ++y)
          for (uint16_t x = 0; x < 16; ++x)
            if (rng() % 100 < 90) ups.push_back({octant_key(2, 0x1230 + x, 0x4560 + y, 0x7890 + z), hit_phase});
    for (int i = 0; i < 300; ++i)
      ups.push_back({octant_key(2, 0x1230 + rng() % 16, 0x4560 + rng() % 16, 0x7890 + rng() % 16), !hit_phase});
  }
  const auto r = run_and_compare(ups, 2, "clustered seed " + std::to_string(seed));
  expect_agreement(r);
}

TEST(PeOctomap, SaturatingRuns) {
  std::vector<VoxelUpdate> ups;
  // Long runs into both clamps, alternating, over a few neighbouring voxels.
  for (int run = 0; run < 20; ++run)
    for (int i = 0; i < 30; ++i)
      for (uint16_t v = 0; v < 8; ++v)
        ups.push_back({octant_key(7, 0x100 + (v & 1), 0x200 + ((v >> 1) & 1), 0x300 + (v >> 2)),
                       (run % 2 == 0) == (i % 7 != 3)});
  expect_agreement(run_and_compare(ups, 7, "saturating runs"));
}

// The busiest first-level octant of a real scan's ray-semantics update stream.
int busiest_octant(const std::vector<VoxelUpdate>& all) {
  uint64_t n[8] = {};
  for (const auto& u : all) ++n[omu::child_index(u.key, 0)];
  return int(std::max_element(n, n + 8) - n);
}

void run_real(const std::vector<omu::ref::Scan>& scans, double max_range, size_t limit, const std::string& name,
              double res = kRes) {
  const auto all = omu::ref::ray_updates(scans, res, max_range, -1, 0);
  const int oct = busiest_octant(all);
  std::vector<VoxelUpdate> ups;
  for (const auto& u : all)
    if (int(omu::child_index(u.key, 0)) == oct) ups.push_back(u);
  const size_t total = ups.size();
  if (limit && ups.size() > limit) ups.resize(limit);
  std::printf("[omu] %s: %zu ray updates, busiest octant %d has %zu, streaming %zu\n", name.c_str(),
              all.size(), oct, total, ups.size());
  expect_agreement(run_and_compare(ups, oct, name + " octant " + std::to_string(oct), res));
}

TEST(PeOctomap, RealScanDat) {
  // OctoMap's example scan (embedded in the repo, BSD): 88,206 points, one scan, 0.2 m.
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto scans = omu::ref::load_scan_dat(dat);
  run_real(scans, -1, 0, "scan.dat 0.2 m");
}

// Scan semantics' update stream, the other shape a PE sees: every distinct voxel of a scan once
// (a hit if an endpoint is in it, else a miss: insertPointCloud's rule), in Morton order
// (z-order of the key bits, as a sorting stage would send it). One scan, so one update per voxel.
TEST(PeOctomap, RealScanDatDistinctMortonOrder) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto all = omu::ref::ray_updates(omu::ref::load_scan_dat(dat), kRes, -1, -1, 0);
  const int oct = busiest_octant(all);
  std::unordered_map<uint64_t, bool> hit;
  for (const auto& u : all)
    if (int(omu::child_index(u.key, 0)) == oct) hit[pack(u.key)] |= u.hit;
  auto morton = [](const Key& k) {
    uint64_t m = 0;
    for (int b = 15; b >= 0; --b)
      m = (m << 3) | (uint64_t((k.z >> b) & 1) << 2) | (uint64_t((k.y >> b) & 1) << 1) | uint64_t((k.x >> b) & 1);
    return m;
  };
  std::vector<std::pair<uint64_t, VoxelUpdate>> sorted;
  for (const auto& [pk, h] : hit) {
    const Key k{uint16_t(pk & 0xffff), uint16_t((pk >> 16) & 0xffff), uint16_t(pk >> 32)};
    sorted.push_back({morton(k), VoxelUpdate{k, h}});
  }
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<VoxelUpdate> ups;
  for (const auto& e : sorted) ups.push_back(e.second);
  expect_agreement(run_and_compare(ups, oct, "scan.dat 0.2 m distinct voxels, Morton order, octant " + std::to_string(oct)));
}

TEST(PeOctomap, Real3dtkFirstScan) {
  OMU_REQUIRE_DATA(p, omu::tb::DataSet::kShared, "3dtk_dat/3dtk_dat_3scans_registered.graph");
  // The whole scan needs more than 16384 rows in its busiest octant (19,697: docs/integration.md,
  // scripts/synth_rows.py --scan): stream its first 400 k updates. What a PE does when its
  // memory is full is tested on a 64-row PE (test_pe_memfull.cpp), not with this scan.
  run_real(omu::ref::load_graph(p, 1), 30.0, 400000, "3dtk scan 0 0.2 m maxrange 30");
}

// The combined clamped add (../shared/spec/exact-reordering.md, B and A): the stream in windows
// of `window` updates; in each window every voxel's updates, in their order, become one
// (D, L, H) (D' = D + d, L' = clamp(L + d), H' = clamp(H + d), from D = 0, L = -inf, H = +inf;
// D = 0 once L = H), sent once per voxel in the order of first appearance. OctoMap (quantised
// parameters) gets every original update in order: the trees must be identical, and the RTL
// equal to the model (which applies the same combined updates).
struct Combined {
  Key key;
  int32_t d = 0;
  int16_t lo = 0, hi = 0;
  bool started = false;
};

void run_combined(const std::vector<VoxelUpdate>& ups, int octant, size_t window, const std::string& what,
                  bool expect_fewer = true, double res = kRes) {
  omu::events::set_record(false);
  omu::Dut<Vomu_pe> dut;
  Pe pe(dut, kRows);
  pe.set_replay(what);
  const omu::PeParams& p = pe.params();
  Reference quant = Reference::quantized(res, p);
  auto clamp = [&](int32_t v) { return static_cast<int16_t>(std::clamp<int32_t>(v, p.clamp_min, p.clamp_max)); };
  uint64_t sent = 0, noops = 0, max_abs_d = 0;
  for (size_t w0 = 0; w0 < ups.size(); w0 += window) {
    std::vector<Combined> order;
    std::unordered_map<uint64_t, size_t> at;
    for (size_t i = w0; i < std::min(ups.size(), w0 + window); ++i) {
      const auto& u = ups[i];
      quant.apply(u);
      auto [it, fresh] = at.emplace(pack(u.key), order.size());
      if (fresh) order.push_back(Combined{u.key});
      Combined& c = order[it->second];
      const int32_t d = u.hit ? p.hit : p.miss;
      if (!c.started) {
        c = Combined{u.key, d, p.clamp_min, p.clamp_max, true};
      } else {
        c.d += d;
        c.lo = clamp(c.lo + d);
        c.hi = clamp(c.hi + d);
      }
      if (c.lo == c.hi) c.d = 0;  // constant: D no longer matters
    }
    for (const Combined& c : order) {
      max_abs_d = std::max<uint64_t>(max_abs_d, uint64_t(std::abs(c.d)));
      ASSERT_LT(std::abs(c.d), 65536) << "D outside the 17-bit port at key " << omu::ref::to_string(c.key);
      if (pe.update_clamped(c.key, c.d, c.lo, c.hi) == omu::UpdateResult::kNoop) ++noops;
      ++sent;
    }
  }
  pe.drain();
  pe.expect_memory_equal();
  std::vector<omu::Leaf> leaves;
  const omu::TreeStats st = omu::walk_pe_tree(pe.rtl_fetch(), dut->root_valid_o, octant, kRows,
                                              [&](const omu::Leaf& l) { leaves.push_back(l); });
  const auto vs = omu::ref::compare_leaves(quant, octant, leaves, st.nodes, p.occ_thres);
  std::printf("[omu] %s: %zu ray updates in windows of %zu -> %llu combined updates (%llu no-ops), max |D| %llu; "
              "vs OctoMap (every update, quantised params): %s\n",
              what.c_str(), ups.size(), window, (unsigned long long)sent, (unsigned long long)noops,
              (unsigned long long)max_abs_d, vs.summary().c_str());
  EXPECT_TRUE(vs.ok()) << vs.summary();
  EXPECT_LE(sent, ups.size());
  if (expect_fewer) EXPECT_LT(sent, ups.size()) << "the windows did not combine";
}

TEST(PeOctomap, CombinedUpdatesEqualTheirRuns) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto all = omu::ref::ray_updates(omu::ref::load_scan_dat(dat), kRes, -1, -1, 0);
  const int oct = busiest_octant(all);
  std::vector<VoxelUpdate> ups;
  for (const auto& u : all)
    if (int(omu::child_index(u.key, 0)) == oct) ups.push_back(u);
  ups.resize(std::min<size_t>(ups.size(), 400000));
  run_combined(ups, oct, 4096, "scan.dat 0.2 m octant " + std::to_string(oct) + ", first 400 k");
}

TEST(PeOctomap, CombinedSaturatingRunsAndCascades) {
  // Long runs into both clamps (constant functions, L = H) and whole blocks driven to a clamp
  // (prunes), combined over windows of every size from 1 to the whole stream.
  std::vector<VoxelUpdate> ups;
  std::mt19937_64 rng(omu::tb::seed(77));
  for (int run = 0; run < 12; ++run)
    for (int i = 0; i < 25; ++i)
      for (uint16_t v = 0; v < 64; ++v)
        ups.push_back({octant_key(3, 0x100 + (v & 3), 0x200 + ((v >> 2) & 3), 0x300 + (v >> 4)),
                       (run % 2 == 0) == (rng() % 9 != 0)});
  // Windows of 1 and 7 hold no voxel twice (64 voxels in turn): one combined update each.
  for (size_t window : {size_t(1), size_t(7), size_t(640), ups.size()})
    run_combined(ups, 3, window, "saturating blocks, window " + std::to_string(window), window >= 64);
}

TEST(PeOctomap, Real7ScenesTwoFrames) {
  OMU_REQUIRE_DATA(p, omu::tb::DataSet::kShared, "7scenes_tsdf_fusion/7scenes_10frames_sub4.graph");
  run_real(omu::ref::load_graph(p, 2), -1, 0, "7-Scenes frames 0-1 0.05 m", 0.05);
}

}  // namespace
