// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/scangen/scangen.h"

#include <fmt/format.h>
#include <octomap/AbstractOcTree.h>
#include <octomap/ScanGraph.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <unistd.h>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

namespace omu::scangen {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

uint64_t splitmix64(uint64_t& x) {
  uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Angles from lo to hi inclusive (n == 1: the middle).
double lin(double lo, double hi, int i, int n) { return n <= 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * i / (n - 1); }

// The map rasterised at its resolution over its bounding box: 0 unknown, 1 free, 2 occupied.
// Cell (ix, iy, iz) at ((iy * nx + ix) * nz + iz), so a column is contiguous.
struct Grid {
  int nx = 0, ny = 0, nz = 0;
  double res = 0;
  double x0 = 0, y0 = 0, z0 = 0;  // centre of cell (0, 0, 0)
  std::vector<uint8_t> v;
  size_t col(int ix, int iy) const { return static_cast<size_t>(iy) * nx + ix; }
  uint8_t at(size_t c, int iz) const { return v[c * nz + iz]; }
};

Grid rasterise(const octomap::OcTree& map) {
  Grid g;
  g.res = map.getResolution();
  double mnx, mny, mnz, mxx, mxy, mxz;
  map.getMetricMin(mnx, mny, mnz);
  map.getMetricMax(mxx, mxy, mxz);
  const octomap::OcTreeKey kmin = map.coordToKey(mnx + g.res / 2, mny + g.res / 2, mnz + g.res / 2);
  const octomap::OcTreeKey kmax = map.coordToKey(mxx - g.res / 2, mxy - g.res / 2, mxz - g.res / 2);
  g.nx = kmax[0] - kmin[0] + 1;
  g.ny = kmax[1] - kmin[1] + 1;
  g.nz = kmax[2] - kmin[2] + 1;
  if (g.nx <= 0 || g.ny <= 0 || g.nz <= 0) throw std::runtime_error("map is empty");
  g.x0 = map.keyToCoord(kmin[0]);
  g.y0 = map.keyToCoord(kmin[1]);
  g.z0 = map.keyToCoord(kmin[2]);
  g.v.assign(static_cast<size_t>(g.nx) * g.ny * g.nz, 0);
  for (auto it = map.begin_leafs(), end = map.end_leafs(); it != end; ++it) {
    const double size = it.getSize();
    const int cells = std::max(1, static_cast<int>(std::lround(size / g.res)));
    const octomap::point3d c = it.getCoordinate();
    const double off = (size - g.res) / 2;
    const octomap::OcTreeKey k0 = map.coordToKey(c.x() - off, c.y() - off, c.z() - off);
    const uint8_t val = map.isNodeOccupied(*it) ? 2 : 1;
    const int bx = k0[0] - kmin[0], by = k0[1] - kmin[1], bz = k0[2] - kmin[2];
    for (int dy = std::max(0, -by); dy < cells && by + dy < g.ny; ++dy)
      for (int dx = std::max(0, -bx); dx < cells && bx + dx < g.nx; ++dx) {
        const size_t base = g.col(bx + dx, by + dy) * g.nz;
        for (int dz = std::max(0, -bz); dz < cells && bz + dz < g.nz; ++dz) g.v[base + bz + dz] = val;
      }
  }
  return g;
}

}  // namespace

const char* to_string(SensorKind k) {
  switch (k) {
    case SensorKind::kTilting: return "tilting";
    case SensorKind::kSpherical: return "spherical";
    case SensorKind::kPushbroom: return "pushbroom";
  }
  return "?";
}

std::optional<SensorKind> parse_sensor(const std::string& s) {
  if (s == "tilting") return SensorKind::kTilting;
  if (s == "spherical") return SensorKind::kSpherical;
  if (s == "pushbroom") return SensorKind::kPushbroom;
  return std::nullopt;
}

std::vector<octomap::point3d> beam_directions(const Sensor& s, int scan_index) {
  std::vector<octomap::point3d> d;
  if (s.v_beams <= 0 || (s.kind != SensorKind::kPushbroom && s.h_beams <= 0))
    throw std::invalid_argument("beam counts must be positive");
  switch (s.kind) {
    case SensorKind::kTilting:
      d.reserve(static_cast<size_t>(s.h_beams) * s.v_beams);
      for (int k = 0; k < s.v_beams; ++k) {
        const double t = lin(s.v_min_deg, s.v_max_deg, k, s.v_beams) * kDeg;
        for (int j = 0; j < s.h_beams; ++j) {
          const double a = lin(-s.h_fov_deg / 2, s.h_fov_deg / 2, j, s.h_beams) * kDeg;
          // fan (cos a, sin a, 0) pitched by t about y (nose up for t > 0)
          d.emplace_back(static_cast<float>(std::cos(a) * std::cos(t)), static_cast<float>(std::sin(a)),
                         static_cast<float>(std::cos(a) * std::sin(t)));
        }
      }
      break;
    case SensorKind::kSpherical: {
      d.reserve(static_cast<size_t>(s.h_beams) * s.v_beams);
      const bool full = s.h_fov_deg >= 360.0;
      for (int j = 0; j < s.h_beams; ++j) {
        const double az = (full ? -180.0 + 360.0 * j / s.h_beams : lin(-s.h_fov_deg / 2, s.h_fov_deg / 2, j, s.h_beams)) * kDeg;
        for (int k = 0; k < s.v_beams; ++k) {
          const double el = lin(s.v_min_deg, s.v_max_deg, k, s.v_beams) * kDeg;
          d.emplace_back(static_cast<float>(std::cos(el) * std::cos(az)), static_cast<float>(std::cos(el) * std::sin(az)),
                         static_cast<float>(std::sin(el)));
        }
      }
      break;
    }
    case SensorKind::kPushbroom: {
      d.reserve(static_cast<size_t>(s.v_beams));
      const double side = (scan_index % 2 == 0) ? 1.0 : -1.0;
      for (int k = 0; k < s.v_beams; ++k) {
        const double b = lin(s.v_min_deg, s.v_max_deg, k, s.v_beams) * kDeg;
        d.emplace_back(0.0f, static_cast<float>(side * std::cos(b)), static_cast<float>(std::sin(b)));
      }
      break;
    }
  }
  for (auto& v : d) v.normalize();
  return d;
}

octomap::pose6d Pose::pose6d() const {
  return octomap::pose6d(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 0.0, 0.0, yaw);
}

// ---------------------------------------------------------------------------------------------
// Trajectory
// ---------------------------------------------------------------------------------------------
namespace {

// 1. Fine columns (map resolution): 0 unseen (nothing known, or the sensor voxel unknown),
//    1 blocked (something occupied where the body or the sensor would be), 2 traversable;
//    ground = the column's lowest known voxel (-1: none).
struct FineColumns {
  std::vector<uint8_t> state;
  std::vector<int> ground;
};

FineColumns classify_columns(const Grid& g, const TrajectoryOptions& o) {
  const double res = g.res;
  const size_t nfine = static_cast<size_t>(g.nx) * g.ny;
  FineColumns f{std::vector<uint8_t>(nfine, 0), std::vector<int>(nfine, -1)};
  std::vector<uint8_t>& fstate = f.state;
  std::vector<int>& fground = f.ground;
  for (size_t c = 0; c < nfine; ++c) {
    // The ground: the lowest known voxel of the column (free or occupied). The published maps
    // do not always have an occupied floor (FR-079's floor is mostly free voxels, seen at a
    // grazing angle), but nothing below the ground is ever known.
    int gz = -1;
    for (int iz = 0; iz < g.nz; ++iz)
      if (g.at(c, iz) != 0) {
        gz = iz;
        break;
      }
    if (gz < 0) continue;  // nothing known: a hole
    fground[c] = gz;
    fstate[c] = 1;
    const double top = g.z0 + gz * res + res / 2;  // top face of the ground voxel
    const int iz_s = static_cast<int>(std::floor((top + o.sensor_height - (g.z0 - res / 2)) / res));
    if (iz_s >= g.nz || g.at(c, iz_s) == 2) continue;  // blocked
    if (g.at(c, iz_s) == 0) {  // sensor voxel never seen (e.g. where the real robot was): a hole
      fstate[c] = 0;
      continue;
    }
    const int b0 = gz + 1 + static_cast<int>(std::floor(o.body_min / res));
    const int b1 = std::min(g.nz - 1, static_cast<int>(std::floor((top + o.sensor_height + o.body_top - (g.z0 - res / 2)) / res)));
    bool blocked = false;
    for (int iz = b0; iz <= b1 && !blocked; ++iz) blocked = g.at(c, iz) == 2;
    if (!blocked) fstate[c] = 2;
  }
  return f;
}

// The planning grid: cells of k x k fine columns. trav: 0 not traversable, 1 traversable,
// 2 filled by the closing; seen: something known in the cell; ground: m, top of the ground.
struct PlanGrid {
  int k = 1;
  double cres = 0;  // m: cell size
  int nx = 0, ny = 0;
  double cx0 = 0, cy0 = 0;  // centre of cell (0, 0)
  std::vector<uint8_t> trav, seen;
  std::vector<double> ground;
  size_t ncol() const { return static_cast<size_t>(nx) * ny; }
  size_t col(int ix, int iy) const { return static_cast<size_t>(iy) * nx + ix; }
};

// 2. Planning cells of k x k columns (k * res >= plan_cell): traversable if some column is and
//    fewer than block_min are blocked (k > 1: at least 2, so that one stray voxel does not cut
//    a corridor; a wall crosses k columns); ground = the median ground of its traversable
//    columns.
PlanGrid plan_cells(const Grid& g, const FineColumns& f, const TrajectoryOptions& o) {
  const double res = g.res;
  PlanGrid p;
  const int k = p.k = std::max(1, static_cast<int>(std::ceil(o.plan_cell / res - 1e-9)));
  p.cres = k * res;
  p.nx = (g.nx + k - 1) / k;
  p.ny = (g.ny + k - 1) / k;
  p.cx0 = g.x0 + (k - 1) * res / 2;
  p.cy0 = g.y0 + (k - 1) * res / 2;
  const size_t ncol = p.ncol();
  p.trav.assign(ncol, 0);
  p.seen.assign(ncol, 0);
  p.ground.assign(ncol, 0.0);
  const int block_min = k == 1 ? 1 : std::max(2, k * k / 8);  // one stray voxel does not block a cell
  for (int cy = 0; cy < p.ny; ++cy)
    for (int cx = 0; cx < p.nx; ++cx) {
      std::vector<int> gs;
      int n_blocked = 0;
      for (int dy = 0; dy < k && cy * k + dy < g.ny; ++dy)
        for (int dx = 0; dx < k && cx * k + dx < g.nx; ++dx) {
          const size_t fc = g.col(cx * k + dx, cy * k + dy);
          n_blocked += f.state[fc] == 1;
          if (f.state[fc] == 2) gs.push_back(f.ground[fc]);
        }
      const size_t c = p.col(cx, cy);
      const bool blocked = n_blocked >= block_min;
      p.seen[c] = n_blocked > 0 || !gs.empty();
      if (blocked || gs.empty()) continue;
      std::nth_element(gs.begin(), gs.begin() + gs.size() / 2, gs.end());
      p.ground[c] = g.z0 + gs[gs.size() / 2] * res + res / 2;
      p.trav[c] = 1;
    }
  return p;
}

// Chamfer distance (1, sqrt 2) in cells over the planning grid, in place: 0 = source, 1e30 =
// elsewhere; outside the grid counts as `outside`.
void chamfer(const PlanGrid& p, std::vector<double>& d, double outside) {
  const int nx = p.nx, ny = p.ny;
  const double r2c = std::sqrt(2.0);
  auto get = [&](int ix, int iy) { return (ix < 0 || iy < 0 || ix >= nx || iy >= ny) ? outside : d[p.col(ix, iy)]; };
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      double& v = d[p.col(ix, iy)];
      v = std::min({v, get(ix - 1, iy) + 1, get(ix, iy - 1) + 1, get(ix - 1, iy - 1) + r2c, get(ix + 1, iy - 1) + r2c});
    }
  for (int iy = ny - 1; iy >= 0; --iy)
    for (int ix = nx - 1; ix >= 0; --ix) {
      double& v = d[p.col(ix, iy)];
      v = std::min({v, get(ix + 1, iy) + 1, get(ix, iy + 1) + 1, get(ix + 1, iy + 1) + r2c, get(ix - 1, iy + 1) + r2c});
    }
}

// Closing (dilate, then erode, by close_radius) of the traversable set over the cells where
// nothing is known: fills the unseen strips under the robot's own path and floor holes up to
// 2 * close_radius wide; a blocked cell is never filled. A filled cell takes the mean ground of
// the traversable cells within close_radius.
void close_gaps(PlanGrid& p, const TrajectoryOptions& o) {
  const double rc = o.close_radius / p.cres;  // cells
  if (!(rc > 0)) return;
  const int nx = p.nx, ny = p.ny;
  const size_t ncol = p.ncol();
  std::vector<uint8_t>& trav = p.trav;
  std::vector<double>& ground = p.ground;
  std::vector<double> d1(ncol);
  for (size_t c = 0; c < ncol; ++c) d1[c] = trav[c] ? 0.0 : 1e30;
  chamfer(p, d1, 1e30);
  std::vector<uint8_t> dil(ncol, 0);
  for (size_t c = 0; c < ncol; ++c) dil[c] = trav[c] || (!p.seen[c] && d1[c] <= rc + 1e-9);
  std::vector<double> d2(ncol);
  for (size_t c = 0; c < ncol; ++c) d2[c] = dil[c] ? 1e30 : 0.0;
  chamfer(p, d2, 1e30);
  // integral images of the traversable grounds for the filled cells' mean ground
  std::vector<double> sg((nx + 1) * static_cast<size_t>(ny + 1), 0.0), sn(sg.size(), 0.0);
  auto I = [&](int ix, int iy) { return static_cast<size_t>(iy) * (nx + 1) + ix; };
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const size_t c = p.col(ix, iy);
      sg[I(ix + 1, iy + 1)] = sg[I(ix, iy + 1)] + sg[I(ix + 1, iy)] - sg[I(ix, iy)] + (trav[c] ? ground[c] : 0.0);
      sn[I(ix + 1, iy + 1)] = sn[I(ix, iy + 1)] + sn[I(ix + 1, iy)] - sn[I(ix, iy)] + (trav[c] ? 1.0 : 0.0);
    }
  const int ri = static_cast<int>(std::ceil(rc));
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const size_t c = p.col(ix, iy);
      if (trav[c] || !dil[c] || d2[c] <= rc + 1e-9) continue;
      const int x0 = std::max(0, ix - ri), x1 = std::min(nx, ix + ri + 1), y0 = std::max(0, iy - ri), y1 = std::min(ny, iy + ri + 1);
      const double n = sn[I(x1, y1)] - sn[I(x0, y1)] - sn[I(x1, y0)] + sn[I(x0, y0)];
      if (n <= 0) continue;
      ground[c] = (sg[I(x1, y1)] - sg[I(x0, y1)] - sg[I(x1, y0)] + sg[I(x0, y0)]) / n;
      trav[c] = 2;  // filled
    }
}

