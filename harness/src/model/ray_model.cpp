// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/model/ray_model.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace omu {

using u128 = unsigned __int128;

namespace sf {
namespace {

// value = m * 2^q, m < 2^24 (subnormals: no hidden bit, q = -149)
struct Unp {
  bool s;
  int q;
  uint32_t m;
};

Unp unpack(uint32_t a) {
  const uint32_t e = (a >> 23) & 0xffu;
  const uint32_t f = a & 0x7fffffu;
  return Unp{(a >> 31) != 0, static_cast<int>(e ? e : 1) - 150, e ? (f | 0x800000u) : f};
}

// Shift the mantissa of a non-zero finite value up to bit 23 (subnormals).
Unp normalize(Unp u) {
  while (!(u.m & 0x800000u)) {
    u.m <<= 1;
    --u.q;
  }
  return u;
}

int msb64(uint64_t w) { return 63 - __builtin_clzll(w); }

// w * 2^q rounded to binary32 (RNE), sign s. w != 0, w < 2^64. The RTL's omu_fp_round.
uint32_t round_pack(bool s, int q, uint64_t w) {
  const int p = q + msb64(w);
  const int lsb = std::max(p - 23, -149);
  const int r = lsb - q;
  uint64_t i;
  bool g = false, st = false;
  if (r <= 0) {
    i = w << -r;  // p - lsb <= 23: fits
  } else if (r >= 64) {
    i = 0;
    g = (r == 64) && (w >> 63);
    st = (r == 64) ? (w & ~(uint64_t(1) << 63)) != 0 : true;
  } else {
    i = w >> r;
    g = (w >> (r - 1)) & 1u;
    st = (r >= 2) && (w & ((uint64_t(1) << (r - 1)) - 1)) != 0;
  }
  i += (g && (st || (i & 1u))) ? 1u : 0u;
  int64_t res = (int64_t(lsb + 149) << 23) + int64_t(i);
  if (res >= int64_t(kInf)) res = kInf;
  return (s ? 0x80000000u : 0u) | static_cast<uint32_t>(res);
}

uint64_t shift_right_jam(uint64_t x, int n) {
  if (n <= 0) return x;
  if (n >= 64) return x != 0;
  return (x >> n) | ((x & ((uint64_t(1) << n) - 1)) != 0);
}

bool is_zero(uint32_t a) { return (a & 0x7fffffffu) == 0; }

}  // namespace

uint32_t add(uint32_t a, uint32_t b) {
  if (is_nan(a) || is_nan(b)) return kQNaN;
  if (is_inf(a)) return (is_inf(b) && ((a ^ b) >> 31)) ? kQNaN : a;
  if (is_inf(b)) return b;
  if (is_zero(a) && is_zero(b)) return (a & b) & 0x80000000u;  // -0 only for -0 + -0
  if ((a & 0x7fffffffu) < (b & 0x7fffffffu)) std::swap(a, b);  // |a| >= |b|
  const Unp A = unpack(a), B = unpack(b);
  const uint64_t wa = uint64_t(A.m) << 26;
  const uint64_t wb = shift_right_jam(uint64_t(B.m) << 26, A.q - B.q);
  const uint64_t sum = (A.s == B.s) ? wa + wb : wa - wb;
  if (sum == 0) return 0;  // exact cancellation: +0
  return round_pack(A.s, A.q - 26, sum);
}

uint32_t mul(uint32_t a, uint32_t b) {
  const bool s = ((a ^ b) >> 31) != 0;
  if (is_nan(a) || is_nan(b)) return kQNaN;
  if ((is_inf(a) && is_zero(b)) || (is_zero(a) && is_inf(b))) return kQNaN;
  if (is_inf(a) || is_inf(b)) return (s ? 0x80000000u : 0u) | kInf;
  const Unp A = unpack(a), B = unpack(b);
  const uint64_t prod = uint64_t(A.m) * B.m;
  if (prod == 0) return s ? 0x80000000u : 0u;
  return round_pack(s, A.q + B.q, prod);
}

uint32_t div(uint32_t a, uint32_t b) {
  const bool s = ((a ^ b) >> 31) != 0;
  const uint32_t sz = s ? 0x80000000u : 0u;
  if (is_nan(a) || is_nan(b)) return kQNaN;
  if ((is_inf(a) && is_inf(b)) || (is_zero(a) && is_zero(b))) return kQNaN;
  if (is_inf(a) || is_zero(b)) return sz | kInf;
  if (is_inf(b) || is_zero(a)) return sz;
  const Unp A = normalize(unpack(a)), B = normalize(unpack(b));
  // Restoring division, one quotient bit per step (the RTL does one step per cycle).
  uint64_t r = A.m, quo = 0;
  for (int i = 0; i < 27; ++i) {
    quo <<= 1;
    if (r >= B.m) {
      r -= B.m;
      quo |= 1;
    }
    r <<= 1;
  }
  return round_pack(s, A.q - B.q - 27, (quo << 1) | (r != 0));
}

uint32_t sqrt(uint32_t a) {
  if (is_nan(a)) return kQNaN;
  if (is_zero(a)) return a;  // +-0
  if (a >> 31) return kQNaN;
  if (is_inf(a)) return a;
  Unp A = normalize(unpack(a));
  uint64_t m = A.m;
  int q = A.q;
  if (q & 1) {
    m <<= 1;
    --q;
  }
  const uint64_t x = m << 28;  // [2^51, 2^53)
  // Digit-by-digit square root, one result bit per step.
  uint64_t rem = 0, root = 0;
  for (int i = 26; i >= 0; --i) {
    rem = (rem << 2) | ((x >> (2 * i)) & 3u);
    const uint64_t trial = (root << 2) | 1u;
    if (rem >= trial) {
      rem -= trial;
      root = (root << 1) | 1u;
    } else {
      root <<= 1;
    }
  }
  return round_pack(false, (q - 28) / 2 - 1, (root << 1) | (rem != 0));
}

bool le_square(uint32_t s, uint32_t m) {
  if (is_nan(s)) return false;
  if (is_inf(s)) return false;
  if (is_zero(s)) return true;
  const Unp S = normalize(unpack(s));
  const Unp M = normalize(unpack(m));
  uint64_t m2 = uint64_t(M.m) * M.m;  // [2^46, 2^48)
  int q2 = 2 * M.q;
  if (!(m2 >> 47)) {
    m2 <<= 1;
    --q2;
  }
  const uint64_t s48 = uint64_t(S.m) << 24;
  const int qs = S.q - 24;
  if (qs != q2) return qs < q2;
  return s48 <= m2;
}

}  // namespace sf

