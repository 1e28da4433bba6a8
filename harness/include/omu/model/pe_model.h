// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::PeModel: a C++ model of one OMU processing element (rtl/pe/omu_pe.sv) with the RTL's
// exact arithmetic and memory layout. After any sequence of requests, word(row, bank) of the
// model equals the RTL's node word (read back with OpRead, which flushes the PE's path cache)
// bit for bit for every live row: below next_unused() (rows at or above it were never
// written) and not free (on the prune stack: the RTL drops a freed row from its cache
// unwritten, so the banks may hold older data there). The allocator state (next unused row,
// stack contents) is the same. It is the first oracle of the verification (the second is
// OctoMap).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace omu {

constexpr int kTreeDepth = 16;
constexpr int kNumBanks = 8;
constexpr int kLogOddsFrac = 12;  // s3.12 fixed point, see rtl/omu_pkg.sv

// .bt child tags
constexpr uint8_t kTagUnknown = 0, kTagFree = 1, kTagOccupied = 2, kTagInner = 3;

struct Key {
  uint16_t x = 0, y = 0, z = 0;
  bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
};

// Child index of the node at tree depth `depth` (0 = root) on the path to `k`, as OctoMap's
// computeChildIdx(key, 15 - depth).
inline unsigned child_index(const Key& k, int depth) {
  const int b = 15 - depth;
  return ((k.x >> b) & 1u) | (((k.y >> b) & 1u) << 1) | (((k.z >> b) & 1u) << 2);
}

// Node word fields.
inline uint32_t word_ptr(uint64_t w) { return static_cast<uint32_t>(w >> 32); }
inline uint16_t word_tags(uint64_t w) { return static_cast<uint16_t>(w >> 16); }
inline int16_t word_lo(uint64_t w) { return static_cast<int16_t>(w & 0xffff); }
inline uint8_t tag_of(uint16_t tags, unsigned i) { return (tags >> (2 * i)) & 3u; }
inline uint64_t make_word(uint32_t ptr, uint16_t tags, int16_t lo) {
  return (uint64_t(ptr) << 32) | (uint64_t(tags) << 16) | uint16_t(lo);
}

// Fixed-point parameters, as driven on the PE's configuration inputs.
struct PeParams {
  int16_t hit = 0, miss = 0, clamp_min = 0, clamp_max = 0, occ_thres = 0;
};

// Round a float log-odds to the fixed-point format (round to nearest, saturating).
int16_t to_fixed(double log_odds);
double to_double(int16_t fixed);
// OctoMap's defaults (hit 0.7, miss 0.4, clamp 0.1192/0.971, threshold 0.5), quantised.
PeParams default_params();
// Quantise the given probabilities (OctoMap's setProbHit etc. take probabilities).
PeParams params_from_probabilities(double hit, double miss, double clamp_min, double clamp_max,
                                   double occ_thres);

struct PeCounters {
  uint64_t updates = 0;   // update requests accepted (applied + no-op + refused)
  uint64_t noops = 0;     // early no-ops (leaf already at the clamp)
  uint64_t prunes = 0;    // nodes pruned
  uint64_t expands = 0;   // pruned nodes expanded
  uint64_t refused = 0;   // updates refused because no row was free (overflow events)
  uint64_t queries = 0;
  // Bank traffic of the RTL's path cache (rtl/pe/omu_pe.sv): words read (8 per row read into
  // the cache, 1 per OpRead of the banks) and written (the dirty words of a row leaving the
  // cache or flushed before an OpRead).
  uint64_t rd_words = 0;
  uint64_t wr_words = 0;
};

struct QueryResult {
  uint8_t status = kTagUnknown;  // kTagUnknown, kTagFree or kTagOccupied
  uint8_t depth = 0;             // depth of the node found, or of the first missing node
  int16_t lo = 0;                // log-odds of the node found (0 when unknown)
  bool operator==(const QueryResult& o) const {
    return status == o.status && depth == o.depth && lo == o.lo;
  }
};

enum class UpdateResult { kApplied, kNoop, kRefused };

class PeModel {
 public:
  explicit PeModel(unsigned rows);

