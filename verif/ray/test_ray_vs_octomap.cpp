// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::RayCasterModel (the bit-exact model of rtl/ray/omu_ray_caster.sv) against OctoMap's own
// computeRayKeys + coordToKeyChecked + the max-range rule of computeUpdate, on millions of
// random rays by category and on every ray of the real scans. Prints, per category/dataset:
// rays compared, identical rays, differing keys, and the class of every difference (see
// ray_compare.h). Fails on any reject / end-key / truncation / hit difference, on any
// difference the near-tie classifier does not explain, and when the rate of differing rays
// exceeds the bound documented in docs/ray_caster.md.
//
// Environment:
//   OMU_SEED=<n>          seed of the random categories (printed)
//   OMU_RAY_RAYS=<n>      total random rays at 0.2 m (default 2000000; a bench: 50000000)
//   OMU_RAY_FRACW=<n>     model FracW (default kRayFracW, the RTL default); rate bounds are
//                         only enforced for the default
//   OMU_RAY_TIE=<0|1|2>   model tie rule (TieRule), default 1 (kLargerDeltaFirst)
//   OMU_RAY_EXAMPLES=<n>  examples printed per category (default 3)
//   OMU_DATA=<dir>        the shared datasets (3DTK, 7-Scenes, spherical_scan): verif/common/data.h
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "omu/ref/octomap_ref.h"
#include "omu/model/ray_model.h"
#include "omu/check/ray_compare.h"
#include "ray_gen.h"
#include "tb.h"

using omu::Key;
using omu::RayCasterModel;
using omu::RayConfig;
using omu::RayInfo;
using omu::RayPoint;
using omu::RayResult;
using omu::RayVoxel;
using omu::f32_bits;
using omu::f32_from_bits;
namespace rt = omu::raytest;
namespace rc = omu::raycmp;
using rt::Cat;
using rt::CatSpec;
using rt::kCats;
using rt::make_ray;
using rt::Rng;

namespace {

uint64_t env_u64(const char* name, uint64_t fallback) {
  const char* v = std::getenv(name);
  return (v && *v) ? std::strtoull(v, nullptr, 0) : fallback;
}

unsigned model_frac_w() { return static_cast<unsigned>(env_u64("OMU_RAY_FRACW", omu::kRayFracW)); }
omu::TieRule model_tie() { return static_cast<omu::TieRule>(env_u64("OMU_RAY_TIE", 1)); }
bool default_model() { return model_frac_w() == omu::kRayFracW && model_tie() == omu::TieRule::kLargerDeltaFirst; }

// ---------------------------------------------------------------------------------------------
// Statistics of one category / dataset
// ---------------------------------------------------------------------------------------------
struct Stats {
  std::string name;
  uint64_t points = 0;         // points offered
  uint64_t rejected = 0;       // rejected by both (same decision)
  uint64_t too_long = 0;       // longer than OctoMap's KeyRay buffer: not compared
  uint64_t compared = 0;       // rays cast by both
  uint64_t truncated = 0;      // of those: beyond max range
  uint64_t identical = 0;      // of those: the same key sequence and the same hit
  uint64_t keys_octomap = 0, keys_model = 0;  // free keys
  uint64_t only_model = 0, only_octomap = 0;
  uint64_t order = 0, guard = 0, unexplained = 0, exact_ties = 0;
  uint64_t reject_mismatch = 0, end_mismatch = 0, trunc_mismatch = 0, hit_mismatch = 0;
  double max_gap_over_tol = 0;  // over the explained differences
  double seconds = 0;
  std::vector<std::string> examples;