bool ray_to_fixed(uint32_t c, uint32_t scale, unsigned frac_w, int64_t* fixed) {
  if (!sf::is_finite(c) || !sf::is_finite(scale)) return false;
  const uint32_t ec = (c >> 23) & 0xffu, es = (scale >> 23) & 0xffu;
  const uint64_t mc = ec ? ((c & 0x7fffffu) | 0x800000u) : (c & 0x7fffffu);
  const uint64_t ms = es ? ((scale & 0x7fffffu) | 0x800000u) : (scale & 0x7fffffu);
  const int k = (static_cast<int>(ec ? ec : 1) - 150) + (static_cast<int>(es ? es : 1) - 150) +
                static_cast<int>(frac_w);
  const bool neg = ((c ^ scale) >> 31) != 0;
  const uint64_t prod = mc * ms;  // value * 2^frac_w = prod * 2^k
  const u128 lim = u128(1) << (15 + frac_w);
  u128 q = 0;
  bool st = false;
  if (prod == 0) {
    *fixed = 0;
    return true;
  }
  if (k >= 0) {
    if (k > static_cast<int>(16 + frac_w)) return false;
    q = u128(prod) << k;
  } else if (-k >= 64) {
    q = 0;
    st = true;
  } else {
    q = prod >> -k;
    st = (prod & ((uint64_t(1) << -k) - 1)) != 0;
  }
  if (!neg) {
    if (q >= lim) return false;
    *fixed = static_cast<int64_t>(q);
  } else {
    q += st ? 1 : 0;
    if (q > lim) return false;
    *fixed = -static_cast<int64_t>(q);
  }
  return true;
}

bool ray_max_range(const uint32_t origin[3], const uint32_t p[3], uint32_t max_range, uint32_t end[3]) {
  for (int i = 0; i < 3; ++i) end[i] = p[i];
  // No limit: m <= 0 (either zero), NaN, +Inf (|p - o| <= +Inf always holds in OctoMap).
  if (sf::is_nan(max_range) || (max_range >> 31) || (max_range & 0x7fffffffu) == 0 || sf::is_inf(max_range))
    return false;
  uint32_t d[3];
  for (int i = 0; i < 3; ++i) d[i] = sf::sub(p[i], origin[i]);  // point3d p - origin
  // Vector3::norm_sq(): x*x + y*y + z*z in float; norm() <= maxrange <=> norm_sq <= m^2
  const uint32_t n2 = sf::add(sf::add(sf::mul(d[0], d[0]), sf::mul(d[1], d[1])), sf::mul(d[2], d[2]));
  if (sf::le_square(n2, max_range)) return false;
  // normalized(): len = (float)sqrt((double)norm_sq) = correctly rounded float sqrt; d /= len
  const uint32_t len = sf::sqrt(n2);
  for (int i = 0; i < 3; ++i) {
    const uint32_t dir = sf::div(d[i], len);
    end[i] = sf::add(origin[i], sf::mul(dir, max_range));  // origin + direction * (float)maxrange
  }
  return true;
}

RayCasterModel::RayCasterModel(unsigned frac_w, TieRule tie) : frac_w_(frac_w), tie_(tie) {
  if (frac_w < kRayFracWMin || frac_w > kRayFracWMax)
    throw std::invalid_argument("RayCasterModel: frac_w must be " + std::to_string(kRayFracWMin) + ".." +
                                std::to_string(kRayFracWMax));
}

