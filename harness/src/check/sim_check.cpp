// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/check/sim_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <unordered_map>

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
  if (own_) keep_insert_ray_tree(own_opt_);
}

void Mirror::keep_insert_ray_tree(const InsertRayOptions& opt) {
  own_opt_ = opt;
  own_ = std::make_unique<ref::Reference>(ref::Reference::quantized(cfg_.resolution, cfg_.params));
  own_rays_ = InsertRayRays{};
  own_diff_keys_.clear();
  own_refused_ = 0;
}

namespace {
uint64_t pack_key(const Key& k) { return (uint64_t(k.x) << 32) | (uint64_t(k.y) << 16) | k.z; }
}  // namespace

// OctoMap's insertRay for the point, and the model's ray (just cast by model_) against
// OctoMap's computeRayKeys of the same point (what insertRay casts).
void Mirror::insert_ray_point(float x, float y, float z) {
  InsertRayRays& st = own_rays_;
  const uint64_t index = st.points++;
  const float o[3] = {f32_from_bits(ray_.origin[0]), f32_from_bits(ray_.origin[1]), f32_from_bits(ray_.origin[2])};
  const float p[3] = {x, y, z};
  const octomap::point3d origin(o[0], o[1], o[2]), point(x, y, z);
  // The accelerator's max range is the float32 of the configured one; OctoMap gets that value.
  const double mr = cfg_.max_range > 0 ? double(static_cast<float>(cfg_.max_range)) : -1.0;
  octomap::OcTree& tree = own_->tree();
  raycmp::octomap_cast(tree, origin, point, mr, own_keyray_, &own_ray_);
  // OctoMap's own insertRay. Not called where it is undefined: non-finite coordinates (floor of
  // NaN in coordToKey), and rays longer than its KeyRay buffer (it writes past the buffer).
  // Finite points outside the key range are refused by insertRay itself, as by octomap_cast.
  if (!own_ray_.too_long && !(own_ray_.rejected && !(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))))
    tree.insertRay(origin, point, mr);
  const auto& vox = model_.last_voxels();
  const raycmp::RayComparison c = raycmp::compare_ray(model_.last_result(), model_.last_info(), vox, own_ray_, o,
                                                      f32_from_bits(ray_.scale), model_.ray().frac_w(), &own_free_);
  auto add_keys = [this](const std::vector<Key>& ks) {
    for (const Key& k : ks) own_diff_keys_.insert(pack_key(k));
  };
  auto model_keys = [&vox] {
    std::vector<Key> ks;
    for (const RayVoxel& v : vox) ks.push_back(v.key);
    return ks;
  };
  switch (c.outcome) {
    case raycmp::RayOutcome::kRejected: ++st.rejected; return;
    case raycmp::RayOutcome::kIdentical: ++st.compared; ++st.identical; return;
    case raycmp::RayOutcome::kTooLong:
      // OctoMap got nothing of this ray: every key the accelerator updated differs.
      ++st.too_long;
      add_keys(model_keys());
      return;
    default: break;
  }
  if (c.outcome != raycmp::RayOutcome::kRejectMismatch) ++st.compared;
  if (c.outcome == raycmp::RayOutcome::kDiffers) {
    ++st.differing;
    if (c.diff.kind == raycmp::DiffKind::kOrder) ++st.order_ties;
    else if (c.diff.kind == raycmp::DiffKind::kGuard) ++st.guard_ties;
    else ++st.unexplained;
    if (c.diff.exact_tie) ++st.exact_ties;
    // The keys in one free sequence only (the hits are at the same key, checked above).
    std::vector<uint64_t> a, b, d;
    for (const Key& k : own_free_) a.push_back(pack_key(k));
    for (const Key& k : own_ray_.keys) b.push_back(pack_key(k));
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(d));
    own_diff_keys_.insert(d.begin(), d.end());
  } else {
    // Reject, truncation, end or hit mismatch: never explained; both casts' keys differ.
    ++st.unexplained;
    add_keys(model_keys());
    add_keys(own_ray_.keys);
    if (!own_ray_.rejected) add_keys({own_ray_.end_key});
  }
  if (st.listed.size() < own_opt_.max_listed) {
    DifferingRay r;
    r.point = index;
    std::copy(o, o + 3, r.origin);
    std::copy(p, p + 3, r.p);
    r.outcome = c.outcome;
    r.diff = c.diff;
    r.length = c.length;
    st.listed.push_back(r);
  }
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
    if (res[i] == UpdateResult::kRefused) {
      ++refused_;
      ++own_refused_;
    } else {
      ref_->apply({vox[i].key, vox[i].hit});
    }
  }
  if (own_) insert_ray_point(x, y, z);
  return r;
}

