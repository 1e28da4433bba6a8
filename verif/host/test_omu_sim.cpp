// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The omu-sim command itself, run as a process on small inputs: bad flags and bad input give
// a clear message naming the file and exit status 2 (never a crash); --updates and point inputs
// run end to end with --check final/scan passing; --json has its documented fields; the .ot and
// .bt it writes equal OctoMap's own map built on the same keys.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "data.h"
#include "omu/io/map_export.h"
#include "omu/ref/octomap_ref.h"
#include "omu/io/readers.h"
#include "sim_test_util.h"

namespace {

using omu::test::RunResult;
using omu::test::TempDir;
using omu::test::write_file;

const std::string kSim = OMU_SIM_BIN;

RunResult sim(const TempDir& dir, const std::string& args) {
  return omu::test::run(kSim + " " + args, dir.path("run"));
}

std::string q(const std::string& s) { return "'" + s + "'"; }

// A small scan: a wall and a floor patch a few metres from the sensor.
omu::PointScan small_scan(size_t n, std::array<float, 3> origin, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  omu::PointScan s;
  s.origin = origin;
  for (size_t i = 0; i < n; ++i) {
    if (i % 2)
      s.points.push_back({origin[0] + 2.5f, origin[1] + 1.5f * u(rng), origin[2] + 0.6f * u(rng)});
    else
      s.points.push_back({origin[0] + 1.0f + u(rng), origin[1] + u(rng), origin[2] - 0.5f});
  }
  return s;
}

// The --json report (an empty object if it does not parse: the expectations then fail).
nlohmann::json read_json(const std::string& path) {
  const std::string text = omu::test::read_file(path);
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << path << " is not JSON:\n" << text;
  return j.is_discarded() ? nlohmann::json::object() : j;
}

// -------------------------------------------------------------------------------------------
// Usage errors: exit 2, the message says what is wrong.
// -------------------------------------------------------------------------------------------

TEST(OmuSim, Help) {
  TempDir dir;
  const auto r = sim(dir, "--help");
  EXPECT_EQ(r.status, 0);
  for (const char* f : {"--res", "--max-range", "--mode", "--pes", "--rows", "--check", "--bt", "--ot", "--json",
                        "--updates", "--clock-ghz", "--scans", "-q", "--trace", "--trace-cycles", "--trace-at",
                        "--trace-span"})
    EXPECT_NE(r.out.find(f), std::string::npos) << f;
}

TEST(OmuSim, BadFlags) {
  TempDir dir;
  write_file(dir.path("u.txt"), "32768 32768 32768 hit\n");
  const std::string u = q(dir.path("u.txt"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--bogus", "--bogus"},
      {"--bogus=1", "--bogus"},
      {"-x", "-x"},
      {"--res", "--res: 1 required"},
      {"--json", "--json: 1 required"},
      {"--res abc", "--res: expects a finite number, got \"abc\""},
      {"--res=abc", "--res: expects a finite number, got \"abc\""},
      {"--res inf", "--res: expects a finite number"},
      {"--res 0.3", "not exact in float32"},
      {"--res -1", "must be > 0"},
      {"--max-range x", "--max-range: expects a finite number"},
      {"--mode scan", "scan semantics"},
      {"--mode fast", "unknown mode"},
      {"--pes 4", "only --pes 8"},
      {"--pes x", "--pes: expects a non-negative integer, got \"x\""},
      {"--trace-span -5", "--trace-span: expects a non-negative integer, got \"-5\""},
      {"--rows=1e3", "--rows: expects a non-negative integer"},
      {"--rows 4096", "built with " + std::to_string(OMU_SIM_ROWS) + " rows per bank"},
      {"--rows 4096", "cmake -DOMU_SIM_ROWS=4096"},
      {"--check sometimes", "expected none, final or scan"},
      {"--scans 5:2", "B must be greater than A"},
      {"--scans x", "bad scan range"},
      {"--clock-ghz 0", "--clock-ghz 0: must be > 0"},
      {"a.pcd b.pcd", "b.pcd"},  // one INPUT
      {"a.pcd --updates " + u, "--updates replaces INPUT"},
      {"--updates " + u + " --scans 0:1", "--scans selects scans of INPUT"},
      {"--trace-at prune --updates " + u, "give --trace too"},
      {"--trace t.fst --trace-at bogus", "expected prune, expand, create or refuse"},
      {"--trace t.fst --trace-at prune@9", "the PE after @ must be 0-7"},
      {"--trace t.fst --trace-cycles 50:10", "needs A < B"},
      {"--trace t.fst --trace-cycles 10", "expected A:B"},
      {"--trace t.fst --trace-cycles 0:9 --trace-at prune", "either --trace-cycles or --trace-at"},
  };
  for (const auto& [args, msg] : cases) {
    SCOPED_TRACE(args);
    const auto r = sim(dir, args);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("omu-sim: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(msg), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("usage: omu-sim"), std::string::npos);
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // --rows equal to the build is accepted.
  const auto ok = sim(dir, "--rows " + std::to_string(OMU_SIM_ROWS) + " -q --check none --updates " + u);
  EXPECT_EQ(ok.status, 0) << ok.err;
}

// Every value flag reads --flag value and --flag=value alike.
TEST(OmuSim, FlagEqualsValue) {
  TempDir dir;
  write_file(dir.path("u.txt"), "32768 32768 32768 hit\n32768 32768 32769 miss\n");
  const std::string js = dir.path("r.json");
  const auto r = sim(dir, "--updates=" + q(dir.path("u.txt")) + " --rows=" + std::to_string(OMU_SIM_ROWS) +
                              " --check=final --clock-ghz=0.5 --res=0.2 --pes=8 --mode=ray --json=" + q(js) +
                              " --quiet");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(r.err.empty()) << "--quiet prints no progress: " << r.err;
  const nlohmann::json j = read_json(js);
  EXPECT_EQ(j.value("clock_ghz", 0.0), 0.5);
  EXPECT_EQ(j.value("check", ""), "final");
  EXPECT_EQ(j.value("direct_updates", 0), 2);
  EXPECT_EQ(j.value("mismatches", -1), 0);
}

// -------------------------------------------------------------------------------------------
// Bad input files: exit 2, the message names the file and the problem; no crash.
// -------------------------------------------------------------------------------------------

TEST(OmuSim, BadInputFiles) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  TempDir dir;
  const omu::PointScan s = small_scan(300, {0, 0, 0}, 1);
  omu::write_pcd(dir.path("full.pcd"), s, true);
  omu::write_ply(dir.path("full.ply"), s, true);
  omu::test::truncate_copy(dir.path("full.pcd"), dir.path("cut.pcd"), 0.5);
  omu::test::truncate_copy(dir.path("full.ply"), dir.path("cut.ply"), 0.5);
  omu::test::truncate_copy(dat, dir.path("cut.dat.bz2"), 0.3);
  for (const char* e : {"empty.pcd", "empty.ply", "empty.graph", "empty.dat", "empty.txt"}) write_file(dir.path(e), "");
  write_file(dir.path("bad.pcd"), "garbage\n");
  write_file(dir.path("bad.ply"), "garbage\n");
  write_file(dir.path("bad.graph"), std::string("\x05\x00\x00\x00", 4) + std::string(50, 'x'));
  write_file(dir.path("bad.dat"), "1 2 3\n1 2 three\n");
  write_file(dir.path("bad.txt"), "full.pcd 0 0 0 1 0 0 0\nfull.pcd 0 0 0 0 0 0 0\n");
  write_file(dir.path("missing_entry.txt"), "nothere.ply 0 0 0 1 0 0 0\n");
  write_file(dir.path("scan.xyz"), "1 2 3\n");
  write_file(dir.path("u_bad.txt"), "1 2 3 hit\n4 5 6 maybe\n");
  write_file(dir.path("u_empty.txt"), "# no updates\n");
  struct Case {
    std::string args, file, msg;
  };
  std::vector<Case> cases = {
      {q(dir.path("missing.pcd")), "missing.pcd", "cannot open"},
      {q(dir.path("missing.graph")), "missing.graph", "cannot open"},
      {q(dir.path("empty.pcd")), "empty.pcd", "empty file"},
      {q(dir.path("empty.ply")), "empty.ply", "empty file"},
      {q(dir.path("empty.graph")), "empty.graph", "empty file"},
      {q(dir.path("empty.dat")), "empty.dat", "empty file"},
      {q(dir.path("empty.txt")), "empty.txt", "empty file"},
      {q(dir.path("cut.pcd")), "cut.pcd", ""},
      {q(dir.path("cut.ply")), "cut.ply", ""},
      {q(dir.path("cut.dat.bz2")), "cut.dat.bz2", "truncated"},
      {q(dir.path("bad.pcd")), "bad.pcd", "malformed"},
      {q(dir.path("bad.ply")), "bad.ply", "malformed"},
      {q(dir.path("bad.graph")), "bad.graph", ".graph"},
      {q(dir.path("bad.dat")), "bad.dat", "malformed line 2"},
      {q(dir.path("bad.txt")), "bad.txt:2", "unit quaternion"},
      {q(dir.path("missing_entry.txt")), "missing_entry.txt:1", "nothere.ply: cannot open"},
      {q(dir.path("scan.xyz")), "scan.xyz", "unknown input format"},
      {q(dir.path("full.pcd")) + " --scans 1:", "full.pcd", "selects no scan"},
      {"--updates " + q(dir.path("u_bad.txt")), "u_bad.txt:2", "expected \"hit\" or \"miss\""},
      {"--updates " + q(dir.path("u_empty.txt")), "u_empty.txt", "no updates"},
      {"--updates " + q(dir.path("u_none.txt")), "u_none.txt", "cannot open"},
      {q(dir.path("full.pcd")) + " --json /nonexistent/dir/r.json", "/nonexistent/dir/r.json", "cannot open for writing"},
      {q(dir.path("full.pcd")) + " --ot /nonexistent/dir/m.ot", "/nonexistent/dir/m.ot", "cannot open for writing"},
  };
  for (const char* m : {"missing.ply", "missing.txt", "missing.dat", "missing.dat.bz2"})
    cases.push_back({q(dir.path(m)), m, "cannot open"});
  write_file(dir.path("empty.dat.bz2"), "");
  cases.push_back({q(dir.path("empty.dat.bz2")), "empty.dat.bz2", "empty file"});
  write_file(dir.path("short.pcd"), "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\n"
                                    "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n1 2 3\n4 5\n");
  cases.push_back({q(dir.path("short.pcd")), "short.pcd", "line 12: 2 values"});
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    const auto r = sim(dir, c.args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("omu-sim: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.msg), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << "no report for bad input: " << r.out;
  }
}

// A real .graph cut short (the shared data set).
TEST(OmuSim, BadInputTruncatedRealGraph) {
  OMU_REQUIRE_DATA(g, omu::tb::DataSet::kShared, "octomap/spherical_scan.graph");
  TempDir dir;
  omu::test::truncate_copy(g, dir.path("cut.graph"), 0.7);
  const auto r = sim(dir, q(dir.path("cut.graph")));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("omu-sim: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cut.graph"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("truncated .graph"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << "no report for bad input: " << r.out;
}

// -------------------------------------------------------------------------------------------
// End to end
// -------------------------------------------------------------------------------------------

// Direct updates through VOX_*: blocks of 8 voxels driven to the clamp (pruning), a pruned block
// split again (expanding), scattered hits and misses.
std::vector<omu::KeyUpdate> update_stream() {
  std::vector<omu::KeyUpdate> u;
  auto block = [&](uint16_t x, uint16_t y, uint16_t z, bool hit, int times) {
    for (int t = 0; t < times; ++t)
      for (unsigned i = 0; i < 8; ++i)
        u.push_back({omu::Key{uint16_t(x + (i & 1)), uint16_t(y + ((i >> 1) & 1)), uint16_t(z + ((i >> 2) & 1))}, hit});
  };
  block(32768, 32768, 32768, true, 6);   // clamps at 3.51: 8 equal leaves, pruned
  block(32000, 33000, 32770, false, 6);  // clamps at -2: pruned
  u.push_back({omu::Key{32769, 32768, 32768}, false});  // inside the pruned block: expand
  std::mt19937 rng(7);
  for (int i = 0; i < 300; ++i)
    u.push_back({omu::Key{uint16_t(32700 + rng() % 150), uint16_t(32700 + rng() % 150), uint16_t(32760 + rng() % 20)},
                 (rng() % 3) == 0});
  return u;
}

TEST(OmuSim, UpdatesEndToEndWithExportAndJson) {
  TempDir dir;
  const auto ups = update_stream();
  std::ostringstream f;
  f << "# kx ky kz hit|miss\n";
  for (const auto& x : ups) f << x.key.x << " " << x.key.y << " " << x.key.z << " " << (x.hit ? "hit" : "miss") << "\n";
  write_file(dir.path("u.txt"), f.str());
  const std::string ot = dir.path("m.ot"), bt = dir.path("m.bt"), js = dir.path("r.json");
  const auto r = sim(dir, "--updates " + q(dir.path("u.txt")) + " --check final --ot " + q(ot) + " --bt " + q(bt) +
                              " --json " + q(js));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
  // The text report: every line of the block is "  label value" with a space after the label
  // ("bank words/update" once ran into its value).
  for (const char* label : {"cycles/update", "PE busy %", "PE cycles/update", "bank words/update", "no-op updates"}) {
    const auto at = r.out.find(std::string("\n  ") + label);
    ASSERT_NE(at, std::string::npos) << label << " in\n" << r.out;
    const auto after = at + 3 + std::string(label).size();
    EXPECT_EQ(r.out.at(after), ' ') << label << " has no separator in\n" << r.out;
  }

  const nlohmann::json j = read_json(js);
  // The documented fields with their types (docs/user-guide.md, --json): counts are integers.
  for (const char* k : {"omu_sim_report_version", "pes", "rows", "scans_in_file", "scans", "points", "points_rejected",
                        "rays", "voxel_updates", "direct_updates", "cycles", "prunes", "expands", "noops", "refused",
                        "nodes", "leaves", "checks_run", "voxels_compared", "leaves_compared", "mismatches",
                        "query_mismatches", "structure_mismatches", "value_mismatches", "count_mismatches",
                        "counter_mismatches", "octomap_nodes", "octomap_leaves", "trace_first_cycle", "trace_end_cycle",
                        "assertion_failures", "protocol_errors", "exit_code"})
    EXPECT_TRUE(j.contains(k) && j[k].is_number_integer()) << k << " in\n" << j.dump(2);
  for (const char* k : {"resolution", "clock_ghz", "cycles_per_update", "time_s", "scans_per_s", "frames_per_s_320x240",
                        "updates_per_s", "wall_s", "sim_wall_s", "pe_cycles_per_update", "bank_rd_words_per_update",
                        "bank_wr_words_per_update"})
    EXPECT_TRUE(j.contains(k) && j[k].is_number()) << k << " in\n" << j.dump(2);
  for (const char* k : {"input", "format", "mode", "check", "scan_range", "hw_errors", "ot", "bt", "trace", "trace_event",
                        "first_protocol_error", "result", "sim_build"})
    EXPECT_TRUE(j.contains(k) && j[k].is_string()) << k << " in\n" << j.dump(2);
  for (const char* k : {"pe_busy", "pe_updates", "pe_noops", "pe_prunes", "pe_expands", "pe_refused", "pe_stall",
                        "rows_used", "rows_now", "pe_cycles_per_update_per_pe", "pe_rd_words", "pe_wr_words"})
    EXPECT_TRUE(j.contains(k) && j[k].is_array() && j[k].size() == 8) << k << " in\n" << j.dump(2);  // 8 PEs
  EXPECT_TRUE(j.value("max_range", nlohmann::json(0)).is_null());
  EXPECT_TRUE(j.value("assertion_error", true) == false && j.value("checked", false) == true);
  EXPECT_EQ(j.value("sim_build", ""), "checked");
  EXPECT_EQ(j.value("sim_assertions", false), true);
  EXPECT_EQ(j.value("assertion_failures", -1), 0);
  EXPECT_EQ(j.value("protocol_errors", -1), 0);
  ASSERT_TRUE(j.contains("per_scan") && j["per_scan"].is_array() && j["per_scan"].size() == 1);
  EXPECT_EQ(j["per_scan"][0].value("voxel_updates", 0u), ups.size());
  EXPECT_TRUE(j.contains("octomap_own_raycast") && j["octomap_own_raycast"].is_null());  // no points: not run
  EXPECT_TRUE(j.contains("octomap_insert_ray") && j["octomap_insert_ray"].is_null());    // no rays: not run
  EXPECT_EQ(j.value("voxel_updates", 0u), ups.size());
  EXPECT_EQ(j.value("direct_updates", 0u), ups.size());
  EXPECT_EQ(j.value("mismatches", -1), 0);
  EXPECT_EQ(j.value("exit_code", -1), 0);
  EXPECT_GT(j.value("prunes", 0), 0);
  EXPECT_GT(j.value("expands", 0), 0);

  // OctoMap's own map on the same keys (quantised parameters).
  auto ref = omu::ref::Reference::quantized(0.2, omu::default_params());
  for (const auto& x : ups) ref.apply({x.key, x.hit});
  EXPECT_EQ(j.value("nodes", 0u), ref.size());
  EXPECT_EQ(j.value("leaves", 0u), ref.leaves());
  EXPECT_EQ(j.value("voxels_compared", 0u), ref.leaves());
  const auto ot_back = omu::read_octree_file(ot);
  EXPECT_EQ(ot_back->size(), ref.size());
  EXPECT_EQ(ot_back->getNumLeafNodes(), ref.leaves());
  for (auto it = ref.tree().begin_leafs(), e = ref.tree().end_leafs(); it != e; ++it) {
    const octomap::OcTreeNode* n = ot_back->search(it.getKey(), it.getDepth());
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(n->getLogOdds(), it->getLogOdds());
  }
  std::ostringstream ref_ot;
  ref.tree().write(ref_ot);
  EXPECT_EQ(omu::test::read_file(ot), ref_ot.str()) << ".ot differs from OctoMap's own";
  octomap::OcTree ref_copy(ref.tree());
  std::ostringstream ref_bt;
  ref_copy.writeBinary(ref_bt);
  EXPECT_EQ(omu::test::read_file(bt), ref_bt.str()) << ".bt differs from OctoMap's own";
  const auto bt_back = omu::read_octree_file(bt);
  EXPECT_EQ(bt_back->size(), ref_copy.size());
  for (auto it = ref.tree().begin_leafs(), e = ref.tree().end_leafs(); it != e; ++it) {
    const octomap::OcTreeNode* n = bt_back->search(it.getKey());
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(bt_back->isNodeOccupied(n), ref.tree().isNodeOccupied(*it));
  }
}

TEST(OmuSim, PointCloudWithNanPoints) {
  TempDir dir;
  omu::PointScan s = small_scan(240, {0.1f, 0.2f, 0.3f}, 3);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (size_t i = 0; i < 5; ++i) s.points[10 + 20 * i][i % 3] = nan;
  omu::write_pcd(dir.path("s.pcd"), s, false);
  const std::string js = dir.path("r.json");
  const auto r = sim(dir, q(dir.path("s.pcd")) + " --json " + q(js) + " --max-range 2.4");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const nlohmann::json j = read_json(js);
  EXPECT_EQ(j.value("points", 0), 240);
  EXPECT_EQ(j.value("points_rejected", 0), 5);  // NaN points pass through and the accelerator rejects them
  EXPECT_EQ(j.value("rays", 0), 235);
  EXPECT_EQ(j.value("mismatches", -1), 0);
  EXPECT_EQ(j.value("max_range", 0.0), 2.4);
  EXPECT_TRUE(j.contains("octomap_own_raycast") && j["octomap_own_raycast"].is_object());
  // OctoMap's own insertRay per point: part of the check; the NaN points are rejected by both.
  ASSERT_TRUE(j.contains("octomap_insert_ray") && j["octomap_insert_ray"].is_object()) << j.dump(2);
  const nlohmann::json& ir = j["octomap_insert_ray"];
  EXPECT_TRUE(ir.value("ok", false)) << ir.dump(2);
  EXPECT_EQ(ir.value("rays_compared", 0), 235);
  EXPECT_EQ(ir.value("unexplained_rays", -1), 0);
  EXPECT_EQ(ir.value("unexplained_differences", -1), 0);
  EXPECT_EQ(ir.value("nodes", 0), j.value("nodes", -1)) << "no near-tie ray in this scan: the same tree";
  for (const char* k : {"rays_compared", "differing_rays", "order_near_ties", "guard_near_ties", "exact_ties",
                        "unexplained_rays", "too_long_rays", "differing_keys", "map_differences",
                        "explained_differences", "unexplained_differences", "nodes", "leaves"})
    EXPECT_TRUE(ir.contains(k) && ir[k].is_number_integer()) << k;
  EXPECT_TRUE(ir["differing_rays_listed"].is_array() && ir["notes"].is_array());
  EXPECT_NE(r.out.find("vs insertRay     MATCH"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("point_nan"), std::string::npos) << r.out;  // ERR flags in the report
  EXPECT_NE(r.out.find("vs OctoMap's own ray casting"), std::string::npos);
  // Not a terminal: plain progress lines on stderr.
  EXPECT_NE(r.err.find("omu-sim: scan 1/1: 240 points"), std::string::npos) << r.err;
}

// A negative or zero --max-range means no limit (MAX_RANGE <= 0, docs/registers.md): the same
// run as without the flag, the JSON says max_range null. (OctoMap's insertPointCloud would
// truncate every ray to length 0 for a max range of exactly 0; OMU reads 0 as no limit.)
TEST(OmuSim, NegativeOrZeroMaxRangeMeansNoLimit) {
  TempDir dir;
  omu::write_pcd(dir.path("s.pcd"), small_scan(120, {0.1f, 0.2f, 0.3f}, 3), false);
  std::vector<nlohmann::json> runs;
  for (const char* mr : {"", " --max-range -3", " --max-range 0", " --max-range=-0.5"}) {
    const std::string js = dir.path("r" + std::to_string(runs.size()) + ".json");
    const auto r = sim(dir, q(dir.path("s.pcd")) + " --json " + q(js) + mr);
    ASSERT_EQ(r.status, 0) << mr << "\n" << r.out << r.err;
    runs.push_back(read_json(js));
  }
  for (const auto& j : runs) {
    EXPECT_TRUE(j.value("max_range", nlohmann::json(1)).is_null()) << j.dump(2);
    EXPECT_EQ(j.value("mismatches", -1), 0);
    for (const char* k : {"rays", "voxel_updates", "cycles", "nodes", "leaves"})
      EXPECT_EQ(j.value(k, -1), runs[0].value(k, -2)) << k;
  }
}

TEST(OmuSim, ListOfPlyScansCheckedAfterEachScan) {
  TempDir dir;
  omu::write_ply(dir.path("a.ply"), small_scan(120, {0, 0, 0}, 5), true);
  omu::write_ply(dir.path("b.ply"), small_scan(120, {0, 0, 0}, 6), false);
  write_file(dir.path("seq.list"), "# two scans\na.ply 0 0 0 1 0 0 0\nb.ply 0.5 0.3 0 0.9238795 0 0 0.3826834\n");
  const std::string js = dir.path("r.json");
  const auto r = sim(dir, q(dir.path("seq.list")) + " --check scan -q --json " + q(js));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const nlohmann::json j = read_json(js);
  EXPECT_EQ(j.value("scans", 0), 2);
  EXPECT_EQ(j.value("checks_run", 0), 2);
  EXPECT_EQ(j.value("mismatches", -1), 0);
  EXPECT_TRUE(r.err.empty()) << "-q prints no progress: " << r.err;
  // The second scan alone.
  const auto r2 = sim(dir, q(dir.path("seq.list")) + " --scans 1:2 -q --json " + q(js));
  ASSERT_EQ(r2.status, 0) << r2.out << r2.err;
  EXPECT_EQ(read_json(js).value("scans", 0), 1);
  EXPECT_EQ(read_json(js).value("scan_range", ""), "1:2");
}

// A PE memory that fills up: random keys in octant 0 need a new path (about 14 rows) each, so a
// few thousand updates exhaust PE 0's rows. The check still passes (OctoMap does not get the
// refused updates), but the run fails with exit status 1 and says why.
TEST(OmuSim, MemoryFullIsAFailure) {
  TempDir dir;
  std::mt19937_64 rng(11);
  std::ostringstream f;
  const int n = int(OMU_SIM_ROWS) / 4;
  for (int i = 0; i < n; ++i) f << (rng() & 0x7fff) << " " << (rng() & 0x7fff) << " " << (rng() & 0x7fff) << " hit\n";
  write_file(dir.path("fill.txt"), f.str());
  const std::string js = dir.path("r.json");
  const auto r = sim(dir, "--updates " + q(dir.path("fill.txt")) + " -q --json " + q(js));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("REFUSED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hw errors        overflow"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cmake -DOMU_SIM_ROWS="), std::string::npos) << r.out;
  const nlohmann::json j = read_json(js);
  EXPECT_EQ(j.value("exit_code", 0), 1);
  EXPECT_EQ(j.value("mismatches", -1), 0);
  EXPECT_GT(j.value("refused", 0), 0);
  ASSERT_TRUE(j.contains("rows_used") && j["rows_used"].is_array() && !j["rows_used"].empty());
  EXPECT_EQ(j["rows_used"][0], OMU_SIM_ROWS);
}

TEST(OmuSim, CheckNone) {
  TempDir dir;
  omu::write_pcd(dir.path("s.pcd"), small_scan(60, {0, 0, 0}, 9), true);
  const auto r = sim(dir, q(dir.path("s.pcd")) + " --check none -q --clock-ghz 0.5");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("NOT CHECKED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("at 0.5 GHz"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("vs OctoMap's own"), std::string::npos);
}

// -------------------------------------------------------------------------------------------
// The speed build: omu-sim --fast runs omu-sim-fast (no assertions, no waveforms) and must
// give the same report as the checked build, field for field, but for host time and the
// fields that name the build.
// -------------------------------------------------------------------------------------------

TEST(OmuSim, FastBuildGivesTheCheckedBuildsReport) {
  TempDir dir;
  omu::PointScan a = small_scan(300, {0.05f, 0.07f, 0.03f}, 21), b = small_scan(200, {0.33f, -0.21f, 0.13f}, 22);
  omu::write_pcd(dir.path("a.pcd"), a, true);
  omu::write_pcd(dir.path("b.pcd"), b, true);
  write_file(dir.path("scans.txt"), "a.pcd 0.05 0.07 0.03 1 0 0 0\nb.pcd 0.33 -0.21 0.13 1 0 0 0\n");
  const std::string args = q(dir.path("scans.txt")) + " --check scan -q --max-range 3.5";
  const auto checked = sim(dir, args + " --json " + q(dir.path("c.json")));
  ASSERT_EQ(checked.status, 0) << checked.out << checked.err;
  const auto fast = sim(dir, args + " --fast --json " + q(dir.path("f.json")));
  ASSERT_EQ(fast.status, 0) << fast.out << fast.err;
  EXPECT_NE(fast.out.find("fast build (RTL assertions not evaluated)"), std::string::npos) << fast.out;
  nlohmann::json c = read_json(dir.path("c.json")), f = read_json(dir.path("f.json"));
  EXPECT_EQ(c.value("sim_build", ""), "checked");
  EXPECT_EQ(f.value("sim_build", ""), "fast");
  EXPECT_EQ(c.value("sim_assertions", false), true);
  EXPECT_EQ(f.value("sim_assertions", true), false);
  EXPECT_EQ(f.value("result", ""), c.value("result", "") + " (fast build: RTL assertions not evaluated)");
  EXPECT_GT(c.value("cycles", 0u), 0u);
  EXPECT_GT(c.value("prunes", 0u), 0u);
  for (const char* k : {"wall_s", "sim_wall_s", "sim_build", "sim_assertions", "result"}) {
    c.erase(k);
    f.erase(k);
  }
  for (auto it = c.begin(); it != c.end(); ++it)
    EXPECT_EQ(it.value(), f.value(it.key(), nlohmann::json())) << "field " << it.key() << " differs";
  EXPECT_EQ(c.size(), f.size());
}

TEST(OmuSim, FastBuildHasNoWaveforms) {
  TempDir dir;
  omu::write_pcd(dir.path("s.pcd"), small_scan(20, {0, 0, 0}, 3), true);
  for (const std::string& how : {std::string(" --fast"), std::string(" --fast --trace-cycles 0:10")}) {
    const auto r = sim(dir, q(dir.path("s.pcd")) + how + " --trace " + q(dir.path("t.fst")));
    EXPECT_EQ(r.status, 2) << how << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find("no waveform support"), std::string::npos) << r.err;
  }
  const auto r = sim(dir, q(dir.path("s.pcd")) + " --fast=0");
  EXPECT_EQ(r.status, 2) << r.err;
}

// -------------------------------------------------------------------------------------------
// Waveforms: --trace with a cycle window, and around the first prune / expand of a PE. The
// traces are read back with scripts/wave_table.py (gtkwave's fst2vcd), so the test also
// proves that the event the report names is in the window, at the cycle it names.
// -------------------------------------------------------------------------------------------

// The eight children of one depth-15 node in octant 7 (PE 7), each hit once: the 8th update
// makes all siblings equal, and the node is pruned. Then one miss on a child expands it again.
std::string prune_then_expand_updates() {
  std::ostringstream f;
  for (int c = 0; c < 8; ++c)
    f << (40000 + (c & 1)) << " " << (40002 + ((c >> 1) & 1)) << " " << (40004 + ((c >> 2) & 1)) << " hit\n";
  f << "40001 40003 40005 miss\n";
  return f.str();
}

// "[omu_pe7] cycle 1234 PRUNE ..." -> 1234.
uint64_t event_cycle(const std::string& ev) {
  const size_t p = ev.find("cycle ");
  return p == std::string::npos ? 0 : std::stoull(ev.substr(p + 6));
}

// Rows of wave_table.py for one PE signal: cycle -> value (hex text).
std::vector<std::pair<uint64_t, std::string>> wave_rows(const TempDir& dir, const std::string& fst,
                                                        const std::string& signal) {
  const auto r = omu::test::run("python3 " + q(std::string(OMU_REPO_ROOT) + "/scripts/wave_table.py") + " " + q(fst) +
                                    " " + q(signal),
                                dir.path("wave"));
  EXPECT_EQ(r.status, 0) << r.err;
  std::vector<std::pair<uint64_t, std::string>> rows;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream l(line);
    uint64_t c;
    std::string v;
    if (l >> c >> v) rows.emplace_back(c, v);
  }
  return rows;
}

TEST(OmuSim, TraceAroundTheFirstPruneAndExpand) {
  TempDir dir;
  write_file(dir.path("u.txt"), prune_then_expand_updates());
  const std::string pe7 = "TOP.omu_top.u_core.gen_pe[[]7[]].u_pe.";
  for (const std::string ev : {"prune", "expand"}) {
    SCOPED_TRACE(ev);
    const std::string fst = dir.path(ev + ".fst"), js = dir.path(ev + ".json");
    const auto r = sim(dir, "--updates " + q(dir.path("u.txt")) + " -q --trace " + q(fst) + " --trace-at " + ev +
                                "@7 --trace-span 30 --json " + q(js));
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const nlohmann::json j = read_json(js);
    const std::string event = j.value("trace_event", "");
    EXPECT_NE(event.find("[omu_pe7]"), std::string::npos) << event;
    const uint64_t c = event_cycle(event);
    ASSERT_GT(c, 30u) << event;
    EXPECT_EQ(j.value("trace_first_cycle", uint64_t{0}), c - 30);
    EXPECT_EQ(j.value("trace_end_cycle", uint64_t{0}), c + 31);
    EXPECT_NE(r.out.find("trace            " + fst), std::string::npos) << r.out;
    // The PE's prune / expand strobe is high in exactly one traced cycle: the event's.
    const auto rows = wave_rows(dir, fst, pe7 + (ev == "prune" ? "inc_prune" : "inc_expand"));
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows.front().first, c - 30);
    EXPECT_EQ(rows.back().first, c + 30);
    std::vector<uint64_t> high;
    for (const auto& [cyc, v] : rows)
      if (v == "1") high.push_back(cyc);
    ASSERT_EQ(high.size(), 1u);
    EXPECT_EQ(high[0], c);
  }
  // An event the input does not have: a clear error before the run.
  const auto none = sim(dir, "--updates " + q(dir.path("u.txt")) + " -q --trace " + q(dir.path("x.fst")) +
                                 " --trace-at refuse");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("--trace-at refuse: no such event in this input"), std::string::npos) << none.err;
}

// The GTKWave views of verif/waves/: every signal they name is in a real trace, and the
// committed files are what scripts/gtkw.py writes (regenerate: scripts/gtkw.py all).
TEST(OmuSim, WaveViews) {
  TempDir dir;
  write_file(dir.path("u.txt"), prune_then_expand_updates());
  const std::string fst = dir.path("v.fst");
  ASSERT_EQ(sim(dir, "--updates " + q(dir.path("u.txt")) + " -q --check none --trace " + q(fst) +
                         " --trace-cycles 60:70")
                .status,
            0);
  const std::string py = "python3 " + q(std::string(OMU_REPO_ROOT) + "/scripts/");
  const auto listed = omu::test::run(py + "wave_table.py " + q(fst) + " 'TOP*' --list", dir.path("list"));
  ASSERT_EQ(listed.status, 0) << listed.err;
  std::set<std::string> in_trace;
  {
    std::istringstream in(listed.out);
    std::string name, rest;
    while (in >> name && std::getline(in, rest)) in_trace.insert(name);
  }
  for (const std::string view : {"names-pe --pe 7", "names-top"}) {
    const auto n = omu::test::run(py + "gtkw.py " + view, dir.path("names"));
    ASSERT_EQ(n.status, 0) << n.err;
    std::istringstream in(n.out);
    std::string name;
    size_t count = 0;
    while (in >> name) {
      ++count;
      EXPECT_TRUE(in_trace.count(name)) << view << ": " << name << " is not in the trace";
    }
    EXPECT_GT(count, 30u) << view;
  }
  const auto gen = omu::test::run(py + "gtkw.py all --outdir " + q(dir.path("")), dir.path("gen"));
  ASSERT_EQ(gen.status, 0) << gen.err;
  for (const char* f : {"pe.gtkw", "pe_unit.gtkw", "top.gtkw"})
    EXPECT_EQ(omu::test::read_file(std::string(OMU_REPO_ROOT) + "/verif/waves/" + f), omu::test::read_file(dir.path(f)))
        << "verif/waves/" << f << " is stale: run scripts/gtkw.py all";
}

TEST(OmuSim, TraceACycleWindow) {
  TempDir dir;
  write_file(dir.path("u.txt"), prune_then_expand_updates());
  const std::string fst = dir.path("w.fst");
  const auto r = sim(dir, "--updates " + q(dir.path("u.txt")) + " -q --check none --trace " + q(fst) +
                              " --trace-cycles 60:100");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto rows = wave_rows(dir, fst, "TOP.omu_top.u_core.gen_pe[[]7[]].u_pe.state_q*");
  ASSERT_EQ(rows.size(), 40u);
  EXPECT_EQ(rows.front().first, 60u);
  EXPECT_EQ(rows.back().first, 99u);
  // A window that starts before the accelerator is set up (reset, ID check, configuration)
  // is traced from the first cycle the run controls, and the report says which.
  const std::string js = dir.path("w.json");
  const auto early = sim(dir, "--updates " + q(dir.path("u.txt")) + " -q --check none --trace " + q(fst) +
                                  " --trace-cycles 0:100 --json " + q(js));
  ASSERT_EQ(early.status, 0) << early.err;
  const uint64_t first = read_json(js).value("trace_first_cycle", uint64_t{0});
  EXPECT_GT(first, 0u);
  const auto rows2 = wave_rows(dir, fst, "TOP.omu_top.u_core.gen_pe[[]7[]].u_pe.state_q*");
  ASSERT_FALSE(rows2.empty());
  EXPECT_EQ(rows2.front().first, first);
  EXPECT_EQ(rows2.back().first, 99u);
}

}  // namespace
