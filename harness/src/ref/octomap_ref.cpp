// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/ref/octomap_ref.h"

#include <fmt/format.h>
#include <octomap/ScanGraph.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unordered_map>

namespace omu::ref {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: {}", path, what));
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Size of a regular file; throws if it is missing, not a regular file, or empty.
uint64_t checked_file_size(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(path, fmt::format("cannot open ({})", std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) fail(path, "not a regular file");
  if (st.st_size == 0) fail(path, "empty file");
  return static_cast<uint64_t>(st.st_size);
}

omu::Key to_key(const octomap::OcTreeKey& k) { return omu::Key{k[0], k[1], k[2]}; }

// ---------------------------------------------------------------------------------------------
// .graph layout check (ScanGraph.cpp / Pointcloud.cpp / Pose6D.cpp / Vector3.cpp layout).
// ScanGraph::readBinary stops silently on a short read, and reserve()s whatever count it reads,
// so the layout is walked first.
// ---------------------------------------------------------------------------------------------
struct GraphLayout {
  uint32_t nodes = 0;
  std::vector<uint32_t> points;  // per node
  uint32_t edges = 0;
};

GraphLayout check_graph_layout(const std::string& path, uint64_t file_size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, fmt::format("cannot open ({})", std::strerror(errno)));
  uint64_t pos = 0;
  auto need = [&](uint64_t n, const char* what) {
    if (pos + n > file_size)
      fail(path, fmt::format("truncated .graph: {} needs {} bytes at offset {}, file has {}", what, n, pos,
                             file_size));
  };
  auto read_u32 = [&](const char* what) {
    need(4, what);
    uint32_t v = 0;
    in.seekg(static_cast<std::streamoff>(pos));
    in.read(reinterpret_cast<char*>(&v), 4);
    if (!in) fail(path, fmt::format("read error at offset {}", pos));
    pos += 4;
    return v;
  };
  auto vector_tag = [&](uint32_t expect, const char* what) {
    const uint32_t n = read_u32(what);
    if (n != expect)
      fail(path, fmt::format("malformed .graph: {} at offset {} has length tag {} (expected {})", what, pos - 4,
                             n, expect));
    need(8ull * expect, what);
    pos += 8ull * expect;
  };
  GraphLayout g;
  g.nodes = read_u32("node count");
  // A node is at least 4 (point count) + 28 + 36 (pose) + 4 (id) bytes.
  if (uint64_t(g.nodes) * 72 > file_size - 4)
    fail(path, fmt::format("malformed or truncated .graph: node count {} does not fit in {} bytes", g.nodes,
                           file_size));
  for (uint32_t i = 0; i < g.nodes; ++i) {
    const uint32_t m = read_u32("point count");
    need(uint64_t(m) * 28 + 72, "node points and pose");
    for (uint32_t j = 0; j < m; ++j) {
      // Spot-check the first and last tag of each node (walking all tags would read the whole
      // file twice), the byte count is exact either way.
      if (j == 0 || j + 1 == m) {
        vector_tag(3, "point");
      } else {
        pos += 28;
      }
    }
    vector_tag(3, "pose translation");
    vector_tag(4, "pose rotation");
    read_u32("node id");
    g.points.push_back(m);
  }
  g.edges = read_u32("edge count");
  const uint64_t edge_bytes = 8 + 28 + 36 + 8;
  if (uint64_t(g.edges) * edge_bytes != file_size - pos)
    fail(path, fmt::format("{} .graph: {} edges need {} bytes after offset {}, file has {}",
                           uint64_t(g.edges) * edge_bytes > file_size - pos ? "truncated" : "malformed (trailing bytes)",
                           g.edges, uint64_t(g.edges) * edge_bytes, pos, file_size - pos));
  return g;
}

// Reads a whole stream of text from a file or a `bzip2 -dc` pipe.
std::string read_text(const std::string& path) {
  if (!ends_with(path, ".bz2")) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, fmt::format("cannot open ({})", std::strerror(errno)));
    std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) fail(path, "read error");
    return s;
  }
  // Single-quote the path for the shell ('\'' for embedded quotes).
  std::string quoted = "'";
  for (char c : path) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  const std::string cmd = "bzip2 -dc -- " + quoted + " 2>/dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) fail(path, fmt::format("cannot run bzip2 ({})", std::strerror(errno)));
  std::string s;
  char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) s.append(buf, n);
  const int st = ::pclose(p);
  if (st == -1) fail(path, "bzip2: pclose failed");
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
    if (WIFEXITED(st) && WEXITSTATUS(st) == 127) fail(path, "bzip2 tool not found (install the bzip2 package)");
    fail(path, fmt::format("bzip2 -dc failed (exit status {}): corrupt or truncated .bz2",
                           WIFEXITED(st) ? WEXITSTATUS(st) : -1));
  }
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Loaders
// ---------------------------------------------------------------------------------------------

