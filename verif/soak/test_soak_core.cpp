// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The omu_core soak: OMU_SOAK_UPDATES voxel updates (a ctest slice when unset) through the
// scheduler, the per-PE queues and the 8 PEs (OMU_PARAM_ROWS rows each), in episodes. Each
// episode: a reset, random legal parameters on the configuration inputs, random handshake
// gates on the command and the response port, keys in all octants or a few (one hot PE fills
// its queue), the soak stream (soak.h; every fourth episode floods the PEs with uniform keys
// until they run out of rows), queries, sometimes a clear command or (drained) an err_clear
// pulse in the middle. Checked:
//   - every query response against CoreModel and against OctoMap's search();
//   - every 131072 updates and at the end of the episode: per PE every node word, the
//     allocator, the flags and counters (refused updates included) against CoreModel, and the
//     whole tree read back through the read command against an OctoMap OcTree fed the same
//     updates with updateNode() and the quantised parameters, except the updates the model
//     refused (every leaf of every octant, node and leaf counts), plus OctoMap leaves and every
//     border key queried through the command port.
// The first failure stops the run with the episode's replay line.
#include <gtest/gtest.h>

#include <optional>

#include "Vomu_core.h"
#include "core_driver.h"
#include "soak.h"

namespace {

using omu::Key;
using Core = omu::tb::CoreDriver<Vomu_core>;

constexpr unsigned kRows = OMU_PARAM_ROWS;
constexpr uint64_t kSlice = 60000;        // ctest (label soak-slice)
constexpr uint64_t kCheckEvery = 131072;  // full comparison inside an episode

struct Totals {
  uint64_t queries = 0, full_checks = 0, refused = 0, prunes = 0, expands = 0, noops = 0, clears = 0;
  uint64_t episodes_full = 0, flood_episodes = 0, leaves_compared = 0;
};

class SoakCore {
 public:
  SoakCore(omu::Dut<Vomu_core>& dut, uint64_t episode, uint64_t seed, Totals& tot)
      : dut_(dut), ep_(episode), d_(seed), tot_(tot) {
    params_ = omu::soak::random_params(d_);
    const unsigned r = unsigned(d_.below(4));
    octants_ = r < 2 ? 0xffu : r == 2 ? 1u << d_.below(8) : uint32_t(1 + d_.below(255));
    flood_ = episode % 4 == 0;  // the first episode of every run, so a slice has one
    pattern_ = omu::soak::random_pattern(d_);
    length_ = flood_ ? 20000 + d_.below(40000) : (5000ull << d_.below(6)) + d_.below(10000);  // 5 k .. 170 k
    clear_at_ = d_.percent(20) ? d_.below(length_) : ~0ull;
    core_.emplace(dut_, kRows, pattern_, omu::soak::mix(seed, 1));
    core_->set_params(params_);
    ref_.emplace(omu::ref::Reference::quantized(0.2, params_));
    omu::soak::StreamConfig sc;
    sc.octants = octants_;
    sc.flood = flood_;
    sc.flood_start = 3 * kRows / 10 * uint64_t(__builtin_popcount(octants_));
    stream_.emplace(omu::soak::mix(seed, 2), sc, params_);
    if (flood_) ++tot_.flood_episodes;
  }

  uint64_t length() const { return length_; }
  std::string describe() const {
    char o[8];
    std::snprintf(o, sizeof o, "%02x", octants_);
    return "episode " + std::to_string(ep_) + ": octants 0x" + o + (flood_ ? ", flood" : "") + ", " +
           omu::soak::to_string(params_) + ", " + omu::describe(pattern_) + ", " + std::to_string(length_) +
           " updates";
  }

  bool run(uint64_t n, omu::soak::Run& run) {
    replay_ = omu::soak::episode_replay(ep_, length_);
    core_->set_replay(replay_);
    for (uint64_t i = 0; i < n; ++i) {
      if (i == clear_at_) {
        core_->clear_map();
        ref_->clear();
        ++tot_.clears;
      }
      const omu::ref::VoxelUpdate u = stream_->next();
      if (core_->update(u.key, u.hit) != omu::UpdateResult::kRefused) ref_->apply(u);
      if (flood_ && (i & 16383) == 16383 && core_->model().pe(omu::pe_of(u.key)).overflow()) err_clear();
      if ((i & 255) == 0 && !query(stream_->query_key(), i)) return false;
      if ((i + 1) % kCheckEvery == 0 && !full_check(i)) return false;
      run.add_updates(1, ep_);
    }
    return full_check(n);
  }

  std::string end_stats() {
    uint64_t used = 0, refused = 0, prunes = 0;
    for (unsigned p = 0; p < omu::kNumPes; ++p) {
      used += core_->model().pe(p).rows_used();
      refused += core_->model().pe(p).counters().refused;
      prunes += core_->model().pe(p).counters().prunes;
    }
    return "rows used " + std::to_string(used) + " of " + std::to_string(8 * kRows) + ", prunes " +
           std::to_string(prunes) + " refused " + std::to_string(refused) + ", cycles " + std::to_string(dut_.cycle());
  }

  void add_totals() {
    uint64_t refused = 0;
    for (unsigned p = 0; p < omu::kNumPes; ++p) {
      const omu::PeCounters& c = core_->model().pe(p).counters();
      refused += c.refused;
      tot_.prunes += c.prunes;
      tot_.expands += c.expands;
      tot_.noops += c.noops;
    }
    tot_.refused += refused;
    if (refused) ++tot_.episodes_full;
  }

 private:
  bool fail(uint64_t i, const std::string& what) {
    ADD_FAILURE() << describe() << ", update " << i << ": " << what << "\n  replay: " << replay_;
    return false;
  }

