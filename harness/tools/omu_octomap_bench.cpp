// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu-octomap-bench: the CPU baseline of the benchmarks (docs/performance.md). Times OctoMap
// 1.9.7 on a .graph at one resolution and max range, as the median of several runs, in two forms:
//   ray:   insertRay(origin, point, maxrange) for every point in order (ray semantics: a miss per
//          ray voxel, duplicates included, then a hit; what the accelerator computes);
//   cloud: insertPointCloud(cloud, origin, maxrange) per scan (OctoMap's default scan
//          semantics: per-scan dedup, occupied wins; what graph2tree does).
// Voxel updates are counted in separate, untimed passes with OctoMap's own computeRayKeys (ray)
// and computeUpdate (cloud); those passes are timed too, as OctoMap's ray-casting share.
#include <fmt/format.h>
#include <octomap/OcTree.h>
#include <octomap/ScanGraph.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "omu/scangen/scangen.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr const char* kUsage =
    "usage: omu-octomap-bench IN.graph [--res 0.2] [--max-range M] [--runs 3] [--form ray|cloud|both]\n"
    "                         [--scans A:B] [--json OUT.json] [-q]\n";

[[noreturn]] void usage_error(const std::string& m) {
  std::fprintf(stderr, "omu-octomap-bench: error: %s\n%s", m.c_str(), kUsage);
  std::exit(2);
}

