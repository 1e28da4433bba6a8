// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Tests of omu_ref, the OctoMap reference library: loaders on the real datasets and on broken
// files, the ray-semantics update stream against OctoMap's own ray casting, exact parameters,
// determinism, queries and the leaf comparison.
#include <gtest/gtest.h>
#include <octomap/ScanGraph.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "data.h"
#include "omu/ref/octomap_ref.h"

namespace {

using omu::Key;
using omu::ref::Reference;
using omu::ref::Scan;
using omu::ref::VoxelUpdate;


// A file under the shared data sets, or return from the test (skipped, or failed with CI=true:
// verif/common/data.h).
#define REQUIRE_SHARED(var, rel) OMU_REQUIRE_DATA(var, omu::tb::DataSet::kShared, rel)
// The embedded scan, which scan_dat() and applied() load: first line of every test using them.
#define REQUIRE_SCAN_DAT() OMU_REQUIRE_DATA(scan_dat_path_, omu::tb::DataSet::kRepo, "scan.dat.bz2")

std::string repo_scan_dat() { return omu::tb::data_dir(omu::tb::DataSet::kRepo) + "/scan.dat.bz2"; }

// Loaded once: the embedded scan (88,206 points).
const std::vector<Scan>& scan_dat() {
  static const std::vector<Scan> s = omu::ref::load_scan_dat(repo_scan_dat());
  return s;
}

class TempDir {
 public:
  TempDir() {
    std::string t = testing::TempDir() + "omu_ref_XXXXXX";
    std::vector<char> buf(t.begin(), t.end());
    buf.push_back('\0');
    if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
    dir_ = buf.data();
  }
  ~TempDir() {
    for (const auto& f : files_) std::remove(f.c_str());
    rmdir(dir_.c_str());
  }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string p = dir_ + "/" + name;
    std::ofstream(p, std::ios::binary) << bytes;
    files_.push_back(p);
    return p;
  }
  std::string path(const std::string& name) { return dir_ + "/" + name; }

 private:
  std::string dir_;
  std::vector<std::string> files_;
};

// A small ScanGraph (2 nodes, rotated pose, 1 edge) serialised by OctoMap itself.
std::string small_graph_bytes() {
  octomap::ScanGraph g;
  auto* a = new octomap::Pointcloud();
  a->push_back(1.0f, 2.0f, 3.0f);
  a->push_back(-0.5f, 0.25f, 4.0f);
  auto* b = new octomap::Pointcloud();
  b->push_back(2.0f, 0.0f, 0.0f);
  g.addNode(a, octomap::pose6d(0.5, -1.0, 0.25, 0.1, -0.2, 0.3));
  g.addNode(b, octomap::pose6d(1.0, 0.0, 0.0, 0.0, 0.0, 1.5707963));
  g.connectPrevious();
  std::ostringstream os;
  g.writeBinary(os);
  return os.str();
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no exception)";
}

#define EXPECT_ERROR(expr, ...)                                              \
  do {                                                                      \
    const std::string msg_ = error_of([&] { (void)(expr); });               \
    for (const std::string& part_ : std::vector<std::string>{__VA_ARGS__}) \
      EXPECT_NE(msg_.find(part_), std::string::npos)                        \
          << "message \"" << msg_ << "\" lacks \"" << part_ << "\"";        \
  } while (0)

// ---------------------------------------------------------------------------------------------
// Loaders
// ---------------------------------------------------------------------------------------------

TEST(Loaders, EmbeddedScanDat) {
  REQUIRE_SCAN_DAT();
  const auto& s = scan_dat();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].points.size(), 88206u);
  EXPECT_EQ(s[0].origin, octomap::point3d(0, 0, 0));
  // First line of the file, parsed as float.
  EXPECT_EQ(s[0].points[0], octomap::point3d(-0.0434742f, -4.82982f, 0.499645f));
  octomap::point3d lo(1e9, 1e9, 1e9), hi(-1e9, -1e9, -1e9);
  for (const auto& p : s[0].points)
    for (int i = 0; i < 3; ++i) lo(i) = std::min(lo(i), p(i)), hi(i) = std::max(hi(i), p(i));
  // PROVENANCE.md: x -0.08..27.2, y -15.1..16.5, z -1.0..10.1.
  EXPECT_NEAR(lo.x(), -0.08, 0.01);
  EXPECT_NEAR(hi.x(), 27.2, 0.05);
  EXPECT_NEAR(lo.y(), -15.1, 0.05);
  EXPECT_NEAR(hi.y(), 16.5, 0.05);
  EXPECT_NEAR(lo.z(), -1.0, 0.05);
  EXPECT_NEAR(hi.z(), 10.1, 0.05);
}

