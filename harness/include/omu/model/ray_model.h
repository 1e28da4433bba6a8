// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::RayCasterModel: the bit-exact C++ model of rtl/ray/omu_ray_caster.sv. For the same inputs
// (float32 bit patterns) it produces the same voxel-update sequence and the same reject
// reason as the RTL. It has no OctoMap dependency; verif/ray/test_ray_vs_octomap.cpp measures
// how close it is to OctoMap's computeRayKeys (see docs/ray_caster.md).
//
// What one point does (OctoMap's insertRay(origin, end, maxrange) in ray semantics):
//   1. NaN/Inf in the point or the origin              -> reject kNan, nothing emitted
//   2. origin key outside [0, 65535]                   -> reject kRange
//   3. beyond max range (OctoMap's float test |p - o| <= m fails, m > 0): the ray ends at
//      OctoMap's float32 new_end = o + normalized(p - o) * m (computed with the same IEEE
//      float32 operations OctoMap uses), and no hit is emitted
//   4. end key outside [0, 65535]                      -> reject kRange
//   5. one miss per voxel of the ray, origin voxel first, end voxel excluded, 6-connected
//      (none when the origin key equals the end key), then one hit for the end key unless
//      truncated.
// Keys: key = floor(c * scale) + 32768, exact (integer arithmetic on the mantissas).
// DDA: exact rational arithmetic on fixed-point coordinates (FracW fractional bits in voxel
// units, truncated towards -inf from the exact product c * scale), ties between axes broken
// like OctoMap (see TieRule).
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "omu/model/pe_model.h"  // omu::Key

namespace omu {

// The RTL's default FracW (rtl/ray/omu_ray_caster.sv parameter FracW). docs/ray_caster.md shows
// the measurement behind the choice.
constexpr unsigned kRayFracW = 20;
constexpr unsigned kRayFracWMin = 8;
constexpr unsigned kRayFracWMax = 26;

inline uint32_t f32_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}
inline float f32_from_bits(uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

// IEEE-754 binary32 arithmetic, round to nearest even, subnormals and special values handled,
// on bit patterns. The same algorithms as the RTL units (rtl/fp/omu_fp_add.sv, _mul.sv,
// _div.sv, _sqrt.sv); any NaN result is the quiet NaN 0x7fc00000 (omu_fp_pkg::QNaN).
namespace sf {
constexpr uint32_t kQNaN = 0x7fc00000u;
constexpr uint32_t kInf = 0x7f800000u;
inline bool is_nan(uint32_t a) { return (a & 0x7fffffffu) > kInf; }
inline bool is_inf(uint32_t a) { return (a & 0x7fffffffu) == kInf; }
inline bool is_finite(uint32_t a) { return (a & kInf) != kInf; }
uint32_t add(uint32_t a, uint32_t b);
inline uint32_t sub(uint32_t a, uint32_t b) { return add(a, b ^ 0x80000000u); }
uint32_t mul(uint32_t a, uint32_t b);
uint32_t div(uint32_t a, uint32_t b);
uint32_t sqrt(uint32_t a);
// Exact s <= m*m for s >= 0 (+0, positive, +Inf; false for NaN) and m finite, > 0.
bool le_square(uint32_t s, uint32_t m);
}  // namespace sf

// Fixed-point voxel coordinate of float c under float scale: floor(c * scale * 2^frac_w),
// exact. Returns false (key range reject) when c or scale is NaN/Inf or the key
// floor(c * scale) + 32768 falls outside [0, 65535].
bool ray_to_fixed(uint32_t c, uint32_t scale, unsigned frac_w, int64_t* fixed);
inline uint16_t ray_fixed_key(int64_t fixed, unsigned frac_w) {
  return static_cast<uint16_t>((fixed >> frac_w) + 32768);
}

// Configuration and point as driven on the RTL ports (float32 bit patterns).
struct RayConfig {
  uint32_t scale = 0x40a00000u;  // 5.0f: 0.2 m voxels
  uint32_t origin[3] = {0, 0, 0};
  uint32_t max_range = 0;  // <= 0, NaN: no limit
};
struct RayPoint {
  uint32_t p[3] = {0, 0, 0};  // x, y, z
};

struct RayVoxel {
  Key key;
  bool hit;
  bool operator==(const RayVoxel& o) const { return key == o.key && hit == o.hit; }
};

enum class RayResult { kCast, kRejectNan, kRejectRange };

// Exact ties between two axes (equal border-crossing parameter in the fixed-point DDA):
//   kLargerDeltaFirst: the axis with the larger |d| crosses first, equal |d| -> higher axis.
//     This is what OctoMap does at 0.2, 0.1 and 0.05 m: computeRayKeys places the first
//     border at keyToCoord(k) + (float)(step * res / 2), and (float)(res / 2) > res / 2 for
//     these resolutions, which delays every crossing by about 1.5e-9 m / |dir_i| (less for
//     the larger |dir_i|). It decides the ties of rays from an origin on a voxel corner
//     (scan.dat's sensor sits at 0,0,0).
//   kHigherAxisFirst: OctoMap's if/else on exactly equal tMax (z over y over x); the right
//     rule when (float)(res / 2) == res / 2 (e.g. 0.25, 0.5 m).
//   kSmallerDeltaFirst: the delay with the other sign, (float)(res / 2) < res / 2 (e.g. 0.08 m).
enum class TieRule : uint8_t { kHigherAxisFirst = 0, kLargerDeltaFirst = 1, kSmallerDeltaFirst = 2 };

// What happened to one point (for tests and statistics).
struct RayInfo {
  RayResult result = RayResult::kCast;
  bool truncated = false;  // beyond max range: ends at new_end, no hit
  uint32_t end[3] = {0, 0, 0};  // the ray's end point as cast (point, or new_end if truncated)
  Key origin_key, end_key;
  int64_t origin_fixed[3] = {0, 0, 0}, end_fixed[3] = {0, 0, 0};
  uint64_t misses = 0;
};

struct RayCounters {
  uint64_t points = 0, rays = 0, rej_nan = 0, rej_range = 0, truncated = 0, misses = 0, hits = 0;
};

class RayCasterModel {
 public:
  explicit RayCasterModel(unsigned frac_w = kRayFracW, TieRule tie = TieRule::kLargerDeltaFirst);

  // Casts one point; appends its updates (in output order) to *out (may be null).
  RayResult cast(const RayConfig& cfg, const RayPoint& pt, std::vector<RayVoxel>* out,
                 RayInfo* info = nullptr);

  unsigned frac_w() const { return frac_w_; }
  TieRule tie_rule() const { return tie_; }
  const RayCounters& counters() const { return cnt_; }
  void clear_counters() { cnt_ = RayCounters{}; }

 private:
  unsigned frac_w_;
  TieRule tie_;
  RayCounters cnt_;
};

// The float32 part of the point handling on its own (steps 3 of the list above): OctoMap's
// beyond-max-range test and its truncated end point. Returns true if beyond; *end gets the
// end point (the point itself when not beyond).
bool ray_max_range(const uint32_t origin[3], const uint32_t p[3], uint32_t max_range, uint32_t end[3]);

}  // namespace omu
