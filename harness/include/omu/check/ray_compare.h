// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The OctoMap side of the ray-caster comparison (test_ray_vs_octomap, and the insertRay check
// of omu::Mirror): one ray at a time through OctoMap's own
// computeRayKeys (the same steps as omu::ref::ray_updates, which is checked to give the same
// stream on the real scans), and a classifier that explains every difference between the
// model's key sequence and OctoMap's.
//
// Classifier. Both DDAs walk approximately the same real segment o -> e (e = the point, or
// OctoMap's float32 new_end, which the model reproduces exactly). They can only part at a
// decision that is nearly tied in exact arithmetic. At the first position j where the two
// sequences differ, both were in the same voxel v (the last common key). From v the exact
// crossing parameters t_i = (border_i - u_o,i) / (u_e,i - u_o,i) (u = coordinate * scale in
// voxel units, computed in long double from the float inputs) decide two things:
//   - which axis crosses first: gap_order = (t_2nd - t_1st) / (1/|d_1st| + 1/|d_2nd|), the
//     distance (in voxels) by which the line would have to move for the order to flip;
//   - whether the walk stops after the step (overshoot guard, OctoMap's min(tMax) > length):
//     gap_guard = |t_exit - 1| * |d_exit| for the voxel entered, the distance (in voxels) of
//     the end point from that voxel's exit border.
// A difference is a near-tie if the relevant gap is below the tolerance
//   tol = 4 * 2^-FracW            (the model truncates u to FracW fractional bits)
//       + 8 * L * 2^-24           (OctoMap's float32 direction and length, L = |d| in voxels)
//       + 1e-7                    (OctoMap's border offset (float)(res/2) - res/2, ~1e-8 voxel)
// and "unexplained" otherwise (the tests fail on any).
#pragma once

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "omu/model/pe_model.h"
#include "omu/model/ray_model.h"