// Debugging aid (env OMU_SCANGEN_PGM=FILE): the traversability map as a PGM image.
void write_pgm(const PlanGrid& p, const char* path) {
  std::ofstream f(path, std::ios::binary);
  f << "P5\n" << p.nx << " " << p.ny << "\n255\n";
  for (int iy = p.ny - 1; iy >= 0; --iy)
    for (int ix = 0; ix < p.nx; ++ix) {
      const size_t c = p.col(ix, iy);
      f.put(static_cast<char>(p.trav[c] == 1 ? 255 : p.trav[c] == 2 ? 200 : p.seen[c] ? 100 : 0));
    }
}

// 3. Clearance: chamfer distance (1, sqrt 2) to the nearest blocked cell (or the border); cells
//    never seen are not traversable but do not reduce the clearance (small unseen specks).
std::vector<double> clearance(const PlanGrid& p) {
  std::vector<double> dist(p.ncol());
  for (size_t c = 0; c < dist.size(); ++c) dist[c] = (p.trav[c] || !p.seen[c]) ? 1e30 : 0.0;  // to blocked cells only
  chamfer(p, dist, 0.0);  // the border counts as blocked
  return dist;
}

// The graph the path is searched in: usable cells (traversable with enough clearance), 8
// neighbours each, steps up to max_step.
struct CellGraph {
  const PlanGrid& p;
  const std::vector<double>& dist;
  const TrajectoryOptions& o;