void Mirror::voxel(const Key& k, bool hit) {
  if (model_.voxel(k, hit, cfg_.params) == UpdateResult::kRefused) {
    ++refused_;
    ++own_refused_;
  } else {
    ref_->apply({k, hit});
    if (own_) own_->apply({k, hit});  // no ray: the same update in all three maps
  }
}

void Mirror::clear_map() {
  model_.clear_map();
  ref_->clear();
  if (own_) keep_insert_ray_tree(own_opt_);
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
      if (pm.row_live(row))  // free rows hold no nodes (the PE drops them from its cache unwritten)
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

// ---------------------------------------------------------------------------------------------
// Map against OctoMap's own insertRay
// ---------------------------------------------------------------------------------------------

namespace {
// A node: its depth (0 = root) and the key bits above it, packed.
uint64_t pack_region(int depth, const Key& k) {
  const int sh = 16 - depth;
  const uint64_t x = depth ? uint64_t(k.x) >> sh : 0, y = depth ? uint64_t(k.y) >> sh : 0,
                 z = depth ? uint64_t(k.z) >> sh : 0;
  return (uint64_t(depth) << 48) | (x << 32) | (y << 16) | z;
}

std::string region_string(int depth, const Key& k) {
  const int sh = 16 - depth;
  auto f = [&](uint16_t v) { return depth ? (v >> sh) << sh : 0; };
  return fmt::format("depth {} key ({},{},{})", depth, f(k.x), f(k.y), f(k.z));
}

const char* outcome_name(raycmp::RayOutcome o, const raycmp::Diff& d) {
  switch (o) {
    case raycmp::RayOutcome::kRejectMismatch: return "reject mismatch";
    case raycmp::RayOutcome::kTruncMismatch: return "truncation mismatch";
    case raycmp::RayOutcome::kEndMismatch: return "end-key mismatch";
    case raycmp::RayOutcome::kHitMismatch: return "hit mismatch";
    case raycmp::RayOutcome::kDiffers: return raycmp::to_string(d.kind);
    default: return "?";
  }
}
}  // namespace

std::string InsertRayCheck::summary() const {
  if (!done) return "insertRay check not done: " + not_done_reason;
  std::string s = fmt::format(
      "{}: OctoMap insertRay per point: {} rays compared, {} differ ({:.4f} %, cap {:.2f} %): {} axis-order / {} "
      "end-guard near-ties ({} exact ties), {} unexplained; {} keys updated by one cast only; maps: {} differing "
      "regions, {} explained by those keys, {} unexplained (accelerator {} nodes / {} leaves, OctoMap {} / {})",
      ok() ? "MATCH" : "MISMATCH", rays.compared, rays.differing, 100.0 * differing_rate(), 100.0 * max_rate,
      rays.order_ties, rays.guard_ties, rays.exact_ties, rays.unexplained, differing_keys, differences,
      explained_differences, unexplained_differences, hw_nodes, hw_leaves, ref_nodes, ref_leaves);
  if (rays.too_long) s += fmt::format("; {} rays too long for OctoMap's KeyRay, not inserted", rays.too_long);
  for (const std::string& n : notes) s += "\n  " + n;
  return s;
}

std::string to_string(const DifferingRay& r) {
  return fmt::format("point #{} o=({:.9g},{:.9g},{:.9g}) p=({:.9g},{:.9g},{:.9g}) {}: key #{} gap {:.3g} voxel (tol "
                     "{:.3g}){}, {} keys accelerator only, {} OctoMap only, {:.1f} voxels long",
                     r.point, r.origin[0], r.origin[1], r.origin[2], r.p[0], r.p[1], r.p[2],
                     outcome_name(r.outcome, r.diff), r.diff.index, r.diff.gap, r.diff.tol,
                     r.diff.exact_tie ? " [exact tie]" : "", r.diff.only_model, r.diff.only_octomap, r.length);
}

InsertRayCheck check_insert_ray(const Mirror& m, const std::vector<Leaf>& hw_leaves, uint64_t hw_nodes) {
  InsertRayCheck r;
  r.max_rate = m.insert_ray_options().max_differing_ray_rate;
  const ref::Reference* own = m.insert_ray_tree();
  if (!own) {
    r.not_done_reason = "the mirror keeps no insertRay tree (Mirror::keep_insert_ray_tree)";
    return r;
  }
  r.rays = m.insert_ray_rays();
  if (m.refused_since_insert_ray_tree()) {
    r.not_done_reason = fmt::format("{} updates were refused (memory full): the maps cannot be equal",
                                    m.refused_since_insert_ray_tree());
    return r;
  }
  r.done = true;
  for (const DifferingRay& d : r.rays.listed)
    if (!(d.outcome == raycmp::RayOutcome::kDiffers && d.diff.kind != raycmp::DiffKind::kUnexplained) &&
        r.notes.size() < kMaxNotes)
      r.notes.push_back("UNEXPLAINED ray: " + to_string(d));
  // Regions that hold a key updated by one cast only, at every depth.
  const auto& keys = m.insert_ray_diff_keys();
  r.differing_keys = keys.size();
  std::unordered_set<uint64_t> touched;
  for (const uint64_t pk : keys) {
    const Key k{uint16_t(pk >> 32), uint16_t(pk >> 16), uint16_t(pk)};
    for (int d = 0; d <= 16; ++d) touched.insert(pack_region(d, k));
  }
  const octomap::OcTree& t = own->tree();
  r.ref_nodes = t.size();
  r.ref_leaves = t.getNumLeafNodes();
  r.hw_nodes = hw_nodes;
  r.hw_leaves = hw_leaves.size();
  std::unordered_set<uint64_t> seen;  // differing regions, each counted once
  auto differ = [&](int depth, const Key& k, const std::string& what) {
    if (!seen.insert(pack_region(depth, k)).second) return;
    ++r.differences;
    if (touched.count(pack_region(depth, k))) {
      ++r.explained_differences;
      return;
    }
    ++r.unexplained_differences;
    if (r.notes.size() < kMaxNotes) r.notes.push_back("UNEXPLAINED map difference at " + region_string(depth, k) + ": " + what);
  };
  // The accelerator's leaves in OctoMap's tree.
  std::unordered_map<uint64_t, int16_t> hw;  // region -> log-odds
  for (const Leaf& l : hw_leaves) {
    hw.emplace(pack_region(l.depth, l.key), l.lo);
    ++r.leaves_compared;
    const octomap::OcTreeKey ok(l.key.x, l.key.y, l.key.z);
    const octomap::OcTreeNode* n = t.getRoot();
    int depth = 0;
    if (!n) {
      differ(l.depth, l.key, "accelerator leaf, OctoMap's tree is empty");
      continue;
    }
    while (depth < l.depth && t.nodeHasChildren(n)) {
      const unsigned pos = octomap::computeChildIdx(ok, 15 - depth);
      if (!t.nodeChildExists(n, pos)) break;
      n = t.getNodeChild(n, pos);
      ++depth;
    }
    const float lo = float(l.lo) / 4096.0f;
    if (depth < l.depth && t.nodeHasChildren(n)) {
      differ(l.depth, l.key, fmt::format("accelerator leaf (log-odds {}), unknown in OctoMap", lo));
    } else if (depth < l.depth) {
      differ(depth, l.key, fmt::format("OctoMap leaf at depth {} (log-odds {}), accelerator leaf at depth {} ({})",
                                       depth, n->getLogOdds(), l.depth, lo));
    } else if (t.nodeHasChildren(n)) {
      differ(depth, l.key, fmt::format("accelerator leaf (log-odds {}), OctoMap inner node", lo));
    } else if (n->getLogOdds() != lo) {
      differ(depth, l.key, fmt::format("log-odds: accelerator {}, OctoMap {}", lo, n->getLogOdds()));
    }
  }
  // OctoMap's leaves that no accelerator leaf equals: unknown there, or the accelerator deeper.
  for (auto it = t.begin_leafs(), e = t.end_leafs(); it != e; ++it) {
    ++r.leaves_compared;
    const int depth = int(it.getDepth());
    const Key k{it.getKey()[0], it.getKey()[1], it.getKey()[2]};
    bool covered = false;
    for (int d = 1; d <= depth && !covered; ++d) covered = hw.count(pack_region(d, k)) != 0;
    if (!covered)
      differ(depth, k, fmt::format("OctoMap leaf (log-odds {}), accelerator unknown or deeper", it->getLogOdds()));
  }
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
