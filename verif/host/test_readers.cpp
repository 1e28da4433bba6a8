// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The input readers (omu/io/readers.h): every format on real or generated files, and every bad
// input (missing, empty, truncated, malformed) giving a std::runtime_error that names the file
// and the problem.
#include <gtest/gtest.h>
#include <octomap/octomap_types.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "data.h"
#include "omu/ref/octomap_ref.h"
#include "omu/io/readers.h"
#include "sim_test_util.h"

namespace fs = std::filesystem;
using omu::PointScan;
using omu::test::expect_error;
using omu::test::TempDir;
using omu::test::write_file;

namespace {

PointScan sample_scan(size_t n, std::array<float, 3> origin = {0.5f, -1.25f, 0.75f}) {
  PointScan s;
  s.origin = origin;
  for (size_t i = 0; i < n; ++i) {
    const float a = 0.37f * float(i);
    s.points.push_back({3.0f + std::cos(a) * 1.7f, -2.0f + std::sin(a) * 2.3f, 0.1f * float(i % 17) - 0.4f});
  }
  return s;
}

void expect_same_points(const PointScan& a, const PointScan& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const float x = a.points[i][k], y = b.points[i][k];
      if (std::isnan(x)) {
        EXPECT_TRUE(std::isnan(y)) << "point " << i;
      } else {
        EXPECT_EQ(x, y) << "point " << i << " axis " << k;
      }
    }
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a.origin[k], b.origin[k]);
}

// -------------------------------------------------------------------------------------------
// Good input
// -------------------------------------------------------------------------------------------

TEST(Readers, FormatFromExtension) {
  EXPECT_EQ(omu::input_format("a/b.graph"), omu::InputFormat::kGraph);
  EXPECT_EQ(omu::input_format("x.PCD"), omu::InputFormat::kPcd);
  EXPECT_EQ(omu::input_format("x.ply"), omu::InputFormat::kPly);
  EXPECT_EQ(omu::input_format("seq.txt"), omu::InputFormat::kList);
  EXPECT_EQ(omu::input_format("seq.list"), omu::InputFormat::kList);
  EXPECT_EQ(omu::input_format("scan.dat"), omu::InputFormat::kScanDat);
  EXPECT_EQ(omu::input_format("scan.dat.bz2"), omu::InputFormat::kScanDat);
  EXPECT_EQ(omu::input_format("scan.xyz"), omu::InputFormat::kUnknown);
}

TEST(Readers, ScanRange) {
  auto r = omu::parse_scan_range("2:5");
  EXPECT_EQ(r.first, 2u);
  EXPECT_EQ(r.last, 5u);
  r = omu::parse_scan_range("3");
  EXPECT_EQ(r.first, 3u);
  EXPECT_EQ(r.last, 4u);
  r = omu::parse_scan_range(":2");
  EXPECT_EQ(r.first, 0u);
  EXPECT_EQ(r.last, 2u);
  r = omu::parse_scan_range("1:");
  EXPECT_EQ(r.first, 1u);
  EXPECT_EQ(r.last, std::numeric_limits<size_t>::max());
  for (const char* bad : {"", ":", "5:2", "2:2", "a:b", "-1:3", "1:2:3", "1.5"})
    EXPECT_THROW(omu::parse_scan_range(bad), std::invalid_argument) << bad;
}

TEST(Readers, EmbeddedScanDat) {
  size_t total = 0;
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto scans = omu::read_scans(dat, {}, &total);
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_EQ(total, 1u);
  EXPECT_EQ(scans[0].points.size(), 88206u);  // data/README.md
  EXPECT_EQ(scans[0].origin, (std::array<float, 3>{0, 0, 0}));
  const auto ref = omu::ref::load_scan_dat(dat);
  EXPECT_EQ(scans[0].points.back()[0], ref[0].points[88205].x());
}