  bool usable(size_t c) const { return p.trav[c] && dist[c] * p.cres >= o.clearance; }

  void neighbours(size_t c, const std::function<void(size_t, double)>& f) const {
    static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    const double r2 = std::sqrt(2.0);
    const int ix = static_cast<int>(c % p.nx), iy = static_cast<int>(c / p.nx);
    for (int j = 0; j < 8; ++j) {
      const int jx = ix + kDx[j], jy = iy + kDy[j];
      if (jx < 0 || jy < 0 || jx >= p.nx || jy >= p.ny) continue;
      const size_t n = p.col(jx, jy);
      if (!usable(n) || std::abs(p.ground[n] - p.ground[c]) > o.max_step + 1e-9) continue;
      f(n, j < 4 ? 1.0 : r2);
    }
  }
};

// 4. Largest component: its size (0: no usable cell) and one of its cells.
std::pair<size_t, size_t> largest_component(const CellGraph& gr) {
  const size_t ncol = gr.p.ncol();
  std::vector<int> comp(ncol, -1);
  size_t best_size = 0, best_seed = 0;
  int label = 0;
  for (size_t c = 0; c < ncol; ++c) {
    if (!gr.usable(c) || comp[c] >= 0) continue;
    std::vector<size_t> stack{c};
    comp[c] = label;
    size_t size = 0;
    while (!stack.empty()) {
      const size_t u = stack.back();
      stack.pop_back();
      ++size;
      gr.neighbours(u, [&](size_t n, double) {
        if (comp[n] < 0) {
          comp[n] = label;
          stack.push_back(n);
        }
      });
    }
    if (size > best_size) {
      best_size = size;
      best_seed = c;
    }
    ++label;
  }
  return {best_size, best_seed};
}

