// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/check/sim_report.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace omu {

namespace {

template <class T>
std::string join(const std::vector<T>& v, const char* f) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) s += ' ';
    s += fmt::format(fmt::runtime(f), v[i]);
  }
  return s;
}

std::string pct(uint64_t a, uint64_t b) { return b ? fmt::format("{:.2f} %", 100.0 * double(a) / double(b)) : "-"; }

// The report's numbers that are not counts: 6 significant digits (printf's %g); a value that
// has no fraction at that precision is a JSON integer, as %g prints it; non-finite: null.
nlohmann::ordered_json num(double v) {
  if (!std::isfinite(v)) return nullptr;
  const std::string g = fmt::format("{:.6g}", v);
  if (g.find_first_not_of("-0123456789") == std::string::npos) return std::stoll(g);
  return std::strtod(g.c_str(), nullptr);
}

nlohmann::ordered_json nums(const std::vector<double>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (double x : v) a.push_back(num(x));
  return a;
}

}  // namespace

std::string format_text(const SimReport& r) {
  std::string s;
  // Labels in a 16-column field and a space: a 17-character label ("bank words/update") still
  // gets its separator.
  auto line = [&](const char* label, const std::string& v) { s += fmt::format("  {:<16} {}\n", label, v); };
  s += "omu-sim report\n";
  if (r.format == "updates")
    line("input", fmt::format("{} (direct voxel updates)", r.input));
  else
    line("input", fmt::format("{} ({}), scans {} of {}", r.input, r.format, r.scan_range, r.scans_in_file));
  line("configuration",
       fmt::format("{} semantics, resolution {} m, max range {}, {} PEs, {} rows per bank, check {}", r.mode,
                   r.resolution, r.max_range > 0 ? fmt::format("{} m", r.max_range) : std::string("none"), r.pes,
                   r.rows, r.check));
  line("scans", std::to_string(r.scans));
  line("points", fmt::format("{} ({} rejected by the accelerator: NaN/Inf or outside the key range)", r.points,
                             r.points_rejected));
  line("rays", std::to_string(r.rays));
  line("voxel updates",
       r.direct_updates ? fmt::format("{} ({} direct, VOX_Z)", r.voxel_updates, r.direct_updates)
                        : std::to_string(r.voxel_updates));
  line("cycles", fmt::format("{} (simulated, CYCLES register)", r.cycles));
  line("cycles/update", fmt::format("{:.3f}", r.cycles_per_update));
  line("PE busy %", join(r.pe_busy, "{:.1f}"));
  line("PE cycles/update", fmt::format("{:.3f} (per PE: {})", r.pe_cycles_per_update,
                                       join(r.pe_cycles_per_update_per_pe, "{:.2f}")));
  line("bank words/update", fmt::format("{:.2f} read, {:.2f} written", r.bank_rd_words_per_update,
                                        r.bank_wr_words_per_update));
  const std::string t = r.time_s >= 1.0    ? fmt::format("{:.3f} s", r.time_s)
                        : r.time_s >= 1e-3 ? fmt::format("{:.3f} ms", r.time_s * 1e3)
                                           : fmt::format("{:.3f} us", r.time_s * 1e6);
  if (r.scans)
    line(fmt::format("at {} GHz", r.clock_ghz).c_str(),
         fmt::format("{}; {:.1f} scans/s; {:.1f} frames/s 320x240-equivalent (points / 76800 / time); "
                     "{:.1f} M updates/s",
                     t, r.scans_per_s, r.frames_per_s_320x240, r.updates_per_s / 1e6));
  else
    line(fmt::format("at {} GHz", r.clock_ghz).c_str(), fmt::format("{}; {:.1f} M updates/s", t, r.updates_per_s / 1e6));
  line("rows used (HWM)", fmt::format("{} (per PE, of {})", join(r.rows_used, "{}"), r.rows));
  line("prunes/expands", fmt::format("{} / {} (per PE: {} / {})", r.prunes, r.expands, join(r.pe_prunes, "{}"),
                                     join(r.pe_expands, "{}")));
  line("no-op updates", fmt::format("{} ({})", r.noops, pct(r.noops, r.voxel_updates)));
  if (r.refused) line("REFUSED", fmt::format("{} updates refused: a PE memory is full (per PE: {})", r.refused,
                                             join(r.pe_refused, "{}")));
  line("tree", fmt::format("{} nodes (OctoMap size()), {} leaves (getNumLeafNodes())", r.nodes, r.leaves));
  line("hw errors", r.hw_errors + (r.assertion_error ? "; RTL ASSERTION FIRED" : ""));
  if (r.assertion_failures || r.protocol_errors)
    line("SIMULATION", fmt::format("{} RTL assertion failures, {} AXI4-Lite protocol errors{}", r.assertion_failures,
                                   r.protocol_errors,
                                   r.first_protocol_error.empty() ? "" : " (first: " + r.first_protocol_error + ")"));
  if (r.checked) {
    line(fmt::format("check ({})", r.check).c_str(),
         fmt::format("{} voxels compared through QUERY_* (front door), {} leaves compared through the readback "
                     "window (back door), {} mismatches{}",
                     r.voxels_compared, r.leaves_compared, r.mismatches,
                     r.checks_run > 1 ? fmt::format(" over {} checks", r.checks_run) : std::string()));
    if (r.mismatches)
      line("", fmt::format("query {} / structure {} / value {} / node counts {} / counters {}", r.query_mismatches,
                           r.structure_mismatches, r.value_mismatches, r.count_mismatches, r.counter_mismatches));
    for (const std::string& m : r.first_mismatches) line("", m);
  } else {
    line("check", "none (--check none)");
  }
  if (r.insert_ray && r.insert_ray->done) {
    const InsertRayCheck& c = *r.insert_ray;
    line("vs insertRay",
         fmt::format("{}: OctoMap's own insertRay per point (quantised parameters): {} of {} rays differ ({:.4f} %, "
                     "cap {:.2f} %): {} axis-order / {} end-guard near-ties ({} exact ties), {} unexplained; map: {} "
                     "differing regions, {} on keys of those rays, {} unexplained",
                     c.ok() ? "MATCH" : "MISMATCH", c.rays.differing, c.rays.compared, 100.0 * c.differing_rate(),
                     100.0 * c.max_rate, c.rays.order_ties, c.rays.guard_ties, c.rays.exact_ties, c.rays.unexplained,
                     c.differences, c.explained_differences, c.unexplained_differences));
    for (size_t i = 0; i < c.rays.listed.size() && i < 5; ++i) line("", to_string(c.rays.listed[i]));
    if (c.rays.listed.size() > 5)
      line("", fmt::format("... {} more in the JSON report (octomap_insert_ray.differing_rays_listed)",
                           c.rays.listed.size() - 5));
    for (const std::string& n : c.notes) line("", n);
  } else if (r.checked) {
    line("vs insertRay", "not compared: " + (r.insert_ray ? r.insert_ray->not_done_reason : r.insert_ray_not_run));
  }
  if (r.own_done) {
    s += "  vs OctoMap's own ray casting (computeRayKeys, float defaults; informational, not part of the check):\n";
    line("", fmt::format("OctoMap {} nodes, {} leaves; accelerator leaves classified differently there: {} of {} "
                         "({}), unknown there: {}",
                         r.own_nodes, r.own_leaves, r.own_acc_class_mismatches, r.own_acc_leaves,
                         pct(r.own_acc_class_mismatches, r.own_acc_leaves), r.own_acc_unknown));
    line("", fmt::format("OctoMap leaves classified differently by the accelerator: {} of {} ({}), unknown "
                         "there: {}",
                         r.own_ref_class_mismatches, r.own_ref_leaves, pct(r.own_ref_class_mismatches, r.own_ref_leaves),
                         r.own_ref_unknown));
  }
  if (!r.ot_path.empty()) line("wrote", r.ot_path + " (.ot, exact log-odds)");
  if (!r.bt_path.empty()) line("wrote", r.bt_path + " (.bt, max-likelihood)");
  if (!r.json_path.empty()) line("wrote", r.json_path + " (JSON report)");
  if (!r.trace_path.empty())
    line("trace", fmt::format("{}: cycles {}..{}{} (gtkwave -a verif/waves/pe.gtkw {})", r.trace_path, r.trace_first,
                              r.trace_last ? r.trace_last - 1 : 0, r.trace_event.empty() ? "" : ", around " + r.trace_event, r.trace_path));
  line("host", fmt::format("{:.1f} s wall ({:.1f} s simulating the scans: {:.0f} k cycles/s), {} build{}", r.wall_s,
                           r.sim_wall_s, r.sim_wall_s > 0 ? double(r.cycles) / r.sim_wall_s / 1e3 : 0.0, r.sim_build,
                           r.sim_assertions ? "" : " (RTL assertions not evaluated)"));
  line("result", r.result);
  return s;
}