struct WorldScan {
  octomap::Pointcloud points;  // world frame
  octomap::point3d origin;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{:.4f}", i ? ", " : "", v[i]);
  return s + "]";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  std::string in, json_path, form = "both", scans_arg;
  double res = 0.2, max_range = -1;
  int runs = 3;
  bool quiet = false;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string& f = a[i];
    if (f == "-h" || f == "--help") {
      std::printf("%s", kUsage);
      return 0;
    }
    if (f == "-q") {
      quiet = true;
      continue;
    }
    if (f.rfind("--", 0) != 0) {
      in = f;
      continue;
    }
    if (i + 1 >= a.size()) usage_error(f + ": missing value");
    const std::string& v = a[++i];
    if (f == "--res") res = std::atof(v.c_str());
    else if (f == "--max-range") max_range = std::atof(v.c_str());
    else if (f == "--runs") runs = std::atoi(v.c_str());
    else if (f == "--form") form = v;
    else if (f == "--scans") scans_arg = v;
    else if (f == "--json") json_path = v;
    else usage_error(f + ": unknown flag");
  }
  if (in.empty()) usage_error("no input .graph");
  if (res <= 0 || runs < 1 || (form != "ray" && form != "cloud" && form != "both")) usage_error("bad --res, --runs or --form");
  auto log = [&](const std::string& m) {
    if (!quiet) std::fprintf(stderr, "omu-octomap-bench: %s\n", m.c_str());
  };

  // ---- input: mapped to the world frame as insertPointCloud(const ScanNode&) (graph2tree) does
  const auto t_load = Clock::now();
  octomap::ScanGraph graph;
  {
    std::ifstream f(in, std::ios::binary);
    if (!f) usage_error(in + ": cannot open");
  }
  bool read_ok;
  {
    omu::scangen::QuietStderr q;  // ScanGraph prints a line per node
    read_ok = graph.readBinary(in);
  }
  if (!read_ok || graph.size() == 0) {
    std::fprintf(stderr, "omu-octomap-bench: error: %s: not a readable .graph\n", in.c_str());
    return 2;
  }
  size_t first = 0, last = graph.size();
  if (!scans_arg.empty()) {
    const auto c = scans_arg.find(':');
    if (c == std::string::npos) usage_error("--scans A:B");
    if (c > 0) first = std::strtoull(scans_arg.substr(0, c).c_str(), nullptr, 10);
    if (c + 1 < scans_arg.size()) last = std::strtoull(scans_arg.substr(c + 1).c_str(), nullptr, 10);
    if (first >= last || last > graph.size()) usage_error("--scans outside the file");
  }
  std::vector<WorldScan> scans;
  size_t points = 0, idx = 0;
  for (auto it = graph.begin(); it != graph.end(); ++it, ++idx) {
    if (idx < first || idx >= last) continue;
    const octomap::pose6d pose = (*it)->pose;
    WorldScan w;
    w.points = *(*it)->scan;
    const octomap::point3d sensor_origin = pose.inv().transform(pose.trans());
    w.points.transform(pose);
    w.origin = pose.transform(sensor_origin);
    points += w.points.size();
    scans.push_back(std::move(w));
  }
  graph.clear();
  log(fmt::format("{}: scans {}:{}, {} points ({:.1f} s)", in, first, last, points, since(t_load)));

  // ---- ray form: count pass (computeRayKeys, untimed for the figures), then timed runs -----
  uint64_t ray_misses = 0, ray_hits = 0, ray_truncated = 0, ray_rejected = 0;
  std::vector<uint64_t> per_scan;
  double raycast_s = 0;
  std::vector<double> ray_runs, cloud_runs;
  size_t ray_nodes = 0, ray_leaves = 0, cloud_nodes = 0, cloud_leaves = 0;
  uint64_t cloud_free = 0, cloud_occ = 0;
  double computeupdate_s = 0;
  if (form != "cloud") {
    octomap::OcTree t(res);
    octomap::KeyRay ray;
    const auto t0 = Clock::now();
    for (const auto& s : scans) {
      uint64_t u = 0;
      for (const auto& p : s.points) {
        if (max_range > 0 && (p - s.origin).norm() > max_range) {
          const octomap::point3d e = s.origin + (p - s.origin).normalized() * static_cast<float>(max_range);
          if (!t.computeRayKeys(s.origin, e, ray)) {
            ++ray_rejected;
            continue;
          }
          ++ray_truncated;
          u += ray.size();
          ray_misses += ray.size();
        } else {
          if (!t.computeRayKeys(s.origin, p, ray)) {
            ++ray_rejected;
            continue;
          }
          u += ray.size() + 1;
          ray_misses += ray.size();
          ++ray_hits;
        }
      }
      per_scan.push_back(u);
    }
    raycast_s = since(t0);
    log(fmt::format("ray form: {} voxel updates ({} misses, {} hits, {} truncated rays); computeRayKeys alone {:.2f} s",
                    ray_misses + ray_hits, ray_misses, ray_hits, ray_truncated, raycast_s));
    for (int r = 0; r < runs; ++r) {
      octomap::OcTree tree(res);
      const auto t1 = Clock::now();
      for (const auto& s : scans)
        for (const auto& p : s.points) tree.insertRay(s.origin, p, max_range);
      ray_runs.push_back(since(t1));
      ray_nodes = tree.size();
      ray_leaves = tree.getNumLeafNodes();
      log(fmt::format("ray form run {}/{}: {:.2f} s ({} nodes)", r + 1, runs, ray_runs.back(), ray_nodes));
    }
  }
  if (form != "ray") {
    octomap::OcTree t(res);
    const auto t0 = Clock::now();
    for (const auto& s : scans) {
      octomap::KeySet fr, oc;
      t.computeUpdate(s.points, s.origin, fr, oc, max_range);
      cloud_free += fr.size();
      cloud_occ += oc.size();
    }
    computeupdate_s = since(t0);
    log(fmt::format("cloud form: {} voxel updates ({} free, {} occupied, deduplicated per scan); computeUpdate alone {:.2f} s",
                    cloud_free + cloud_occ, cloud_free, cloud_occ, computeupdate_s));
    for (int r = 0; r < runs; ++r) {
      octomap::OcTree tree(res);
      const auto t1 = Clock::now();
      for (const auto& s : scans) tree.insertPointCloud(s.points, s.origin, max_range, false, false);
      cloud_runs.push_back(since(t1));
      cloud_nodes = tree.size();
      cloud_leaves = tree.getNumLeafNodes();
      log(fmt::format("cloud form run {}/{}: {:.2f} s ({} nodes)", r + 1, runs, cloud_runs.back(), cloud_nodes));
    }
  }

  const double frames = double(points) / 76800.0;
  std::string js = "{\n";
  js += fmt::format("  \"input\": \"{}\",\n  \"scan_range\": \"{}:{}\",\n  \"scans\": {},\n  \"points\": {},\n", in, first, last,
                    scans.size(), points);
  js += fmt::format("  \"resolution\": {},\n  \"max_range\": {},\n  \"runs\": {},\n  \"octomap_version\": \"{}\",\n", res,
                    max_range, runs, OCTOMAP_VERSION);
  if (form != "cloud") {
    const double m = median(ray_runs);
    js += "  \"ray\": {\n";
    js += fmt::format("    \"runs_s\": {},\n    \"median_s\": {:.4f},\n", list(ray_runs), m);
    js += fmt::format("    \"voxel_updates\": {},\n    \"misses\": {},\n    \"hits\": {},\n    \"truncated\": {},\n    \"rejected\": {},\n",
                      ray_misses + ray_hits, ray_misses, ray_hits, ray_truncated, ray_rejected);
    js += fmt::format("    \"raycast_only_s\": {:.4f},\n    \"nodes\": {},\n    \"leaves\": {},\n", raycast_s, ray_nodes, ray_leaves);
    js += fmt::format("    \"updates_per_s\": {:.1f},\n    \"frames_per_s_320x240\": {:.4f},\n", double(ray_misses + ray_hits) / m,
                      frames / m);
    js += "    \"per_scan_updates\": [";
    if (per_scan.size() <= 5000)
      for (size_t i = 0; i < per_scan.size(); ++i) js += fmt::format("{}{}", i ? ", " : "", per_scan[i]);
    js += "]\n  }";
    js += form == "both" ? ",\n" : "\n";
  }
  if (form != "ray") {
    const double m = median(cloud_runs);
    js += "  \"cloud\": {\n";
    js += fmt::format("    \"runs_s\": {},\n    \"median_s\": {:.4f},\n", list(cloud_runs), m);
    js += fmt::format("    \"voxel_updates\": {},\n    \"free_updates\": {},\n    \"occupied_updates\": {},\n", cloud_free + cloud_occ,
                      cloud_free, cloud_occ);
    js += fmt::format("    \"computeupdate_only_s\": {:.4f},\n    \"nodes\": {},\n    \"leaves\": {},\n", computeupdate_s, cloud_nodes,
                      cloud_leaves);
    js += fmt::format("    \"frames_per_s_320x240\": {:.4f}\n  }}\n", frames / m);
  }
  js += "}\n";
  if (!json_path.empty()) {
    std::ofstream f(json_path);
    f << js;
    if (!f) {
      std::fprintf(stderr, "omu-octomap-bench: error: %s: cannot write\n", json_path.c_str());
      return 2;
    }
  } else {
    std::fputs(js.c_str(), stdout);
  }
  return 0;
}
