// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_regs: the register file behind its AXI4-Lite slave, driven through
// omu::VerilatedAxiLite and checked against a C++ model of the register file built from the
// generated register table (omu/driver/omu_regs.h). Directed tests for every access type (reset
// values, rw under all wstrb patterns, ro/unmapped/unaligned SLVERR, w1c, wo_pulse, push
// back-pressure, 64-bit reads) plus random traffic under a matrix of master-side stall
// patterns (AW/W order x valid delay x bready/rready back-pressure), and a check that no
// output depends combinationally on an input. Protocol assertions in the RTL
// (omu_axil_slave, omu_regs) are live (--assert) and turn into test failures.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <deque>
#include <map>
#include <ostream>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "Vomu_regs.h"
#include "omu/driver/axil.h"
#include "omu/sim/dut.h"
#include "tb.h"
#include "omu/driver/omu_regs.h"

namespace omu {
// Readable GetParam() in gtest's output (the AW/W order of the traffic matrix).
void PrintTo(AxiLiteTiming::Order o, std::ostream* os) { *os << AxiLiteTiming::order_name(o); }
}  // namespace omu

namespace {

namespace regs = omu::regs;
using omu::AxiResp;
using Dut = omu::Dut<Vomu_regs>;
using Bus = omu::VerilatedAxiLite<Vomu_regs>;
using regs::Access;
using regs::FieldInfo;
using regs::RegInfo;

std::string hex(uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof b, "0x%llx", static_cast<unsigned long long>(v));
  return b;
}

uint64_t mask64(unsigned width) { return width >= 64 ? ~0ull : ((1ull << width) - 1); }

// ---------------------------------------------------------------------------------------------
// Bit access to the wide reg2hw_o / hw2reg_i ports (VlWide: 32-bit words, bit 0 = word 0 LSB)
// ---------------------------------------------------------------------------------------------
template <class W>
uint64_t get_bits(const W& w, unsigned lsb, unsigned width) {
  uint64_t v = 0;
  for (unsigned i = 0; i < width; ++i) {
    const unsigned b = lsb + i;
    v |= static_cast<uint64_t>((w[b / 32] >> (b % 32)) & 1u) << i;
  }
  return v;
}

template <class W>
void set_bits(W& w, unsigned lsb, unsigned width, uint64_t v) {
  for (unsigned i = 0; i < width; ++i) {
    const unsigned b = lsb + i;
    const uint32_t m = 1u << (b % 32);
    if ((v >> i) & 1) {
      w[b / 32] |= m;
    } else {
      w[b / 32] &= ~m;
    }
  }
}

constexpr unsigned kHwWords = (regs::kHw2regBits + 31) / 32;
constexpr unsigned kR2hWords = (regs::kReg2hwBits + 31) / 32;

const RegInfo& reg(const char* name) {
  for (const auto& r : regs::kRegisters)
    if (std::string(r.name) == name) return r;
  throw std::invalid_argument(std::string("no register ") + name);
}

const FieldInfo& field(const RegInfo& r, const char* name) {
  for (unsigned i = 0; i < r.num_fields; ++i)
    if (std::string(r.fields[i].name) == name) return r.fields[i];
  throw std::invalid_argument(std::string("no field ") + name);
}

bool is_writable_word(const RegInfo& r) { return r.writable; }

// ---------------------------------------------------------------------------------------------
// C++ model of the register file
// ---------------------------------------------------------------------------------------------
struct Bits {
  int lsb;
  unsigned width;
  uint64_t value;
};

class RegFileModel {
 public:
  struct Word {
    const RegInfo* reg;
    unsigned elem;
    unsigned half;  // 64-bit registers: 0 = _LO, 1 = _HI
  };
  struct WriteResult {
    AxiResp resp = AxiResp::kOkay;
    const RegInfo* push = nullptr;  // a push register transfer is expected
    std::vector<Bits> payload;      // its reg2hw members
    std::vector<int> pulses;        // reg2hw bit positions that pulse once (wo_pulse, qe)
  };

  RegFileModel() : hw(kHwWords, 0) {
    for (const auto& r : regs::kRegisters)
      for (unsigned e = 0; e < r.count; ++e)
        for (unsigned h = 0; h < r.bits / 32; ++h)
          words_[r.offset + e * r.stride + 4 * h] = Word{&r, e, h};
    reset();
  }

  void reset() {
    store_.clear();
    for (const auto& r : regs::kRegisters)
      for (unsigned i = 0; i < r.num_fields; ++i) {
        const auto& f = r.fields[i];
        if (f.access == Access::kRw || f.access == Access::kW1c) store_[&f] = f.reset;
      }
    snap_valid_ = false;
  }

  const Word* word(uint32_t addr) const {
    auto it = words_.find(addr);
    return it == words_.end() ? nullptr : &it->second;
  }
  const std::map<uint32_t, Word>& words() const { return words_; }

  uint64_t field_value(const RegInfo& r, const FieldInfo& f, unsigned elem) const {
    switch (f.access) {
      case Access::kConst: return f.reset;
      case Access::kRo:
        return get_bits(hw, static_cast<unsigned>(f.hw2reg_lsb) + elem * r.hw2reg_elem_bits,
                        f.width);
      case Access::kRw:
      case Access::kW1c: return store_.at(&f);
      default: return 0;  // write-only
    }
  }

  uint64_t reg_value(const RegInfo& r, unsigned elem = 0) const {
    uint64_t v = 0;
    for (unsigned i = 0; i < r.num_fields; ++i)
      v |= field_value(r, r.fields[i], elem) << r.fields[i].lsb;
    return v;
  }

  uint64_t stored(const FieldInfo& f) const { return store_.at(&f); }

  // A read: the response and data the slave must return; updates the 64-bit capture.
  std::pair<AxiResp, uint32_t> read(uint32_t addr) {
    const Word* w = word(addr);
    if (!w) {
      slverr();
      return {AxiResp::kSlvErr, 0};
    }
    const uint64_t v = reg_value(*w->reg, w->elem);
    if (w->reg->bits == 64 && w->half == 0) {
      snap_valid_ = true;
      snap_addr_ = addr + 4;
      snap_ = static_cast<uint32_t>(v >> 32);
    }
    if (w->reg->bits == 64 && w->half == 1 && snap_valid_ && snap_addr_ == addr)
      return {AxiResp::kOkay, snap_};
    return {AxiResp::kOkay, static_cast<uint32_t>(v >> (32 * w->half))};
  }