// 5. Double Dijkstra sweep from `seed`: the clearance-weighted "diameter" of its component, as
//    the cells from one end to the other.
std::vector<size_t> diameter_path(const CellGraph& gr, size_t seed) {
  const size_t ncol = gr.p.ncol();
  const double inf = 1e30;
  std::vector<double> cost(ncol);
  std::vector<size_t> parent(ncol);
  auto dijkstra = [&](size_t src) {
    std::fill(cost.begin(), cost.end(), inf);
    using Item = std::pair<double, size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    cost[src] = 0;
    parent[src] = src;
    q.emplace(0.0, src);
    size_t far = src;
    while (!q.empty()) {
      const auto [cu, u] = q.top();
      q.pop();
      if (cu > cost[u]) continue;
      if (cu > cost[far] || (cu == cost[far] && u < far)) far = u;
      gr.neighbours(u, [&, cu = cu, u = u](size_t n, double len) {
        const double cn = cu + len * (1.0 + gr.o.center_weight / (gr.dist[n] * gr.p.cres));
        if (cn < cost[n]) {
          cost[n] = cn;
          parent[n] = u;
          q.emplace(cn, n);
        }
      });
    }
    return far;
  };
  const size_t a = dijkstra(seed);
  const size_t b = dijkstra(a);
  std::vector<size_t> cells;
  for (size_t u = b;; u = parent[u]) {
    cells.push_back(u);
    if (u == a) break;
  }
  return cells;
}

