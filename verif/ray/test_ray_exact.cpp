// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::exact (harness/include/omu/model/ray_exact.h) against OctoMap 1.9.7 itself, demanding
// equality: the binary64 operations and the walker's integer step against the host FPU; keys
// against coordToKeyChecked and keyToCoord; the max-range decision and new_end against
// OctoMap's Vector3 code; and the key sequence of every ray against computeRayKeys, by
// category at 0.05, 0.1, 0.15, 0.2 and 0.3 m, over a resolution sweep 0.01..1 m, and on every
// ray of the real data sets. Any differing key, ray, reject, truncation, new_end or end key
// fails the test. Prints one table row per category / resolution / data set.
//
// Environment:
//   OMU_SEED=<n>               seed of the random parts (printed)
//   OMU_RAY_EXACT_RAYS=<n>     rays per resolution in the category tests (default 150000;
//                              the bench in docs/ray_exact.md: 4000000)
//   OMU_RAY_EXACT_SWEEP=<n>    rays per resolution in the sweep (default 1500; bench 40000)
//   OMU_RAY_EXACT_OPS=<n>      operands per binary64 operation (default 1000000)
//   OMU_RAY_EXAMPLES=<n>       differences printed per row (default 3)
//   OMU_DATA=<dir>             the shared data sets; their tests skip (with the reason) when a
//                              file is missing, and fail instead under CI=true
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "omu/model/ray_exact.h"
#include "omu/model/ray_model.h"
#include "omu/ref/octomap_ref.h"
#include "data.h"
#include "ray_gen.h"
#include "ray_gen_exact.h"
#include "tb.h"

using omu::Key;
using omu::f32_bits;
using omu::f32_from_bits;
namespace dp = omu::dp;
namespace ex = omu::exact;
namespace gen = omu::raytest::exact_gen;
using omu::raytest::Rng;

