// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// What the three soak testbenches (test_soak_pe, test_soak_core, test_soak_top) share:
//   - the size of a run: OMU_SOAK_UPDATES voxel updates (a ctest slice when unset), and
//     OMU_SOAK_EPISODE, the first episode (to replay one episode of a long run);
//   - episodes: every episode draws its own stimulus from mix(test seed, episode index), so
//     one episode replays on its own (episode_replay());
//   - random legal log-odds parameters (s3.12, hit > 0 > miss, clamp_min < 0 < clamp_max, any
//     threshold), random handshake gates;
//   - the update stream (Stream): uniform keys, the keys at the ends of the key range and at
//     the octant borders, clustered prune/expand churn (a 2^s block swept to a clamp so it
//     prunes, then one voxel hit the other way so it expands, then swept again), random
//     hit/miss in small regions, repeats of recent keys, branches off recent keys at every
//     depth (updates that need 0..14 new rows), and floods of uniform keys that run a
//     PE out of rows (memory-full episodes);
//   - the query comparison against OctoMap (search()) and the progress and result lines
//     (Run) that scripts/soak.sh reads.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>

#include "omu/model/pe_model.h"
#include "omu/ref/octomap_ref.h"
#include "omu/sim/stimulus.h"

namespace omu::soak {

// An unsigned environment variable: decimal, 0x hex, or a float form such as 1e8; `fallback`
// when unset or empty.
uint64_t env_u64(const char* name, uint64_t fallback);
// OMU_SOAK_UPDATES, or the slice size `slice` when unset.
uint64_t target_updates(uint64_t slice);
// OMU_SOAK_EPISODE (default 0): the first episode of the run.
uint64_t first_episode();
// OMU_SOAK_SECONDS (default 0: none): a wall-time budget; the run ends with the episode in
// which it runs out, and the result line says so (time_budget_s, stopped_by_budget).

// The seed of episode `e` of a run with seed `seed` (splitmix64 of both).
uint64_t mix(uint64_t seed, uint64_t e);

// Legal random parameters, as the configuration registers / inputs take them: hit in
// [1, 32767], miss in [-32768, -1] (mostly larger than 1/64 in magnitude, sometimes tiny),
// clamp_min in [-32768, -1], clamp_max in [1, 32767], occ_thres anywhere (mostly between the
// clamps). One episode in 8 uses OctoMap's defaults, one in 8 other probabilities quantised.
PeParams random_params(Dice& d);
std::string to_string(const PeParams& p);

// A random gate: never, a percentage, bursts, or periodic.
Gate random_gate(Dice& d);
Pattern random_pattern(Dice& d);

// Per axis: the ends of the key range and the two sides of the octant border.
constexpr uint16_t kBorderValues[8] = {0, 1, 0x7ffe, 0x7fff, 0x8000, 0x8001, 0xfffe, 0xffff};

struct StreamConfig {
  uint32_t octants = 0xff;  // bit o: keys may fall into first-level octant o
  bool flood = false;       // memory-full episode: large bursts of uniform keys
  uint64_t flood_start = 0; // flood: uniform keys before anything else (enough to fill the PEs)
};

struct StreamStats {
  uint64_t uniform = 0, border = 0, churn = 0, region = 0, repeat = 0, branch = 0;  // bursts of each kind
};

class Stream {
 public:
  Stream(uint64_t seed, const StreamConfig& cfg, const PeParams& p);

  ref::VoxelUpdate next();
  // A key for a query: a recent key, a border key or a uniform one.
  Key query_key();
  Key uniform_key();
  Key border_key();
  const StreamStats& stats() const { return stats_; }

 private:
  unsigned pick_octant();
  uint16_t axis_value(unsigned octant_bit, uint16_t low15) const;
  void plan();
  void push(const Key& k, bool hit);
  void churn();
  void region();

  Dice d_;
  StreamConfig cfg_;
  PeParams p_;
  std::vector<unsigned> octants_;
  std::deque<ref::VoxelUpdate> q_;
  std::vector<Key> recent_;
  size_t recent_pos_ = 0;
  StreamStats stats_;
};

// A query answer against OctoMap's search() on the reference tree. "" when equal, else the
// difference. ref depth 0 (empty tree) is the PE's depth 1 (its root missing).
std::string compare_query(const QueryResult& q, const ref::RefQuery& r);

// The run: progress lines while it runs, one result line at the end. The lines:
//   [soak] <level> progress: <n> / <target> updates (<pct>%), <rate> updates/s, episode <e>, <t> s
//   [soak] <level> result: PASS|FAIL updates <n> episodes <e> seed <s> wall_s <t> updates_per_s <r> ...
class Run {
 public:
  Run(std::string level, uint64_t target, uint64_t seed, unsigned rows);
  void add_updates(uint64_t n, uint64_t episode);
  uint64_t updates() const { return updates_; }
  uint64_t target() const { return target_; }
  // True while the run should start another episode: below the target and inside the budget.
  bool more() const;
  double seconds() const;
  // Printed once; `extra` is appended to the result line ("key value" pairs).
  void finish(bool pass, uint64_t episodes, const std::string& extra);

 private:
  std::string level_;
  uint64_t target_, seed_, updates_ = 0, next_check_ = 4096, budget_s_ = 0;
  unsigned rows_;
  std::chrono::steady_clock::time_point t0_, last_;
};

// The replay line of one episode: OMU_SOAK_EPISODE=<e> OMU_SOAK_UPDATES=<len> OMU_SEED=...
std::string episode_replay(uint64_t episode, uint64_t length);

}  // namespace omu::soak
