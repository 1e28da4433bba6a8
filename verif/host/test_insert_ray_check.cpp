// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::check_insert_ray (harness/src/check/sim_check.cpp): the accelerator's map against the
// tree OctoMap's own insertRay builds from the same points. Here the map is the bit-exact
// model's (the RTL equals it: test_top, omu-sim); the system tests and omu-sim run the same
// check on the map read back from the RTL. The check must pass on real scans with every
// difference explained by a near-tie ray, and must fail on a changed, missing or extra leaf,
// on refused updates, and over its cap.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "data.h"
#include "omu/check/sim_check.h"
#include "omu/ref/octomap_ref.h"

namespace {

using omu::InsertRayCheck;
using omu::Leaf;
using omu::Mirror;

constexpr unsigned kRows = 65536;  // scan.dat at 0.1 m needs more than the RTL default

struct ModelMap {
  std::vector<Leaf> leaves;
  uint64_t nodes = 0;
};

// The first n points of each scan of a file (scan.dat or .graph, omu::ref::load_scans; 0 = all)
// through a Mirror that keeps the insertRay tree; the model's map as leaves.
ModelMap run_scan(Mirror& m, const std::string& path, double res, double max_range, size_t n,
                  const omu::InsertRayOptions& opt = {}) {
  omu::MapConfig cfg;
  cfg.resolution = res;
  cfg.max_range = max_range;
  m.configure(cfg);
  m.keep_insert_ray_tree(opt);
  for (const auto& s : omu::ref::load_scans(path)) {
    m.set_origin(s.origin.x(), s.origin.y(), s.origin.z());
    for (size_t i = 0; i < s.points.size() && (n == 0 || i < n); ++i)
      m.point(s.points[i].x(), s.points[i].y(), s.points[i].z());
  }
  ModelMap r;
  r.nodes = m.model().core().stats([&](const Leaf& l) { r.leaves.push_back(l); }).nodes;
  return r;
}

TEST(InsertRayCheck, RealScanDifferencesAreAllNearTieRays) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  // (0.1 m without a range limit needs more rows per PE than a test should allocate.)
  for (const auto& [res, mr] : std::vector<std::pair<double, double>>{{0.2, -1.0}, {0.2, 10.0}, {0.1, 10.0}}) {
    {
      SCOPED_TRACE(testing::Message() << "res " << res << " max range " << mr);
      Mirror m(kRows);
      const ModelMap run = run_scan(m, dat, res, mr, 0);
      const InsertRayCheck c = omu::check_insert_ray(m, run.leaves, run.nodes);
      std::printf("[insertRay] scan.dat %.2f m, max range %g: %s\n", res, mr, c.summary().c_str());
      EXPECT_TRUE(c.ok()) << c.summary();
      EXPECT_TRUE(c.done);
      EXPECT_EQ(c.rays.compared, 88206u);  // every point of scan.dat is cast by both
      EXPECT_EQ(c.rays.unexplained, 0u);
      EXPECT_EQ(c.unexplained_differences, 0u);
      EXPECT_EQ(c.explained_differences, c.differences);
      EXPECT_GT(c.leaves_compared, 2 * run.leaves.size() - 1);
      EXPECT_EQ(c.rays.listed.size(), c.rays.differing);
      // Without a differing ray the two maps are the same tree.
      if (c.rays.differing == 0) {
        EXPECT_EQ(c.differences, 0u);
        EXPECT_EQ(c.ref_nodes, c.hw_nodes);
      }
    }
  }
}

// The shared real data sets (skipped without them, a failure with CI=true): 3DTK's three
// registered scans at 0.2 m with a 30 m range, 7-Scenes' ten frames at 0.05 m.
void expect_explained(const std::string& what, const Mirror& m, const ModelMap& run) {
  const InsertRayCheck c = omu::check_insert_ray(m, run.leaves, run.nodes);
  std::printf("[insertRay] %s: %s\n", what.c_str(), c.summary().c_str());
  EXPECT_TRUE(c.ok()) << c.summary();
  EXPECT_EQ(c.unexplained_differences, 0u);
  EXPECT_GT(c.rays.compared, 100000u);
}

TEST(InsertRayCheck, Shared3dtkScans) {
  OMU_REQUIRE_DATA(g, omu::tb::DataSet::kShared, "3dtk_dat/3dtk_dat_3scans_registered.graph");
  Mirror m(kRows);
  expect_explained("3DTK 3 scans 0.2 m, 30 m", m, run_scan(m, g, 0.2, 30.0, 0));
}