namespace {

uint64_t env_u64(const char* name, uint64_t fallback) {
  const char* v = std::getenv(name);
  return (v && *v) ? std::strtoull(v, nullptr, 0) : fallback;
}

// The five resolutions of the issue: 1/res exact in float32 (0.2, 0.1, 0.05) and not (0.15, 0.3).
const double kRes[] = {0.05, 0.1, 0.15, 0.2, 0.3};

// ---------------------------------------------------------------------------------------------
// Random binary64 / binary32 operands biased towards the interesting classes
// ---------------------------------------------------------------------------------------------
uint64_t rand_f64(Rng& r) {
  const unsigned kind = r() % 16;
  const uint64_t s = (r() & 1) ? dp::kSign : 0;
  const uint64_t f = r() & dp::kFracMask;
  switch (kind) {
    case 0: return s | f;                                                             // subnormal
    case 1: return s;                                                                 // zero
    case 2: return s | dp::kInf;                                                      // Inf
    case 3: return s | dp::kInf | (f | 1);                                            // NaN
    case 4: return s | (uint64_t(2046 - r() % 4) << 52) | f;                          // near overflow
    case 5: return s | (uint64_t(1 + r() % 4) << 52) | f;                             // near underflow
    case 6: return s | (uint64_t(1023 + int(r() % 41) - 20) << 52) | (r() % 4 ? f : 0);  // around 1
    case 7: return s | (uint64_t(1023 + int(r() % 41) - 20) << 52) | (f & ~((uint64_t(1) << (r() % 53)) - 1));  // few bits
    case 8: return dp::from_f32(static_cast<uint32_t>(r()));                          // a float
    default: return s | (uint64_t(1 + r() % 2046) << 52) | f;                         // any normal
  }
}

// b close to a (cancellation, equal exponents, rounding carries).
uint64_t near_f64(Rng& r, uint64_t a) {
  const int64_t delta = int64_t(r() % 64) - 32;
  int64_t m = int64_t(a & ~dp::kSign) + ((r() & 1) ? delta : delta << (r() % 52));
  m = std::max<int64_t>(0, std::min<int64_t>(m, int64_t(dp::kMax)));
  return ((r() & 1) ? dp::kSign : 0) | uint64_t(m);
}

bool same(uint64_t a, uint64_t b) { return a == b || (dp::is_nan(a) && dp::is_nan(b)); }
bool same32(uint32_t a, uint32_t b) { return a == b || (omu::sf::is_nan(a) && omu::sf::is_nan(b)); }

TEST(RayExact, Float64OpsEqualHostFpu) {
  const uint64_t seed = omu::tb::seed(0xe0a1);
  const uint64_t n = env_u64("OMU_RAY_EXACT_OPS", 1000000);
  Rng r(seed);
  uint64_t bad[9] = {0};
  for (uint64_t i = 0; i < n; ++i) {
    const uint64_t a = rand_f64(r);
    const uint64_t b = (r() & 1) ? near_f64(r, a) : rand_f64(r);
    const double x = dp::value(a), y = dp::value(b);
    bad[0] += !same(dp::add(a, b), dp::bits(x + y));
    bad[1] += !same(dp::sub(a, b), dp::bits(x - y));
    bad[2] += !same(dp::mul(a, b), dp::bits(x * y));
    bad[3] += !same(dp::div(a, b), dp::bits(x / y));
    bad[4] += !same(dp::sqrt(a), dp::bits(std::sqrt(x)));
    bad[5] += !same32(dp::to_f32(a), f32_bits(static_cast<float>(x)));
    const uint32_t f = static_cast<uint32_t>(r());
    bad[6] += !same(dp::from_f32(f), dp::bits(static_cast<double>(f32_from_bits(f))));
    const int32_t k = static_cast<int32_t>(r());
    bad[7] += dp::from_i32(k) != dp::bits(static_cast<double>(k));
    // (float)sqrt((double)x) == the float32 sqrt (omu::sf, the RTL's unit) for x >= 0
    const uint32_t x32 = static_cast<uint32_t>(r()) & 0x7fffffffu;
    bad[8] += !same32(omu::sf::sqrt(x32), dp::to_f32(dp::sqrt(dp::from_f32(x32))));
    bad[8] += !same32(omu::sf::sqrt(x32), f32_bits(static_cast<float>(std::sqrt(double(f32_from_bits(x32))))));
    if (i < 20 && !same(dp::add(a, b), dp::bits(x + y)))
      std::printf("add %016" PRIx64 " + %016" PRIx64 ": %016" PRIx64 " host %016" PRIx64 "\n", a, b, dp::add(a, b),
                  dp::bits(x + y));
  }
  const char* names[] = {"add", "sub", "mul", "div", "sqrt", "to_f32", "from_f32", "from_i32", "f32 sqrt"};
  std::printf("[exact] binary64 ops vs host FPU, seed %" PRIu64 ", %" PRIu64 " operand pairs each:", seed, n);
  for (int i = 0; i < 9; ++i) std::printf(" %s %" PRIu64, names[i], bad[i]);
  std::printf(" mismatches\n");
  for (int i = 0; i < 9; ++i) EXPECT_EQ(bad[i], 0u) << names[i];
}

// The walker's integer step against t + delta on the host, one step and chains of steps.
TEST(RayExact, FastAddEqualsDoubleAdd) {
  const uint64_t seed = omu::tb::seed(0xe0a2);
  const uint64_t n = 4 * env_u64("OMU_RAY_EXACT_OPS", 1000000);
  Rng r(seed);
  uint64_t bad = 0, realign_bad = 0, ties = 0, carries = 0, steps = 0;
  for (uint64_t i = 0; i < n; ++i) {
    // delta: a positive normal, often with few significant bits (ties), sometimes 0
    const unsigned ed = 1 + unsigned(r() % 2000);
    uint64_t fd = r() & dp::kFracMask;
    if (r() % 3 == 0) fd &= ~((uint64_t(1) << (r() % 53)) - 1);
    uint64_t delta = (uint64_t(ed) << 52) | fd;
    if (r() % 64 == 0) delta = 0;
    // t: at or above delta's binade, significand random / near the top / near the bottom
    const unsigned k = (r() % 4 == 0) ? unsigned(r() % 70) : unsigned(r() % 6);
    const unsigned et = std::min(2045u, ed + k);
    uint64_t ft = r() & dp::kFracMask;
    if (r() % 4 == 0) ft = dp::kFracMask - (r() % 1024);
    if (r() % 8 == 0) ft = r() % 1024;
    uint64_t t = (uint64_t(et) << 52) | ft;
    ASSERT_TRUE(ex::fast_ok(t, delta));
    ex::Aligned a = ex::align(delta, dp::exp_field(t));
    const unsigned chain = (r() % 16 == 0) ? 200 : 1;
    for (unsigned j = 0; j < chain; ++j) {
      bool carry = false, tie = false;
      const uint64_t got = ex::fast_add(t, &a, &carry, &tie);
      const uint64_t want = dp::bits(dp::value(t) + dp::value(delta));
      ++steps;
      ties += tie;
      carries += carry;
      if (got != want) {
        if (bad < 5)
          std::printf("fast_add %016" PRIx64 " + %016" PRIx64 ": %016" PRIx64 " host %016" PRIx64 "\n", t, delta, got,
                      want);
        ++bad;
        break;
      }
      const ex::Aligned b = ex::align(delta, dp::exp_field(want));
      if (a.q != b.q || a.round != b.round || a.sticky != b.sticky) {
        ++realign_bad;
        break;
      }
      t = want;
      if (dp::exp_field(t) >= 2045) break;
    }
  }
  std::printf("[exact] integer step vs host t + delta, seed %" PRIu64 ": %" PRIu64 " steps (%" PRIu64
              " half-way ties, %" PRIu64 " binade carries): %" PRIu64 " wrong sums, %" PRIu64 " wrong realignments\n",
              seed, steps, ties, carries, bad, realign_bad);
  EXPECT_EQ(bad, 0u);
  EXPECT_EQ(realign_bad, 0u);
  EXPECT_GT(ties, steps / 100);  // the half-way case is exercised
  EXPECT_GT(carries, steps / 100);
}

// ---------------------------------------------------------------------------------------------
// Keys and voxel coordinates
// ---------------------------------------------------------------------------------------------
std::vector<double> sweep_resolutions(uint64_t seed) {
  std::vector<double> v;
  for (int k = 1; k <= 100; ++k) v.push_back(k / 100.0);  // 0.01 .. 1.00
  Rng r(seed);
  for (int k = 0; k < 16; ++k) v.push_back(std::uniform_real_distribution<double>(0.01, 1.0)(r));
  return v;
}

TEST(RayExact, KeysEqualCoordToKeyChecked) {
  const uint64_t seed = omu::tb::seed(0xe0a3);
  Rng r(seed);
  std::vector<double> all(std::begin(kRes), std::end(kRes));
  for (double s : sweep_resolutions(seed)) all.push_back(s);
  uint64_t checked = 0, bad = 0, coord_bad = 0, in_range = 0;
  for (double res : all) {
    octomap::OcTree tree(res);
    const ex::Res R = ex::make_res(res);
    ASSERT_EQ(R.factor, dp::bits(1.0 / res));
    ASSERT_EQ(R.half, f32_bits(static_cast<float>(res * 0.5)));
    const uint64_t n = (res == 0.05 || res == 0.1 || res == 0.15 || res == 0.2 || res == 0.3) ? 400000 : 20000;
    const double lim = gen::key_range(res);
    for (uint64_t i = 0; i < n; ++i) {
      float c;
      switch (r() % 6) {
        case 0: c = omu::raytest::uni(r, -1.1 * lim, 1.1 * lim); break;
        case 1: c = gen::border(r, res, -lim, lim); break;  // on / near k * res
        case 2: c = omu::raytest::ulps(static_cast<float>((r() & 1) ? lim : -lim), int(r() % 9) - 4); break;
        case 3: c = f32_from_bits(omu::raytest::rand_f32(r)); break;  // any class
        case 4: c = omu::raytest::ulps(static_cast<float>(double(int64_t(r() % 65536) - 32768) * res),
                                       int(r() % 9) - 4);
                break;
        default: c = omu::raytest::uni(r, -2 * res, 2 * res); break;  // around 0
      }
      octomap::key_type ko = 0;
      uint16_t km = 0;
      const bool okr = tree.coordToKeyChecked(static_cast<double>(c), ko);
      const bool okm = ex::coord_to_key(R, f32_bits(c), &km);
      ++checked;
      in_range += okr;
      if (okr != okm || (okr && ko != km)) {
        if (bad < 5) std::printf("key res %.17g c %.9g (%08x): octomap %d %u model %d %u\n", res, c, f32_bits(c), okr, ko, okm, km);
        ++bad;
      }
    }
    for (uint32_t k = 0; k < 65536; ++k)
      coord_bad += ex::key_to_coord(R, static_cast<uint16_t>(k)) != dp::bits(tree.keyToCoord(static_cast<octomap::key_type>(k)));
  }
  std::printf("[exact] coordToKeyChecked: %zu resolutions, %" PRIu64 " coordinates (%" PRIu64 " in range): %" PRIu64
              " differ; keyToCoord: %zu x 65536 keys: %" PRIu64 " differ\n",
              all.size(), checked, in_range, bad, all.size(), coord_bad);
  EXPECT_EQ(bad, 0u);
  EXPECT_EQ(coord_bad, 0u);
}

// ---------------------------------------------------------------------------------------------
// Max range: insertRay's test and new_end
// ---------------------------------------------------------------------------------------------
TEST(RayExact, MaxRangeEqualsInsertRay) {
  const uint64_t seed = omu::tb::seed(0xe0a4);
  Rng r(seed);
  const uint64_t n = env_u64("OMU_RAY_EXACT_OPS", 1000000);
  uint64_t bad = 0, beyond = 0, on_norm = 0, literal_bad = 0;
  for (uint64_t i = 0; i < n; ++i) {
    float o[3], p[3], d[3];
    for (float& x : o) x = omu::raytest::uni(r, -100, 100);
    omu::raytest::random_dir(r, d);
    const float len = omu::raytest::uni(r, 0, 100);
    for (int k = 0; k < 3; ++k) p[k] = o[k] + d[k] * len;
    if (r() % 16 == 0) p[r() % 3] = f32_from_bits(omu::raytest::rand_f32(r));
    const octomap::point3d po(o[0], o[1], o[2]), pp(p[0], p[1], p[2]);
    const double norm = (pp - po).norm();
    double mr;
    switch (r() % 8) {
      case 0: mr = 30.0; break;
      case 1: mr = std::uniform_real_distribution<double>(0.1, 100.0)(r); break;  // not a float
      case 2: mr = static_cast<float>(std::uniform_real_distribution<double>(0.1, 100.0)(r)); break;
      case 3: mr = std::nextafter(norm, (r() & 1) ? 0.0 : 1e300); ++on_norm; break;
      case 4: mr = norm; ++on_norm; break;
      case 5: mr = static_cast<float>(norm); break;
      case 6: mr = dp::value(rand_f64(r)); break;  // any class: NaN, Inf, 0, negative, tiny
      default: mr = std::uniform_real_distribution<double>(-1.0, 1.0)(r); break;
    }
    // OctoMap (OccupancyOcTreeBase::insertRay)
    const bool ob = (mr > 0) && ((pp - po).norm() > mr);
    octomap::point3d oe = pp;
    if (ob) {
      const octomap::point3d direction = (pp - po).normalized();
      oe = po + direction * static_cast<float>(mr);
    }
    uint32_t ob3[3], pb3[3], me[3];
    for (int k = 0; k < 3; ++k) {
      ob3[k] = f32_bits(o[k]);
      pb3[k] = f32_bits(p[k]);
    }
    const bool mb = ex::max_range(ob3, pb3, ex::make_max_range(dp::bits(mr)), me);
    // the literal form: fl64(sqrt((double)norm_sq)) > m, norm_sq in float
    const uint32_t n2 = f32_bits((p[0] - o[0]) * (p[0] - o[0]) + (p[1] - o[1]) * (p[1] - o[1]) + (p[2] - o[2]) * (p[2] - o[2]));
    literal_bad += (mr > 0 && dp::lt(dp::bits(mr), dp::sqrt(dp::from_f32(n2)))) != ob;
    beyond += ob;
    bool diff = mb != ob;
    for (int k = 0; k < 3; ++k) diff = diff || !same32(me[k], f32_bits(oe(k)));
    if (diff) {
      if (bad < 5) std::printf("max range %.17g o (%g %g %g) p (%g %g %g): octomap %d model %d\n", mr, o[0], o[1], o[2], p[0], p[1], p[2], ob, mb);
      ++bad;
    }
  }
  std::printf("[exact] max range vs insertRay, seed %" PRIu64 ": %" PRIu64 " points (%" PRIu64 " beyond, %" PRIu64
              " with the limit on the ray's double norm or 1 ulp off): %" PRIu64 " differ (literal double sqrt "
              "form: %" PRIu64 ")\n",
              seed, n, beyond, on_norm, bad, literal_bad);
  EXPECT_EQ(bad, 0u);
  EXPECT_EQ(literal_bad, 0u);
}

// ---------------------------------------------------------------------------------------------
// Rays: one point through OctoMap and through the model
// ---------------------------------------------------------------------------------------------
struct Row {
  std::string name;
  uint64_t points = 0;
  uint64_t rejected = 0;     // rejected by both
  uint64_t compared = 0;     // rays cast by both, key sequences compared
  uint64_t truncated = 0;    // of those: beyond max range
  uint64_t limit = 0;        // over OctoMap's KeyRay limit (model kOverLimit)
  uint64_t limit_checked = 0;  // of those: OctoMap's walk run (L1 <= 99,999) and over the limit too
  uint64_t limit_unrun = 0;    // of those: L1 >= 100,000, OctoMap's walk not run (see Checker)
  uint64_t keys = 0;         // keys compared (OctoMap's)
  uint64_t diff_rays = 0, diff_keys = 0;
  uint64_t mismatch = 0;     // reject / truncation / new_end / end key / hit / limit
  ex::WalkStats ws;
  double seconds = 0;
  std::vector<std::string> examples;
  std::vector<uint32_t> walk_cycles;  // per point (0: rejected), for the throughput estimate
  uint64_t updates = 0;               // free keys + hits

