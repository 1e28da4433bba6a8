// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::AccelModel: bit-exact model of the whole accelerator (rtl/omu_top.sv) at the level of
// its command stream: the ray caster (RayCasterModel) feeding the scheduler, queues and PEs
// (CoreModel), plus the top's counters. Commands are applied in the order the host issues
// them, which is the order the hardware executes them in (one command FIFO; each PE keeps
// its order; a query or read sees everything issued before it).
#pragma once

#include <cstdint>
#include <vector>

#include "omu/model/core_model.h"
#include "omu/model/ray_model.h"

namespace omu {

struct AccelCounters {
  uint64_t points_accepted = 0;  // points cast into rays
  uint64_t points_rejected = 0;  // NaN/Inf or key out of range
  uint64_t rejected_nan = 0, rejected_range = 0;
  uint64_t rays = 0;
  uint64_t voxel_updates = 0;    // updates dispatched to the PEs (ray voxels + direct)
};

class AccelModel {
 public:
  explicit AccelModel(unsigned rows, unsigned frac_w = kRayFracW) : core_(rows), ray_(frac_w) {}

  // A point through the ray caster with the configuration in force; its voxel updates go
  // to the PEs. Returns what the ray caster did.
  RayResult point(const RayConfig& rc, const RayPoint& p, const PeParams& pp) {
    buf_.clear();
    const RayResult r = ray_.cast(rc, p, &buf_, &info_);
    last_ = r;
    switch (r) {
      case RayResult::kCast:
        ++cnt_.points_accepted;
        ++cnt_.rays;
        break;
      case RayResult::kRejectNan:
        ++cnt_.points_rejected;
        ++cnt_.rejected_nan;
        break;
      case RayResult::kRejectRange:
        ++cnt_.points_rejected;
        ++cnt_.rejected_range;
        break;
    }
    res_.clear();
    for (const RayVoxel& v : buf_) res_.push_back(voxel(v.key, v.hit, pp));
    return r;
  }

  UpdateResult voxel(const Key& k, bool hit, const PeParams& pp) {
    ++cnt_.voxel_updates;
    return core_.update(k, hit, pp);
  }

  QueryResult query(const Key& k, const PeParams& pp) const { return core_.query(k, pp); }
  uint64_t read(unsigned pe, unsigned row, unsigned bank) const { return core_.read(pe, row, bank); }
  void clear_map() { core_.clear(); }

  CoreModel& core() { return core_; }
  const CoreModel& core() const { return core_; }
  RayCasterModel& ray() { return ray_; }
  const AccelCounters& counters() const { return cnt_; }
  // The voxel updates of the last point() call, in order, and what each did (a refused
  // update, memory full, changed nothing).
  const std::vector<RayVoxel>& last_voxels() const { return buf_; }
  const std::vector<UpdateResult>& last_results() const { return res_; }
  // What the ray caster did with the last point() (end point and keys, truncation).
  const RayInfo& last_info() const { return info_; }
  RayResult last_result() const { return last_; }

 private:
  CoreModel core_;
  RayCasterModel ray_;
  AccelCounters cnt_;
  std::vector<RayVoxel> buf_;
  std::vector<UpdateResult> res_;
  RayInfo info_;
  RayResult last_ = RayResult::kCast;
};

}  // namespace omu
