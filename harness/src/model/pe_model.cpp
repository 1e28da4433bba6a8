// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Bit-exact model of rtl/pe/omu_pe.sv. The structure follows the RTL's walk: down (one row
// per level), allocate (one row per level below the terminal node), up (one word per
// level, stopping at the first unchanged ancestor). Keep the two in step. The RTL's path
// cache changes when words reach the banks, not which words: the model writes through and
// keeps only the cache's row tags and dirty bits, for the bank traffic counters.
#include "omu/model/pe_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace omu {

int16_t to_fixed(double log_odds) {
  const double v = std::nearbyint(log_odds * (1 << kLogOddsFrac));
  return static_cast<int16_t>(std::clamp(v, -32768.0, 32767.0));
}

double to_double(int16_t fixed) { return static_cast<double>(fixed) / (1 << kLogOddsFrac); }

static double logodds(double p) { return std::log(p / (1.0 - p)); }

PeParams params_from_probabilities(double hit, double miss, double clamp_min, double clamp_max,
                                   double occ_thres) {
  PeParams p;
  // OctoMap stores these as float log-odds; quantise what OctoMap stores.
  p.hit = to_fixed(static_cast<float>(logodds(hit)));
  p.miss = to_fixed(static_cast<float>(logodds(miss)));
  p.clamp_min = to_fixed(static_cast<float>(logodds(clamp_min)));
  p.clamp_max = to_fixed(static_cast<float>(logodds(clamp_max)));
  p.occ_thres = to_fixed(static_cast<float>(logodds(occ_thres)));
  return p;
}

PeParams default_params() { return params_from_probabilities(0.7, 0.4, 0.1192, 0.971, 0.5); }

namespace {
uint8_t leaf_tag(int16_t lo, int16_t thres) { return lo >= thres ? kTagOccupied : kTagFree; }
uint16_t all_tags(uint8_t t) {
  uint16_t r = 0;
  for (unsigned i = 0; i < kNumBanks; ++i) r |= uint16_t(t) << (2 * i);
  return r;
}
// Bank of W_d inside its row R_d.
unsigned bank_of(const Key& k, int d) { return d == 1 ? 0 : child_index(k, d - 1); }

struct Level {
  uint32_t row = 0;         // R_d
  uint64_t word = 0;        // W_d
  int16_t vals[kNumBanks];  // log-odds of the 8 words of R_d
  bool fresh = false;       // R_d allocated by this update
};
}  // namespace

PeModel::PeModel(unsigned rows) : rows_(rows) {
  if (rows < 2) throw std::invalid_argument("PeModel: rows must be >= 2");
  for (auto& b : mem_) b.assign(rows, 0);
  free_.assign(rows, 0);
}

uint32_t PeModel::alloc_row() {
  if (!stack_.empty()) {
    const uint32_t r = stack_.back();
    stack_.pop_back();
    free_[r] = 0;
    return r;
  }
  return next_unused_++;
}

void PeModel::cache_write_back(unsigned s) const {
  Slot& sl = slot_[s];
  if (!sl.valid || sl.dirty == 0) return;
  cnt_.wr_words += static_cast<uint64_t>(__builtin_popcount(sl.dirty));
  sl.dirty = 0;
}

// The RTL's walk (omu_pe StWalk): level d + 1 comes from slot d when the slot holds the row
// W_d points to; otherwise the slot's dirty words are written back and the row is read.
void PeModel::cache_walk(const Key& k) const {
  uint64_t w = root_valid_ ? mem_[0][0] : 0;
  bool exists = root_valid_;
  for (int d = 1; d < kTreeDepth; ++d) {
    if (!exists || word_tags(w) == 0) return;  // terminal
    const uint32_t row = word_ptr(w);
    Slot& sl = slot_[d];
    if (!sl.valid || sl.row != row) {
      cache_write_back(static_cast<unsigned>(d));
      sl.valid = true;
      sl.row = row;
      sl.dirty = 0;
      cnt_.rd_words += kNumBanks;
    }
    const unsigned bank = bank_of(k, d + 1);
    exists = tag_of(word_tags(w), bank) != kTagUnknown;
    w = mem_[bank][row];
  }
}

void PeModel::cache_dirty(int depth, const Key& k) {
  slot_[depth - 1].dirty = static_cast<uint8_t>(slot_[depth - 1].dirty | (1u << bank_of(k, depth)));
}

void PeModel::read_access(unsigned row, unsigned bank) {
  for (unsigned s = 1; s < kTreeDepth; ++s) cache_write_back(s);
  if ((row != 0 || bank != 0) && row < rows_) ++cnt_.rd_words;
}