  void add(const Row& o) {
    points += o.points;
    rejected += o.rejected;
    compared += o.compared;
    truncated += o.truncated;
    limit += o.limit;
    limit_checked += o.limit_checked;
    limit_unrun += o.limit_unrun;
    keys += o.keys;
    diff_rays += o.diff_rays;
    diff_keys += o.diff_keys;
    mismatch += o.mismatch;
    ws.add(o.ws);
    seconds += o.seconds;
    updates += o.updates;
  }
};

void print_header() {
  std::printf("[exact] %-34s %9s %8s %9s %8s %11s %12s %6s %6s %6s %10s %10s %9s %9s %5s %6s\n", "row", "points",
              "rejected", "compared", "trunc", "limit ok/n", "keys", "dray", "dkey", "mism", "fast", "carry", "tie", "first",
              "slow", "sec");
}

void print_row(const Row& s) {
  char lim[32];
  std::snprintf(lim, sizeof lim, "%" PRIu64 "/%" PRIu64, s.limit_checked, s.limit);
  std::printf("[exact] %-34s %9" PRIu64 " %8" PRIu64 " %9" PRIu64 " %8" PRIu64 " %11s %12" PRIu64 " %6" PRIu64
              " %6" PRIu64 " %6" PRIu64 " %10" PRIu64 " %10" PRIu64 " %9" PRIu64 " %9" PRIu64 " %5" PRIu64 " %6.2f\n",
              s.name.c_str(), s.points, s.rejected, s.compared, s.truncated, lim, s.keys, s.diff_rays, s.diff_keys,
              s.mismatch, s.ws.fast_steps, s.ws.carry_steps, s.ws.tie_steps, s.ws.first_steps, s.ws.slow_steps,
              s.seconds);
  for (const std::string& e : s.examples) std::printf("[exact]   %s\n", e.c_str());
  std::fflush(stdout);
}

void expect_equal(const Row& s) {
  print_row(s);
  EXPECT_EQ(s.diff_rays, 0u) << s.name;
  EXPECT_EQ(s.diff_keys, 0u) << s.name;
  EXPECT_EQ(s.mismatch, 0u) << s.name;
  EXPECT_EQ(s.limit, s.limit_checked + s.limit_unrun) << s.name;
}

Key to_key(const octomap::OcTreeKey& k) { return Key{k[0], k[1], k[2]}; }

// OctoMap's computeRayKeys and coordToKeyChecked as compiled into Debian's liboctomap.so (with
// its assertions on), looked up with dlsym: octomap::OcTree::computeRayKeys called from this
// file would be the header template instantiated here. Non-virtual member functions, called
// with `this` as the first argument (Itanium C++ ABI).
using TreeBase = octomap::OcTreeBaseImpl<octomap::OcTreeNode, octomap::AbstractOccupancyOcTree>;
struct LibOctomap {
  using RayFn = bool (*)(const TreeBase*, const octomap::point3d&, const octomap::point3d&, octomap::KeyRay&);
  using KeyFn = bool (*)(const TreeBase*, double, double, double, octomap::OcTreeKey&);
  RayFn ray = nullptr;
  KeyFn key = nullptr;
  std::string file;
  LibOctomap() {
    void* h = dlopen("liboctomap.so.1.9", RTLD_NOW | RTLD_NOLOAD);
    if (!h) return;
    ray = reinterpret_cast<RayFn>(dlsym(h,
        "_ZNK7octomap14OcTreeBaseImplINS_10OcTreeNodeENS_23AbstractOccupancyOcTreeEE14computeRayKeysERKN8octomath7Vector3ES7_RNS_6KeyRayE"));
    key = reinterpret_cast<KeyFn>(dlsym(h,
        "_ZNK7octomap14OcTreeBaseImplINS_10OcTreeNodeENS_23AbstractOccupancyOcTreeEE17coordToKeyCheckedEdddRNS_9OcTreeKeyE"));
    Dl_info info;
    if (ray && dladdr(reinterpret_cast<void*>(ray), &info) && info.dli_fname) file = info.dli_fname;
  }
};
const LibOctomap& lib_octomap() {
  static const LibOctomap lib;
  return lib;
}

TEST(RayExact, ComparesAgainstLibOctomapBinary) {
  const LibOctomap& lib = lib_octomap();
  ASSERT_NE(lib.ray, nullptr) << "computeRayKeys not found in liboctomap.so.1.9";
  ASSERT_NE(lib.key, nullptr) << "coordToKeyChecked not found in liboctomap.so.1.9";
  std::printf("[exact] OctoMap under test: computeRayKeys and coordToKeyChecked from %s\n", lib.file.c_str());
  EXPECT_NE(lib.file.find("liboctomap.so"), std::string::npos);
  // The library's instance and this file's header instance agree on a ray.
  octomap::OcTree tree(0.1);
  octomap::KeyRay a, b;
  const octomap::point3d o(0.01f, -0.02f, 0.03f), e(7.3f, 2.9f, -4.4f);
  ASSERT_TRUE(lib.ray(&tree, o, e, a));
  ASSERT_TRUE(tree.computeRayKeys(o, e, b));
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin()));
  EXPECT_GT(a.size(), 100u);
}