  uint64_t differing() const { return compared - identical; }
  double diff_ray_rate() const { return compared ? double(differing()) / double(compared) : 0.0; }
  double diff_key_rate() const {
    const uint64_t all = keys_octomap + keys_model;
    return all ? double(only_model + only_octomap) / double(all) : 0.0;
  }
  void add(const Stats& o) {
    points += o.points;
    rejected += o.rejected;
    too_long += o.too_long;
    compared += o.compared;
    truncated += o.truncated;
    identical += o.identical;
    keys_octomap += o.keys_octomap;
    keys_model += o.keys_model;
    only_model += o.only_model;
    only_octomap += o.only_octomap;
    order += o.order;
    guard += o.guard;
    unexplained += o.unexplained;
    exact_ties += o.exact_ties;
    reject_mismatch += o.reject_mismatch;
    end_mismatch += o.end_mismatch;
    trunc_mismatch += o.trunc_mismatch;
    hit_mismatch += o.hit_mismatch;
    max_gap_over_tol = std::max(max_gap_over_tol, o.max_gap_over_tol);
    seconds += o.seconds;
  }
};

void print_header() {
  std::printf("[ray] %-28s %9s %9s %9s %8s %10s %9s %12s %7s %7s %6s %6s %7s %6s\n", "category", "points", "rejected",
              "compared", "trunc", "identical%", "diffrays", "diffkeys%", "order", "guard", "exact", "unexpl",
              "gap/tol", "sec");
}

void print_stats(const Stats& s) {
  std::printf("[ray] %-28s %9llu %9llu %9llu %8llu %10.5f %9llu %12.7f %7llu %7llu %6llu %6llu %7.3f %6.2f\n",
              s.name.c_str(), (unsigned long long)s.points, (unsigned long long)s.rejected,
              (unsigned long long)s.compared, (unsigned long long)s.truncated,
              s.compared ? 100.0 * double(s.identical) / double(s.compared) : 100.0,
              (unsigned long long)s.differing(), 100.0 * s.diff_key_rate(), (unsigned long long)s.order,
              (unsigned long long)s.guard, (unsigned long long)s.exact_ties, (unsigned long long)s.unexplained,
              s.max_gap_over_tol, s.seconds);
  if (s.reject_mismatch || s.end_mismatch || s.trunc_mismatch || s.hit_mismatch || s.too_long)
    std::printf("[ray] %-28s mismatches: reject %llu end-key %llu truncation %llu hit %llu; too long for OctoMap %llu\n",
                s.name.c_str(), (unsigned long long)s.reject_mismatch, (unsigned long long)s.end_mismatch,
                (unsigned long long)s.trunc_mismatch, (unsigned long long)s.hit_mismatch,
                (unsigned long long)s.too_long);
  for (const std::string& e : s.examples) std::printf("[ray]   %s\n", e.c_str());
  std::fflush(stdout);
}

// ---------------------------------------------------------------------------------------------
// One ray through both
// ---------------------------------------------------------------------------------------------
class Comparer {
 public:
  Comparer(double res, float max_range)
      : tree_(res), model_(model_frac_w(), model_tie()), max_range_(max_range) {
    scale_ = static_cast<float>(1.0 / res);
    exact_scale_ = static_cast<double>(scale_) == 1.0 / res;
    cfg_.scale = f32_bits(scale_);
    cfg_.max_range = f32_bits(max_range);
  }
  bool exact_scale() const { return exact_scale_; }
  float scale() const { return scale_; }

  void set_max_range(float m) {
    max_range_ = m;
    cfg_.max_range = f32_bits(m);
  }

