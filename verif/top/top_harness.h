// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// TopHarness: the verilated omu_top driven only through omu::Driver over AXI4-Lite, with the
// bit-exact AccelModel and OctoMap (quantised parameters, fed the keys the accelerator
// produced) mirroring every command.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "Vomu_top.h"
#include "omu/accel_model.h"
#include "omu/axil.h"
#include "omu/driver.h"
#include "omu/dut.h"
#include "omu/octomap_ref.h"

namespace omu::tb {

using TopDut = Dut<Vomu_top>;
using TopBus = VerilatedAxiLite<Vomu_top>;

class TopHarness {
 public:
  explicit TopHarness(unsigned rows, AxiLiteTiming timing = {}, uint64_t seed = 1, double res = 0.2)
      : bus_(dut_, 12, timing, seed), model_(rows), res_(res) {
    dut_.reset();
    drv_ = std::make_unique<Driver>(bus_);
    MapConfig c;
    c.resolution = res;
    configure(c);
  }

  void configure(const MapConfig& c) {
    drv_->configure(c);
    cfg_ = c;
    ray_.scale = f32_bits(static_cast<float>(1.0 / c.resolution));
    ray_.max_range = f32_bits(c.max_range > 0 ? static_cast<float>(c.max_range) : -1.0f);
    ref_ = std::make_unique<ref::Reference>(ref::Reference::quantized(c.resolution, c.params));
  }

  void set_origin(float x, float y, float z) {
    drv_->wait_idle();
    drv_->set_origin(x, y, z);
    ray_.origin[0] = f32_bits(x);
    ray_.origin[1] = f32_bits(y);
    ray_.origin[2] = f32_bits(z);
  }

  // One point through the hardware, the model, and OctoMap (on the model's keys).
  RayResult point(float x, float y, float z) {
    drv_->push_point(x, y, z);
    ++pushed_;
    RayPoint p;
    p.p[0] = f32_bits(x);
    p.p[1] = f32_bits(y);
    p.p[2] = f32_bits(z);
    const RayResult r = model_.point(ray_, p, cfg_.params);
    // OctoMap gets the keys the accelerator produced, except updates refused for lack of
    // rows (OctoMap has no memory limit).
    const auto& vox = model_.last_voxels();
    const auto& res = model_.last_results();
    for (size_t i = 0; i < vox.size(); ++i)
      if (res[i] != UpdateResult::kRefused) ref_->apply({vox[i].key, vox[i].hit});
    return r;
  }

  void scan(const ref::Scan& s) {
    set_origin(s.origin.x(), s.origin.y(), s.origin.z());
    for (const auto& pt : s.points) point(pt.x(), pt.y(), pt.z());
  }

  void voxel(const Key& k, bool hit) {
    drv_->voxel_update(k, hit);
    if (model_.voxel(k, hit, cfg_.params) != UpdateResult::kRefused) ref_->apply({k, hit});
  }

  void clear_map() {
    drv_->clear_map();
    model_.clear_map();
    ref_->clear();
  }

  // Counters and flags against the model.
  void expect_counters_equal() {
    drv_->wait_idle();
    const HwCounters c = drv_->counters();
    const AccelCounters& m = model_.counters();
    EXPECT_EQ(c.points_accepted, pushed_);
    EXPECT_EQ(c.rays, m.rays);
    EXPECT_EQ(c.points_rejected, m.points_rejected);
    EXPECT_EQ(c.voxel_updates, m.voxel_updates);
    for (unsigned p = 0; p < kNumPes; ++p) {
      SCOPED_TRACE("PE " + std::to_string(p));
      const PeModel& pm = model_.core().pe(p);
      EXPECT_EQ(c.pe[p].updates, pm.counters().updates);
      EXPECT_EQ(c.pe[p].noops, pm.counters().noops);
      EXPECT_EQ(c.pe[p].prunes, pm.counters().prunes);
      EXPECT_EQ(c.pe[p].expands, pm.counters().expands);
      EXPECT_EQ(c.pe[p].refused, pm.counters().refused);
      EXPECT_EQ(c.pe[p].rows_used, pm.rows_used());
      EXPECT_EQ(c.pe[p].rows_hwm, pm.next_unused());
    }
  }

