// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::exact: OctoMap 1.9.7's ray casting reproduced operation by operation in integer
// arithmetic, so that the keys are OctoMap's on every ray and at every resolution:
//   - coordToKeyChecked: key = (int)floor(resolution_factor * (double)c) + 32768, in double;
//   - computeRayKeys: float32 direction and length, double voxel borders, tMax and tDelta,
//     the DDA loop with OctoMap's compares, its end-key test and its overshoot guard;
//   - the max-range truncation of insertRay / computeUpdate (double norm test, float32 new_end).
// OctoMap's arithmetic on amd64 is IEEE-754 binary32/binary64, round to nearest even (SSE2, no
// FMA contraction); every such operation is done here on bit patterns with explicit rounding
// (namespace dp for binary64, omu::sf of ray_model.h for binary32).
//
// The walk is the hardware's algorithm (docs/ray_exact.md): tMax is kept per axis as a double
// whose binade changes rarely; within a binade of ulp u, fl(t + tDelta) = t + q*u + rounding,
// with (q, round, sticky) = tDelta aligned to u, so each step is one 53-bit integer add with a
// carry-in and a mask (round half to even); a carry out of the binade renormalises by one bit
// and realigns (q, round, sticky) by one bit. The compares are integer compares of ordered
// bit patterns. No OctoMap dependency; verif/ray/test_ray_exact.cpp checks it against OctoMap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "omu/model/pe_model.h"  // omu::Key

