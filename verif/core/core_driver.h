// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// CoreDriver: drives a verilated omu_core (scheduler + queues + 8 PEs) under a handshake
// pattern (source idles, response back-pressure; tb.h), and mirrors every command into a
// CoreModel.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "omu/model/core_model.h"
#include "omu/sim/dut.h"
#include "pe_driver.h"

namespace omu::tb {

// Bits [lsb, lsb+width) of a Verilator wide signal (width <= 64).
template <class W>
uint64_t wide_bits(const W& w, unsigned lsb, unsigned width) {
  uint64_t v = 0;
  for (unsigned i = 0; i < width; ++i) {
    const unsigned b = lsb + i;
    v |= uint64_t((w[b / 32] >> (b % 32)) & 1u) << i;
  }
  return v;
}

template <class V>
class CoreDriver {
 public:
  static constexpr unsigned kCntW = 48;

  CoreDriver(Dut<V>& dut, unsigned rows, const Pattern& pat = patterns::none(), uint64_t seed = 1)
      : dut_(dut), model_(rows), src_(pat.src), sink_(pat.sink), dice_(seed) {
    set_params(default_params());
    dut_->cmd_valid_i = 0;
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
  CoreModel& model() { return model_; }

  void send(uint8_t op, bool hit, const Key& k, unsigned pe = 0) {
    while (src_.hold(dice_)) cycle();
    dut_->cmd_valid_i = 1;
    dut_->cmd_i = pack_req(op, hit, k);
    dut_->cmd_pe_i = pe;
    for (;;) {
      drive_sink();
      dut_.eval();
      const bool fire = dut_->cmd_ready_o;
      if (!fire) ++blocked_[op == kOpClear ? 8 : (op == kOpRead ? pe : pe_of(k))];
      collect();
      tick();
      if (fire) break;
    }
    dut_->cmd_valid_i = 0;
    dut_->cmd_i = dice_.bits() & ((uint64_t(1) << 51) - 1);
  }

  UpdateResult update(const Key& k, bool hit) {
    send(kOpUpdate, hit, k);
    return model_.update(k, hit, params_);
  }

  QueryResult query(const Key& k) {
    send(kOpQuery, false, k);
    const PeRsp r = wait_rsp();
    const QueryResult q{r.status, r.depth, r.lo};
    const QueryResult m = model_.query(k, params_);
    EXPECT_TRUE(q == m) << "query mismatch at key (" << k.x << "," << k.y << "," << k.z << "): rtl "
                        << int(q.status) << "/" << int(q.depth) << "/" << q.lo << " model " << int(m.status)
                        << "/" << int(m.depth) << "/" << m.lo << " (replay: " << replay_ << ")";
    return q;
  }

  uint64_t read_word(unsigned pe, uint32_t row, unsigned bank) {
    Key k{static_cast<uint16_t>(row & 0xffff), static_cast<uint16_t>(row >> 16), static_cast<uint16_t>(bank)};
    send(kOpRead, false, k, pe);
    const PeRsp r = wait_rsp();
    EXPECT_EQ(r.op, kOpRead);
    return r.word;
  }

  void clear_map() {
    send(kOpClear, false, Key{});
    model_.clear();
  }

  void drain() {
    while (!dut_->idle_o) cycle();
  }

  uint64_t counter(const decltype(V::cnt_updates_o)& bus, unsigned pe) const {
    return wide_bits(bus, pe * kCntW, kCntW);
  }

  // Everything the model knows, for every PE.
  void expect_state_equal() {
    drain();
    const unsigned rcw = row_cnt_w();
    for (unsigned p = 0; p < kNumPes; ++p) {
      const PeModel& m = model_.pe(p);
      SCOPED_TRACE("PE " + std::to_string(p) + " (replay: " + replay_ + ")");
      EXPECT_EQ(counter(dut_->cnt_updates_o, p), m.counters().updates);
      EXPECT_EQ(counter(dut_->cnt_noops_o, p), m.counters().noops);
      EXPECT_EQ(counter(dut_->cnt_prunes_o, p), m.counters().prunes);
      EXPECT_EQ(counter(dut_->cnt_expands_o, p), m.counters().expands);
      EXPECT_EQ(counter(dut_->cnt_refused_o, p), m.counters().refused);
      // Stall cycles of a blocked clear are not attributed per PE by the driver.
      if (blocked_[8] == 0) EXPECT_EQ(counter(dut_->cnt_stall_o, p), blocked_[p]);
      EXPECT_EQ(wide_bits(dut_->rows_used_o, p * rcw, rcw), m.rows_used());
      EXPECT_EQ(wide_bits(dut_->rows_hwm_o, p * rcw, rcw), m.next_unused());
      EXPECT_EQ(bool((dut_->pe_root_valid_o >> p) & 1), m.root_valid());
      EXPECT_EQ(bool((dut_->overflow_o >> p) & 1), m.overflow());
      uint64_t bad = 0;
      auto check = [&](uint32_t row, unsigned bank) {
        const uint64_t rtl = read_word(p, row, bank), mod = m.word(row, bank);
        if (rtl != mod && ++bad <= 5)
          ADD_FAILURE() << "PE " << p << " row " << row << " bank " << bank << ": rtl 0x" << std::hex << rtl
                        << " model 0x" << mod << std::dec;
      };
      if (m.root_valid()) check(0, 0);
      for (uint32_t row = 1; row < m.next_unused(); ++row)
        if (m.row_live(row))
          for (unsigned b = 0; b < kNumBanks; ++b) check(row, b);
      EXPECT_EQ(bad, 0u);
    }
    EXPECT_EQ(bool(dut_->root_valid_o), model_.root_valid());
    if (model_.root_valid()) EXPECT_EQ(int16_t(dut_->root_lo_o), model_.root_lo());
    uint64_t disp = 0;
    for (unsigned p = 0; p < kNumPes; ++p) disp += model_.pe(p).counters().updates;
    EXPECT_EQ(dut_->cnt_dispatched_o, disp);
  }

  CoreModel::CoreFetchFn rtl_fetch() {
    return [this](unsigned pe, unsigned row, unsigned bank) { return read_word(pe, row, bank); };
  }
  std::array<bool, kNumPes> rtl_root_valid() {
    std::array<bool, kNumPes> v{};
    for (unsigned p = 0; p < kNumPes; ++p) v[p] = (dut_->pe_root_valid_o >> p) & 1;
    return v;
  }

  void set_replay(std::string s) { replay_ = std::move(s); }
  uint64_t blocked(unsigned pe) const { return blocked_[pe]; }

  void cycle() {
    drive_sink();
    dut_.eval();
    collect();
    tick();
  }

 private:
  static unsigned row_cnt_w() {
    // $clog2(Rows + 1), matching the RTL
    unsigned w = 0;
    while ((1u << w) < OMU_PARAM_ROWS + 1) ++w;
    return w;
  }
  void drive_sink() { dut_->rsp_ready_i = sink_.hold(dice_) ? 0 : 1; }
  void collect() {
    if (dut_->rsp_valid_o && dut_->rsp_ready_i) rsps_.push_back(decode_rsp(dut_->rsp_o));
  }
  void tick() {
    dut_.tick();
    if (dut_.error()) {
      ADD_FAILURE() << "RTL assertion failed at cycle " << dut_.cycle() << " (replay: " << replay_ << ")";
      throw std::runtime_error("RTL assertion failed");
    }
  }
  PeRsp wait_rsp() {
    uint64_t guard = 0;
    while (rsps_.empty()) {
      cycle();
      if (++guard > 1000000) throw std::runtime_error("core response timeout");
    }
    PeRsp r = rsps_.front();
    rsps_.pop_front();
    return r;
  }

  Dut<V>& dut_;
  CoreModel model_;
  PeParams params_;
  Throttle src_, sink_;
  Dice dice_;  // the pattern's decisions and the junk on idle inputs
  std::deque<PeRsp> rsps_;
  std::string replay_;
  uint64_t blocked_[9] = {};
};

}  // namespace omu::tb
