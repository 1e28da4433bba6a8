// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Map export (omu/io/map_export.h): the accelerator's leaves (here from the bit-exact model, which
// the system tests and omu-sim hold equal to the hardware's readback) as an OcTree, .ot and .bt,
// against OctoMap's own tree built from the same keys with the quantised parameters: the same
// leaves, depths, values, node counts, and byte-identical files; read back with OctoMap.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "data.h"
#include "omu/io/map_export.h"
#include "omu/io/readers.h"
#include "omu/check/sim_check.h"
#include "sim_test_util.h"

namespace {

using omu::test::TempDir;

struct Built {
  omu::Mirror mirror;
  std::vector<omu::Leaf> leaves;
  omu::TreeStats stats;
  explicit Built(unsigned rows) : mirror(rows) {}
};

// The first n points of the embedded scan.dat through the model and OctoMap.
std::unique_ptr<Built> build(size_t n) {
  auto b = std::make_unique<Built>(16384);
  const auto scans = omu::read_scans(omu::tb::data_dir(omu::tb::DataSet::kRepo) + "/scan.dat.bz2");
  const auto& s = scans.at(0);
  b->mirror.set_origin(s.origin[0], s.origin[1], s.origin[2]);
  for (size_t i = 0; i < n && i < s.points.size(); ++i) b->mirror.point(s.points[i][0], s.points[i][1], s.points[i][2]);
  b->stats = b->mirror.model().core().stats([&](const omu::Leaf& l) { b->leaves.push_back(l); });
  return b;
}

std::string ot_bytes(const octomap::OcTree& t) {
  std::ostringstream s;
  EXPECT_TRUE(t.write(s));
  return s.str();
}

std::string bt_bytes(const octomap::OcTree& t) {
  octomap::OcTree copy(t);
  std::ostringstream s;
  EXPECT_TRUE(copy.writeBinary(s));
  return s.str();
}

TEST(MapExport, LeavesDepthsValuesEqualOctomap) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto b = build(6000);
  const octomap::OcTree& ref = b->mirror.ref().tree();
  uint64_t pruned_leaves = 0;
  for (const auto& l : b->leaves) pruned_leaves += l.depth < 16;
  uint64_t prunes = 0;
  for (unsigned p = 0; p < 8; ++p) prunes += b->mirror.model().core().pe(p).counters().prunes;
  ASSERT_GT(prunes, 0u) << "the stream must exercise pruning";
  ASSERT_GT(pruned_leaves, 0u) << "the map must hold leaves above depth 16";

  const auto tree = omu::leaves_to_octree(b->leaves, 0.2, b->mirror.config().params);
  EXPECT_EQ(tree->size(), ref.size());
  EXPECT_EQ(tree->size(), b->stats.nodes);
  EXPECT_EQ(tree->getNumLeafNodes(), ref.getNumLeafNodes());
  EXPECT_EQ(tree->getNumLeafNodes(), b->stats.leaves);
  EXPECT_EQ(tree->getOccupancyThresLog(), ref.getOccupancyThresLog());
  // Leaf by leaf in iterator order: key, depth, value.
  auto a = tree->begin_leafs(), ae = tree->end_leafs();
  auto r = ref.begin_leafs(), re = ref.end_leafs();
  uint64_t n = 0;
  for (; a != ae && r != re; ++a, ++r, ++n) {
    ASSERT_EQ(a.getKey(), r.getKey()) << "leaf " << n;
    ASSERT_EQ(a.getDepth(), r.getDepth()) << "leaf " << n;
    ASSERT_EQ(a->getLogOdds(), r->getLogOdds()) << "leaf " << n;
  }
  EXPECT_TRUE(a == ae && r == re) << "leaf counts differ";
  EXPECT_EQ(n, ref.getNumLeafNodes());
  // Inner nodes too: the .ot stream holds every node's value, so equal bytes = equal trees.
  EXPECT_EQ(ot_bytes(*tree), ot_bytes(ref));
  EXPECT_EQ(bt_bytes(*tree), bt_bytes(ref));
  std::printf("[omu] export: %zu nodes, %zu leaves (%llu above depth 16), %llu prunes: .ot and .bt identical to "
              "OctoMap's\n",
              ref.size(), ref.getNumLeafNodes(), (unsigned long long)pruned_leaves, (unsigned long long)prunes);
}

