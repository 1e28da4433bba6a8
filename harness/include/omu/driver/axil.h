// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// AXI4-Lite bus access for OMU software and testbenches.
//
//   omu::AxiLiteBus           the abstract bus every driver is written against: read32(),
//                             write32() with byte strobes, last_resp(). A memory-mapped
//                             implementation for a real board and the Verilator one below
//                             run the same driver code.
//   omu::VerilatedAxiLite<M>  header-only master that drives the flat s_axil_* ports of any
//                             verilated top M through an omu::Dut<M>& (omu/sim/dut.h). Per-
//                             transaction random master-side stalls from one omu::Dice
//                             (omu/sim/stimulus.h): delay of valid, AW/W order (together, AW
//                             first, W first, random), bready/rready back-pressure (omu::Gate);
//                             a timeout; protocol checks of the slave's responses.
//
// This header does not include Verilator: include "omu/sim/dut.h" before instantiating
// VerilatedAxiLite (the Dut template is only forward-declared here).
//
// Cycle convention of VerilatedAxiLite (one step() = one clock cycle):
//   1. set the s_axil_* inputs for the coming edge (valid payload, or random junk when the
//      valid is low, so a slave that samples without valid is caught),
//   2. call the tick hook, if any (see set_tick_hook),
//   3. eval(), sample the handshakes (valid & ready) and check the responses,
//   4. tick() (the rising edge), then update the transaction state.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>

#include "omu/sim/stimulus.h"

namespace omu {

template <class Model>
class Dut;  // omu/sim/dut.h

// AXI response codes (BRESP / RRESP).
enum class AxiResp : uint8_t { kOkay = 0, kExOkay = 1, kSlvErr = 2, kDecErr = 3 };

inline const char* to_string(AxiResp r) {
  switch (r) {
    case AxiResp::kOkay: return "OKAY";
    case AxiResp::kExOkay: return "EXOKAY";
    case AxiResp::kSlvErr: return "SLVERR";
    case AxiResp::kDecErr: return "DECERR";
  }
  return "?";
}

// A transaction that did not complete within the timeout.
class AxiTimeout : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The bus the OMU driver talks to. Addresses are byte addresses of 32-bit words.
class AxiLiteBus {
 public:
  virtual ~AxiLiteBus() = default;
  // One read; its response is last_resp() afterwards (data is 0 on SLVERR).
  virtual uint32_t read32(uint32_t addr) = 0;
  // One write of the bytes selected by strb (bit i = byte i); response in last_resp().
  virtual void write32(uint32_t addr, uint32_t data, uint8_t strb = 0xF) = 0;
  // Response of the last read32()/write32().
  virtual AxiResp last_resp() const = 0;

  // A 64-bit register pair: low word at addr, high word at addr + 4, low word read first
  // (OMU captures the high word on the low read, so the pair is consistent). *resp, if
  // given, gets the first response that is not OKAY (else OKAY).
  uint64_t read64(uint32_t addr, AxiResp* resp = nullptr) {
    const uint64_t lo = read32(addr);
    const AxiResp r_lo = last_resp();
    const uint64_t hi = read32(addr + 4);
    if (resp) *resp = r_lo != AxiResp::kOkay ? r_lo : last_resp();
    return (hi << 32) | lo;
  }
};

// Master-side timing of VerilatedAxiLite. Delays are drawn per transaction.
struct AxiLiteTiming {
  enum class Order { kTogether, kAwFirst, kWFirst, kRandom };
  Order order = Order::kTogether;  // how AW and W of a write are presented
  unsigned max_valid_delay = 0;    // idle cycles before the first request valid: 0..N
  unsigned max_lead = 4;           // AwFirst/WFirst: the other one follows 1..max_lead later
  Gate b_stall = Gate::never();    // when the master holds bready low
  Gate r_stall = Gate::never();    // when the master holds rready low
  uint64_t timeout_cycles = 100000;  // per transaction, from start to response