TEST(Readers, SphericalScanGraph) {
  OMU_REQUIRE_DATA(g, omu::tb::DataSet::kShared, "octomap/spherical_scan.graph");
  size_t total = 0;
  const auto scans = omu::read_scans(g, {}, &total);
  const auto ref = omu::ref::load_graph(g);
  ASSERT_EQ(scans.size(), ref.size());
  EXPECT_EQ(total, ref.size());
  ASSERT_EQ(scans[0].points.size(), ref[0].points.size());
  for (size_t i = 0; i < ref[0].points.size(); i += 97) {
    EXPECT_EQ(scans[0].points[i][0], ref[0].points[i].x());
    EXPECT_EQ(scans[0].points[i][2], ref[0].points[i].z());
  }
  EXPECT_EQ(scans[0].origin[0], ref[0].origin.x());
  EXPECT_NE(scans[0].source.find("node 0"), std::string::npos);
  EXPECT_THROW(omu::read_scans(g, omu::parse_scan_range("1:")), std::runtime_error);  // 1 scan only
}

TEST(Readers, MultiScanGraphRange) {
  OMU_REQUIRE_DATA(g, omu::tb::DataSet::kShared, "3dtk_dat/3dtk_dat_3scans_registered.graph");
  size_t total = 0;
  const auto all = omu::read_scans(g, {}, &total);
  ASSERT_EQ(total, 3u);
  const auto mid = omu::read_scans(g, omu::parse_scan_range("1:2"));
  ASSERT_EQ(mid.size(), 1u);
  expect_same_points(mid[0], all[1]);
}

class PcdPly : public ::testing::TestWithParam<std::tuple<bool, bool>> {};  // (ply, binary)

TEST_P(PcdPly, RoundTripWithOriginAndNaN) {
  const auto [ply, binary] = GetParam();
  TempDir dir;
  PointScan s = sample_scan(500);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // NaN points pass through (the accelerator rejects them); PCL's ASCII PLY writer drops
  // all-NaN points and keeps 6 significant digits.
  if (!(ply && !binary)) s.points[7] = {nan, nan, nan};
  s.points[8][1] = nan;
  const std::string path = dir.path(std::string("scan") + (binary ? "_bin" : "_ascii") + (ply ? ".ply" : ".pcd"));
  if (ply)
    omu::write_ply(path, s, binary);
  else
    omu::write_pcd(path, s, binary);
  const auto got = omu::read_scans(path);
  ASSERT_EQ(got.size(), 1u);
  if (ply) s.origin = {0, 0, 0};  // a PLY stores no sensor origin
  if (ply && !binary) {
    ASSERT_EQ(got[0].points.size(), s.points.size());
    for (size_t i = 0; i < s.points.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        if (std::isnan(s.points[i][k]))
          EXPECT_TRUE(std::isnan(got[0].points[i][k]));
        else
          EXPECT_NEAR(got[0].points[i][k], s.points[i][k], 1e-5f * (1.0f + std::fabs(s.points[i][k])));
      }
    return;
  }
  expect_same_points(s, got[0]);
}

INSTANTIATE_TEST_SUITE_P(Formats, PcdPly,
                         ::testing::Combine(::testing::Bool(), ::testing::Bool()),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param) ? "Ply" : "Pcd") +
                                  (std::get<1>(info.param) ? "Binary" : "Ascii");
                         });

TEST(Readers, HandWrittenPcdAndPly) {
  TempDir dir;
  const std::string pcd = dir.path("h.pcd");
  write_file(pcd,
             "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
             "COUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 1 2 3 1 0 0 0\nPOINTS 3\nDATA ascii\n"
             "0.5 0.25 1\n-1 2 3.5\nnan nan nan\n");
  auto s = omu::read_pcd(pcd);
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.points[1], (std::array<float, 3>{-1.0f, 2.0f, 3.5f}));
  EXPECT_TRUE(std::isnan(s.points[2][0]));
  EXPECT_EQ(s.origin, (std::array<float, 3>{1.0f, 2.0f, 3.0f}));
  const std::string ply = dir.path("h.ply");
  write_file(ply,
             "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
             "end_header\n1 2 3\n4 5 6\n");
  s = omu::read_ply(ply);
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[1], (std::array<float, 3>{4.0f, 5.0f, 6.0f}));
  EXPECT_EQ(s.origin, (std::array<float, 3>{0.0f, 0.0f, 0.0f}));
}

