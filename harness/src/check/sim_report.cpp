// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/check/sim_report.h"

#include <fmt/format.h>

#include <cmath>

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

std::string esc(const std::string& s) {
  std::string o;
  for (unsigned char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      case '\r': o += "\\r"; break;
      default:
        if (c < 0x20)
          o += fmt::format("\\u{:04x}", c);
        else
          o += static_cast<char>(c);
    }
  }
  return o;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  return fmt::format("{:.6g}", v);
}

class Json {
 public:
  void field(const char* k, const std::string& v) { raw(k, "\"" + esc(v) + "\""); }
  void field(const char* k, const char* v) { field(k, std::string(v)); }
  void field(const char* k, uint64_t v) { raw(k, std::to_string(v)); }
  void field(const char* k, unsigned v) { raw(k, std::to_string(v)); }
  void field(const char* k, int v) { raw(k, std::to_string(v)); }
  void field(const char* k, double v) { raw(k, num(v)); }
  void field(const char* k, bool v) { raw(k, v ? "true" : "false"); }
  void field(const char* k, const std::vector<uint64_t>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
    raw(k, s + "]");
  }
  void field(const char* k, const std::vector<double>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
    raw(k, s + "]");
  }
  void field(const char* k, const std::vector<std::string>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + ("\"" + esc(v[i]) + "\"");
    raw(k, s + "]");
  }
  void null(const char* k) { raw(k, "null"); }
  void raw(const char* k, const std::string& v) {
    out_ += first_ ? "\n" : ",\n";
    first_ = false;
    out_ += fmt::format("  \"{}\": {}", k, v);
  }
  std::string str() const { return "{" + out_ + "\n}\n"; }

 private:
  std::string out_;
  bool first_ = true;
};

}  // namespace

std::string format_text(const SimReport& r) {
  std::string s;
  auto line = [&](const char* label, const std::string& v) { s += fmt::format("  {:<17}{}\n", label, v); };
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
  line("host", fmt::format("{:.1f} s wall ({:.1f} s simulating the scans: {:.0f} k cycles/s)", r.wall_s, r.sim_wall_s,
                           r.sim_wall_s > 0 ? double(r.cycles) / r.sim_wall_s / 1e3 : 0.0));
  line("result", r.result);
  return s;
}

std::string format_json(const SimReport& r) {
  Json j;
  j.field("omu_sim_report_version", 1u);
  j.field("input", r.input);
  j.field("format", r.format);
  j.field("mode", r.mode);
  j.field("resolution", r.resolution);
  if (r.max_range > 0)
    j.field("max_range", r.max_range);
  else
    j.null("max_range");
  j.field("pes", r.pes);
  j.field("rows", r.rows);
  j.field("check", r.check);
  j.field("clock_ghz", r.clock_ghz);
  j.field("scan_range", r.scan_range);
  j.field("scans_in_file", r.scans_in_file);
  j.field("scans", r.scans);
  j.field("points", r.points);
  j.field("points_rejected", r.points_rejected);
  j.field("rays", r.rays);
  j.field("voxel_updates", r.voxel_updates);
  j.field("direct_updates", r.direct_updates);
  j.field("cycles", r.cycles);
  j.field("cycles_per_update", r.cycles_per_update);
  j.field("pe_busy", r.pe_busy);
  j.field("pe_updates", r.pe_updates);
  j.field("pe_noops", r.pe_noops);
  j.field("pe_prunes", r.pe_prunes);
  j.field("pe_expands", r.pe_expands);
  j.field("pe_refused", r.pe_refused);
  j.field("pe_stall", r.pe_stall);
  j.field("rows_used", r.rows_used);
  j.field("rows_now", r.rows_now);
  j.field("prunes", r.prunes);
  j.field("expands", r.expands);
  j.field("noops", r.noops);
  j.field("refused", r.refused);
  j.field("time_s", r.time_s);
  j.field("scans_per_s", r.scans_per_s);
  j.field("frames_per_s_320x240", r.frames_per_s_320x240);
  j.field("updates_per_s", r.updates_per_s);
  {
    std::string a = "[";
    for (size_t i = 0; i < r.per_scan.size(); ++i) {
      const ScanStats& p = r.per_scan[i];
      std::string busy;
      for (size_t k = 0; k < p.pe_busy_cycles.size(); ++k) busy += (k ? ", " : "") + std::to_string(p.pe_busy_cycles[k]);
      a += fmt::format("{}{{\"points\": {}, \"rays\": {}, \"voxel_updates\": {}, \"cycles\": {}, \"pe_busy_cycles\": [{}]}}",
                       i ? ", " : "", p.points, p.rays, p.voxel_updates, p.cycles, busy);
    }
    j.raw("per_scan", a + "]");
  }
  j.field("nodes", r.nodes);
  j.field("leaves", r.leaves);
  j.field("hw_errors", r.hw_errors);
  j.field("assertion_error", r.assertion_error);
  j.field("checked", r.checked);
  j.field("checks_run", r.checks_run);
  j.field("voxels_compared", r.voxels_compared);
  j.field("leaves_compared", r.leaves_compared);
  j.field("mismatches", r.mismatches);
  j.field("query_mismatches", r.query_mismatches);
  j.field("structure_mismatches", r.structure_mismatches);
  j.field("value_mismatches", r.value_mismatches);
  j.field("count_mismatches", r.count_mismatches);
  j.field("counter_mismatches", r.counter_mismatches);
  j.field("octomap_nodes", r.octomap_nodes);
  j.field("octomap_leaves", r.octomap_leaves);
  j.field("first_mismatches", r.first_mismatches);
  if (r.own_done) {
    j.raw("octomap_own_raycast",
          fmt::format("{{\"nodes\": {}, \"leaves\": {}, \"accelerator_leaves\": {}, "
                      "\"accelerator_leaves_class_mismatches\": {}, \"accelerator_leaves_unknown\": {}, "
                      "\"octomap_leaves\": {}, \"octomap_leaves_class_mismatches\": {}, \"octomap_leaves_unknown\": {}}}",
                      r.own_nodes, r.own_leaves, r.own_acc_leaves, r.own_acc_class_mismatches, r.own_acc_unknown,
                      r.own_ref_leaves, r.own_ref_class_mismatches, r.own_ref_unknown));
  } else {
    j.null("octomap_own_raycast");
  }
  j.field("ot", r.ot_path);
  j.field("bt", r.bt_path);
  j.field("trace", r.trace_path);
  j.field("trace_first_cycle", r.trace_first);
  j.field("trace_end_cycle", r.trace_last);  // exclusive
  j.field("trace_event", r.trace_event);
  j.field("wall_s", r.wall_s);
  j.field("sim_wall_s", r.sim_wall_s);
  j.field("exit_code", r.exit_code);
  j.field("result", r.result);
  return j.str();
}

}  // namespace omu