void PeModel::clear() {
  for (auto& sl : slot_) sl = Slot{};
  for (const uint32_t r : stack_) free_[r] = 0;
  stack_.clear();
  next_unused_ = 1;
  root_valid_ = false;
  overflow_ = false;
}

UpdateResult PeModel::update(const Key& k, bool hit, const PeParams& p) {
  return apply(k, hit ? p.hit : p.miss, p.clamp_min, p.clamp_max, false, p.occ_thres);
}

UpdateResult PeModel::update_clamped(const Key& k, int32_t d, int16_t lo, int16_t hi, const PeParams& p) {
  if (lo > hi) throw std::invalid_argument("PeModel::update_clamped: lo > hi");
  if (d < -65536 || d > 65535) throw std::invalid_argument("PeModel::update_clamped: d outside 17 bits");
  return apply(k, d, lo, hi, true, p.occ_thres);
}

UpdateResult PeModel::apply(const Key& k, int32_t delta, int16_t cmin, int16_t cmax, bool combined,
                            int16_t occ_thres) {
  ++cnt_.updates;
  auto clamp_add = [&](int32_t v) {
    const int32_t s = v + delta;
    return static_cast<int16_t>(s < cmin ? cmin : s > cmax ? cmax : s);
  };
  Level path[kTreeDepth + 2];
  cache_walk(k);

  // Walk down.
  int d = 1;
  uint64_t par = 0;
  bool exists = false;
  uint64_t w = 0;
  path[1].row = 0;
  for (;;) {
    const unsigned bank = bank_of(k, d);
    exists = d == 1 ? root_valid_ : tag_of(word_tags(par), bank) != kTagUnknown;
    const uint32_t row = path[d].row;
    w = exists ? mem_[bank][row] : 0;
    path[d].word = w;
    for (unsigned i = 0; i < kNumBanks; ++i) path[d].vals[i] = word_lo(mem_[i][row]);
    if (exists && d != kTreeDepth && word_tags(w) != 0) {
      if (word_ptr(w) == 0 || word_ptr(w) >= rows_)
        throw std::logic_error("PeModel: corrupt pointer " + std::to_string(word_ptr(w)));
      par = w;
      path[d + 1].row = word_ptr(w);
      path[d + 1].fresh = false;
      ++d;
      continue;
    }
    break;
  }

  const int16_t lo = word_lo(w);
  const bool noop = combined ? clamp_add(lo) == lo
                             : (delta >= 0 && lo >= cmax) || (delta <= 0 && lo <= cmin);  // OctoMap's abort
  if (exists && noop) {
    ++cnt_.noops;
    return UpdateResult::kNoop;
  }
  const unsigned need = kTreeDepth - d;
  const unsigned avail = static_cast<unsigned>(stack_.size()) + (rows_ - next_unused_);
  if (need > avail) {
    ++cnt_.refused;
    overflow_ = true;
    return UpdateResult::kRefused;
  }

  // Allocate rows below the terminal node (expand a pruned node, or create a path).
  const int dterm = d;
  const bool expand = exists;  // an existing terminal node above depth 16 is pruned
  const int16_t tlo = exists ? lo : 0;
  for (int a = dterm; a < kTreeDepth; ++a) {
    const uint32_t row = alloc_row();
    path[a + 1].row = row;
    path[a + 1].fresh = true;
    cache_write_back(static_cast<unsigned>(a));  // slot a holds the rows of level a + 1
    slot_[a] = Slot{true, row, 0xff};
    if (a >= 2) cache_dirty(a, k);
    std::fill(std::begin(path[a + 1].vals), std::end(path[a + 1].vals), expand ? tlo : int16_t(0));
    path[a].word = make_word(row, expand ? all_tags(leaf_tag(tlo, occ_thres)) : 0,
                             expand ? tlo : 0);
    path[a + 1].word = make_word(0, 0, expand ? tlo : 0);
    if (expand) ++cnt_.expands;
  }
  const uint64_t fill = make_word(0, 0, expand ? tlo : 0);

  // Walk up.
  uint16_t child_tags = 0;
  int16_t child_lo = 0;
  for (int j = kTreeDepth; j >= 1; --j) {
    const uint64_t old = path[j].word;
    uint64_t nw;
    bool prune = false;
    if (j == kTreeDepth) {
      nw = make_word(0, 0, clamp_add(word_lo(old)));
    } else {
      const unsigned idx = child_index(k, j);
      const uint8_t ctag = child_tags != 0 ? kTagInner : leaf_tag(child_lo, occ_thres);
      uint16_t tags = word_tags(old);
      tags = static_cast<uint16_t>((tags & ~(3u << (2 * idx))) | (unsigned(ctag) << (2 * idx)));
      int16_t vals[kNumBanks];
      std::copy(std::begin(path[j + 1].vals), std::end(path[j + 1].vals), vals);
      vals[idx] = child_lo;
      bool all_leaf = true, all_eq = true, have_max = false;
      int16_t mx = 0;
      for (unsigned i = 0; i < kNumBanks; ++i) {
        const uint8_t t = tag_of(tags, i);
        if (t == kTagUnknown || t == kTagInner) all_leaf = false;
        if (vals[i] != vals[0]) all_eq = false;
        if (t != kTagUnknown && (!have_max || vals[i] > mx)) {
          mx = vals[i];
          have_max = true;
        }
      }
      prune = all_leaf && all_eq;
      nw = prune ? make_word(0, 0, vals[0]) : make_word(word_ptr(old), tags, mx);
    }
    const bool early = j < dterm && nw == old;
    if (!early) {
      const unsigned bank = bank_of(k, j);
      const uint32_t row = path[j].row;
      for (unsigned i = 0; i < kNumBanks; ++i) {
        if (i == bank)
          mem_[i][row] = nw;
        else if (path[j].fresh)
          mem_[i][row] = fill;
      }
      if (j == 1) root_valid_ = true;
      if (j >= 2) cache_dirty(j, k);
    }
    if (prune) {
      stack_.push_back(path[j + 1].row);
      free_[path[j + 1].row] = 1;
      slot_[j] = Slot{};  // the RTL drops the freed row from its cache unwritten
      ++cnt_.prunes;
    }
    child_tags = word_tags(nw);
    child_lo = word_lo(nw);
    if (early) break;
  }
  return UpdateResult::kApplied;
}