  static const char* order_name(Order o) {
    switch (o) {
      case Order::kTogether: return "Together";
      case Order::kAwFirst: return "AwFirst";
      case Order::kWFirst: return "WFirst";
      case Order::kRandom: return "RandomOrder";
    }
    return "?";
  }
};

template <class Model>
class VerilatedAxiLite : public AxiLiteBus {
 public:
  using Hook = std::function<void()>;

  // addr_bits: width of the slave's s_axil_awaddr/araddr ports (addresses must fit).
  explicit VerilatedAxiLite(Dut<Model>& dut, unsigned addr_bits, AxiLiteTiming timing = {},
                            uint64_t seed = 1)
      : dut_(dut), timing_(timing), b_ready_(timing.b_stall), r_ready_(timing.r_stall), dice_(seed),
        addr_mask_(addr_bits >= 32 ? 0xffffffffu : ((1u << addr_bits) - 1)) {
    quiet();
  }

  void set_timing(const AxiLiteTiming& t) {
    timing_ = t;
    b_ready_ = Throttle(t.b_stall);
    r_ready_ = Throttle(t.r_stall);
  }
  const AxiLiteTiming& timing() const { return timing_; }
  void seed(uint64_t s) { dice_.reseed(s); }

  // The tick hook is called once per clock cycle while the bus runs (in read32, write32,
  // step, idle), after the bus has set its inputs for the coming edge and before eval().
  // It lets the caller service other ports of the model cycle by cycle while the bus waits,
  // e.g. drive a ready that a stalled transaction depends on, or check outputs. It may set
  // any input except s_axil_*; it must not call tick() itself.
  void set_tick_hook(Hook h) { hook_ = std::move(h); }

  // -- blocking accesses (AxiLiteBus) --------------------------------------------------------
  uint32_t read32(uint32_t addr) override {
    start_read(addr);
    wait_read();
    last_resp_ = rd_.resp;
    return rd_.data;
  }

  void write32(uint32_t addr, uint32_t data, uint8_t strb = 0xF) override {
    start_write(addr, data, strb);
    wait_write();
    last_resp_ = wr_.resp;
  }

  AxiResp last_resp() const override { return last_resp_; }

  // -- split-phase accesses: one write and one read may be in flight together -----------------
  void start_write(uint32_t addr, uint32_t data, uint8_t strb = 0xF) {
    if (wr_.active) throw std::logic_error("VerilatedAxiLite: a write is already in flight");
    check_addr(addr);
    wr_ = Write{};
    wr_.active = true;
    wr_.addr = addr;
    wr_.data = data;
    wr_.strb = strb & 0xF;
    wr_.start = dut_.cycle();
    const unsigned d0 = draw(timing_.max_valid_delay);
    AxiLiteTiming::Order o = timing_.order;
    if (o == AxiLiteTiming::Order::kRandom) o = static_cast<AxiLiteTiming::Order>(dice_.below(3));
    const unsigned lead = 1 + draw(timing_.max_lead > 0 ? timing_.max_lead - 1 : 0);
    wr_.aw_wait = d0 + (o == AxiLiteTiming::Order::kWFirst ? lead : 0);
    wr_.w_wait = d0 + (o == AxiLiteTiming::Order::kAwFirst ? lead : 0);
  }

  void start_read(uint32_t addr) {
    if (rd_.active) throw std::logic_error("VerilatedAxiLite: a read is already in flight");
    check_addr(addr);
    rd_ = Read{};
    rd_.active = true;
    rd_.addr = addr;
    rd_.start = dut_.cycle();
    rd_.ar_wait = draw(timing_.max_valid_delay);
  }

  bool write_busy() const { return wr_.active; }
  bool read_busy() const { return rd_.active; }

  // Steps until the write / read in flight completes (throws AxiTimeout).
  void wait_write() {
    while (wr_.active) {
      if (dut_.cycle() - wr_.start > timing_.timeout_cycles)
        throw AxiTimeout(msg("write", wr_.addr, wr_.start));
      step();
    }
  }
  void wait_read() {
    while (rd_.active) {
      if (dut_.cycle() - rd_.start > timing_.timeout_cycles)
        throw AxiTimeout(msg("read", rd_.addr, rd_.start));
      step();
    }
  }

