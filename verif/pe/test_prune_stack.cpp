// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_prune_stack (Depth 16, Width 12) against a std::vector golden model: random
// push / pop / push+pop / idle sequences, every short operation sequence from several fill
// levels, back-to-back pops, fill and drain, clear, and the overflow/underflow assertions.
//
// Timing checked every cycle: top_o is the top of the golden stack whenever !empty_o, and
// right after the edge of a pop it already shows the next element.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "Vomu_prune_stack.h"
#include "omu/sim/dut.h"
#include "tb.h"

#if !defined(OMU_PARAM_DEPTH) || !defined(OMU_PARAM_WIDTH)
#error "OMU_PARAM_DEPTH and OMU_PARAM_WIDTH come from omu_add_tb(... PARAMS Depth=.. Width=..)"
#endif

namespace {

constexpr unsigned kDepth = OMU_PARAM_DEPTH;
constexpr uint32_t kMask = (1u << OMU_PARAM_WIDTH) - 1;
using Dut = omu::Dut<Vomu_prune_stack>;

enum class Op { kIdle, kPush, kPop, kPushPop };

bool legal(Op op, size_t n) {
  switch (op) {
    case Op::kIdle: return true;
    case Op::kPush: return n < kDepth;
    case Op::kPop: return n > 0;
    case Op::kPushPop: return n > 0;
  }
  return false;
}

class StackBench {
 public:
  StackBench() {
    quiet();
    dut.reset();
  }

  void quiet() {
    dut->clear_i = 0;
    dut->push_i = 0;
    dut->pop_i = 0;
    dut->push_data_i = 0;
  }

  // Compare every output with the golden stack (after eval()).
  void check() {
    ASSERT_EQ(dut->count_o, gold.size()) << "cycle " << dut.cycle();
    ASSERT_EQ(dut->empty_o, gold.empty()) << "cycle " << dut.cycle();
    ASSERT_EQ(dut->full_o, gold.size() == kDepth) << "cycle " << dut.cycle();
    if (!gold.empty()) ASSERT_EQ(dut->top_o, gold.back()) << "top, cycle " << dut.cycle();
  }

  // One legal operation in one cycle; the golden model follows.
  void step(Op op, uint32_t data) {
    ASSERT_TRUE(legal(op, gold.size()));
    dut->clear_i = 0;
    dut->push_i = op == Op::kPush || op == Op::kPushPop;
    dut->pop_i = op == Op::kPop || op == Op::kPushPop;
    dut->push_data_i = data & kMask;
    dut.eval();
    check();
    if (testing::Test::HasFatalFailure()) return;
    dut.tick();
    if (dut->pop_i) gold.pop_back();
    if (dut->push_i) gold.push_back(data & kMask);
    quiet();
    dut.eval();
    check();
  }

  // Pop everything that is left, comparing each top (stops at the first mismatch).
  void drain() {
    while (!gold.empty() && !testing::Test::HasFatalFailure()) step(Op::kPop, 0);
  }

  // Synchronous clear, optionally with push/pop in the same cycle (ignored).
  void clear(bool push = false, bool pop = false) {
    dut->clear_i = 1;
    dut->push_i = push;
    dut->pop_i = pop;
    dut->push_data_i = 0xabc & kMask;
    dut.tick();
    gold.clear();
    quiet();
    dut.eval();
    check();
  }