  void ray(const float o[3], const float p[3], Stats& st, size_t max_examples = env_u64("OMU_RAY_EXAMPLES", 3)) {
    ++st.points;
    for (int i = 0; i < 3; ++i) cfg_.origin[i] = f32_bits(o[i]);
    RayPoint pt;
    for (int i = 0; i < 3; ++i) pt.p[i] = f32_bits(p[i]);
    out_.clear();
    RayInfo info;
    const RayResult res = model_.cast(cfg_, pt, &out_, &info);
    const octomap::point3d origin(o[0], o[1], o[2]), point(p[0], p[1], p[2]);
    // OctoMap: max range > 0 is a limit (the model treats NaN, <= 0 and +Inf as none; +Inf
    // behaves the same in OctoMap, NaN is not generated here).
    rc::octomap_cast(tree_, origin, point, max_range_ > 0 ? double(max_range_) : -1.0, keyray_, &ref_);
    const rc::RayComparison c = rc::compare_ray(res, info, out_, ref_, o, scale_, model_.frac_w(), &free_);
    switch (c.outcome) {
      case rc::RayOutcome::kTooLong: ++st.too_long; return;
      case rc::RayOutcome::kRejectMismatch:
        ++st.reject_mismatch;
        note(st, max_examples + 5, "reject mismatch", o, p);
        return;
      case rc::RayOutcome::kRejected: ++st.rejected; return;
      default: break;
    }
    ++st.compared;
    if (info.truncated) ++st.truncated;
    switch (c.outcome) {
      case rc::RayOutcome::kTruncMismatch:
        ++st.trunc_mismatch;
        note(st, max_examples + 5, "truncation mismatch", o, p);
        return;
      case rc::RayOutcome::kEndMismatch:
        ++st.end_mismatch;
        note(st, max_examples + 5, "end-key / new_end mismatch", o, p);
        return;
      case rc::RayOutcome::kHitMismatch:
        ++st.hit_mismatch;
        note(st, max_examples + 5, "hit mismatch", o, p);
        return;
      default: break;
    }
    st.keys_model += free_.size();
    st.keys_octomap += ref_.keys.size();
    if (c.outcome == rc::RayOutcome::kIdentical) {
      ++st.identical;
      return;
    }
    const rc::Diff& d = c.diff;
    st.only_model += d.only_model;
    st.only_octomap += d.only_octomap;
    if (d.exact_tie) ++st.exact_ties;
    switch (d.kind) {
      case rc::DiffKind::kOrder: ++st.order; break;
      case rc::DiffKind::kGuard: ++st.guard; break;
      default: ++st.unexplained; break;
    }
    if (d.kind != rc::DiffKind::kUnexplained) st.max_gap_over_tol = std::max(st.max_gap_over_tol, d.gap / d.tol);
    const bool show = st.examples.size() < max_examples || (d.kind == rc::DiffKind::kUnexplained && st.examples.size() < max_examples + 5);
    if (show) {
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    "%s at key #%zu, gap %.3g voxel (tol %.3g)%s: o=(%.9g,%.9g,%.9g) p=(%.9g,%.9g,%.9g) "
                    "len %.2f vox",
                    rc::to_string(d.kind), d.index, d.gap, d.tol, d.exact_tie ? " [exact tie]" : "", o[0], o[1],
                    o[2], p[0], p[1], p[2], c.length);
      std::string s = buf;
      const size_t from = d.index > 1 ? d.index - 2 : 0;
      s += "\n[ray]       model:   " + rc::keys_to_string(free_, from, 6);
      s += "\n[ray]       octomap: " + rc::keys_to_string(ref_.keys, from, 6);
      st.examples.push_back(s);
    }
  }

 private:
  void note(Stats& st, size_t max, const char* what, const float o[3], const float p[3]) {
    if (st.examples.size() >= max) return;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s: o=(%.9g,%.9g,%.9g) p=(%.9g,%.9g,%.9g) bits p=(%08x,%08x,%08x)", what,
                  o[0], o[1], o[2], p[0], p[1], p[2], f32_bits(p[0]), f32_bits(p[1]), f32_bits(p[2]));
    st.examples.push_back(buf);
  }

  octomap::OcTree tree_;
  octomap::KeyRay keyray_;
  RayCasterModel model_;
  float scale_;
  bool exact_scale_;
  float max_range_;
  RayConfig cfg_;
  std::vector<RayVoxel> out_;
  std::vector<Key> free_;
  rc::RefRay ref_;
};

// Hard checks (every configuration) and the documented rate bound (default model only).
void check(const Stats& s, double max_diff_ray_rate, bool exact_scale = true) {
  print_stats(s);
  EXPECT_EQ(s.unexplained, 0u) << s.name << ": differences not explained by a near-tie";
  if (exact_scale) {
    EXPECT_EQ(s.reject_mismatch, 0u) << s.name;
    EXPECT_EQ(s.end_mismatch, 0u) << s.name;
    EXPECT_EQ(s.trunc_mismatch, 0u) << s.name;
    EXPECT_EQ(s.hit_mismatch, 0u) << s.name;
  }
  if (default_model()) {
    EXPECT_LE(s.diff_ray_rate(), max_diff_ray_rate)
        << s.name << ": " << s.differing() << " of " << s.compared << " rays differ (bound "
        << max_diff_ray_rate * 100 << " %)";
  }
}

// ---------------------------------------------------------------------------------------------
// Random ray categories
// ---------------------------------------------------------------------------------------------
void run_random(double res, uint64_t total, uint64_t seed, const std::vector<double>& bounds, Stats* all) {
  Comparer cmp(res, 0.0f);
  ASSERT_TRUE(cmp.exact_scale()) << "1/res must be exact in float32 for these tests";
  Rng rng(seed);
  size_t ci = 0;
  for (const CatSpec& c : kCats) {
    Stats st;
    char name[64];
    std::snprintf(name, sizeof name, "%.2fm %s", res, c.name);
    st.name = name;
    const uint64_t n = std::max<uint64_t>(1000, static_cast<uint64_t>(double(total) * c.share));
    float o[3], p[3], mr;
    const auto t0 = std::chrono::steady_clock::now();
    for (uint64_t i = 0; i < n; ++i) {
      make_ray(c.cat, rng, cmp.scale(), o, p, &mr);
      cmp.set_max_range(mr);
      cmp.ray(o, p, st);
    }
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    check(st, bounds[ci++]);
    all->add(st);
  }
}

