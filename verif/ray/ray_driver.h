// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// RayDriver: drives a verilated omu_ray_caster with points (and their per-point
// configuration) under a handshake pattern (source idles, sink back-pressure; tb.h), collects
// the voxel stream and the outcome pulses, and mirrors every point into
// omu::RayCasterModel. After run(), expect_equal() compares the RTL against the model bit for
// bit: the voxel sequence (key and hit), the sequence of outcomes (ray_o / rej_nan_o /
// rej_range_o, one per point, in order).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>

#include "omu/sim/dut.h"
#include "omu/model/ray_model.h"
#include "tb.h"

namespace omu::tb {

template <class V>
class RayDriver {
 public:
  // reset = false: take the DUT over in the state it is in (e.g. after a clr_i pulse), which
  // must be idle with nothing on the output.
  RayDriver(Dut<V>& dut, const Pattern& pat, uint64_t seed, unsigned frac_w, TieRule tie, bool reset = true)
      : dut_(dut), src_(pat.src), sink_(pat.sink), dice_(seed), model_(frac_w, tie) {
    dut_->pt_valid_i = 0;
    dut_->vox_ready_i = 0;
    dut_->clr_i = 0;
    set_cfg(RayConfig{});
    if (reset) dut_.reset();
  }

  struct Item {
    RayConfig cfg;
    RayPoint pt;
  };

  // Queues a point; the model computes its expected output now.
  void push(const RayConfig& cfg, const RayPoint& pt) {
    queue_.push_back(Item{cfg, pt});
    want_results_.push_back(model_.cast(cfg, pt, &want_));
  }

  // Drives until every queued point is accepted and the output has drained (idle_o).
  // Returns false on timeout.
  bool run(uint64_t max_cycles = 50000000) {
    const uint64_t start = dut_.cycle();
    bool presenting = false;
    unsigned idle_cycles = 0;
    while (dut_.cycle() - start < max_cycles) {
      if (!presenting && !queue_.empty() && !src_.hold(dice_)) {
        const Item& it = queue_.front();
        set_cfg(it.cfg);
        set_pt(it.pt);
        dut_->pt_valid_i = 1;
        presenting = true;
      }
      dut_->vox_ready_i = sink_.hold(dice_) ? 0 : 1;
      dut_.eval();
      const bool pt_fire = dut_->pt_valid_i && dut_->pt_ready_o;
      if (dut_->vox_valid_o && dut_->vox_ready_i) {
        const uint64_t k = dut_->vox_key_o;
        got_.push_back(RayVoxel{Key{uint16_t(k & 0xffff), uint16_t((k >> 16) & 0xffff), uint16_t(k >> 32)},
                                dut_->vox_hit_o != 0});
      }
      if (dut_->ray_o) got_results_.push_back(RayResult::kCast);
      if (dut_->rej_nan_o) got_results_.push_back(RayResult::kRejectNan);
      if (dut_->rej_range_o) got_results_.push_back(RayResult::kRejectRange);
      busy_cycles_ += dut_->idle_o ? 0 : 1;
      dut_.tick();
      if (pt_fire) {
        queue_.pop_front();
        presenting = false;
        dut_->pt_valid_i = 0;
        // Scramble the inputs after the transfer: the RTL must have sampled them.
        RayConfig junk;
        junk.scale = uint32_t(dice_.bits());
        for (uint32_t& o : junk.origin) o = uint32_t(dice_.bits());
        junk.max_range = uint32_t(dice_.bits());
        set_cfg(junk);
        RayPoint jp;
        for (uint32_t& p : jp.p) p = uint32_t(dice_.bits());
        set_pt(jp);
      }
      if (queue_.empty() && !presenting && dut_->idle_o) {
        if (++idle_cycles > 2) return true;
      } else {
        idle_cycles = 0;
      }
    }
    return false;
  }

  // Compares the RTL's voxels and outcomes with the model's. `what` names the run.
  void expect_equal(const std::string& what) {
    EXPECT_FALSE(dut_.error()) << what << ": an RTL assertion fired";
    EXPECT_EQ(got_results_.size(), want_results_.size()) << what << ": outcome pulses";
    size_t bad = 0;
    for (size_t i = 0; i < std::min(got_results_.size(), want_results_.size()); ++i)
      if (got_results_[i] != want_results_[i] && bad++ < 5)
        ADD_FAILURE() << what << ": point " << i << " outcome rtl " << int(got_results_[i]) << " model "
                      << int(want_results_[i]);
    EXPECT_EQ(got_.size(), want_.size()) << what << ": voxel count";
    size_t first = std::min(got_.size(), want_.size());
    for (size_t i = 0; i < std::min(got_.size(), want_.size()); ++i)
      if (!(got_[i] == want_[i])) {
        first = i;
        break;
      }
    if (first < std::min(got_.size(), want_.size()) || got_.size() != want_.size()) {
      auto str = [](const RayVoxel& v) {
        return "(" + std::to_string(v.key.x) + "," + std::to_string(v.key.y) + "," + std::to_string(v.key.z) +
               (v.hit ? ",hit)" : ")");
      };
      std::string g, w;
      for (size_t i = first; i < first + 4 && i < got_.size(); ++i) g += str(got_[i]) + " ";
      for (size_t i = first; i < first + 4 && i < want_.size(); ++i) w += str(want_[i]) + " ";
      ADD_FAILURE() << what << ": first voxel difference at #" << first << ": rtl " << g << " model " << w;
    }
  }

  uint64_t voxels() const { return got_.size(); }
  const std::vector<RayVoxel>& rtl_voxels() const { return got_; }  // in output order
  const std::vector<RayResult>& rtl_results() const { return got_results_; }  // one per point
  uint64_t busy_cycles() const { return busy_cycles_; }
  const RayCounters& model_counters() const { return model_.counters(); }
  Dut<V>& dut() { return dut_; }

 private:
  void set_cfg(const RayConfig& c) {
    dut_->cfg_scale_i = c.scale;
    dut_->cfg_origin_x_i = c.origin[0];
    dut_->cfg_origin_y_i = c.origin[1];
    dut_->cfg_origin_z_i = c.origin[2];
    dut_->cfg_max_range_i = c.max_range;
  }
  void set_pt(const RayPoint& p) {
    dut_->pt_i[0] = p.p[0];
    dut_->pt_i[1] = p.p[1];
    dut_->pt_i[2] = p.p[2];
  }

  Dut<V>& dut_;
  Throttle src_, sink_;
  Dice dice_;  // the pattern's decisions and the junk on idle inputs
  RayCasterModel model_;
  std::deque<Item> queue_;
  std::vector<RayVoxel> want_, got_;
  std::vector<RayResult> want_results_, got_results_;
  uint64_t busy_cycles_ = 0;
};

}  // namespace omu::tb
