// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::scangen: beam patterns, castRay returns on a synthetic corridor (exact ranges), seeded
// noise, trajectories through free space, .graph round trip through octomap::ScanGraph, presets,
// and one preset on the real FR-079 map.
#include <gtest/gtest.h>
#include <octomap/ScanGraph.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>
#include <unistd.h>

#include "data.h"
#include "omu/scangen/scangen.h"

namespace sg = omu::scangen;
using octomap::point3d;

namespace {

// A closed corridor at 0.1 m: floor voxels z in [-0.1, 0), ceiling [2.5, 2.6), side walls
// y in [-1.1, -1.0) and [1.0, 1.1), end walls x in [-0.1, 0) and [10, 10.1); free inside.
std::unique_ptr<octomap::OcTree> corridor() {
  auto t = std::make_unique<octomap::OcTree>(0.1);
  for (int ix = -1; ix <= 100; ++ix)
    for (int iy = -11; iy <= 10; ++iy)
      for (int iz = -1; iz <= 25; ++iz) {
        const bool wall = ix == -1 || ix == 100 || iy == -11 || iy == 10 || iz == -1 || iz == 25;
        t->updateNode(point3d(0.1f * ix + 0.05f, 0.1f * iy + 0.05f, 0.1f * iz + 0.05f), wall);
      }
  return t;
}

const octomap::OcTree& shared_corridor() {
  static const auto t = corridor();
  return *t;
}

std::string tmp_path(const std::string& name) {
  return ::testing::TempDir() + "omu_scangen_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace

TEST(ScanGen, BeamPatterns) {
  sg::Sensor s{sg::SensorKind::kTilting, 5, 180.0, 3, -30.0, 30.0, 10.0, 0.0};
  auto d = sg::beam_directions(s, 0);
  ASSERT_EQ(d.size(), 15u);
  for (const auto& v : d) EXPECT_NEAR(v.norm(), 1.0, 1e-6);
  // first tilt line, first beam: a = -90 deg -> straight to the right, whatever the tilt
  EXPECT_NEAR(d[0].y(), -1.0, 1e-6);
  // first line, middle beam: forward, pitched down 30 deg
  EXPECT_NEAR(d[2].x(), std::cos(M_PI / 6), 1e-6);
  EXPECT_NEAR(d[2].z(), -0.5, 1e-6);
  s.kind = sg::SensorKind::kSpherical;
  s.h_beams = 8;
  s.h_fov_deg = 360.0;
  d = sg::beam_directions(s, 0);
  ASSERT_EQ(d.size(), 24u);
  EXPECT_NEAR(d[0].x(), -std::cos(M_PI / 6), 1e-6);  // azimuth -180 deg, elevation -30 deg
  EXPECT_NEAR(d[1].z(), 0.0, 1e-6);                   // azimuth -180, elevation 0
  s.kind = sg::SensorKind::kPushbroom;
  s.v_beams = 181;
  s.v_min_deg = -90;
  s.v_max_deg = 90;
  const auto l = sg::beam_directions(s, 0), r = sg::beam_directions(s, 1);
  ASSERT_EQ(l.size(), 181u);
  EXPECT_NEAR(l[90].y(), 1.0, 1e-6);   // even scans look left
  EXPECT_NEAR(r[90].y(), -1.0, 1e-6);  // odd scans look right
  EXPECT_NEAR(l[0].z(), -1.0, 1e-6);
  EXPECT_NEAR(l[180].z(), 1.0, 1e-6);
  for (const auto& v : l) EXPECT_NEAR(v.x(), 0.0, 1e-6);
}

TEST(ScanGen, ExactRangesInACorridor) {
  const auto& map = shared_corridor();
  sg::Sensor s{sg::SensorKind::kPushbroom, 1, 0.0, 3, -90.0, 90.0, 20.0, 0.0};
  const sg::Pose pose{5.05, 0.05, 1.05, 0.0};
  const auto dirs = sg::beam_directions(s, 0);  // down, left, up
  sg::ScanStats st;
  const octomap::Pointcloud pc = sg::cast_scan(map, pose, dirs, s, 1, 0, &st);
  ASSERT_EQ(pc.size(), 3u);
  EXPECT_EQ(st.returns, 3u);
  EXPECT_NEAR(pc[0].z(), -1.051, 1e-4);  // floor top at z = 0
  EXPECT_NEAR(pc[1].y(), 0.951, 1e-4);   // left wall face at y = 1.0
  EXPECT_NEAR(pc[2].z(), 1.451, 1e-4);   // ceiling face at z = 2.5
  // forward (yaw 0) and backward (yaw pi) along the corridor: the end walls
  sg::Sensor f{sg::SensorKind::kSpherical, 1, 10.0, 1, 0.0, 0.0, 20.0, 0.0};
  const auto fw = sg::cast_scan(map, pose, sg::beam_directions(f, 0), f, 1, 0);
  ASSERT_EQ(fw.size(), 1u);
  EXPECT_NEAR(fw[0].x(), 4.951, 1e-4);
  const auto bw = sg::cast_scan(map, sg::Pose{5.05, 0.05, 1.05, M_PI}, sg::beam_directions(f, 0), f, 1, 0);
  ASSERT_EQ(bw.size(), 1u);
  EXPECT_NEAR(bw[0].x(), 5.051, 1e-4);  // in the sensor frame: forward
  // beyond the max range: no return
  f.max_range = 3.0;
  EXPECT_EQ(sg::cast_scan(map, pose, sg::beam_directions(f, 0), f, 1, 0).size(), 0u);
}

TEST(ScanGen, SeededNoise) {
  const auto& map = shared_corridor();
  sg::Sensor s{sg::SensorKind::kTilting, 91, 90.0, 41, -20.0, 20.0, 20.0, 0.0};
  const sg::Pose pose{5.05, 0.05, 1.05, 0.5};
  const auto dirs = sg::beam_directions(s, 0);
  const auto clean = sg::cast_scan(map, pose, dirs, s, 7, 3);
  s.noise_sigma = 0.05;
  const auto a = sg::cast_scan(map, pose, dirs, s, 7, 3);
  const auto b = sg::cast_scan(map, pose, dirs, s, 7, 3);
  const auto c = sg::cast_scan(map, pose, dirs, s, 8, 3);
  const auto d = sg::cast_scan(map, pose, dirs, s, 7, 4);
  ASSERT_EQ(clean.size(), dirs.size());
  ASSERT_EQ(a.size(), dirs.size());
  ASSERT_EQ(b.size(), a.size());
  size_t same_c = 0, same_d = 0;
  double sum = 0, sum2 = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x(), b[i].x());
    EXPECT_EQ(a[i].y(), b[i].y());
    EXPECT_EQ(a[i].z(), b[i].z());
    same_c += (i < c.size() && a[i].x() == c[i].x());
    same_d += (i < d.size() && a[i].x() == d[i].x());
    const double e = a[i].norm() - clean[i].norm();
    sum += e;
    sum2 += e * e;
  }
  EXPECT_LT(same_c, a.size() / 100);
  EXPECT_LT(same_d, a.size() / 100);
  const double n = double(a.size()), mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.005);
  EXPECT_NEAR(sd, 0.05, 0.005);
}