  // Results of the last completed split-phase transactions.
  AxiResp write_resp() const { return wr_.resp; }
  AxiResp read_resp() const { return rd_.resp; }
  uint32_t read_data() const { return rd_.data; }
  // Cycle (dut.cycle() after the edge) at which the last B / R handshake happened.
  uint64_t write_done_cycle() const { return wr_.done_cycle; }
  uint64_t read_done_cycle() const { return rd_.done_cycle; }

  // One clock cycle of the bus (see the cycle convention at the top).
  void step() {
    auto& m = dut_.model();
    // 1. Inputs.
    const bool awv = wr_.active && !wr_.aw_done && wr_.aw_wait == 0;
    const bool wv = wr_.active && !wr_.w_done && wr_.w_wait == 0;
    const bool arv = rd_.active && !rd_.ar_done && rd_.ar_wait == 0;
    const bool bready = b_ready_.pass(dice_);
    const bool rready = r_ready_.pass(dice_);
    drive(m.s_axil_awvalid, awv);
    drive(m.s_axil_awaddr, (awv ? wr_.addr : static_cast<uint32_t>(dice_.bits())) & addr_mask_);
    drive(m.s_axil_awprot, 0);
    drive(m.s_axil_wvalid, wv);
    drive(m.s_axil_wdata, wv ? wr_.data : static_cast<uint32_t>(dice_.bits()));
    drive(m.s_axil_wstrb, wv ? wr_.strb : (dice_.bits() & 0xF));
    drive(m.s_axil_bready, bready);
    drive(m.s_axil_arvalid, arv);
    drive(m.s_axil_araddr, (arv ? rd_.addr : static_cast<uint32_t>(dice_.bits())) & addr_mask_);
    drive(m.s_axil_arprot, 0);
    drive(m.s_axil_rready, rready);
    // 2. Other ports.
    if (hook_) hook_();
    // 3. Sample the handshakes before the edge (a model whose outputs are all flops already
    //    shows them: Dut::registered_outputs()).
    if (!dut_.registered_outputs()) dut_.eval();
    const bool aw_fire = awv && m.s_axil_awready;
    const bool w_fire = wv && m.s_axil_wready;
    const bool ar_fire = arv && m.s_axil_arready;
    const bool bvalid = m.s_axil_bvalid;
    const bool rvalid = m.s_axil_rvalid;
    const bool b_fire = bvalid && bready;
    const bool r_fire = rvalid && rready;
    const auto bresp = static_cast<AxiResp>(m.s_axil_bresp & 3);
    const auto rresp = static_cast<AxiResp>(m.s_axil_rresp & 3);
    const uint32_t rdata = m.s_axil_rdata;
    check_responses(bvalid, bresp, rvalid, rresp, rdata);
    b_stall_ = bvalid && !bready;
    r_stall_ = rvalid && !rready;
    b_last_ = bresp;
    r_last_ = rresp;
    r_last_data_ = rdata;
    // 4. The edge, then the transaction state.
    dut_.tick();
    if (wr_.active) {
      if (wr_.aw_wait > 0) --wr_.aw_wait;
      if (wr_.w_wait > 0) --wr_.w_wait;
      if (aw_fire) wr_.aw_done = true;
      if (w_fire) wr_.w_done = true;
      if (b_fire) {
        wr_.active = false;
        wr_.resp = bresp;
        wr_.done_cycle = dut_.cycle();
        ++writes_;
      }
    }
    if (rd_.active) {
      if (rd_.ar_wait > 0) --rd_.ar_wait;
      if (ar_fire) rd_.ar_done = true;
      if (r_fire) {
        rd_.active = false;
        rd_.resp = rresp;
        rd_.data = rdata;
        rd_.done_cycle = dut_.cycle();
        ++reads_;
      }
    }
  }

  // Cycles with no new transaction (a transaction in flight keeps going; the hook runs).
  void idle(unsigned cycles) {
    for (unsigned i = 0; i < cycles; ++i) step();
  }