uint64_t sym_diff(std::vector<Key> a, std::vector<Key> b) {
  auto pack = [](const Key& k) { return (uint64_t(k.x) << 32) | (uint64_t(k.y) << 16) | k.z; };
  std::vector<uint64_t> x, y, dx, dy;
  for (const Key& k : a) x.push_back(pack(k));
  for (const Key& k : b) y.push_back(pack(k));
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  std::set_difference(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(dx));
  std::set_difference(y.begin(), y.end(), x.begin(), x.end(), std::back_inserter(dy));
  return dx.size() + dy.size();
}

class Checker {
 public:
  explicit Checker(double res, unsigned force_slow = 0)
      : res_(res), tree_(res), r_(ex::make_res(res)), lib_(lib_octomap()) {
    opt_.force_slow = force_slow;
    if (!lib_.ray || !lib_.key) throw std::runtime_error("liboctomap.so's computeRayKeys / coordToKeyChecked not found");
  }

  // OctoMap's insertRay(o, p, mr) as a key stream (computeUpdate's for mr > 0): reject on
  // NaN/Inf or an out-of-range origin / end; truncation and new_end; computeRayKeys.
  void ray(const float o[3], const float p[3], double mr, Row& row, bool keep_cycles = false) {
    ++row.points;
    uint32_t ob[3], pb[3];
    for (int i = 0; i < 3; ++i) {
      ob[i] = f32_bits(o[i]);
      pb[i] = f32_bits(p[i]);
    }
    ex::WalkStats ws;
    if (dp::bits(mr) != mr_bits_) {  // the configuration registers of this max range
      mr_bits_ = dp::bits(mr);
      mr_ = ex::make_max_range(mr_bits_);
    }
    const ex::Cast mc = ex::cast(r_, ob, pb, mr_, &mkeys_, &ws, opt_);
    row.ws.add(ws);
    if (keep_cycles) row.walk_cycles.push_back(static_cast<uint32_t>(ws.cycles));
    // OctoMap
    const octomap::point3d po(o[0], o[1], o[2]), pp(p[0], p[1], p[2]);
    bool orej = false, otrunc = false;
    octomap::OcTreeKey ko, ke;
    octomap::point3d oend = pp;
    if (!std::isfinite(o[0]) || !std::isfinite(o[1]) || !std::isfinite(o[2]) || !std::isfinite(p[0]) ||
        !std::isfinite(p[1]) || !std::isfinite(p[2]) || !lib_.key(&tree_, po.x(), po.y(), po.z(), ko)) {
      orej = true;
    } else {
      otrunc = (mr > 0) && ((pp - po).norm() > mr);
      if (otrunc) {
        const octomap::point3d direction = (pp - po).normalized();
        oend = po + direction * static_cast<float>(mr);
      }
      if (!lib_.key(&tree_, oend.x(), oend.y(), oend.z(), ke)) orej = true;
    }
    const bool mrej = mc.status == ex::Status::kOutOfRange;
    if (orej != mrej) return mismatch(row, "reject", o, p, mr);
    if (orej) {
      ++row.rejected;
      return;
    }
    if (otrunc != mc.truncated) return mismatch(row, "truncation", o, p, mr);
    for (int i = 0; i < 3; ++i)
      if (f32_bits(oend(i)) != mc.end[i]) return mismatch(row, "new_end", o, p, mr);
    if (!(to_key(ke) == mc.end_key) || !(to_key(ko) == mc.origin_key)) return mismatch(row, "end/origin key", o, p, mr);
    if (mc.status == ex::Status::kOverLimit) {
      ++row.limit;
      // OctoMap's walk is run only where its buffer cannot overflow (the NDEBUG instance of
      // computeRayKeys in this test writes past the KeyRay after 100,000 keys; a walk has L1
      // keys when it reaches the end, fewer when the guard stops it, and one more at most
      // when an axis overshoots): it must come out over the limit too (Debian's liboctomap
      // would abort) and agree on the first 99,998 keys. Longer rays: not run (limit_unrun).
      const uint64_t l1 = uint64_t(std::abs(int(ke[0]) - int(ko[0]))) + uint64_t(std::abs(int(ke[1]) - int(ko[1]))) +
                          uint64_t(std::abs(int(ke[2]) - int(ko[2])));
      if (l1 < keyray_.sizeMax()) {
        tree_.computeRayKeys(po, oend, keyray_);  // the header instance (NDEBUG): no abort
        bool same_prefix = keyray_.size() > ex::kKeyRayLimit;
        for (size_t i = 0; same_prefix && i < mkeys_.size(); ++i) same_prefix = to_key(*(keyray_.begin() + i)) == mkeys_[i];
        if (!same_prefix || mkeys_.size() != ex::kKeyRayLimit) return mismatch(row, "KeyRay limit", o, p, mr);
        ++row.limit_checked;
      } else {
        ++row.limit_unrun;
      }
      return;
    }
    ++row.compared;
    row.truncated += otrunc;
    lib_.ray(&tree_, po, oend, keyray_);  // Debian's binary: aborts on a ray over the limit
    okeys_.clear();
    for (const octomap::OcTreeKey& k : keyray_) okeys_.push_back(to_key(k));
    row.keys += okeys_.size();
    row.updates += mkeys_.size() + (mc.hit ? 1 : 0);
    if (mc.hit != !otrunc) return mismatch(row, "hit", o, p, mr);
    if (okeys_ != mkeys_) {
      ++row.diff_rays;
      row.diff_keys += sym_diff(okeys_, mkeys_);
      if (row.examples.size() < env_u64("OMU_RAY_EXAMPLES", 3)) {
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      "DIFFERENT KEYS res %.17g o=(%.9g,%.9g,%.9g) p=(%.9g,%.9g,%.9g) mr %.17g: octomap %zu keys, "
                      "model %zu",
                      res_, o[0], o[1], o[2], p[0], p[1], p[2], mr, okeys_.size(), mkeys_.size());
        row.examples.push_back(buf);
      }
    }
  }

  const ex::Res& res() const { return r_; }

 private:
  void mismatch(Row& row, const char* what, const float o[3], const float p[3], double mr) {
    ++row.mismatch;
    if (row.examples.size() < 8) {
      char buf[400];
      std::snprintf(buf, sizeof buf, "%s MISMATCH res %.17g o=(%.9g,%.9g,%.9g) p=(%.9g,%.9g,%.9g) bits p=(%08x,%08x,%08x) mr %.17g",
                    what, res_, o[0], o[1], o[2], p[0], p[1], p[2], f32_bits(p[0]), f32_bits(p[1]), f32_bits(p[2]), mr);
      row.examples.push_back(buf);
    }
  }

  double res_;
  octomap::OcTree tree_;
  ex::Res r_;
  ex::WalkOptions opt_;
  uint64_t mr_bits_ = dp::kQNaN;
  ex::MaxRange mr_ = ex::make_max_range(dp::kQNaN);
  const LibOctomap& lib_;
  octomap::KeyRay keyray_;
  std::vector<Key> mkeys_, okeys_;
};

