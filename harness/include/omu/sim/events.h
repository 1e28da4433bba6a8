// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The prune/expand event log. Each PE reports every prune, expand, path creation and refused
// update on its event port; omu_pe_tracer (rtl/pe/omu_pe_tracer.sv, simulation only) passes
// it on through the DPI-C function omu_pe_event(). The log is kept in memory for tests and
// printed when enabled (env OMU_EVENTS=1 or set_print(true)); both switches work at run
// time, in the middle of a simulation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace omu::events {

enum class Kind : int { kPrune = 0, kExpand = 1, kCreate = 2, kRefuse = 3 };

struct Event {
  uint64_t cycle;  // rising edges since the Dut was built
  int pe;
  Kind kind;
  int depth;     // depth of the node that was pruned / expanded / created
  int row;       // row freed (prune), taken (expand, create), or rows needed (refuse)
  int value;     // log-odds (raw fixed point) of the node
};

const char* kind_name(Kind k);
std::string to_string(const Event& e);

void set_print(bool on);      // print each event to stdout as it happens
void set_record(bool on);     // keep events in memory (default on)
const std::vector<Event>& log();
void clear();
void bind_cycle_counter(const uint64_t* cycle);

}  // namespace omu::events