TEST(Readers, ListFileWithPoses) {
  TempDir dir;
  const PointScan a = sample_scan(50, {0, 0, 0}), b = sample_scan(60, {0, 0, 0});
  fs::create_directories(dir.path("sub"));
  omu::write_pcd(dir.path("sub/a.pcd"), a, true);
  omu::write_ply(dir.path("b.ply"), b, true);
  // 90 degrees about z: (x, y, z) -> (-y, x, z).
  const double h = std::sqrt(0.5);
  write_file(dir.path("seq.txt"), "# path x y z qw qx qy qz\n\nsub/a.pcd 1 2 0.5 1 0 0 0\n" + dir.path("b.ply") +
                                      " -3 0 1 " + std::to_string(h) + " 0 0 " + std::to_string(h) + "\n");
  size_t total = 0;
  const auto scans = omu::read_scans(dir.path("seq.txt"), {}, &total);
  EXPECT_EQ(total, 2u);
  ASSERT_EQ(scans.size(), 2u);
  ASSERT_EQ(scans[0].points.size(), 50u);
  EXPECT_EQ(scans[0].origin, (std::array<float, 3>{1.0f, 2.0f, 0.5f}));
  EXPECT_EQ(scans[1].origin, (std::array<float, 3>{-3.0f, 0.0f, 1.0f}));
  for (size_t i = 0; i < 50; ++i) {
    EXPECT_FLOAT_EQ(scans[0].points[i][0], a.points[i][0] + 1.0f);
    EXPECT_FLOAT_EQ(scans[0].points[i][1], a.points[i][1] + 2.0f);
  }
  for (size_t i = 0; i < 60; ++i) {
    EXPECT_NEAR(scans[1].points[i][0], -b.points[i][1] - 3.0f, 1e-5);
    EXPECT_NEAR(scans[1].points[i][1], b.points[i][0], 1e-5);
    EXPECT_NEAR(scans[1].points[i][2], b.points[i][2] + 1.0f, 1e-5);
    // Exactly OctoMap's pose6d arithmetic (float32), as for .graph.
    const octomap::pose6d pose(octomath::Vector3(-3, 0, 1), octomath::Quaternion(float(h), 0, 0, float(h)));
    const auto w = pose.transform(octomath::Vector3(b.points[i][0], b.points[i][1], b.points[i][2]));
    EXPECT_EQ(scans[1].points[i][0], w.x());
  }
  // Only the selected entries are read.
  const auto second = omu::read_scans(dir.path("seq.txt"), omu::parse_scan_range("1"));
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].points.size(), 60u);
  EXPECT_NE(second[0].source.find("seq.txt:4"), std::string::npos) << second[0].source;
}

TEST(Readers, VoxelUpdates) {
  TempDir dir;
  write_file(dir.path("u.txt"), "# comment\n32768 32769 32770 hit\n\n  0 65535 12 miss\r\n");
  const auto u = omu::read_voxel_updates(dir.path("u.txt"));
  ASSERT_EQ(u.size(), 2u);
  EXPECT_EQ(u[0].key, (omu::Key{32768, 32769, 32770}));
  EXPECT_TRUE(u[0].hit);
  EXPECT_EQ(u[1].key, (omu::Key{0, 65535, 12}));
  EXPECT_FALSE(u[1].hit);
}

// -------------------------------------------------------------------------------------------
// Bad input: each case names the file and the problem.
// -------------------------------------------------------------------------------------------

TEST(ReadersBadInput, Missing) {
  for (const char* ext : {".graph", ".pcd", ".ply", ".txt", ".dat", ".dat.bz2"}) {
    const std::string p = std::string("/nonexistent/dir/scan") + ext;
    expect_error([&] { omu::read_scans(p); }, {p, "cannot open", "No such file"});
  }
  expect_error([] { omu::read_voxel_updates("/nonexistent/u.txt"); }, {"/nonexistent/u.txt", "cannot open"});
}

