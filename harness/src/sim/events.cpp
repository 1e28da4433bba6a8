// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/sim/events.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace omu::events {
namespace {
struct State {
  bool print = [] {
    const char* v = std::getenv("OMU_EVENTS");
    return v && *v && std::string(v) != "0";
  }();
  bool record = true;
  std::vector<Event> log;
  const uint64_t* cycle = nullptr;
};
State& state() {
  static State s;
  return s;
}
}  // namespace

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::kPrune: return "PRUNE";
    case Kind::kExpand: return "EXPAND";
    case Kind::kCreate: return "CREATE";
    case Kind::kRefuse: return "REFUSE";
  }
  return "?";
}

std::string to_string(const Event& e) {
  char buf[160];
  const char* what = e.kind == Kind::kRefuse ? "rows_needed" : e.kind == Kind::kPrune ? "row_freed" : "row";
  std::snprintf(buf, sizeof buf, "[omu_pe%d] cycle %llu %-6s depth %2d %s %d value %d (%.6f)", e.pe,
                static_cast<unsigned long long>(e.cycle), kind_name(e.kind), e.depth, what, e.row,
                e.value, e.value / 4096.0);
  return buf;
}

void set_print(bool on) { state().print = on; }
void set_record(bool on) { state().record = on; }
const std::vector<Event>& log() { return state().log; }
void clear() { state().log.clear(); }
void bind_cycle_counter(const uint64_t* cycle) { state().cycle = cycle; }

}  // namespace omu::events

// DPI-C import of the RTL (rtl/pe/omu_pe_tracer.sv). Called at the clock edge of the event.
extern "C" void omu_pe_event(int pe, int kind, int depth, int row, int value) {
  using namespace omu::events;
  auto& s = state();
  if (!s.print && !s.record) return;
  Event e{s.cycle ? *s.cycle : 0, pe, static_cast<Kind>(kind), depth, row, value};
  if (s.record) s.log.push_back(e);
  if (s.print) std::printf("%s\n", to_string(e).c_str());
}
