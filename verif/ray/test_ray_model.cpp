// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The pieces of omu::RayCasterModel against the host and OctoMap, one at a time:
//   - the float32 soft-float (add, sub, mul, div, sqrt) against the host FPU, bit for bit,
//     on random operands of every class (normal, subnormal, zero, Inf, NaN, near overflow);
//   - le_square against the double computation OctoMap does (sqrt(double(s)) <= m);
//   - ray_max_range against OctoMap's Vector3 code (norm() <= maxrange, normalized(), new_end);
//   - ray_to_fixed keys against OcTree::coordToKeyChecked at 0.2, 0.1 and 0.05 m;
//   - directed rays (empty, axis, exact corner ties) with the expected key sequences.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <random>
#include <vector>

#include "omu/model/ray_model.h"
#include "ray_gen.h"
#include "tb.h"

using omu::f32_bits;
using omu::f32_from_bits;
namespace sf = omu::sf;

namespace {

using omu::raytest::near_f32;
using omu::raytest::rand_f32;
using Rng = std::mt19937_64;

bool same(uint32_t got, float want) {
  if (std::isnan(want)) return sf::is_nan(got);
  return got == f32_bits(want);
}

TEST(RaySoftFloat, MatchesHostFpu) {
  Rng r(omu::tb::seed(0x5f0001));
  const uint64_t n = 2000000;
  uint64_t bad[5] = {0, 0, 0, 0, 0};
  for (uint64_t i = 0; i < n; ++i) {
    const uint32_t a = rand_f32(r);
    const uint32_t b = (i & 1) ? near_f32(r, a) : rand_f32(r);
    const float fa = f32_from_bits(a), fb = f32_from_bits(b);
    volatile float va = fa, vb = fb;  // keep the host operations at run time
    const float add = va + vb, sub = va - vb, mul = va * vb, div = va / vb;
    const float sq = static_cast<float>(std::sqrt(static_cast<double>(va)));  // OctoMap's (float)sqrt(double)
    const uint32_t got[5] = {sf::add(a, b), sf::sub(a, b), sf::mul(a, b), sf::div(a, b), sf::sqrt(a)};
    const float want[5] = {add, sub, mul, div, sq};
    for (int k = 0; k < 5; ++k) {
      if (!same(got[k], want[k])) {
        if (bad[k]++ < 5)
          ADD_FAILURE() << "op " << k << " a=" << std::hex << a << " b=" << b << " got " << got[k] << " want "
                        << f32_bits(want[k]);
      }
    }
  }
  for (int k = 0; k < 5; ++k) EXPECT_EQ(bad[k], 0u) << "op " << k;
}

TEST(RaySoftFloat, LeSquareMatchesDoubleSqrt) {
  Rng r(omu::tb::seed(0x5f0002));
  for (int i = 0; i < 2000000; ++i) {
    uint32_t m = rand_f32(r) & 0x7fffffffu;
    if (!sf::is_finite(m) || m == 0) m = 0x41f00000u;  // 30.0
    uint32_t s = (i & 1) ? near_f32(r, f32_bits(f32_from_bits(m) * f32_from_bits(m))) & 0x7fffffffu
                         : rand_f32(r) & 0x7fffffffu;
    if (sf::is_nan(s)) s = 0x7f800000u;
    const bool want = std::sqrt(double(f32_from_bits(s))) <= double(f32_from_bits(m));
    ASSERT_EQ(sf::le_square(s, m), want) << std::hex << "s=" << s << " m=" << m;
  }
}

// OctoMap's float code for the max-range rule (OccupancyOcTreeBase::computeUpdate).
bool octomap_beyond(const octomap::point3d& o, const octomap::point3d& p, float m, octomap::point3d* end) {
  *end = p;
  if (!((p - o).norm() <= double(m))) {
    const octomap::point3d direction = (p - o).normalized();
    *end = o + direction * m;
    return true;
  }
  return false;
}

TEST(RayMaxRange, MatchesOctomapFloatCode) {
  Rng r(omu::tb::seed(0x5f0003));
  std::uniform_real_distribution<float> u(-200.0f, 200.0f);
  uint64_t beyond = 0;
  for (int i = 0; i < 1000000; ++i) {
    float o[3], p[3];
    for (int k = 0; k < 3; ++k) {
      o[k] = u(r);
      p[k] = (i % 7 == 0) ? f32_from_bits(rand_f32(r)) : u(r);
      if (!std::isfinite(p[k])) p[k] = 1.0f;
    }
    float m = (i % 3 == 0) ? std::abs(u(r)) + 0.01f : 30.0f;
    if (i % 11 == 0) {  // |p - o| within ulps of m
      const float d = static_cast<float>((p[0] - o[0]) * (p[0] - o[0]));
      m = std::nextafter(std::sqrt(d), (i & 1) ? 1e30f : 0.0f);
      p[1] = o[1];
      p[2] = o[2];
    }
    const uint32_t ob[3] = {f32_bits(o[0]), f32_bits(o[1]), f32_bits(o[2])};
    const uint32_t pb[3] = {f32_bits(p[0]), f32_bits(p[1]), f32_bits(p[2])};
    uint32_t end[3];
    const bool got = omu::ray_max_range(ob, pb, f32_bits(m), end);
    octomap::point3d want_end;
    const bool want = octomap_beyond(octomap::point3d(o[0], o[1], o[2]), octomap::point3d(p[0], p[1], p[2]), m,
                                     &want_end);
    ASSERT_EQ(got, want) << i;
    beyond += got;
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(same(end[k], want_end(k))) << i << " axis " << k;
  }
  std::printf("[ray] max range: 1000000 points, %llu beyond, all decisions and new_end bit-exact\n",
              (unsigned long long)beyond);
}

TEST(RayKeys, MatchCoordToKeyChecked) {
  Rng r(omu::tb::seed(0x5f0004));
  for (double res : {0.2, 0.1, 0.05}) {
    octomap::OcTree tree(res);
    const float scale = static_cast<float>(1.0 / res);
    ASSERT_EQ(double(scale), 1.0 / res);
    const float lim = 32768.0f / scale;
    uint64_t rejected = 0;
    for (int i = 0; i < 2000000; ++i) {
      float c;
      switch (i % 4) {
        case 0: c = std::uniform_real_distribution<float>(-1.1f * lim, 1.1f * lim)(r); break;
        case 1: c = std::nextafter(lim * float(int(r() % 3) - 1), (r() & 1) ? 1e30f : -1e30f); break;
        case 2: c = f32_from_bits(rand_f32(r)); break;
        default: c = static_cast<float>(int64_t(r() % 20000) - 10000) / scale; c = std::nextafter(c, (r() & 1) ? 1e30f : -1e30f); break;
      }
      int64_t fx = 0;
      const bool got = omu::ray_to_fixed(f32_bits(c), f32_bits(scale), omu::kRayFracW, &fx);
      octomap::key_type k = 0;
      const bool want = std::isfinite(c) && tree.coordToKeyChecked(double(c), k);
      ASSERT_EQ(got, want) << "c=" << c << " res " << res;
      if (got) {
        ASSERT_EQ(omu::ray_fixed_key(fx, omu::kRayFracW), k) << "c=" << c << " res " << res;
        // The fixed-point value is floor(c * scale * 2^F).
        const long double exact = std::ldexp(static_cast<long double>(c) * scale, omu::kRayFracW);
        ASSERT_EQ(static_cast<long double>(fx), std::floor(exact)) << "c=" << c;
      } else {
        ++rejected;
      }
    }
    std::printf("[ray] keys at %.2f m: 2000000 coordinates, %llu rejected, all equal to coordToKeyChecked\n", res,
                (unsigned long long)rejected);
  }
}

// Directed rays with hand-checked results.
std::vector<omu::RayVoxel> cast(float ox, float oy, float oz, float px, float py, float pz, float mr = 0.0f,
                                omu::RayResult* res = nullptr) {
  omu::RayCasterModel m;
  omu::RayConfig cfg;
  cfg.origin[0] = f32_bits(ox);
  cfg.origin[1] = f32_bits(oy);
  cfg.origin[2] = f32_bits(oz);
  cfg.max_range = f32_bits(mr);
  omu::RayPoint pt;
  pt.p[0] = f32_bits(px);
  pt.p[1] = f32_bits(py);
  pt.p[2] = f32_bits(pz);
  std::vector<omu::RayVoxel> out;
  const omu::RayResult r = m.cast(cfg, pt, &out);
  if (res) *res = r;
  return out;
}

TEST(RayModel, Directed) {
  const uint16_t c = 32768;
  // Same voxel: only the hit.
  auto v = cast(0.01f, 0.01f, 0.01f, 0.1f, 0.1f, 0.1f);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(v[0].hit);
  EXPECT_TRUE((v[0].key == omu::Key{c, c, c}));
  // Along +x, 1 m at 0.2 m: 5 free voxels from the origin voxel, then the hit at key +5.
  v = cast(0.1f, 0.1f, 0.1f, 1.1f, 0.1f, 0.1f);
  ASSERT_EQ(v.size(), 6u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_FALSE(v[i].hit);
    EXPECT_EQ(v[i].key.x, c + i);
  }
  EXPECT_TRUE(v[5].hit);
  EXPECT_EQ(v[5].key.x, c + 5);
  // Along -y: keys decrease.
  v = cast(0.1f, 0.1f, 0.1f, 0.1f, -0.5f, 0.1f);
  ASSERT_EQ(v.size(), 4u);  // y keys c, c-1, c-2 free, c-3 (-0.5 m * 5 = -2.5) the hit
  EXPECT_EQ(v[1].key.y, c - 1);
  EXPECT_TRUE(v[3].hit);
  EXPECT_EQ(v[3].key.y, c - 3);
  // Exact diagonal through corners, origin on the corner (0,0,0), equal |d|: z, y, x at each
  // corner (OctoMap's order for equal tMax), 3 free voxels per diagonal step.
  v = cast(0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f);
  ASSERT_EQ(v.size(), 3u * 5 + 1);
  EXPECT_TRUE((v[1].key == omu::Key{c, c, uint16_t(c + 1)}));
  EXPECT_TRUE((v[2].key == omu::Key{c, uint16_t(c + 1), uint16_t(c + 1)}));
  EXPECT_TRUE((v[3].key == omu::Key{uint16_t(c + 1), uint16_t(c + 1), uint16_t(c + 1)}));
  // Negative direction from the corner (0,0,0), |dx| > |dy|: the larger |d| first (OctoMap's
  // border offset), so x steps before y at t = 0.
  v = cast(0.0f, 0.0f, 0.0f, -2.0f, -1.0f, 0.05f);
  ASSERT_GE(v.size(), 3u);
  EXPECT_TRUE((v[1].key == omu::Key{uint16_t(c - 1), c, c}));
  EXPECT_TRUE((v[2].key == omu::Key{uint16_t(c - 1), uint16_t(c - 1), c}));
  // Max range: 2 m limit on a 10 m ray along +x: free cells up to 2 m (10 voxels), no hit.
  v = cast(0.1f, 0.1f, 0.1f, 10.1f, 0.1f, 0.1f, 2.0f);
  ASSERT_EQ(v.size(), 10u);
  for (const auto& x : v) EXPECT_FALSE(x.hit);
  // Rejects.
  omu::RayResult res;
  v = cast(0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0, 0, 0.0f, &res);
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(res, omu::RayResult::kRejectNan);
  v = cast(0, 0, 0, 7000.0f, 0, 0, 0.0f, &res);
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(res, omu::RayResult::kRejectRange);
  // A point outside the key range beyond max range is cast up to the limit (OctoMap does).
  v = cast(0.1f, 0.1f, 0.1f, 7000.0f, 0.1f, 0.1f, 1.0f, &res);
  EXPECT_EQ(res, omu::RayResult::kCast);
  EXPECT_EQ(v.size(), 5u);
}

}  // namespace
