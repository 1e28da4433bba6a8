// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/check/sim_check.h"

#include <fmt/format.h>

#include <algorithm>

namespace omu {

// ---------------------------------------------------------------------------------------------
// Mirror
// ---------------------------------------------------------------------------------------------

Mirror::Mirror(unsigned rows, const MapConfig& cfg) : model_(rows) { configure(cfg); }

void Mirror::configure(const MapConfig& c) {
  cfg_ = c;
  ray_.scale = f32_bits(static_cast<float>(1.0 / c.resolution));
  ray_.max_range = f32_bits(c.max_range > 0 ? static_cast<float>(c.max_range) : -1.0f);
  ref_ = std::make_unique<ref::Reference>(ref::Reference::quantized(c.resolution, c.params));
}

void Mirror::set_origin(float x, float y, float z) {
  ray_.origin[0] = f32_bits(x);
  ray_.origin[1] = f32_bits(y);
  ray_.origin[2] = f32_bits(z);
}

RayResult Mirror::point(float x, float y, float z) {
  ++pushed_;
  RayPoint p;
  p.p[0] = f32_bits(x);
  p.p[1] = f32_bits(y);
  p.p[2] = f32_bits(z);
  const RayResult r = model_.point(ray_, p, cfg_.params);
  // OctoMap gets the keys the accelerator produced, except updates refused for lack of rows
  // (OctoMap has no memory limit; omu-sim reports refusals as a failure of their own).
  const auto& vox = model_.last_voxels();
  const auto& res = model_.last_results();
  for (size_t i = 0; i < vox.size(); ++i) {
    if (res[i] == UpdateResult::kRefused)
      ++refused_;
    else
      ref_->apply({vox[i].key, vox[i].hit});
  }
  return r;
}

void Mirror::voxel(const Key& k, bool hit) {
  if (model_.voxel(k, hit, cfg_.params) == UpdateResult::kRefused)
    ++refused_;
  else
    ref_->apply({k, hit});
}

void Mirror::clear_map() {
  model_.clear_map();
  ref_->clear();
}

// ---------------------------------------------------------------------------------------------
// Counters and memory
// ---------------------------------------------------------------------------------------------

CounterCheck check_counters(const HwCounters& c, const Mirror& m) {
  CounterCheck r;
  auto cmp = [&](const std::string& what, uint64_t hw, uint64_t model) {
    ++r.compared;
    if (hw == model) return;
    ++r.mismatches;
    if (r.notes.size() < kMaxNotes) r.notes.push_back(fmt::format("{}: accelerator {}, model {}", what, hw, model));
  };
  const AccelCounters& a = m.model().counters();
  cmp("POINTS_ACCEPTED (points pushed)", c.points_accepted, m.points_pushed());
  cmp("POINTS_REJECTED", c.points_rejected, a.points_rejected);
  cmp("RAYS", c.rays, a.rays);
  cmp("VOXEL_UPDATES", c.voxel_updates, a.voxel_updates);
  for (unsigned p = 0; p < kNumPes; ++p) {
    const PeModel& pm = m.model().core().pe(p);
    const auto& h = c.pe[p];
    cmp(fmt::format("PE {} updates", p), h.updates, pm.counters().updates);
    cmp(fmt::format("PE {} noops", p), h.noops, pm.counters().noops);
    cmp(fmt::format("PE {} prunes", p), h.prunes, pm.counters().prunes);
    cmp(fmt::format("PE {} expands", p), h.expands, pm.counters().expands);
    cmp(fmt::format("PE {} refused", p), h.refused, pm.counters().refused);
    cmp(fmt::format("PE {} rows used", p), h.rows_used, pm.rows_used());
    cmp(fmt::format("PE {} rows high-water", p), h.rows_hwm, pm.next_unused());
  }
  return r;
}

MemoryCheck check_memory(Driver& drv, const AccelModel& model) {
  drv.wait_idle();
  MemoryCheck r;
  const auto valid = drv.pe_root_valid();
  auto note = [&](std::string s) {
    if (r.notes.size() < kMaxNotes) r.notes.push_back(std::move(s));
  };
  for (unsigned p = 0; p < kNumPes; ++p) {
    const PeModel& pm = model.core().pe(p);
    if (valid[p] != pm.root_valid()) {
      ++r.mismatches;
      note(fmt::format("PE {} root valid: accelerator {}, model {}", p, valid[p], pm.root_valid()));
    }
    auto check = [&](uint32_t row, unsigned bank) {
      ++r.words;
      const uint64_t hw = drv.read_word(p, row, bank), mw = pm.word(row, bank);
      if (hw == mw) return;
      ++r.mismatches;
      note(fmt::format("PE {} row {} bank {}: accelerator {:#018x}, model {:#018x}", p, row, bank, hw, mw));
    };
    if (pm.root_valid()) check(0, 0);
    for (uint32_t row = 1; row < pm.next_unused(); ++row)
      for (unsigned b = 0; b < kNumBanks; ++b) check(row, b);
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Map against OctoMap
// ---------------------------------------------------------------------------------------------

namespace {
const char* class_name(uint8_t status) {
  switch (status) {
    case kTagFree: return "free";
    case kTagOccupied: return "occupied";
    case kTagUnknown: return "unknown";
    default: return "?";
  }
}
}  // namespace

std::string MapCheck::summary() const {
  std::string s = fmt::format("{}: {} OctoMap leaves queried (front door), {} query mismatches", ok() ? "MATCH" : "MISMATCH",
                              queried, query_mismatches);
  if (walked)
    s += fmt::format("; readback (back door): nodes {} (OctoMap {}), leaves {} (OctoMap {}), {} leaves compared, "
                     "{} structure / {} value ({} class) mismatches",
                     hw_nodes, ref_nodes, hw_leaves, ref_leaves, leaves_compared, structure_mismatches,
                     value_mismatches, class_mismatches);
  for (const std::string& n : notes) s += "\n  " + n;
  return s;
}

MapCheck check_map(Driver& drv, const Mirror& m, const MapCheckOptions& opt) {
  drv.wait_idle();
  MapCheck r;
  const ref::Reference& ref = m.ref();
  const int16_t thres = m.config().params.occ_thres;
  // The first mismatches of each kind: node counts, then up to half of the rest from the front
  // door (queries), the others from the readback (merged at the end).
  std::vector<std::string> count_notes, readback_notes, query_notes;
  auto note = [&](std::string s) {
    if (count_notes.size() < 2) count_notes.push_back(std::move(s));
  };
  auto note_rb = [&](std::string s) {
    if (readback_notes.size() < kMaxNotes) readback_notes.push_back(std::move(s));
  };
  auto note_q = [&](std::string s) {
    if (query_notes.size() < kMaxNotes) query_notes.push_back(std::move(s));
  };
  r.ref_nodes = ref.size();
  r.ref_leaves = ref.leaves();

  if (opt.back_door) {
    r.walked = true;
    const TreeStats st = drv.walk_map([&](const Leaf& l) { r.hw_leaves_list.push_back(l); });
    r.hw_nodes = st.nodes;
    r.hw_leaves = st.leaves;
    if (r.hw_nodes != r.ref_nodes) {
      ++r.count_mismatches;
      note(fmt::format("tree nodes (size()): accelerator {}, OctoMap {}", r.hw_nodes, r.ref_nodes));
    }
    if (r.hw_leaves != r.ref_leaves) {
      ++r.count_mismatches;
      note(fmt::format("tree leaves (getNumLeafNodes()): accelerator {}, OctoMap {}", r.hw_leaves, r.ref_leaves));
    }
    std::array<std::vector<Leaf>, kNumPes> per;
    for (const Leaf& l : r.hw_leaves_list) per[pe_of(l.key)].push_back(l);
    for (unsigned oct = 0; oct < kNumPes; ++oct) {
      const auto rep = ref::compare_leaves(ref, int(oct), per[oct], ref.octant_stats(int(oct)).nodes, thres);
      r.leaves_compared += rep.leaves_compared;
      r.structure_mismatches += rep.structure_mismatches;
      r.value_mismatches += rep.exact_value_mismatches;
      r.class_mismatches += rep.class_mismatches;
      for (const std::string& s : rep.first_mismatches) note_rb("readback: " + s);
    }
  }

  if (opt.front_door) {
    ref.for_each_leaf([&](const Key& k, int depth, float lo) {
      if (r.queried >= opt.max_queries) return;
      ++r.queried;
      const QueryResult q = drv.query(k);
      const uint8_t want = lo >= ref.occ_thres_log() ? kTagOccupied : kTagFree;
      if (q.status == want && q.depth == depth && q.lo == to_fixed(lo)) return;
      ++r.query_mismatches;
      note_q(fmt::format("query key {}: accelerator {} depth {} log-odds {:.6f} ({}), OctoMap {} depth {} log-odds "
                       "{:.6f}",
                       ref::to_string(k), class_name(q.status), int(q.depth), to_double(q.lo), q.lo, class_name(want),
                       depth, lo));
    });
  }
  r.notes = count_notes;
  const size_t room = kMaxNotes - r.notes.size();
  const size_t nq = std::min(query_notes.size(), readback_notes.empty() ? room : (room + 1) / 2);
  r.notes.insert(r.notes.end(), query_notes.begin(), query_notes.begin() + long(nq));
  const size_t nr = std::min(readback_notes.size(), kMaxNotes - r.notes.size());
  r.notes.insert(r.notes.end(), readback_notes.begin(), readback_notes.begin() + long(nr));
  if (r.notes.size() < kMaxNotes && nq < query_notes.size())
    r.notes.insert(r.notes.end(), query_notes.begin() + long(nq),
                   query_notes.begin() + long(std::min(query_notes.size(), nq + kMaxNotes - r.notes.size())));
  return r;
}

ClassCompare compare_classes(const octomap::OcTree& a, const octomap::OcTree& b) {
  ClassCompare r;
  r.a_nodes = a.size();
  r.b_nodes = b.size();
  auto one_way = [](const octomap::OcTree& x, const octomap::OcTree& y, uint64_t* leaves, uint64_t* cls,
                    uint64_t* unknown) {
    for (auto it = x.begin_leafs(), end = x.end_leafs(); it != end; ++it) {
      ++*leaves;
      const octomap::OcTreeNode* n = y.search(it.getKey());
      if (!n) {
        ++*unknown;
      } else if (y.isNodeOccupied(n) != x.isNodeOccupied(*it)) {
        ++*cls;
      }
    }
  };
  one_way(a, b, &r.a_leaves, &r.a_in_b_class_mismatches, &r.a_unknown_in_b);
  one_way(b, a, &r.b_leaves, &r.b_in_a_class_mismatches, &r.b_unknown_in_a);
  return r;
}

}  // namespace omu