// Bounds on the differing-ray rate per category (kCats order) and for all categories together,
// per resolution: about 2x the worst rate measured over three seeds (docs/ray_caster.md). The
// rates grow with the ray length in voxels (about 4x per halving of the voxel size): OctoMap's
// float32 direction moves its line by ~L * 2^-24 voxels, the model's by < 2^-FracW.
struct Bounds {
  double res;
  std::vector<double> cat;
  double all;
};
const Bounds kBounds[] = {
    {0.2, {0.002, 0.0005, 0.0025, 0.45, 0.001, 0.0001, 0.30, 0.004}, 0.10},
    {0.1, {0.008, 0.002, 0.006, 0.45, 0.0025, 0.0001, 0.60, 0.015}, 0.10},
    {0.05, {0.025, 0.005, 0.015, 0.46, 0.008, 0.0001, 0.75, 0.035}, 0.11},
};
const Bounds& bounds_for(double res) {
  for (const Bounds& b : kBounds)
    if (b.res == res) return b;
  throw std::invalid_argument("no bounds for this resolution");
}

TEST(RayVsOctomap, RandomRays02) {
  const uint64_t seed = omu::tb::seed(0x5eed0001);
  const uint64_t total = env_u64("OMU_RAY_RAYS", 2000000);
  std::printf("[ray] %llu random rays at 0.2 m, model FracW %u tie rule %d\n", (unsigned long long)total,
              model_frac_w(), int(model_tie()));
  print_header();
  Stats all;
  all.name = "0.20m all random";
  run_random(0.2, total, seed, bounds_for(0.2).cat, &all);
  check(all, bounds_for(0.2).all);
}

TEST(RayVsOctomap, RandomRays01And005) {
  const uint64_t seed = omu::tb::seed(0x5eed0002);
  const uint64_t total = env_u64("OMU_RAY_RAYS", 2000000) / 10;
  std::printf("[ray] %llu random rays each at 0.1 and 0.05 m\n", (unsigned long long)total);
  print_header();
  for (double res : {0.1, 0.05}) {
    Stats all;
    all.name = res == 0.1 ? "0.10m all random" : "0.05m all random";
    run_random(res, total, seed + (res == 0.1 ? 1 : 2), bounds_for(res).cat, &all);
    check(all, bounds_for(res).all);
  }
}

// ---------------------------------------------------------------------------------------------
// Real scans
// ---------------------------------------------------------------------------------------------
Stats run_scans(const std::string& label, const std::vector<omu::ref::Scan>& scans, double res, float max_range) {
  Comparer cmp(res, max_range);
  EXPECT_TRUE(cmp.exact_scale());
  Stats st;
  char name[96];
  std::snprintf(name, sizeof name, "%s %.2fm%s", label.c_str(), res, max_range > 0 ? " mr30" : "");
  st.name = name;
  const auto t0 = std::chrono::steady_clock::now();
  for (const omu::ref::Scan& s : scans) {
    const float o[3] = {s.origin.x(), s.origin.y(), s.origin.z()};
    for (size_t i = 0; i < s.points.size(); ++i) {
      const float p[3] = {s.points[i].x(), s.points[i].y(), s.points[i].z()};
      cmp.ray(o, p, st);
    }
  }
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

// Bound for the real scans: about 3x the worst measured rate (3DTK, 0.1 m: 0.096 %).
constexpr double kScanBound = 3e-3;

TEST(RayVsOctomap, ScanDat) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto scans = omu::ref::load_scan_dat(dat);
  print_header();
  for (double res : {0.2, 0.1, 0.05}) check(run_scans("scan.dat", scans, res, 0.0f), kScanBound);
}