TEST(ReadersBadInput, Empty) {
  TempDir dir;
  for (const char* ext : {".graph", ".pcd", ".ply", ".txt", ".dat", ".dat.bz2"}) {
    const std::string p = dir.path(std::string("empty") + ext);
    write_file(p, "");
    expect_error([&] { omu::read_scans(p); }, {p, "empty"});
  }
  const std::string u = dir.path("u.txt");
  write_file(u, "");
  expect_error([&] { omu::read_voxel_updates(u); }, {u, "empty"});
  // Only comments / blank lines: no scans, no updates, no points.
  write_file(u, "# nothing\n\n");
  expect_error([&] { omu::read_voxel_updates(u); }, {u, "no updates"});
  expect_error([&] { omu::read_scans(u); }, {u, "empty list"});
  const std::string d = dir.path("blank.dat");
  write_file(d, "\n \n");
  expect_error([&] { omu::read_scans(d); }, {d, "no points"});
  // A PCD / PLY with a valid header and 0 points.
  const std::string pcd = dir.path("zero.pcd");
  write_file(pcd, "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\n"
                  "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n");
  expect_error([&] { omu::read_scans(pcd); }, {pcd});
  const std::string ply = dir.path("zero.ply");
  write_file(ply, "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                  "end_header\n");
  expect_error([&] { omu::read_scans(ply); }, {ply});
}

TEST(ReadersBadInput, Truncated) {
  TempDir dir;
  const PointScan s = sample_scan(400);
  for (const char* ext : {".pcd", ".ply"}) {
    for (bool binary : {true, false}) {
      const std::string full = dir.path(std::string("full") + (binary ? "b" : "a") + ext);
      if (std::string(ext) == ".pcd")
        omu::write_pcd(full, s, binary);
      else
        omu::write_ply(full, s, binary);
      const std::string cut = dir.path(std::string("cut") + (binary ? "b" : "a") + ext);
      omu::test::truncate_copy(full, cut, 0.6);
      expect_error([&] { omu::read_scans(cut); }, {cut});
    }
  }
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const std::string bz = dir.path("cut.dat.bz2");
  omu::test::truncate_copy(dat, bz, 0.5);
  expect_error([&] { omu::read_scans(bz); }, {bz, "truncated"});
  // The real .graph last: without the shared data the test is skipped here (data.h).
  OMU_REQUIRE_DATA(g, omu::tb::DataSet::kShared, "octomap/spherical_scan.graph");
  const std::string cut = dir.path("cut.graph");
  omu::test::truncate_copy(g, cut, 0.5);
  expect_error([&] { omu::read_scans(cut); }, {cut, "truncated"});
}

TEST(ReadersBadInput, Malformed) {
  TempDir dir;
  const std::string pcd = dir.path("bad.pcd");
  write_file(pcd, "this is not a point cloud\n1 2 3\n");
  expect_error([&] { omu::read_scans(pcd); }, {pcd, "malformed"});
  const std::string noxyz = dir.path("noxyz.pcd");
  write_file(noxyz, "VERSION 0.7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
                    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2 3\n");
  expect_error([&] { omu::read_scans(noxyz); }, {noxyz, "'x' field"});
  const std::string huge = dir.path("huge.pcd");
  write_file(huge, "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2000000000\nHEIGHT 1\n"
                   "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2000000000\nDATA binary\n0123456789ab");
  expect_error([&] { omu::read_scans(huge); }, {huge, "2000000000 points"});
  const std::string huge_ply = dir.path("huge.ply");
  write_file(huge_ply, "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
                       "property float y\nproperty float z\nend_header\n0123456789ab");
  expect_error([&] { omu::read_scans(huge_ply); }, {huge_ply, "2000000000 vertices"});
  const std::string noend = dir.path("noend.ply");
  write_file(noend, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  expect_error([&] { omu::read_scans(noend); }, {noend, "no end_header"});
  const std::string counts = dir.path("counts.pcd");
  write_file(counts, "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  expect_error([&] { omu::read_scans(counts); }, {counts, "SIZE has 2 entries"});
  const std::string ply = dir.path("bad.ply");
  write_file(ply, "PLY?\nnot really\n");
  expect_error([&] { omu::read_scans(ply); }, {ply, "\"ply\" magic"});
  const std::string ply2 = dir.path("bad2.ply");
  write_file(ply2, "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                   "end_header\n1 2 3\nfour five six\n");
  expect_error([&] { omu::read_scans(ply2); }, {ply2, "line 9", "\"four\" is not a number"});
  const std::string ply3 = dir.path("bad3.ply");
  write_file(ply3, "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                   "end_header\n1 2 3\n4 5\n");
  expect_error([&] { omu::read_scans(ply3); }, {ply3, "line 9", "2 values"});
  const std::string pcd_h = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
                            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n";
  const std::string pcd_tok = dir.path("tok.pcd");
  write_file(pcd_tok, pcd_h + "1 2 3\n4 x 6\n7 8 9\n");
  expect_error([&] { omu::read_scans(pcd_tok); }, {pcd_tok, "line 12", "\"x\" is not a number"});
  const std::string pcd_short = dir.path("short.pcd");
  write_file(pcd_short, pcd_h + "1 2 3\n4 5\n7 8 9\n");
  expect_error([&] { omu::read_scans(pcd_short); }, {pcd_short, "line 12", "2 values"});
  const std::string pcd_more = dir.path("more.pcd");
  write_file(pcd_more, pcd_h + "1 2 3\n4 5 6\n7 8 9\n1 1 1\n");
  expect_error([&] { omu::read_scans(pcd_more); }, {pcd_more, "more data lines"});
  const std::string dat = dir.path("bad.dat");
  write_file(dat, "1 2 3\n4 5\n");
  expect_error([&] { omu::read_scans(dat); }, {dat, "line 2"});
  const std::string graph = dir.path("bad.graph");
  write_file(graph, std::string("\x01\x00\x00\x00\x01\x00\x00\x00\x07\x00\x00\x00", 12) + std::string(200, '\0'));
  expect_error([&] { omu::read_scans(graph); }, {graph, "malformed"});
  const std::string unk = dir.path("scan.xyz");
  write_file(unk, "1 2 3\n");
  expect_error([&] { omu::read_scans(unk); }, {unk, "unknown input format"});
}

TEST(ReadersBadInput, ListFile) {
  TempDir dir;
  omu::write_pcd(dir.path("a.pcd"), sample_scan(10), true);
  const std::string l = dir.path("l.txt");
  write_file(l, "a.pcd 0 0 0 1 0 0\n");
  expect_error([&] { omu::read_scans(l); }, {l + ":1", "8 fields"});
  write_file(l, "a.pcd 0 0 x 1 0 0 0\n");
  expect_error([&] { omu::read_scans(l); }, {l + ":1", "not a finite number"});
  write_file(l, "a.pcd 0 0 0 2 0 0 0\n");
  expect_error([&] { omu::read_scans(l); }, {l + ":1", "unit quaternion"});
  write_file(l, "a.pcd 0 0 0 1 0 0 0\nmissing.pcd 0 0 0 1 0 0 0\n");
  expect_error([&] { omu::read_scans(l); }, {l + ":2", "missing.pcd", "cannot open"});
  write_file(l, "a.graph 0 0 0 1 0 0 0\n");
  expect_error([&] { omu::read_scans(l); }, {l + ":1", "must be a .pcd, .ply or .dat"});
  write_file(l, "1.0 2.0 3.0\n");
  expect_error([&] { omu::read_scans(l); }, {l + ":1", "*.dat"});
  write_file(l, "a.pcd 0 0 0 1 0 0 0\n");
  expect_error([&] { omu::read_scans(l, omu::parse_scan_range("3:")); }, {l, "selects no scan", "1 scan"});
}

TEST(ReadersBadInput, VoxelUpdateLines) {
  TempDir dir;
  const std::string u = dir.path("u.txt");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"1 2 3 hit\n1 2 hit\n", ":2: expected \"kx ky kz hit|miss\""},
      {"1 2 3 occupied\n", ":1: expected \"hit\" or \"miss\""},
      {"1 2 70000 miss\n", ":1: key z (\"70000\") is not an integer in 0..65535"},
      {"1 -2 3 miss\n", ":1: key y"},
      {"1 2 3.5 miss\n", ":1: key z"},
      {"1 2 3 hit extra\n", ":1: expected"},
  };
  for (const auto& [text, msg] : cases) {
    write_file(u, text);
    expect_error([&] { omu::read_voxel_updates(u); }, {u + msg});
  }
}

}  // namespace
