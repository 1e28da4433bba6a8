// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Map export: the accelerator's map (its leaves, read back through the readback window with
// omu::Driver::walk_map, or from the bit-exact model) as an octomap::OcTree, written as
// OctoMap's `.ot` (exact: float log-odds of every node) and `.bt` (max-likelihood, pruned),
// both readable by octovis and OctoMap's tools.
//
// Exactness: every leaf is created at its own depth (a pruned node of the accelerator is a
// leaf at depth < 16 in the OcTree too) with log-odds lo / 4096 (s3.12, exact in float32),
// and every inner node gets the maximum of its children, which is what OctoMap's
// updateNode() leaves in inner nodes. The tree is not pruned. So for a map that OctoMap built
// from the same updates with the quantised parameters, leaves, depths, values, size() and
// getNumLeafNodes() are identical, and so are the .ot and .bt files, byte for byte.
#pragma once

#include <octomap/OcTree.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "omu/model/pe_model.h"  // omu::Leaf, omu::PeParams

namespace omu {

class Driver;

// An OcTree holding exactly `leaves` (each: key of its first voxel, depth 1..16, s3.12
// log-odds), with the occupancy parameters of `params` (quantised, as the accelerator uses
// them) so that isNodeOccupied() classifies like the accelerator. Throws std::invalid_argument
// on a leaf that overlaps another one or has a depth outside 1..16.
std::unique_ptr<octomap::OcTree> leaves_to_octree(const std::vector<Leaf>& leaves, double resolution,
                                                  const PeParams& params);

// Reads the accelerator's map through the back door (Driver::walk_map) into an OcTree.
// *stats, if given, receives the walk's node counts (OctoMap's size() and getNumLeafNodes()).
std::unique_ptr<octomap::OcTree> read_map(Driver& drv, TreeStats* stats = nullptr,
                                          std::vector<Leaf>* leaves = nullptr);

// `.ot` through OcTree::write (exact) and `.bt` through OcTree::writeBinary (max-likelihood,
// pruned; done on a copy, `tree` is not modified). Throw std::runtime_error naming the file.
void write_ot(const octomap::OcTree& tree, const std::string& path);
void write_bt(const octomap::OcTree& tree, const std::string& path);

// Reads a `.ot` or `.bt` back (octomap::AbstractOcTree::read / OcTree::readBinary). Throws
// std::runtime_error naming the file when it cannot be read or is not an OcTree.
std::unique_ptr<octomap::OcTree> read_octree_file(const std::string& path);

}  // namespace omu