namespace omu::raycmp {

struct RefRay {
  bool rejected = false;   // NaN/Inf, origin or end key out of range
  bool too_long = false;   // more keys than OctoMap's KeyRay buffer holds (not compared)
  bool truncated = false;  // beyond max range
  std::vector<Key> keys;   // computeRayKeys
  bool hit = false;        // endpoint key reported as a hit (not truncated)
  Key end_key;
  octomap::point3d end;    // end of the segment walked
};

inline Key to_key(const octomap::OcTreeKey& k) { return Key{k[0], k[1], k[2]}; }

// OctoMap's computeUpdate / ray_updates for one point, ray semantics, max_range <= 0: no limit.
inline void octomap_cast(const octomap::OcTree& tree, const octomap::point3d& origin, const octomap::point3d& p,
                         double max_range, octomap::KeyRay& ray, RefRay* out) {
  *out = RefRay{};
  octomap::OcTreeKey ko, ke;
  const bool origin_ok = std::isfinite(origin.x()) && std::isfinite(origin.y()) && std::isfinite(origin.z()) &&
                         tree.coordToKeyChecked(origin, ko);
  if (!origin_ok || !std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
    out->rejected = true;
    return;
  }
  const bool beyond = max_range > 0 && !((p - origin).norm() <= max_range);
  octomap::point3d end = p;
  if (beyond) {
    const octomap::point3d direction = (p - origin).normalized();
    end = origin + direction * static_cast<float>(max_range);
  }
  out->truncated = beyond;
  out->end = end;
  if (!std::isfinite(end.x()) || !std::isfinite(end.y()) || !std::isfinite(end.z()) ||
      !tree.coordToKeyChecked(end, ke)) {
    out->rejected = true;
    return;
  }
  const uint64_t l1 = uint64_t(std::abs(int(ke[0]) - int(ko[0]))) + uint64_t(std::abs(int(ke[1]) - int(ko[1]))) +
                      uint64_t(std::abs(int(ke[2]) - int(ko[2])));
  if (l1 + 8 >= ray.sizeMax()) {
    out->too_long = true;
    return;
  }
  tree.computeRayKeys(origin, end, ray);
  out->keys.reserve(ray.size());
  for (const octomap::OcTreeKey& k : ray) out->keys.push_back(to_key(k));
  out->end_key = to_key(ke);
  out->hit = !beyond;
}

enum class DiffKind { kNone, kOrder, kGuard, kUnexplained };

inline const char* to_string(DiffKind k) {
  switch (k) {
    case DiffKind::kNone: return "none";
    case DiffKind::kOrder: return "near-tie (axis order)";
    case DiffKind::kGuard: return "near-tie (end guard)";
    default: return "UNEXPLAINED";
  }
}

struct Diff {
  DiffKind kind = DiffKind::kNone;
  size_t index = 0;    // first differing position
  double gap = 0;      // voxels (see above)
  double tol = 0;      // voxels
  bool exact_tie = false;  // gap == 0 in long double
  uint64_t only_model = 0, only_octomap = 0;  // keys in one sequence only
};

// Exact-ish segment in voxel units.
struct Segment {
  long double uo[3], d[3];
  double length = 0;  // voxels
};

inline Segment make_segment(const float o[3], const float e[3], float scale) {
  Segment s;
  long double l2 = 0;
  for (int i = 0; i < 3; ++i) {
    const long double a = static_cast<long double>(o[i]) * static_cast<long double>(scale);
    const long double b = static_cast<long double>(e[i]) * static_cast<long double>(scale);
    s.uo[i] = a;
    s.d[i] = b - a;
    l2 += s.d[i] * s.d[i];
  }
  s.length = static_cast<double>(std::sqrt(l2));
  return s;
}

inline double tolerance(unsigned frac_w, double length_vox) {
  return 4.0 * std::ldexp(1.0, -static_cast<int>(frac_w)) + 8.0 * length_vox * std::ldexp(1.0, -24) + 1e-7;
}

// Classifies the difference between two 6-connected key sequences of the same ray (both start
// at the same origin key). model/octomap: the free keys; end_key: the common end key.
inline Diff classify(const Segment& seg, unsigned frac_w, const std::vector<Key>& model,
                     const std::vector<Key>& octo, const Key& end_key) {
  Diff r;
  size_t j = 0;
  while (j < model.size() && j < octo.size() && model[j] == octo[j]) ++j;
  if (j == model.size() && j == octo.size()) return r;
  // Multiset difference (a walk never repeats a key, but be general).
  {
    std::vector<uint64_t> a, b;
    auto pack = [](const Key& k) { return (uint64_t(k.x) << 32) | (uint64_t(k.y) << 16) | k.z; };
    for (size_t i = j; i < model.size(); ++i) a.push_back(pack(model[i]));
    for (size_t i = j; i < octo.size(); ++i) b.push_back(pack(octo[i]));
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    std::vector<uint64_t> da, db;
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(da));
    std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(db));
    r.only_model = da.size();
    r.only_octomap = db.size();
  }
  r.index = j;
  r.tol = tolerance(frac_w, seg.length);
  if (j == 0) {  // different origin voxel: never explained
    r.kind = DiffKind::kUnexplained;
    r.gap = std::numeric_limits<double>::infinity();
    return r;
  }
  const Key v = model[j - 1];
  const uint16_t vk[3] = {v.x, v.y, v.z};
  // Exit parameter of voxel k along axis i (infinite for a zero axis).
  auto exit_t = [&](int i, long double key) -> long double {
    if (seg.d[i] == 0) return std::numeric_limits<long double>::infinity();
    const long double border = (key - 32768.0L) + (seg.d[i] > 0 ? 1.0L : 0.0L);
    return (border - seg.uo[i]) / seg.d[i];
  };
  long double t[3];
  for (int i = 0; i < 3; ++i) t[i] = exit_t(i, vk[i]);
  const double inf = std::numeric_limits<double>::infinity();
  // Order gap between the crossings of axes a and b out of v.
  auto gap_order = [&](int a, int b) {
    if (!std::isfinite(static_cast<double>(t[a])) || !std::isfinite(static_cast<double>(t[b]))) return inf;
    const long double w = 1.0L / std::fabs(seg.d[a]) + 1.0L / std::fabs(seg.d[b]);
    return static_cast<double>(std::fabs(t[a] - t[b]) / w);
  };
  // Guard gap after stepping axis c out of v: distance of the end point from the exit border
  // of the voxel entered.
  auto gap_guard = [&](int c) {
    long double key[3] = {static_cast<long double>(vk[0]), static_cast<long double>(vk[1]),
                          static_cast<long double>(vk[2])};
    key[c] += seg.d[c] > 0 ? 1 : -1;
    long double tmin = std::numeric_limits<long double>::infinity();
    int ax = 0;
    for (int i = 0; i < 3; ++i) {
      const long double ti = exit_t(i, key[i]);
      if (ti < tmin) {
        tmin = ti;
        ax = i;
      }
    }
    return static_cast<double>(std::fabs(tmin - 1.0L) * std::fabs(seg.d[ax]));
  };
  // The axis a sequence stepped at position j (-1: it ended there).
  auto axis_of = [&](const std::vector<Key>& ks) {
    if (j >= ks.size()) return -1;
    const Key& k = ks[j];
    if (k.x != v.x) return 0;
    if (k.y != v.y) return 1;
    return 2;
  };
  const int am = axis_of(model), ao = axis_of(octo);
  double g_order = inf, g_guard = inf;
  if (am >= 0 && ao >= 0) {
    g_order = am == ao ? inf : gap_order(am, ao);
  } else {
    // One walk ended at j: it stepped the other's axis and stopped on the guard, or it
    // stepped another axis (to the end key, or then stopped on the guard).
    const int other = am >= 0 ? am : ao;
    g_guard = gap_guard(other);
    for (int c = 0; c < 3; ++c)
      if (c != other && seg.d[c] != 0) g_order = std::min(g_order, gap_order(c, other));
  }
  (void)end_key;
  if (g_order <= g_guard) {
    r.gap = g_order;
    r.kind = g_order <= r.tol ? DiffKind::kOrder : DiffKind::kUnexplained;
  } else {
    r.gap = g_guard;
    r.kind = g_guard <= r.tol ? DiffKind::kGuard : DiffKind::kUnexplained;
  }
  r.exact_tie = r.gap == 0;
  return r;
}