QueryResult PeModel::query(const Key& k, const PeParams& p) const {
  cache_walk(k);
  QueryResult r;
  uint32_t row = 0;
  uint64_t par = 0;
  for (int d = 1;; ++d) {
    const unsigned bank = bank_of(k, d);
    const bool exists = d == 1 ? root_valid_ : tag_of(word_tags(par), bank) != kTagUnknown;
    r.depth = static_cast<uint8_t>(d);
    if (!exists) return r;
    const uint64_t w = mem_[bank][row];
    if (d == kTreeDepth || word_tags(w) == 0) {
      r.lo = word_lo(w);
      r.status = leaf_tag(r.lo, p.occ_thres);
      return r;
    }
    par = w;
    row = word_ptr(w);
  }
}

namespace {
struct Walker {
  const FetchFn& fetch;
  unsigned rows;
  const std::function<void(const Leaf&)>& on_leaf;
  TreeStats st;

  void visit(uint64_t w, int depth, Key key) {
    ++st.nodes;
    const uint16_t tags = word_tags(w);
    if (tags == 0) {
      ++st.leaves;
      if (on_leaf) on_leaf(Leaf{key, depth, word_lo(w)});
      return;
    }
    if (depth == kTreeDepth)
      throw std::runtime_error("PE image: depth-16 node with children tags");
    const uint32_t ptr = word_ptr(w);
    if (ptr == 0 || ptr >= rows)
      throw std::runtime_error("PE image: pointer " + std::to_string(ptr) + " out of range at depth " +
                               std::to_string(depth));
    ++st.inner;
    const int b = 15 - depth;
    for (unsigned i = 0; i < kNumBanks; ++i) {
      const uint8_t t = tag_of(tags, i);
      if (t == kTagUnknown) continue;
      const uint64_t cw = fetch(ptr, i);
      if ((t == kTagInner) != (word_tags(cw) != 0))
        throw std::runtime_error("PE image: tag " + std::to_string(t) + " of child " + std::to_string(i) +
                                 " in row " + std::to_string(ptr) + " disagrees with the child word");
      Key ck = key;
      ck.x = static_cast<uint16_t>(ck.x | ((i & 1u) << b));
      ck.y = static_cast<uint16_t>(ck.y | (((i >> 1) & 1u) << b));
      ck.z = static_cast<uint16_t>(ck.z | (((i >> 2) & 1u) << b));
      visit(cw, depth + 1, ck);
    }
  }
};
}  // namespace

TreeStats walk_pe_tree(const FetchFn& fetch, bool root_valid, unsigned octant, unsigned rows,
                       const std::function<void(const Leaf&)>& on_leaf) {
  Walker wk{fetch, rows, on_leaf, {}};
  if (!root_valid) return wk.st;
  Key k;
  k.x = static_cast<uint16_t>((octant & 1u) << 15);
  k.y = static_cast<uint16_t>(((octant >> 1) & 1u) << 15);
  k.z = static_cast<uint16_t>(((octant >> 2) & 1u) << 15);
  wk.visit(fetch(0, 0), 1, k);
  return wk.st;
}

}  // namespace omu
