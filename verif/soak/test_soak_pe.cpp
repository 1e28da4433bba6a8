// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The omu_pe soak: OMU_SOAK_UPDATES voxel updates (a ctest slice when unset) through one PE
// with few rows (OMU_PARAM_ROWS), in episodes. Each episode: a reset, random legal parameters
// on the configuration inputs, random handshake gates on the request and the response port,
// one first-level octant, the soak stream (soak.h: uniform, border and clustered churn keys;
// every fourth episode floods the PE with uniform keys until it runs out of rows), queries,
// sometimes an OpClear or an err_clear pulse in the middle. Checked:
//   - after every update, the outcome of the one before (the PE takes a request only when it
//     is done with the last): its update, no-op, prune, expand and refused counts against
//     PeModel's, so a refused update is exactly the model's refused update;
//   - every query response against PeModel and against OctoMap's search();
//   - every 32768 updates and at the end of the episode: every node word, the allocator,
//     the flags and counters against PeModel, and the PE's tree read back through OpRead
//     against an OctoMap OcTree fed the same updates with updateNode() and the quantised
//     parameters, except the updates the PE refused (leaf for leaf, node count), plus the
//     OctoMap leaves queried through the query port.
// The first failure stops the run with the episode's replay line.
#include <gtest/gtest.h>

#include <optional>

#include "Vomu_pe.h"
#include "omu/sim/events.h"
#include "pe_driver.h"
#include "soak.h"

namespace {

using omu::Key;
using Pe = omu::tb::PeDriver<Vomu_pe>;

constexpr unsigned kRows = OMU_PARAM_ROWS;
constexpr uint64_t kSlice = 150000;      // ctest (label soak-slice)
constexpr uint64_t kCheckEvery = 32768;  // full comparison inside an episode

struct Totals {
  uint64_t queries = 0, full_checks = 0, refused = 0, prunes = 0, expands = 0, noops = 0, clears = 0;
  uint64_t episodes_full = 0, flood_episodes = 0, leaves_compared = 0;
};

class SoakPe {
 public:
  SoakPe(omu::Dut<Vomu_pe>& dut, uint64_t episode, uint64_t seed, Totals& tot)
      : dut_(dut), ep_(episode), d_(seed), tot_(tot) {
    params_ = omu::soak::random_params(d_);
    octant_ = unsigned(d_.below(8));
    flood_ = episode % 4 == 1;  // every fourth episode, so every run of two episodes has one
    pattern_ = omu::soak::random_pattern(d_);
    length_ = flood_ ? 5000 + d_.below(15000) : (2500ull << d_.below(6)) + d_.below(5000);  // 2.5 k .. 85 k
    clear_at_ = d_.percent(20) ? d_.below(length_) : ~0ull;
    pe_.emplace(dut_, kRows, pattern_, omu::soak::mix(seed, 1));
    pe_->set_params(params_);
    ref_.emplace(omu::ref::Reference::quantized(0.2, params_));
    omu::soak::StreamConfig sc;
    sc.octants = 1u << octant_;
    sc.flood = flood_;
    sc.flood_start = 3 * kRows / 10;  // ~10 new rows per uniform key: 3x the memory
    stream_.emplace(omu::soak::mix(seed, 2), sc, params_);
    if (flood_) ++tot_.flood_episodes;
  }

  uint64_t length() const { return length_; }
  std::string describe() const {
    return "episode " + std::to_string(ep_) + ": octant " + std::to_string(octant_) + (flood_ ? ", flood" : "") +
           ", " + omu::soak::to_string(params_) + ", " + omu::describe(pattern_) + ", " + std::to_string(length_) +
           " updates";
  }