  Dut dut;
  std::vector<uint32_t> gold;
};

// ----------------------------------------------------------------------------------------------
// Random sequences
// ----------------------------------------------------------------------------------------------
TEST(Stack, RandomAgainstVector) {
  const uint64_t seed = omu::tb::seed(0x57ac0001);
  std::mt19937_64 rng(seed);
  StackBench b;
  unsigned full_hits = 0, empty_hits = 0, pop_pop = 0, pop_push = 0, pushpop = 0, clears = 0;
  Op prev = Op::kIdle;
  int push_bias = 50;  // percent of push among push/pop, changed in phases
  for (int cyc = 0; cyc < 200000; ++cyc) {
    if (cyc % 150 == 0) {
      const int biases[] = {15, 50, 85};
      push_bias = biases[rng() % 3];
    }
    Op op;
    const unsigned r = rng() % 100;
    if (r < 12) {
      op = Op::kIdle;
    } else if (r < 27) {
      op = Op::kPushPop;
    } else {
      op = static_cast<int>(rng() % 100) < push_bias ? Op::kPush : Op::kPop;
    }
    if (!legal(op, b.gold.size())) op = b.gold.empty() ? Op::kPush : Op::kPop;
    if (rng() % 2000 == 0) {
      b.clear(rng() & 1, rng() & 1);
      ++clears;
      prev = Op::kIdle;
      ASSERT_FALSE(HasFatalFailure()) << "seed " << seed;
      continue;
    }
    b.step(op, static_cast<uint32_t>(rng()));
    ASSERT_FALSE(HasFatalFailure()) << "seed " << seed;
    if (op == Op::kPop && prev == Op::kPop) ++pop_pop;
    if (op == Op::kPush && prev == Op::kPop) ++pop_push;
    if (op == Op::kPushPop) ++pushpop;
    if (b.gold.size() == kDepth) ++full_hits;
    if (b.gold.empty()) ++empty_hits;
    prev = op;
  }
  std::printf("[stack] full %u, empty %u, pop-pop %u, pop-push %u, push+pop %u, clears %u\n",
              full_hits, empty_hits, pop_pop, pop_push, pushpop, clears);
  EXPECT_GT(full_hits, 10u);
  EXPECT_GT(empty_hits, 10u);
  EXPECT_GT(pop_pop, 100u);
  EXPECT_GT(pop_push, 100u);
  EXPECT_GT(pushpop, 100u);
  EXPECT_FALSE(b.dut.error()) << "an assertion fired";
}

// Every sequence of 5 operations from fill levels 0, 1, 2, Depth-1 and Depth (illegal
// operations become idle), reusing one model with clear_i in between.
TEST(Stack, AllShortSequences) {
  StackBench b;
  const Op ops[] = {Op::kIdle, Op::kPush, Op::kPop, Op::kPushPop};
  const unsigned levels[] = {0, 1, 2, kDepth - 1, kDepth};
  uint32_t v = 1;
  for (unsigned level : levels) {
    for (unsigned code = 0; code < 4 * 4 * 4 * 4 * 4; ++code) {
      b.clear();
      for (unsigned i = 0; i < level && !HasFatalFailure(); ++i) b.step(Op::kPush, v++);
      // A pop first makes the next top come from the SRAM read data in the sequence.
      unsigned c = code;
      for (int k = 0; k < 5; ++k, c /= 4) {
        Op op = ops[c % 4];
        if (!legal(op, b.gold.size())) op = Op::kIdle;
        b.step(op, v++);
        ASSERT_FALSE(HasFatalFailure()) << "level " << level << " code " << code << " op " << k;
      }
      // Drain and compare everything that is left.
      b.drain();
      ASSERT_FALSE(HasFatalFailure()) << "level " << level << " code " << code << " drain";
    }
  }
  EXPECT_FALSE(b.dut.error()) << "an assertion fired";
}

// ----------------------------------------------------------------------------------------------
// Directed tests
// ----------------------------------------------------------------------------------------------
TEST(Stack, FillToFullThenBackToBackPops) {
  StackBench b;
  for (unsigned i = 0; i < kDepth; ++i) b.step(Op::kPush, 0x100 + i);
  EXPECT_TRUE(b.dut->full_o);
  EXPECT_EQ(b.dut->count_o, kDepth);
  for (unsigned i = 0; i < kDepth; ++i) {  // one pop per cycle, top checked each cycle
    b.dut->pop_i = 1;
    b.dut.eval();
    ASSERT_EQ(b.dut->top_o, (0x100 + kDepth - 1 - i) & kMask) << "pop " << i;
    b.dut.tick();
    b.gold.pop_back();
  }
  b.quiet();
  b.dut.eval();
  EXPECT_TRUE(b.dut->empty_o);
  EXPECT_EQ(b.dut->count_o, 0u);
  EXPECT_FALSE(b.dut.error());
}

TEST(Stack, PushPopWhenFullKeepsCount) {
  StackBench b;
  for (unsigned i = 0; i < kDepth; ++i) b.step(Op::kPush, 0x200 + i);
  b.step(Op::kPushPop, 0x7ee);
  EXPECT_EQ(b.dut->count_o, kDepth);
  EXPECT_EQ(b.dut->top_o, 0x7ee & kMask);
  b.step(Op::kPop, 0);
  EXPECT_EQ(b.dut->top_o, (0x200 + kDepth - 2) & kMask);
  EXPECT_FALSE(b.dut.error());
}

TEST(Stack, ClearEmptiesAndLeavesNoStaleData) {
  StackBench b;
  for (unsigned i = 0; i < 10; ++i) b.step(Op::kPush, 0x300 + i);
  b.step(Op::kPop, 0);   // the top now comes from the SRAM read data
  b.clear(true, true);   // clear wins over a same-cycle push+pop
  EXPECT_TRUE(b.dut->empty_o);
  EXPECT_EQ(b.dut->count_o, 0u);
  for (unsigned i = 0; i < 5; ++i) b.step(Op::kPush, 0x400 + i);
  b.drain();  // only the new values come back
  b.step(Op::kPush, 0x555);
  b.clear();
  EXPECT_TRUE(b.dut->empty_o);
  EXPECT_FALSE(b.dut.error());
}

// ----------------------------------------------------------------------------------------------
// Usage errors: the assertion fires and the state is unchanged
// ----------------------------------------------------------------------------------------------
TEST(StackErrors, PopOnEmptyFiresAndIsIgnored) {
  StackBench b;
  b.dut->pop_i = 1;
  b.dut.tick();
  b.quiet();
  b.dut.eval();
  EXPECT_TRUE(b.dut.error()) << "NoUnderflow_A did not fire";
  EXPECT_TRUE(b.dut->empty_o);
  EXPECT_EQ(b.dut->count_o, 0u);
  b.step(Op::kPush, 0x0a1);  // still works
  EXPECT_EQ(b.dut->top_o, 0x0a1u);
  EXPECT_EQ(b.dut->count_o, 1u);
}

TEST(StackErrors, PushPopOnEmptyFiresAndIsIgnored) {
  StackBench b;
  b.dut->push_i = 1;
  b.dut->pop_i = 1;
  b.dut->push_data_i = 0x0b2;
  b.dut.tick();
  b.quiet();
  b.dut.eval();
  EXPECT_TRUE(b.dut.error()) << "NoUnderflow_A did not fire";
  EXPECT_TRUE(b.dut->empty_o);
  EXPECT_EQ(b.dut->count_o, 0u);
}

TEST(StackErrors, PopAfterDrainFiresAndIsIgnored) {
  StackBench b;
  b.step(Op::kPush, 0x011);
  b.step(Op::kPush, 0x022);
  b.step(Op::kPop, 0);
  b.step(Op::kPop, 0);
  ASSERT_FALSE(b.dut.error());
  b.dut->pop_i = 1;
  b.dut.tick();
  b.quiet();
  b.dut.eval();
  EXPECT_TRUE(b.dut.error()) << "NoUnderflow_A did not fire";
  EXPECT_TRUE(b.dut->empty_o);
  EXPECT_EQ(b.dut->count_o, 0u);
}

TEST(StackErrors, PushOnFullFiresAndIsIgnored) {
  StackBench b;
  for (unsigned i = 0; i < kDepth; ++i) b.step(Op::kPush, 0x600 + i);
  b.step(Op::kPop, 0);            // top from the SRAM read data ...
  b.step(Op::kPush, 0x6ff);       // ... then full again with the top only in the register
  ASSERT_TRUE(b.dut->full_o);
  ASSERT_FALSE(b.dut.error());
  b.dut->push_i = 1;
  b.dut->push_data_i = 0x123;
  b.dut.tick();
  b.quiet();
  b.dut.eval();
  EXPECT_TRUE(b.dut.error()) << "NoOverflow_A did not fire";
  EXPECT_TRUE(b.dut->full_o);
  EXPECT_EQ(b.dut->count_o, kDepth);
  EXPECT_EQ(b.dut->top_o, 0x6ffu);
  // Nothing was corrupted: the whole content drains in order.
  b.drain();
  EXPECT_TRUE(b.dut->empty_o);
}

}  // namespace
