// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Input readers of omu-sim and of the host software: every supported file becomes a list of
// scans, each a point cloud in the world frame plus the sensor origin its rays start from.
// This header does not include PCL (PCD and PLY are read by PCL in one wrapper translation
// unit, harness/src/io/readers_pcl.cpp); omu/io/readers_pcl.h gives the same scans as
// pcl::PointCloud<pcl::PointXYZ> for callers that use PCL themselves.
//
// Formats (chosen by the file name, see input_format()):
//   .graph          OctoMap ScanGraph, read by octomap::ScanGraph (omu::ref::load_graph): one
//                   scan per node, points mapped to the world frame with the node pose exactly as
//                   graph2tree does it, origin = the pose translation.
//   .pcd            one scan, read by PCL (pcl::io::loadPCDFile): the points as stored; the
//                   sensor origin is the file's VIEWPOINT translation (0 0 0 when absent; the
//                   viewpoint rotation does not change rays and is ignored).
//   .ply            one scan, read by PCL (pcl::PLYReader): the vertices as stored; the sensor
//                   origin is 0 0 0 (PLY has no standard viewpoint, and PCL 1.13 does not read
//                   back the `camera` element it writes): give the pose in a list file.
//   .txt, .list     a sequence: one scan per line `path x y z qw qx qy qz` (see read_list).
//   .dat, .dat.bz2, .bz2
//                   OctoMap's scan.dat text (omu::ref::load_scan_dat): one scan, `x y z` per
//                   line, sensor at 0 0 0; `.bz2` is decompressed with the bzip2 tool.
//
// Errors: a missing, unreadable, empty, truncated or wrongly formatted file throws
// std::runtime_error whose message starts with the file name and says what is wrong
// (for list files: "list:line: ..." and the scan file's own message).
//
// ASCII PCD and PLY data lines are checked before PCL reads them (PCL 1.13 silently turns a bad
// token into 0 or NaN and a short PCD line into 0 0 0): every row must hold the declared number
// of numbers. Header counts must fit the file size (PCL allocates what the header declares).
//
// NaN and infinite coordinates are not errors: they pass through unchanged. The accelerator
// rejects such points (STATUS/ERR.point_nan, counted in POINTS_REJECTED), as do the bit-exact
// model and the OctoMap reference, so they never reach the map.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "omu/model/pe_model.h"  // omu::Key

namespace omu {

// One scan: points and sensor origin in the world frame, metres, float32 (what the
// accelerator's POINT_* and ORIGIN_* registers take).
struct PointScan {
  std::vector<std::array<float, 3>> points;
  std::array<float, 3> origin{0.0f, 0.0f, 0.0f};
  std::string source;  // where it came from: "file", "file node 3", "list:7 (file)"
};

enum class InputFormat { kGraph, kPcd, kPly, kList, kScanDat, kUnknown };

// By the file name's extension (case-insensitive): .graph, .pcd, .ply, .txt/.list,
// .dat/.dat.bz2/.bz2. Anything else is kUnknown.
InputFormat input_format(const std::string& path);
const char* format_name(InputFormat f);  // "graph", "pcd", "ply", "list", "scan.dat", "unknown"

// A half-open range of scan indices [first, last), 0-based, in file order.
struct ScanRange {
  size_t first = 0;
  size_t last = std::numeric_limits<size_t>::max();
  bool all() const { return first == 0 && last == std::numeric_limits<size_t>::max(); }
};
// "A:B" (scans A..B-1), "A:" (from A on), ":B" (the first B), "A" (only scan A).
// Throws std::invalid_argument on anything else or when B <= A.
ScanRange parse_scan_range(const std::string& text);

// Reads every scan of `path` whose index is in `range` (the whole file is still checked).
// Throws std::runtime_error (see above); an unknown extension is an error too.
// total_scans, if given, receives the number of scans in the file (list files: entries).
std::vector<PointScan> read_scans(const std::string& path, const ScanRange& range = {},
                                  size_t* total_scans = nullptr);

// Single-file readers (as read_scans for that format).
PointScan read_pcd(const std::string& path);
PointScan read_ply(const std::string& path);

// A scan sequence. One scan per line:
//   path x y z qw qx qy qz
// path: a PCD, PLY or scan.dat file (no spaces; relative to the list file's directory);
// x y z: the sensor position in the world frame (m); qw qx qy qz: its orientation, a unit
// quaternion (|q| within 1e-3 of 1; it is normalised). The file's points are in the sensor
// frame: world point = R(q) * p + t, computed like OctoMap's pose6d::transform (float32); the
// sensor origin is R(q) * v + t where v is the file's own viewpoint (normally 0 0 0, so the
// origin is t). Blank lines and lines starting with '#' are skipped.
std::vector<PointScan> read_list(const std::string& path, const ScanRange& range = {},
                                 size_t* total_scans = nullptr);

// Writers (PCL; for tests and conversions): the points as given, the origin as the PCD
// VIEWPOINT (a PLY stores no origin). Binary files and ASCII PCD (9 significant digits) read
// back exactly; PCL's ASCII PLY writer keeps 6 significant digits and drops points whose
// coordinates are all NaN. Throw std::runtime_error on failure.
void write_pcd(const std::string& path, const PointScan& scan, bool binary = true);
void write_ply(const std::string& path, const PointScan& scan, bool binary = true);

// Direct voxel updates (omu-sim --updates): one update per line
//   kx ky kz hit|miss
// keys are decimal integers 0..65535; blank lines and '#' comments are skipped. Throws
// std::runtime_error "path:line: ..." on a bad line, and on a missing or empty file.
struct KeyUpdate {
  Key key;
  bool hit = false;
};
std::vector<KeyUpdate> read_voxel_updates(const std::string& path);

}  // namespace omu