std::vector<Scan> load_graph(const std::string& path, size_t max_scans) {
  const uint64_t size = checked_file_size(path);
  if (size < 8) fail(path, fmt::format("truncated .graph: {} bytes (an empty graph has 8)", size));
  const GraphLayout layout = check_graph_layout(path, size);
  if (layout.nodes == 0) fail(path, "empty .graph: no nodes");

  octomap::ScanGraph graph;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, fmt::format("cannot open ({})", std::strerror(errno)));
    graph.readBinary(in);
    if (in.fail()) fail(path, "octomap::ScanGraph::readBinary failed (truncated or malformed)");
  }
  if (graph.size() != layout.nodes)
    fail(path, fmt::format("ScanGraph::readBinary read {} nodes, the file has {}", graph.size(), layout.nodes));

  std::vector<Scan> scans;
  size_t i = 0;
  for (auto it = graph.begin(); it != graph.end(); ++it, ++i) {
    if (max_scans > 0 && i >= max_scans) break;
    const octomap::ScanNode& node = **it;
    if (!node.scan || node.scan->size() != layout.points[i])
      fail(path, fmt::format("node {}: ScanGraph::readBinary read {} points, the file has {}", i,
                             node.scan ? node.scan->size() : 0, layout.points[i]));
    // As OccupancyOcTreeBase::insertPointCloud(const ScanNode&, ...): the sensor origin is
    // pose^-1 * t in the scan frame, and both cloud and origin are then transformed by pose.
    const octomap::pose6d& pose = node.pose;
    const octomap::point3d sensor_origin = pose.inv().transform(pose.trans());
    Scan s;
    s.points = *node.scan;
    s.points.transform(pose);
    s.origin = pose.transform(sensor_origin);
    scans.push_back(std::move(s));
  }
  return scans;
}

std::vector<Scan> load_scan_dat(const std::string& path) {
  checked_file_size(path);
  const std::string text = read_text(path);
  if (text.empty()) fail(path, ends_with(path, ".bz2") ? "empty after decompression" : "empty file");

  Scan s;
  s.origin = octomap::point3d(0, 0, 0);
  size_t line_no = 0;
  size_t begin = 0;
  while (begin < text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    ++line_no;
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank line
    const char* p = line.c_str();
    float v[3];
    for (int i = 0; i < 3; ++i) {
      char* q = nullptr;
      errno = 0;
      v[i] = std::strtof(p, &q);
      if (q == p || (errno == ERANGE && std::isinf(v[i])))
        fail(path, fmt::format("malformed line {}: expected \"x y z\", got \"{}\"", line_no, line));
      if (*q != '\0' && *q != ' ' && *q != '\t')
        fail(path, fmt::format("malformed line {}: expected \"x y z\", got \"{}\"", line_no, line));
      p = q;
    }
    while (*p == ' ' || *p == '\t') ++p;
    if (*p != '\0')
      fail(path, fmt::format("malformed line {}: more than 3 values in \"{}\"", line_no, line));
    s.points.push_back(v[0], v[1], v[2]);
  }
  if (s.points.size() == 0) fail(path, "no points (only blank lines)");
  std::vector<Scan> out;
  out.push_back(std::move(s));
  return out;
}