// All categories at one resolution; returns the total row.
Row run_categories(double res, uint64_t rays, uint64_t seed, bool print_each, unsigned force_slow = 0) {
  Checker chk(res, force_slow);
  Rng rng(seed);
  Row all;
  char name[96];
  std::snprintf(name, sizeof name, "%.4g m all categories", res);
  all.name = name;
  for (const gen::CatSpec& c : gen::kCats) {
    Row row;
    std::snprintf(name, sizeof name, "%.4g m %s", res, c.name);
    row.name = name;
    const uint64_t n = c.cat == gen::Cat::kNearLimit ? gen::near_limit_rays(rays)
                                                     : std::max<uint64_t>(10, uint64_t(double(rays) * c.share));
    const auto t0 = std::chrono::steady_clock::now();
    float o[3], p[3];
    double mr;
    for (uint64_t i = 0; i < n; ++i) {
      gen::make_ray(c.cat, rng, res, o, p, &mr);
      chk.ray(o, p, mr, row);
    }
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (print_each) {
      expect_equal(row);
    } else {
      EXPECT_EQ(row.diff_rays + row.mismatch, 0u) << row.name;
      if (row.diff_rays + row.mismatch) print_row(row);
    }
    all.add(row);
  }
  return all;
}

class RayExactRes : public ::testing::TestWithParam<double> {};

