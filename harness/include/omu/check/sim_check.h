// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// What checks the accelerator while it runs, independent of how it is reached (verilated top,
// real board: anything behind an omu::Driver) and of GoogleTest:
//   omu::Mirror        the bit-exact AccelModel and OctoMap (an octomap::OcTree with the
//                      quantised parameters, fed the keys the model produced, except updates
//                      the model refused for lack of rows) applying the same commands as the
//                      hardware, in the same order;
//   check_counters()   the hardware's counters against the model's;
//   check_memory()     every node word through the readback window against the model;
//   check_map()        the map against OctoMap: the front door (every OctoMap leaf queried
//                      through QUERY_*) and the back door (the whole tree read back with
//                      Driver::walk_map, leaf by leaf, node counts);
//   check_insert_ray() the map against OctoMap's own insertRay, point by point (when the Mirror
//                      was asked to keep that tree too): every difference must come from a
//                      near-tie ray, counted and listed;
//   compare_classes()  an informational comparison of two OcTrees' occupancy classes (e.g. the
//                      accelerator's map against OctoMap run with its own ray casting).
// Every check returns a report with counts and the first mismatches as text (key,
// accelerator value, OctoMap value); nothing here fails a test by itself.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include "omu/check/ray_compare.h"
#include "omu/model/accel_model.h"
#include "omu/driver/driver.h"
#include "omu/ref/octomap_ref.h"

namespace omu {

// The end-to-end comparison with OctoMap's own ray casting (Mirror::keep_insert_ray_tree,
// check_insert_ray). The differing-ray cap is the bound of docs/ray_caster.md for real scans.
struct InsertRayOptions {
  double max_differing_ray_rate = 0.003;  // differing rays / rays compared
  size_t max_listed = 1000;               // rays listed in InsertRayCheck::rays
};

// One ray whose free keys differ from OctoMap's (a near-tie, or unexplained).
struct DifferingRay {
  uint64_t point = 0;             // index among the points pushed since the tree started (0-based)
  float origin[3] = {0, 0, 0};
  float p[3] = {0, 0, 0};
  raycmp::RayOutcome outcome = raycmp::RayOutcome::kDiffers;
  raycmp::Diff diff;              // outcome kDiffers: the classification (kind, gap, tol, keys)
  double length = 0;              // voxels
};

// The per-ray part, accumulated by the Mirror as points go through it.
struct InsertRayRays {
  uint64_t points = 0;          // points given to both
  uint64_t compared = 0;        // cast by both and compared
  uint64_t rejected = 0;        // rejected by both (NaN/Inf, outside the key range)
  uint64_t too_long = 0;        // beyond OctoMap's KeyRay buffer: not given to insertRay
  uint64_t identical = 0;
  uint64_t differing = 0;       // free keys differ (order + guard + unexplained_keys)
  uint64_t order_ties = 0, guard_ties = 0, exact_ties = 0;
  uint64_t unexplained = 0;     // an unexplained key difference, or a reject/truncation/end/hit mismatch
  std::vector<DifferingRay> listed;  // the first InsertRayOptions::max_listed differing rays
};

class Mirror {
 public:
  explicit Mirror(unsigned rows, const MapConfig& cfg = {});

  // Configuration in force for the following commands (log-odds parameters, resolution,
  // max range); OctoMap's tree is rebuilt empty with the new parameters.
  void configure(const MapConfig& cfg);
  void set_origin(float x, float y, float z);
  // A point through the model's ray caster; its voxel updates go to the model and OctoMap.
  // Updates the model refuses (memory full) are not given to OctoMap, which has no memory
  // limit: refused_updates() counts them.
  RayResult point(float x, float y, float z);
  void voxel(const Key& k, bool hit);
  void clear_map();

  AccelModel& model() { return model_; }
  const AccelModel& model() const { return model_; }
  ref::Reference& ref() { return *ref_; }
  const ref::Reference& ref() const { return *ref_; }
  const MapConfig& config() const { return cfg_; }
  const RayConfig& ray_config() const { return ray_; }
  uint64_t points_pushed() const { return pushed_; }
  uint64_t refused_updates() const { return refused_; }

  // Also keep a third map: an OcTree with the quantised parameters built by OctoMap's own
  // insertRay(origin, point, max range) per point (its ray casting, not the model's), and
  // compare each point's ray with the model's as it goes (see check_insert_ray). Costs a
  // second ray cast and tree per point. Starts empty; configure() and clear_map() empty it.
  void keep_insert_ray_tree(const InsertRayOptions& opt = {});
  bool has_insert_ray_tree() const { return own_ != nullptr; }
  const ref::Reference* insert_ray_tree() const { return own_.get(); }
  const InsertRayRays& insert_ray_rays() const { return own_rays_; }
  const InsertRayOptions& insert_ray_options() const { return own_opt_; }
  // Keys updated by one of the two casts of a ray but not by the other, since the tree started.
  const std::unordered_set<uint64_t>& insert_ray_diff_keys() const { return own_diff_keys_; }
  uint64_t refused_since_insert_ray_tree() const { return own_refused_; }