std::vector<Scan> load_scans(const std::string& path, size_t max_scans) {
  if (ends_with(path, ".graph")) return load_graph(path, max_scans);
  return load_scan_dat(path);
}

// ---------------------------------------------------------------------------------------------
// Ray semantics
// ---------------------------------------------------------------------------------------------

std::vector<VoxelUpdate> ray_updates(const std::vector<Scan>& scans, double res, double max_range, int octant,
                                     size_t limit, RayStats* stats) {
  if (!(res > 0)) throw std::invalid_argument("ray_updates: resolution must be > 0");
  if (octant < -1 || octant > 7) throw std::invalid_argument("ray_updates: octant must be -1..7");
  const octomap::OcTree tree(res);
  octomap::KeyRay ray;
  RayStats st;
  std::vector<VoxelUpdate> out;
  // KeyRay is a fixed buffer of sizeMax() keys that computeRayKeys fills without a check
  // (assert only); a 6-connected walk takes at most |dx|+|dy|+|dz| steps.
  const uint64_t max_l1 = ray.sizeMax() - 8;

  auto emit = [&](const octomap::OcTreeKey& k, bool hit) {
    if (limit > 0 && out.size() >= limit) {
      st.limited = true;
      return false;
    }
    const omu::Key key = to_key(k);
    if (octant < 0 || child_index(key, 0) == static_cast<unsigned>(octant)) out.push_back({key, hit});
    return true;
  };

  bool stop = false;
  for (const Scan& scan : scans) {
    const octomap::point3d& origin = scan.origin;
    octomap::OcTreeKey korigin;
    const bool origin_ok = std::isfinite(origin.x()) && std::isfinite(origin.y()) && std::isfinite(origin.z()) &&
                           tree.coordToKeyChecked(origin, korigin);
    for (size_t i = 0; i < scan.points.size() && !stop; ++i) {
      const octomap::point3d& p = scan.points[i];
      ++st.points;
      if (!origin_ok || !std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
        ++st.rejected;
        continue;
      }
      // insertPointCloud's test: (p - origin).norm() <= maxrange is a normal measurement.
      const bool beyond = max_range > 0 && !((p - origin).norm() <= max_range);
      octomap::point3d end = p;
      if (beyond) {
        const octomap::point3d direction = (p - origin).normalized();
        end = origin + direction * static_cast<float>(max_range);
      }
      octomap::OcTreeKey kend;
      if (!tree.coordToKeyChecked(end, kend)) {
        ++st.rejected;
        continue;
      }
      const uint64_t l1 = uint64_t(std::abs(int(kend[0]) - int(korigin[0]))) +
                          uint64_t(std::abs(int(kend[1]) - int(korigin[1]))) +
                          uint64_t(std::abs(int(kend[2]) - int(korigin[2])));
      if (l1 >= max_l1 || !tree.computeRayKeys(origin, end, ray)) {
        ++st.rejected;
        continue;
      }
      ++st.rays;
      if (beyond) ++st.truncated;
      for (const octomap::OcTreeKey& k : ray) {
        ++st.misses;
        if (!emit(k, false)) {
          stop = true;
          break;
        }
      }
      if (stop) break;
      if (!beyond) {
        ++st.hits;
        if (!emit(kend, true)) stop = true;
      }
    }
    if (stop) break;
  }
  st.emitted = out.size();
  if (stats) *stats = st;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Reference
// ---------------------------------------------------------------------------------------------

// OcTree with access to the protected parameter fields (fallback when the public
// probability setters cannot produce the requested float exactly).
class Reference::Tree : public octomap::OcTree {
 public:
  explicit Tree(double res) : octomap::OcTree(res) {}
  void set_logs_exact(float hit, float miss, float cmin, float cmax, float thres) {
    prob_hit_log = hit;
    prob_miss_log = miss;
    clamping_thres_min = cmin;
    clamping_thres_max = cmax;
    occ_prob_thres_log = thres;
  }
};

Reference::Reference(double res, float hit_log, float miss_log, float clamp_min_log, float clamp_max_log,
                     float occ_thres_log) {
  if (!(res > 0)) throw std::invalid_argument("Reference: resolution must be > 0");
  if (!(hit_log >= 0) || !(miss_log <= 0) || !(clamp_min_log <= clamp_max_log) || !std::isfinite(clamp_min_log) ||
      !std::isfinite(clamp_max_log) || !std::isfinite(occ_thres_log) || !std::isfinite(hit_log) ||
      !std::isfinite(miss_log))
    throw std::invalid_argument(fmt::format("Reference: invalid log-odds parameters hit {} miss {} clamp {}..{} thres {}",
                                            hit_log, miss_log, clamp_min_log, clamp_max_log, occ_thres_log));
  tree_ = std::make_unique<Tree>(res);
  Tree& t = *tree_;
  // The public API takes probabilities; OctoMap stores (float)log(p / (1 - p)).
  t.setProbHit(octomap::probability(hit_log));
  t.setProbMiss(octomap::probability(miss_log));
  t.setClampingThresMin(octomap::probability(clamp_min_log));
  t.setClampingThresMax(octomap::probability(clamp_max_log));
  t.setOccupancyThres(octomap::probability(occ_thres_log));
  auto exact = [&] {
    return t.getProbHitLog() == hit_log && t.getProbMissLog() == miss_log &&
           t.getClampingThresMinLog() == clamp_min_log && t.getClampingThresMaxLog() == clamp_max_log &&
           t.getOccupancyThresLog() == occ_thres_log;
  };
  if (!exact()) t.set_logs_exact(hit_log, miss_log, clamp_min_log, clamp_max_log, occ_thres_log);
  if (!exact())
    throw std::runtime_error(fmt::format(
        "Reference: OcTree parameters read back as hit {} miss {} clamp {}..{} thres {}, requested {} {} {}..{} {}",
        t.getProbHitLog(), t.getProbMissLog(), t.getClampingThresMinLog(), t.getClampingThresMaxLog(),
        t.getOccupancyThresLog(), hit_log, miss_log, clamp_min_log, clamp_max_log, occ_thres_log));
}

Reference::~Reference() = default;
Reference::Reference(Reference&&) noexcept = default;
Reference& Reference::operator=(Reference&&) noexcept = default;

Reference Reference::octomap_defaults(double res) {
  return Reference(res, octomap::logodds(0.7), octomap::logodds(0.4), octomap::logodds(0.1192),
                   octomap::logodds(0.971), octomap::logodds(0.5));
}

Reference Reference::quantized(double res, const omu::PeParams& p) {
  constexpr float scale = static_cast<float>(1 << omu::kLogOddsFrac);
  return Reference(res, p.hit / scale, p.miss / scale, p.clamp_min / scale, p.clamp_max / scale,
                   p.occ_thres / scale);
}

void Reference::apply(const VoxelUpdate& u) {
  tree_->updateNode(octomap::OcTreeKey(u.key.x, u.key.y, u.key.z), u.hit, false);
}

void Reference::apply(const std::vector<VoxelUpdate>& us) {
  for (const VoxelUpdate& u : us) apply(u);
}

void Reference::clear() { tree_->clear(); }

RefQuery Reference::query(const omu::Key& k) const {
  // OcTreeBaseImpl::search(key), with the depth tracked.
  RefQuery r;
  const octomap::OcTreeKey key(k.x, k.y, k.z);
  const Tree& t = *tree_;
  const octomap::OcTreeNode* node = t.getRoot();
  if (!node) return r;  // empty tree: the root (depth 0) is missing
  unsigned depth = 0;
  const unsigned max_depth = t.getTreeDepth();
  for (int i = static_cast<int>(max_depth) - 1; i >= 0; --i) {
    const unsigned pos = octomap::computeChildIdx(key, i);
    if (t.nodeChildExists(node, pos)) {
      node = t.getNodeChild(node, pos);
      ++depth;
    } else if (!t.nodeHasChildren(node)) {
      break;  // a leaf (or pruned node) covering the key
    } else {
      r.depth = static_cast<uint8_t>(depth + 1);  // first missing node
      return r;
    }
  }
  r.depth = static_cast<uint8_t>(depth);
  r.lo = node->getLogOdds();
  r.status = t.isNodeOccupied(node) ? omu::kTagOccupied : omu::kTagFree;
  return r;
}

void Reference::for_each_leaf(const std::function<void(const omu::Key&, int, float)>& cb, int octant) const {
  if (octant < -1 || octant > 7) throw std::invalid_argument("for_each_leaf: octant must be -1..7");
  const Tree& t = *tree_;
  const unsigned tree_depth = t.getTreeDepth();
  for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it) {
    const unsigned d = it.getDepth();
    const octomap::OcTreeKey& ck = it.getKey();  // centre key of the node
    const uint16_t mask = static_cast<uint16_t>(~((1u << (tree_depth - d)) - 1u));
    const omu::Key first{static_cast<uint16_t>(ck[0] & mask), static_cast<uint16_t>(ck[1] & mask),
                         static_cast<uint16_t>(ck[2] & mask)};
    if (octant >= 0 && d > 0 && child_index(first, 0) != static_cast<unsigned>(octant)) continue;
    cb(first, static_cast<int>(d), it->getLogOdds());
  }
}

