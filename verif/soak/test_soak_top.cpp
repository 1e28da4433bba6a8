// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The omu_top soak: OMU_SOAK_UPDATES voxel updates (a ctest slice when unset) through the
// whole accelerator, driven only through omu::Driver over AXI4-Lite (TopHarness), 8 PEs of
// OMU_PARAM_ROWS rows, in episodes. Each episode: CLEAR_MAP, random legal parameters written
// to HIT/MISS/CLAMP_MIN/CLAMP_MAX/OCC_THRES (and sometimes MAX_RANGE), random AXI master
// timing (valid delays, AW/W order, BREADY/RREADY stalls), a sensor origin, keys in all
// octants or a few, the soak stream (soak.h) as direct voxel updates (VOX_XY/VOX_Z) mixed with
// short rays (POINT_*; the ray caster's voxels count as updates), every fourth episode a flood
// that runs the PEs out of rows, queries through QUERY_*, sometimes a CLEAR_MAP in the middle.
// Checked (TopHarness also fails the test on any RTL assertion or AXI4-Lite protocol error):
//   - every query answer against AccelModel and against OctoMap's search();
//   - at the end of the episode: the counters, every node word through the readback window
//     against AccelModel, the map against an OctoMap OcTree fed the same voxel updates with
//     updateNode() and the quantised parameters except the updates the model refused (the back
//     door: the tree of the image read back, leaf for leaf, node and leaf counts; the front
//     door: up to 512 OctoMap leaves through QUERY_*), and every border key through QUERY_*.
// The first failure stops the run with the episode's replay line.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "omu/driver/omu_regs.h"
#include "soak.h"
#include "top_harness.h"

namespace {

using omu::Key;
using omu::tb::TopHarness;

constexpr unsigned kRows = OMU_PARAM_ROWS;
constexpr uint64_t kSlice = 15000;  // ctest (label soak-slice)

struct Totals {
  uint64_t queries = 0, full_checks = 0, points = 0, refused = 0, prunes = 0, expands = 0, clears = 0;
  uint64_t episodes_full = 0, flood_episodes = 0, queried_leaves = 0, leaves_compared = 0;
};

double unit(omu::Dice& d) { return double(d.bits() >> 11) * (1.0 / 9007199254740992.0); }

// Half of the episodes with the fastest master (AW and W together, no delays, no stalls), the
// other half with random master timing.
omu::AxiLiteTiming random_timing(omu::Dice& d) {
  omu::AxiLiteTiming t;
  t.timeout_cycles = 10000000;
  if (d.percent(50)) return t;
  t.order = static_cast<omu::AxiLiteTiming::Order>(d.below(4));
  t.max_valid_delay = unsigned(d.below(4));
  t.max_lead = 1 + unsigned(d.below(4));
  t.b_stall = omu::soak::random_gate(d);
  t.r_stall = omu::soak::random_gate(d);
  return t;
}

std::string describe(const omu::AxiLiteTiming& t) {
  return std::string("AXI ") + omu::AxiLiteTiming::order_name(t.order) + ", valid delay 0.." +
         std::to_string(t.max_valid_delay) + ", bready stalls " + omu::to_string(t.b_stall) + ", rready stalls " +
         omu::to_string(t.r_stall);
}

class SoakTop {
 public:
  SoakTop(TopHarness& h, uint64_t episode, uint64_t seed, Totals& tot) : h_(h), ep_(episode), d_(seed), tot_(tot) {
    cfg_.resolution = 0.2;
    cfg_.params = omu::soak::random_params(d_);
    cfg_.max_range = d_.percent(25) ? 0.3 + 3.0 * unit(d_) : -1.0;
    const unsigned r = unsigned(d_.below(4));
    octants_ = r < 2 ? 0xffu : r == 2 ? 1u << d_.below(8) : uint32_t(1 + d_.below(255));
    flood_ = episode % 4 == 0;  // the first episode of every run, so a slice has one
    timing_ = random_timing(d_);
    length_ = flood_ ? 3000 + d_.below(5000) : (5000ull << d_.below(5)) + d_.below(10000);  // 5 k .. 90 k
    clear_at_ = d_.percent(20) ? d_.below(length_) : ~0ull;
    for (float& o : origin_) o = float(-40.0 + 80.0 * unit(d_));
    ray_pct_ = unsigned(d_.below(41));  // 0..40 % of the stream's steps are rays
    omu::soak::StreamConfig sc;
    sc.octants = octants_;
    sc.flood = flood_;
    sc.flood_start = 3 * kRows / 10 * uint64_t(__builtin_popcount(octants_));
    stream_.emplace(omu::soak::mix(seed, 2), sc, cfg_.params);
    if (flood_) ++tot_.flood_episodes;
  }