RayResult RayCasterModel::cast(const RayConfig& cfg, const RayPoint& pt, std::vector<RayVoxel>* out,
                               RayInfo* info) {
  RayInfo local;
  RayInfo& inf = info ? *info : local;
  inf = RayInfo{};
  ++cnt_.points;
  auto reject = [&](RayResult r) {
    inf.result = r;
    if (r == RayResult::kRejectNan) ++cnt_.rej_nan;
    else ++cnt_.rej_range;
    return r;
  };
  for (int i = 0; i < 3; ++i)
    if (!sf::is_finite(pt.p[i]) || !sf::is_finite(cfg.origin[i])) return reject(RayResult::kRejectNan);
  const unsigned F = frac_w_;
  int64_t uo[3], ue[3];
  for (int i = 0; i < 3; ++i)
    if (!ray_to_fixed(cfg.origin[i], cfg.scale, F, &uo[i])) return reject(RayResult::kRejectRange);
  uint32_t end[3];
  const bool truncated = ray_max_range(cfg.origin, pt.p, cfg.max_range, end);
  for (int i = 0; i < 3; ++i) inf.end[i] = end[i];
  inf.truncated = truncated;
  for (int i = 0; i < 3; ++i)
    if (!ray_to_fixed(end[i], cfg.scale, F, &ue[i])) return reject(RayResult::kRejectRange);

  inf.result = RayResult::kCast;
  ++cnt_.rays;
  if (truncated) ++cnt_.truncated;
  uint16_t ko[3], ke[3];
  for (int i = 0; i < 3; ++i) {
    ko[i] = ray_fixed_key(uo[i], F);
    ke[i] = ray_fixed_key(ue[i], F);
    inf.origin_fixed[i] = uo[i];
    inf.end_fixed[i] = ue[i];
  }
  inf.origin_key = Key{ko[0], ko[1], ko[2]};
  inf.end_key = Key{ke[0], ke[1], ke[2]};
  auto emit = [&](const uint16_t k[3], bool hit) {
    if (out) out->push_back(RayVoxel{Key{k[0], k[1], k[2]}, hit});
    if (hit) ++cnt_.hits;
    else {
      ++cnt_.misses;
      ++inf.misses;
    }
  };

  if (!(ko[0] == ke[0] && ko[1] == ke[1] && ko[2] == ke[2])) {
    // Exact DDA set-up: t_i = T_i / D with D = prod |d_j| (zero axes counted as 1, never step).
    u128 delta[3], dp[3];
    int step[3];
    bool zero[3];
    for (int i = 0; i < 3; ++i) {
      const int64_t d = ue[i] - uo[i];
      step[i] = (d > 0) - (d < 0);
      delta[i] = static_cast<u128>(d < 0 ? -d : d);
      zero[i] = d == 0;
      dp[i] = zero[i] ? 1 : delta[i];
    }
    const u128 one = u128(1) << F;
    u128 inc[3], t[3];
    for (int i = 0; i < 3; ++i) {
      const u128 prod_others = dp[(i + 1) % 3] * dp[(i + 2) % 3];
      const u128 frac = static_cast<u128>(static_cast<uint64_t>(uo[i]) & (uint64_t(one) - 1));
      const u128 n = step[i] > 0 ? one - frac : frac;  // distance to the first border (voxels << F)
      t[i] = n * prod_others;
      inc[i] = prod_others << F;
    }
    const u128 dd = dp[0] * dp[1] * dp[2];
    // pri[a][b]: on equal T, axis a crosses before axis b (a != b); static per ray.
    bool pri[3][3] = {};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        switch (tie_) {
          case TieRule::kLargerDeltaFirst: pri[a][b] = delta[a] != delta[b] ? delta[a] > delta[b] : a > b; break;
          case TieRule::kSmallerDeltaFirst: pri[a][b] = delta[a] != delta[b] ? delta[a] < delta[b] : a > b; break;
          default: pri[a][b] = a > b; break;
        }
      }
    // A zero axis never crosses: its T is the largest value (a crossing T stays below 2^127).
    for (int i = 0; i < 3; ++i)
      if (zero[i]) {
        t[i] = ~u128(0);
        inc[i] = 0;
      }
    auto before = [&](int a, int b) { return (t[a] < t[b]) | (pri[a][b] & (t[a] == t[b])); };
    // The axis that crosses next (OctoMap's if/else on tMax with the tie rule above).
    auto argmin = [&] {
      if (before(0, 1)) return before(0, 2) ? 0 : 2;
      return before(1, 2) ? 1 : 2;
    };
    uint16_t cur[3] = {ko[0], ko[1], ko[2]};
    emit(cur, false);  // the origin voxel, unconditionally (OctoMap: ray.addKey(key_origin))
    int sel = argmin();
    for (;;) {
      cur[sel] = static_cast<uint16_t>(cur[sel] + step[sel]);
      t[sel] += inc[sel];
      if (cur[0] == ke[0] && cur[1] == ke[1] && cur[2] == ke[2]) break;
      // Overshoot guard (OctoMap: min(tMax) > length): the new voxel's exit is beyond the end.
      sel = argmin();
      if (t[sel] > dd) break;
      emit(cur, false);
    }
  }
  if (!truncated) emit(ke, true);
  return RayResult::kCast;
}

}  // namespace omu
