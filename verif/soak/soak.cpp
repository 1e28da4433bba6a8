// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "soak.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "tb.h"

namespace omu::soak {

uint64_t env_u64(const char* name, uint64_t fallback) {
  const char* s = std::getenv(name);
  if (!s || !*s) return fallback;
  char* end = nullptr;
  const uint64_t v = std::strtoull(s, &end, 0);
  if (end && (*end == 'e' || *end == 'E' || *end == '.')) return static_cast<uint64_t>(std::strtod(s, nullptr));
  return v;
}

uint64_t target_updates(uint64_t slice) { return env_u64("OMU_SOAK_UPDATES", slice); }
uint64_t first_episode() { return env_u64("OMU_SOAK_EPISODE", 0); }

uint64_t mix(uint64_t seed, uint64_t e) {
  uint64_t z = seed * 0x9e3779b97f4a7c15ull + e + 0x632be59bd9b4e019ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

namespace {

double unit(Dice& d) { return double(d.bits() >> 11) * (1.0 / 9007199254740992.0); }

// Log-uniform integer in [lo, hi].
int32_t log_uniform(Dice& d, int32_t lo, int32_t hi) {
  const double v = std::exp(std::log(double(lo)) + unit(d) * (std::log(double(hi)) - std::log(double(lo))));
  return std::clamp(static_cast<int32_t>(std::lround(v)), lo, hi);
}

int16_t s16(int32_t v) { return static_cast<int16_t>(std::clamp(v, -32768, 32767)); }

}  // namespace

PeParams random_params(Dice& d) {
  const unsigned kind = static_cast<unsigned>(d.below(8));
  PeParams p;
  if (kind == 0) return default_params();
  if (kind == 1) {
    p = params_from_probabilities(0.51 + 0.48 * unit(d), 0.01 + 0.48 * unit(d), 0.001 + 0.45 * unit(d),
                                  0.55 + 0.449 * unit(d), 0.05 + 0.9 * unit(d));
  } else {
    const bool tiny = d.percent(6);  // steps of a few LSBs: long walks to the clamps, few prunes
    p.hit = s16(tiny ? 1 + int32_t(d.below(63)) : log_uniform(d, 64, 32767));
    p.miss = s16(-(tiny ? 1 + int32_t(d.below(63)) : log_uniform(d, 64, 32768)));
    p.clamp_min = s16(-log_uniform(d, 16, 32768));
    p.clamp_max = s16(log_uniform(d, 16, 32767));
    const unsigned t = static_cast<unsigned>(d.below(10));
    if (t < 7)
      p.occ_thres = s16(p.clamp_min + int32_t(d.below(uint64_t(p.clamp_max - p.clamp_min) + 1)));
    else if (t == 7)
      p.occ_thres = 0;
    else if (t == 8)
      p.occ_thres = d.percent(50) ? p.clamp_min : s16(p.clamp_max + int32_t(d.below(2)));
    else
      p.occ_thres = static_cast<int16_t>(d.bits() & 0xffff);
  }
  // Keep the register values legal: hit > 0 > miss, clamp_min < 0 < clamp_max.
  p.hit = std::max<int16_t>(p.hit, 1);
  p.miss = std::min<int16_t>(p.miss, -1);
  p.clamp_min = std::min<int16_t>(p.clamp_min, -1);
  p.clamp_max = std::max<int16_t>(p.clamp_max, 1);
  return p;
}

std::string to_string(const PeParams& p) {
  return "hit " + std::to_string(p.hit) + " miss " + std::to_string(p.miss) + " clamp " +
         std::to_string(p.clamp_min) + ".." + std::to_string(p.clamp_max) + " thres " + std::to_string(p.occ_thres);
}

Gate random_gate(Dice& d) {
  switch (d.below(6)) {
    case 0: return Gate::never();
    case 1: return Gate::percent(5 + uint32_t(d.below(30)));
    case 2: return Gate::percent(40 + uint32_t(d.below(50)));
    case 3: return Gate::bursts(1 + uint32_t(d.below(16)));
    case 4: {
      const uint32_t hold = 1 + uint32_t(d.below(4));
      return Gate::periodic(hold, hold + 2 + uint32_t(d.below(20)));
    }
    default: return Gate::chance(1, 2);
  }
}

Pattern random_pattern(Dice& d) {
  Pattern p;
  p.src = random_gate(d);
  p.sink = random_gate(d);
  p.name = "soak";
  return p;
}

// ---------------------------------------------------------------------------------------------
// Stream
// ---------------------------------------------------------------------------------------------

Stream::Stream(uint64_t seed, const StreamConfig& cfg, const PeParams& p) : d_(seed), cfg_(cfg), p_(p) {
  for (unsigned o = 0; o < 8; ++o)
    if ((cfg.octants >> o) & 1) octants_.push_back(o);
  if (octants_.empty()) octants_.push_back(0);
  recent_.reserve(256);
  if (cfg.flood)
    for (uint64_t i = 0; i < cfg.flood_start; ++i) push(uniform_key(), d_.percent(50));
}

unsigned Stream::pick_octant() { return octants_[d_.below(octants_.size())]; }

uint16_t Stream::axis_value(unsigned bit, uint16_t low15) const {
  return static_cast<uint16_t>((bit & 1u) << 15 | (low15 & 0x7fffu));
}

Key Stream::uniform_key() {
  const unsigned o = pick_octant();
  const uint64_t b = d_.bits();
  return Key{axis_value(o, uint16_t(b)), axis_value(o >> 1, uint16_t(b >> 16)), axis_value(o >> 2, uint16_t(b >> 32))};
}

Key Stream::border_key() {
  const unsigned o = pick_octant();
  auto v = [&](unsigned bit) { return kBorderValues[(bit & 1u) * 4 + d_.below(4)]; };
  return Key{v(o), v(o >> 1), v(o >> 2)};
}

Key Stream::query_key() {
  const unsigned r = static_cast<unsigned>(d_.below(10));
  if (r < 5 && !recent_.empty()) return recent_[d_.below(recent_.size())];
  if (r < 7) return border_key();
  return uniform_key();
}

void Stream::push(const Key& k, bool hit) { q_.push_back({k, hit}); }

ref::VoxelUpdate Stream::next() {
  while (q_.empty()) plan();
  const ref::VoxelUpdate u = q_.front();
  q_.pop_front();
  if (recent_.size() < 256) {
    recent_.push_back(u.key);
  } else {
    recent_[recent_pos_] = u.key;
    recent_pos_ = (recent_pos_ + 1) % 256;
  }
  return u;
}

void Stream::plan() {
  // Weights of the burst kinds: uniform, border, churn, region, repeat, branch.
  const unsigned w_norm[6] = {4, 12, 40, 18, 18, 8};
  const unsigned w_flood[6] = {40, 10, 15, 15, 10, 10};
  const unsigned* w = cfg_.flood ? w_flood : w_norm;
  unsigned r = static_cast<unsigned>(d_.below(100)), kind = 0;
  while (kind < 5 && r >= w[kind]) r -= w[kind++];
  switch (kind) {
    case 0: {
      ++stats_.uniform;
      const uint64_t n = cfg_.flood ? 32 + d_.below(225) : 1 + d_.below(4);
      for (uint64_t i = 0; i < n; ++i) push(uniform_key(), d_.percent(50));
      break;
    }
    case 1: {
      ++stats_.border;
      const uint64_t n = 4 + d_.below(61);
      const unsigned hit_pct = static_cast<unsigned>(d_.below(101));
      for (uint64_t i = 0; i < n; ++i) push(border_key(), d_.percent(hit_pct));
      break;
    }
    case 2: churn(); break;
    case 3: region(); break;
    case 4: {
      ++stats_.repeat;
      if (recent_.empty()) {
        push(uniform_key(), true);
        break;
      }
      const uint64_t n = 8 + d_.below(57);
      const bool same = d_.percent(70), dir = d_.percent(50);
      for (uint64_t i = 0; i < n; ++i) push(recent_[d_.below(recent_.size())], same ? dir : d_.percent(50));
      break;
    }
    default: {
      // Branches off recent keys: flipping bit j of one axis leaves the key's path at depth
      // 16 - j, so the update needs j new rows (0..14): in a nearly full PE some need exactly
      // the rows that are left, some one more.
      ++stats_.branch;
      const uint64_t n = 1 + d_.below(16);
      for (uint64_t i = 0; i < n; ++i) {
        Key k = recent_.empty() ? uniform_key() : recent_[d_.below(recent_.size())];
        const uint16_t bit = uint16_t(1u << d_.below(15));
        switch (d_.below(3)) {
          case 0: k.x ^= bit; break;
          case 1: k.y ^= bit; break;
          default: k.z ^= bit; break;
        }
        push(k, d_.percent(50));
      }
      break;
    }
  }
}

// A 2^s block: swept to the clamp of one direction (it prunes), then 1..4 times: 1..3 voxels
// inside updated the other way (the pruned node expands), one sweep back (it prunes again);
// sometimes a flip to the other clamp.
void Stream::churn() {
  ++stats_.churn;
  const unsigned rs = static_cast<unsigned>(d_.below(100));
  const unsigned s = rs < 30 ? 1 : rs < 65 ? 2 : rs < 90 ? 3 : 4;
  const uint16_t side = uint16_t(1u << s);
  const uint32_t n = 1u << (3 * s);
  const unsigned o = pick_octant();
  uint16_t base[3];
  for (unsigned a = 0; a < 3; ++a) {
    uint16_t low;
    if (d_.percent(25))  // at the ends of the octant: keys 0 / 32767 / 32768 / 65535 inside the block
      low = d_.percent(50) ? 0 : uint16_t(0x8000 - side);
    else
      low = uint16_t(d_.bits() & 0x7fff & ~uint32_t(side - 1));
    base[a] = axis_value(o >> a, low);
  }
  auto voxel = [&](uint32_t idx) {
    return Key{uint16_t(base[0] + (idx & (side - 1))), uint16_t(base[1] + ((idx >> s) & (side - 1))),
               uint16_t(base[2] + (idx >> (2 * s)))};
  };
  auto sweeps_needed = [&](bool hit) {
    const int32_t step = std::abs(int32_t(hit ? p_.hit : p_.miss));
    const int32_t range = int32_t(p_.clamp_max) - int32_t(p_.clamp_min);
    return std::min<int32_t>(24, (range + step - 1) / step + 1);
  };
  auto sweep = [&](bool hit, int32_t times) {
    for (int32_t t = 0; t < times; ++t) {
      const uint32_t a = uint32_t(d_.bits()) | 1u, b = uint32_t(d_.bits());
      for (uint32_t i = 0; i < n; ++i) push(voxel((a * i + b) & (n - 1)), hit);
    }
  };
  bool dir = d_.percent(50);
  sweep(dir, sweeps_needed(dir));
  const uint64_t cycles = 1 + d_.below(4);
  for (uint64_t c = 0; c < cycles; ++c) {
    const uint64_t pokes = 1 + d_.below(3);
    for (uint64_t i = 0; i < pokes; ++i) push(voxel(uint32_t(d_.below(n))), !dir);
    if (d_.percent(25)) {
      dir = !dir;
      sweep(dir, sweeps_needed(dir));
    } else {
      sweep(dir, 1);
    }
  }
}

void Stream::region() {
  ++stats_.region;
  const uint16_t side = uint16_t(4u << (d_.percent(80) ? d_.below(3) : 3 + d_.below(2)));  // 4 .. 16, sometimes 32, 64
  const unsigned o = pick_octant();
  uint16_t base[3];
  for (unsigned a = 0; a < 3; ++a) {
    const uint16_t low = d_.percent(20) ? (d_.percent(50) ? 0 : uint16_t(0x8000 - side))
                                        : uint16_t(d_.below(0x8000u - side + 1));
    base[a] = axis_value(o >> a, low);
  }
  const uint64_t n = 32 + d_.below(225);
  const unsigned hit_pct = static_cast<unsigned>(d_.below(101));
  for (uint64_t i = 0; i < n; ++i)
    push(Key{uint16_t(base[0] + d_.below(side)), uint16_t(base[1] + d_.below(side)), uint16_t(base[2] + d_.below(side))},
         d_.percent(hit_pct));
}

// ---------------------------------------------------------------------------------------------

std::string compare_query(const QueryResult& q, const ref::RefQuery& r) {
  const unsigned rd = r.depth == 0 ? 1 : r.depth;
  if (q.status == r.status && q.depth == rd && float(q.lo) / 4096.0f == r.lo) return "";
  return "omu status " + std::to_string(q.status) + " depth " + std::to_string(q.depth) + " lo " +
         std::to_string(q.lo) + ", OctoMap status " + std::to_string(r.status) + " depth " + std::to_string(rd) +
         " lo " + std::to_string(r.lo * 4096.0f);
}

Run::Run(std::string level, uint64_t target, uint64_t seed, unsigned rows)
    : level_(std::move(level)), target_(target), seed_(seed), rows_(rows), t0_(std::chrono::steady_clock::now()),
      last_(t0_) {
  budget_s_ = env_u64("OMU_SOAK_SECONDS", 0);
  std::printf("[soak] %s start: target %llu updates, seed %llu, Rows %u, first episode %llu, time budget %llu s\n",
              level_.c_str(), (unsigned long long)target_, (unsigned long long)seed_, rows_,
              (unsigned long long)first_episode(), (unsigned long long)budget_s_);
  std::fflush(stdout);
}

double Run::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

bool Run::more() const { return updates_ < target_ && (budget_s_ == 0 || seconds() < double(budget_s_)); }

void Run::add_updates(uint64_t n, uint64_t episode) {
  updates_ += n;
  if (updates_ < next_check_) return;
  next_check_ = updates_ + 4096;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < 30.0) return;
  last_ = now;
  const double t = seconds();
  std::printf("[soak] %s progress: %llu / %llu updates (%.1f%%), %.0f updates/s, episode %llu, %.0f s\n",
              level_.c_str(), (unsigned long long)updates_, (unsigned long long)target_,
              100.0 * double(updates_) / double(target_ ? target_ : 1), double(updates_) / t,
              (unsigned long long)episode, t);
  std::fflush(stdout);
}

void Run::finish(bool pass, uint64_t episodes, const std::string& extra) {
  const double t = seconds();
  std::printf(
      "[soak] %s result: %s updates %llu episodes %llu seed %llu wall_s %.1f updates_per_s %.0f rows %u target %llu "
      "time_budget_s %llu stopped_by_budget %d %s\n",
      level_.c_str(), pass ? "PASS" : "FAIL", (unsigned long long)updates_, (unsigned long long)episodes,
      (unsigned long long)seed_, t, double(updates_) / (t > 0 ? t : 1), rows_, (unsigned long long)target_,
      (unsigned long long)budget_s_, updates_ < target_ ? 1 : 0, extra.c_str());
  std::fflush(stdout);
}

std::string episode_replay(uint64_t episode, uint64_t length) {
  return "OMU_SOAK_EPISODE=" + std::to_string(episode) + " OMU_SOAK_UPDATES=" + std::to_string(length) + " " +
         omu::tb::replay();
}

}  // namespace omu::soak
