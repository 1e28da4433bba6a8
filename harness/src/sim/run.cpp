// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/sim/run.h"

#include <cstdlib>

namespace omu {

uint64_t seed_from_env(uint64_t fallback) {
  if (const char* s = std::getenv("OMU_SEED")) return std::strtoull(s, nullptr, 0);
  return fallback;
}

RunDefaults& run_defaults() {
  static RunDefaults d;
  return d;
}

}  // namespace omu
