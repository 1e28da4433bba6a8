// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/io/map_export.h"

#include <fmt/format.h>
#include <octomap/AbstractOcTree.h>

#include <fstream>
#include <stdexcept>
#include <unordered_set>

#include "omu/driver/driver.h"

namespace omu {

namespace {

// OcTree with access to the root (OctoMap creates it only inside updateNode) and to the
// exact float parameters.
class ExportTree : public octomap::OcTree {
 public:
  explicit ExportTree(double res) : octomap::OcTree(res) {}

  octomap::OcTreeNode* ensure_root() {
    if (!root) {
      root = new octomap::OcTreeNode();
      ++tree_size;
      size_changed = true;
    }
    return root;
  }

  void set_params(const PeParams& p) {
    constexpr float s = static_cast<float>(1 << kLogOddsFrac);
    prob_hit_log = p.hit / s;
    prob_miss_log = p.miss / s;
    clamping_thres_min = p.clamp_min / s;
    clamping_thres_max = p.clamp_max / s;
    occ_prob_thres_log = p.occ_thres / s;
  }
};

}  // namespace

std::unique_ptr<octomap::OcTree> leaves_to_octree(const std::vector<Leaf>& leaves, double resolution,
                                                  const PeParams& params) {
  auto tree = std::make_unique<ExportTree>(resolution);
  tree->set_params(params);
  if (leaves.empty()) return tree;
  octomap::OcTreeNode* root = tree->ensure_root();
  std::unordered_set<const octomap::OcTreeNode*> is_leaf;
  is_leaf.reserve(leaves.size() * 2);
  constexpr float scale = static_cast<float>(1 << kLogOddsFrac);
  for (const Leaf& l : leaves) {
    if (l.depth < 1 || l.depth > kTreeDepth)
      throw std::invalid_argument(fmt::format("leaves_to_octree: leaf ({},{},{}) has depth {} (1..16)", l.key.x,
                                              l.key.y, l.key.z, l.depth));
    octomap::OcTreeNode* node = root;
    for (int d = 0; d < l.depth; ++d) {
      if (is_leaf.count(node))
        throw std::invalid_argument(fmt::format("leaves_to_octree: leaf ({},{},{}) depth {} lies inside another "
                                                "leaf at depth {}",
                                                l.key.x, l.key.y, l.key.z, l.depth, d));
      const unsigned idx = child_index(l.key, d);
      node = tree->nodeChildExists(node, idx) ? tree->getNodeChild(node, idx) : tree->createNodeChild(node, idx);
    }
    if (tree->nodeHasChildren(node) || !is_leaf.insert(node).second)
      throw std::invalid_argument(fmt::format("leaves_to_octree: leaf ({},{},{}) depth {} overlaps another leaf",
                                              l.key.x, l.key.y, l.key.z, l.depth));
    node->setLogOdds(static_cast<float>(l.lo) / scale);
  }
  tree->updateInnerOccupancy();  // inner node = max of its children, as updateNode leaves it
  return tree;
}

std::unique_ptr<octomap::OcTree> read_map(Driver& drv, TreeStats* stats, std::vector<Leaf>* leaves_out) {
  std::vector<Leaf> leaves;
  const TreeStats st = drv.walk_map([&](const Leaf& l) { leaves.push_back(l); });
  if (stats) *stats = st;
  auto tree = leaves_to_octree(leaves, drv.config().resolution, drv.config().params);
  if (leaves_out) *leaves_out = std::move(leaves);
  return tree;
}

void write_ot(const octomap::OcTree& tree, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  if (!tree.write(out) || !out.flush())
    throw std::runtime_error(fmt::format("{}: writing the .ot failed (octomap::OcTree::write)", path));
}

void write_bt(const octomap::OcTree& tree, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  octomap::OcTree copy(tree);  // writeBinary converts to max-likelihood and prunes
  if (!copy.writeBinary(out) || !out.flush())
    throw std::runtime_error(fmt::format("{}: writing the .bt failed (octomap::OcTree::writeBinary)", path));
}

std::unique_ptr<octomap::OcTree> read_octree_file(const std::string& path) {
  const bool bt = path.size() >= 3 && path.compare(path.size() - 3, 3, ".bt") == 0;
  if (bt) {
    auto t = std::make_unique<octomap::OcTree>(0.1);
    if (!t->readBinary(path)) throw std::runtime_error(fmt::format("{}: not a readable .bt (OcTree::readBinary)", path));
    return t;
  }
  std::unique_ptr<octomap::AbstractOcTree> a(octomap::AbstractOcTree::read(path));
  if (!a) throw std::runtime_error(fmt::format("{}: not a readable .ot (AbstractOcTree::read)", path));
  auto* t = dynamic_cast<octomap::OcTree*>(a.get());
  if (!t) throw std::runtime_error(fmt::format("{}: holds a {}, not an OcTree", path, a->getTreeType()));
  a.release();
  return std::unique_ptr<octomap::OcTree>(t);
}

}  // namespace omu
