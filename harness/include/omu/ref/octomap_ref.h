// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::ref: the OctoMap side of the verification (the second oracle, after omu::PeModel).
//   - loaders for real scans (.graph via octomap::ScanGraph, scan.dat text, optionally .bz2),
//   - a deterministic "ray semantics" update stream (insertRay order: a miss per ray key,
//     duplicates kept, then a hit for the endpoint), optionally limited to one first-level octant,
//   - Reference: an octomap::OcTree with exactly-set float log-odds parameters (OctoMap's defaults,
//     or the hardware's fixed-point values converted to float exactly), per-update application,
//     queries, leaf enumeration per octant,
//   - compare_leaves: a leaf-by-leaf comparison of a PE subtree (omu::Leaf, fixed point) against
//     the reference octant.
// See shared/spec/octomap-semantics.md for what "matches OctoMap" means.
#pragma once

#include <octomap/OcTree.h>
#include <octomap/Pointcloud.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "omu/model/pe_model.h"

namespace omu::ref {

struct VoxelUpdate {
  omu::Key key;
  bool hit;
  bool operator==(const VoxelUpdate& o) const { return key == o.key && hit == o.hit; }
};

// One scan in the world frame: its points and the sensor origin the rays start from.
struct Scan {
  octomap::Pointcloud points;  // world frame
  octomap::point3d origin;
};

// ---------------------------------------------------------------------------------------------
// Loaders. All throw std::runtime_error naming the file and the problem (missing, empty,
// malformed, truncated, trailing bytes).
// ---------------------------------------------------------------------------------------------

// An OctoMap ScanGraph (.graph, binary), read with octomap::ScanGraph::readBinary. The file's
// layout is checked first (node/point counts against the file size, vector length tags 3/4,
// no trailing bytes), because ScanGraph::readBinary itself reports no error on a truncated
// file. Each node is mapped to the world frame exactly as OctoMap's
// insertPointCloud(const ScanNode&, ...) (graph2tree) does it: points = pose * p (float32,
// Pointcloud::transform), origin = pose * (pose^-1 * t), which equals t up to float rounding.
// max_scans > 0 reads only the first max_scans nodes (the whole file is still checked).
std::vector<Scan> load_graph(const std::string& path, size_t max_scans = 0);

// OctoMap's scan.dat text format (octovis "Pointcloud (*.dat)"): one "x y z" point per line,
// whitespace separated, blank lines allowed; one scan, sensor at (0,0,0). A path ending in
// ".bz2" is decompressed with the bzip2 tool (`bzip2 -dc`).
std::vector<Scan> load_scan_dat(const std::string& path);

// Dispatch on the extension: ".graph" -> load_graph, anything else -> load_scan_dat.
std::vector<Scan> load_scans(const std::string& path, size_t max_scans = 0);

// ---------------------------------------------------------------------------------------------
// Update streams
// ---------------------------------------------------------------------------------------------

struct RayStats {
  uint64_t points = 0;      // points seen
  uint64_t rejected = 0;    // NaN/Inf, outside the key range (origin or endpoint), or a ray
                            // longer than OctoMap's KeyRay buffer (100000 keys)
  uint64_t rays = 0;        // rays cast (points - rejected)
  uint64_t truncated = 0;   // of those, beyond max_range (free cells up to max_range, no hit)
  uint64_t misses = 0;      // miss updates generated (before the octant filter and the limit)
  uint64_t hits = 0;        // hit updates generated (before the octant filter and the limit)
  uint64_t emitted = 0;     // updates returned
  bool limited = false;     // the limit cut the stream short
};

// Ray semantics (OctoMap's insertRay / insertPointCloudRays, made deterministic): for each scan,
// for each point in order, one miss per key of computeRayKeys(origin, end) (origin voxel
// included, end voxel excluded, duplicates across rays kept), then one hit for the endpoint key.
// Max range as insertPointCloud does it: if max_range > 0 and |p - origin| > max_range, the ray
// ends at origin + dir * (float)max_range and gives free cells only, no hit. max_range <= 0: no
// limit. octant -1 keeps every update; 0..7 keeps only keys with child_index(key, 0) == octant.
// limit > 0 stops after that many returned updates.
std::vector<VoxelUpdate> ray_updates(const std::vector<Scan>& scans, double res, double max_range,
                                     int octant, size_t limit, RayStats* stats = nullptr);

// ---------------------------------------------------------------------------------------------
// Reference tree
// ---------------------------------------------------------------------------------------------

struct RefQuery {
  uint8_t status = omu::kTagUnknown;  // kTagUnknown, kTagFree or kTagOccupied
  uint8_t depth = 0;  // depth of the node found; unknown: depth of the first missing node
                      // (0 when the tree is empty)
  float lo = 0.0f;    // log-odds of the node found (0 when unknown)
};

struct OctantStats {
  uint64_t nodes = 0;   // nodes of the octant subtree (the depth-1 node included)
  uint64_t inner = 0;   // of those, nodes with children
  uint64_t leaves = 0;  // of those, nodes without children
};

class Reference {
 public:
  // Exact float log-odds parameters. Throws std::invalid_argument if hit_log < 0, miss_log > 0
  // or clamp_min_log > clamp_max_log, and std::runtime_error if the tree's parameters read back
  // (getProbHitLog() etc.) differ from the requested floats.
  Reference(double res, float hit_log, float miss_log, float clamp_min_log, float clamp_max_log,
            float occ_thres_log);
  ~Reference();
  Reference(Reference&&) noexcept;
  Reference& operator=(Reference&&) noexcept;
  Reference(const Reference&) = delete;
  Reference& operator=(const Reference&) = delete;

