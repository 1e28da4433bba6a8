// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu-scangen: a virtual range sensor. Casts rays through a published OctoMap map (.bt/.ot)
// along a trajectory through its free space and writes an OctoMap ScanGraph (.graph). See
// docs/performance.md ("Workloads") and `omu-scangen --help`.
#include <fmt/format.h>
#include <octomap/ScanGraph.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "omu/scangen/scangen.h"

#ifndef OMU_SCANGEN_DATA_DIR
#define OMU_SCANGEN_DATA_DIR "../shared/data"
#endif

namespace sg = omu::scangen;

namespace {

constexpr const char* kUsage =
    "usage: omu-scangen --preset fr079|campus|newcollege [options] -o OUT.graph\n"
    "       omu-scangen --map MAP.bt|MAP.ot [options] -o OUT.graph\n"
    "       omu-scangen --subset IN.graph [--scans A:B] [--every K] -o OUT.graph\n";

constexpr const char* kHelp =
    "\n"
    "Casts the beams of a virtual range sensor through an OctoMap map (octomap::OcTree::castRay,\n"
    "unknown cells transparent) along a trajectory through the map's free space, and writes an\n"
    "OctoMap ScanGraph: one node per scan, points in the sensor frame, node pose = sensor pose.\n"
    "Deterministic given the options and the seed.\n"
    "\n"
    "--preset NAME      fr079 | campus | newcollege: the shape of the OMU paper's Table II\n"
    "                   (docs/performance.md, \"Workloads\"); later options override it.\n"
    "--map FILE         the map (.bt or .ot). Default with a preset: DATA_DIR/<preset map>.\n"
    "--data-dir DIR     where the preset maps are. Default: " OMU_SCANGEN_DATA_DIR "\n"
    "--scans N          number of scans.\n"
    "--sensor KIND      tilting (2D fan, pitched per line) | spherical (azimuth x elevation) |\n"
    "                   pushbroom (one vertical fan, left on even scans, right on odd scans).\n"
    "--h-beams N        beams per fan (tilting) or azimuths (spherical).\n"
    "--h-fov DEG        horizontal field of view (spherical 360: the full circle).\n"
    "--v-beams N        tilt lines (tilting), elevations (spherical), beams (pushbroom).\n"
    "--v-min DEG, --v-max DEG   vertical field of view (tilt, elevation or fan angle).\n"
    "--max-range M      no return beyond M metres.\n"
    "--noise SIGMA      Gaussian range noise, m (0: none).\n"
    "--seed S           noise seed (64-bit).\n"
    "--height H         sensor height above the ground voxel, m.\n"
    "--clearance C      minimum horizontal distance of the path to obstacles, m.\n"
    "--spacing D        one scan every D m back and forth along the path (0: the scans spread\n"
    "                   evenly over one pass).\n"
    "--max-step S       largest ground step between neighbouring planning cells, m.\n"
    "--close-radius R   unseen gaps up to 2R wide inside free space count as traversable, m.\n"
    "--poses FILE       also write the poses as text ('i x y z yaw_rad points').\n"
    "--json FILE        write a summary (workload statistics) as JSON.\n"
    "--subset IN        copy scans A:B of IN.graph keeping every K-th point (--scans A:B, --every K).\n"
    "-o OUT.graph       output file.\n"
    "-q                 no progress.\n"
    "\n"
    "Exit status: 0 success, 2 bad usage or input.\n";

[[noreturn]] void usage_error(const std::string& m) {
  std::fprintf(stderr, "omu-scangen: error: %s\n%s(omu-scangen --help for details)\n", m.c_str(), kUsage);
  std::exit(2);
}

double to_double(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0') usage_error(fmt::format("{} {}: not a number", flag, v));
  return d;
}

long long to_int(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const long long d = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0') usage_error(fmt::format("{} {}: not an integer", flag, v));
  return d;
}

std::string json_str(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  std::string preset_name, map_path, data_dir = OMU_SCANGEN_DATA_DIR, out, poses_path, json_path, subset_in, scans_arg;
  long long every = 1;
  bool quiet = false;
  sg::Preset p;
  p.name = "custom";
  // The preset first, so that later options override it whatever their order.
  for (size_t i = 0; i + 1 < a.size(); ++i)
    if (a[i] == "--preset") preset_name = a[i + 1];
  if (!preset_name.empty()) {
    auto pr = sg::preset(preset_name);
    if (!pr) usage_error(fmt::format("--preset {}: unknown (fr079, campus, newcollege)", preset_name));
    p = *pr;
  }
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string& f = a[i];
    if (f == "-h" || f == "--help") {
      std::printf("%s%s", kUsage, kHelp);
      return 0;
    }
    if (f == "-q") {
      quiet = true;
      continue;
    }
    if (i + 1 >= a.size()) usage_error(fmt::format("{}: missing value or unknown flag", f));
    const std::string& v = a[++i];
    if (f == "--preset") {
    } else if (f == "--map") map_path = v;
    else if (f == "--data-dir") data_dir = v;
    else if (f == "--scans") scans_arg = v;
    else if (f == "--sensor") {
      auto k = sg::parse_sensor(v);
      if (!k) usage_error(fmt::format("--sensor {}: tilting, spherical or pushbroom", v));
      p.sensor.kind = *k;
    } else if (f == "--h-beams") p.sensor.h_beams = static_cast<int>(to_int(f, v));
    else if (f == "--h-fov") p.sensor.h_fov_deg = to_double(f, v);
    else if (f == "--v-beams") p.sensor.v_beams = static_cast<int>(to_int(f, v));
    else if (f == "--v-min") p.sensor.v_min_deg = to_double(f, v);
    else if (f == "--v-max") p.sensor.v_max_deg = to_double(f, v);
    else if (f == "--max-range") p.sensor.max_range = to_double(f, v);
    else if (f == "--noise") p.sensor.noise_sigma = to_double(f, v);
    else if (f == "--seed") p.seed = static_cast<uint64_t>(std::strtoull(v.c_str(), nullptr, 10));
    else if (f == "--height") p.traj.sensor_height = to_double(f, v);
    else if (f == "--clearance") p.traj.clearance = to_double(f, v);
    else if (f == "--spacing") p.traj.spacing = to_double(f, v);
    else if (f == "--max-step") p.traj.max_step = to_double(f, v);
    else if (f == "--close-radius") p.traj.close_radius = to_double(f, v);
    else if (f == "--poses") poses_path = v;
    else if (f == "--json") json_path = v;
    else if (f == "--subset") subset_in = v;
    else if (f == "--every") every = to_int(f, v);
    else if (f == "-o") out = v;
    else usage_error(fmt::format("{}: unknown flag", f));
  }
  if (out.empty()) usage_error("no output file (-o OUT.graph)");
  const auto t0 = std::chrono::steady_clock::now();
  auto secs = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };

  try {
    if (!subset_in.empty()) {
      size_t first = 0, last = static_cast<size_t>(-1);
      if (!scans_arg.empty()) {
        const auto c = scans_arg.find(':');
        if (c == std::string::npos) usage_error("--scans A:B with --subset");
        if (c > 0) first = static_cast<size_t>(to_int("--scans", scans_arg.substr(0, c)));
        if (c + 1 < scans_arg.size()) last = static_cast<size_t>(to_int("--scans", scans_arg.substr(c + 1)));
      }
      if (every < 1) usage_error("--every must be >= 1");
      if (last == static_cast<size_t>(-1)) {
        octomap::ScanGraph g;  // count the nodes
        bool ok;
        {
          sg::QuietStderr q;
          ok = g.readBinary(subset_in);
        }
        if (!ok) throw std::runtime_error(subset_in + ": not a readable .graph");
        last = g.size();
      }
      const size_t kept = sg::subset_graph(subset_in, out, first, last, static_cast<size_t>(every));
      if (!quiet)
        std::fprintf(stderr, "omu-scangen: %s: scans %zu:%zu, every %lld-th point: %zu points -> %s\n", subset_in.c_str(),
                     first, last, every, kept, out.c_str());
      return 0;
    }
    if (!scans_arg.empty()) p.traj.scans = static_cast<int>(to_int("--scans", scans_arg));
    if (map_path.empty()) {
      if (preset_name.empty()) usage_error("--map or --preset needed");
      map_path = data_dir + "/" + p.map_file;
    }
    if (p.traj.scans <= 0) usage_error("--scans must be positive");
    if (p.sensor.max_range <= 0) usage_error("--max-range must be positive");
    if (p.sensor.noise_sigma < 0) usage_error("--noise must be >= 0");
    if (p.sensor.v_beams <= 0 || (p.sensor.kind != sg::SensorKind::kPushbroom && p.sensor.h_beams <= 0))
      usage_error("beam counts must be positive");

    const auto map = sg::load_map(map_path);
    if (!quiet)
      std::fprintf(stderr, "omu-scangen: %s: res %g m, %zu nodes (%.1f s)\n", map_path.c_str(), map->getResolution(),
                   map->size(), secs());
    sg::PathInfo info;
    const std::vector<sg::Pose> poses = sg::plan_trajectory(*map, p.traj, &info);
    if (!quiet)
      std::fprintf(stderr,
                   "omu-scangen: path %.1f m (%zu cells; %zu of %zu columns traversable, component %zu), clearance "
                   "min %.2f median %.2f m (%.1f s)\n",
                   info.path_length, info.path_cells, info.traversable, info.columns, info.component, info.min_clearance,
                   info.median_clearance, secs());
    std::vector<octomap::Pointcloud> scans(poses.size());
    std::vector<size_t> counts(poses.size());
    size_t points = 0, beams = 0;
    double range_sum = 0;
    auto last_print = std::chrono::steady_clock::now();
    for (size_t i = 0; i < poses.size(); ++i) {
      const auto dirs = sg::beam_directions(p.sensor, static_cast<int>(i));
      sg::ScanStats st;
      scans[i] = sg::cast_scan(*map, poses[i], dirs, p.sensor, p.seed, static_cast<int>(i), &st);
      counts[i] = st.returns;
      points += st.returns;
      beams += st.beams;
      range_sum += st.range_sum;
      const auto now = std::chrono::steady_clock::now();
      if (!quiet && (std::chrono::duration<double>(now - last_print).count() > 10 || i + 1 == poses.size())) {
        last_print = now;
        std::fprintf(stderr, "omu-scangen: scan %zu/%zu, %zu points so far (%.0f s)\n", i + 1, poses.size(), points, secs());
      }
    }
    if (!poses_path.empty()) {
      std::ofstream f(poses_path);
      f << "# i x y z yaw_rad points\n";
      for (size_t i = 0; i < poses.size(); ++i)
        f << fmt::format("{} {:.4f} {:.4f} {:.4f} {:.5f} {}\n", i, poses[i].x, poses[i].y, poses[i].z, poses[i].yaw, counts[i]);
      if (!f) throw std::runtime_error(poses_path + ": cannot write");
    }
    sg::write_graph(out, scans, poses);
    const double wall = secs();
    const double mean_pts = double(points) / double(poses.size());
    if (!quiet)
      std::fprintf(stderr, "omu-scangen: wrote %s: %zu scans, %zu points (%.0f per scan, %.1f %% of %zu beams returned), "
                   "mean range %.2f m, %.1f s\n", out.c_str(), poses.size(), points, mean_pts,
                   100.0 * double(points) / double(beams ? beams : 1), beams, points ? range_sum / double(points) : 0.0, wall);
    if (!json_path.empty()) {
      std::ofstream f(json_path);
      f << "{\n";
      f << fmt::format("  \"preset\": {},\n  \"map\": {},\n  \"map_resolution\": {},\n", json_str(p.name), json_str(map_path),
                       map->getResolution());
      f << fmt::format("  \"description\": {},\n", json_str(p.description));
      f << fmt::format("  \"sensor\": {},\n  \"h_beams\": {},\n  \"h_fov_deg\": {},\n  \"v_beams\": {},\n", json_str(sg::to_string(p.sensor.kind)),
                       p.sensor.h_beams, p.sensor.h_fov_deg, p.sensor.v_beams);
      f << fmt::format("  \"v_min_deg\": {},\n  \"v_max_deg\": {},\n  \"max_range\": {},\n  \"noise_sigma\": {},\n  \"seed\": {},\n",
                       p.sensor.v_min_deg, p.sensor.v_max_deg, p.sensor.max_range, p.sensor.noise_sigma, p.seed);
      f << fmt::format("  \"sensor_height\": {},\n  \"clearance\": {},\n  \"spacing\": {},\n", p.traj.sensor_height,
                       p.traj.clearance, p.traj.spacing);
      f << fmt::format("  \"path_length\": {:.3f},\n  \"path_min_clearance\": {:.3f},\n  \"path_median_clearance\": {:.3f},\n",
                       info.path_length, info.min_clearance, info.median_clearance);
      f << fmt::format("  \"path_start\": [{:.3f}, {:.3f}, {:.3f}],\n  \"path_end\": [{:.3f}, {:.3f}, {:.3f}],\n", info.start.x(),
                       info.start.y(), info.start.z(), info.end.x(), info.end.y(), info.end.z());
      f << fmt::format("  \"scans\": {},\n  \"beams\": {},\n  \"points\": {},\n  \"points_per_scan\": {:.1f},\n", poses.size(), beams,
                       points, mean_pts);
      f << fmt::format("  \"mean_range\": {:.4f},\n  \"wall_s\": {:.2f}\n}}\n", points ? range_sum / double(points) : 0.0, wall);
      if (!f) throw std::runtime_error(json_path + ": cannot write");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omu-scangen: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
