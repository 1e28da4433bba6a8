// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_fifo: scoreboard tests under a matrix of source-idle x sink-back-pressure patterns,
// plus flush, fall-through latency and the absence of combinational paths between the two
// sides. Built twice: Depth 3 / Width 16 (test_fifo) and Depth 1 / Width 8 (test_fifo_d1).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <deque>
#include <ostream>
#include <string>
#include <tuple>

#include "Vomu_fifo.h"
#include "omu/sim/dut.h"
#include "tb.h"

#if !defined(OMU_PARAM_DEPTH) || !defined(OMU_PARAM_WIDTH)
#error "OMU_PARAM_DEPTH and OMU_PARAM_WIDTH come from omu_add_tb(... PARAMS Depth=.. Width=..)"
#endif

// Suite names carry the depth: test_fifo and test_fifo_d1 are both under ctest, and
// discovered test names must be unique there (FifoD3.*, FifoD1.*, MatrixD3/..., ...).
#define OMU_CAT2(a, b) a##b
#define OMU_CAT(a, b) OMU_CAT2(a, b)
#define FIFO_SUITE OMU_CAT(FifoD, OMU_PARAM_DEPTH)
#define FIFO_PATTERNS OMU_CAT(FifoPatternsD, OMU_PARAM_DEPTH)
#define FIFO_MATRIX OMU_CAT(MatrixD, OMU_PARAM_DEPTH)