TEST(ScanGen, GaussianIsStandardNormal) {
  uint64_t st = sg::scan_seed(42, 0);
  double sum = 0, sum2 = 0;
  size_t in1 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double g = sg::gaussian(st);
    sum += g;
    sum2 += g * g;
    in1 += std::abs(g) < 1.0;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
  EXPECT_NEAR(double(in1) / n, 0.6827, 0.005);
  EXPECT_NE(sg::scan_seed(1, 0), sg::scan_seed(1, 1));
  EXPECT_NE(sg::scan_seed(1, 0), sg::scan_seed(2, 0));
}

TEST(ScanGen, TrajectoryThroughTheCorridor) {
  const auto& map = shared_corridor();
  sg::TrajectoryOptions o;
  o.scans = 20;
  o.sensor_height = 1.0;
  o.clearance = 0.5;
  sg::PathInfo info;
  const auto poses = sg::plan_trajectory(map, o, &info);
  ASSERT_EQ(poses.size(), 20u);
  EXPECT_GT(info.path_length, 7.5);  // the corridor is 10 m long, 0.5 m kept from the end walls
  EXPECT_LT(info.path_length, 10.0);
  EXPECT_GE(info.min_clearance, 0.5);
  for (const auto& p : poses) {
    EXPECT_LE(std::abs(p.y), 1.0 - 0.5 + 0.1) << p.x << " " << p.y;  // 0.2 m planning cells
    EXPECT_GE(p.x, 0.4);
    EXPECT_LE(p.x, 9.6);
    EXPECT_NEAR(p.z, 1.0, 1e-5);  // ground top at z = 0
    EXPECT_GT(std::abs(std::cos(p.yaw)), 0.9);  // along the corridor
    const auto* n = map.search(p.x, p.y, p.z);
    ASSERT_NE(n, nullptr);
    EXPECT_FALSE(map.isNodeOccupied(n));
  }
  // evenly spread: consecutive poses about path_length / scans apart
  EXPECT_NEAR(std::abs(poses[10].x - poses[9].x), info.path_length / 20, 0.15);
  // back and forth at a fixed spacing: the poses stay on the path and the heading turns round
  o.spacing = 1.0;
  o.scans = 30;
  const auto pp = sg::plan_trajectory(map, o);
  ASSERT_EQ(pp.size(), 30u);
  int forward = 0, backward = 0;
  for (const auto& p : pp) {
    EXPECT_GE(p.x, 0.4);
    EXPECT_LE(p.x, 9.6);
    (std::cos(p.yaw) > 0 ? forward : backward)++;
  }
  EXPECT_GT(forward, 5);
  EXPECT_GT(backward, 5);
  // too much clearance: no free space
  o.clearance = 2.0;
  EXPECT_THROW(sg::plan_trajectory(map, o), std::runtime_error);
}