  WriteResult write(uint32_t addr, uint32_t data, uint8_t strb) {
    WriteResult res;
    const Word* w = word(addr);
    if (!w || !w->reg->writable) {
      slverr();
      res.resp = AxiResp::kSlvErr;
      return res;
    }
    const RegInfo& r = *w->reg;
    if (r.reg2hw_valid_lsb >= 0) {  // push
      if ((strb & 0xF) != 0xF) {
        slverr();
        res.resp = AxiResp::kSlvErr;
        return res;
      }
      res.push = &r;
      res.payload.push_back({r.reg2hw_valid_lsb, 1, 1});
      for (unsigned i = 0; i < r.num_fields; ++i) {
        const auto& f = r.fields[i];
        res.payload.push_back({f.reg2hw_lsb, f.width, (data >> f.lsb) & mask64(f.width)});
      }
      for (const auto& g : regs::kRegisters) {
        if (!g.group_of || std::string(g.group_of) != r.name) continue;
        for (unsigned i = 0; i < g.num_fields; ++i)
          res.payload.push_back({g.fields[i].reg2hw_lsb, g.fields[i].width, stored(g.fields[i])});
      }
      return res;
    }
    uint32_t bytes = 0;
    for (unsigned b = 0; b < 4; ++b)
      if (strb & (1u << b)) bytes |= 0xffu << (8 * b);
    for (unsigned i = 0; i < r.num_fields; ++i) {
      const auto& f = r.fields[i];
      const uint64_t fm = mask64(f.width);
      const uint64_t en = (bytes >> f.lsb) & fm;
      const uint64_t d = (data >> f.lsb) & fm;
      if (f.access == Access::kRw) {
        store_[&f] = (store_[&f] & ~en) | (d & en);
      } else if (f.access == Access::kW1c) {
        store_[&f] &= ~(d & en);
      } else if (f.access == Access::kWoPulse) {
        for (unsigned b = 0; b < f.width; ++b)
          if ((d & en) >> b & 1) res.pulses.push_back(f.reg2hw_lsb + static_cast<int>(b));
      }
    }
    if (r.reg2hw_qe_lsb >= 0) res.pulses.push_back(r.reg2hw_qe_lsb);
    return res;
  }

  void hw_set(const FieldInfo& f) { store_[&f] |= mask64(f.width); }

  // The hw2reg image (the test keeps dut->hw2reg_i equal to it, apart from ready/_set bits).
  std::vector<uint32_t> hw;

 private:
  void slverr() { store_[&field(reg("ERR"), "axi_error")] = 1; }

  std::map<uint32_t, Word> words_;
  std::map<const FieldInfo*, uint64_t> store_;
  bool snap_valid_ = false;
  uint32_t snap_addr_ = 0, snap_ = 0;
};

// ---------------------------------------------------------------------------------------------
// The hardware side of omu_regs, run as the bus's tick hook: observes reg2hw_o every cycle
// (pulses, push transfers), drives the push readies and one-cycle w1c set pulses.
// ---------------------------------------------------------------------------------------------
struct Transfer {
  const RegInfo* reg;
  std::vector<uint64_t> values;  // in the order of the expected payload
  uint64_t cycle;
};

class HwSide {
 public:
  HwSide(Dut& dut, uint64_t seed) : dut_(dut), dice_(seed) {
    for (const auto& r : regs::kRegisters) {
      if (r.reg2hw_valid_lsb >= 0) pushes_.push_back(&r);
      if (r.reg2hw_qe_lsb >= 0) pulse_bits_.push_back(r.reg2hw_qe_lsb);
      for (unsigned i = 0; i < r.num_fields; ++i)
        if (r.fields[i].access == Access::kWoPulse)
          for (unsigned b = 0; b < r.fields[i].width; ++b)
            pulse_bits_.push_back(r.fields[i].reg2hw_lsb + static_cast<int>(b));
    }
  }

  // When a push register's ready is low (never by default).
  void set_push_stall(omu::Gate g) { push_ready_ = omu::Throttle(g); }
  bool force_ready = false;  // ready high this cycle whatever the gate says

  void operator()() {
    auto& o = dut_->reg2hw_o;
    for (int b : pulse_bits_)
      if (get_bits(o, static_cast<unsigned>(b), 1)) ++pulse_seen[b];
    // w1c sets: high for exactly the one cycle after they were requested
    for (int b : set_active_) set_bits(dut_->hw2reg_i, static_cast<unsigned>(b), 1, 0);
    set_active_.clear();
    for (int b : set_requests_) {
      set_bits(dut_->hw2reg_i, static_cast<unsigned>(b), 1, 1);
      set_active_.push_back(b);
    }
    set_requests_.clear();
    for (const RegInfo* r : pushes_) {
      const bool valid = get_bits(o, static_cast<unsigned>(r->reg2hw_valid_lsb), 1);
      const bool ready = force_ready || push_ready_.pass(dice_);
      set_bits(dut_->hw2reg_i, static_cast<unsigned>(r->hw2reg_ready_lsb), 1, ready);
      if (valid) ++valid_cycles[r];
      if (valid && ready) {  // taken at the coming edge
        Transfer t{r, {}, dut_.cycle()};
        for (const auto& b : layout(*r)) t.values.push_back(get_bits(o, b.first, b.second));
        transfers.push_back(t);
      }
    }
    if (extra) extra();
  }

  // Pulse a w1c field's _set input for one cycle (at the next bus cycle).
  void request_set(const FieldInfo& f) { set_requests_.push_back(f.hw2reg_set_lsb); }

  // Bit positions of a push register's payload, in the order RegFileModel::write lists them.
  static std::vector<std::pair<unsigned, unsigned>> layout(const RegInfo& r) {
    std::vector<std::pair<unsigned, unsigned>> v;
    v.emplace_back(static_cast<unsigned>(r.reg2hw_valid_lsb), 1);
    for (unsigned i = 0; i < r.num_fields; ++i)
      v.emplace_back(static_cast<unsigned>(r.fields[i].reg2hw_lsb), r.fields[i].width);
    for (const auto& g : regs::kRegisters) {
      if (!g.group_of || std::string(g.group_of) != r.name) continue;
      for (unsigned i = 0; i < g.num_fields; ++i)
        v.emplace_back(static_cast<unsigned>(g.fields[i].reg2hw_lsb), g.fields[i].width);
    }
    return v;
  }

  std::map<int, uint64_t> pulse_seen;           // reg2hw bit -> cycles seen high
  std::map<const RegInfo*, uint64_t> valid_cycles;
  std::vector<Transfer> transfers;
  std::function<void()> extra;                  // more per-cycle work (checks)

 private:
  Dut& dut_;
  omu::Dice dice_;
  omu::Throttle push_ready_;
  std::vector<const RegInfo*> pushes_;
  std::vector<int> pulse_bits_;
  std::vector<int> set_requests_, set_active_;
};

// ---------------------------------------------------------------------------------------------
// Fixture pieces
// ---------------------------------------------------------------------------------------------
struct Bench {
  explicit Bench(uint64_t seed, omu::AxiLiteTiming t = {})
      : bus(dut, regs::kAddrBits, t, seed), hws(dut, seed ^ 0x5eed) {
    for (unsigned i = 0; i < kHwWords; ++i) dut->hw2reg_i[i] = 0;
    bus.set_tick_hook([this] { hws(); });
    dut.reset();
  }

  // Writes an ro value into the hw2reg image and the DUT input.
  void set_hw(const RegInfo& r, const FieldInfo& f, unsigned elem, uint64_t v) {
    const unsigned lsb = static_cast<unsigned>(f.hw2reg_lsb) + elem * r.hw2reg_elem_bits;
    set_bits(model.hw, lsb, f.width, v);
    set_bits(dut->hw2reg_i, lsb, f.width, v);
  }

  // Random values on every ro field (not the ready or _set inputs).
  void randomize_hw(std::mt19937_64& rng) {
    for (const auto& r : regs::kRegisters)
      for (unsigned e = 0; e < r.count; ++e)
        for (unsigned i = 0; i < r.num_fields; ++i)
          if (r.fields[i].access == Access::kRo) set_hw(r, r.fields[i], e, rng());
  }