  // The clear pulse acts at once, the updates in the queues later: drain first, so the model
  // (which has applied every update sent) and the hardware clear the same flags.
  void err_clear() {
    core_->drain();
    dut_->err_clear_i = 1;
    core_->cycle();
    dut_->err_clear_i = 0;
    core_->model().clear_overflow();
  }

  bool query(const Key& k, uint64_t i) {
    const omu::QueryResult q = core_->query(k);  // against the model inside
    ++tot_.queries;
    if (::testing::Test::HasFailure()) return fail(i, "query of " + omu::ref::to_string(k) + " differs from the model");
    const std::string diff = omu::soak::compare_query(q, ref_->query(k));
    if (!diff.empty()) return fail(i, "query of " + omu::ref::to_string(k) + " against OctoMap: " + diff);
    return true;
  }

  bool full_check(uint64_t i) {
    ++tot_.full_checks;
    core_->expect_state_equal();
    if (::testing::Test::HasFailure()) return fail(i, "memory, allocator or counters differ from the model");
    std::vector<omu::Leaf> leaves;
    const omu::TreeStats st = omu::CoreModel::walk(core_->rtl_fetch(), core_->rtl_root_valid(), kRows,
                                                   [&](const omu::Leaf& l) { leaves.push_back(l); });
    if (st.nodes != ref_->size() || st.leaves != ref_->leaves())
      return fail(i, "tree nodes/leaves " + std::to_string(st.nodes) + "/" + std::to_string(st.leaves) +
                         ", OctoMap " + std::to_string(ref_->size()) + "/" + std::to_string(ref_->leaves()));
    std::vector<omu::Leaf> per[omu::kNumPes];
    for (const omu::Leaf& l : leaves) per[omu::pe_of(l.key)].push_back(l);
    for (unsigned o = 0; o < omu::kNumPes; ++o) {
      const omu::PeModel& pm = core_->model().pe(o);
      const uint64_t nodes =
          pm.root_valid()
              ? omu::walk_pe_tree([&](unsigned r, unsigned b) { return pm.word(r, b); }, true, o, kRows).nodes
              : 0;
      const auto rep = omu::ref::compare_leaves(*ref_, int(o), per[o], nodes, params_.occ_thres);
      tot_.leaves_compared += rep.leaves_compared;
      if (!rep.ok()) return fail(i, "octant " + std::to_string(o) + " against OctoMap: " + rep.summary());
    }
    uint64_t k = 0, step = 1 + leaves.size() / 512;
    for (const omu::Leaf& l : leaves)
      if (k++ % step == 0 && !query(l.key, i)) return false;
    for (unsigned b = 0; b < 512; ++b) {
      const Key key{omu::soak::kBorderValues[b & 7], omu::soak::kBorderValues[(b >> 3) & 7],
                    omu::soak::kBorderValues[b >> 6]};
      if (!query(key, i)) return false;
    }
    return true;
  }

  omu::Dut<Vomu_core>& dut_;
  uint64_t ep_;
  omu::Dice d_;
  Totals& tot_;
  omu::PeParams params_;
  uint32_t octants_ = 0xff;
  bool flood_ = false;
  omu::Pattern pattern_;
  uint64_t length_ = 0, clear_at_ = ~0ull;
  std::optional<Core> core_;
  std::optional<omu::ref::Reference> ref_;
  std::optional<omu::soak::Stream> stream_;
  std::string replay_;
};

TEST(SoakCore, UpdatesAgainstModelAndOctomap) {
  const uint64_t seed = omu::tb::seed();
  const uint64_t target = omu::soak::target_updates(kSlice);
  omu::Dut<Vomu_core> dut;
  omu::soak::Run run("omu_core", target, seed, kRows);
  Totals tot;
  uint64_t ep = omu::soak::first_episode(), episodes = 0;
  bool ok = true;
  while (ok && run.more()) {
    SoakCore e(dut, ep, omu::soak::mix(seed, ep), tot);
    const uint64_t n = std::min(e.length(), target - run.updates());
    if (episodes < 3 || std::getenv("OMU_SOAK_VERBOSE")) std::printf("[soak] omu_core %s\n", e.describe().c_str());
    try {
      ok = e.run(n, run);
    } catch (const std::exception& ex) {  // the driver's timeouts and RTL assertion stops
      ADD_FAILURE() << e.describe() << ": " << ex.what();
      ok = false;
    }
    e.add_totals();
    if (std::getenv("OMU_SOAK_VERBOSE")) std::printf("[soak] omu_core   end: %s\n", e.end_stats().c_str());
    ++episodes;
    ++ep;
  }
  char extra[512];
  std::snprintf(extra, sizeof extra,
                "cycles %llu queries %llu full_checks %llu leaves_compared %llu prunes %llu expands %llu noops %llu "
                "refused %llu episodes_with_refusals %llu flood_episodes %llu clears %llu",
                (unsigned long long)dut.cycle(), (unsigned long long)tot.queries, (unsigned long long)tot.full_checks,
                (unsigned long long)tot.leaves_compared, (unsigned long long)tot.prunes,
                (unsigned long long)tot.expands, (unsigned long long)tot.noops, (unsigned long long)tot.refused,
                (unsigned long long)tot.episodes_full, (unsigned long long)tot.flood_episodes,
                (unsigned long long)tot.clears);
  if (run.updates() >= 200000) {  // not in the slice, whose first episode may be all flood
    EXPECT_GT(tot.prunes, 0u);
    EXPECT_GT(tot.expands, 0u);
    EXPECT_GT(tot.refused, 0u);
  }
  run.finish(ok && !::testing::Test::HasFailure(), episodes, extra);
}

}  // namespace
