// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// synth_rows_raymap: build the log-odds OctoMap tree that OMU builds from a scan, and write
// it as an exact .ot file, so scripts/synth_rows.py can count the rows per PE it takes.
// Built and run by `scripts/synth_rows.py --scans ...` (needs g++ and liboctomap-dev, both
// in `make deps`); usable on its own:
//
//   g++ -O2 -std=c++17 scripts/synth_rows_raymap.cpp -loctomap -loctomath -o raymap
//   raymap INPUT RES OUT.ot [--max-range M] [--scans N] [--float-params] [--bt OUT.bt]
//
// INPUT: an OctoMap ScanGraph (.graph) or a text file of "x y z" lines (one scan, sensor at
// the origin, as OctoMap's scan.dat). Semantics: OMU's ray semantics, the same stream as
// harness/src/ref/octomap_ref.cpp ray_updates(): for every point in order, a miss for every
// voxel of computeRayKeys(origin, end), then a hit for the end voxel; a point farther than
// --max-range gives a ray truncated at that range and no hit (as insertPointCloud). The
// tree is updated with updateNode(key, occupied) (OctoMap prunes 8 equal children at once,
// exactly as the PE does). Parameters: the accelerator's defaults quantised to s3.12 (hit
// 3471/4096, miss -1661/4096, clamps -2.0 / 14381/4096, threshold 0), with which OctoMap and
// the PE build identical trees (docs/pe.md); --float-params uses OctoMap's float defaults.
// It prints the rows in use per PE at the end and their peak over the stream (= the PE's
// rows_hwm_o); --bt also writes the max-likelihood .bt OctoMap would write of the same tree.
#include <octomap/octomap.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace {

struct Scan {
  octomap::Pointcloud points;
  octomap::point3d origin;
};

// Access to the protected parameter fields, for values the probability setters cannot hit.
class Tree : public octomap::OcTree {
 public:
  explicit Tree(double res) : octomap::OcTree(res) {}
  void set_logs(float hit, float miss, float cmin, float cmax, float thres) {
    prob_hit_log = hit;
    prob_miss_log = miss;
    clamping_thres_min = cmin;
    clamping_thres_max = cmax;
    occ_prob_thres_log = thres;
  }
};

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

std::vector<Scan> load(const std::string& path, int max_scans) {
  std::vector<Scan> scans;
  if (ends_with(path, ".graph")) {
    octomap::ScanGraph graph;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "raymap: cannot open %s\n", path.c_str());
      std::exit(2);
    }
    graph.readBinary(in);
    int i = 0;
    for (auto it = graph.begin(); it != graph.end(); ++it, ++i) {
      if (max_scans > 0 && i >= max_scans) break;
      const octomap::ScanNode& node = **it;
      // As OccupancyOcTreeBase::insertPointCloud(const ScanNode&, ...) and the harness.
      const octomap::pose6d& pose = node.pose;
      const octomap::point3d sensor_origin = pose.inv().transform(pose.trans());
      Scan s;
      s.points = *node.scan;
      s.points.transform(pose);
      s.origin = pose.transform(sensor_origin);
      scans.push_back(std::move(s));
    }
  } else {
    std::FILE* f = std::fopen(path.c_str(), "r");
    if (!f) {
      std::fprintf(stderr, "raymap: cannot open %s\n", path.c_str());
      std::exit(2);
    }
    Scan s;
    s.origin = octomap::point3d(0, 0, 0);
    float x, y, z;
    char line[512];
    while (std::fgets(line, sizeof line, f))
      if (std::sscanf(line, "%f %f %f", &x, &y, &z) == 3) s.points.push_back(x, y, z);
    std::fclose(f);
    scans.push_back(std::move(s));
  }
  return scans;
}