  // reg2hw_o members that hold state equal the model (call between transactions).
  void check_reg2hw(const char* where) {
    for (const auto& r : regs::kRegisters) {
      for (unsigned i = 0; i < r.num_fields; ++i) {
        const auto& f = r.fields[i];
        if (f.access != Access::kRw && f.access != Access::kW1c) continue;
        if (r.offset == regs::kPushTimeout) continue;  // used inside the register file, not in reg2hw
        ASSERT_GE(f.reg2hw_lsb, 0) << r.name << "." << f.name;
        EXPECT_EQ(get_bits(dut->reg2hw_o, static_cast<unsigned>(f.reg2hw_lsb), f.width),
                  model.stored(f))
            << "reg2hw " << r.name << "." << f.name << " (" << where << ")";
      }
    }
  }

  uint32_t expect_read(uint32_t addr, const char* where = "") {
    const auto [resp, data] = model.read(addr);
    const uint32_t got = bus.read32(addr);
    EXPECT_EQ(bus.last_resp(), resp) << "read " << hex(addr) << " " << where;
    EXPECT_EQ(got, data) << "read " << hex(addr) << " " << where;
    return got;
  }

  RegFileModel::WriteResult expect_write(uint32_t addr, uint32_t data, uint8_t strb = 0xF,
                                         const char* where = "") {
    auto res = model.write(addr, data, strb);
    bus.write32(addr, data, strb);
    EXPECT_EQ(bus.last_resp(), res.resp)
        << "write " << hex(addr) << " data " << hex(data) << " strb " << int(strb) << " " << where;
    return res;
  }

  Dut dut;
  RegFileModel model;
  Bus bus;
  HwSide hws;
};

