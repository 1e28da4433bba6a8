// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::scangen: a virtual range sensor for the benchmarks (docs/performance.md, "Workloads").
//   - a trajectory through the free space of a published OctoMap map (.bt/.ot): the map is
//     rasterised, every column gets a ground height, columns where a robot body fits are
//     "traversable", and the path is the longest clearance-weighted shortest path through the
//     largest traversable component (a double Dijkstra sweep), sampled at even arc length or
//     walked back and forth at a fixed spacing;
//   - beams of a tilting 2D laser, a spherical (rotating) scanner or a vertical push-broom line,
//     cast through the map with octomap::OcTree::castRay (unknown cells are transparent), ended
//     on the face of the first occupied voxel, with seeded Gaussian range noise;
//   - an octomap::ScanGraph with the points in the sensor frame and the node pose = sensor pose.
// Everything is deterministic given the options and the seed.
#pragma once

#include <octomap/OcTree.h>
#include <octomap/Pointcloud.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <streambuf>
#include <string>
#include <vector>

namespace omu::scangen {

enum class SensorKind { kTilting, kSpherical, kPushbroom };

const char* to_string(SensorKind k);
std::optional<SensorKind> parse_sensor(const std::string& s);

// Beam pattern, in the sensor frame (x forward, y left, z up).
//   tilting:   a 2D laser fan of h_beams over h_fov_deg (centred on x) in a scan plane pitched
//              by v_beams tilt angles from v_min_deg to v_max_deg (one fan per tilt, in order);
//   spherical: h_beams azimuths over h_fov_deg (360: the full circle, endpoint excluded), each a
//              vertical line of v_beams elevations from v_min_deg to v_max_deg;
//   pushbroom: one vertical fan of v_beams angles from v_min_deg (-90: down) to v_max_deg (+90:
//              up) in the y-z plane, looking left on even scans and right on odd scans (the two
//              side-mounted lasers of a push-broom rig); h_beams and h_fov_deg are unused.
struct Sensor {
  SensorKind kind = SensorKind::kSpherical;
  int h_beams = 360;
  double h_fov_deg = 360.0;
  int v_beams = 90;
  double v_min_deg = -45.0;
  double v_max_deg = 45.0;
  double max_range = 30.0;    // m: no return beyond (castRay maxRange)
  double noise_sigma = 0.0;   // m: Gaussian range noise, seeded
};

// Unit beam directions in the sensor frame, in firing order. scan_index selects the side of a
// push-broom sensor.
std::vector<octomap::point3d> beam_directions(const Sensor& s, int scan_index);

struct TrajectoryOptions {
  int scans = 10;
  double sensor_height = 1.0;  // m above the top of the ground voxel (the lowest known voxel of a column)
  double clearance = 0.5;      // m: minimum horizontal distance to non-traversable columns
  double spacing = 0.0;        // m; 0: spread the scans evenly over one pass of the path;
                               // > 0: one scan every `spacing` m, back and forth along the path
  double body_min = 0.25;      // m: the robot's body occupies [ground + body_min,
  double body_top = 0.3;       //    ground + sensor_height + body_top]: no occupied voxel there
  double max_step = 0.3;       // m: largest ground-height step between neighbouring columns
  double center_weight = 1.0;  // m: path cost per step = len * (1 + center_weight / clearance)
  double close_radius = 0.5;   // m: unseen gaps up to twice this wide inside free space are closed
  double plan_cell = 0.2;      // m: planning cells are k x k map columns, k * res >= plan_cell
};

struct Pose {
  double x = 0, y = 0, z = 0, yaw = 0;  // sensor position (m), heading (rad); roll = pitch = 0
  octomap::pose6d pose6d() const;
};

struct PathInfo {
  size_t columns = 0;              // map columns (x-y cells at map resolution)
  size_t traversable = 0;          // columns where the body fits and the sensor voxel is free
  size_t component = 0;            // columns of the largest component with enough clearance
  size_t path_cells = 0;
  double path_length = 0.0;        // m
  double min_clearance = 0.0;      // m, along the path
  double median_clearance = 0.0;   // m, along the path
  octomap::point3d start, end;     // sensor positions at the ends of the path
};

// Plans the trajectory; throws std::runtime_error if the map has no usable free space.
std::vector<Pose> plan_trajectory(const octomap::OcTree& map, const TrajectoryOptions& o, PathInfo* info = nullptr);

struct ScanStats {
  size_t beams = 0;
  size_t returns = 0;  // points written
  double range_sum = 0.0;
};

// Seed of scan `scan_index` (SplitMix64 of seed and index).
uint64_t scan_seed(uint64_t seed, int scan_index);
// Standard normal variate from a SplitMix64 state (Box-Muller), the same on every platform.
double gaussian(uint64_t& state);

// Casts the beams from `pose` through `map`: a return where castRay (unknown cells transparent,
// maxRange = s.max_range) reaches an occupied voxel; the range is the distance to that voxel's
// face (getRayIntersection) plus 1 mm, plus noise_sigma * N(0,1). Points are in the sensor frame.
octomap::Pointcloud cast_scan(const octomap::OcTree& map, const Pose& pose, const std::vector<octomap::point3d>& dirs,
                              const Sensor& s, uint64_t seed, int scan_index, ScanStats* stats = nullptr);

struct Preset {
  std::string name;
  std::string map_file;       // relative to the data directory
  std::string description;
  Sensor sensor;
  TrajectoryOptions traj;
  uint64_t seed = 1;
};

// "fr079", "campus", "newcollege" (docs/performance.md, "Workloads").
std::optional<Preset> preset(const std::string& name);
std::vector<std::string> preset_names();

// Silences stderr (file descriptor 2 and std::cerr) while it lives: OctoMap's ScanGraph and
// OcTree readers and writers print a line per node or file.
class QuietStderr {
 public:
  QuietStderr();
  ~QuietStderr();
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_ = -1;
  std::streambuf* old_ = nullptr;
};

// Reads a .bt (readBinary) or .ot (AbstractOcTree::read) OcTree; throws std::runtime_error.
std::unique_ptr<octomap::OcTree> load_map(const std::string& path);

// Writes an octomap::ScanGraph (.graph): node i = scans[i] (sensor frame) at poses[i], edges
// i -> i+1 with constraint poses[i]^-1 * poses[i+1]. Takes ownership of the clouds' contents.
void write_graph(const std::string& path, std::vector<octomap::Pointcloud>& scans, const std::vector<Pose>& poses);

// Copies nodes [first, last) of a .graph, keeping every `every`-th point of each (indices
// 0, every, 2*every, ...); returns the points kept.
size_t subset_graph(const std::string& in, const std::string& out, size_t first, size_t last, size_t every);

}  // namespace omu::scangen
