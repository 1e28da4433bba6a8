// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu-raymap: the rows per PE a scan needs. Builds the log-odds OctoMap tree that OMU builds
// from the scan, tracks the rows each PE has in use after every update, and writes the tree as
// an exact .ot file, whose rows per PE scripts/synth_rows.py counts (`synth_rows.py --scan`
// runs this tool).
//
//   omu-raymap INPUT RES OUT.ot [--max-range M] [--scans N] [--float-params] [--bt OUT.bt]
//
// INPUT: an OctoMap ScanGraph (.graph) or OctoMap's scan.dat text ("x y z" lines, one scan,
// sensor at the origin), read by omu::ref::load_scans. The updates are omu::ref::ray_updates,
// OMU's ray semantics (a miss for every voxel of computeRayKeys(origin, end), then a hit for
// the end voxel; beyond --max-range a ray truncated at that range and no hit), applied with
// updateNode (OctoMap prunes 8 equal children at once, as the PE does). Parameters: the
// accelerator's defaults quantised to s3.12 (omu::default_params()), with which OctoMap and the
// PE build identical trees (docs/pe.md); --float-params: OctoMap's float defaults.
//
// Prints the rows in use per PE at the end and their peak over the stream (the PE's
// rows_hwm_o: rows freed by pruning are reused, so the peak is the high-water mark); --bt also
// writes the max-likelihood .bt OctoMap would write of the same tree.
// Exit status: 0 success, 1 an output could not be written, 2 bad usage or bad input.
#include <CLI/CLI.hpp>
#include <octomap/OcTree.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "omu/model/pe_model.h"
#include "omu/ref/octomap_ref.h"

namespace {

constexpr int kExitOk = 0, kExitWrite = 1, kExitUsage = 2;

// Rows the key's PE holds on the path to `key`: 1 for the PE root (the depth-1 node, row 0)
// if it exists, plus 1 for every inner node at depths 1..15 on the path (its children's
// row). An updateNode changes nodes on that path only (new nodes, expansion of a pruned
// node into 8 leaves, pruning of 8 equal leaf children), so the difference of this count
// before and after an update is the change of the PE's rows in use.
unsigned path_rows(const octomap::OcTree& tree, const octomap::OcTreeKey& key) {
  const octomap::OcTreeNode* node = tree.getRoot();
  if (!node) return 0;
  const unsigned oct = octomap::computeChildIdx(key, 15);
  if (!tree.nodeChildExists(node, oct)) return 0;
  node = tree.getNodeChild(node, oct);
  unsigned rows = 1;
  for (int d = 1; d <= 15 && tree.nodeHasChildren(node); ++d) {
    ++rows;
    const unsigned i = octomap::computeChildIdx(key, 15 - d);
    if (!tree.nodeChildExists(node, i)) break;
    node = tree.getNodeChild(node, i);
  }
  return rows;
}

struct Options {
  std::string input, out, bt;
  double res = 0.0;
  double max_range = -1.0;
  size_t max_scans = 0;
  bool float_params = false;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"Builds the log-odds OctoMap tree OMU builds from a scan (ray semantics) and reports the rows\n"
               "each PE needs (their peak over the stream = the PE's rows_hwm_o).",
               "omu-raymap"};
  app.add_option("INPUT", o.input, ".graph (OctoMap ScanGraph) or scan.dat text (x y z lines)")->required();
  app.add_option("RES", o.res, "resolution in m")->required()->check(CLI::PositiveNumber);
  app.add_option("OUT", o.out, "the tree as an exact .ot file")->required();
  app.add_option("--max-range", o.max_range, "sensor range in m (default: none)");
  app.add_option("--scans", o.max_scans, "only the first N scans of a .graph");
  app.add_flag("--float-params", o.float_params, "OctoMap's float parameters instead of the quantised ones");
  app.add_option("--bt", o.bt, "also write the max-likelihood .bt");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }

  std::vector<omu::ref::Scan> scans;
  try {
    scans = omu::ref::load_scans(o.input, o.max_scans);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omu-raymap: %s\n", e.what());
    return kExitUsage;
  }
  omu::ref::Reference ref = o.float_params ? omu::ref::Reference::octomap_defaults(o.res)
                                           : omu::ref::Reference::quantized(o.res, omu::default_params());
  octomap::OcTree& tree = ref.tree();
  const size_t n_scans = scans.size();
  uint64_t points = 0, rays = 0, rejected = 0, updates = 0;
  long used[8] = {}, peak[8] = {};  // rows in use per PE, and their maximum over the stream
  for (omu::ref::Scan& scan : scans) {
    std::vector<omu::ref::Scan> one;
    one.push_back(std::move(scan));
    omu::ref::RayStats st;
    const std::vector<omu::ref::VoxelUpdate> ups = omu::ref::ray_updates(one, o.res, o.max_range, -1, 0, &st);
    points += st.points;
    rays += st.rays;
    rejected += st.rejected;
    for (const omu::ref::VoxelUpdate& u : ups) {
      const octomap::OcTreeKey k(u.key.x, u.key.y, u.key.z);
      const unsigned oct = octomap::computeChildIdx(k, 15);
      const long before = path_rows(tree, k);
      ref.apply(u);
      used[oct] += long(path_rows(tree, k)) - before;
      if (used[oct] > peak[oct]) peak[oct] = used[oct];
      ++updates;
    }
  }
  if (!tree.write(o.out)) {
    std::fprintf(stderr, "omu-raymap: cannot write %s\n", o.out.c_str());
    return kExitWrite;
  }
  const size_t nodes = tree.size();
  if (!o.bt.empty() && !tree.writeBinary(o.bt)) {  // max-likelihood + prune, as OctoMap does
    std::fprintf(stderr, "omu-raymap: cannot write %s\n", o.bt.c_str());
    return kExitWrite;
  }
  std::printf("omu-raymap: %s: %zu scans, %llu points, %llu rays, %llu rejected, %llu updates, %zu nodes, "
              "res %g, max range %g, %s parameters -> %s\n",
              o.input.c_str(), n_scans, (unsigned long long)points, (unsigned long long)rays,
              (unsigned long long)rejected, (unsigned long long)updates, nodes, o.res, o.max_range,
              o.float_params ? "OctoMap float" : "quantised (s3.12)", o.out.c_str());
  std::printf("omu-raymap: rows in use at the end (octant 0..7):");
  for (long u : used) std::printf(" %ld", u);
  std::printf("\nomu-raymap: peak rows in use (octant 0..7):       ");
  for (long p : peak) std::printf(" %ld", p);
  std::printf("\n");
  return kExitOk;
}
