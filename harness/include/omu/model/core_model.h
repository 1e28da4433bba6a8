// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::CoreModel: bit-exact model of rtl/core/omu_core.sv: 8 PeModels behind the first-level
// octant partition, and the derived tree root.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>

#include "omu/model/pe_model.h"

namespace omu {

constexpr unsigned kNumPes = 8;

// The partition of omu_core (pe_of): the key's first-level child index.
inline unsigned pe_of(const Key& k) { return child_index(k, 0); }

class CoreModel {
 public:
  explicit CoreModel(unsigned rows);

  UpdateResult update(const Key& k, bool hit, const PeParams& p) { return pe(pe_of(k)).update(k, hit, p); }
  QueryResult query(const Key& k, const PeParams& p) const { return pe(pe_of(k)).query(k, p); }
  uint64_t read(unsigned pe_index, unsigned row, unsigned bank) const {
    return row < rows_ ? pe(pe_index).word(row, bank) : 0;
  }
  void clear();
  void clear_overflow();

  PeModel& pe(unsigned i) { return *pes_[i]; }
  const PeModel& pe(unsigned i) const { return *pes_[i]; }
  unsigned rows() const { return rows_; }

  bool root_valid() const;
  int16_t root_lo() const;  // max of the existing PE roots

  // Whole-tree statistics as OctoMap counts them (size(), getNumLeafNodes()), from a memory
  // image: fetch(pe, row, bank). The root counts as one inner node when it exists.
  using CoreFetchFn = std::function<uint64_t(unsigned pe, unsigned row, unsigned bank)>;
  static TreeStats walk(const CoreFetchFn& fetch, const std::array<bool, kNumPes>& pe_root_valid,
                        unsigned rows, const std::function<void(const Leaf&)>& on_leaf = {});
  TreeStats stats(const std::function<void(const Leaf&)>& on_leaf = {}) const;

 private:
  unsigned rows_;
  std::array<std::unique_ptr<PeModel>, kNumPes> pes_;
};

}  // namespace omu