  uint64_t length() const { return length_; }
  std::string describe_episode() const {
    char o[8];
    std::snprintf(o, sizeof o, "%02x", octants_);
    return "episode " + std::to_string(ep_) + ": octants 0x" + o + (flood_ ? ", flood" : "") + ", " +
           omu::soak::to_string(cfg_.params) + ", max range " + std::to_string(cfg_.max_range) + ", " +
           std::to_string(ray_pct_) + "% rays, " + describe(timing_) + ", " + std::to_string(length_) + " updates";
  }

  bool run(uint64_t n, omu::soak::Run& run) {
    replay_ = omu::soak::episode_replay(ep_, length_);
    h_.drv().wait_idle();
    h_.bus().set_timing(timing_);
    h_.clear_map();
    h_.drv().wait_idle();
    h_.configure(cfg_);
    h_.drv().clear_errors();
    h_.set_origin(origin_[0], origin_[1], origin_[2]);
    uint64_t done = 0, steps = 0, last = h_.model().counters().voxel_updates;
    while (done < n) {
      if (done >= clear_at_) {
        h_.clear_map();
        clear_at_ = ~0ull;
        ++tot_.clears;
      }
      if (d_.percent(ray_pct_)) {
        // A ray of 0.1 .. 3 m from the origin in a random direction (1 .. 16 voxels).
        const double th = std::acos(2.0 * unit(d_) - 1.0), ph = 6.283185307179586 * unit(d_);
        const double len = 0.1 + 2.9 * unit(d_);
        h_.point(float(origin_[0] + len * std::sin(th) * std::cos(ph)), float(origin_[1] + len * std::sin(th) * std::sin(ph)),
                 float(origin_[2] + len * std::cos(th)));
        ++tot_.points;
      } else {
        const omu::ref::VoxelUpdate u = stream_->next();
        h_.voxel(u.key, u.hit);
      }
      const uint64_t now = h_.model().counters().voxel_updates;
      done += now - last;
      run.add_updates(now - last, ep_);
      last = now;
      if ((++steps & 255) == 0 && !query(stream_->query_key(), done)) return false;
    }
    return full_check(done);
  }

  void add_totals() {
    uint64_t refused = 0;
    for (unsigned p = 0; p < omu::kNumPes; ++p) {
      const omu::PeCounters& c = h_.model().core().pe(p).counters();
      refused += c.refused - base_[p].refused;
      tot_.prunes += c.prunes - base_[p].prunes;
      tot_.expands += c.expands - base_[p].expands;
    }
    tot_.refused += refused;
    if (refused) ++tot_.episodes_full;
  }
  void set_base() {
    for (unsigned p = 0; p < omu::kNumPes; ++p) base_[p] = h_.model().core().pe(p).counters();
  }

 private:
  bool fail(uint64_t i, const std::string& what) {
    ADD_FAILURE() << describe_episode() << ", after " << i << " updates: " << what << "\n  replay: " << replay_;
    return false;
  }

  bool query(const Key& k, uint64_t i) {
    const omu::QueryResult q = h_.drv().query(k), m = h_.model().query(k, cfg_.params);
    ++tot_.queries;
    if (!(q == m))
      return fail(i, "query of " + omu::ref::to_string(k) + ": accelerator status " + std::to_string(q.status) +
                         " depth " + std::to_string(q.depth) + " lo " + std::to_string(q.lo) + ", model status " +
                         std::to_string(m.status) + " depth " + std::to_string(m.depth) + " lo " + std::to_string(m.lo));
    const std::string diff = omu::soak::compare_query(q, h_.ref().query(k));
    if (!diff.empty()) return fail(i, "query of " + omu::ref::to_string(k) + " against OctoMap: " + diff);
    return true;
  }

