// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// TopHarness: the verilated omu_top driven only through omu::Driver over AXI4-Lite, with the
// bit-exact AccelModel and OctoMap (quantised parameters, fed the keys the accelerator
// produced) mirroring every command. The session and the checks live in the harness library
// (omu/sim/sim_session.h, omu/check/sim_check.h, shared with omu-sim); this adds GoogleTest
// expectations. Every test that builds a TopHarness fails when an RTL assertion fired or the
// bus model saw an AXI4-Lite protocol error during its lifetime (the destructor checks
// harness_errors()), whatever the test itself checks.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "Vomu_top.h"
#include "omu/ref/octomap_ref.h"
#include "omu/sim/sim_session.h"
#include "tb.h"

namespace omu::tb {

using TopDut = Dut<Vomu_top>;
using TopBus = VerilatedAxiLite<Vomu_top>;

inline std::string join_notes(const std::vector<std::string>& notes) {
  std::string s;
  for (const auto& n : notes) s += "\n  " + n;
  return s;
}

class TopHarness : public SimSession<Vomu_top> {
 public:
  // seed: the bus model's stimulus (its stalls and the junk it drives on idle inputs); by
  // default the test seed (omu_tb), which also seeds the Dut's random initial state.
  explicit TopHarness(unsigned rows, AxiLiteTiming timing = {}, uint64_t seed = omu::tb::seed(), double res = 0.2)
      : SimSession<Vomu_top>(rows, config_for(res), timing, seed) {}

  ~TopHarness() {
    const HarnessErrors e = harness_errors();
    EXPECT_TRUE(e.ok()) << "the simulation failed: " << e.summary() << "\n  replay: " << omu::tb::replay();
  }

  TopHarness(const TopHarness&) = delete;
  TopHarness& operator=(const TopHarness&) = delete;

  // A scan in the reference loaders' form (world frame), without CTRL.begin/end_scan.
  void scan(const ref::Scan& s) {
    set_origin(s.origin.x(), s.origin.y(), s.origin.z());
    for (const auto& pt : s.points) point(pt.x(), pt.y(), pt.z());
  }

  // Counters and flags against the model.
  void expect_counters_equal() {
    const CounterCheck c = check_counters();
    EXPECT_TRUE(c.ok()) << c.mismatches << " of " << c.compared << " counters differ" << join_notes(c.notes);
  }

  // Every node word of every PE (rows below the high-water mark) through the readback
  // window against the model. Slow for big maps: use on small ones.
  void expect_memory_equal() {
    const MemoryCheck m = check_memory();
    EXPECT_TRUE(m.ok()) << m.mismatches << " of " << m.words << " words differ" << join_notes(m.notes);
  }

  // The accelerator's map against OctoMap (same keys, quantised parameters): the back door
  // (whole tree through the readback window, leaf by leaf, node counts) and the front door
  // (every OctoMap leaf queried through the query registers). Returns leaves queried.
  uint64_t expect_octomap_equal(uint64_t max_queries = ~uint64_t(0)) {
    MapCheckOptions o;
    o.max_queries = max_queries;
    const MapCheck r = check_map(o);
    EXPECT_TRUE(r.ok()) << r.summary();
    // And, when the test asked the mirror for it (mirror().keep_insert_ray_tree()), the map read
    // back against OctoMap's own insertRay per point: differences only on near-tie rays' keys.
    if (mirror().has_insert_ray_tree()) {
      const InsertRayCheck c = check_insert_ray(mirror(), r.hw_leaves_list, r.hw_nodes);
      EXPECT_TRUE(c.ok()) << c.summary() << "\n  replay: " << omu::tb::replay();
      std::printf("[omu]   vs insertRay: %s\n", c.summary().c_str());
    }
    return r.queried;
  }

  AccelModel& model() { return mirror().model(); }
  ref::Reference& ref() { return mirror().ref(); }
  const MapConfig& cfg() const { return config(); }
  uint64_t pushed() { return mirror().points_pushed(); }

 private:
  static MapConfig config_for(double res) {
    MapConfig c;
    c.resolution = res;
    return c;
  }
};

}  // namespace omu::tb