TEST(InsertRayCheck, Shared7ScenesFrames) {
  OMU_REQUIRE_DATA(g, omu::tb::DataSet::kShared, "7scenes_tsdf_fusion/7scenes_10frames_sub4.graph");
  Mirror m(kRows);
  expect_explained("7-Scenes 10 frames 0.05 m", m, run_scan(m, g, 0.05, -1.0, 0));
}

// A leaf changed, removed or added where no differing ray went: an unexplained difference.
TEST(InsertRayCheck, FailsOnAChangedMissingOrExtraLeaf) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  Mirror m(kRows);
  const ModelMap run = run_scan(m, dat, 0.2, -1.0, 3000);
  const InsertRayCheck base = omu::check_insert_ray(m, run.leaves, run.nodes);
  ASSERT_TRUE(base.ok()) << base.summary();
  ASSERT_EQ(base.differences, 0u) << "the first 3000 points of scan.dat have no differing ray at 0.2 m";
  ASSERT_GT(run.leaves.size(), 100u);
  const size_t i = run.leaves.size() / 2;
  {
    std::vector<Leaf> ls = run.leaves;
    ls[i].lo = static_cast<int16_t>(ls[i].lo + 1);
    const InsertRayCheck c = omu::check_insert_ray(m, ls, run.nodes);
    EXPECT_FALSE(c.ok());
    EXPECT_EQ(c.unexplained_differences, 1u) << c.summary();
  }
  {
    std::vector<Leaf> ls = run.leaves;
    ls.erase(ls.begin() + static_cast<long>(i));
    const InsertRayCheck c = omu::check_insert_ray(m, ls, run.nodes);
    EXPECT_FALSE(c.ok());
    EXPECT_EQ(c.unexplained_differences, 1u) << c.summary();
  }
  {
    std::vector<Leaf> ls = run.leaves;
    ls.push_back(Leaf{omu::Key{100, 100, 100}, 16, 0});  // far outside the scan
    const InsertRayCheck c = omu::check_insert_ray(m, ls, run.nodes);
    EXPECT_FALSE(c.ok());
    EXPECT_EQ(c.unexplained_differences, 1u) << c.summary();
  }
}

// Differing rays over the cap fail the check even when every one is a near-tie.
TEST(InsertRayCheck, FailsOverTheCap) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  Mirror m(kRows);
  omu::InsertRayOptions opt;
  opt.max_differing_ray_rate = 0.0;
  opt.max_listed = 2;
  const ModelMap run = run_scan(m, dat, 0.2, -1.0, 0, opt);
  const InsertRayCheck c = omu::check_insert_ray(m, run.leaves, run.nodes);
  ASSERT_GT(c.rays.differing, 2u) << "scan.dat at 0.2 m has 5 near-tie rays (docs/ray_caster.md)";
  EXPECT_TRUE(c.over_cap());
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(c.rays.unexplained, 0u);
  EXPECT_EQ(c.rays.listed.size(), 2u);
}

// Updates the accelerator refused (memory full) make the maps incomparable: not done, not ok.
TEST(InsertRayCheck, RefusedUpdatesAreNotComparable) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  Mirror m(64);
  const ModelMap run = run_scan(m, dat, 0.2, -1.0, 3000);
  ASSERT_GT(m.refused_updates(), 0u);
  const InsertRayCheck c = omu::check_insert_ray(m, run.leaves, run.nodes);
  EXPECT_FALSE(c.done);
  EXPECT_FALSE(c.ok());
  EXPECT_NE(c.not_done_reason.find("refused"), std::string::npos) << c.not_done_reason;
}

// configure() and clear_map() start the insertRay tree again, with the map.
TEST(InsertRayCheck, ClearMapStartsAgain) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  Mirror m(kRows);
  run_scan(m, dat, 0.2, -1.0, 500);
  ASSERT_EQ(m.insert_ray_rays().points, 500u);
  m.clear_map();
  EXPECT_EQ(m.insert_ray_rays().points, 0u);
  ASSERT_NE(m.insert_ray_tree(), nullptr);
  EXPECT_EQ(m.insert_ray_tree()->size(), 0u);
  const InsertRayCheck c = omu::check_insert_ray(m, {}, 0);
  EXPECT_TRUE(c.ok()) << c.summary();
  EXPECT_FALSE(Mirror(kRows).has_insert_ray_tree());
  EXPECT_FALSE(omu::check_insert_ray(Mirror(kRows), {}, 0).done);
}

}  // namespace