TEST_P(RayExactRes, EveryCategoryEqualsComputeRayKeys) {
  const double res = GetParam();
  const uint64_t seed = omu::tb::seed(0xe0b0) + uint64_t(res * 1000);
  const uint64_t rays = env_u64("OMU_RAY_EXACT_RAYS", 150000);
  std::printf("[exact] seed %" PRIu64 " (replay: OMU_SEED=%" PRIu64 "), %" PRIu64 " rays at %.4g m\n", seed,
              omu::tb::seed(0xe0b0), rays, res);
  print_header();
  const Row all = run_categories(res, rays, seed, true);
  expect_equal(all);
}

INSTANTIATE_TEST_SUITE_P(Res, RayExactRes, ::testing::ValuesIn(kRes),
                         [](const ::testing::TestParamInfo<double>& i) {
                           return "r" + std::to_string(int(std::lround(i.param * 100)));
                         });

TEST(RayExact, ResolutionSweep) {
  const uint64_t seed = omu::tb::seed(0xe0c0);
  const uint64_t rays = env_u64("OMU_RAY_EXACT_SWEEP", 1500);
  std::printf("[exact] seed %" PRIu64 ", %" PRIu64 " rays at each of 116 resolutions (0.01..1.00 m by 0.01 and 16 "
              "random)\n", seed, rays);
  print_header();
  Row total;
  total.name = "sweep: all resolutions";
  Rng rr(seed);
  for (double res : sweep_resolutions(seed)) {
    Row all = run_categories(res, rays, rr(), false);
    char name[64];
    std::snprintf(name, sizeof name, "%.17g m", res);
    all.name = name;
    print_row(all);
    total.add(all);
  }
  expect_equal(total);
}