// 6. Polyline of sensor positions, smoothed over +-0.5 m (a moving average of the cell centres;
//    a smoothed point that is not free in the map falls back to its cell centre), with the
//    arc length s at each point.
struct Polyline {
  std::vector<octomap::point3d> pts;
  std::vector<double> s{0.0};
};

Polyline smooth_path(const octomap::OcTree& map, const PlanGrid& p, const std::vector<size_t>& cells,
                     const TrajectoryOptions& o) {
  std::vector<octomap::point3d> raw;
  for (size_t c : cells) {
    const int ix = static_cast<int>(c % p.nx), iy = static_cast<int>(c / p.nx);
    raw.emplace_back(static_cast<float>(p.cx0 + ix * p.cres), static_cast<float>(p.cy0 + iy * p.cres),
                     static_cast<float>(p.ground[c] + o.sensor_height));
  }
  const int w = std::max(0, static_cast<int>(std::lround(0.5 / p.cres)));
  Polyline line;
  std::vector<octomap::point3d>& pts = line.pts;
  std::vector<double>& s = line.s;
  for (size_t i = 0; i < raw.size(); ++i) {
    octomap::point3d m(0, 0, 0);
    int n = 0;
    for (int j = -w; j <= w; ++j) {
      const long q = static_cast<long>(i) + j;
      if (q < 0 || q >= static_cast<long>(raw.size())) continue;
      m += raw[static_cast<size_t>(q)];
      ++n;
    }
    m /= static_cast<float>(n);
    const octomap::OcTreeNode* nd = map.search(m);
    pts.push_back(nd && !map.isNodeOccupied(nd) ? m : raw[i]);
    if (pts.size() > 1) {
      const auto& a = pts[pts.size() - 2];
      const auto& b = pts.back();
      s.push_back(s.back() + std::hypot(b.x() - a.x(), b.y() - a.y()));
    }
  }
  return line;
}