OctantStats Reference::octant_stats(int octant) const {
  if (octant < 0 || octant > 7) throw std::invalid_argument("octant_stats: octant must be 0..7");
  OctantStats s;
  const Tree& t = *tree_;
  const octomap::OcTreeNode* root = t.getRoot();
  if (!root || !t.nodeChildExists(root, static_cast<unsigned>(octant))) return s;
  std::vector<const octomap::OcTreeNode*> stack{t.getNodeChild(root, static_cast<unsigned>(octant))};
  while (!stack.empty()) {
    const octomap::OcTreeNode* n = stack.back();
    stack.pop_back();
    ++s.nodes;
    if (t.nodeHasChildren(n)) {
      ++s.inner;
      for (unsigned i = 0; i < 8; ++i)
        if (t.nodeChildExists(n, i)) stack.push_back(t.getNodeChild(n, i));
    } else {
      ++s.leaves;
    }
  }
  return s;
}

size_t Reference::size() const { return tree_->size(); }
size_t Reference::leaves() const { return tree_->getNumLeafNodes(); }
double Reference::resolution() const { return tree_->getResolution(); }
float Reference::hit_log() const { return tree_->getProbHitLog(); }
float Reference::miss_log() const { return tree_->getProbMissLog(); }
float Reference::clamp_min_log() const { return tree_->getClampingThresMinLog(); }
float Reference::clamp_max_log() const { return tree_->getClampingThresMaxLog(); }
float Reference::occ_thres_log() const { return tree_->getOccupancyThresLog(); }
const octomap::OcTree& Reference::tree() const { return *tree_; }
octomap::OcTree& Reference::tree() { return *tree_; }