  // OctoMap's own defaults: hit 0.7, miss 0.4, clamp 0.1192 / 0.971, threshold 0.5, as
  // octomap::logodds() gives them (identical to a freshly constructed octomap::OcTree).
  static Reference octomap_defaults(double res);
  // The hardware's fixed-point parameters (s3.12) converted exactly: value / 4096.0f.
  static Reference quantized(double res, const omu::PeParams& p);

  void apply(const VoxelUpdate& u);  // tree.updateNode(key, hit), not lazy
  void apply(const std::vector<VoxelUpdate>& us);
  void clear();

  RefQuery query(const omu::Key& k) const;

  // Leaves in the order of OctoMap's leaf iterator (begin_leafs()). key = the leaf's first voxel
  // (the bits below its depth cleared; OctoMap's iterator gives the node's centre key).
  // octant -1: all leaves; 0..7: leaves with child_index(key, 0) == octant. A tree pruned to its
  // root (one depth-0 leaf) reports that leaf for every octant.
  void for_each_leaf(const std::function<void(const omu::Key& first_voxel_key, int depth, float lo)>& cb,
                     int octant = -1) const;
  OctantStats octant_stats(int octant) const;  // 0..7

  size_t size() const;    // tree.size(): all nodes, OctoMap's root included
  size_t leaves() const;  // tree.getNumLeafNodes()
  double resolution() const;
  float hit_log() const;
  float miss_log() const;
  float clamp_min_log() const;
  float clamp_max_log() const;
  float occ_thres_log() const;

  const octomap::OcTree& tree() const;
  octomap::OcTree& tree();

 private:
  class Tree;
  std::unique_ptr<Tree> tree_;
};

// ---------------------------------------------------------------------------------------------
// Comparison of a PE subtree against the reference
// ---------------------------------------------------------------------------------------------

struct CompareReport {
  uint64_t leaves_compared = 0;         // leaves present in both with the same key and depth
  uint64_t structure_mismatches = 0;    // leaf in one but not the other, or a different depth
  uint64_t class_mismatches = 0;        // of the compared leaves: occupied/free differs
  uint64_t exact_value_mismatches = 0;  // of the compared leaves: dut.lo / 4096.0f != ref value
  double max_abs_logodds_diff = 0.0;    // max |dut.lo / 4096 - ref| over the compared leaves
  uint64_t ref_nodes = 0;               // nodes of the reference octant subtree
  uint64_t dut_nodes = 0;               // nodes of the PE subtree, as given
  uint64_t ref_leaves = 0;
  uint64_t dut_leaves = 0;
  std::vector<std::string> first_mismatches;  // up to 10: kind, key, depth, dut and ref values

  bool ok() const {
    return structure_mismatches == 0 && class_mismatches == 0 && exact_value_mismatches == 0 &&
           ref_nodes == dut_nodes;
  }
  std::string summary() const;
};

// dut_leaves: the PE subtree's leaves (omu::walk_pe_tree), fixed point with kLogOddsFrac bits;
// the DUT classifies a leaf occupied iff lo >= occ_thres_fixed, the reference iff
// isNodeOccupied(). octant: 0..7 (the PE's first-level child index).
CompareReport compare_leaves(const Reference& ref, int octant, const std::vector<omu::Leaf>& dut_leaves,
                             uint64_t dut_nodes, int16_t occ_thres_fixed);

std::string to_string(const omu::Key& k);

}  // namespace omu::ref