// 7. The poses along the polyline: evenly over one pass, or one every `spacing` m back and
//    forth; heading = the path direction over +-1 m.
std::vector<Pose> place_poses(const octomap::OcTree& map, const Polyline& line, const TrajectoryOptions& o) {
  const std::vector<octomap::point3d>& pts = line.pts;
  const std::vector<double>& s = line.s;
  const double L = s.back();
  auto at = [&](double u) {
    u = std::clamp(u, 0.0, L);
    const size_t i = std::min(pts.size() - 2, static_cast<size_t>(std::upper_bound(s.begin(), s.end(), u) - s.begin()) - 1);
    const double f = s[i + 1] > s[i] ? (u - s[i]) / (s[i + 1] - s[i]) : 0.0;
    return pts[i] + (pts[i + 1] - pts[i]) * static_cast<float>(f);
  };
  std::vector<Pose> poses;
  poses.reserve(static_cast<size_t>(o.scans));
  const double look = 1.0;
  for (int i = 0; i < o.scans; ++i) {
    double u;
    bool back = false;
    if (o.spacing > 0) {
      const double m = std::fmod(0.5 * std::min(1.0, L) + i * o.spacing, 2 * L);
      back = m > L;
      u = back ? 2 * L - m : m;
    } else {
      u = L * (i + 0.5) / o.scans;
    }
    octomap::point3d p = at(u);
    const octomap::point3d ahead = at(u + look) - at(u - look);
    double yaw = std::atan2(ahead.y(), ahead.x());
    if (back) yaw += yaw > 0 ? -kPi : kPi;
    const octomap::OcTreeNode* n = map.search(p);
    if (n && map.isNodeOccupied(n)) {  // between two cells: use the nearest path cell
      size_t k = std::min(pts.size() - 1, static_cast<size_t>(std::lower_bound(s.begin(), s.end(), u) - s.begin()));
      p = pts[k];
    }
    poses.push_back(Pose{p.x(), p.y(), p.z(), yaw});
  }
  return poses;
}

}  // namespace

std::vector<Pose> plan_trajectory(const octomap::OcTree& map, const TrajectoryOptions& o, PathInfo* info) {
  if (o.scans <= 0) throw std::invalid_argument("scans must be positive");
  const Grid g = rasterise(map);
  const FineColumns fine = classify_columns(g, o);
  PlanGrid p = plan_cells(g, fine, o);
  close_gaps(p, o);
  size_t n_trav = 0;
  for (size_t c = 0; c < p.ncol(); ++c) n_trav += p.trav[c] != 0;
  if (const char* pgm = std::getenv("OMU_SCANGEN_PGM")) write_pgm(p, pgm);
  const std::vector<double> dist = clearance(p);
  const CellGraph gr{p, dist, o};
  const auto [best_size, best_seed] = largest_component(gr);
  if (best_size < 2)
    throw std::runtime_error(fmt::format("no free space with {} m clearance for a {} m sensor", o.clearance, o.sensor_height));
  const std::vector<size_t> cells = diameter_path(gr, best_seed);
  const Polyline line = smooth_path(map, p, cells, o);
  if (line.s.back() <= 0) throw std::runtime_error("the free-space path has zero length");
  std::vector<Pose> poses = place_poses(map, line, o);
  if (info) {
    info->columns = p.ncol();
    info->traversable = n_trav;
    info->component = best_size;
    info->path_cells = cells.size();
    info->path_length = line.s.back();
    std::vector<double> cl;
    for (size_t c : cells) cl.push_back(dist[c] * p.cres);
    std::sort(cl.begin(), cl.end());
    info->min_clearance = cl.front();
    info->median_clearance = cl[cl.size() / 2];
    info->start = line.pts.front();
    info->end = line.pts.back();
  }
  return poses;
}