namespace omu {

// ---------------------------------------------------------------------------------------------
// IEEE-754 binary64 on bit patterns: round to nearest even, subnormals, Inf; any NaN result is
// the quiet NaN kQNaN (NaN payloads never reach a key: every NaN path ends in a reject).
// ---------------------------------------------------------------------------------------------
namespace dp {
constexpr uint64_t kSign = 0x8000000000000000ull;
constexpr uint64_t kInf = 0x7ff0000000000000ull;
constexpr uint64_t kQNaN = 0x7ff8000000000000ull;
constexpr uint64_t kMax = 0x7fefffffffffffffull;  // DBL_MAX
constexpr uint64_t kFracMask = (uint64_t(1) << 52) - 1;

inline uint64_t bits(double d) {
  uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}
inline double value(uint64_t u) {
  double d;
  std::memcpy(&d, &u, sizeof d);
  return d;
}
inline bool is_nan(uint64_t a) { return (a & ~kSign) > kInf; }
inline bool is_inf(uint64_t a) { return (a & ~kSign) == kInf; }
inline bool is_zero(uint64_t a) { return (a & ~kSign) == 0; }
inline unsigned exp_field(uint64_t a) { return static_cast<unsigned>((a >> 52) & 0x7ffu); }

uint64_t from_f32(uint32_t a);  // exact
uint64_t from_i32(int32_t v);   // exact
uint32_t to_f32(uint64_t a);    // (float)a, RNE
uint64_t add(uint64_t a, uint64_t b);
inline uint64_t sub(uint64_t a, uint64_t b) { return add(a, b ^ kSign); }
uint64_t mul(uint64_t a, uint64_t b);
uint64_t div(uint64_t a, uint64_t b);
uint64_t sqrt(uint64_t a);

// Order key: for non-NaN a, b: a < b <=> ord(a) < ord(b), and ord(-0) == ord(+0). For a
// positive double this is the bit pattern with the sign bit set, so compares of positive
// doubles are plain unsigned compares of their bits.
inline uint64_t ord(uint64_t a) {
  if (!(a & kSign)) return a | kSign;
  return (a & ~kSign) == 0 ? kSign : ~a;
}
inline bool lt(uint64_t a, uint64_t b) { return !is_nan(a) && !is_nan(b) && ord(a) < ord(b); }
inline bool le(uint64_t a, uint64_t b) { return !is_nan(a) && !is_nan(b) && ord(a) <= ord(b); }
}  // namespace dp

namespace exact {

// ---------------------------------------------------------------------------------------------
// Per-resolution constants (configuration registers): OcTreeBaseImpl's resolution and
// resolution_factor = 1.0 / resolution, and computeRayKeys' border offset
// (float)(step * resolution * 0.5) = +-half.
// ---------------------------------------------------------------------------------------------
struct Res {
  uint64_t res = 0;     // double
  uint64_t factor = 0;  // double, fl(1 / res)
  uint32_t half = 0;    // float, fl32(res * 0.5)
};
Res make_res(double resolution);

// coordToKeyChecked for one coordinate: false if the key falls outside [0, 65535] (also for
// NaN and Inf, whose (int) conversion gives INT_MIN on amd64).
bool coord_to_key(const Res& r, uint32_t c, uint16_t* key);
// keyToCoord(key) = (double((int)key - 32768) + 0.5) * resolution, double.
uint64_t key_to_coord(const Res& r, uint16_t key);

// ---------------------------------------------------------------------------------------------
// The walker's step unit. tDelta aligned to the binade of t (ulp u): tDelta = (q + round/2 +
// s) * u with q an integer, round one bit, s = sticky in (0, 1/2) or 0.
// ---------------------------------------------------------------------------------------------
struct Aligned {
  uint64_t q = 0;
  bool round = false, sticky = false;
};
// Preconditions of the integer step: t positive, normal, finite; delta +0 or positive finite
// with an (effective) exponent <= t's. Then q < 2^53 and one carry at most leaves the binade.
bool fast_ok(uint64_t t, uint64_t delta);
// delta aligned to the binade whose biased exponent is t_exp (>= delta's).
Aligned align(uint64_t delta, unsigned t_exp);
// fl(t + delta) for t in the binade `a` is aligned to (fast_ok held when `a` was made):
// S = T + q (+1), T = t's 53-bit significand. Updates *a to the new binade on a carry out.
// *carry (if given) is set when the result left the binade, *tie when round && !sticky.
uint64_t fast_add(uint64_t t, Aligned* a, bool* carry = nullptr, bool* tie = nullptr);

// ---------------------------------------------------------------------------------------------
// computeRayKeys
// ---------------------------------------------------------------------------------------------
// OctoMap's KeyRay holds 100,000 keys; computeRayKeys asserts ray.size() < 99,999 after every
// key it adds. Debian's liboctomap keeps assertions on, so the longest ray it returns has
// 99,998 keys and a longer one aborts the process (with NDEBUG it writes past the buffer after
// 100,000 keys). The model stops at the limit and reports kOverLimit.
constexpr size_t kKeyRayLimit = 99998;
// Cycles the walker stalls for a step outside the integer path (general double add).
constexpr unsigned kSlowStepCycles = 4;

// Per-axis set-up (once per ray).
struct Axis {
  int step = 0;          // +1, -1, 0 (direction(i) > 0, < 0, else: also NaN)
  uint64_t border = 0;   // voxelBorder = keyToCoord(key) + (float)(step * res * 0.5), double
  uint64_t t0 = 0;       // tMax = (voxelBorder - origin) / direction, double (-0 as +0)
  uint64_t delta = 0;    // tDelta = res / |direction|, double
  uint64_t t1 = 0;       // fl(t0 + tDelta): tMax after the axis's first step
  bool fast = false;     // fast_ok(t1, delta): the walk starts this axis on the integer path
  Aligned a;             // align(delta, exponent of t1) if fast
};
struct Setup {
  uint16_t ko[3] = {0, 0, 0}, ke[3] = {0, 0, 0};
  uint32_t d[3] = {0, 0, 0};    // float: end - origin
  uint32_t n2 = 0;              // float: norm_sq, ((dx*dx + dy*dy) + dz*dz)
  uint32_t len = 0;             // float: (float)sqrt((double)n2) = the float sqrt of n2
  uint32_t dir[3] = {0, 0, 0};  // float: d / len
  Axis ax[3];
};
// False when the origin or the end key is out of range (computeRayKeys returns false). When
// the keys are equal the set-up stops after the keys (the ray is empty).
bool setup(const Res& r, const uint32_t o[3], const uint32_t e[3], Setup* s);

struct WalkStats {
  uint64_t rays = 0;
  uint64_t keys = 0;         // keys emitted
  uint64_t cycles = 0;       // walker cycles: keys + 1 (the hit / the final guard cycle) + stalls
  uint64_t first_steps = 0;  // first step of an axis (t1 from the set-up)
  uint64_t fast_steps = 0;   // integer steps
  uint64_t carry_steps = 0;  //   of those: out of the binade (1-bit renormalisation)
  uint64_t tie_steps = 0;    //   of those: round half to even decided by the parity
  uint64_t slow_steps = 0;   // general double add (walker stalls kSlowStepCycles)
  uint64_t guard_ends = 0;   // rays ended by dist_from_origin > length
  uint64_t over_limit = 0;   // rays stopped at kKeyRayLimit
  void add(const WalkStats& o);
};

enum class Status : uint8_t { kOk, kOutOfRange, kOverLimit };

// Walk options. force_slow: the first force_slow steps of each axis after its first step go
// through the general double adder even where the integer path applies (a test hook for the
// stall path and its realignment; 0 in normal operation).
struct WalkOptions {
  size_t max_keys = kKeyRayLimit;
  unsigned force_slow = 0;
};

// computeRayKeys(origin, end): appends the keys (origin voxel first, end voxel excluded) to
// *keys (cleared first). kOutOfRange: nothing; kOverLimit: the first max_keys keys.
Status ray_keys(const Res& r, const uint32_t o[3], const uint32_t e[3], std::vector<Key>* keys,
                WalkStats* st = nullptr, const WalkOptions& opt = WalkOptions{});

// ---------------------------------------------------------------------------------------------
// Max range, as OccupancyOcTreeBase::insertRay: a limit when max_range > 0 (double); beyond
// when (p - o).norm() > max_range, norm = sqrt((double)n2) with n2 the float norm_sq; then the
// ray ends at new_end = o + (p - o).normalized() * (float)max_range, float32. (computeUpdate
// tests !(norm <= max_range): the same for every finite point; for a NaN point it truncates
// and insertRay does not, and both then cast nothing.)
//
// The hardware form (configuration registers, computed once per max range): with
// mid = (m + succ(m)) / 2 the double rounding boundary above m, fl64(sqrt(n2)) > m <=>
// sqrt(n2) > mid (sqrt of a float is never a 54-bit midpoint) <=> n2 > mid^2 <=>
// n2 > n2_max = mid^2 rounded down to a float: one float compare per point, no double sqrt.
// ---------------------------------------------------------------------------------------------
struct MaxRange {
  bool limit = false;    // max_range > 0
  uint32_t n2_max = 0;   // float: beyond iff norm_sq > n2_max (NaN: not beyond)
  uint32_t mf = 0;       // float: (float)max_range
};
MaxRange make_max_range(uint64_t max_range);
// Returns beyond; *end = p, or new_end when beyond.
bool max_range(const uint32_t o[3], const uint32_t p[3], const MaxRange& m, uint32_t end[3]);

// One point, ray semantics (OctoMap's insertRay(origin, p, max_range) as a key stream): the
// misses of computeRayKeys(origin, end) and the hit of the end key unless truncated.
// Rejected (nothing emitted): NaN/Inf in the origin or the point, origin or end key out of
// range. kOverLimit: the ray was stopped at the limit (no hit).
struct Cast {
  Status status = Status::kOk;
  bool truncated = false;
  uint32_t end[3] = {0, 0, 0};  // the end point cast (p or new_end)
  Key origin_key, end_key;
  bool hit = false;
};
Cast cast(const Res& r, const uint32_t o[3], const uint32_t p[3], const MaxRange& m,
          std::vector<Key>* free_keys, WalkStats* st = nullptr, const WalkOptions& opt = WalkOptions{});

}  // namespace exact
}  // namespace omu
