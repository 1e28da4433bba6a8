// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// PeDriver: drives a verilated omu_pe through its request/response ports under a handshake
// pattern (source idles, sink back-pressure; tb.h), and mirrors every request into a PeModel.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "omu/sim/dut.h"
#include "omu/model/pe_model.h"
#include "tb.h"

namespace omu::tb {

constexpr uint8_t kOpUpdate = 0, kOpQuery = 1, kOpRead = 2, kOpClear = 3;

struct PeRsp {
  uint8_t op = 0, status = 0, depth = 0;
  int16_t lo = 0;
  uint64_t word = 0;
};

// Shared by the PE and core drivers: the s3.12 parameter inputs, the request word and the
// response word (omu_pkg::pe_req_t / pe_rsp_t bit layouts).
template <class V>
void drive_params(V& m, const PeParams& p) {
  m.cfg_hit_i = static_cast<uint16_t>(p.hit);
  m.cfg_miss_i = static_cast<uint16_t>(p.miss);
  m.cfg_clamp_min_i = static_cast<uint16_t>(p.clamp_min);
  m.cfg_clamp_max_i = static_cast<uint16_t>(p.clamp_max);
  m.cfg_occ_thres_i = static_cast<uint16_t>(p.occ_thres);
}

// pe_req_t: {op[50:49], hit[48], z[47:32], y[31:16], x[15:0]}
inline uint64_t pack_req(uint8_t op, bool hit, const Key& k) {
  return (uint64_t(op) << 49) | (uint64_t(hit) << 48) | (uint64_t(k.z) << 32) | (uint64_t(k.y) << 16) |
         uint64_t(k.x);
}

// pe_rsp_t: {op[88:87], status[86:85], depth[84:80], lo[79:64], word[63:0]} (VlWide<3>)
template <class W>
PeRsp decode_rsp(const W& w) {
  PeRsp r;
  r.word = uint64_t(w[0]) | (uint64_t(w[1]) << 32);
  const uint32_t hi = w[2];
  r.lo = static_cast<int16_t>(hi & 0xffff);
  r.depth = static_cast<uint8_t>((hi >> 16) & 0x1f);
  r.status = static_cast<uint8_t>((hi >> 21) & 3);
  r.op = static_cast<uint8_t>((hi >> 23) & 3);
  return r;
}

template <class V>
class PeDriver {
 public:
  PeDriver(Dut<V>& dut, unsigned rows, const Pattern& pat = patterns::none(), uint64_t seed = 1)
      : dut_(dut), model_(rows), src_(pat.src), sink_(pat.sink), dice_(seed) {
    set_params(default_params());
    dut_->req_valid_i = 0;
    dut_->req_comb_i = 0;
    dut_->rsp_ready_i = 0;
    dut_->err_clear_i = 0;
    dut_->clr_i = 0;
    dut_.reset();
  }

  void set_params(const PeParams& p) {
    params_ = p;
    drive_params(dut_.model(), p);
  }
  const PeParams& params() const { return params_; }
  PeModel& model() { return model_; }
  Dut<V>& dut() { return dut_; }

  // Issue a request; returns the cycles from first valid to acceptance.
  void send(uint8_t op, bool hit, const Key& k) {
    while (src_.hold(dice_)) cycle();
    dut_->req_valid_i = 1;
    dut_->req_i = pack_req(op, hit, k);
    for (;;) {
      const uint64_t c = dut_.cycle();
      const bool fire = cycle_with_req();
      if (fire) {
        accepts_.push_back(c);
        break;
      }
    }
    dut_->req_valid_i = 0;
    // Scramble the held data after the transfer: the PE must not depend on it.
    dut_->req_i = dice_.bits();
    dut_->req_comb_i = dice_.bits() & 1;
    dut_->req_d_i = static_cast<uint32_t>(dice_.bits()) & 0x1ffffu;
    dut_->req_l_i = static_cast<uint16_t>(dice_.bits());
    dut_->req_h_i = static_cast<uint16_t>(dice_.bits());
    dut_.eval();
  }

  UpdateResult update(const Key& k, bool hit) {
    dut_->req_comb_i = 0;
    send(kOpUpdate, hit, k);
    return model_.update(k, hit, params_);
  }

  // The combined clamped add: value := min(hi, max(lo, value + d)) (req_comb_i).
  UpdateResult update_clamped(const Key& k, int32_t d, int16_t lo, int16_t hi) {
    dut_->req_comb_i = 1;
    dut_->req_d_i = static_cast<uint32_t>(d) & 0x1ffffu;
    dut_->req_l_i = static_cast<uint16_t>(lo);
    dut_->req_h_i = static_cast<uint16_t>(hi);
    send(kOpUpdate, dice_.bits() & 1, k);  // the hit bit is ignored
    return model_.update_clamped(k, d, lo, hi, params_);
  }

  PeRsp query_raw(const Key& k) {
    send(kOpQuery, false, k);
    return wait_rsp();
  }

  // Query the RTL and the model; the two must agree.
  QueryResult query(const Key& k) {
    const PeRsp r = query_raw(k);
    QueryResult q{r.status, r.depth, r.lo};
    const QueryResult m = model_.query(k, params_);
    EXPECT_EQ(r.op, kOpQuery);
    EXPECT_TRUE(q == m) << "query mismatch at key (" << k.x << "," << k.y << "," << k.z
                        << "): rtl status " << int(q.status) << " depth " << int(q.depth) << " lo "
                        << q.lo << ", model status " << int(m.status) << " depth " << int(m.depth)
                        << " lo " << m.lo << "  (replay: " << replay_ << ")";
    ++queries_;
    return q;
  }