  // Runs up to n updates; false on the first failure.
  bool run(uint64_t n, omu::soak::Run& run) {
    pe_->set_replay(omu::soak::episode_replay(ep_, length_));
    for (uint64_t i = 0; i < n; ++i) {
      if (i == clear_at_) {
        pe_->clear_map();
        ref_->clear();
        ++tot_.clears;
      }
      const omu::ref::VoxelUpdate u = stream_->next();
      const omu::PeCounters before = pe_->model().counters();
      const omu::UpdateResult r = pe_->update(u.key, u.hit);
      // Accepted now: the PE's 2-entry request queue had room, so the update before the
      // previous one is finished and the previous one may be in progress: every count lies
      // between the model's after the one before the previous (floor_) and after the previous.
      auto within = [](uint64_t rtl, uint64_t lo, uint64_t hi) { return lo <= rtl && rtl <= hi; };
      if (dut_->cnt_updates_o != before.updates + 1 || !within(dut_->cnt_noops_o, floor_.noops, before.noops) ||
          !within(dut_->cnt_prunes_o, floor_.prunes, before.prunes) ||
          !within(dut_->cnt_expands_o, floor_.expands, before.expands) ||
          !within(dut_->cnt_refused_o, floor_.refused, before.refused))
        return fail(i, "counters after the previous update: rtl updates/noops/prunes/expands/refused " +
                           std::to_string(dut_->cnt_updates_o) + "/" + std::to_string(dut_->cnt_noops_o) + "/" +
                           std::to_string(dut_->cnt_prunes_o) + "/" + std::to_string(dut_->cnt_expands_o) + "/" +
                           std::to_string(dut_->cnt_refused_o) + ", model " + std::to_string(before.updates + 1) +
                           "/" + std::to_string(before.noops) + "/" + std::to_string(before.prunes) + "/" +
                           std::to_string(before.expands) + "/" + std::to_string(before.refused) + " (at least " +
                           std::to_string(floor_.noops) + "/" + std::to_string(floor_.prunes) + "/" +
                           std::to_string(floor_.expands) + "/" + std::to_string(floor_.refused) +
                           "; previous update " + last_ + ")");
      floor_ = before;
      last_ = omu::ref::to_string(u.key) + (u.hit ? " hit" : " miss");
      if (r != omu::UpdateResult::kRefused) ref_->apply(u);
      if ((i & 4095) == 4095) pe_->accepts().clear();
      if (flood_ && (i & 8191) == 8191 && pe_->model().overflow()) {
        // The pulse acts at once, the update just accepted later: drain first, so the model
        // (which has applied it) and the PE clear the same flag.
        pe_->drain();
        pe_->pulse_err_clear();
      }
      if ((i & 255) == 0 && !query(stream_->query_key(), i)) return false;
      if ((i + 1) % kCheckEvery == 0 && !full_check(i)) return false;
      run.add_updates(1, ep_);
    }
    return full_check(n);
  }

  std::string end_stats() {
    const omu::PeCounters& c = pe_->model().counters();
    return "rows used " + std::to_string(pe_->model().rows_used()) + " hwm " + std::to_string(pe_->model().next_unused()) +
           ", prunes " + std::to_string(c.prunes) + " expands " + std::to_string(c.expands) + " noops " +
           std::to_string(c.noops) + " refused " + std::to_string(c.refused) + ", cycles " + std::to_string(dut_.cycle());
  }

  void add_totals() {
    const omu::PeCounters& c = pe_->model().counters();
    tot_.refused += c.refused;
    tot_.prunes += c.prunes;
    tot_.expands += c.expands;
    tot_.noops += c.noops;
    if (c.refused) ++tot_.episodes_full;
  }

 private:
  bool fail(uint64_t i, const std::string& what) {
    ADD_FAILURE() << describe() << ", update " << i << ": " << what << "\n  replay: " << pe_->replay();
    return false;
  }

  bool query(const Key& k, uint64_t i) {
    const omu::QueryResult q = pe_->query(k);  // against the model inside
    ++tot_.queries;
    if (::testing::Test::HasFailure()) return fail(i, "query of " + omu::ref::to_string(k) + " differs from the model");
    const std::string diff = omu::soak::compare_query(q, ref_->query(k));
    if (!diff.empty()) return fail(i, "query of " + omu::ref::to_string(k) + " against OctoMap: " + diff);
    return true;
  }

