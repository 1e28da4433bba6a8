// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/sim/run.h"

#include <cstdlib>
#include <random>

namespace omu {

std::optional<uint64_t> seed_env() {
  const char* s = std::getenv("OMU_SEED");
  if (!s || !*s) return std::nullopt;
  return std::strtoull(s, nullptr, 0);
}

uint64_t seed_from_env(uint64_t fallback) { return seed_env().value_or(fallback); }

uint64_t fresh_seed() {
  std::random_device rd;
  return rd();
}

int verilator_seed(uint64_t seed) {
  // splitmix64's finaliser: neighbouring run seeds give unrelated Verilator seeds.
  uint64_t z = seed + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<int>(1 + z % 0x7ffffffeull);
}

RunDefaults& run_defaults() {
  static RunDefaults d;
  return d;
}

}  // namespace omu
