// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/model/core_model.h"

namespace omu {

CoreModel::CoreModel(unsigned rows) : rows_(rows) {
  for (auto& p : pes_) p = std::make_unique<PeModel>(rows);
}

void CoreModel::clear() {
  for (auto& p : pes_) p->clear();
}

void CoreModel::clear_overflow() {
  for (auto& p : pes_) p->clear_overflow();
}

bool CoreModel::root_valid() const {
  for (const auto& p : pes_)
    if (p->root_valid()) return true;
  return false;
}

int16_t CoreModel::root_lo() const {
  bool have = false;
  int16_t mx = 0;
  for (const auto& p : pes_) {
    if (!p->root_valid()) continue;
    const int16_t v = word_lo(p->root_word());
    if (!have || v > mx) mx = v;
    have = true;
  }
  return mx;
}

TreeStats CoreModel::walk(const CoreFetchFn& fetch, const std::array<bool, kNumPes>& pe_root_valid,
                          unsigned rows, const std::function<void(const Leaf&)>& on_leaf) {
  TreeStats total;
  bool any = false;
  for (unsigned p = 0; p < kNumPes; ++p) {
    if (!pe_root_valid[p]) continue;
    any = true;
    const TreeStats s = walk_pe_tree([&](unsigned row, unsigned bank) { return fetch(p, row, bank); },
                                     true, p, rows, on_leaf);
    total.nodes += s.nodes;
    total.leaves += s.leaves;
    total.inner += s.inner;
  }
  if (any) {
    ++total.nodes;  // the root
    ++total.inner;
  }
  return total;
}

TreeStats CoreModel::stats(const std::function<void(const Leaf&)>& on_leaf) const {
  std::array<bool, kNumPes> valid{};
  for (unsigned p = 0; p < kNumPes; ++p) valid[p] = pes_[p]->root_valid();
  return walk([this](unsigned p, unsigned row, unsigned bank) { return pes_[p]->word(row, bank); }, valid,
              rows_, on_leaf);
}

}  // namespace omu