TEST(ScanGen, GraphRoundTripThroughScanGraph) {
  const auto& map = shared_corridor();
  sg::Sensor s{sg::SensorKind::kSpherical, 36, 360.0, 5, -20.0, 20.0, 20.0, 0.0};
  std::vector<sg::Pose> poses{{2.05, 0.05, 1.05, 0.0}, {4.05, -0.25, 1.05, 0.3}, {6.05, 0.35, 1.05, -2.0}};
  std::vector<octomap::Pointcloud> scans, copy;
  for (size_t i = 0; i < poses.size(); ++i)
    scans.push_back(sg::cast_scan(map, poses[i], sg::beam_directions(s, int(i)), s, 5, int(i)));
  copy = scans;
  const std::string path = tmp_path("rt.graph");
  sg::write_graph(path, scans, poses);
  octomap::ScanGraph g;
  ASSERT_TRUE(g.readBinary(path));
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(std::distance(g.edges_begin(), g.edges_end()), 2);
  EXPECT_TRUE(g.edgeExists(0, 1));
  EXPECT_TRUE(g.edgeExists(1, 2));
  size_t i = 0;
  for (auto it = g.begin(); it != g.end(); ++it, ++i) {
    const auto& n = **it;
    ASSERT_EQ(n.scan->size(), copy[i].size());
    for (size_t j = 0; j < n.scan->size(); ++j) EXPECT_EQ((*n.scan)[j], copy[i][j]);
    EXPECT_NEAR(n.pose.trans().x(), poses[i].x, 1e-6);
    EXPECT_NEAR(n.pose.trans().y(), poses[i].y, 1e-6);
    EXPECT_NEAR(n.pose.yaw(), poses[i].yaw, 1e-6);
    // world points (as graph2tree maps them) lie on the map's surfaces: occupied voxels
    octomap::Pointcloud w(*n.scan);
    w.transform(n.pose);
    size_t occ = 0;
    for (const auto& p : w) {
      const auto* m = map.search(p);
      occ += m && map.isNodeOccupied(m);
    }
    EXPECT_GT(double(occ), 0.9 * double(w.size()));
  }
  const std::string sub = tmp_path("sub.graph");
  const size_t kept = sg::subset_graph(path, sub, 1, 3, 4);
  octomap::ScanGraph h;
  ASSERT_TRUE(h.readBinary(sub));
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(kept, (copy[1].size() + 3) / 4 + (copy[2].size() + 3) / 4);
  EXPECT_EQ((*(*h.begin())->scan)[1], copy[1][4]);
  EXPECT_THROW(sg::subset_graph(path, sub, 2, 5, 1), std::runtime_error);
  std::remove(path.c_str());
  std::remove(sub.c_str());
}

TEST(ScanGen, PresetsHaveThePapersShape) {
  auto f = sg::preset("fr079"), c = sg::preset("campus"), n = sg::preset("newcollege");
  ASSERT_TRUE(f && c && n);
  EXPECT_FALSE(sg::preset("nope"));
  EXPECT_EQ(f->traj.scans, 66);
  EXPECT_EQ(c->traj.scans, 81);
  EXPECT_EQ(n->traj.scans, 92361);
  EXPECT_EQ(f->sensor.kind, sg::SensorKind::kTilting);
  EXPECT_EQ(n->sensor.kind, sg::SensorKind::kPushbroom);
  // beams per scan near the paper's Table II points per scan (89 k, 248 k, 156) before misses
  EXPECT_NEAR(double(f->sensor.h_beams) * f->sensor.v_beams, 89e3, 2e3);
  EXPECT_GT(double(c->sensor.h_beams) * c->sensor.v_beams, 248e3);
  EXPECT_GT(n->sensor.v_beams, 156);
}

TEST(ScanGen, Fr079PresetOnTheRealMap) {
  OMU_REQUIRE_DATA(path, omu::tb::DataSet::kShared, "octomap_dataset_maps/fr_079.bt");
  const auto map = sg::load_map(path);
  auto p = *sg::preset("fr079");
  sg::PathInfo info;
  const auto poses = sg::plan_trajectory(*map, p.traj, &info);
  ASSERT_EQ(poses.size(), 66u);
  EXPECT_GT(info.path_length, 25.0);  // the corridor is ~40 m long
  for (const auto& q : poses) {
    const auto* n = map->search(q.x, q.y, q.z);
    ASSERT_NE(n, nullptr) << q.x << " " << q.y << " " << q.z;
    EXPECT_FALSE(map->isNodeOccupied(n));
  }
  sg::ScanStats st;
  const auto pc = sg::cast_scan(*map, poses[33], sg::beam_directions(p.sensor, 33), p.sensor, p.seed, 33, &st);
  EXPECT_GT(st.returns, st.beams * 8 / 10);  // indoors nearly every beam returns
  EXPECT_EQ(pc.size(), st.returns);
}