  // Drive all master outputs inactive (call after a reset of the model, too).
  void quiet() {
    auto& m = dut_.model();
    drive(m.s_axil_awvalid, 0);
    drive(m.s_axil_awaddr, 0);
    drive(m.s_axil_awprot, 0);
    drive(m.s_axil_wvalid, 0);
    drive(m.s_axil_wdata, 0);
    drive(m.s_axil_wstrb, 0);
    drive(m.s_axil_bready, 0);
    drive(m.s_axil_arvalid, 0);
    drive(m.s_axil_araddr, 0);
    drive(m.s_axil_arprot, 0);
    drive(m.s_axil_rready, 0);
    wr_ = Write{};
    rd_ = Read{};
    b_stall_ = r_stall_ = false;
  }

  uint64_t writes() const { return writes_; }
  uint64_t reads() const { return reads_; }
  // Protocol violations seen on the slave's B and R channels (0 for a correct slave).
  uint64_t protocol_errors() const { return protocol_errors_; }
  const std::string& first_protocol_error() const { return first_error_; }

 private:
  struct Write {
    bool active = false, aw_done = false, w_done = false;
    uint32_t addr = 0, data = 0;
    uint8_t strb = 0xF;
    unsigned aw_wait = 0, w_wait = 0;
    uint64_t start = 0, done_cycle = 0;
    AxiResp resp = AxiResp::kOkay;
  };
  struct Read {
    bool active = false, ar_done = false;
    uint32_t addr = 0, data = 0;
    unsigned ar_wait = 0;
    uint64_t start = 0, done_cycle = 0;
    AxiResp resp = AxiResp::kOkay;
  };

  // Sets a model input of whatever width Verilator gave it (CData/SData/IData).
  template <class T>
  static void drive(T& port, uint64_t v) {
    port = static_cast<T>(v);
  }

  unsigned draw(unsigned max) { return max == 0 ? 0 : static_cast<unsigned>(dice_.below(max + 1)); }

  void check_addr(uint32_t addr) const {
    if ((addr & ~addr_mask_) != 0)
      throw std::invalid_argument("VerilatedAxiLite: address " + hex(addr) +
                                  " does not fit the slave's address ports");
  }

  void check_responses(bool bvalid, AxiResp bresp, bool rvalid, AxiResp rresp, uint32_t rdata) {
    // A B needs a write whose AW and W both handshook at earlier edges; an R needs an AR.
    if (bvalid && !(wr_.active && wr_.aw_done && wr_.w_done)) error("BVALID without a write");
    if (rvalid && !(rd_.active && rd_.ar_done)) error("RVALID without a read");
    // A stalled response holds valid and payload.
    if (b_stall_ && (!bvalid || bresp != b_last_)) error("B changed while stalled");
    if (r_stall_ && (!rvalid || rresp != r_last_ || rdata != r_last_data_))
      error("R changed while stalled");
  }

  void error(const char* what) {
    if (protocol_errors_++ == 0)
      first_error_ = std::string(what) + " at cycle " + std::to_string(dut_.cycle());
  }

  static std::string hex(uint32_t v) {
    char b[16];
    std::snprintf(b, sizeof b, "0x%x", v);
    return b;
  }

  std::string msg(const char* what, uint32_t addr, uint64_t start) const {
    return std::string("VerilatedAxiLite: ") + what + " of " + hex(addr) + " started at cycle " +
           std::to_string(start) + " did not complete within " +
           std::to_string(timing_.timeout_cycles) + " cycles";
  }

  Dut<Model>& dut_;
  AxiLiteTiming timing_;
  Throttle b_ready_, r_ready_;
  Dice dice_;
  uint32_t addr_mask_;
  Hook hook_;
  Write wr_;
  Read rd_;
  AxiResp last_resp_ = AxiResp::kOkay;
  bool b_stall_ = false, r_stall_ = false;
  AxiResp b_last_ = AxiResp::kOkay, r_last_ = AxiResp::kOkay;
  uint32_t r_last_data_ = 0;
  uint64_t writes_ = 0, reads_ = 0, protocol_errors_ = 0;
  std::string first_error_;
};

}  // namespace omu