  UpdateResult update(const Key& k, bool hit, const PeParams& p);
  // The combined clamped add (omu_pe's req_comb_i; ../shared/spec/exact-reordering.md, B):
  // value := min(hi, max(lo, (value or 0) + d)), lo <= hi; p gives the threshold of the tags.
  // A no-op (nothing written) when the voxel is known and its value would not change.
  UpdateResult update_clamped(const Key& k, int32_t d, int16_t lo, int16_t hi, const PeParams& p);
  QueryResult query(const Key& k, const PeParams& p) const;
  // OpRead of (row, bank): the RTL flushes its path cache first (bank traffic); the word is
  // word(row, bank) for a live row, root_word() for row 0 bank 0.
  void read_access(unsigned row, unsigned bank);
  void clear();            // OpClear: empty map, allocator reset, sticky overflow cleared
  void clear_overflow() { overflow_ = false; }

  unsigned rows() const { return rows_; }
  uint64_t word(unsigned row, unsigned bank) const { return mem_[bank][row]; }
  bool root_valid() const { return root_valid_; }
  uint64_t root_word() const { return mem_[0][0]; }
  unsigned next_unused() const { return next_unused_; }
  const std::vector<uint32_t>& stack() const { return stack_; }  // bottom first
  // The row is on the free stack (its words are meaningless; see above).
  bool row_free(unsigned row) const { return row < rows_ && free_[row] != 0; }
  // The row holds nodes: below the high-water mark and not free (row 0: the root register).
  bool row_live(unsigned row) const { return row >= 1 && row < next_unused_ && !row_free(row); }
  unsigned rows_used() const { return next_unused_ - static_cast<unsigned>(stack_.size()); }
  bool overflow() const { return overflow_; }
  const PeCounters& counters() const { return cnt_; }

 private:
  uint32_t alloc_row();
  UpdateResult apply(const Key& k, int32_t delta, int16_t cmin, int16_t cmax, bool combined,
                     int16_t occ_thres);

  // The RTL's path cache, for its bank traffic: slot s (1..15) holds one row of tree level
  // s + 1 with a dirty bit per word (the words themselves are mem_'s: the model writes
  // through). The map does not depend on it; it is mutable because a query moves it.
  struct Slot {
    bool valid = false;
    uint32_t row = 0;
    uint8_t dirty = 0;
  };
  void cache_walk(const Key& k) const;      // the walk down: hits, write-backs, row reads
  void cache_write_back(unsigned s) const;  // the dirty words of slot s to the banks
  void cache_dirty(int depth, const Key& k);  // W_depth was written (depth >= 2)
  mutable Slot slot_[kTreeDepth];

  unsigned rows_;
  std::vector<uint64_t> mem_[kNumBanks];
  std::vector<uint32_t> stack_;
  std::vector<uint8_t> free_;  // 1: the row is on stack_
  unsigned next_unused_ = 1;  // row 0 holds the PE root word (bank 0)
  bool root_valid_ = false;
  bool overflow_ = false;
  mutable PeCounters cnt_;
};

// A read-only view of a PE memory image (from the model or read back from the RTL), walked
// as an octree. fetch(row, bank) returns a node word; the PE root is row 0, bank 0.
struct Leaf {
  Key key;        // key of the leaf's first voxel (low bits below `depth` are zero)
  int depth;      // 1..16
  int16_t lo;
};
struct TreeStats {
  uint64_t nodes = 0;   // nodes in the PE subtree (OctoMap's size() minus the root)
  uint64_t leaves = 0;  // leaf nodes (getNumLeafNodes())
  uint64_t inner = 0;   // inner nodes = rows in use below row 0
};
using FetchFn = std::function<uint64_t(unsigned row, unsigned bank)>;
// Walks the subtree of the PE whose root is child `octant` of the tree root. Throws
// std::runtime_error on a malformed image (pointer out of range, cycle).
TreeStats walk_pe_tree(const FetchFn& fetch, bool root_valid, unsigned octant, unsigned rows,
                       const std::function<void(const Leaf&)>& on_leaf = {});

}  // namespace omu