  bool full_check(uint64_t i) {
    ++tot_.full_checks;
    h_.expect_counters_equal();
    if (::testing::Test::HasFailure()) return fail(i, "counters differ from the model");
    h_.expect_memory_equal();
    if (::testing::Test::HasFailure()) return fail(i, "node words differ from the model");
    // The back door: the image just read back equals the model's word for word, so its tree is
    // the model's (walked here rather than read back a second time); against OctoMap leaf for
    // leaf, with the node and leaf counts. The front door: OctoMap's first 512 leaves through
    // QUERY_* (check_map).
    std::vector<omu::Leaf> leaves;
    const omu::TreeStats st = h_.model().core().stats([&](const omu::Leaf& l) { leaves.push_back(l); });
    if (st.nodes != h_.ref().size() || st.leaves != h_.ref().leaves())
      return fail(i, "tree nodes/leaves " + std::to_string(st.nodes) + "/" + std::to_string(st.leaves) +
                         ", OctoMap " + std::to_string(h_.ref().size()) + "/" + std::to_string(h_.ref().leaves()));
    std::vector<omu::Leaf> per[omu::kNumPes];
    for (const omu::Leaf& l : leaves) per[omu::pe_of(l.key)].push_back(l);
    for (unsigned o = 0; o < omu::kNumPes; ++o) {
      const auto rep = omu::ref::compare_leaves(h_.ref(), int(o), per[o], h_.ref().octant_stats(int(o)).nodes,
                                                cfg_.params.occ_thres);
      tot_.leaves_compared += rep.leaves_compared;
      if (!rep.ok()) return fail(i, "octant " + std::to_string(o) + " against OctoMap: " + rep.summary());
    }
    omu::MapCheckOptions mo;
    mo.back_door = false;
    mo.max_queries = 512;
    const omu::MapCheck mc = h_.check_map(mo);
    tot_.queried_leaves += mc.queried;
    if (!mc.ok()) return fail(i, "the map differs from OctoMap: " + mc.summary());
    for (unsigned b = 0; b < 512; ++b) {
      const Key key{omu::soak::kBorderValues[b & 7], omu::soak::kBorderValues[(b >> 3) & 7],
                    omu::soak::kBorderValues[b >> 6]};
      if (!query(key, i)) return false;
    }
    return true;
  }

  TopHarness& h_;
  uint64_t ep_;
  omu::Dice d_;
  Totals& tot_;
  omu::MapConfig cfg_;
  uint32_t octants_ = 0xff;
  bool flood_ = false;
  omu::AxiLiteTiming timing_;
  uint64_t length_ = 0, clear_at_ = ~0ull;
  float origin_[3] = {0, 0, 0};
  unsigned ray_pct_ = 0;
  std::optional<omu::soak::Stream> stream_;
  omu::PeCounters base_[omu::kNumPes];
  std::string replay_;
};

TEST(SoakTop, UpdatesAgainstModelAndOctomap) {
  const uint64_t seed = omu::tb::seed();
  const uint64_t target = omu::soak::target_updates(kSlice);
  omu::soak::Run run("omu_top", target, seed, kRows);
  Totals tot;
  uint64_t ep = omu::soak::first_episode(), episodes = 0, cycles = 0;
  bool ok = true;
  {
    TopHarness h(kRows, {}, omu::soak::mix(seed, ~0ull));
    while (ok && run.more()) {
      SoakTop e(h, ep, omu::soak::mix(seed, ep), tot);
      const uint64_t n = std::min(e.length(), target - run.updates());
      if (episodes < 3 || std::getenv("OMU_SOAK_VERBOSE"))
        std::printf("[soak] omu_top %s\n", e.describe_episode().c_str());
      e.set_base();
      try {
        ok = e.run(n, run);
      } catch (const std::exception& ex) {  // driver timeouts, SLVERR answers
        ADD_FAILURE() << e.describe_episode() << ": " << ex.what();
        ok = false;
      }
      e.add_totals();
      ++episodes;
      ++ep;
    }
    cycles = h.dut().cycle();
  }  // ~TopHarness: fails the test on an RTL assertion or an AXI4-Lite protocol error
  char extra[512];
  std::snprintf(extra, sizeof extra,
                "cycles %llu points %llu queries %llu full_checks %llu leaves_compared %llu octomap_leaves_queried %llu prunes %llu "
                "expands %llu refused %llu episodes_with_refusals %llu flood_episodes %llu clears %llu",
                (unsigned long long)cycles, (unsigned long long)tot.points, (unsigned long long)tot.queries,
                (unsigned long long)tot.full_checks, (unsigned long long)tot.leaves_compared, (unsigned long long)tot.queried_leaves,
                (unsigned long long)tot.prunes, (unsigned long long)tot.expands, (unsigned long long)tot.refused,
                (unsigned long long)tot.episodes_full, (unsigned long long)tot.flood_episodes,
                (unsigned long long)tot.clears);
  if (run.updates() >= 100000) {  // not in the slice, whose first episode may be all flood
    EXPECT_GT(tot.prunes, 0u);
    EXPECT_GT(tot.expands, 0u);
    EXPECT_GT(tot.refused, 0u);
  }
  run.finish(ok && !::testing::Test::HasFailure(), episodes, extra);
}

}  // namespace