// Every mapped, aligned word address that is not in the map.
std::vector<uint32_t> unmapped_words(const RegFileModel& m) {
  std::vector<uint32_t> v;
  for (uint32_t a = 0; a < regs::kAddrSpace; a += 4)
    if (!m.word(a)) v.push_back(a);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Reset values
// ---------------------------------------------------------------------------------------------
TEST(Regs, ResetValuesReadBack) {
  Bench tb(omu::tb::seed(1));
  tb.check_reg2hw("after reset");
  // Every word, against the model (constants and resets from the table, ro = hw2reg = 0).
  for (const auto& [addr, w] : tb.model.words()) tb.expect_read(addr, w.reg->name);
  // The values the spec fixes, written out independently of the generated table.
  EXPECT_EQ(tb.bus.read32(regs::kId), 0x4F4D5531u);  // "OMU1"
  EXPECT_EQ(tb.bus.read32(regs::kVersion), 0x00000100u);
  EXPECT_EQ(tb.bus.read32(regs::kParams), 0x000C1000u);  // tree depth 16, 12 fraction bits
  EXPECT_EQ(tb.bus.read32(regs::kResScale), 0x40A00000u);  // 5.0f: 0.2 m
  EXPECT_EQ(tb.bus.read32(regs::kOriginX), 0u);
  EXPECT_EQ(tb.bus.read32(regs::kMaxRange), 0xBF800000u);  // -1.0f: no limit
  EXPECT_EQ(tb.bus.read32(regs::kHit), 0x0D8Fu);             // 3471
  EXPECT_EQ(tb.bus.read32(regs::kMiss), 0xF983u);            // -1661
  EXPECT_EQ(tb.bus.read32(regs::kClampMin), 0xE000u);        // -8192
  EXPECT_EQ(tb.bus.read32(regs::kClampMax), 0x382Du);        // 14381
  EXPECT_EQ(tb.bus.read32(regs::kOccThres), 0u);
  EXPECT_EQ(tb.bus.read32(regs::kErr), 0u);
  EXPECT_EQ(tb.bus.read32(regs::kCtrl), 0u);
  EXPECT_EQ(tb.bus.last_resp(), AxiResp::kOkay);  // write-only reads 0 with OKAY
  // The s3.12 resets seen by the hardware.
  EXPECT_EQ(get_bits(tb.dut->reg2hw_o, reg("HIT").reg2hw_qe_lsb + 1, 16), 0x0D8Fu);
  EXPECT_EQ(get_bits(tb.dut->reg2hw_o, reg("CLAMP_MAX").reg2hw_qe_lsb + 1, 16), 0x382Du);
  EXPECT_EQ(tb.bus.protocol_errors(), 0u) << tb.bus.first_protocol_error();
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

// ---------------------------------------------------------------------------------------------
// ro registers show the hardware's value; 64-bit reads are atomic LO-then-HI
// ---------------------------------------------------------------------------------------------
TEST(Regs, ReadOnlyRegistersShowHardware) {
  const uint64_t seed = omu::tb::seed(2);
  std::mt19937_64 rng(seed);
  Bench tb(seed);
  for (int round = 0; round < 4; ++round) {
    tb.randomize_hw(rng);
    for (const auto& [addr, w] : tb.model.words()) tb.expect_read(addr, w.reg->name);
  }
  // Directed: STATUS.busy and a per-PE counter element.
  const auto& st = reg("STATUS");
  for (unsigned i = 0; i < st.num_fields; ++i) tb.set_hw(st, st.fields[i], 0, 0);
  tb.set_hw(st, field(st, "busy"), 0, 1);
  tb.set_hw(st, field(st, "cmd_fifo_level"), 0, 0x1234);
  EXPECT_EQ(tb.bus.read32(regs::kStatus), 0x12340001u);
  const auto& pu = reg("PE_UPDATES");
  tb.set_hw(pu, field(pu, "value"), 5, 0x0123456789abcdefull);
  EXPECT_EQ(tb.bus.read64(regs::pe_updates_lo(5)), 0x0123456789abcdefull);
  EXPECT_EQ(tb.bus.read32(regs::pe_updates_hi(5)), 0x01234567u);
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

TEST(Regs, SixtyFourBitReadIsAtomic) {
  Bench tb(omu::tb::seed(3));
  const auto& cy = reg("CYCLES");
  const auto& f = field(cy, "value");
  tb.set_hw(cy, f, 0, 0x00000001ffffffffull);
  EXPECT_EQ(tb.bus.read32(regs::kCyclesLo), 0xffffffffu);
  tb.set_hw(cy, f, 0, 0x0000000200000000ull);  // carry between the two reads
  EXPECT_EQ(tb.bus.read32(regs::kCyclesHi), 0x1u) << "HI not captured by the LO read";
  EXPECT_EQ(tb.bus.read32(regs::kCyclesHi), 0x1u) << "a repeated HI read keeps the capture";
  // A LO read of another 64-bit register moves the capture: CYCLES_HI reads live again.
  tb.bus.read32(regs::kRaysLo);
  EXPECT_EQ(tb.bus.read32(regs::kCyclesHi), 0x2u);
  // A new LO read captures the new value.
  EXPECT_EQ(tb.bus.read64(regs::kCyclesLo), 0x0000000200000000ull);
  // Writes do not disturb the capture, nor do other reads.
  tb.set_hw(cy, f, 0, 0x0000000a0000000bull);
  EXPECT_EQ(tb.bus.read32(regs::kCyclesLo), 0xbu);
  tb.set_hw(cy, f, 0, 0x0000000c0000000dull);
  tb.bus.write32(regs::kResScale, 0x3f800000u);
  tb.bus.read32(regs::kStatus);
  EXPECT_EQ(tb.bus.read32(regs::kCyclesHi), 0xau);
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

// ---------------------------------------------------------------------------------------------
// rw registers under every wstrb pattern
// ---------------------------------------------------------------------------------------------
TEST(Regs, ReadWriteAllStrobePatterns) {
  const uint64_t seed = omu::tb::seed(4);
  std::mt19937_64 rng(seed);
  Bench tb(seed);
  unsigned n = 0;
  for (const auto& r : regs::kRegisters) {
    bool rw = false;
    for (unsigned i = 0; i < r.num_fields; ++i) rw |= r.fields[i].access == Access::kRw;
    if (!rw) continue;
    for (unsigned strb = 0; strb < 16; ++strb) {
      for (int k = 0; k < 2; ++k) {
        const uint32_t data = static_cast<uint32_t>(rng());
        tb.expect_write(r.offset, data, static_cast<uint8_t>(strb), r.name);
        tb.expect_read(r.offset, r.name);
        tb.check_reg2hw(r.name);
        ++n;
      }
    }
    // All ones and all zeros with every strobe reach every implemented bit.
    tb.expect_write(r.offset, 0xffffffffu, 0xF, r.name);
    uint32_t ones = 0;
    for (unsigned i = 0; i < r.num_fields; ++i)
      ones |= static_cast<uint32_t>(mask64(r.fields[i].width) << r.fields[i].lsb);
    EXPECT_EQ(tb.expect_read(r.offset, r.name), ones) << r.name;
    tb.expect_write(r.offset, 0, 0xF, r.name);
    EXPECT_EQ(tb.expect_read(r.offset, r.name), 0u) << r.name;
  }
  EXPECT_GE(n, 16u * 2 * 15);  // 15 rw registers
  EXPECT_EQ(tb.bus.read32(regs::kErr), 0u) << "no access here is an error";
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

// ---------------------------------------------------------------------------------------------
// SLVERR: read-only registers, unmapped and unaligned addresses
// ---------------------------------------------------------------------------------------------
TEST(Regs, WritesToReadOnlyRegistersAnswerSlverr) {
  const uint64_t seed = omu::tb::seed(5);
  std::mt19937_64 rng(seed);
  Bench tb(seed);
  tb.randomize_hw(rng);
  const uint32_t axi_err = regs::kErrAxiErrorMask;
  unsigned n = 0;
  for (const auto& [addr, w] : tb.model.words()) {
    if (is_writable_word(*w.reg)) continue;
    const uint32_t before = tb.expect_read(addr, w.reg->name);
    tb.expect_write(addr, ~before, 0xF, w.reg->name);
    EXPECT_EQ(tb.bus.last_resp(), AxiResp::kSlvErr) << w.reg->name;
    EXPECT_EQ(tb.expect_read(addr, w.reg->name), before) << w.reg->name << " changed";
    EXPECT_EQ(tb.expect_read(regs::kErr) & axi_err, axi_err) << "ERR.axi_error not set";
    tb.expect_write(regs::kErr, axi_err);
    EXPECT_EQ(tb.expect_read(regs::kErr) & axi_err, 0u) << "ERR.axi_error not cleared";
    ++n;
  }
  EXPECT_GE(n, 140u);  // ro words, counters included
  tb.check_reg2hw("after ro writes");
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

TEST(Regs, UnmappedAndUnalignedAnswerSlverr) {
  const uint64_t seed = omu::tb::seed(6);
  std::mt19937_64 rng(seed);
  Bench tb(seed);
  const auto gaps = unmapped_words(tb.model);
  ASSERT_GT(gaps.size(), 500u);
  for (uint32_t a : gaps) {
    EXPECT_EQ(tb.expect_read(a), 0u) << hex(a);
    EXPECT_EQ(tb.bus.last_resp(), AxiResp::kSlvErr) << "read " << hex(a);
    tb.expect_write(a, static_cast<uint32_t>(rng()));
    EXPECT_EQ(tb.bus.last_resp(), AxiResp::kSlvErr) << "write " << hex(a);
  }
  // Unaligned accesses to mapped words (rw, push, ro): SLVERR, nothing changes.
  for (const auto& [addr, w] : tb.model.words()) {
    for (uint32_t off = 1; off < 4; ++off) {
      tb.expect_write(addr + off, static_cast<uint32_t>(rng()), 0xF, w.reg->name);
      EXPECT_EQ(tb.bus.last_resp(), AxiResp::kSlvErr) << hex(addr + off);
      tb.expect_read(addr + off, w.reg->name);
      EXPECT_EQ(tb.bus.last_resp(), AxiResp::kSlvErr) << hex(addr + off);
    }
  }
  for (const auto& [addr, w] : tb.model.words()) tb.expect_read(addr, w.reg->name);
  tb.check_reg2hw("after unaligned writes");
  EXPECT_TRUE(tb.hws.transfers.empty()) << "an unaligned push write reached the hardware";
  EXPECT_EQ(tb.bus.protocol_errors(), 0u) << tb.bus.first_protocol_error();
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

// ---------------------------------------------------------------------------------------------
// w1c
// ---------------------------------------------------------------------------------------------
TEST(Regs, W1cSetByHardwareClearedByWritingOne) {
  Bench tb(omu::tb::seed(7));
  const auto& err = reg("ERR");
  for (unsigned i = 0; i < err.num_fields; ++i) {
    const auto& f = err.fields[i];
    if (f.set_by_regfile) continue;
    const uint32_t bit = 1u << f.lsb;
    SCOPED_TRACE(f.name);
    EXPECT_EQ(tb.bus.read32(regs::kErr), 0u);
    tb.hws.request_set(f);  // one-cycle pulse
    tb.model.hw_set(f);
    tb.bus.idle(3);
    EXPECT_EQ(tb.expect_read(regs::kErr), bit) << "set pulse not caught";
    EXPECT_EQ(tb.expect_read(regs::kErr), bit) << "not sticky";
    tb.check_reg2hw("set");
    tb.expect_write(regs::kErr, ~bit);  // writing 0 to it and 1 elsewhere
    EXPECT_EQ(tb.expect_read(regs::kErr), bit);
    tb.expect_write(regs::kErr, 0xffffffffu, 0x0);  // no strobe: no clear
    EXPECT_EQ(tb.expect_read(regs::kErr), bit);
    tb.expect_write(regs::kErr, bit, 0xE);  // strobe of another byte
    EXPECT_EQ(tb.expect_read(regs::kErr), bit);
    tb.expect_write(regs::kErr, bit, 0x1);
    EXPECT_EQ(tb.expect_read(regs::kErr), 0u) << "not cleared";
    tb.check_reg2hw("cleared");
  }
  // A hardware set in the same cycle as the clear wins: pulse the set for exactly the cycle
  // of the AW/W handshake that clears the flag (awready is a flop, visible before eval).
  const auto& ov = field(err, "overflow");
  auto& m = tb.dut.model();
  tb.hws.request_set(ov);
  tb.bus.idle(3);
  ASSERT_EQ(tb.bus.read32(regs::kErr), regs::kErrOverflowMask);
  unsigned coincident = 0;
  tb.hws.extra = [&] {
    const bool hs = m.s_axil_awready && m.s_axil_awvalid && m.s_axil_wvalid;
    set_bits(m.hw2reg_i, ov.hw2reg_set_lsb, 1, hs);
    coincident += hs;
  };
  tb.bus.write32(regs::kErr, regs::kErrOverflowMask);
  EXPECT_EQ(coincident, 1u);
  tb.hws.extra = nullptr;
  set_bits(m.hw2reg_i, ov.hw2reg_set_lsb, 1, 0);
  EXPECT_EQ(tb.bus.read32(regs::kErr), regs::kErrOverflowMask) << "the clear won over a set";
  tb.bus.write32(regs::kErr, regs::kErrOverflowMask);
  EXPECT_EQ(tb.bus.read32(regs::kErr), 0u);
  // axi_error is set by the register file itself, by a read SLVERR too.
  tb.bus.read32(0xffc);
  EXPECT_EQ(tb.bus.last_resp(), AxiResp::kSlvErr);
  EXPECT_EQ(tb.bus.read32(regs::kErr), regs::kErrAxiErrorMask);
  EXPECT_EQ(get_bits(tb.dut->reg2hw_o, field(err, "axi_error").reg2hw_lsb, 1), 1u);
  tb.bus.write32(regs::kErr, regs::kErrAxiErrorMask);
  EXPECT_EQ(tb.bus.read32(regs::kErr), 0u);
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

// ---------------------------------------------------------------------------------------------
// wo_pulse and qe: exactly one cycle per write
// ---------------------------------------------------------------------------------------------
TEST(Regs, CommandBitsPulseExactlyOneCycle) {
  Bench tb(omu::tb::seed(8));
  const auto& ctrl = reg("CTRL");
  std::map<int, uint64_t> expect;
  auto check = [&](const char* what) {
    tb.bus.idle(3);  // let every pulse come and go
    for (const auto& [bit, n] : tb.hws.pulse_seen)
      EXPECT_EQ(n, expect[bit]) << what << ": reg2hw bit " << bit;
    for (const auto& [bit, n] : expect)
      EXPECT_EQ(tb.hws.pulse_seen[bit], n) << what << ": reg2hw bit " << bit;
  };
  for (unsigned i = 0; i < ctrl.num_fields; ++i) {
    const auto& f = ctrl.fields[i];
    tb.bus.write32(regs::kCtrl, 1u << f.lsb);
    EXPECT_EQ(tb.bus.last_resp(), AxiResp::kOkay);
    ++expect[f.reg2hw_lsb];
    check(f.name);
  }
  tb.bus.write32(regs::kCtrl, 0);  // zeros: nothing
  tb.bus.write32(regs::kCtrl, 0xf, 0x0);  // no strobe: nothing
  check("no pulse");
  tb.bus.write32(regs::kCtrl, 0xffffffffu);  // all commands at once
  for (unsigned i = 0; i < ctrl.num_fields; ++i) ++expect[ctrl.fields[i].reg2hw_lsb];
  check("all");
  for (int k = 0; k < 5; ++k) tb.bus.write32(regs::kCtrl, regs::kCtrlBeginScanMask);  // back to back
  expect[field(ctrl, "begin_scan").reg2hw_lsb] += 5;
  check("back to back");
  EXPECT_EQ(tb.bus.read32(regs::kCtrl), 0u);
  EXPECT_EQ(tb.bus.last_resp(), AxiResp::kOkay);
  // qe of the configuration registers: one cycle per write, whatever the strobe.
  for (const auto& r : regs::kRegisters) {
    if (r.reg2hw_qe_lsb < 0) continue;
    tb.bus.write32(r.offset, 0x12345678u, 0x2);
    ++expect[r.reg2hw_qe_lsb];
  }
  check("qe");
  tb.bus.write32(regs::kResScale + 1, 0);  // unaligned: SLVERR, no qe
  tb.bus.write32(regs::kCtrl + 2, 0xffffffffu);  // unaligned: no command
  check("no pulse on SLVERR");
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

// ---------------------------------------------------------------------------------------------
// push registers: B held while the hardware is not ready, one transfer, group registers
// ---------------------------------------------------------------------------------------------
TEST(Regs, PushHoldsWriteResponseUntilReady) {
  const uint64_t seed = omu::tb::seed(9);
  std::mt19937_64 rng(seed);
  Bench tb(seed);
  tb.hws.set_push_stall(omu::Gate::percent(100));
  for (const auto& r : regs::kRegisters) {
    if (r.reg2hw_valid_lsb < 0) continue;
    SCOPED_TRACE(r.name);
    // The group registers first.
    for (const auto& g : regs::kRegisters)
      if (g.group_of && std::string(g.group_of) == r.name)
        tb.expect_write(g.offset, static_cast<uint32_t>(rng()));
    const uint32_t data = static_cast<uint32_t>(rng());
    auto exp = tb.model.write(r.offset, data, 0xF);
    ASSERT_EQ(exp.push, &r);
    const size_t n0 = tb.hws.transfers.size();
    const uint64_t v0 = tb.hws.valid_cycles[&r];
    tb.bus.start_write(r.offset, data);
    constexpr int kStall = 40;
    for (int c = 0; c < kStall; ++c) {
      tb.bus.step();
      ASSERT_TRUE(tb.bus.write_busy()) << "B came without ready, cycle " << c;
    }
    EXPECT_GE(tb.hws.valid_cycles[&r] - v0, static_cast<uint64_t>(kStall - 3));
    // The AXI write channel is stalled, reads go on; the group registers read back.
    EXPECT_EQ(tb.dut->s_axil_awready, 0);
    EXPECT_EQ(tb.bus.read32(regs::kId), 0x4F4D5531u);
    for (const auto& g : regs::kRegisters)
      if (g.group_of && std::string(g.group_of) == r.name) tb.expect_read(g.offset);
    EXPECT_TRUE(tb.bus.write_busy());
    EXPECT_EQ(tb.hws.transfers.size(), n0) << "taken without ready";
    // The payload holds while waiting: the valid, the written value, the group registers.
    const auto lay = HwSide::layout(r);
    ASSERT_EQ(lay.size(), exp.payload.size());
    for (size_t i = 0; i < lay.size(); ++i)
      EXPECT_EQ(get_bits(tb.dut->reg2hw_o, lay[i].first, lay[i].second), exp.payload[i].value)
          << "payload member " << i;
    // Ready for exactly one cycle: one transfer, then B.
    tb.hws.force_ready = true;
    tb.bus.step();
    tb.hws.force_ready = false;
    ASSERT_EQ(tb.hws.transfers.size(), n0 + 1);
    const Transfer& t = tb.hws.transfers.back();
    for (size_t i = 0; i < exp.payload.size(); ++i)
      EXPECT_EQ(t.values[i], exp.payload[i].value) << "payload member " << i;
    for (int c = 0; c < 4 && tb.bus.write_busy(); ++c) tb.bus.step();
    EXPECT_FALSE(tb.bus.write_busy()) << "no B after the transfer";
    EXPECT_EQ(tb.bus.write_resp(), AxiResp::kOkay);
    EXPECT_LE(tb.bus.write_done_cycle() - t.cycle, 3u) << "B long after the transfer";
    tb.bus.idle(10);
    EXPECT_EQ(tb.hws.transfers.size(), n0 + 1) << "transferred twice";
    EXPECT_EQ(get_bits(tb.dut->reg2hw_o, r.reg2hw_valid_lsb, 1), 0u) << "valid still high";
    // A partial write: SLVERR at once, nothing sent.
    tb.bus.write32(r.offset, data, 0x7);
    EXPECT_EQ(tb.bus.last_resp(), AxiResp::kSlvErr);
    tb.bus.idle(5);
    EXPECT_EQ(tb.hws.transfers.size(), n0 + 1) << "partial write pushed";
    tb.bus.write32(regs::kErr, regs::kErrAxiErrorMask);
    // Reads of the push register: 0, OKAY.
    EXPECT_EQ(tb.bus.read32(r.offset), 0u);
    EXPECT_EQ(tb.bus.last_resp(), AxiResp::kOkay);
  }
  // With ready always high, a push completes like any write.
  tb.hws.set_push_stall(omu::Gate::never());
  const size_t n0 = tb.hws.transfers.size();
  const uint64_t c0 = tb.dut.cycle();
  for (int k = 0; k < 10; ++k) tb.bus.write32(regs::kPointZ, 0x40000000u + k);
  EXPECT_EQ(tb.hws.transfers.size(), n0 + 10);
  EXPECT_LE(tb.dut.cycle() - c0, 10u * 4);
  EXPECT_EQ(tb.bus.protocol_errors(), 0u) << tb.bus.first_protocol_error();
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

// PUSH_TIMEOUT: a push that waits that many cycles for its ready is dropped, answered SLVERR
// and flagged in ERR.push_timeout; the write channel is free again (a CTRL write goes through),
// nothing reaches the hardware, and a later push with ready goes through as usual. 0: wait
// forever. The reset value is 2^24.
TEST(Regs, PushTimeoutDropsThePushAndAnswersSlverr) {
  Bench tb(omu::tb::seed(11));
  EXPECT_EQ(tb.expect_read(regs::kPushTimeout), regs::kPushTimeoutReset);
  EXPECT_EQ(regs::kPushTimeoutReset, 1u << 24);
  tb.hws.set_push_stall(omu::Gate::percent(100));
  for (const uint32_t timeout : {1u, 2u, 37u}) {
    SCOPED_TRACE(timeout);
    tb.expect_write(regs::kPushTimeout, timeout);
    for (const auto& r : regs::kRegisters) {
      if (r.reg2hw_valid_lsb < 0) continue;
      SCOPED_TRACE(r.name);
      const size_t n0 = tb.hws.transfers.size();
      tb.bus.start_write(r.offset, 0x40400000u);
      uint64_t valid = 0;
      while (tb.bus.write_busy() && valid < 1000) {
        tb.bus.step();
        valid += get_bits(tb.dut->reg2hw_o, r.reg2hw_valid_lsb, 1);
      }
      ASSERT_FALSE(tb.bus.write_busy()) << "no B";
      EXPECT_EQ(tb.bus.write_resp(), AxiResp::kSlvErr);
      EXPECT_EQ(valid, timeout) << "cycles the push was offered";
      EXPECT_EQ(tb.hws.transfers.size(), n0) << "a timed-out push reached the hardware";
      EXPECT_EQ(get_bits(tb.dut->reg2hw_o, r.reg2hw_valid_lsb, 1), 0u) << "valid still high";
      tb.model.hw_set(field(reg("ERR"), "push_timeout"));
      EXPECT_EQ(tb.expect_read(regs::kErr), regs::kErrPushTimeoutMask) << "not axi_error: its own flag";
      // The channel is free: a CTRL write (a command pulse) answers at once.
      tb.expect_write(regs::kCtrl, regs::kCtrlBeginScanMask);
      tb.expect_write(regs::kErr, regs::kErrPushTimeoutMask);
      EXPECT_EQ(tb.expect_read(regs::kErr), 0u);
    }
  }
  // With the hardware ready, a push goes through as usual under a short timeout.
  tb.hws.set_push_stall(omu::Gate::never());
  const size_t n0 = tb.hws.transfers.size();
  tb.bus.write32(regs::kPointZ, 0x40000000u);
  EXPECT_EQ(tb.bus.last_resp(), AxiResp::kOkay);
  EXPECT_EQ(tb.hws.transfers.size(), n0 + 1);
  // 0: a push waits forever (here 3000 cycles), then goes through with its ready.
  tb.expect_write(regs::kPushTimeout, 0);
  tb.hws.set_push_stall(omu::Gate::percent(100));
  tb.bus.start_write(regs::kPointZ, 0x40000001u);
  for (int c = 0; c < 3000; ++c) tb.bus.step();
  EXPECT_TRUE(tb.bus.write_busy());
  tb.hws.force_ready = true;
  for (int c = 0; c < 5 && tb.bus.write_busy(); ++c) tb.bus.step();
  tb.hws.force_ready = false;
  EXPECT_FALSE(tb.bus.write_busy());
  EXPECT_EQ(tb.bus.write_resp(), AxiResp::kOkay);
  EXPECT_EQ(tb.hws.transfers.size(), n0 + 2);
  EXPECT_EQ(tb.bus.read32(regs::kErr), 0u);
  EXPECT_EQ(tb.bus.protocol_errors(), 0u) << tb.bus.first_protocol_error();
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

// ---------------------------------------------------------------------------------------------
// Random traffic against the model, under master-side stall patterns
// ---------------------------------------------------------------------------------------------
// The master's valid delay and B/R stalls (AxiLiteTiming), and the push registers' ready on
// the hardware side.
struct StallPattern {
  const char* name;
  unsigned max_valid_delay;
  omu::Gate b_stall, r_stall;
  omu::Gate push_stall;
};

void PrintTo(const StallPattern& p, std::ostream* os) {
  *os << p.name << " (valid delay 0.." << p.max_valid_delay << ", B stalls " << omu::to_string(p.b_stall)
      << ", R stalls " << omu::to_string(p.r_stall) << ", push stalls " << omu::to_string(p.push_stall) << ")";
}

const StallPattern kPatterns[] = {
    {"NoStall", 0, omu::Gate::never(), omu::Gate::never(), omu::Gate::never()},
    {"RandomBackpressure", 3, omu::Gate::percent(50), omu::Gate::percent(50), omu::Gate::percent(60)},
    {"HeavyBackpressure", 8, omu::Gate::percent(85), omu::Gate::percent(80), omu::Gate::percent(90)},
};

const omu::AxiLiteTiming::Order kOrders[] = {
    omu::AxiLiteTiming::Order::kTogether, omu::AxiLiteTiming::Order::kAwFirst,
    omu::AxiLiteTiming::Order::kWFirst, omu::AxiLiteTiming::Order::kRandom};

// One random session of `ops` operations, checked against the model as it goes.
void run_traffic(Bench& tb, uint64_t seed, unsigned ops, omu::Gate push_stall) {
  std::mt19937_64 rng(seed * 0x9e3779b97f4a7c15ull + 17);
  tb.hws.set_push_stall(push_stall);
  std::vector<uint32_t> mapped, pushes, rws;
  for (const auto& [a, w] : tb.model.words()) {
    mapped.push_back(a);
    if (w.reg->reg2hw_valid_lsb >= 0) pushes.push_back(a);
    if (w.reg->writable && w.reg->reg2hw_valid_lsb < 0) rws.push_back(a);
  }
  const auto gaps = unmapped_words(tb.model);
  const uint32_t err_addr = regs::kErr;
  std::map<int, uint64_t> expect_pulses;
  size_t expect_transfers = 0;
  std::vector<std::vector<uint64_t>> expect_payloads;
  const auto& err = reg("ERR");

  auto pick_addr = [&](bool allow_bad) -> uint32_t {
    const auto k = static_cast<unsigned>(rng() % 100);
    if (allow_bad && k < 6) return gaps[rng() % gaps.size()];
    if (allow_bad && k < 10) return mapped[rng() % mapped.size()] + 1 + static_cast<uint32_t>(rng() % 3);
    if (k < 25) return pushes[rng() % pushes.size()];
    if (k < 50) return rws[rng() % rws.size()];  // rw, w1c, wo_pulse
    return mapped[rng() % mapped.size()];
  };
  auto random_strb = [&]() -> uint8_t {
    return (rng() % 3) ? 0xF : static_cast<uint8_t>(rng() % 16);
  };
  auto note_write = [&](const RegFileModel::WriteResult& res) {
    for (int b : res.pulses) ++expect_pulses[b];
    if (res.push) {
      ++expect_transfers;
      std::vector<uint64_t> v;
      for (const auto& b : res.payload) v.push_back(b.value);
      expect_payloads.push_back(v);
    }
  };
  auto check_transfers = [&]() {
    ASSERT_EQ(tb.hws.transfers.size(), expect_transfers) << "push transfers";
    for (size_t i = 0; i < expect_transfers; ++i)
      ASSERT_EQ(tb.hws.transfers[i].values, expect_payloads[i]) << "push transfer " << i;
  };

  for (unsigned op = 0; op < ops; ++op) {
    const auto kind = static_cast<unsigned>(rng() % 100);
    if (kind < 35) {  // read
      tb.expect_read(pick_addr(true), "random read");
    } else if (kind < 70) {  // write
      const uint32_t a = pick_addr(true);
      uint32_t d = static_cast<uint32_t>(rng());
      if (a == err_addr && (rng() % 2)) d &= static_cast<uint32_t>(rng());
      note_write(tb.expect_write(a, d, random_strb(), "random write"));
    } else if (kind < 85) {  // a write and a read in flight together
      uint32_t wa, ra;
      do {
        wa = pick_addr(false);
      } while (wa == err_addr);
      do {
        ra = pick_addr(false);
      } while (ra == err_addr || ra == wa);
      const uint32_t d = static_cast<uint32_t>(rng());
      const uint8_t s = random_strb();
      // The write's target is a different register than the read's, so the order in which
      // the two take effect does not matter (ERR, which both could touch, is excluded).
      const auto wres = tb.model.write(wa, d, s);
      const auto [rresp, rdata] = tb.model.read(ra);
      tb.bus.start_write(wa, d, s);
      if (rng() % 2) tb.bus.idle(static_cast<unsigned>(rng() % 3));
      tb.bus.start_read(ra);
      tb.bus.wait_read();
      tb.bus.wait_write();
      EXPECT_EQ(tb.bus.write_resp(), wres.resp) << "write " << hex(wa);
      EXPECT_EQ(tb.bus.read_resp(), rresp) << "read " << hex(ra);
      EXPECT_EQ(tb.bus.read_data(), rdata) << "read " << hex(ra) << " with write " << hex(wa);
      note_write(wres);
    } else if (kind < 92) {  // the hardware changes its values
      tb.randomize_hw(rng);
    } else if (kind < 97) {  // the hardware sets an error flag
      const auto& f = err.fields[rng() % err.num_fields];
      if (f.set_by_regfile) continue;
      tb.hws.request_set(f);
      tb.model.hw_set(f);
      tb.bus.idle(2);
    } else {  // a 64-bit read pair
      const auto& r = regs::kRegisters[rng() % regs::kNumRegisters];
      if (r.bits != 64) continue;
      const uint32_t a = r.offset + static_cast<uint32_t>(rng() % r.count) * r.stride;
      tb.expect_read(a, r.name);
      if (rng() % 2) tb.randomize_hw(rng);
      tb.expect_read(a + 4, r.name);
    }
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "stopped at op " << op << ", cycle " << tb.dut.cycle();
      return;
    }
    check_transfers();
    if (::testing::Test::HasFatalFailure()) return;
    if (op % 16 == 0) tb.check_reg2hw("random traffic");
  }
  tb.bus.idle(4);
  for (const auto& [bit, n] : expect_pulses) EXPECT_EQ(tb.hws.pulse_seen[bit], n) << "bit " << bit;
  for (const auto& [bit, n] : tb.hws.pulse_seen) EXPECT_EQ(expect_pulses[bit], n) << "bit " << bit;
  for (const auto& [addr, w] : tb.model.words()) tb.expect_read(addr, w.reg->name);
  tb.check_reg2hw("end");
}

class RegsTraffic
    : public testing::TestWithParam<std::tuple<omu::AxiLiteTiming::Order, StallPattern>> {};

TEST_P(RegsTraffic, RandomAgainstModel) {
  const auto [order, pat] = GetParam();
  const uint64_t seed = omu::tb::seed(0x7e65 + 16 * static_cast<uint64_t>(order) +
                                      static_cast<uint64_t>(pat.max_valid_delay));
  omu::AxiLiteTiming t;
  t.order = order;
  t.max_valid_delay = pat.max_valid_delay;
  t.max_lead = 4;
  t.b_stall = pat.b_stall;
  t.r_stall = pat.r_stall;
  t.timeout_cycles = 5000;
  Bench tb(seed, t);
  run_traffic(tb, seed, 4000, pat.push_stall);
  std::printf("[traffic] %llu reads, %llu writes, %zu push transfers, %llu cycles\n",
              static_cast<unsigned long long>(tb.bus.reads()),
              static_cast<unsigned long long>(tb.bus.writes()), tb.hws.transfers.size(),
              static_cast<unsigned long long>(tb.dut.cycle()));
  EXPECT_GT(tb.hws.transfers.size(), 200u);
  EXPECT_EQ(tb.bus.protocol_errors(), 0u) << tb.bus.first_protocol_error();
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

INSTANTIATE_TEST_SUITE_P(
    Matrix, RegsTraffic, testing::Combine(testing::ValuesIn(kOrders), testing::ValuesIn(kPatterns)),
    [](const testing::TestParamInfo<RegsTraffic::ParamType>& info) {
      return std::string(omu::AxiLiteTiming::order_name(std::get<0>(info.param))) + "_" +
             std::get<1>(info.param).name;
    });

// ---------------------------------------------------------------------------------------------
// Every output is a flip-flop: wiggling the inputs between edges changes no output
// ---------------------------------------------------------------------------------------------
TEST(Regs, NoCombinationalPathFromInputsToOutputs) {
  const uint64_t seed = omu::tb::seed(10);
  std::mt19937_64 wig(seed ^ 0xabcdef);
  omu::AxiLiteTiming t;
  t.order = omu::AxiLiteTiming::Order::kRandom;
  t.max_valid_delay = 2;
  t.b_stall = omu::Gate::percent(40);
  t.r_stall = omu::Gate::percent(40);
  Bench tb(seed, t);
  auto& m = tb.dut.model();
  uint64_t checks = 0;
  tb.hws.extra = [&] {
    // Save the inputs the bus and the hardware side set for this cycle.
    const auto in_aw = std::make_tuple(m.s_axil_awaddr, m.s_axil_awvalid, m.s_axil_wdata,
                                       m.s_axil_wstrb, m.s_axil_wvalid, m.s_axil_bready);
    const auto in_ar = std::make_tuple(m.s_axil_araddr, m.s_axil_arvalid, m.s_axil_rready,
                                       m.s_axil_awprot, m.s_axil_arprot);
    std::vector<uint32_t> hw(kHwWords);
    for (unsigned i = 0; i < kHwWords; ++i) hw[i] = m.hw2reg_i[i];
    auto outputs = [&] {
      std::vector<uint32_t> o;
      o.push_back(m.s_axil_awready);
      o.push_back(m.s_axil_wready);
      o.push_back(m.s_axil_bvalid);
      o.push_back(m.s_axil_bresp);
      o.push_back(m.s_axil_arready);
      o.push_back(m.s_axil_rvalid);
      o.push_back(m.s_axil_rdata);
      o.push_back(m.s_axil_rresp);
      for (unsigned i = 0; i < kR2hWords; ++i) o.push_back(m.reg2hw_o[i]);
      return o;
    };
    tb.dut.eval();
    const auto ref = outputs();
    for (int k = 0; k < 3; ++k) {
      m.s_axil_awaddr = static_cast<uint16_t>(wig() & 0xfff);
      m.s_axil_awvalid = wig() & 1;
      m.s_axil_wdata = static_cast<uint32_t>(wig());
      m.s_axil_wstrb = wig() & 0xf;
      m.s_axil_wvalid = wig() & 1;
      m.s_axil_bready = wig() & 1;
      m.s_axil_araddr = static_cast<uint16_t>(wig() & 0xfff);
      m.s_axil_arvalid = wig() & 1;
      m.s_axil_rready = wig() & 1;
      m.s_axil_awprot = wig() & 7;
      m.s_axil_arprot = wig() & 7;
      for (unsigned i = 0; i < kHwWords; ++i) m.hw2reg_i[i] = static_cast<uint32_t>(wig());
      m.hw2reg_i[kHwWords - 1] &= static_cast<uint32_t>(mask64(regs::kHw2regBits % 32 ? regs::kHw2regBits % 32 : 32));
      tb.dut.eval();
      if (outputs() != ref) {
        ADD_FAILURE() << "an output follows an input combinationally at cycle " << tb.dut.cycle();
        break;
      }
      ++checks;
    }
    std::tie(m.s_axil_awaddr, m.s_axil_awvalid, m.s_axil_wdata, m.s_axil_wstrb, m.s_axil_wvalid,
             m.s_axil_bready) = in_aw;
    std::tie(m.s_axil_araddr, m.s_axil_arvalid, m.s_axil_rready, m.s_axil_awprot,
             m.s_axil_arprot) = in_ar;
    for (unsigned i = 0; i < kHwWords; ++i) m.hw2reg_i[i] = hw[i];
  };
  run_traffic(tb, seed, 300, omu::Gate::percent(70));
  EXPECT_GT(checks, 1000u);
  // The wiggling makes the DUT see (between edges) inputs that break the master protocol;
  // the assertions sample at edges only, where the legal inputs are restored.
  EXPECT_FALSE(tb.dut.error()) << "an assertion fired";
}

// ---------------------------------------------------------------------------------------------
// A master with more than one request outstanding (VerilatedAxiLite keeps one of each): the
// next AW/W (AR) is not accepted while the B (R) of the previous one is stalled
// ---------------------------------------------------------------------------------------------
void quiet_ports(Dut& dut) {
  dut->s_axil_awvalid = 0;
  dut->s_axil_awaddr = 0;
  dut->s_axil_awprot = 0;
  dut->s_axil_wvalid = 0;
  dut->s_axil_wdata = 0;
  dut->s_axil_wstrb = 0;
  dut->s_axil_bready = 0;
  dut->s_axil_arvalid = 0;
  dut->s_axil_araddr = 0;
  dut->s_axil_arprot = 0;
  dut->s_axil_rready = 0;
  for (unsigned i = 0; i < kHwWords; ++i) dut->hw2reg_i[i] = 0;
}

TEST(Regs, SecondWriteWaitsForFreeBSlot) {
  Dut dut;
  quiet_ports(dut);
  dut.reset();
  auto present = [&](uint32_t addr, uint32_t data) {
    dut->s_axil_awvalid = 1;
    dut->s_axil_awaddr = static_cast<uint16_t>(addr);
    dut->s_axil_wvalid = 1;
    dut->s_axil_wdata = data;
    dut->s_axil_wstrb = 0xF;
  };
  // Write 1 (OKAY), then write 2 (SLVERR: ro register) offered at once; bready low.
  present(regs::kOriginX, 0x11111111u);
  int accepted = 0;
  for (int c = 0; c < 10 && !accepted; ++c) {
    dut.eval();
    accepted = dut->s_axil_awready && dut->s_axil_wready;
    dut.tick();
  }
  ASSERT_TRUE(accepted);
  present(regs::kId, 0x22222222u);
  for (int c = 0; c < 20; ++c) {
    dut.eval();
    ASSERT_FALSE(dut->s_axil_awready) << "second write accepted while B waits, cycle " << c;
    ASSERT_FALSE(dut->s_axil_wready);
    if (c > 2) {
      ASSERT_TRUE(dut->s_axil_bvalid);
      ASSERT_EQ(dut->s_axil_bresp, 0) << "B of write 1 changed";
    }
    dut.tick();
  }
  dut->s_axil_bready = 1;  // B of write 1 taken; write 2 goes in, its B is SLVERR
  dut.eval();
  ASSERT_TRUE(dut->s_axil_bvalid);
  dut.tick();
  int b2 = -1;
  for (int c = 0; c < 10 && b2 < 0; ++c) {
    dut.eval();
    if (dut->s_axil_awready) {
      dut.tick();
      dut->s_axil_awvalid = 0;
      dut->s_axil_wvalid = 0;
      continue;
    }
    if (dut->s_axil_bvalid) b2 = dut->s_axil_bresp;
    dut.tick();
  }
  EXPECT_EQ(b2, 2) << "B of write 2 (SLVERR) missing";
  dut->s_axil_bready = 0;
  EXPECT_FALSE(dut.error()) << "an assertion fired";
}

TEST(Regs, SecondReadWaitsForFreeRSlot) {
  Dut dut;
  quiet_ports(dut);
  dut.reset();
  dut->s_axil_arvalid = 1;
  dut->s_axil_araddr = regs::kId;
  int accepted = 0;
  for (int c = 0; c < 10 && !accepted; ++c) {
    dut.eval();
    accepted = dut->s_axil_arready;
    dut.tick();
  }
  ASSERT_TRUE(accepted);
  dut->s_axil_araddr = regs::kVersion;  // second read offered at once, rready low
  for (int c = 0; c < 20; ++c) {
    dut.eval();
    ASSERT_FALSE(dut->s_axil_arready) << "second read accepted while R waits, cycle " << c;
    ASSERT_TRUE(dut->s_axil_rvalid);
    ASSERT_EQ(dut->s_axil_rdata, 0x4F4D5531u) << "R of read 1 changed";
    dut.tick();
  }
  dut->s_axil_rready = 1;
  dut.tick();  // R 1 taken
  uint32_t r2 = 0;
  bool got = false;
  for (int c = 0; c < 10 && !got; ++c) {
    dut.eval();
    if (dut->s_axil_arready) {
      dut.tick();
      dut->s_axil_arvalid = 0;
      continue;
    }
    if (dut->s_axil_rvalid) {
      got = true;
      r2 = dut->s_axil_rdata;
    }
    dut.tick();
  }
  EXPECT_TRUE(got);
  EXPECT_EQ(r2, regs::kVersionReset);
  EXPECT_FALSE(dut.error()) << "an assertion fired";
}

// ---------------------------------------------------------------------------------------------
// The protocol assertions are live: a master that withdraws a stalled request is caught
// ---------------------------------------------------------------------------------------------
TEST(Regs, AssertionFiresWhenMasterWithdrawsRequest) {
  Dut dut;
  quiet_ports(dut);
  dut.reset();
  dut->s_axil_arvalid = 1;  // AR offered, not yet ready (arready comes a cycle later)
  dut->s_axil_araddr = 0;
  dut.tick();
  EXPECT_FALSE(dut.error());
  dut->s_axil_arvalid = 0;  // withdrawn before the handshake: AXI violation
  dut.tick();
  dut.tick();
  EXPECT_TRUE(dut.error()) << "ArHold_M_A did not fire";
}

}  // namespace