// Rows the key's PE holds on the path to `key`: 1 for the PE root (the depth-1 node, row 0)
// if it exists, plus 1 for every inner node at depths 1..15 on the path (its children's
// row). An updateNode changes nodes on that path only (new nodes, expansion of a pruned
// node into 8 leaves, pruning of 8 equal leaf children), so the difference of this count
// before and after an update is the change of the PE's rows in use.
unsigned path_rows(const Tree& tree, const octomap::OcTreeKey& key) {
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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s INPUT RES OUT.ot [--max-range M] [--scans N] [--float-params] [--bt OUT.bt]\n",
                 argv[0]);
    return 2;
  }
  const std::string input = argv[1], out = argv[3];
  const double res = std::atof(argv[2]);
  double max_range = -1;
  int max_scans = 0;
  bool float_params = false;
  std::string bt_out;
  for (int i = 4; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--max-range") && i + 1 < argc) max_range = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--scans") && i + 1 < argc) max_scans = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--float-params")) float_params = true;
    else if (!std::strcmp(argv[i], "--bt") && i + 1 < argc) bt_out = argv[++i];
    else {
      std::fprintf(stderr, "raymap: unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  if (!(res > 0)) {
    std::fprintf(stderr, "raymap: resolution must be > 0\n");
    return 2;
  }
  Tree tree(res);
  if (!float_params) tree.set_logs(3471 / 4096.f, -1661 / 4096.f, -2.f, 14381 / 4096.f, 0.f);

  const std::vector<Scan> scans = load(input, max_scans);
  octomap::KeyRay ray;
  const uint64_t max_l1 = ray.sizeMax() - 8;  // computeRayKeys does not check its buffer
  uint64_t points = 0, rays = 0, rejected = 0, updates = 0;
  long used[8] = {}, peak[8] = {};  // rows in use per PE, and their maximum over the stream
  for (const Scan& scan : scans) {
    const octomap::point3d& origin = scan.origin;
    octomap::OcTreeKey korigin;
    const bool origin_ok = std::isfinite(origin.x()) && std::isfinite(origin.y()) && std::isfinite(origin.z()) &&
                           tree.coordToKeyChecked(origin, korigin);
    for (size_t i = 0; i < scan.points.size(); ++i) {
      const octomap::point3d& p = scan.points[i];
      ++points;
      if (!origin_ok || !std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
        ++rejected;
        continue;
      }
      const bool beyond = max_range > 0 && !((p - origin).norm() <= max_range);
      octomap::point3d end = p;
      if (beyond) end = origin + (p - origin).normalized() * static_cast<float>(max_range);
      octomap::OcTreeKey kend;
      if (!tree.coordToKeyChecked(end, kend)) {
        ++rejected;
        continue;
      }
      const uint64_t l1 = uint64_t(std::abs(int(kend[0]) - int(korigin[0]))) +
                          uint64_t(std::abs(int(kend[1]) - int(korigin[1]))) +
                          uint64_t(std::abs(int(kend[2]) - int(korigin[2])));
      if (l1 >= max_l1 || !tree.computeRayKeys(origin, end, ray)) {
        ++rejected;
        continue;
      }
      ++rays;
      auto update = [&](const octomap::OcTreeKey& k, bool hit) {
        const unsigned oct = octomap::computeChildIdx(k, 15);
        const long before = path_rows(tree, k);
        tree.updateNode(k, hit);
        used[oct] += long(path_rows(tree, k)) - before;
        if (used[oct] > peak[oct]) peak[oct] = used[oct];
        ++updates;
      };
      for (const octomap::OcTreeKey& k : ray) update(k, false);
      if (!beyond) update(kend, true);
    }
  }
  if (!tree.write(out)) {
    std::fprintf(stderr, "raymap: cannot write %s\n", out.c_str());
    return 1;
  }
  const size_t nodes = tree.size();
  if (!bt_out.empty() && !tree.writeBinary(bt_out)) {  // max-likelihood + prune, as OctoMap does
    std::fprintf(stderr, "raymap: cannot write %s\n", bt_out.c_str());
    return 1;
  }
  std::printf("raymap: %s: %zu scans, %llu points, %llu rays, %llu rejected, %llu updates, %zu nodes, "
              "res %g, max range %g, %s parameters -> %s\n",
              input.c_str(), scans.size(), (unsigned long long)points, (unsigned long long)rays,
              (unsigned long long)rejected, (unsigned long long)updates, nodes, res, max_range,
              float_params ? "OctoMap float" : "quantised (s3.12)", out.c_str());
  // The rows a PE needs are the peak (its rows_hwm_o), not the final count: rows freed by
  // pruning go to the prune stack and are reused, so the high-water mark is the peak in use.
  std::printf("raymap: rows in use at the end (octant 0..7):");
  for (long u : used) std::printf(" %ld", u);
  std::printf("\nraymap: peak rows in use (octant 0..7):       ");
  for (long p : peak) std::printf(" %ld", p);
  std::printf("\n");
  return 0;
}
