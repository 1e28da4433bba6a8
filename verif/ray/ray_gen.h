// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Random ray generators by category, shared by test_ray_vs_octomap (model vs OctoMap) and
// test_ray_caster (RTL vs model): random directions, axis-aligned, 45-degree diagonals,
// near-ties (end points and origins on voxel borders and corners, rays through corners),
// max range, short, long and rejected points (NaN/Inf, key range, float overflow).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "omu/model/ray_model.h"

namespace omu::raytest {

using Rng = std::mt19937_64;

inline float uni(Rng& r, double a, double b) { return static_cast<float>(std::uniform_real_distribution<double>(a, b)(r)); }

inline void random_dir(Rng& r, float d[3]) {
  std::normal_distribution<double> n(0.0, 1.0);
  double v[3], l = 0;
  do {
    l = 0;
    for (double& x : v) {
      x = n(r);
      l += x * x;
    }
  } while (l < 1e-12);
  l = std::sqrt(l);
  for (int i = 0; i < 3; ++i) d[i] = static_cast<float>(v[i] / l);
}

inline float ulps(float x, int k) {
  const uint32_t u = f32_bits(x);
  if (x == 0.0f) return k == 0 ? x : (k > 0 ? f32_from_bits(uint32_t(k)) : -f32_from_bits(uint32_t(-k)));
  const bool neg = u >> 31;
  int64_t m = u & 0x7fffffff;
  m += neg ? -k : k;
  if (m < 0) m = 0;
  return f32_from_bits(static_cast<uint32_t>(m) | (neg ? 0x80000000u : 0u));
}

// Coordinates on a voxel border (exact for scale in {5, 10, 20}: multiples of 1, 1/2, 1/4 m),
// nudged by 0..2 ulps half of the time.
inline float border_coord(Rng& r, float scale, double lo, double hi) {
  const double step = scale == 5.0f ? 1.0 : scale == 10.0f ? 0.5 : 0.25;
  const long n = std::uniform_int_distribution<long>(long(lo / step), long(hi / step))(r);
  float c = static_cast<float>(n * step);
  if (r() & 1) c = ulps(c, int(r() % 5) - 2);
  return c;
}

enum class Cat { kRandom, kAxis, kDiagonal, kNearTie, kMaxRange, kShort, kLong, kReject };

struct CatSpec {
  Cat cat;
  const char* name;
  double share;  // of OMU_RAY_RAYS
};

inline const CatSpec kCats[] = {
    {Cat::kRandom, "random", 0.30},        {Cat::kAxis, "axis-aligned", 0.10},
    {Cat::kDiagonal, "diagonal-45", 0.10}, {Cat::kNearTie, "near-tie (borders/corners)", 0.20},
    {Cat::kMaxRange, "max-range 30 m", 0.15}, {Cat::kShort, "short (same/adjacent voxel)", 0.10},
    {Cat::kLong, "long 100..2000 m", 0.005}, {Cat::kReject, "reject (NaN/Inf/range)", 0.045},
};

// Fills o, p, max range (0 = none) for one ray of category c.
inline void make_ray(Cat c, Rng& r, float scale, float o[3], float p[3], float* mr) {
  *mr = 0.0f;
  float d[3];
  switch (c) {
    case Cat::kRandom: {
      for (int i_ = 0; i_ < 3; ++i_) o[i_] = uni(r, -100, 100);
      random_dir(r, d);
      const float len = uni(r, 0, 100);
      for (int i = 0; i < 3; ++i) p[i] = o[i] + d[i] * len;
      break;
    }
    case Cat::kAxis: {
      for (int i_ = 0; i_ < 3; ++i_) o[i_] = uni(r, -100, 100);
      for (int i = 0; i < 3; ++i) p[i] = o[i];
      const int ax = int(r() % 3);
      const float len = uni(r, 0, 100) * ((r() & 1) ? 1.0f : -1.0f);
      if (r() % 4 == 0) {  // in an axis plane: one coordinate constant, the others random
        for (int i = 0; i < 3; ++i)
          if (i != ax) p[i] = o[i] + uni(r, -70, 70);
      } else {
        p[ax] = o[ax] + len;
      }
      break;
    }
    case Cat::kDiagonal: {
      const bool grid = r() & 1;  // exact: equal |d| on the axes
      for (int i_ = 0; i_ < 3; ++i_) o[i_] = grid ? float(std::floor(uni(r, -100, 100) * 1024.0f) / 1024.0f) : uni(r, -100, 100);
      float a = uni(r, 0, 60);
      if (grid) a = float(std::floor(a * 1024.0f) / 1024.0f);
      const int kind = int(r() % 3);  // 0: 3 axes, 1/2: 2 axes (third constant / random)
      const int skip = int(r() % 3);
      for (int i = 0; i < 3; ++i) {
        const float s = (r() & 1) ? 1.0f : -1.0f;
        p[i] = o[i] + s * a;
        if (kind != 0 && i == skip) p[i] = kind == 1 ? o[i] : o[i] + uni(r, -60, 60);
      }
      break;
    }
    case Cat::kNearTie: {
      const int kind = int(r() % 5);
      if (kind == 4) {  // through a voxel corner/edge in the middle: o = c + v, p = c - v (exact)
        float cc[3], v[3];
        for (int i = 0; i < 3; ++i) {
          cc[i] = border_coord(r, scale, -50, 50);
          v[i] = float(std::floor(uni(r, -30, 30) * 64.0f) / 64.0f);
        }
        if (r() & 1) v[int(r() % 3)] = uni(r, -30, 30);  // an edge, not a corner
        for (int i = 0; i < 3; ++i) {
          o[i] = cc[i] + v[i];
          p[i] = cc[i] - v[i];
        }
        break;
      }
      for (int i = 0; i < 3; ++i) {
        o[i] = (kind == 0 || kind == 1) ? border_coord(r, scale, -50, 50) : uni(r, -50, 50);
        p[i] = (kind == 0 || kind == 2) ? border_coord(r, scale, -50, 50) : uni(r, -50, 50);
      }
      if (kind == 3) {  // a few coordinates on borders, the others random
        for (int i = 0; i < 3; ++i) {
          if (r() & 1) o[i] = border_coord(r, scale, -50, 50);
          if (r() & 1) p[i] = border_coord(r, scale, -50, 50);
        }
      }
      break;
    }
    case Cat::kMaxRange: {
      for (int i_ = 0; i_ < 3; ++i_) o[i_] = uni(r, -100, 100);
      random_dir(r, d);
      *mr = 30.0f;
      float len = uni(r, 0, 100);
      const int kind = int(r() % 10);
      if (kind == 0) len = ulps(30.0f, int(r() % 33) - 16);  // |p - o| within ulps of max range
      if (kind == 1) *mr = uni(r, 0.1, 60);                   // other limits
      for (int i = 0; i < 3; ++i) p[i] = o[i] + d[i] * len;
      break;
    }
    case Cat::kShort: {
      for (int i_ = 0; i_ < 3; ++i_) o[i_] = uni(r, -100, 100);
      const int kind = int(r() % 4);
      for (int i = 0; i < 3; ++i) {
        p[i] = kind == 0 ? o[i] : o[i] + uni(r, -0.3, 0.3);
        if (kind == 1) p[i] = ulps(o[i], int(r() % 9) - 4);
      }
      break;
    }
    case Cat::kLong: {
      for (int i_ = 0; i_ < 3; ++i_) o[i_] = uni(r, -2000, 2000);
      random_dir(r, d);
      const float len = uni(r, 100, 2000);
      for (int i = 0; i < 3; ++i) p[i] = o[i] + d[i] * len;
      if (r() % 4 == 0) *mr = uni(r, 50, 1500);
      break;
    }
    case Cat::kReject: {
      for (int i_ = 0; i_ < 3; ++i_) o[i_] = uni(r, -100, 100);
      for (int i_ = 0; i_ < 3; ++i_) p[i_] = uni(r, -100, 100);
      const float lim = 32768.0f / scale;  // first coordinate outside the key range
      const int kind = int(r() % 9);
      const int ax = int(r() % 3);
      const float specials[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                -std::numeric_limits<float>::infinity()};
      const float edge = (r() & 1) ? lim : -lim;
      switch (kind) {
        case 0: p[ax] = specials[r() % 3]; break;
        case 1: o[ax] = specials[r() % 3]; break;
        case 2:  // end at the key 0 / 65535 edge (origin nearby: short rays)
          p[ax] = ulps(edge, int(r() % 7) - 3);
          o[ax] = edge - std::copysign(uni(r, 0, 60), edge);
          break;
        case 3:  // origin at the edge
          o[ax] = ulps(edge, int(r() % 7) - 3);
          p[ax] = edge - std::copysign(uni(r, 0, 60), edge);
          break;
        case 4: p[ax] = uni(r, -1e30, 1e30); break;
        case 5: p[ax] = uni(r, -1e30, 1e30); *mr = 30.0f; break;  // beyond: truncated, cast
        case 6: p[ax] = (r() & 1) ? 3.4e38f : -3.4e38f; *mr = 30.0f; break;  // float overflow
        case 7: p[ax] = uni(r, -1e5, 1e5); *mr = uni(r, 1, 100); break;
        default: o[ax] = ulps(edge, int(r() % 7) - 3); p[ax] = o[ax]; break;
      }
      break;
    }
  }
}


// Random float32 bit patterns biased towards the interesting classes.
inline uint32_t rand_f32(Rng& r) {
  const unsigned kind = r() % 16;
  const uint32_t s = (r() & 1) ? 0x80000000u : 0u;
  const uint32_t f = r() & 0x7fffffu;
  switch (kind) {
    case 0: return s | f;                                  // subnormal
    case 1: return s;                                      // zero
    case 2: return s | 0x7f800000u;                        // Inf
    case 3: return s | 0x7f800000u | (f | 1);              // NaN
    case 4: return s | (uint32_t(254 - r() % 4) << 23) | f;  // near overflow
    case 5: return s | (uint32_t(1 + r() % 4) << 23) | f;    // near underflow
    case 6: return s | (uint32_t(127 + int(r() % 7) - 3) << 23) | (r() % 4 == 0 ? 0 : f);  // around 1
    default: return s | (uint32_t(1 + r() % 254) << 23) | f;  // any normal
  }
}

// b close to a in exponent (cancellation and rounding cases of add/sub).
inline uint32_t near_f32(Rng& r, uint32_t a) {
  const int64_t delta = int64_t(r() % 64) - 32;
  int64_t m = int64_t(a & 0x7fffffffu) + ((r() & 1) ? delta : delta << (r() % 24));
  m = std::max<int64_t>(0, std::min<int64_t>(m, 0x7f7fffff));
  return ((r() & 1) ? 0x80000000u : 0u) | uint32_t(m);
}

}  // namespace omu::raytest
