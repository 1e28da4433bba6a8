// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The report of omu-sim: one struct, printed as text (format_text) and as JSON (format_json,
// the field names are stable and documented in docs/user-guide.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "omu/check/sim_check.h"

namespace omu {

// One scan (or the one batch of --updates): its own counter deltas.
struct ScanStats {
  uint64_t points = 0, rays = 0, voxel_updates = 0, cycles = 0;
  std::vector<uint64_t> pe_busy_cycles;  // per PE
};

struct SimReport {
  // What ran.
  std::string input;          // file, or the --updates file
  std::string format;         // "scan.dat", "graph", "pcd", "ply", "list", "updates"
  std::string mode = "ray";   // update semantics
  double resolution = 0.2;    // m
  double max_range = -1.0;    // m, <= 0: none
  unsigned pes = 8;
  unsigned rows = 0;          // rows per bank of every PE (ROWS register)
  std::string check = "final";  // none | final | scan
  double clock_ghz = 1.0;
  std::string scan_range;     // "A:B" as selected
  uint64_t scans_in_file = 0;

  // Workload and hardware counters (sums over the scans; cycles from the CYCLES register,
  // counted from the first point of each scan until the accelerator is idle after its last).
  uint64_t scans = 0;
  uint64_t points = 0;            // points pushed (POINT_Z writes)
  uint64_t points_rejected = 0;   // POINTS_REJECTED: NaN/Inf or outside the key range
  uint64_t rays = 0;              // RAYS
  uint64_t voxel_updates = 0;     // VOXEL_UPDATES: ray voxels + direct updates
  uint64_t direct_updates = 0;    // VOX_Z writes (--updates)
  uint64_t cycles = 0;
  double cycles_per_update = 0;   // cycles / voxel_updates
  std::vector<double> pe_busy;    // per PE: PE_BUSY / cycles, percent
  std::vector<uint64_t> pe_updates, pe_noops, pe_prunes, pe_expands, pe_refused, pe_stall;
  // PE cycles per update: all PEs' busy cycles (PE_BUSY) / all updates the PEs executed
  // (PE_UPDATES); per PE the same ratio (0 for a PE without updates).
  double pe_cycles_per_update = 0;
  std::vector<double> pe_cycles_per_update_per_pe;
  // Bank traffic of the PEs' path caches (PE_RD_WORDS, PE_WR_WORDS), per PE and per update.
  std::vector<uint64_t> pe_rd_words, pe_wr_words;
  double bank_rd_words_per_update = 0, bank_wr_words_per_update = 0;
  std::vector<uint64_t> rows_used;  // per PE: PE_ROWS_HWM (rows the map needed)
  std::vector<uint64_t> rows_now;   // per PE: PE_ROWS_USED at the end
  uint64_t prunes = 0, expands = 0, noops = 0, refused = 0;
  double time_s = 0;                 // cycles / clock
  double scans_per_s = 0;
  double frames_per_s_320x240 = 0;   // (points / 76800) / time_s: the paper's frame size
  double updates_per_s = 0;          // voxel_updates / time_s
  std::vector<ScanStats> per_scan;   // in input order
  uint64_t nodes = 0, leaves = 0;    // the accelerator's tree as OctoMap's size() / getNumLeafNodes()
  std::string hw_errors = "none";    // ERR flags at the end
  bool assertion_error = false;      // an RTL assertion fired
  uint64_t assertion_failures = 0;   // how many ($error calls of the RTL's assertions)
  uint64_t protocol_errors = 0;      // AXI4-Lite protocol errors the bus model saw
  std::string first_protocol_error;  // the first of those, with its cycle ("" if none)

  // Check against OctoMap (quantised parameters, fed the model's keys).
  bool checked = false;
  uint64_t checks_run = 0;           // 1 for final, one per scan for scan
  uint64_t voxels_compared = 0;      // OctoMap leaves queried through QUERY_* (front door), all checks
  uint64_t leaves_compared = 0;      // leaves compared from the readback window (back door), all checks
  uint64_t mismatches = 0;           // all kinds below, all checks
  uint64_t query_mismatches = 0, structure_mismatches = 0, value_mismatches = 0, count_mismatches = 0,
           counter_mismatches = 0;
  uint64_t octomap_nodes = 0, octomap_leaves = 0;  // OctoMap's tree at the last check
  std::vector<std::string> first_mismatches;

  // OctoMap's own insertRay per point, quantised parameters (omu::check_insert_ray): part of the
  // check (every map difference must come from a near-tie ray, and near-tie rays stay under the cap).
  std::optional<InsertRayCheck> insert_ray;  // run (done, or not done with the reason)
  std::string insert_ray_not_run;            // checked, but not run: why (no rays, stopped early)

  // Informational: OctoMap with its own ray casting (computeRayKeys) and float defaults.
  bool own_done = false;
  uint64_t own_nodes = 0, own_leaves = 0;
  uint64_t own_acc_leaves = 0, own_acc_class_mismatches = 0, own_acc_unknown = 0;  // accelerator leaves in OctoMap's map
  uint64_t own_ref_leaves = 0, own_ref_class_mismatches = 0, own_ref_unknown = 0;  // OctoMap's leaves in the accelerator's map

  // Outputs and host side.
  std::string ot_path, bt_path, json_path;
  std::string trace_path;            // --trace: FST file
  uint64_t trace_first = 0, trace_last = 0;  // cycles traced (Dut cycles: rising edges since reset)
  std::string trace_event;           // --trace-at: the event the window is centred on
  double wall_s = 0;                 // host time of the whole run
  double sim_wall_s = 0;             // host time spent simulating the scans (not the checks)
  // Which verilated model ran: "checked" (omu-sim: SystemVerilog assertions on, waveform
  // support) or "fast" (omu-sim-fast / omu-sim --fast: neither; same cycles and map).
  std::string sim_build = "checked";
  bool sim_assertions = true;        // the RTL's assertions were evaluated
  int exit_code = 0;
  std::string result;                // "PASS", "FAIL: ...", "NOT CHECKED"
};

std::string format_text(const SimReport& r);
std::string format_json(const SimReport& r);

}  // namespace omu