namespace {

constexpr unsigned kDepth = OMU_PARAM_DEPTH;
constexpr uint32_t kMask = (OMU_PARAM_WIDTH >= 32) ? 0xffffffffu : ((1u << OMU_PARAM_WIDTH) - 1);
using Dut = omu::Dut<Vomu_fifo>;

// The activity of one side, crossed in the matrix: when the source holds back a new word,
// when the sink holds out_ready_i low (each side draws from its own Dice).
struct Side {
  unsigned id;  // in the seed of the matrix test
  const char* name;
  omu::Gate gate;
};

const Side kSides[] = {
    {0, "Always", omu::Gate::never()},
    {1, "Random50", omu::Gate::chance(1, 2)},
    {2, "Bursts", omu::Gate::bursts(8)},                // runs of 1..8 cycles, active and idle in turn
    {3, "StallThenFree", omu::Gate::periodic(20, 60)},  // 20 cycles stalled (longer than the FIFO), 40 free
};

// Readable GetParam() in gtest's output.
void PrintTo(const Side& s, std::ostream* os) { *os << s.name; }

// Checks every status output against the reference queue (call after eval()).
void check_status(Dut& dut, const std::deque<uint32_t>& q) {
  ASSERT_EQ(dut->count_o, q.size()) << "cycle " << dut.cycle();
  ASSERT_EQ(dut->full_o, q.size() == kDepth) << "cycle " << dut.cycle();
  ASSERT_EQ(dut->empty_o, q.empty()) << "cycle " << dut.cycle();
  ASSERT_EQ(dut->in_ready_o, !dut->full_o) << "cycle " << dut.cycle();
  ASSERT_EQ(dut->out_valid_o, !dut->empty_o) << "cycle " << dut.cycle();
  if (!q.empty()) ASSERT_EQ(dut->out_data_o, q.front()) << "cycle " << dut.cycle();
}

void quiet_inputs(Dut& dut) {
  dut->clr_i = 0;
  dut->in_valid_i = 0;
  dut->in_data_i = 0;
  dut->out_ready_i = 0;
}

// One stream of `n` words from a source to a sink; clr_one_in > 0 flushes in one cycle of
// that many, at random.
struct StreamResult {
  unsigned sent = 0, received = 0, dropped = 0;
  uint64_t cycles = 0;
};

void run_stream(Dut& dut, const Side& src_side, const Side& snk_side, uint64_t seed, unsigned n,
                unsigned clr_one_in, StreamResult* res) {
  omu::Dice data_dice(seed ^ 0xd1b54a32d192ed03ULL), src_dice(seed + 1), snk_dice(seed + 2);
  omu::Throttle src(src_side.gate), snk(snk_side.gate);
  std::deque<uint32_t> q;
  bool valid = false;
  uint32_t data = 0;
  const uint64_t start = dut.cycle();
  const uint64_t limit = uint64_t{n} * 64 + 1000;

  while (res->received + res->dropped < n) {
    ASSERT_LT(dut.cycle() - start, limit) << "stream stalled";
    const bool offer = !src.hold(src_dice);
    if (!valid && offer && res->sent < n) {
      valid = true;
      data = static_cast<uint32_t>(data_dice.bits()) & kMask;
    }
    const bool clr = clr_one_in != 0 && data_dice.chance(1, clr_one_in);
    dut->clr_i = clr;
    dut->in_valid_i = valid;
    dut->in_data_i = valid ? data : (static_cast<uint32_t>(data_dice.bits()) & kMask);
    dut->out_ready_i = !snk.hold(snk_dice);
    dut.eval();
    check_status(dut, q);
    if (testing::Test::HasFatalFailure()) return;

    const bool fire_in = valid && dut->in_ready_o;
    const bool fire_out = dut->out_valid_o && dut->out_ready_i;
    dut.tick();

    if (clr) {
      // A flush has priority: the stored words and this cycle's transfers are dropped.
      res->dropped += static_cast<unsigned>(q.size()) + (fire_in ? 1 : 0);
      q.clear();
    } else {
      if (fire_out) {
        q.pop_front();
        ++res->received;
      }
      if (fire_in) q.push_back(data);
    }
    if (fire_in) {
      valid = false;
      ++res->sent;
    }
  }
  res->cycles = dut.cycle() - start;
  dut.eval();
  check_status(dut, q);
}

// ----------------------------------------------------------------------------------------------
// Source-idle x sink-back-pressure matrix
// ----------------------------------------------------------------------------------------------
class FIFO_PATTERNS : public testing::TestWithParam<std::tuple<Side, Side>> {};

TEST_P(FIFO_PATTERNS, Scoreboard) {
  const auto [src, snk] = GetParam();
  const uint64_t seed = omu::tb::seed(0xf1f0 + 16 * uint64_t{src.id} + uint64_t{snk.id});
  Dut dut;
  quiet_inputs(dut);
  dut.reset();
  constexpr unsigned kWords = 20000;
  StreamResult res;
  run_stream(dut, src, snk, seed, kWords, 0, &res);
  if (HasFatalFailure()) return;
  // Ordering and data were checked on every pop; here: no loss, no duplication.
  EXPECT_EQ(res.sent, kWords);
  EXPECT_EQ(res.received, kWords);
  EXPECT_EQ(res.dropped, 0u);
  EXPECT_TRUE(dut->empty_o);
  if (src.gate.kind == omu::Gate::Kind::kNever && snk.gate.kind == omu::Gate::Kind::kNever) {
    // Full rate: one word per cycle for Depth >= 2; Depth 1 alternates (in_ready = !full).
    const uint64_t per_word = kDepth >= 2 ? 1 : 2;
    EXPECT_LE(res.cycles, per_word * kWords + 4);
  }
  EXPECT_FALSE(dut.error()) << "an assertion fired";
}

INSTANTIATE_TEST_SUITE_P(
    FIFO_MATRIX, FIFO_PATTERNS, testing::Combine(testing::ValuesIn(kSides), testing::ValuesIn(kSides)),
    [](const testing::TestParamInfo<FIFO_PATTERNS::ParamType>& info) {
      return std::string("Src") + std::get<0>(info.param).name + "_Sink" + std::get<1>(info.param).name;
    });

// ----------------------------------------------------------------------------------------------
// Directed tests
// ----------------------------------------------------------------------------------------------
TEST(FIFO_SUITE, FallThroughLatencyOne) {
  Dut dut;
  quiet_inputs(dut);
  dut.reset();
  dut.eval();
  ASSERT_TRUE(dut->empty_o);
  ASSERT_FALSE(dut->out_valid_o);
  ASSERT_TRUE(dut->in_ready_o);
  dut->in_valid_i = 1;
  dut->in_data_i = 0x5a & kMask;
  dut.tick();
  dut->in_valid_i = 0;
  dut.eval();
  EXPECT_TRUE(dut->out_valid_o);  // written at this edge, visible right after it
  EXPECT_EQ(dut->out_data_o, 0x5a & kMask);
  EXPECT_EQ(dut->count_o, 1u);
  EXPECT_FALSE(dut.error());
}

TEST(FIFO_SUITE, FillToFullThenDrain) {
  Dut dut;
  quiet_inputs(dut);
  dut.reset();
  for (unsigned i = 0; i < kDepth; ++i) {
    dut->in_valid_i = 1;
    dut->in_data_i = (0x100 + i) & kMask;
    dut.eval();
    ASSERT_TRUE(dut->in_ready_o) << i;
    dut.tick();
  }
  dut.eval();
  EXPECT_TRUE(dut->full_o);
  EXPECT_FALSE(dut->in_ready_o);
  EXPECT_EQ(dut->count_o, kDepth);
  // Full, write offered and a read in the same cycle: only the read happens (in_ready = !full).
  dut->in_data_i = 0x77 & kMask;
  dut->out_ready_i = 1;
  dut.eval();
  EXPECT_FALSE(dut->in_ready_o);
  EXPECT_EQ(dut->out_data_o, 0x100 & kMask);
  dut.tick();
  dut->out_ready_i = 0;
  dut.eval();
  EXPECT_EQ(dut->count_o, kDepth - 1);
  EXPECT_TRUE(dut->in_ready_o);
  dut.tick();  // the held write goes in now
  dut->in_valid_i = 0;
  dut.eval();
  EXPECT_TRUE(dut->full_o);
  for (unsigned i = 1; i < kDepth; ++i) {
    dut->out_ready_i = 1;
    dut.eval();
    ASSERT_EQ(dut->out_data_o, (0x100 + i) & kMask);
    dut.tick();
  }
  dut->out_ready_i = 1;
  dut.eval();
  ASSERT_EQ(dut->out_data_o, 0x77 & kMask);
  dut.tick();
  dut->out_ready_i = 0;
  dut.eval();
  EXPECT_TRUE(dut->empty_o);
  EXPECT_EQ(dut->count_o, 0u);
  EXPECT_FALSE(dut.error());
}

// in_ready_o and out_valid_o depend on the FIFO state only.
TEST(FIFO_SUITE, NoCombinationalPathBetweenSides) {
  const uint64_t seed = omu::tb::seed(0xc0b1);
  omu::Dice dice(seed);
  Dut dut;
  quiet_inputs(dut);
  dut.reset();
  bool pending = false;  // source word offered and not yet taken (held while stalled)
  uint32_t data = 0;
  for (int cyc = 0; cyc < 500; ++cyc) {
    if (!pending && (dice.bits() & 1)) {
      pending = true;
      data = static_cast<uint32_t>(dice.bits()) & kMask;
    }
    const bool ready = dice.bits() & 1;
    dut->in_valid_i = pending;
    dut->in_data_i = data;
    dut->out_ready_i = ready;
    dut.eval();
    const bool in_ready = dut->in_ready_o, out_valid = dut->out_valid_o;
    for (int k = 0; k < 4; ++k) {  // wiggle the handshake inputs between edges
      dut->out_ready_i = k & 1;
      dut->in_valid_i = (k >> 1) & 1;
      dut.eval();
      ASSERT_EQ(dut->in_ready_o, in_ready) << "in_ready_o follows an input, cycle " << cyc;
      ASSERT_EQ(dut->out_valid_o, out_valid) << "out_valid_o follows an input, cycle " << cyc;
    }
    dut->in_valid_i = pending;  // restore the legal values for the edge
    dut->out_ready_i = ready;
    dut.eval();
    const bool fire_in = pending && dut->in_ready_o;
    dut.tick();
    if (fire_in) pending = false;
  }
  EXPECT_FALSE(dut.error());
}

TEST(FIFO_SUITE, FlushEmptiesAndDropsSameCycleTransfers) {
  Dut dut;
  quiet_inputs(dut);
  dut.reset();
  const unsigned fill = kDepth >= 2 ? 2 : 1;
  for (unsigned i = 0; i < fill; ++i) {
    dut->in_valid_i = 1;
    dut->in_data_i = (0x40 + i) & kMask;
    dut.tick();
  }
  dut.eval();
  ASSERT_EQ(dut->count_o, fill);
  // Flush with a read and (if not full) a write handshaking in the same cycle.
  dut->clr_i = 1;
  dut->in_valid_i = 1;
  dut->in_data_i = 0x99 & kMask;
  dut->out_ready_i = 1;
  dut.tick();
  quiet_inputs(dut);
  dut.eval();
  EXPECT_TRUE(dut->empty_o);
  EXPECT_FALSE(dut->out_valid_o);
  EXPECT_EQ(dut->count_o, 0u);
  // Works normally afterwards, from fresh pointers.
  dut->in_valid_i = 1;
  dut->in_data_i = 0x33 & kMask;
  dut.tick();
  dut->in_valid_i = 0;
  dut.eval();
  EXPECT_EQ(dut->count_o, 1u);
  EXPECT_EQ(dut->out_data_o, 0x33 & kMask);
  EXPECT_FALSE(dut.error());
}

TEST(FIFO_SUITE, RandomFlushScoreboard) {
  const uint64_t seed = omu::tb::seed(0xf1a5);
  Dut dut;
  quiet_inputs(dut);
  dut.reset();
  constexpr unsigned kWords = 20000;
  StreamResult res;
  run_stream(dut, kSides[1], kSides[2], seed, kWords, 40, &res);
  if (HasFatalFailure()) return;
  EXPECT_EQ(res.sent, kWords);
  EXPECT_EQ(res.received + res.dropped, kWords);
  EXPECT_GT(res.dropped, 0u) << "no flush hit a non-empty FIFO";
  EXPECT_FALSE(dut.error()) << "an assertion fired";
}

// The protocol check on the write side fires when a stalled source drops its word.
TEST(FIFO_SUITE, AssertionFiresWhenStalledSourceWithdraws) {
  Dut dut;
  quiet_inputs(dut);
  dut.reset();
  for (unsigned i = 0; i < kDepth; ++i) {
    dut->in_valid_i = 1;
    dut->in_data_i = i & kMask;
    dut.tick();
  }
  dut->in_valid_i = 1;  // offered while full: must be held
  dut->in_data_i = 0x12 & kMask;
  dut.tick();
  EXPECT_FALSE(dut.error());
  dut->in_valid_i = 0;  // withdrawn: protocol violation
  dut.tick();
  dut.tick();
  EXPECT_TRUE(dut.error()) << "InHold_A did not fire";
}

}  // namespace