 private:
  void insert_ray_point(float x, float y, float z);
  AccelModel model_;
  std::unique_ptr<ref::Reference> ref_;
  MapConfig cfg_;
  RayConfig ray_;
  uint64_t pushed_ = 0;
  uint64_t refused_ = 0;
  // keep_insert_ray_tree
  std::unique_ptr<ref::Reference> own_;
  InsertRayOptions own_opt_;
  InsertRayRays own_rays_;
  std::unordered_set<uint64_t> own_diff_keys_;
  uint64_t own_refused_ = 0;
  octomap::KeyRay own_keyray_;
  raycmp::RefRay own_ray_;
  std::vector<Key> own_free_;
};

// Up to kMaxNotes mismatch descriptions are kept per report.
constexpr size_t kMaxNotes = 10;

struct CounterCheck {
  uint64_t compared = 0;    // counter values compared
  uint64_t mismatches = 0;  // of those, different
  std::vector<std::string> notes;  // "PE 3 prunes: hw 12, model 11"
  bool ok() const { return mismatches == 0; }
};
// c: the hardware's counters (Driver::counters(), read while idle). points_accepted is
// compared with the points pushed (POINTS_ACCEPTED counts every POINT_Z write).
CounterCheck check_counters(const HwCounters& c, const Mirror& m);

struct MemoryCheck {
  uint64_t words = 0, mismatches = 0;
  std::vector<std::string> notes;
  bool ok() const { return mismatches == 0; }
};
// Every word below each PE's high-water mark (slow for big maps). Waits for idle.
MemoryCheck check_memory(Driver& drv, const AccelModel& model);

struct MapCheckOptions {
  bool front_door = true;   // query every OctoMap leaf through QUERY_*
  bool back_door = true;    // read the whole tree back (Driver::walk_map)
  uint64_t max_queries = ~uint64_t(0);
};

struct MapCheck {
  // front door
  uint64_t queried = 0;             // OctoMap leaves queried through QUERY_* (= voxels compared)
  uint64_t query_mismatches = 0;    // status, depth or log-odds differ
  // back door
  bool walked = false;
  uint64_t hw_nodes = 0, hw_leaves = 0;    // walk_map (OctoMap's size(), getNumLeafNodes())
  uint64_t ref_nodes = 0, ref_leaves = 0;  // OctoMap's tree
  uint64_t leaves_compared = 0;            // leaves present in both, same key and depth
  uint64_t structure_mismatches = 0;       // leaf in one tree only, or at another depth
  uint64_t value_mismatches = 0;           // compared leaves whose log-odds differ
  uint64_t class_mismatches = 0;           // of those, occupied/free differs
  uint64_t count_mismatches = 0;           // nodes or leaves totals differ (0..2)
  std::vector<std::string> notes;          // the first mismatches, "where key: accelerator .., OctoMap .."
  std::vector<Leaf> hw_leaves_list;        // the leaves read back (back door), walk order

  uint64_t mismatches() const {
    return query_mismatches + structure_mismatches + value_mismatches + count_mismatches;
  }
  bool ok() const { return mismatches() == 0; }
  std::string summary() const;
};
// Waits for idle. OctoMap is m.ref(); the accelerator is reached through drv.
MapCheck check_map(Driver& drv, const Mirror& m, const MapCheckOptions& opt = {});

// The accelerator's map (its leaves, read back) against Mirror::insert_ray_tree(): leaf regions
// (key prefix and depth) where the two differ in value, depth or presence. A difference is
// explained when its region holds a key one cast updated and the other did not
// (Mirror::insert_ray_diff_keys: only those keys saw different updates; every other voxel had
// the same updates in the same order, so the same value, and pruning follows from the values).
struct InsertRayCheck {
  bool done = false;            // false: the Mirror keeps no insertRay tree, or refused updates
  std::string not_done_reason;
  InsertRayRays rays;
  double max_rate = 0;          // InsertRayOptions::max_differing_ray_rate
  uint64_t differing_keys = 0;  // keys updated by one cast only
  uint64_t hw_nodes = 0, hw_leaves = 0, ref_nodes = 0, ref_leaves = 0;
  uint64_t leaves_compared = 0;           // hardware and OctoMap leaves looked up in the other map
  uint64_t differences = 0;               // differing regions
  uint64_t explained_differences = 0;     // of those, holding a key of a differing ray
  uint64_t unexplained_differences = 0;
  std::vector<std::string> notes;         // the first unexplained differences and rays

  double differing_rate() const { return rays.compared ? double(rays.differing) / double(rays.compared) : 0.0; }
  bool over_cap() const { return differing_rate() > max_rate; }
  bool ok() const { return done && rays.unexplained == 0 && unexplained_differences == 0 && !over_cap(); }
  std::string summary() const;
};
std::string to_string(const DifferingRay& r);  // one line: point, origin, kind, gap, keys
InsertRayCheck check_insert_ray(const Mirror& m, const std::vector<Leaf>& hw_leaves, uint64_t hw_nodes);

// Occupancy classes of two trees over each other's leaves (informational): every leaf of `a` is
// looked up in `b` (OcTree::search at the leaf's centre) and vice versa.
struct ClassCompare {
  uint64_t a_leaves = 0, b_leaves = 0;
  uint64_t a_in_b_class_mismatches = 0, a_unknown_in_b = 0;  // a's leaves: other class in b / not in b
  uint64_t b_in_a_class_mismatches = 0, b_unknown_in_a = 0;
  uint64_t a_nodes = 0, b_nodes = 0;
};
ClassCompare compare_classes(const octomap::OcTree& a, const octomap::OcTree& b);

}  // namespace omu