TEST(Loaders, SharedScanDatEqualsEmbedded) {
  REQUIRE_SCAN_DAT();
  REQUIRE_SHARED(p, "octomap/scan.dat.bz2");
  const auto s = omu::ref::load_scans(p);
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(s[0].points.size(), scan_dat()[0].points.size());
  for (size_t i = 0; i < s[0].points.size(); ++i) ASSERT_EQ(s[0].points[i], scan_dat()[0].points[i]) << i;
}

TEST(Loaders, SphericalScanGraph) {
  REQUIRE_SHARED(p, "octomap/spherical_scan.graph");
  const auto s = omu::ref::load_graph(p);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].points.size(), 10201u);
  EXPECT_NEAR(s[0].origin.x(), 1.0, 1e-6);
  EXPECT_NEAR(s[0].origin.y(), 0.0, 1e-6);
  EXPECT_NEAR(s[0].origin.z(), -0.5, 1e-6);
  // A sphere of radius 4.01 m around the sensor (test_scans.cpp).
  for (const auto& q : s[0].points) ASSERT_NEAR((q - s[0].origin).norm(), 4.01, 1e-3);
}

TEST(Loaders, ThreeDtkGraph) {
  REQUIRE_SHARED(p, "3dtk_dat/3dtk_dat_3scans_registered.graph");
  const auto s = omu::ref::load_graph(p);
  ASSERT_EQ(s.size(), 3u);
  for (const auto& sc : s) EXPECT_EQ(sc.points.size(), 81360u);
  const double t[3][3] = {{0, 0, 0}, {1.568, 0.036, -0.091}, {3.378, 0.081, -0.157}};
  for (int i = 0; i < 3; ++i)
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(s[i].origin(a), t[i][a], 1e-3) << "node " << i << " axis " << a;
  const auto first = omu::ref::load_graph(p, 1);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].points.size(), 81360u);
}

TEST(Loaders, SevenScenesGraph) {
  REQUIRE_SHARED(p, "7scenes_tsdf_fusion/7scenes_10frames_sub4.graph");
  const auto s = omu::ref::load_graph(p);
  ASSERT_EQ(s.size(), 10u);
  size_t total = 0;
  for (const auto& sc : s) {
    EXPECT_GE(sc.points.size(), 15284u);
    EXPECT_LE(sc.points.size(), 17775u);
    total += sc.points.size();
    // Kinect depth 0.80-3.98 m: every point is within ~5.2 m of its camera.
    for (const auto& q : sc.points) ASSERT_LT((q - sc.origin).norm(), 5.5);
  }
  EXPECT_EQ(total, 169980u);
}

TEST(Loaders, GraphWorldFrameMatchesOctomap) {
  TempDir tmp;
  const std::string p = tmp.write("small.graph", small_graph_bytes());
  const auto s = omu::ref::load_graph(p);
  ASSERT_EQ(s.size(), 2u);
  octomap::ScanGraph g;
  ASSERT_TRUE(g.readBinary(p));
  size_t i = 0;
  for (auto it = g.begin(); it != g.end(); ++it, ++i) {
    const octomap::pose6d& pose = (*it)->pose;
    ASSERT_EQ(s[i].points.size(), (*it)->scan->size());
    for (size_t j = 0; j < s[i].points.size(); ++j) EXPECT_EQ(s[i].points[j], pose.transform((*(*it)->scan)[j]));
    EXPECT_NEAR((s[i].origin - pose.trans()).norm(), 0.0, 1e-6);
  }
}

TEST(LoaderErrors, MissingFile) {
  TempDir tmp;
  const std::string p = tmp.path("does_not_exist.graph");
  EXPECT_ERROR(omu::ref::load_graph(p), p, "cannot open");
  EXPECT_ERROR(omu::ref::load_scan_dat(tmp.path("nope.dat")), "nope.dat", "cannot open");
  EXPECT_ERROR(omu::ref::load_scan_dat(tmp.path("nope.dat.bz2")), "nope.dat.bz2", "cannot open");
}