TEST(RayVsOctomap, Scans3dtk) {
  OMU_REQUIRE_DATA(f, omu::tb::DataSet::kShared, "3dtk_dat/3dtk_dat_3scans_registered.graph");
  const auto scans = omu::ref::load_graph(f);
  print_header();
  for (double res : {0.2, 0.1}) check(run_scans("3dtk", scans, res, 30.0f), kScanBound);
}

TEST(RayVsOctomap, Scans7Scenes) {
  OMU_REQUIRE_DATA(f, omu::tb::DataSet::kShared, "7scenes_tsdf_fusion/7scenes_10frames_sub4.graph");
  const auto scans = omu::ref::load_graph(f);
  print_header();
  for (double res : {0.05, 0.1}) check(run_scans("7scenes", scans, res, 0.0f), kScanBound);
}

TEST(RayVsOctomap, SphericalScan) {
  OMU_REQUIRE_DATA(f, omu::tb::DataSet::kShared, "octomap/spherical_scan.graph");
  const auto scans = omu::ref::load_graph(f);
  print_header();
  for (double res : {0.2, 0.1, 0.05}) check(run_scans("spherical", scans, res, 0.0f), kScanBound);
}

// The reference's ray updates against OctoMap's own insertRay: one OcTree built with
// insertRay(origin, point, max_range) per point, in order, and one built by applying
// omu::ref::ray_updates with updateNode, both with the hardware's quantised parameters. The two
// must be the same tree node for node (structure, keys, depths) with bit-identical log-odds.
// (The Comparer above casts with computeRayKeys itself; this ties the stream the PE, core and
// top tests feed to OctoMap's own insertRay.)
TEST(RayVsOctomap, PerRayReferenceEqualsRayUpdates) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto scans = omu::ref::load_scan_dat(dat);
  for (double res : {0.2, 0.1})
    for (double mr : {-1.0, 10.0}) {
      SCOPED_TRACE(testing::Message() << "res " << res << " max range " << mr);
      omu::ref::Reference own = omu::ref::Reference::quantized(res, omu::default_params());
      omu::ref::Reference ref = omu::ref::Reference::quantized(res, omu::default_params());
      octomap::OcTree& t_own = own.tree();
      uint64_t inserted = 0, refused = 0;
      for (const auto& s : scans)
        for (size_t i = 0; i < s.points.size(); ++i) {
          if (t_own.insertRay(s.origin, s.points[i], mr)) ++inserted;
          else ++refused;
        }
      omu::ref::RayStats st;
      ref.apply(omu::ref::ray_updates(scans, res, mr, -1, 0, &st));
      const octomap::OcTree& t_ref = ref.tree();
      EXPECT_EQ(st.rays, inserted);
      EXPECT_EQ(st.rejected, refused);
      // Node for node, in the tree iterator's order (depth first, every inner node too).
      uint64_t nodes = 0, differ = 0;
      auto a = t_own.begin_tree(), ae = t_own.end_tree();
      auto b = t_ref.begin_tree(), be = t_ref.end_tree();
      for (; a != ae && b != be; ++a, ++b, ++nodes) {
        if (a.getDepth() == b.getDepth() && a.getKey() == b.getKey() && a->getLogOdds() == b->getLogOdds() &&
            t_own.nodeHasChildren(&*a) == t_ref.nodeHasChildren(&*b))
          continue;
        if (++differ <= 5)
          ADD_FAILURE() << "node " << nodes << ": insertRay depth " << a.getDepth() << " key (" << a.getKey()[0]
                        << "," << a.getKey()[1] << "," << a.getKey()[2] << ") log-odds " << a->getLogOdds()
                        << ", reference depth " << b.getDepth() << " key (" << b.getKey()[0] << ","
                        << b.getKey()[1] << "," << b.getKey()[2] << ") log-odds " << b->getLogOdds();
      }
      EXPECT_TRUE(a == ae && b == be) << "the trees have different node counts";
      EXPECT_EQ(differ, 0u);
      EXPECT_EQ(t_own.size(), t_ref.size());
      EXPECT_GT(nodes, 1000u);
      EXPECT_TRUE(t_own == t_ref) << "octomap::OcTree::operator== disagrees";
      std::printf("[ray] insertRay vs ray_updates, scan.dat %.1f m, max range %g: %llu rays (%llu refused), "
                  "%llu nodes, %llu differ\n",
                  res, mr, (unsigned long long)inserted, (unsigned long long)refused, (unsigned long long)nodes,
                  (unsigned long long)differ);
    }
}

}  // namespace