// One ray of the model against OctoMap's cast of the same point (octomap_cast): the first
// disagreement, in this order, or how the free-key sequences compare.
enum class RayOutcome {
  kTooLong,         // OctoMap's KeyRay would overflow: not compared
  kRejectMismatch,  // one side rejected the point, the other cast it
  kRejected,        // both rejected it
  kTruncMismatch,   // beyond max range on one side only
  kEndMismatch,     // end key, or the truncated end point's float bits, differ
  kHitMismatch,     // hit on one side only, or at another key
  kIdentical,       // same free keys in the same order, same hit
  kDiffers,         // free keys differ: see diff (near-tie or unexplained)
};

struct RayComparison {
  RayOutcome outcome = RayOutcome::kIdentical;
  Diff diff;             // kDiffers: the classification
  double length = 0;     // kDiffers: the segment's length in voxels
  // Every outcome but the mismatches is explained; kDiffers only if diff is a near-tie.
  bool explained() const {
    switch (outcome) {
      case RayOutcome::kTooLong:
      case RayOutcome::kRejected:
      case RayOutcome::kIdentical: return true;
      case RayOutcome::kDiffers: return diff.kind != DiffKind::kUnexplained;
      default: return false;
    }
  }
};

// model_result/info/voxels: RayCasterModel::cast of the point from origin o (float32) at voxel
// scale `scale`; ref: octomap_cast of the same point. *free receives the model's free keys
// (when the outcome is kIdentical or kDiffers).
inline RayComparison compare_ray(RayResult model_result, const RayInfo& info, const std::vector<RayVoxel>& voxels,
                                 const RefRay& ref, const float o[3], float scale, unsigned frac_w,
                                 std::vector<Key>* free) {
  RayComparison c;
  free->clear();
  if (ref.too_long) {
    c.outcome = RayOutcome::kTooLong;
    return c;
  }
  const bool model_rej = model_result != RayResult::kCast;
  if (model_rej != ref.rejected) {
    c.outcome = RayOutcome::kRejectMismatch;
    return c;
  }
  if (model_rej) {
    c.outcome = RayOutcome::kRejected;
    return c;
  }
  if (info.truncated != ref.truncated) {
    c.outcome = RayOutcome::kTruncMismatch;
    return c;
  }
  if (!(info.end_key == ref.end_key) ||
      (info.truncated && (info.end[0] != f32_bits(ref.end.x()) || info.end[1] != f32_bits(ref.end.y()) ||
                          info.end[2] != f32_bits(ref.end.z())))) {
    c.outcome = RayOutcome::kEndMismatch;
    return c;
  }
  bool model_hit = false;
  for (const RayVoxel& v : voxels) {
    if (v.hit) model_hit = true;
    else free->push_back(v.key);
  }
  if (model_hit != ref.hit || (model_hit && !(voxels.back().key == ref.end_key))) {
    c.outcome = RayOutcome::kHitMismatch;
    return c;
  }
  if (*free == ref.keys) return c;
  const float e[3] = {f32_from_bits(info.end[0]), f32_from_bits(info.end[1]), f32_from_bits(info.end[2])};
  const Segment seg = make_segment(o, e, scale);
  c.outcome = RayOutcome::kDiffers;
  c.length = seg.length;
  c.diff = classify(seg, frac_w, *free, ref.keys, ref.end_key);
  return c;
}

inline std::string keys_to_string(const std::vector<Key>& ks, size_t from, size_t n) {
  std::string s;
  for (size_t i = from; i < ks.size() && i < from + n; ++i) {
    if (!s.empty()) s += " ";
    s += "(" + std::to_string(ks[i].x) + "," + std::to_string(ks[i].y) + "," + std::to_string(ks[i].z) + ")";
  }
  if (from + n < ks.size()) s += " ...";
  return s;
}

}  // namespace omu::raycmp