TEST(LoaderErrors, EmptyFile) {
  TempDir tmp;
  EXPECT_ERROR(omu::ref::load_graph(tmp.write("e.graph", "")), "e.graph", "empty");
  EXPECT_ERROR(omu::ref::load_scan_dat(tmp.write("e.dat", "")), "e.dat", "empty");
  EXPECT_ERROR(omu::ref::load_scan_dat(tmp.write("blank.dat", "\n  \n\n")), "blank.dat", "no points");
  // A graph with 0 nodes and 0 edges is well formed but holds no scan.
  EXPECT_ERROR(omu::ref::load_graph(tmp.write("zero.graph", std::string(8, '\0'))), "zero.graph", "empty");
}

TEST(LoaderErrors, TruncatedGraph) {
  TempDir tmp;
  const std::string g = small_graph_bytes();
  ASSERT_NO_THROW(omu::ref::load_graph(tmp.write("ok.graph", g)));
  // Cut inside the node count, a point, a pose, the node id, the edge count and the last edge.
  for (size_t cut : {size_t(2), size_t(4 + 4 + 10), size_t(4 + 4 + 2 * 28 + 40), size_t(4 + 4 + 2 * 28 + 64 + 2),
                     g.size() - 80 - 2, g.size() - 1}) {
    const std::string p = tmp.write("cut" + std::to_string(cut) + ".graph", g.substr(0, cut));
    EXPECT_ERROR(omu::ref::load_graph(p), p, "truncated");
  }
  // Trailing bytes and a corrupt vector length tag are malformed.
  const std::string trail = tmp.write("trail.graph", g + "xyz");
  EXPECT_ERROR(omu::ref::load_graph(trail), trail, "trailing");
  std::string bad = g;
  bad[8] = 7;  // length tag of the first point
  const std::string tag = tmp.write("tag.graph", bad);
  EXPECT_ERROR(omu::ref::load_graph(tag), tag, "malformed", "length tag");
  // A node count that cannot fit.
  std::string huge = g;
  huge[3] = 0x7f;
  const std::string h = tmp.write("huge.graph", huge);
  EXPECT_ERROR(omu::ref::load_graph(h), h, "node count");
}