// ---------------------------------------------------------------------------------------------
// Comparison
// ---------------------------------------------------------------------------------------------

std::string to_string(const omu::Key& k) { return fmt::format("({},{},{})", k.x, k.y, k.z); }

std::string CompareReport::summary() const {
  std::string s = fmt::format(
      "{}: {} leaves compared (ref {}, dut {}), {} structure / {} class / {} exact-value mismatches, "
      "max |dlogodds| {:.6g}, nodes ref {} dut {}",
      ok() ? "MATCH" : "MISMATCH", leaves_compared, ref_leaves, dut_leaves, structure_mismatches, class_mismatches,
      exact_value_mismatches, max_abs_logodds_diff, ref_nodes, dut_nodes);
  for (const std::string& m : first_mismatches) s += "\n  " + m;
  return s;
}

CompareReport compare_leaves(const Reference& ref, int octant, const std::vector<omu::Leaf>& dut_leaves,
                             uint64_t dut_nodes, int16_t occ_thres_fixed) {
  if (octant < 0 || octant > 7) throw std::invalid_argument("compare_leaves: octant must be 0..7");
  constexpr double scale = double(1 << omu::kLogOddsFrac);
  const float thres = ref.occ_thres_log();
  auto pack = [](const omu::Key& k) { return (uint64_t(k.x) << 32) | (uint64_t(k.y) << 16) | uint64_t(k.z); };
  struct RefLeaf {
    int depth;
    float lo;
    bool matched;
  };
  std::unordered_map<uint64_t, RefLeaf> ref_leaves;
  std::vector<omu::Key> ref_order;  // for deterministic reporting of unmatched reference leaves
  ref.for_each_leaf(
      [&](const omu::Key& k, int d, float lo) {
        ref_leaves.emplace(pack(k), RefLeaf{d, lo, false});
        ref_order.push_back(k);
      },
      octant);

  CompareReport r;
  r.ref_nodes = ref.octant_stats(octant).nodes;
  r.dut_nodes = dut_nodes;
  r.ref_leaves = ref_leaves.size();
  r.dut_leaves = dut_leaves.size();
  auto note = [&](std::string m) {
    if (r.first_mismatches.size() < 10) r.first_mismatches.push_back(std::move(m));
  };
  for (const omu::Leaf& l : dut_leaves) {
    const double dv = l.lo / scale;
    auto it = ref_leaves.find(pack(l.key));
    if (it == ref_leaves.end()) {
      ++r.structure_mismatches;
      note(fmt::format("dut-only leaf key {} depth {} dut {} ({:.6f}), ref: none", to_string(l.key), l.depth, l.lo, dv));
      continue;
    }
    RefLeaf& rl = it->second;
    if (rl.matched) {
      ++r.structure_mismatches;
      note(fmt::format("duplicate dut leaf key {} depth {} dut {} ({:.6f})", to_string(l.key), l.depth, l.lo, dv));
      continue;
    }
    rl.matched = true;
    if (rl.depth != l.depth) {
      ++r.structure_mismatches;
      note(fmt::format("depth mismatch key {}: dut depth {} value {} ({:.6f}), ref depth {} value {:.6f}",
                       to_string(l.key), l.depth, l.lo, dv, rl.depth, rl.lo));
      continue;
    }
    ++r.leaves_compared;
    const bool dut_occ = l.lo >= occ_thres_fixed;
    const bool ref_occ = rl.lo >= thres;
    const bool exact = static_cast<float>(l.lo) / static_cast<float>(scale) == rl.lo;
    r.max_abs_logodds_diff = std::max(r.max_abs_logodds_diff, std::fabs(dv - double(rl.lo)));
    if (dut_occ != ref_occ) ++r.class_mismatches;
    if (!exact) ++r.exact_value_mismatches;
    if (dut_occ != ref_occ || !exact)
      note(fmt::format("{} key {} depth {}: dut {} ({:.6f}, {}), ref {:.6f} ({})",
                       dut_occ != ref_occ ? "class mismatch" : "value mismatch", to_string(l.key), l.depth, l.lo, dv,
                       dut_occ ? "occupied" : "free", rl.lo, ref_occ ? "occupied" : "free"));
  }
  for (const omu::Key& k : ref_order) {
    const RefLeaf& rl = ref_leaves.at(pack(k));
    if (rl.matched) continue;
    ++r.structure_mismatches;
    note(fmt::format("ref-only leaf key {} depth {} ref {:.6f}, dut: none", to_string(k), rl.depth, rl.lo));
  }
  return r;
}

}  // namespace omu::ref