  bool full_check(uint64_t i) {
    ++tot_.full_checks;
    pe_->expect_memory_equal();
    if (::testing::Test::HasFailure()) return fail(i, "memory, allocator or counters differ from the model");
    std::vector<omu::Leaf> leaves;
    const omu::TreeStats st = omu::walk_pe_tree(pe_->rtl_fetch(), dut_->root_valid_o, octant_, kRows,
                                                [&](const omu::Leaf& l) { leaves.push_back(l); });
    const auto rep = omu::ref::compare_leaves(*ref_, int(octant_), leaves, st.nodes, params_.occ_thres);
    tot_.leaves_compared += rep.leaves_compared;
    if (!rep.ok()) return fail(i, "the PE's tree against OctoMap: " + rep.summary());
    const size_t want = st.nodes ? st.nodes + 1 : 0;  // OctoMap's root above the PE root
    if (ref_->size() != want)
      return fail(i, "OctoMap has " + std::to_string(ref_->size()) + " nodes, the PE tree " + std::to_string(st.nodes));
    // The front door: OctoMap's leaves (a sample of 256 at most) and every border key.
    uint64_t k = 0, step = 1 + leaves.size() / 256;
    for (const omu::Leaf& l : leaves)
      if (k++ % step == 0 && !query(l.key, i)) return false;
    for (unsigned b = 0; b < 64; ++b) {
      auto v = [&](unsigned bit, unsigned sel) { return omu::soak::kBorderValues[(bit & 1) * 4 + sel]; };
      if (!query(Key{v(octant_, b & 3), v(octant_ >> 1, (b >> 2) & 3), v(octant_ >> 2, b >> 4)}, i)) return false;
    }
    return true;
  }

  omu::Dut<Vomu_pe>& dut_;
  uint64_t ep_;
  omu::Dice d_;
  Totals& tot_;
  omu::PeParams params_;
  unsigned octant_ = 0;
  bool flood_ = false;
  omu::Pattern pattern_;
  uint64_t length_ = 0, clear_at_ = ~0ull;
  std::optional<Pe> pe_;
  std::optional<omu::ref::Reference> ref_;
  std::optional<omu::soak::Stream> stream_;
  std::string last_ = "none";
  omu::PeCounters floor_;  // the model's counts after the update before the previous one
};

TEST(SoakPe, UpdatesAgainstModelAndOctomap) {
  const uint64_t seed = omu::tb::seed();
  const uint64_t target = omu::soak::target_updates(kSlice);
  omu::events::set_record(false);  // 10^8 updates: no event log in memory
  omu::Dut<Vomu_pe> dut;
  omu::soak::Run run("omu_pe", target, seed, kRows);
  Totals tot;
  uint64_t ep = omu::soak::first_episode(), episodes = 0;
  bool ok = true;
  while (ok && run.more()) {
    SoakPe e(dut, ep, omu::soak::mix(seed, ep), tot);
    const uint64_t n = std::min(e.length(), target - run.updates());
    if (episodes < 3 || std::getenv("OMU_SOAK_VERBOSE")) std::printf("[soak] omu_pe %s\n", e.describe().c_str());
    ok = e.run(n, run);
    e.add_totals();
    if (std::getenv("OMU_SOAK_VERBOSE")) std::printf("[soak] omu_pe   end: %s\n", e.end_stats().c_str());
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
  // A run whose stimulus never pruned, expanded or filled the memory did not soak anything.
  if (run.updates() >= 100000) {
    EXPECT_GT(tot.prunes, 0u);
    EXPECT_GT(tot.expands, 0u);
    EXPECT_GT(tot.refused, 0u);
  }
  run.finish(ok && !::testing::Test::HasFailure(), episodes, extra);
}

}  // namespace