  // Every node word of every PE (rows below the high-water mark) through the readback
  // window against the model. Slow for big maps: use on small ones.
  void expect_memory_equal() {
    drv_->wait_idle();
    const auto valid = drv_->pe_root_valid();
    uint64_t bad = 0;
    for (unsigned p = 0; p < kNumPes; ++p) {
      const PeModel& pm = model_.core().pe(p);
      EXPECT_EQ(valid[p], pm.root_valid()) << "PE " << p;
      auto check = [&](uint32_t row, unsigned bank) {
        const uint64_t hw = drv_->read_word(p, row, bank), mw = pm.word(row, bank);
        if (hw != mw && ++bad <= 5)
          ADD_FAILURE() << "PE " << p << " row " << row << " bank " << bank << ": hw 0x" << std::hex << hw
                        << " model 0x" << mw;
      };
      if (pm.root_valid()) check(0, 0);
      for (uint32_t row = 1; row < pm.next_unused(); ++row)
        for (unsigned b = 0; b < kNumBanks; ++b) check(row, b);
    }
    EXPECT_EQ(bad, 0u);
  }

  // The accelerator's map against OctoMap (same keys, quantised parameters): the back door
  // (whole tree through the readback window, leaf by leaf, node counts) and the front door
  // (every OctoMap leaf queried through the query registers). Returns leaves queried.
  uint64_t expect_octomap_equal(uint64_t max_queries = ~uint64_t(0)) {
    std::vector<Leaf> leaves;
    const TreeStats st = drv_->walk_map([&](const Leaf& l) { leaves.push_back(l); });
    EXPECT_EQ(st.nodes, ref_->size());
    EXPECT_EQ(st.leaves, ref_->leaves());
    for (int oct = 0; oct < 8; ++oct) {
      std::vector<Leaf> mine;
      for (const auto& l : leaves)
        if (int(pe_of(l.key)) == oct) mine.push_back(l);
      const auto& pm = model_.core().pe(oct);
      const uint64_t nodes =
          pm.root_valid() ? walk_pe_tree([&](unsigned r, unsigned b) { return pm.word(r, b); }, true, oct,
                                         pm.rows()).nodes
                          : 0;
      const auto rep = ref::compare_leaves(*ref_, oct, mine, nodes, cfg_.params.occ_thres);
      EXPECT_TRUE(rep.ok()) << "octant " << oct << ": " << rep.summary();
    }
    uint64_t queried = 0, bad = 0;
    ref_->for_each_leaf([&](const Key& k, int depth, float lo) {
      if (queried >= max_queries) return;
      ++queried;
      const QueryResult q = drv_->query(k);
      const uint8_t want = lo >= to_double(cfg_.params.occ_thres) ? kTagOccupied : kTagFree;
      if ((q.status != want || q.depth != depth || q.lo != to_fixed(lo)) && ++bad <= 5)
        ADD_FAILURE() << "query " << ref::to_string(k) << ": omu status " << int(q.status) << " depth "
                      << int(q.depth) << " lo " << q.lo << ", octomap status " << int(want) << " depth "
                      << depth << " lo " << lo;
    });
    EXPECT_EQ(bad, 0u) << "of " << queried << " leaves queried";
    return queried;
  }

  TopDut& dut() { return dut_; }
  TopBus& bus() { return bus_; }
  Driver& drv() { return *drv_; }
  AccelModel& model() { return model_; }
  ref::Reference& ref() { return *ref_; }
  const MapConfig& cfg() const { return cfg_; }
  uint64_t pushed() const { return pushed_; }

 private:
  TopDut dut_;
  TopBus bus_;
  std::unique_ptr<Driver> drv_;
  AccelModel model_;
  std::unique_ptr<ref::Reference> ref_;
  MapConfig cfg_;
  RayConfig ray_;
  double res_;
  uint64_t pushed_ = 0;
};

}  // namespace omu::tb