// ---------------------------------------------------------------------------------------------
// Directed: the rare paths of the walker
// ---------------------------------------------------------------------------------------------
// The walker's general-adder step (a stall) and its realignment back onto the integer path.
// Outside a forced test it needs t1 = fl(t0 + tDelta) below tDelta's binade, i.e. t0 < 0 (the
// origin between voxelBorder and the true border, only where (float)(res/2) < res/2, within
// gap = res/2 - (float)(res/2) of it) and res / dir within gap / res of a power of two 2^k
// from above; but no float dir lies in (h 2^(1-k) + gap 2^-k, res 2^-k] (h = (float)(res/2) is
// the largest float <= res/2), so no ray at these resolutions takes it (docs/ray_exact.md).
// Here the first 1, 2, 7 or all steps of every axis are forced onto it.
TEST(RayExact, ForcedSlowStepsEqualComputeRayKeys) {
  const uint64_t seed = omu::tb::seed(0xe0d0);
  print_header();
  for (unsigned force : {1u, 2u, 7u, 1000000u}) {
    for (double res : {0.08, 0.15, 0.2}) {
      Row row = run_categories(res, 20000, seed + force, false, force);
      char name[64];
      std::snprintf(name, sizeof name, "%.2f m, %u forced slow steps", res, force);
      row.name = name;
      expect_equal(row);
      EXPECT_GT(row.ws.slow_steps, 0u);
    }
  }
}

