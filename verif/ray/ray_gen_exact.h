// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Ray generators by category for any resolution (test_ray_exact): the categories of ray_gen.h
// (random, axis-aligned, diagonal, near-tie, max range, short, long, reject) with borders and
// corners placed at multiples of the resolution (ray_gen.h's border_coord only knows 0.2, 0.1
// and 0.05 m), plus origins on a voxel corner (a sensor at 0,0,0), rays near OctoMap's KeyRay
// limit, and max ranges that are not float32 values or sit on the ray's own double norm.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "ray_gen.h"  // Rng, uni, random_dir, ulps

namespace omu::raytest::exact_gen {

enum class Cat {
  kRandom,
  kAxis,
  kDiagonal,
  kNearTie,
  kCornerOrigin,
  kMaxRange,
  kShort,
  kLong,
  kNearLimit,
  kReject
};

struct CatSpec {
  Cat cat;
  const char* name;
  double share;  // of the rays per resolution (kNearLimit: a fixed count, see near_limit_rays)
};

inline const CatSpec kCats[] = {
    {Cat::kRandom, "random", 0.25},
    {Cat::kAxis, "axis-aligned", 0.10},
    {Cat::kDiagonal, "diagonal-45", 0.10},
    {Cat::kNearTie, "near-tie (borders/corners)", 0.20},
    {Cat::kCornerOrigin, "origin on a corner", 0.06},
    {Cat::kMaxRange, "max range", 0.13},
    {Cat::kShort, "short (same/adjacent voxel)", 0.08},
    {Cat::kLong, "long (>= 100 m)", 0.04},
    {Cat::kNearLimit, "KeyRay limit (~1e5 keys)", 0.0},
    {Cat::kReject, "reject (NaN/Inf/range)", 0.04},
};

// Rays of the KeyRay-limit category per resolution (each walks ~100,000 voxels).
inline uint64_t near_limit_rays(uint64_t rays_per_res) { return std::max<uint64_t>(2, rays_per_res / 2000); }

// Half-width of the key range in metres: keys cover [-32768 res, 32768 res).
inline double key_range(double res) { return 32768.0 * res; }

// A coordinate on (or within 2 ulps of) a voxel border k * res, k in [lo/res, hi/res].
inline float border(Rng& r, double res, double lo, double hi) {
  const long n = std::uniform_int_distribution<long>(long(std::ceil(lo / res)), long(std::floor(hi / res)))(r);
  float c = static_cast<float>(double(n) * res);
  if (r() & 1) c = ulps(c, int(r() % 5) - 2);
  return c;
}

// A float with few significant bits (exact sums and differences with border values).
inline float coarse(Rng& r, double lo, double hi) { return float(std::floor(uni(r, lo, hi) * 64.0f) / 64.0f); }

// Fills o, p and the max range (<= 0: none) of one ray of category c at resolution res.
inline void make_ray(Cat c, Rng& r, double res, float o[3], float p[3], double* mr) {
  *mr = -1.0;
  const double R = key_range(res);
  const double box = std::min(100.0, 0.45 * R);  // random origins and ends stay in range
  float d[3];
  switch (c) {
    case Cat::kRandom: {
      for (int i = 0; i < 3; ++i) o[i] = uni(r, -box, box);
      random_dir(r, d);
      const float len = uni(r, 0, box);
      for (int i = 0; i < 3; ++i) p[i] = o[i] + d[i] * len;
      break;
    }
    case Cat::kAxis: {
      for (int i = 0; i < 3; ++i) o[i] = (r() % 4 == 0) ? border(r, res, -box, box) : uni(r, -box, box);
      for (int i = 0; i < 3; ++i) p[i] = o[i];
      const int ax = int(r() % 3);
      if (r() % 4 == 0) {  // in an axis plane
        for (int i = 0; i < 3; ++i)
          if (i != ax) p[i] = o[i] + uni(r, -0.7 * box, 0.7 * box);
      } else {
        p[ax] = o[ax] + uni(r, -box, box);
        if (r() % 4 == 0) p[ax] = border(r, res, -box, box);
      }
      break;
    }
    case Cat::kDiagonal: {
      const bool grid = r() & 1;  // equal |d| on the axes, exactly
      for (int i = 0; i < 3; ++i) o[i] = grid ? coarse(r, -box, box) : uni(r, -box, box);
      float a = uni(r, 0, 0.6 * box);
      if (grid) a = coarse(r, 0, 0.6 * box);
      const int kind = int(r() % 3);  // 0: 3 axes, 1/2: 2 axes (third constant / random)
      const int skip = int(r() % 3);
      for (int i = 0; i < 3; ++i) {
        const float s = (r() & 1) ? 1.0f : -1.0f;
        p[i] = o[i] + s * a;
        if (kind != 0 && i == skip) p[i] = kind == 1 ? o[i] : o[i] + uni(r, -0.6 * box, 0.6 * box);
      }
      break;
    }
    case Cat::kNearTie: {
      const double b = std::min(50.0, 0.45 * R);
      const int kind = int(r() % 6);
      if (kind == 4) {  // through a voxel corner or edge: o = c + v, p = c - v
        float cc[3], v[3];
        for (int i = 0; i < 3; ++i) {
          cc[i] = border(r, res, -b, b);
          v[i] = coarse(r, -0.6 * b, 0.6 * b);
        }
        if (r() & 1) v[int(r() % 3)] = uni(r, -0.6 * b, 0.6 * b);  // an edge, not a corner
        for (int i = 0; i < 3; ++i) {
          o[i] = cc[i] + v[i];
          p[i] = cc[i] - v[i];
        }
        break;
      }
      if (kind == 5) {  // end on a border plane crossing: a multiple of res along the ray
        for (int i = 0; i < 3; ++i) o[i] = uni(r, -b, b);
        const int ax = int(r() % 3);
        const float target = border(r, res, -b, b);
        random_dir(r, d);
        const float tt = (target - o[ax]) / (std::fabs(d[ax]) > 1e-3f ? d[ax] : 1e-3f);
        for (int i = 0; i < 3; ++i) p[i] = o[i] + d[i] * tt;
        p[ax] = target;
        break;
      }
      for (int i = 0; i < 3; ++i) {
        o[i] = (kind == 0 || kind == 1) ? border(r, res, -b, b) : uni(r, -b, b);
        p[i] = (kind == 0 || kind == 2) ? border(r, res, -b, b) : uni(r, -b, b);
      }
      if (kind == 3) {  // some coordinates on borders
        for (int i = 0; i < 3; ++i) {
          if (r() & 1) o[i] = border(r, res, -b, b);
          if (r() & 1) p[i] = border(r, res, -b, b);
        }
      }
      break;
    }
    case Cat::kCornerOrigin: {  // a sensor on a voxel corner (scan.dat's is at 0,0,0)
      const bool zero = r() & 1;
      for (int i = 0; i < 3; ++i) o[i] = zero ? 0.0f : static_cast<float>(double(int(r() % 41) - 20) * res);
      random_dir(r, d);
      if (r() % 4 == 0) d[int(r() % 3)] = 0.0f;  // in a border plane through the corner
      const float len = uni(r, 0, std::min(30.0, 0.4 * R));
      for (int i = 0; i < 3; ++i) p[i] = o[i] + d[i] * len;
      break;
    }
    case Cat::kMaxRange: {
      for (int i = 0; i < 3; ++i) o[i] = uni(r, -box, box);
      random_dir(r, d);
      *mr = 30.0;
      float len = uni(r, 0, std::min(100.0, 0.8 * R));
      const int kind = int(r() % 10);
      if (kind == 0) len = ulps(30.0f, int(r() % 33) - 16);  // |p - o| within ulps of 30 m
      if (kind == 1 || kind == 2) *mr = std::uniform_real_distribution<double>(0.1, 60.0)(r);  // not a float
      for (int i = 0; i < 3; ++i) p[i] = o[i] + d[i] * len;
      if (kind == 3 || kind == 4) {
        // max range on the double norm of this very ray, or one double either side
        const float dx = p[0] - o[0], dy = p[1] - o[1], dz = p[2] - o[2];
        const float n2 = dx * dx + dy * dy + dz * dz;
        double n = std::sqrt(double(n2));
        const int k = int(r() % 3) - 1;
        if (k < 0) n = std::nextafter(n, 0.0);
        if (k > 0) n = std::nextafter(n, 1e300);
        *mr = n > 0 ? n : 1.0;
      }
      break;
    }
    case Cat::kShort: {
      for (int i = 0; i < 3; ++i) o[i] = (r() % 3 == 0) ? border(r, res, -box, box) : uni(r, -box, box);
      const int kind = int(r() % 4);
      for (int i = 0; i < 3; ++i) {
        p[i] = kind == 0 ? o[i] : o[i] + uni(r, -1.5 * res, 1.5 * res);
        if (kind == 1) p[i] = ulps(o[i], int(r() % 9) - 4);
      }
      break;
    }
    case Cat::kLong: {
      const double lb = std::min(2000.0, 0.9 * R);
      for (int i = 0; i < 3; ++i) o[i] = uni(r, -0.45 * lb, 0.45 * lb);
      random_dir(r, d);
      const float len = uni(r, std::min(100.0, 0.5 * lb), lb);
      for (int i = 0; i < 3; ++i) p[i] = o[i] + d[i] * len;
      if (r() % 4 == 0) *mr = std::uniform_real_distribution<double>(50.0, 1500.0)(r);
      break;
    }
    case Cat::kNearLimit: {
      // L1 length in voxels around OctoMap's limit: from near one corner of the key cube.
      const double target = std::uniform_real_distribution<double>(99993.0, 100003.0)(r);
      for (int i = 0; i < 3; ++i) d[i] = uni(r, 0.35, 1.0) * ((r() & 1) ? 1.0f : -1.0f);
      double l1 = 0;
      for (int i = 0; i < 3; ++i) l1 += std::fabs(d[i]);
      for (int i = 0; i < 3; ++i) {
        o[i] = static_cast<float>(-std::copysign(0.9 * R, d[i]) + uni(r, -0.01 * R, 0.01 * R));
        p[i] = o[i] + static_cast<float>(d[i] / l1 * target * res);
      }
      break;
    }
    case Cat::kReject: {
      for (int i = 0; i < 3; ++i) o[i] = uni(r, -box, box);
      for (int i = 0; i < 3; ++i) p[i] = uni(r, -box, box);
      const float lim = static_cast<float>(R);  // first coordinate outside the key range
      const int kind = int(r() % 9);
      const int ax = int(r() % 3);
      const float specials[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                -std::numeric_limits<float>::infinity()};
      const float edge = (r() & 1) ? lim : -lim;
      switch (kind) {
        case 0: p[ax] = specials[r() % 3]; break;
        case 1: o[ax] = specials[r() % 3]; break;
        case 2:  // end at the key 0 / 65535 edge
          p[ax] = ulps(edge, int(r() % 7) - 3);
          o[ax] = edge - std::copysign(uni(r, 0, std::min(60.0, 0.5 * R)), edge);
          break;
        case 3:  // origin at the edge
          o[ax] = ulps(edge, int(r() % 7) - 3);
          p[ax] = edge - std::copysign(uni(r, 0, std::min(60.0, 0.5 * R)), edge);
          break;
        case 4: p[ax] = uni(r, -1e30, 1e30); break;
        case 5: p[ax] = uni(r, -1e30, 1e30); *mr = 30.0; break;                    // beyond: truncated
        case 6: p[ax] = (r() & 1) ? 3.4e38f : -3.4e38f; *mr = 30.0; break;         // float overflow
        case 7: p[ax] = uni(r, -1e5, 1e5); *mr = uni(r, 1, 100); break;
        default: o[ax] = ulps(edge, int(r() % 7) - 3); p[ax] = o[ax]; break;
      }
      break;
    }
  }
}

}  // namespace omu::raytest::exact_gen