TEST(LoaderErrors, TruncatedRealGraph) {
  REQUIRE_SHARED(p, "octomap/spherical_scan.graph");
  std::ifstream in(p, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TempDir tmp;
  const std::string t = tmp.write("sphere_cut.graph", bytes.substr(0, bytes.size() / 2));
  EXPECT_ERROR(omu::ref::load_graph(t), t, "truncated");
}

TEST(LoaderErrors, MalformedScanDat) {
  TempDir tmp;
  const std::string ok = tmp.write("ok.dat", "1 2 3\n\n4.5 -6e-1\t7\r\n");
  const auto s = omu::ref::load_scan_dat(ok);
  ASSERT_EQ(s[0].points.size(), 2u);
  EXPECT_EQ(s[0].points[1], octomap::point3d(4.5f, -0.6f, 7.0f));
  EXPECT_ERROR(omu::ref::load_scan_dat(tmp.write("a.dat", "1 2 3\n1 2 x\n")), "a.dat", "line 2");
  EXPECT_ERROR(omu::ref::load_scan_dat(tmp.write("b.dat", "1 2 3\n4 5 6\n7 8\n")), "b.dat", "line 3");
  EXPECT_ERROR(omu::ref::load_scan_dat(tmp.write("c.dat", "1 2 3 4\n")), "c.dat", "line 1", "more than 3");
  EXPECT_ERROR(omu::ref::load_scan_dat(tmp.write("d.dat", "NODE 0 0 0 0 0 0\n1 2 3\n")), "d.dat", "line 1");
  EXPECT_ERROR(omu::ref::load_scan_dat(tmp.write("e.dat", "1,2,3\n")), "e.dat", "line 1");
  EXPECT_ERROR(omu::ref::load_scan_dat(tmp.write("f.dat.bz2", "this is not bzip2")), "f.dat.bz2", "bzip2");
}

// ---------------------------------------------------------------------------------------------
// Ray semantics
// ---------------------------------------------------------------------------------------------

TEST(RayUpdates, MatchesDirectComputeRayKeys) {
  REQUIRE_SCAN_DAT();
  const auto& scans = scan_dat();
  omu::ref::RayStats st;
  const auto ups = omu::ref::ray_updates(scans, 0.2, 0, -1, 0, &st);
  // Direct: computeRayKeys per point, misses then the endpoint hit.
  octomap::OcTree tree(0.2);
  octomap::KeyRay ray;
  size_t misses = 0, hits = 0, pos = 0;
  bool order_ok = true;
  for (const auto& p : scans[0].points) {
    ASSERT_TRUE(tree.computeRayKeys(scans[0].origin, p, ray));
    misses += ray.size();
    for (const auto& k : ray) {
      order_ok = order_ok && pos < ups.size() && !ups[pos].hit && ups[pos].key == Key{k[0], k[1], k[2]};
      ++pos;
    }
    const octomap::OcTreeKey e = tree.coordToKey(p);
    order_ok = order_ok && pos < ups.size() && ups[pos].hit && ups[pos].key == Key{e[0], e[1], e[2]};
    ++pos;
    ++hits;
  }
  EXPECT_TRUE(order_ok);
  EXPECT_EQ(ups.size(), misses + hits);
  EXPECT_EQ(st.points, 88206u);
  EXPECT_EQ(st.rejected, 0u);
  EXPECT_EQ(st.rays, 88206u);
  EXPECT_EQ(st.hits, hits);
  EXPECT_EQ(st.misses, misses);
  EXPECT_EQ(st.emitted, ups.size());
  EXPECT_FALSE(st.limited);
}

TEST(RayUpdates, OctantFilterAndLimit) {
  REQUIRE_SCAN_DAT();
  const auto& scans = scan_dat();
  const auto all = omu::ref::ray_updates(scans, 0.2, 0, -1, 0);
  size_t sum = 0;
  for (int o = 0; o < 8; ++o) {
    omu::ref::RayStats st;
    const auto part = omu::ref::ray_updates(scans, 0.2, 0, o, 0, &st);
    std::vector<VoxelUpdate> expect;
    for (const auto& u : all)
      if (omu::child_index(u.key, 0) == unsigned(o)) expect.push_back(u);
    EXPECT_EQ(part, expect) << "octant " << o;
    EXPECT_EQ(st.misses + st.hits, all.size());
    sum += part.size();
  }
  EXPECT_EQ(sum, all.size());

  omu::ref::RayStats st;
  const auto first = omu::ref::ray_updates(scans, 0.2, 0, -1, 1000, &st);
  ASSERT_EQ(first.size(), 1000u);
  EXPECT_TRUE(st.limited);
  EXPECT_TRUE(std::equal(first.begin(), first.end(), all.begin()));
}

// The set view of the ray stream equals OctoMap's own insertPointCloud update sets (scan
// semantics: occupied wins), with and without a max range.
TEST(RayUpdates, SetsMatchOctomapComputeUpdate) {
  REQUIRE_SCAN_DAT();
  const auto& scans = scan_dat();
  for (double maxrange : {-1.0, 10.0}) {
    omu::ref::RayStats st;
    const auto ups = omu::ref::ray_updates(scans, 0.2, maxrange, -1, 0, &st);
    std::set<std::tuple<int, int, int>> free_set, occ_set;
    for (const auto& u : ups) (u.hit ? occ_set : free_set).insert({u.key.x, u.key.y, u.key.z});
    for (const auto& k : occ_set) free_set.erase(k);

    octomap::OcTree tree(0.2);
    octomap::KeySet free_cells, occupied_cells;
    tree.computeUpdate(scans[0].points, scans[0].origin, free_cells, occupied_cells, maxrange);
    std::set<std::tuple<int, int, int>> f2, o2;
    for (const auto& k : free_cells) f2.insert({k[0], k[1], k[2]});
    for (const auto& k : occupied_cells) o2.insert({k[0], k[1], k[2]});
    EXPECT_EQ(free_set, f2) << "maxrange " << maxrange;
    EXPECT_EQ(occ_set, o2) << "maxrange " << maxrange;
    if (maxrange > 0) {
      EXPECT_GT(st.truncated, 0u);
      EXPECT_EQ(st.hits, st.rays - st.truncated);
    }
  }
}

TEST(RayUpdates, MaxRangeAndInvalidPoints) {
  Scan s;
  s.origin = octomap::point3d(0.05f, 0.05f, 0.05f);
  s.points.push_back(10.05f, 0.05f, 0.05f);    // 10 m along +x: truncated at 5 m
  s.points.push_back(2.05f, 0.05f, 0.05f);     // normal
  s.points.push_back(NAN, 0.0f, 0.0f);         // rejected
  s.points.push_back(0.0f, INFINITY, 0.0f);    // rejected
  s.points.push_back(1e6f, 0.0f, 0.0f);        // outside the key range at 0.2 m
  omu::ref::RayStats st;
  const auto ups = omu::ref::ray_updates({s}, 0.2, 5.0, -1, 0, &st);
  EXPECT_EQ(st.points, 5u);
  EXPECT_EQ(st.rejected, 2u);  // NaN, Inf
  EXPECT_EQ(st.rays, 3u);
  EXPECT_EQ(st.truncated, 2u);  // the 1e6 m point is beyond max range: its ray ends at 5 m, valid
  EXPECT_EQ(st.hits, 1u);
  // Truncated ray: keys 32768 .. 32792 along x (0.05 .. 5.05 m, end voxel excluded), no hit.
  // Normal ray: 32768 .. 32777 then the hit at 32778. Then the 1e6 m point, truncated like the first.
  ASSERT_EQ(ups.size(), 25u + 10u + 1u + 25u);
  for (size_t i = 0; i < 25; ++i) {
    EXPECT_EQ(ups[i].key, (Key{uint16_t(32768 + i), 32768, 32768})) << i;
    EXPECT_EQ(ups[36 + i], ups[i]) << i;
  }
  for (size_t i = 0; i < 35; ++i) EXPECT_FALSE(ups[i].hit) << i;
  EXPECT_TRUE(ups[35].hit);
  EXPECT_EQ(ups[35].key, (Key{32778, 32768, 32768}));
  // Without a max range the first point gives a hit and the 1e6 m point is rejected.
  const auto ups2 = omu::ref::ray_updates({s}, 0.2, 0, -1, 0, &st);
  EXPECT_EQ(st.rejected, 3u);
  EXPECT_EQ(st.hits, 2u);
  EXPECT_EQ(st.truncated, 0u);
  EXPECT_EQ(ups2.size(), 50u + 1u + 10u + 1u);
  // An origin outside the key range rejects every point.
  s.origin = octomap::point3d(0, 0, 1e7f);
  EXPECT_TRUE(omu::ref::ray_updates({s}, 0.2, 0, -1, 0, &st).empty());
  EXPECT_EQ(st.rejected, 5u);
}

// ---------------------------------------------------------------------------------------------
// Reference
// ---------------------------------------------------------------------------------------------

TEST(Reference, OctomapDefaultsEqualFreshOcTree) {
  const octomap::OcTree fresh(0.2);
  const Reference r = Reference::octomap_defaults(0.2);
  EXPECT_EQ(r.hit_log(), fresh.getProbHitLog());
  EXPECT_EQ(r.miss_log(), fresh.getProbMissLog());
  EXPECT_EQ(r.clamp_min_log(), fresh.getClampingThresMinLog());
  EXPECT_EQ(r.clamp_max_log(), fresh.getClampingThresMaxLog());
  EXPECT_EQ(r.occ_thres_log(), fresh.getOccupancyThresLog());
  EXPECT_NEAR(r.hit_log(), 0.847298, 1e-6);
  EXPECT_NEAR(r.miss_log(), -0.405465, 1e-6);
  EXPECT_NEAR(r.clamp_min_log(), -2.000028, 1e-6);
  EXPECT_NEAR(r.clamp_max_log(), 3.511031, 1e-6);
  EXPECT_EQ(r.occ_thres_log(), 0.0f);
  EXPECT_DOUBLE_EQ(r.resolution(), 0.2);
}

TEST(Reference, QuantizedParametersAreExact) {
  omu::PeParams p;
  p.hit = 3470;
  p.miss = -1661;
  p.clamp_min = -8192;
  p.clamp_max = 14381;
  p.occ_thres = 0;
  const Reference r = Reference::quantized(0.2, p);
  EXPECT_EQ(r.hit_log(), 3470 / 4096.0f);
  EXPECT_EQ(r.miss_log(), -1661 / 4096.0f);
  EXPECT_EQ(r.clamp_min_log(), -2.0f);
  EXPECT_EQ(r.clamp_max_log(), 14381 / 4096.0f);
  EXPECT_EQ(r.occ_thres_log(), 0.0f);
  // A sweep over the whole s3.12 range (every 97th value, plus the extremes).
  int swept = 0;
  for (int v = -32768; v <= 32767; v += (v < 32767 - 97 ? 97 : 1), ++swept) {
    omu::PeParams q;
    q.hit = int16_t(std::abs(v) > 32767 ? 32767 : std::abs(v));
    q.miss = int16_t(-std::abs(v) < -32768 ? -32768 : -std::abs(v));
    q.clamp_min = int16_t(std::min(v, 0) - (v == -32768 ? 0 : 1));
    q.clamp_max = int16_t(std::max(v, 0));
    q.occ_thres = int16_t(v);
    const Reference rq = Reference::quantized(0.1, q);
    ASSERT_EQ(rq.hit_log(), q.hit / 4096.0f) << v;
    ASSERT_EQ(rq.miss_log(), q.miss / 4096.0f) << v;
    ASSERT_EQ(rq.clamp_min_log(), q.clamp_min / 4096.0f) << v;
    ASSERT_EQ(rq.clamp_max_log(), q.clamp_max / 4096.0f) << v;
    ASSERT_EQ(rq.occ_thres_log(), q.occ_thres / 4096.0f) << v;
  }
  EXPECT_GT(swept, 600);
  // Values the probability setters cannot reproduce (logodds(probability(f)) != f for tiny and
  // large |f|) are still set exactly.
  const Reference odd(0.2, 1e-7f, -3e-8f, -30.5f, 26.3130951f, 1e-9f);
  EXPECT_EQ(odd.hit_log(), 1e-7f);
  EXPECT_EQ(odd.miss_log(), -3e-8f);
  EXPECT_EQ(odd.clamp_min_log(), -30.5f);
  EXPECT_EQ(odd.clamp_max_log(), 26.3130951f);
  EXPECT_EQ(odd.occ_thres_log(), 1e-9f);
  EXPECT_THROW(Reference(0.2, -0.1f, -0.4f, -2.0f, 3.5f, 0.0f), std::invalid_argument);
  EXPECT_THROW(Reference(0.2, 0.8f, -0.4f, 2.0f, -3.5f, 0.0f), std::invalid_argument);
}

omu::PeParams test_params() {
  // OctoMap's defaults rounded to s3.12 (what omu::default_params() is specified to give).
  omu::PeParams p;
  p.hit = int16_t(std::lround(octomap::logodds(0.7) * 4096));
  p.miss = int16_t(std::lround(octomap::logodds(0.4) * 4096));
  p.clamp_min = int16_t(std::lround(octomap::logodds(0.1192) * 4096));
  p.clamp_max = int16_t(std::lround(octomap::logodds(0.971) * 4096));
  p.occ_thres = 0;
  return p;
}

std::vector<std::tuple<Key, int, float>> leaves_of(const Reference& r, int octant = -1) {
  std::vector<std::tuple<Key, int, float>> v;
  r.for_each_leaf([&](const Key& k, int d, float lo) { v.emplace_back(k, d, lo); }, octant);
  return v;
}

// The embedded scan's busiest octant, applied once and shared by the tests below.
struct Applied {
  int octant = -1;
  std::vector<VoxelUpdate> ups;
  Reference ref = Reference::quantized(0.2, test_params());
};
const Applied& applied() {
  static const Applied a = [] {
    Applied x;
    size_t best = 0;
    const auto all = omu::ref::ray_updates(scan_dat(), 0.2, 0, -1, 0);
    size_t count[8] = {};
    for (const auto& u : all) ++count[omu::child_index(u.key, 0)];
    for (int o = 0; o < 8; ++o)
      if (count[o] > best) best = count[o], x.octant = o;
    for (const auto& u : all)
      if (int(omu::child_index(u.key, 0)) == x.octant) x.ups.push_back(u);
    x.ref.apply(x.ups);
    return x;
  }();
  return a;
}

TEST(Reference, SameStreamTwiceGivesIdenticalTrees) {
  REQUIRE_SCAN_DAT();
  const Applied& a = applied();
  Reference again = Reference::quantized(0.2, test_params());
  again.apply(a.ups);
  EXPECT_EQ(again.size(), a.ref.size());
  EXPECT_EQ(again.leaves(), a.ref.leaves());
  EXPECT_TRUE(leaves_of(again) == leaves_of(a.ref));
  std::ostringstream o1, o2;
  a.ref.tree().write(o1);
  again.tree().write(o2);
  EXPECT_EQ(o1.str(), o2.str());  // .ot: every node's float log-odds, bit for bit
  // clear() empties it; reapplying gives the same tree again.
  again.clear();
  EXPECT_EQ(again.size(), 0u);
  again.apply(a.ups);
  std::ostringstream o3;
  again.tree().write(o3);
  EXPECT_EQ(o1.str(), o3.str());
}

TEST(Reference, QuantizedValuesStayOnTheFixedPointGrid) {
  REQUIRE_SCAN_DAT();
  const Applied& a = applied();
  ASSERT_GT(a.ref.leaves(), 1000u);
  size_t off_grid = 0;
  a.ref.for_each_leaf([&](const Key&, int, float lo) {
    const float scaled = lo * 4096.0f;
    if (scaled != std::nearbyint(scaled)) ++off_grid;
  });
  EXPECT_EQ(off_grid, 0u);
}

TEST(Reference, NodeCountsAndLeafKeys) {
  REQUIRE_SCAN_DAT();
  const Applied& a = applied();
  uint64_t nodes = 0, leaves = 0;
  for (int o = 0; o < 8; ++o) {
    const auto s = a.ref.octant_stats(o);
    EXPECT_EQ(s.nodes, s.inner + s.leaves);
    nodes += s.nodes;
    leaves += s.leaves;
    EXPECT_EQ(leaves_of(a.ref, o).size(), s.leaves) << o;
    if (o != a.octant) {
      EXPECT_EQ(s.nodes, 0u) << o;
    }
  }
  EXPECT_EQ(nodes + 1, a.ref.size());  // + OctoMap's root
  EXPECT_EQ(leaves, a.ref.leaves());
  for (const auto& [k, d, lo] : leaves_of(a.ref)) {
    ASSERT_GE(d, 1);
    ASSERT_LE(d, 16);
    const uint16_t low = uint16_t((1u << (16 - d)) - 1u);
    ASSERT_EQ(k.x & low, 0) << d;
    ASSERT_EQ(k.y & low, 0) << d;
    ASSERT_EQ(k.z & low, 0) << d;
  }
}

TEST(Reference, QueryMatchesSearch) {
  REQUIRE_SCAN_DAT();
  const Applied& a = applied();
  const octomap::OcTree& t = a.ref.tree();
  // Every leaf, queried at its first and last voxel, is found at its depth with its value.
  for (const auto& [k, d, lo] : leaves_of(a.ref)) {
    const uint16_t span = uint16_t((1u << (16 - d)) - 1u);
    for (const Key& q : {k, Key{uint16_t(k.x + span), uint16_t(k.y + span), uint16_t(k.z + span)}}) {
      const auto r = a.ref.query(q);
      ASSERT_EQ(r.depth, d);
      ASSERT_EQ(r.lo, lo);
      ASSERT_EQ(r.status, lo >= 0.0f ? omu::kTagOccupied : omu::kTagFree);
    }
  }
  // Keys around the updates (hit and unknown alike) agree with OcTree::search.
  size_t unknown = 0, i = 0;
  for (const auto& u : a.ups) {
    if (i++ % 37) continue;
    for (int dx : {-3, 0, 5}) {
      const Key q{uint16_t(u.key.x + dx), uint16_t(u.key.y - dx), u.key.z};
      const auto r = a.ref.query(q);
      const octomap::OcTreeNode* n = t.search(octomap::OcTreeKey(q.x, q.y, q.z));
      if (!n) {
        ASSERT_EQ(r.status, omu::kTagUnknown);
        ASSERT_GE(r.depth, 1);
        ++unknown;
      } else {
        ASSERT_EQ(r.lo, n->getLogOdds());
        ASSERT_EQ(r.status, t.isNodeOccupied(n) ? omu::kTagOccupied : omu::kTagFree);
      }
    }
  }
  // Another octant is unknown at depth 1; an empty tree is unknown at depth 0.
  const Key far{uint16_t(a.octant & 1 ? 0 : 65535), uint16_t(a.octant & 2 ? 0 : 65535),
                uint16_t(a.octant & 4 ? 0 : 65535)};
  EXPECT_EQ(a.ref.query(far).status, omu::kTagUnknown);
  EXPECT_EQ(a.ref.query(far).depth, 1);
  const Reference empty = Reference::octomap_defaults(0.2);
  EXPECT_EQ(empty.query(far).status, omu::kTagUnknown);
  EXPECT_EQ(empty.query(far).depth, 0);
}

// ---------------------------------------------------------------------------------------------
// compare_leaves
// ---------------------------------------------------------------------------------------------

std::vector<omu::Leaf> dut_leaves_of(const Reference& r, int octant) {
  std::vector<omu::Leaf> v;
  r.for_each_leaf(
      [&](const Key& k, int d, float lo) { v.push_back({k, d, int16_t(std::lround(lo * 4096.0f))}); }, octant);
  return v;
}

TEST(CompareLeaves, SelfMatchAndPlantedMismatches) {
  REQUIRE_SCAN_DAT();
  const Applied& a = applied();
  const int o = a.octant;
  const uint64_t nodes = a.ref.octant_stats(o).nodes;
  const int16_t thres = test_params().occ_thres;
  auto leaves = dut_leaves_of(a.ref, o);
  ASSERT_GT(leaves.size(), 100u);

  auto r = omu::ref::compare_leaves(a.ref, o, leaves, nodes, thres);
  EXPECT_TRUE(r.ok()) << r.summary();
  EXPECT_EQ(r.leaves_compared, leaves.size());
  EXPECT_EQ(r.ref_nodes, nodes);
  EXPECT_EQ(r.max_abs_logodds_diff, 0.0);
  EXPECT_TRUE(r.first_mismatches.empty());

  // An empty octant against an empty DUT also matches.
  const int other = (o + 1) % 8;
  EXPECT_TRUE(omu::ref::compare_leaves(a.ref, other, {}, 0, thres).ok());

  // A value one LSB off, on the free side: an exact-value mismatch, not a class mismatch.
  size_t i_free = 0;
  while (!(leaves[i_free].lo < thres)) ++i_free;
  auto v = leaves;
  v[i_free].lo = int16_t(v[i_free].lo - 1);
  r = omu::ref::compare_leaves(a.ref, o, v, nodes, thres);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.exact_value_mismatches, 1u);
  EXPECT_EQ(r.class_mismatches, 0u);
  EXPECT_EQ(r.structure_mismatches, 0u);
  EXPECT_NEAR(r.max_abs_logodds_diff, 1.0 / 4096, 1e-12);
  ASSERT_EQ(r.first_mismatches.size(), 1u);
  EXPECT_NE(r.first_mismatches[0].find(omu::ref::to_string(v[i_free].key)), std::string::npos)
      << r.first_mismatches[0];

  // A flipped class.
  v = leaves;
  v[0].lo = v[0].lo >= thres ? int16_t(thres - 100) : int16_t(thres + 100);
  r = omu::ref::compare_leaves(a.ref, o, v, nodes, thres);
  EXPECT_EQ(r.class_mismatches, 1u);
  EXPECT_EQ(r.exact_value_mismatches, 1u);

  // A missing leaf, an extra leaf, a wrong depth, a node-count difference.
  v = leaves;
  v.erase(v.begin() + 3);
  r = omu::ref::compare_leaves(a.ref, o, v, nodes, thres);
  EXPECT_EQ(r.structure_mismatches, 1u);
  EXPECT_EQ(r.leaves_compared, leaves.size() - 1);
  EXPECT_NE(r.summary().find("ref-only"), std::string::npos) << r.summary();

  v = leaves;
  v.push_back(v[5]);
  r = omu::ref::compare_leaves(a.ref, o, v, nodes, thres);
  EXPECT_EQ(r.structure_mismatches, 1u);

  v = leaves;
  size_t i16 = 0;
  while (v[i16].depth != 16) ++i16;
  v[i16].depth = 15;
  r = omu::ref::compare_leaves(a.ref, o, v, nodes, thres);
  EXPECT_EQ(r.structure_mismatches, 1u);
  EXPECT_NE(r.summary().find("depth mismatch"), std::string::npos) << r.summary();

  r = omu::ref::compare_leaves(a.ref, o, leaves, nodes + 1, thres);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.structure_mismatches + r.class_mismatches + r.exact_value_mismatches, 0u);

  // Many mismatches: at most 10 are listed.
  v = leaves;
  for (auto& l : v) l.lo = int16_t(l.lo + 1);
  r = omu::ref::compare_leaves(a.ref, o, v, nodes, thres);
  EXPECT_EQ(r.exact_value_mismatches, leaves.size());
  EXPECT_EQ(r.first_mismatches.size(), 10u);
}

}  // namespace
