// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/model/ray_exact.h"

#include <algorithm>
#include <cassert>
#include <stdexcept>

#include "omu/model/ray_model.h"  // omu::sf: IEEE binary32 on bit patterns

namespace omu {

using u128 = unsigned __int128;

// =============================================================================================
// binary64
// =============================================================================================
namespace dp {
namespace {

// value = m * 2^q; subnormals: no hidden bit, q = -1074.
struct Unp {
  bool s;
  int q;
  uint64_t m;
};

Unp unpack(uint64_t a) {
  const unsigned e = exp_field(a);
  const uint64_t f = a & kFracMask;
  return Unp{(a >> 63) != 0, static_cast<int>(e ? e : 1) - 1075, e ? (f | (uint64_t(1) << 52)) : f};
}

// Mantissa of a non-zero finite value shifted up to bit 52.
Unp normalize(Unp u) {
  while (!(u.m >> 52)) {
    u.m <<= 1;
    --u.q;
  }
  return u;
}

int msb128(u128 w) {
  const uint64_t hi = static_cast<uint64_t>(w >> 64);
  return hi ? 127 - __builtin_clzll(hi) : 63 - __builtin_clzll(static_cast<uint64_t>(w));
}

// (w + e) * 2^q rounded to binary64, sign s, with e = 0 (sticky false) or 0 < e < 1 (sticky
// true). w != 0. A sticky value needs at least one bit of w below the rounding point.
uint64_t round_pack(bool s, int q, u128 w, bool sticky) {
  const int p = q + msb128(w);
  const int lsb = std::max(p - 52, -1074);
  const int r = lsb - q;  // bits of w below the result's last place
  u128 i;
  bool g = false, st = sticky;
  if (r <= 0) {
    if (sticky) throw std::logic_error("dp::round_pack: sticky without a guard bit");
    i = w << -r;
  } else if (r > 128) {
    i = 0;
    st = true;
  } else if (r == 128) {
    i = 0;
    g = (w >> 127) != 0;
    st = st || (w & ~(u128(1) << 127)) != 0;
  } else {
    i = w >> r;
    g = ((w >> (r - 1)) & 1u) != 0;
    st = st || (r >= 2 && (w & ((u128(1) << (r - 1)) - 1)) != 0);
  }
  if (g && (st || (i & 1u))) ++i;
  const u128 res = (u128(static_cast<unsigned>(lsb + 1074)) << 52) + i;
  const uint64_t sign = s ? kSign : 0;
  if (res >= kInf) return sign | kInf;
  return sign | static_cast<uint64_t>(res);
}

}  // namespace

uint64_t from_f32(uint32_t a) {
  const uint64_t s = uint64_t(a >> 31) << 63;
  const uint32_t e = (a >> 23) & 0xffu, f = a & 0x7fffffu;
  if (e == 0xffu) return f ? kQNaN : (s | kInf);
  if (e == 0 && f == 0) return s;
  const int q = static_cast<int>(e ? e : 1) - 150;
  const uint64_t m = e ? (f | 0x800000u) : f;
  return round_pack(s != 0, q, m, false);  // exact: at most 24 bits
}

uint64_t from_i32(int32_t v) {
  if (v == 0) return 0;
  const bool s = v < 0;
  const uint64_t m = s ? uint64_t(-int64_t(v)) : uint64_t(v);
  return round_pack(s, 0, m, false);  // exact: at most 32 bits
}

uint32_t to_f32(uint64_t a) {
  const uint32_t s = static_cast<uint32_t>(a >> 63) << 31;
  if (is_nan(a)) return 0x7fc00000u;
  if (is_inf(a)) return s | 0x7f800000u;
  if (is_zero(a)) return s;
  const Unp u = unpack(a);
  const int p = u.q + msb128(u.m);
  const int lsb = std::max(p - 23, -149);
  const int r = lsb - u.q;
  uint64_t i;
  bool g = false, st = false;
  if (r <= 0) {
    i = u.m << -r;
  } else if (r >= 64) {
    i = 0;
    st = true;  // m < 2^53: everything is below the guard position
  } else {
    i = u.m >> r;
    g = ((u.m >> (r - 1)) & 1u) != 0;
    st = r >= 2 && (u.m & ((uint64_t(1) << (r - 1)) - 1)) != 0;
  }
  if (g && (st || (i & 1u))) ++i;
  const uint64_t res = (uint64_t(lsb + 149) << 23) + i;
  if (res >= 0x7f800000u) return s | 0x7f800000u;
  return s | static_cast<uint32_t>(res);
}

uint64_t add(uint64_t a, uint64_t b) {
  if (is_nan(a) || is_nan(b)) return kQNaN;
  if (is_inf(a)) return (is_inf(b) && ((a ^ b) & kSign)) ? kQNaN : a;
  if (is_inf(b)) return b;
  if (is_zero(a) && is_zero(b)) return a & b & kSign;  // -0 only for -0 + -0
  if (is_zero(a)) return b;
  if (is_zero(b)) return a;
  if ((a & ~kSign) < (b & ~kSign)) std::swap(a, b);  // |a| >= |b|
  const Unp A = unpack(a), B = unpack(b);
  // A at 64 bits above its last place; B aligned to it, bits below jammed into bit 0. The
  // result keeps >= 63 bits below its rounding point, so the jam decides only the sticky.
  const u128 wa = u128(A.m) << 64;
  const int d = A.q - B.q;  // >= 0 since |a| >= |b|
  u128 wb;
  if (d <= 64) {
    wb = u128(B.m) << (64 - d);
  } else {
    const int sh = d - 64;
    wb = sh >= 64 ? u128(B.m != 0) : (u128(B.m >> sh) | u128((B.m & ((uint64_t(1) << sh) - 1)) != 0));
  }
  const u128 w = (A.s == B.s) ? wa + wb : wa - wb;
  if (w == 0) return 0;  // x - x = +0 (round to nearest)
  return round_pack(A.s, A.q - 64, w, false);
}

uint64_t mul(uint64_t a, uint64_t b) {
  const bool s = ((a ^ b) & kSign) != 0;
  if (is_nan(a) || is_nan(b)) return kQNaN;
  if (is_inf(a) || is_inf(b)) return (is_zero(a) || is_zero(b)) ? kQNaN : ((s ? kSign : 0) | kInf);
  if (is_zero(a) || is_zero(b)) return s ? kSign : 0;
  const Unp A = unpack(a), B = unpack(b);
  return round_pack(s, A.q + B.q, u128(A.m) * B.m, false);  // exact product, <= 106 bits
}

uint64_t div(uint64_t a, uint64_t b) {
  const bool s = ((a ^ b) & kSign) != 0;
  const uint64_t sign = s ? kSign : 0;
  if (is_nan(a) || is_nan(b)) return kQNaN;
  if (is_inf(a)) return is_inf(b) ? kQNaN : (sign | kInf);
  if (is_inf(b)) return sign;
  if (is_zero(b)) return is_zero(a) ? kQNaN : (sign | kInf);
  if (is_zero(a)) return sign;
  const Unp A = normalize(unpack(a)), B = normalize(unpack(b));
  const u128 num = u128(A.m) << 64;
  const u128 quo = num / B.m;  // in (2^63, 2^65): >= 11 bits below the last place
  const bool rem = (num % B.m) != 0;
  return round_pack(s, A.q - B.q - 64, quo, rem);
}

uint64_t sqrt(uint64_t a) {
  if (is_nan(a)) return kQNaN;
  if (is_zero(a)) return a;  // sqrt(-0) = -0
  if (a & kSign) return kQNaN;
  if (is_inf(a)) return a;
  Unp u = normalize(unpack(a));
  if (u.q & 1) {  // even exponent
    u.m <<= 1;
    --u.q;
  }
  // sqrt(m * 2^64) * 2^((q - 64) / 2), m * 2^64 in [2^116, 2^118): root in [2^58, 2^59).
  const u128 x = u128(u.m) << 64;
  u128 root = 0, rem = x;
  for (int bit = 58; bit >= 0; --bit) {  // digit by digit, exact
    const u128 trial = (root << (bit + 1)) + (u128(1) << (2 * bit));
    if (rem >= trial) {
      rem -= trial;
      root |= u128(1) << bit;
    }
  }
  return round_pack(false, (u.q - 64) / 2, root, rem != 0);
}

}  // namespace dp

namespace exact {
namespace {

constexpr uint64_t kHidden = uint64_t(1) << 52;
constexpr uint64_t kBinadeTop = uint64_t(1) << 53;

// Effective exponent and significand of a finite non-negative double (subnormal: exponent 1,
// no hidden bit).
inline unsigned eff_exp(uint64_t a) { return std::max(dp::exp_field(a), 1u); }
inline uint64_t significand(uint64_t a) { return (a & dp::kFracMask) | (dp::exp_field(a) ? kHidden : 0); }

// The end-point key range check on a double x = factor * c: floor(x) + 32768 in [0, 65535]
// <=> -32768 <= x < 32768; NaN fails (and (int)floor of anything beyond the int range is
// INT_MIN on amd64, which also fails).
constexpr uint64_t kKeyLo = 0xc0e0000000000000ull;  // -32768.0
constexpr uint64_t kKeyHi = 0x40e0000000000000ull;  // 32768.0

bool floor_key(uint64_t x, uint16_t* key) {
  if (!(dp::le(kKeyLo, x) && dp::lt(x, kKeyHi))) return false;
  if (dp::is_zero(x)) {
    *key = 32768;
    return true;
  }
  const uint64_t m = significand(x);
  const int q = static_cast<int>(eff_exp(x)) - 1075;
  int64_t f;
  if (q >= 0) {
    f = static_cast<int64_t>(m << q);  // |x| < 2^15: q <= 15 - 52 < 0 in fact
  } else if (-q >= 64) {
    f = 0;  // |x| < 1, positive part 0
    if (x & dp::kSign) f = -1;
  } else {
    const uint64_t ip = m >> -q;
    const bool frac = (m & ((uint64_t(1) << -q) - 1)) != 0;
    f = (x & dp::kSign) ? -static_cast<int64_t>(ip + (frac ? 1 : 0)) : static_cast<int64_t>(ip);
  }
  *key = static_cast<uint16_t>(f + 32768);
  return true;
}

// Orders of the DDA's doubles for the comparators.
inline uint64_t ord(uint64_t a) { return dp::ord(a); }

}  // namespace

Res make_res(double resolution) {
  Res r;
  r.res = dp::bits(resolution);
  if (!(resolution > 0) || dp::is_inf(r.res)) throw std::invalid_argument("exact::make_res: resolution must be > 0");
  r.factor = dp::div(dp::bits(1.0), r.res);                // resolution_factor = 1. / resolution
  r.half = dp::to_f32(dp::mul(r.res, dp::bits(0.5)));       // (float)(1 * resolution * 0.5)
  return r;
}

bool coord_to_key(const Res& r, uint32_t c, uint16_t* key) {
  return floor_key(dp::mul(r.factor, dp::from_f32(c)), key);
}

uint64_t key_to_coord(const Res& r, uint16_t key) {
  const uint64_t k = dp::from_i32(static_cast<int32_t>(key) - 32768);
  return dp::mul(dp::add(k, dp::bits(0.5)), r.res);
}

// ---------------------------------------------------------------------------------------------
// The step unit
// ---------------------------------------------------------------------------------------------
bool fast_ok(uint64_t t, uint64_t delta) {
  if ((t & dp::kSign) || dp::exp_field(t) == 0 || dp::exp_field(t) == 0x7ffu) return false;
  if ((delta & dp::kSign) || dp::exp_field(delta) == 0x7ffu) return dp::is_zero(delta);  // -0 too
  return dp::is_zero(delta) || eff_exp(delta) <= dp::exp_field(t);
}

Aligned align(uint64_t delta, unsigned t_exp) {
  Aligned a;
  if (dp::is_zero(delta)) return a;
  const uint64_t m = significand(delta);
  const unsigned sh = t_exp - eff_exp(delta);
  if (sh == 0) {
    a.q = m;
  } else if (sh < 64) {
    a.q = m >> sh;
    a.round = ((m >> (sh - 1)) & 1u) != 0;
    a.sticky = sh >= 2 && (m & ((uint64_t(1) << (sh - 1)) - 1)) != 0;
  } else {
    a.sticky = true;  // m != 0, m < 2^53: all of it below the round position
  }
  return a;
}

uint64_t fast_add(uint64_t t, Aligned* a, bool* carry, bool* tie) {
  unsigned e = dp::exp_field(t);
  const uint64_t T = (t & dp::kFracMask) | kHidden;
  // One 53-bit compound adder: S0 = T + q and S1 = T + q + 1.
  const uint64_t s0 = T + a->q, s1 = s0 + 1;
  uint64_t r;
  bool up_binade;
  if (s0 < kBinadeTop) {
    // Same binade: round at u. Half (round && !sticky): to even, i.e. up iff S0 is odd.
    const bool up = a->round && (a->sticky || (s0 & 1u));
    r = up ? s1 : s0;
    up_binade = r == kBinadeTop;  // rounded up to 2^53 * u: the next binade's first value
    if (up_binade) r = kHidden;
  } else {
    // Carry out: the exact sum (S0 + round/2 + sticky) * u rounded at 2u. Round bit S0[0],
    // sticky round | sticky, to even on the half: up iff S0[0] & (round | sticky | S0[1]).
    const bool up = (s0 & 1u) && (a->round || a->sticky || ((s0 >> 1) & 1u));
    r = (up ? s1 : s0) >> 1;  // S0 odd when up, so S1 >> 1 = (S0 >> 1) + 1
    up_binade = true;
    assert(r < kBinadeTop);
  }
  if (tie) *tie = a->round && !a->sticky;
  if (carry) *carry = up_binade;
  if (up_binade) {
    ++e;
    // Realign tDelta to ulp 2u: one bit to the right.
    a->sticky = a->round || a->sticky;
    a->round = (a->q & 1u) != 0;
    a->q >>= 1;
  }
  if (e >= 0x7ffu) return dp::kInf;  // beyond DBL_MAX (tMax never gets there: < 2^170)
  return (uint64_t(e) << 52) | (r & dp::kFracMask);
}

// ---------------------------------------------------------------------------------------------
// Set-up
// ---------------------------------------------------------------------------------------------
bool setup(const Res& r, const uint32_t o[3], const uint32_t e[3], Setup* s) {
  *s = Setup{};
  for (int i = 0; i < 3; ++i)
    if (!coord_to_key(r, o[i], &s->ko[i])) return false;
  for (int i = 0; i < 3; ++i)
    if (!coord_to_key(r, e[i], &s->ke[i])) return false;
  if (s->ko[0] == s->ke[0] && s->ko[1] == s->ke[1] && s->ko[2] == s->ke[2]) return true;
  // point3d direction = (end - origin); float length = (float)direction.norm(); direction /= length;
  for (int i = 0; i < 3; ++i) s->d[i] = sf::sub(e[i], o[i]);
  s->n2 = sf::add(sf::add(sf::mul(s->d[0], s->d[0]), sf::mul(s->d[1], s->d[1])), sf::mul(s->d[2], s->d[2]));
  // (float)sqrt((double)n2): double rounding is innocuous for sqrt when 53 >= 2 * 24 + 2
  // (Figueroa), so this is the correctly rounded float32 sqrt.
  s->len = sf::sqrt(s->n2);
  for (int i = 0; i < 3; ++i) s->dir[i] = sf::div(s->d[i], s->len);
  for (int i = 0; i < 3; ++i) {
    Axis& a = s->ax[i];
    const uint32_t dir = s->dir[i];
    const bool nan = sf::is_nan(dir), zero = (dir & 0x7fffffffu) == 0;
    a.step = (nan || zero) ? 0 : ((dir >> 31) ? -1 : 1);
    if (a.step == 0) {
      a.t0 = a.delta = a.t1 = dp::kMax;  // std::numeric_limits<double>::max()
      continue;
    }
    // voxelBorder = keyToCoord(key); voxelBorder += (float)(step * resolution * 0.5)
    const uint32_t h = a.step > 0 ? r.half : (r.half ^ 0x80000000u);
    a.border = dp::add(key_to_coord(r, s->ko[i]), dp::from_f32(h));
    // tMax = (voxelBorder - origin(i)) / direction(i); tDelta = resolution / fabs(direction(i))
    a.t0 = dp::div(dp::sub(a.border, dp::from_f32(o[i])), dp::from_f32(dir));
    if (a.t0 == dp::kSign) a.t0 = 0;  // -0: the same in every compare and add as +0
    a.delta = dp::div(r.res, dp::from_f32(dir & 0x7fffffffu));
    a.t1 = dp::add(a.t0, a.delta);
    a.fast = fast_ok(a.t1, a.delta);
    if (a.fast) a.a = align(a.delta, dp::exp_field(a.t1));
  }
  return true;
}

void WalkStats::add(const WalkStats& o) {
  rays += o.rays;
  keys += o.keys;
  cycles += o.cycles;
  first_steps += o.first_steps;
  fast_steps += o.fast_steps;
  carry_steps += o.carry_steps;
  tie_steps += o.tie_steps;
  slow_steps += o.slow_steps;
  guard_ends += o.guard_ends;
  over_limit += o.over_limit;
}

// ---------------------------------------------------------------------------------------------
// The walk: the registers and one step per cycle
// ---------------------------------------------------------------------------------------------
Status ray_keys(const Res& r, const uint32_t o[3], const uint32_t e[3], std::vector<Key>* keys,
                WalkStats* st, const WalkOptions& opt) {
  const size_t max_keys = opt.max_keys;
  keys->clear();
  WalkStats local;
  WalkStats& S = st ? *st : local;
  Setup s;
  if (!setup(r, o, e, &s)) return Status::kOutOfRange;
  ++S.rays;
  if (s.ko[0] == s.ke[0] && s.ko[1] == s.ke[1] && s.ko[2] == s.ke[2]) {
    ++S.cycles;  // the hit cycle
    return Status::kOk;
  }
  // Walker registers.
  uint16_t key[3] = {s.ko[0], s.ko[1], s.ko[2]};
  uint64_t t[3];       // tMax (double bits; the comparators use ord(t))
  bool first[3], fast[3];
  Aligned al[3];
  unsigned forced[3];  // test hook: steps still to take on the general adder
  for (int i = 0; i < 3; ++i) {
    t[i] = s.ax[i].t0;
    first[i] = s.ax[i].step != 0;
    fast[i] = false;
    al[i] = Aligned{};
    forced[i] = opt.force_slow;
  }
  const uint64_t len_ord = ord(dp::from_f32(s.len));  // dist_from_origin > (double)length
  if (max_keys == 0) {
    ++S.over_limit;
    return Status::kOverLimit;
  }
  keys->push_back(Key{key[0], key[1], key[2]});
  S.keys += 1;
  S.cycles += 1;
  for (;;) {
    // find minimum tMax: if (t0 < t1) { t0 < t2 ? 0 : 2 } else { t1 < t2 ? 1 : 2 }
    const uint64_t o0 = ord(t[0]), o1 = ord(t[1]), o2 = ord(t[2]);
    const int dim = (o0 < o1) ? (o0 < o2 ? 0 : 2) : (o1 < o2 ? 1 : 2);
    const Axis& A = s.ax[dim];
    if (A.step == 0) throw std::logic_error("exact::ray_keys: an axis without a step was selected");
    // advance in direction dim: current_key[dim] += step[dim] (16-bit key); tMax[dim] += tDelta[dim]
    key[dim] = static_cast<uint16_t>(key[dim] + A.step);
    if (first[dim]) {
      first[dim] = false;
      t[dim] = A.t1;
      fast[dim] = A.fast;
      al[dim] = A.a;
      ++S.first_steps;
    } else if (fast[dim] && forced[dim] == 0) {
      bool carry = false, tie = false;
      t[dim] = fast_add(t[dim], &al[dim], &carry, &tie);
      ++S.fast_steps;
      S.carry_steps += carry;
      S.tie_steps += tie;
    } else {
      // Outside the integer path (t not a positive normal at or above tDelta's binade; after
      // the first step this needs t0 < 0): the general double adder, then realign.
      if (forced[dim]) --forced[dim];
      t[dim] = dp::add(t[dim], A.delta);
      fast[dim] = fast_ok(t[dim], A.delta);
      if (fast[dim]) al[dim] = align(A.delta, dp::exp_field(t[dim]));
      ++S.slow_steps;
      S.cycles += kSlowStepCycles;
    }
    // reached endpoint, key equal?
    if (key[0] == s.ke[0] && key[1] == s.ke[1] && key[2] == s.ke[2]) {
      S.cycles += 1;  // the hit
      return Status::kOk;
    }
    // dist_from_origin = min(tMax) > length? (next cycle's compares give min(tMax))
    const uint64_t n0 = ord(t[0]), n1 = ord(t[1]), n2 = ord(t[2]);
    const uint64_t dist = std::min(std::min(n0, n1), n2);
    if (dist > len_ord) {
      ++S.guard_ends;
      S.cycles += 1;  // the guard cycle (emits the hit, if any)
      return Status::kOk;
    }
    if (keys->size() >= max_keys) {
      ++S.over_limit;
      return Status::kOverLimit;
    }
    keys->push_back(Key{key[0], key[1], key[2]});
    S.keys += 1;
    S.cycles += 1;
  }
}

// ---------------------------------------------------------------------------------------------
// Max range and the point
// ---------------------------------------------------------------------------------------------
MaxRange make_max_range(uint64_t m) {
  MaxRange r;
  r.limit = dp::lt(0, m);  // maxrange > 0
  if (!r.limit) return r;
  r.mf = dp::to_f32(m);
  if (dp::is_inf(m)) {
    r.n2_max = 0x7f800000u;  // norm > +Inf never holds
    return r;
  }
  // m = M * 2^q; mid = (2M + 1) * 2^(q-1) (also for m = DBL_MAX: the overflow boundary);
  // mid^2 = (2M + 1)^2 * 2^(2q - 2), exact in 128 bits; rounded down to a float.
  const uint64_t M = significand(m);
  const int q = static_cast<int>(eff_exp(m)) - 1075;
  const u128 w = u128(2 * M + 1) * (2 * M + 1);
  const int e = 2 * q - 2;
  const int p = e + dp::msb128(w);       // exponent of the leading bit
  const int lsb = std::max(p - 23, -149);
  const int sh = lsb - e;               // > 0: w has >= 107 bits
  const uint64_t i = sh >= 128 ? 0 : static_cast<uint64_t>(w >> sh);  // truncated: round down
  const uint64_t res = (uint64_t(lsb + 149) << 23) + i;
  r.n2_max = res >= 0x7f800000u ? 0x7f7fffffu : static_cast<uint32_t>(res);  // mid^2 > FLT_MAX
  return r;
}

bool max_range(const uint32_t o[3], const uint32_t p[3], const MaxRange& m, uint32_t end[3]) {
  for (int i = 0; i < 3; ++i) end[i] = p[i];
  if (!m.limit) return false;
  uint32_t d[3];
  for (int i = 0; i < 3; ++i) d[i] = sf::sub(p[i], o[i]);  // (p - origin)
  const uint32_t n2 = sf::add(sf::add(sf::mul(d[0], d[0]), sf::mul(d[1], d[1])), sf::mul(d[2], d[2]));
  // norm() > maxrange <=> n2 > n2_max (n2 >= +0 or NaN: unsigned compare of the bits)
  if (sf::is_nan(n2) || n2 <= m.n2_max) return false;
  // direction = (p - origin).normalized(): if (len > 0) *this /= (float)len (len > 0 <=> n2 > 0)
  if (n2 != 0) {
    const uint32_t lenf = sf::sqrt(n2);
    for (int i = 0; i < 3; ++i) d[i] = sf::div(d[i], lenf);
  }
  for (int i = 0; i < 3; ++i) end[i] = sf::add(o[i], sf::mul(d[i], m.mf));  // origin + direction * mf
  return true;
}

Cast cast(const Res& r, const uint32_t o[3], const uint32_t p[3], const MaxRange& m, std::vector<Key>* free_keys,
          WalkStats* st, const WalkOptions& opt) {
  Cast c;
  free_keys->clear();
  for (int i = 0; i < 3; ++i)
    if (!sf::is_finite(o[i]) || !sf::is_finite(p[i])) {
      c.status = Status::kOutOfRange;
      return c;
    }
  uint16_t ko[3];
  for (int i = 0; i < 3; ++i)
    if (!coord_to_key(r, o[i], &ko[i])) {
      c.status = Status::kOutOfRange;
      return c;
    }
  c.origin_key = Key{ko[0], ko[1], ko[2]};
  c.truncated = max_range(o, p, m, c.end);
  uint16_t ke[3];
  for (int i = 0; i < 3; ++i)
    if (!coord_to_key(r, c.end[i], &ke[i])) {
      c.status = Status::kOutOfRange;
      return c;
    }
  c.end_key = Key{ke[0], ke[1], ke[2]};
  c.status = ray_keys(r, o, c.end, free_keys, st, opt);
  c.hit = c.status == Status::kOk && !c.truncated;
  return c;
}

}  // namespace exact
}  // namespace omu
