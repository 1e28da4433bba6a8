// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Random stimulus of the testbenches and the bus models, in three pieces:
//
//   omu::Dice      every random decision of one component (a driver, a bus master, one side of
//                  a handshake) from one seeded RNG: raw bits for data, a bounded draw, a chance.
//   omu::Gate      when one side of a valid/ready handshake holds off for a cycle (a source
//                  idles: valid low; a sink stalls: ready low): never, at random with a
//                  probability, in bursts, or in a fixed period. A shape, printable.
//   omu::Pattern   a named pair of gates, source idles x sink stalls: the parameter of the
//                  handshake TEST_Ps (presets in omu::patterns). omu::Throttle applies one gate
//                  cycle by cycle.
//
// A decision draws from the RNG only when its answer is not certain (a probability strictly
// between 0 and 1), so a pattern that never stalls leaves the rest of the stimulus alone.
// No GoogleTest and no Verilator here: VerilatedAxiLite (omu/driver/axil.h) uses Dice too.
#pragma once

#include <cstdint>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace omu {

class Dice {
 public:
  explicit Dice(uint64_t seed = 1) : rng_(seed) {}

  void reseed(uint64_t seed) { rng_.seed(seed); }

  // 64 random bits (data words, junk on ports whose valid is low).
  uint64_t bits() { return rng_(); }
  // 0 .. n-1 (bits() % n); n > 0.
  uint64_t below(uint64_t n) { return rng_() % n; }
  // True with probability num/den: bits() % den < num. Draws only when 0 < num < den.
  bool chance(uint64_t num, uint64_t den) {
    if (num == 0) return false;
    if (num >= den) return true;
    return rng_() % den < num;
  }
  // True in `pct` percent of the calls (chance(pct, 100)).
  bool percent(unsigned pct) { return chance(pct, 100); }

  // The engine, for <random> distributions over the same stream.
  std::mt19937_64& engine() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

struct Gate {
  enum class Kind : uint8_t {
    kNever,     // never holds off
    kRandom,    // holds off with probability a/b in every cycle
    kBursts,    // alternating runs of 1..a cycles (the length drawn per run), free first
    kPeriodic,  // holds off in the first a cycles of every b (counting calls from 1)
  };
  Kind kind = Kind::kNever;
  uint32_t a = 0, b = 0;

  static constexpr Gate never() { return Gate{}; }
  static constexpr Gate percent(uint32_t pct) { return pct ? Gate{Kind::kRandom, pct, 100} : Gate{}; }
  // num/den, drawn as Dice::chance(num, den): chance(1, 2) tests one bit, percent(50) does not.
  static constexpr Gate chance(uint32_t num, uint32_t den) { return num ? Gate{Kind::kRandom, num, den} : Gate{}; }
  static constexpr Gate bursts(uint32_t max_run) { return Gate{Kind::kBursts, max_run, 0}; }
  static constexpr Gate periodic(uint32_t hold, uint32_t period) { return Gate{Kind::kPeriodic, hold, period}; }

  // The probability of holding off in percent for kRandom, 0 for kNever (the other kinds
  // have no single figure: -1).
  int pct() const {
    if (kind == Kind::kNever) return 0;
    if (kind == Kind::kRandom) return static_cast<int>(uint64_t{a} * 100 / b);
    return -1;
  }
};

// "never", "40%", "1/2", "bursts of 1..8", "20 of every 60".
inline std::string to_string(const Gate& g) {
  switch (g.kind) {
    case Gate::Kind::kNever: return "never";
    case Gate::Kind::kRandom:
      return g.b == 100 ? std::to_string(g.a) + "%" : std::to_string(g.a) + "/" + std::to_string(g.b);
    case Gate::Kind::kBursts: return "bursts of 1.." + std::to_string(g.a);
    case Gate::Kind::kPeriodic: return std::to_string(g.a) + " of every " + std::to_string(g.b);
  }
  return "?";
}

// One side of a handshake under a gate: hold() once per cycle says whether it holds off.
class Throttle {
 public:
  explicit Throttle(Gate g = {}) : gate_(g) {}

  // True: hold off in the coming cycle (source: no new valid; sink: ready low). Draws from
  // `dice` for the random kinds only.
  bool hold(Dice& dice) {
    ++calls_;
    switch (gate_.kind) {
      case Gate::Kind::kNever: return false;
      case Gate::Kind::kRandom: return dice.chance(gate_.a, gate_.b);
      case Gate::Kind::kBursts:
        if (run_ == 0) {
          free_ = !free_;
          run_ = 1 + static_cast<uint32_t>(dice.below(gate_.a));
        }
        --run_;
        return !free_;
      case Gate::Kind::kPeriodic: return calls_ % gate_.b < gate_.a;
    }
    return false;
  }

  // The same gate drawn from the other side: true when the side takes part in the coming
  // cycle (a sink is ready, a source offers). For the random kind this draws the pass event,
  // chance(b - a, b), where hold() draws the hold-off event, chance(a, b): both give the
  // gate's probability, from different bits. Bus masters that think in ready percentages
  // (VerilatedAxiLite's bready/rready) use pass(); the other kinds are !hold().
  bool pass(Dice& dice) {
    if (gate_.kind != Gate::Kind::kRandom) return !hold(dice);
    ++calls_;
    return dice.chance(gate_.b - gate_.a, gate_.b);
  }

  const Gate& gate() const { return gate_; }

 private:
  Gate gate_;
  uint64_t calls_ = 0;
  uint32_t run_ = 0;
  bool free_ = false;
};

struct Pattern {
  std::string name;  // the TEST_P name
  Gate src;          // source idles (valid held low before a transfer)
  Gate sink;         // sink stalls (ready held low)
};

// Prints the name (GoogleTest's GetParam() text); describe() gives the shapes.
inline std::ostream& operator<<(std::ostream& os, const Pattern& p) { return os << p.name; }
inline std::string describe(const Pattern& p) {
  return p.name + " (source idles " + to_string(p.src) + ", sink stalls " + to_string(p.sink) + ")";
}

namespace patterns {

inline Pattern none() { return {"NoStall", Gate::never(), Gate::never()}; }
inline Pattern source_idle(uint32_t pct) { return {"SourceIdle", Gate::percent(pct), Gate::never()}; }
inline Pattern sink_stall(uint32_t pct) { return {"SinkStall", Gate::never(), Gate::percent(pct)}; }
inline Pattern both_random(uint32_t src_pct, uint32_t sink_pct) {
  return {"BothRandom", Gate::percent(src_pct), Gate::percent(sink_pct)};
}
inline Pattern bursts(uint32_t max_run) { return {"Bursts", Gate::bursts(max_run), Gate::bursts(max_run)}; }

// Every source percentage x every sink percentage, named "src<a>_sink<b>", sources outer.
inline std::vector<Pattern> random_grid(const std::vector<uint32_t>& pcts) {
  std::vector<Pattern> v;
  for (uint32_t s : pcts)
    for (uint32_t k : pcts)
      v.push_back({"src" + std::to_string(s) + "_sink" + std::to_string(k), Gate::percent(s), Gate::percent(k)});
  return v;
}

}  // namespace patterns
}  // namespace omu