TEST(MapExport, FilesReadBackWithOctomap) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto b = build(3000);
  const octomap::OcTree& ref = b->mirror.ref().tree();
  const auto tree = omu::leaves_to_octree(b->leaves, 0.2, b->mirror.config().params);
  TempDir dir;
  const std::string ot = dir.path("map.ot"), bt = dir.path("map.bt");
  omu::write_ot(*tree, ot);
  omu::write_bt(*tree, bt);
  EXPECT_EQ(tree->size(), ref.size()) << "write_bt must not modify the tree";

  const auto ot_back = omu::read_octree_file(ot);
  EXPECT_EQ(ot_back->size(), ref.size());
  EXPECT_EQ(ot_back->getNumLeafNodes(), ref.getNumLeafNodes());
  EXPECT_DOUBLE_EQ(ot_back->getResolution(), 0.2);
  for (auto it = ref.begin_leafs(), e = ref.end_leafs(); it != e; ++it) {
    const octomap::OcTreeNode* n = ot_back->search(it.getKey(), it.getDepth());
    ASSERT_NE(n, nullptr);
    ASSERT_EQ(n->getLogOdds(), it->getLogOdds());
  }

  // .bt is max-likelihood and pruned: compare classes with OctoMap's own tree, and the structure
  // with OctoMap's own .bt of the same map.
  const auto bt_back = omu::read_octree_file(bt);
  octomap::OcTree ref_ml(ref);
  ref_ml.toMaxLikelihood();
  ref_ml.prune();
  EXPECT_EQ(bt_back->size(), ref_ml.size());
  EXPECT_EQ(bt_back->getNumLeafNodes(), ref_ml.getNumLeafNodes());
  uint64_t compared = 0, class_mismatches = 0;
  for (auto it = ref.begin_leafs(), e = ref.end_leafs(); it != e; ++it) {
    const octomap::OcTreeNode* n = bt_back->search(it.getKey());
    ASSERT_NE(n, nullptr);
    ++compared;
    class_mismatches += bt_back->isNodeOccupied(n) != ref.isNodeOccupied(*it);
  }
  EXPECT_EQ(class_mismatches, 0u) << "of " << compared;
  // compare_classes (used by omu-sim for the informational comparison) agrees.
  const omu::ClassCompare cc = omu::compare_classes(*bt_back, ref);
  EXPECT_EQ(cc.a_in_b_class_mismatches + cc.a_unknown_in_b + cc.b_in_a_class_mismatches + cc.b_unknown_in_a, 0u);
  EXPECT_EQ(cc.b_leaves, ref.getNumLeafNodes());
}

TEST(MapExport, EmptyMapAndBadLeaves) {
  const omu::PeParams p = omu::default_params();
  const auto empty = omu::leaves_to_octree({}, 0.1, p);
  EXPECT_EQ(empty->size(), 0u);
  TempDir dir;
  omu::write_ot(*empty, dir.path("e.ot"));
  omu::write_bt(*empty, dir.path("e.bt"));
  EXPECT_EQ(omu::read_octree_file(dir.path("e.ot"))->size(), 0u);
  EXPECT_EQ(omu::read_octree_file(dir.path("e.bt"))->size(), 0u);

  // A depth-3 leaf and a depth-16 leaf inside it overlap.
  omu::Leaf coarse{omu::Key{0x8000, 0x8000, 0x8000}, 3, 100};
  omu::Leaf fine{omu::Key{0x8001, 0x8000, 0x8000}, 16, 100};
  EXPECT_THROW(omu::leaves_to_octree({coarse, fine}, 0.2, p), std::invalid_argument);
  EXPECT_THROW(omu::leaves_to_octree({fine, coarse}, 0.2, p), std::invalid_argument);
  EXPECT_THROW(omu::leaves_to_octree({fine, fine}, 0.2, p), std::invalid_argument);
  EXPECT_THROW(omu::leaves_to_octree({omu::Leaf{omu::Key{}, 0, 0}}, 0.2, p), std::invalid_argument);
  // Leaves at several depths become leaves at those depths.
  const auto t = omu::leaves_to_octree({coarse, omu::Leaf{omu::Key{0, 0, 0}, 16, -50}}, 0.2, p);
  EXPECT_EQ(t->getNumLeafNodes(), 2u);
  EXPECT_EQ(t->size(), 1u + 3u + 16u);  // root, path to the depth-3 leaf, path to the depth-16 leaf
  const octomap::OcTreeNode* n = t->search(octomap::OcTreeKey(0x8005, 0x8007, 0x8003));
  ASSERT_NE(n, nullptr);
  EXPECT_EQ(n->getLogOdds(), 100 / 4096.0f);
  EXPECT_EQ(t->getRoot()->getLogOdds(), 100 / 4096.0f);  // inner = max of children

  EXPECT_THROW(omu::write_ot(*t, "/nonexistent/dir/x.ot"), std::runtime_error);
  omu::test::write_file(dir.path("junk.ot"), "not an octree\n");
  EXPECT_THROW(omu::read_octree_file(dir.path("junk.ot")), std::runtime_error);
}

}  // namespace