// ---------------------------------------------------------------------------------------------
// Scans
// ---------------------------------------------------------------------------------------------
uint64_t scan_seed(uint64_t seed, int scan_index) {
  uint64_t x = seed * 0xD1B54A32D192ED03ull + static_cast<uint64_t>(scan_index);
  return splitmix64(x);
}

double gaussian(uint64_t& state) {
  const double u1 = (static_cast<double>(splitmix64(state) >> 11) + 1.0) * (1.0 / 9007199254740992.0);  // (0, 1]
  const double u2 = static_cast<double>(splitmix64(state) >> 11) * (1.0 / 9007199254740992.0);          // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

octomap::Pointcloud cast_scan(const octomap::OcTree& map, const Pose& pose, const std::vector<octomap::point3d>& dirs,
                              const Sensor& s, uint64_t seed, int scan_index, ScanStats* stats) {
  const octomap::pose6d P = pose.pose6d();
  const octomap::point3d o = P.trans();
  uint64_t rng = scan_seed(seed, scan_index);
  octomap::Pointcloud cloud;
  cloud.reserve(dirs.size());
  ScanStats st;
  st.beams = dirs.size();
  for (const auto& d : dirs) {
    const double noise = s.noise_sigma > 0 ? s.noise_sigma * gaussian(rng) : 0.0;  // drawn for every beam
    const octomap::point3d dw = P.rot().rotate(d);
    octomap::point3d end;
    if (!map.castRay(o, dw, end, /*ignoreUnknownCells=*/true, s.max_range)) continue;
    octomap::point3d hit;
    double r = map.getRayIntersection(o, dw, end, hit, 0.0) ? (hit - o).norm() : (end - o).norm();
    r += 1e-3 + noise;
    if (!(r > 0)) continue;
    cloud.push_back(d * static_cast<float>(r));
    ++st.returns;
    st.range_sum += r;
  }
  if (stats) *stats = st;
  return cloud;
}

// ---------------------------------------------------------------------------------------------
// Presets (the shape of the OMU paper's Table II; docs/performance.md, "Workloads")
// ---------------------------------------------------------------------------------------------
std::vector<std::string> preset_names() { return {"fr079", "campus", "newcollege"}; }

std::optional<Preset> preset(const std::string& name) {
  Preset p;
  p.name = name;
  if (name == "fr079") {
    p.map_file = "octomap_dataset_maps/fr_079.bt";
    p.description = "FR-079 corridor: 66 scans of a tilting 2D laser (361 beams over 180 deg x 247 tilts from -45 to +45 deg) "
                    "walking the corridor";
    p.sensor = Sensor{SensorKind::kTilting, 361, 180.0, 247, -45.0, 45.0, 30.0, 0.01};
    p.traj.scans = 66;
    p.traj.sensor_height = 0.8;
    p.traj.clearance = 0.4;
    p.seed = 79;
  } else if (name == "campus") {
    p.map_file = "octomap_dataset_maps/fr_campus.bt";
    p.description = "Freiburg campus: 81 scans of a 360 deg rotating laser (1440 azimuths x 230 elevations from -40 to +30 deg) "
                    "on a walk across the campus";
    p.sensor = Sensor{SensorKind::kSpherical, 1440, 360.0, 230, -40.0, 30.0, 50.0, 0.02};
    p.traj.scans = 81;
    p.traj.sensor_height = 1.0;
    p.traj.clearance = 1.0;
    p.seed = 81;
  } else if (name == "newcollege") {
    p.map_file = "octomap_dataset_maps/new_college.bt";
    p.description = "New College: 92361 vertical push-broom line scans (251 beams from -90 to +90 deg, alternately left "
                    "and right), one every 2.5 cm back and forth along a path through the college";
    p.sensor = Sensor{SensorKind::kPushbroom, 1, 0.0, 251, -90.0, 90.0, 30.0, 0.02};
    p.traj.scans = 92361;
    p.traj.sensor_height = 0.8;
    p.traj.clearance = 1.0;
    p.traj.spacing = 0.025;
    p.traj.close_radius = 1.0;  // the unseen strip under the real robot's path is ~1.2 m wide
    p.seed = 92361;
  } else {
    return std::nullopt;
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// Files
// ---------------------------------------------------------------------------------------------
std::unique_ptr<octomap::OcTree> load_map(const std::string& path) {
  {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error(fmt::format("{}: cannot open ({})", path, std::strerror(errno)));
  }
  QuietStderr q;  // "Reading binary octree type OcTree"
  if (ends_with(path, ".bt")) {
    auto t = std::make_unique<octomap::OcTree>(0.1);
    if (!t->readBinary(path)) throw std::runtime_error(fmt::format("{}: not a readable OctoMap .bt file", path));
    return t;
  }
  std::unique_ptr<octomap::AbstractOcTree> a(octomap::AbstractOcTree::read(path));
  auto* t = dynamic_cast<octomap::OcTree*>(a.get());
  if (!t) throw std::runtime_error(fmt::format("{}: not an OctoMap OcTree (.ot) file", path));
  a.release();
  return std::unique_ptr<octomap::OcTree>(t);
}

QuietStderr::QuietStderr() {
  std::fflush(stderr);
  saved_ = ::dup(STDERR_FILENO);
  const int null = ::open("/dev/null", O_WRONLY);
  if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
  if (null >= 0) ::close(null);
  old_ = std::cerr.rdbuf(nullptr);
}

QuietStderr::~QuietStderr() {
  std::cerr.rdbuf(old_);
  std::cerr.clear();
  std::fflush(stderr);
  if (saved_ >= 0) {
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
  }
}

namespace {
void write_nodes(const std::string& path, octomap::ScanGraph& g) {
  bool ok;
  {
    QuietStderr q;  // ScanGraph prints a line per node
    ok = g.writeBinary(path);
  }
  if (!ok) throw std::runtime_error(fmt::format("{}: cannot write", path));
}
}  // namespace

void write_graph(const std::string& path, std::vector<octomap::Pointcloud>& scans, const std::vector<Pose>& poses) {
  if (scans.size() != poses.size()) throw std::invalid_argument("scans and poses differ in number");
  octomap::ScanGraph g;
  octomap::ScanNode* prev = nullptr;
  for (size_t i = 0; i < scans.size(); ++i) {
    auto* pc = new octomap::Pointcloud(scans[i]);
    scans[i].clear();
    octomap::ScanNode* n = g.addNode(pc, poses[i].pose6d());
    if (prev) g.addEdge(prev, n, prev->pose.inv() * n->pose);
    prev = n;
  }
  write_nodes(path, g);
}

size_t subset_graph(const std::string& in, const std::string& out, size_t first, size_t last, size_t every) {
  if (every == 0) throw std::invalid_argument("every must be positive");
  octomap::ScanGraph src;
  {
    std::ifstream f(in, std::ios::binary);
    if (!f) throw std::runtime_error(fmt::format("{}: cannot open ({})", in, std::strerror(errno)));
  }
  bool ok;
  {
    QuietStderr q;
    ok = src.readBinary(in);
  }
  if (!ok) throw std::runtime_error(fmt::format("{}: not a readable .graph", in));
  if (first >= last || last > src.size())
    throw std::runtime_error(fmt::format("{}: scans {}:{} outside the {} nodes of the file", in, first, last, src.size()));
  octomap::ScanGraph dst;
  octomap::ScanNode* prev = nullptr;
  size_t kept = 0;
  size_t i = 0;
  for (auto it = src.begin(); it != src.end(); ++it, ++i) {
    if (i < first || i >= last) continue;
    const octomap::Pointcloud& sc = *(*it)->scan;
    auto* pc = new octomap::Pointcloud();
    for (size_t j = 0; j < sc.size(); j += every) pc->push_back(sc[j]);
    kept += pc->size();
    octomap::ScanNode* n = dst.addNode(pc, (*it)->pose);
    if (prev) dst.addEdge(prev, n, prev->pose.inv() * n->pose);
    prev = n;
  }
  write_nodes(out, dst);
  return kept;
}

}  // namespace omu::scangen