  uint64_t read_word(uint32_t row, unsigned bank) {
    Key k;
    k.x = static_cast<uint16_t>(row & 0xffff);
    k.y = static_cast<uint16_t>(row >> 16);
    k.z = static_cast<uint16_t>(bank);
    send(kOpRead, false, k);
    model_.read_access(row, bank);
    const PeRsp r = wait_rsp();
    EXPECT_EQ(r.op, kOpRead);
    return r.word;
  }

  void clear_map() {
    send(kOpClear, false, Key{});
    model_.clear();
  }

  void pulse_err_clear() {
    dut_->err_clear_i = 1;
    cycle();
    dut_->err_clear_i = 0;
    model_.clear_overflow();
  }

  // Wait until the PE is idle (all accepted work done).
  void drain() {
    while (!dut_->idle_o) cycle();
  }

  // Compare the allocator, status, counters and every live node word with the model (rows on
  // the free stack hold no nodes; the RTL drops them from its cache unwritten).
  // Returns the number of words compared.
  uint64_t expect_memory_equal() {
    drain();
    const unsigned hwm = model_.next_unused();
    EXPECT_EQ(dut_->rows_hwm_o, hwm) << replay_;
    EXPECT_EQ(dut_->rows_used_o, model_.rows_used()) << replay_;
    EXPECT_EQ(bool(dut_->root_valid_o), model_.root_valid()) << replay_;
    EXPECT_EQ(bool(dut_->overflow_o), model_.overflow()) << replay_;
    const PeCounters& c = model_.counters();
    EXPECT_EQ(dut_->cnt_updates_o, c.updates);
    EXPECT_EQ(dut_->cnt_noops_o, c.noops);
    EXPECT_EQ(dut_->cnt_prunes_o, c.prunes);
    EXPECT_EQ(dut_->cnt_expands_o, c.expands);
    EXPECT_EQ(dut_->cnt_refused_o, c.refused);
    // The bank traffic of the path cache, before the readbacks below add to it.
    EXPECT_EQ(dut_->cnt_rd_words_o, c.rd_words) << replay_;
    EXPECT_EQ(dut_->cnt_wr_words_o, c.wr_words) << replay_;
    uint64_t compared = 0, bad = 0;
    auto check = [&](uint32_t row, unsigned bank) {
      const uint64_t rtl = read_word(row, bank), mod = model_.word(row, bank);
      ++compared;
      if (rtl != mod && ++bad <= 8)
        ADD_FAILURE() << "node word mismatch at row " << row << " bank " << bank << ": rtl 0x"
                      << std::hex << rtl << " model 0x" << mod << std::dec << "  (replay: " << replay_
                      << ")";
    };
    if (model_.root_valid()) {
      check(0, 0);
      EXPECT_EQ(dut_->root_word_o, model_.root_word());
    }
    for (uint32_t row = 1; row < hwm; ++row)
      if (model_.row_live(row))
        for (unsigned b = 0; b < kNumBanks; ++b) check(row, b);
    EXPECT_EQ(bad, 0u) << bad << " of " << compared << " words differ";
    return compared;
  }

  // Memory image of the RTL, read back through OpRead (rows below the high-water mark).
  FetchFn rtl_fetch() {
    return [this](unsigned row, unsigned bank) { return read_word(row, bank); };
  }

  void set_replay(std::string s) { replay_ = std::move(s); }
  const std::string& replay() const { return replay_; }
  uint64_t queries() const { return queries_; }
  // Cycle of acceptance of every request, in order (for service-time statistics).
  std::vector<uint64_t>& accepts() { return accepts_; }

  void cycle() {
    drive_sink();
    dut_.eval();
    collect();
    dut_.tick();
    ASSERT_FALSE(dut_.error()) << "assertion failed in the RTL at cycle " << dut_.cycle()
                               << " (replay: " << replay_ << ")";
  }

 private:
  void drive_sink() { dut_->rsp_ready_i = sink_.hold(dice_) ? 0 : 1; }

  void collect() {
    if (dut_->rsp_valid_o && dut_->rsp_ready_i) rsps_.push_back(decode_rsp(dut_->rsp_o));
  }

  bool cycle_with_req() {
    drive_sink();
    dut_.eval();
    const bool fire = dut_->req_valid_i && dut_->req_ready_o;
    collect();
    dut_.tick();
    EXPECT_FALSE(dut_.error()) << "assertion failed in the RTL at cycle " << dut_.cycle()
                               << " (replay: " << replay_ << ")";
    if (dut_.error()) throw std::runtime_error("RTL assertion failed");
    return fire;
  }

  PeRsp wait_rsp() {
    uint64_t guard = 0;
    while (rsps_.empty()) {
      cycle();
      if (++guard > 100000) throw std::runtime_error("PE response timeout");
    }
    PeRsp r = rsps_.front();
    rsps_.pop_front();
    return r;
  }

  Dut<V>& dut_;
  PeModel model_;
  PeParams params_;
  Throttle src_, sink_;
  Dice dice_;  // the pattern's decisions and the junk on idle inputs
  std::deque<PeRsp> rsps_;
  std::string replay_;
  uint64_t queries_ = 0;
  std::vector<uint64_t> accepts_;
};

}  // namespace omu::tb