// A ray whose float32 norm_sq underflows to 0: length 0, direction (+-Inf, NaN). OctoMap's walk
// then never advances tMax (tDelta = res / Inf = 0) and never reaches the end key: it adds keys
// until its KeyRay assertion aborts (Debian) or it writes past the buffer (NDEBUG). The model
// stops at the limit. (OctoMap is not run on it.)
TEST(RayExact, ZeroLengthRayStopsAtTheLimit) {
  const ex::Res R = ex::make_res(0.2);
  const uint32_t o[3] = {f32_bits(-1e-30f), f32_bits(-1e-30f), f32_bits(0.5f)};
  const uint32_t e[3] = {f32_bits(1e-30f), f32_bits(1e-30f), f32_bits(0.5f)};
  ex::Setup s;
  ASSERT_TRUE(ex::setup(R, o, e, &s));
  EXPECT_EQ(s.n2, 0u);
  EXPECT_EQ(s.len, 0u);
  EXPECT_EQ(s.ax[0].step, 1);
  EXPECT_EQ(s.ax[2].step, 0);  // 0 / 0 = NaN: no step
  std::vector<Key> keys;
  ex::WalkStats ws;
  EXPECT_EQ(ex::ray_keys(R, o, e, &keys, &ws), ex::Status::kOverLimit);
  EXPECT_EQ(keys.size(), ex::kKeyRayLimit);
  // OctoMap's tie order on tMax = 0 == 0 < DBL_MAX steps y forever (16-bit keys wrap).
  ASSERT_GE(keys.size(), 3u);
  EXPECT_TRUE((keys[1] == Key{32767, 32768, 32770}));
  EXPECT_TRUE((keys[2] == Key{32767, 32769, 32770}));
  EXPECT_EQ(ws.over_limit, 1u);
}

// ---------------------------------------------------------------------------------------------
// Real data sets: every ray, five resolutions
// ---------------------------------------------------------------------------------------------
// Walker cycles with a set-up engine that prepares one ray every `ii` cycles (one prepared-ray
// slot): setup(k+1) runs while ray k waits or walks. Cycles per voxel update.
double cycles_per_update(const std::vector<uint32_t>& walk, uint64_t updates, unsigned ii) {
  uint64_t setup_end = 0, walk_end = 0, walk_start_prev = 0;
  for (size_t k = 0; k < walk.size(); ++k) {
    const uint64_t begin = k == 0 ? 0 : setup_end;
    setup_end = std::max<uint64_t>(begin + ii, walk_start_prev);  // waits for the slot
    const uint64_t start = std::max(setup_end, walk_end);
    walk_start_prev = start;
    walk_end = start + walk[k];
  }
  return updates ? double(walk_end) / double(updates) : 0.0;
}

void run_dataset(const std::string& label, const std::vector<omu::ref::Scan>& scans, double mr) {
  print_header();
  Row total;
  total.name = label + " all resolutions";
  std::vector<std::string> tput;
  for (double res : kRes) {
    Checker chk(res);
    Row row;
    char name[96];
    std::snprintf(name, sizeof name, "%s %.2f m%s", label.c_str(), res, mr > 0 ? " mr" : "");
    if (mr > 0) std::snprintf(name, sizeof name, "%s %.2f m, max range %g", label.c_str(), res, mr);
    row.name = name;
    const auto t0 = std::chrono::steady_clock::now();
    for (const omu::ref::Scan& s : scans) {
      const float o[3] = {s.origin.x(), s.origin.y(), s.origin.z()};
      for (size_t i = 0; i < s.points.size(); ++i) {
        const float p[3] = {s.points[i].x(), s.points[i].y(), s.points[i].z()};
        chk.ray(o, p, mr, row, true);
      }
    }
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    expect_equal(row);
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "[exact] throughput %-30s updates %10" PRIu64 "  walker cycles/update: alone %.4f, set-up every "
                  "8 cyc %.4f, 16 %.4f, 32 %.4f, 64 %.4f",
                  name, row.updates, double(row.ws.cycles) / double(std::max<uint64_t>(1, row.updates)),
                  cycles_per_update(row.walk_cycles, row.updates, 8), cycles_per_update(row.walk_cycles, row.updates, 16),
                  cycles_per_update(row.walk_cycles, row.updates, 32), cycles_per_update(row.walk_cycles, row.updates, 64));
    tput.push_back(buf);
    total.add(row);
  }
  expect_equal(total);
  for (const std::string& t : tput) std::printf("%s\n", t.c_str());
}

TEST(RayExact, ScanDatEveryRay) {
  OMU_REQUIRE_DATA(f, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto scans = omu::ref::load_scan_dat(f);
  run_dataset("scan.dat", scans, -1.0);
  run_dataset("scan.dat", scans, 10.0);
}

TEST(RayExact, SphericalScanEveryRay) {
  OMU_REQUIRE_DATA(f, omu::tb::DataSet::kShared, "octomap/spherical_scan.graph");
  run_dataset("spherical_scan", omu::ref::load_graph(f), -1.0);
}

TEST(RayExact, Scans3dtkEveryRay) {
  OMU_REQUIRE_DATA(f, omu::tb::DataSet::kShared, "3dtk_dat/3dtk_dat_3scans_registered.graph");
  const auto scans = omu::ref::load_graph(f);
  run_dataset("3dtk", scans, 30.0);
  run_dataset("3dtk", scans, -1.0);
}

TEST(RayExact, Scans7ScenesEveryRay) {
  OMU_REQUIRE_DATA(f, omu::tb::DataSet::kShared, "7scenes_tsdf_fusion/7scenes_10frames_sub4.graph");
  const auto scans = omu::ref::load_graph(f);
  run_dataset("7scenes", scans, -1.0);
  run_dataset("7scenes", scans, 2.5);
}

}  // namespace