std::string format_json(const SimReport& r) {
  nlohmann::ordered_json j;
  j["omu_sim_report_version"] = 1;
  j["input"] = r.input;
  j["format"] = r.format;
  j["mode"] = r.mode;
  j["resolution"] = num(r.resolution);
  j["max_range"] = r.max_range > 0 ? num(r.max_range) : nullptr;
  j["pes"] = r.pes;
  j["rows"] = r.rows;
  j["check"] = r.check;
  j["clock_ghz"] = num(r.clock_ghz);
  j["scan_range"] = r.scan_range;
  j["scans_in_file"] = r.scans_in_file;
  j["scans"] = r.scans;
  j["points"] = r.points;
  j["points_rejected"] = r.points_rejected;
  j["rays"] = r.rays;
  j["voxel_updates"] = r.voxel_updates;
  j["direct_updates"] = r.direct_updates;
  j["cycles"] = r.cycles;
  j["cycles_per_update"] = num(r.cycles_per_update);
  j["pe_busy"] = nums(r.pe_busy);
  j["pe_updates"] = r.pe_updates;
  j["pe_noops"] = r.pe_noops;
  j["pe_prunes"] = r.pe_prunes;
  j["pe_expands"] = r.pe_expands;
  j["pe_refused"] = r.pe_refused;
  j["pe_stall"] = r.pe_stall;
  j["pe_cycles_per_update"] = num(r.pe_cycles_per_update);
  j["pe_cycles_per_update_per_pe"] = nums(r.pe_cycles_per_update_per_pe);
  j["pe_rd_words"] = r.pe_rd_words;
  j["pe_wr_words"] = r.pe_wr_words;
  j["bank_rd_words_per_update"] = num(r.bank_rd_words_per_update);
  j["bank_wr_words_per_update"] = num(r.bank_wr_words_per_update);
  j["rows_used"] = r.rows_used;
  j["rows_now"] = r.rows_now;
  j["prunes"] = r.prunes;
  j["expands"] = r.expands;
  j["noops"] = r.noops;
  j["refused"] = r.refused;
  j["time_s"] = num(r.time_s);
  j["scans_per_s"] = num(r.scans_per_s);
  j["frames_per_s_320x240"] = num(r.frames_per_s_320x240);
  j["updates_per_s"] = num(r.updates_per_s);
  nlohmann::ordered_json per_scan = nlohmann::ordered_json::array();
  for (const ScanStats& p : r.per_scan) {
    nlohmann::ordered_json s;
    s["points"] = p.points;
    s["rays"] = p.rays;
    s["voxel_updates"] = p.voxel_updates;
    s["cycles"] = p.cycles;
    s["pe_busy_cycles"] = p.pe_busy_cycles;
    per_scan.push_back(std::move(s));
  }
  j["per_scan"] = std::move(per_scan);
  j["nodes"] = r.nodes;
  j["leaves"] = r.leaves;
  j["hw_errors"] = r.hw_errors;
  j["assertion_error"] = r.assertion_error;
  j["assertion_failures"] = r.assertion_failures;
  j["protocol_errors"] = r.protocol_errors;
  j["first_protocol_error"] = r.first_protocol_error;
  j["checked"] = r.checked;
  j["checks_run"] = r.checks_run;
  j["voxels_compared"] = r.voxels_compared;
  j["leaves_compared"] = r.leaves_compared;
  j["mismatches"] = r.mismatches;
  j["query_mismatches"] = r.query_mismatches;
  j["structure_mismatches"] = r.structure_mismatches;
  j["value_mismatches"] = r.value_mismatches;
  j["count_mismatches"] = r.count_mismatches;
  j["counter_mismatches"] = r.counter_mismatches;
  j["octomap_nodes"] = r.octomap_nodes;
  j["octomap_leaves"] = r.octomap_leaves;
  j["first_mismatches"] = r.first_mismatches;
  if (r.insert_ray && r.insert_ray->done) {
    const InsertRayCheck& c = *r.insert_ray;
    nlohmann::ordered_json o;
    o["ok"] = c.ok();
    o["rays_compared"] = c.rays.compared;
    o["differing_rays"] = c.rays.differing;
    o["differing_ray_rate"] = num(c.differing_rate());
    o["differing_ray_cap"] = num(c.max_rate);
    o["order_near_ties"] = c.rays.order_ties;
    o["guard_near_ties"] = c.rays.guard_ties;
    o["exact_ties"] = c.rays.exact_ties;
    o["unexplained_rays"] = c.rays.unexplained;
    o["too_long_rays"] = c.rays.too_long;
    o["differing_keys"] = c.differing_keys;
    o["map_differences"] = c.differences;
    o["explained_differences"] = c.explained_differences;
    o["unexplained_differences"] = c.unexplained_differences;
    o["nodes"] = c.ref_nodes;
    o["leaves"] = c.ref_leaves;
    std::vector<std::string> listed;
    for (const DifferingRay& d : c.rays.listed) listed.push_back(to_string(d));
    o["differing_rays_listed"] = listed;
    o["notes"] = c.notes;
    j["octomap_insert_ray"] = std::move(o);
  } else {
    j["octomap_insert_ray"] = nullptr;
  }
  if (r.own_done) {
    nlohmann::ordered_json o;
    o["nodes"] = r.own_nodes;
    o["leaves"] = r.own_leaves;
    o["accelerator_leaves"] = r.own_acc_leaves;
    o["accelerator_leaves_class_mismatches"] = r.own_acc_class_mismatches;
    o["accelerator_leaves_unknown"] = r.own_acc_unknown;
    o["octomap_leaves"] = r.own_ref_leaves;
    o["octomap_leaves_class_mismatches"] = r.own_ref_class_mismatches;
    o["octomap_leaves_unknown"] = r.own_ref_unknown;
    j["octomap_own_raycast"] = std::move(o);
  } else {
    j["octomap_own_raycast"] = nullptr;
  }
  j["ot"] = r.ot_path;
  j["bt"] = r.bt_path;
  j["trace"] = r.trace_path;
  j["trace_first_cycle"] = r.trace_first;
  j["trace_end_cycle"] = r.trace_last;  // exclusive
  j["trace_event"] = r.trace_event;
  j["wall_s"] = num(r.wall_s);
  j["sim_wall_s"] = num(r.sim_wall_s);
  j["sim_build"] = r.sim_build;
  j["sim_assertions"] = r.sim_assertions;
  j["exit_code"] = r.exit_code;
  j["result"] = r.result;
  // One top-level field per line, each value compact.
  std::string out = "{";
  bool first = true;
  for (const auto& [key, value] : j.items()) {
    out += first ? "\n  " : ",\n  ";
    first = false;
    out += nlohmann::ordered_json(key).dump() + ": " + value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  return out + "\n}\n";
}

}  // namespace omu
