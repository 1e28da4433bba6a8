// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_ray_caster against its bit-exact C++ model (omu::RayCasterModel): random rays of every
// category (axis-aligned, diagonal, near-tie, short/long, max-range truncated, NaN/Inf and
// out-of-range points, origin key == end key) under a matrix of source idles x sink
// back-pressure, directed cases, reset and synchronous clear in the middle of a ray, the first
// points of the real scan, and the throughput (cycles per voxel) and per-point cost.
// Replay a random test with the OMU_SEED printed in its output; OMU_TRACE=1 writes an FST.
// Built twice (verif/ray/CMakeLists.txt): the default parameters, and FracW = 16 with the
// higher-axis tie rule (PARAMS FracW=16 TieRule=0: OMU_PARAM_FRACW, OMU_PARAM_TIERULE).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "Vomu_ray_caster.h"
#include "omu/ref/octomap_ref.h"
#include "omu/model/ray_model.h"
#include "ray_driver.h"
#include "ray_gen.h"

// Without PARAMS the model is verilated with the RTL's defaults: FracW 20, TieRule 1.
#ifndef OMU_PARAM_FRACW
#define OMU_PARAM_FRACW 20
static_assert(omu::kRayFracW == 20, "the RTL's default FracW");
#endif
#ifndef OMU_PARAM_TIERULE
#define OMU_PARAM_TIERULE 1
#endif
// Distinct test names for the second parameter set (ctest lists both executables).
#if OMU_PARAM_FRACW != 20 || OMU_PARAM_TIERULE != 1
#define RayCasterTest RayCasterAltParamsTest
#define RayMatrix RayMatrixAltParams
#define Handshake HandshakeAltParams
#endif

using omu::RayConfig;
using omu::RayPoint;
using omu::f32_bits;
using omu::tb::Pattern;
namespace patterns = omu::tb::patterns;
using Driver = omu::tb::RayDriver<Vomu_ray_caster>;
namespace rt = omu::raytest;

namespace {

constexpr unsigned kFracW = OMU_PARAM_FRACW;
constexpr omu::TieRule kTie = static_cast<omu::TieRule>(OMU_PARAM_TIERULE);

RayConfig make_cfg(float scale, const float o[3], float max_range) {
  RayConfig c;
  c.scale = f32_bits(scale);
  for (int i = 0; i < 3; ++i) c.origin[i] = f32_bits(o[i]);
  c.max_range = f32_bits(max_range);
  return c;
}

RayPoint make_pt(const float p[3]) {
  RayPoint q;
  for (int i = 0; i < 3; ++i) q.p[i] = f32_bits(p[i]);
  return q;
}

// ---------------------------------------------------------------------------------------------
// Random rays under the handshake matrix
// ---------------------------------------------------------------------------------------------
class RayMatrix : public ::testing::TestWithParam<Pattern> {};

TEST_P(RayMatrix, RandomRaysMatchModel) {
  const Pattern pat = GetParam();
  const uint64_t seed = omu::tb::seed(0x7a1 + uint64_t(pat.src.pct()) * 131 + uint64_t(pat.sink.pct()));
  omu::Dut<Vomu_ray_caster> dut;
  Driver drv(dut, pat, seed, kFracW, kTie);
  rt::Rng rng(seed);
  // Category mix (rays shorter on average than in the OctoMap comparison: simulation time).
  const rt::Cat cats[] = {rt::Cat::kRandom, rt::Cat::kAxis,  rt::Cat::kDiagonal, rt::Cat::kNearTie,
                          rt::Cat::kMaxRange, rt::Cat::kShort, rt::Cat::kReject,  rt::Cat::kShort};
  const float scales[] = {5.0f, 5.0f, 5.0f, 10.0f, 20.0f, 12.5f};
  const int n = 1200;
  for (int i = 0; i < n; ++i) {
    const rt::Cat c = (i % 97 == 0) ? rt::Cat::kLong : cats[rng() % 8];
    const float scale = scales[rng() % 6];
    float o[3], p[3], mr;
    rt::make_ray(c, rng, scale, o, p, &mr);
    if (c != rt::Cat::kLong && c != rt::Cat::kReject) {
      // Keep most rays short: scale the ray about its origin.
      const float f = (rng() % 4 == 0) ? 1.0f : 0.2f;
      for (int k = 0; k < 3; ++k) p[k] = o[k] + (p[k] - o[k]) * f;
    }
    if (rng() % 16 == 0) mr = (rng() & 1) ? -1.0f : std::numeric_limits<float>::quiet_NaN();  // no limit
    drv.push(make_cfg(scale, o, mr), make_pt(p));
  }
  ASSERT_TRUE(drv.run()) << "timeout";
  drv.expect_equal("pattern " + pat.name);
  const auto& mc = drv.model_counters();
  std::printf("[ray] %s: %d points (%llu rays, %llu truncated, %llu NaN/Inf, %llu range), %llu voxels, "
              "%llu busy cycles\n",
              pat.name.c_str(), n, (unsigned long long)mc.rays, (unsigned long long)mc.truncated,
              (unsigned long long)mc.rej_nan, (unsigned long long)mc.rej_range, (unsigned long long)drv.voxels(),
              (unsigned long long)drv.busy_cycles());
}

// Source idles x sink stalls of 0, 30 and 80 %: src0_sink0 ... src80_sink80.
INSTANTIATE_TEST_SUITE_P(Handshake, RayMatrix, ::testing::ValuesIn(patterns::random_grid({0, 30, 80})),
                         [](const ::testing::TestParamInfo<Pattern>& i) { return i.param.name; });

// ---------------------------------------------------------------------------------------------
// Directed cases
// ---------------------------------------------------------------------------------------------
class RayCasterTest : public ::testing::Test {
 protected:
  omu::Dut<Vomu_ray_caster> dut;
};

TEST_F(RayCasterTest, DirectedCases) {
  Driver drv(dut, patterns::none(), 1, kFracW, kTie);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  struct Case {
    float o[3], p[3], mr, scale;
  };
  const Case cases[] = {
      {{0.01f, 0.01f, 0.01f}, {0.1f, 0.1f, 0.1f}, 0, 5},  // same voxel: only the hit
      {{0.1f, 0.1f, 0.1f}, {1.1f, 0.1f, 0.1f}, 0, 5},     // +x axis
      {{0.1f, 0.1f, 0.1f}, {0.1f, -0.5f, 0.1f}, 0, 5},    // -y axis
      {{0, 0, 0}, {1, 1, 1}, 0, 5},                       // exact corners, equal |d|
      {{0, 0, 0}, {-2, -1, 0.05f}, 0, 5},                 // corner origin, larger |d| first
      {{0.1f, 0.1f, 0.1f}, {10.1f, 0.1f, 0.1f}, 2, 5},    // truncated at 2 m
      {{0, 0, 0}, {nan, 0, 0}, 0, 5},                     // NaN
      {{0, 0, 0}, {0, inf, 0}, 0, 5},                     // Inf
      {{0, 0, -inf}, {0, 0, 0}, 0, 5},                    // Inf origin
      {{0, 0, 0}, {7000, 0, 0}, 0, 5},                    // key range
      {{7000, 0, 0}, {0, 0, 0}, 0, 5},                    // origin key range
      {{0.1f, 0.1f, 0.1f}, {7000, 0.1f, 0.1f}, 1, 5},     // out of range but truncated: cast
      {{0, 0, 0}, {3.4e38f, 0, 0}, 30, 5},                // float overflow in norm_sq
      {{0, 0, 0}, {-6553.5f, 0, 0}, 0, 5},                // key 0 (-32767.5 voxels)
      {{0, 0, 0}, {6553.6f, 0, 0}, 0, 5},                 // 32768.0005 voxels: key 65536, out
      {{0, 0, 0}, {1e-40f, -1e-40f, 0}, 0, 5},            // subnormals
      {{1.5f, 2.5f, 3.5f}, {1.5f, 2.5f, 3.5f}, 30, 5},    // zero length with max range
      {{0, 0, 0}, {30, 0, 0}, 30, 5},                     // exactly at max range: not beyond
      {{0, 0, 0}, {30.000002f, 0, 0}, 30, 5},             // 1 ulp beyond
      {{0, 0, 0}, {5, 3, 1}, -3, 5},                      // negative max range: none
      {{0, 0, 0}, {5, 3, 1}, nan, 5},                     // NaN max range: none
      {{0, 0, 0}, {5, 3, 1}, inf, 5},                     // +Inf max range: none
      {{0.3f, -0.7f, 0.2f}, {2.9f, 1.1f, -3.3f}, 0, 20},  // 0.05 m
      {{0.3f, -0.7f, 0.2f}, {2.9f, 1.1f, -3.3f}, 0, 12.5f},  // 0.08 m
  };
  for (const Case& c : cases) drv.push(make_cfg(c.scale, c.o, c.mr), make_pt(c.p));
  ASSERT_TRUE(drv.run());
  drv.expect_equal("directed");
  EXPECT_EQ(drv.model_counters().rej_nan, 3u);
  EXPECT_EQ(drv.model_counters().rej_range, 3u);
  EXPECT_EQ(drv.model_counters().truncated, 4u);
}

// RES_SCALE outside the range the driver writes (1/res, exact, > 0), as a register write can
// set it: the ray caster does what the arithmetic says, bit-exact with the model, and nothing
// hangs. NaN or +-Inf: every point is a key-range reject (the scaled coordinate is not finite).
// 0: every coordinate scales to 0, every point is a zero-length ray with its hit at key
// (32768, 32768, 32768). Negative: the map is mirrored through the origin (key floor(-c|s|)).
// A subnormal scale: keys 32768 or 32767 (floor of a tiny product). Huge: out of range unless the
// coordinate is 0.
TEST_F(RayCasterTest, OddResScales) {
  Driver drv(dut, patterns::none(), 1, kFracW, kTie);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const float o[3] = {0.25f, -0.5f, 1.0f};
  const float pts[][3] = {{1, 2, 3}, {-4, 0.5f, 2}, {0.25f, -0.5f, 1.0f}};
  const float scales[] = {nan, inf, -inf, 0.0f, -0.0f, -5.0f, 1e-40f, -1e-40f, 1e30f};
  for (const float sc : scales)
    for (const auto& p : pts) drv.push(make_cfg(sc, o, 0), make_pt(p));
  ASSERT_TRUE(drv.run()) << "timeout";
  drv.expect_equal("odd scales");
  const auto& res = drv.rtl_results();
  ASSERT_EQ(res.size(), 27u);
  for (size_t i = 0; i < 9; ++i) EXPECT_EQ(res[i], omu::RayResult::kRejectRange) << "NaN/Inf scale, point " << i;
  // Scales 0 and -0: 6 zero-length rays, each one hit at the centre key.
  const auto& v = drv.rtl_voxels();
  for (size_t i = 9; i < 15; ++i) EXPECT_EQ(res[i], omu::RayResult::kCast);
  ASSERT_GE(v.size(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_TRUE(v[i].hit);
    EXPECT_EQ(v[i].key, (omu::Key{32768, 32768, 32768}));
  }
  // Scale -5: the first point (1, 2, 3) ends at floor(-5, -10, -15) + 32768.
  EXPECT_EQ(res[15], omu::RayResult::kCast);
  size_t i = 6;
  while (i < v.size() && !v[i].hit) ++i;
  ASSERT_LT(i, v.size());
  EXPECT_EQ(v[i].key, (omu::Key{32763, 32758, 32753}));
  EXPECT_EQ(res[26], omu::RayResult::kRejectRange) << "1e30: the origin's 0.25 m scales out of range";
}

// The longest ray there is: key (0,0,0) to key (65535,65535,65535) at 0.2 m, 196,605 free voxels
// and the hit. OctoMap refuses it (its KeyRay holds 100,000 keys; computeRayKeys would write
// past it); the accelerator casts it whole, bit-exact with the model, one voxel per cycle.
TEST_F(RayCasterTest, LongestRayCornerToCorner) {
  Driver drv(dut, patterns::none(), 1, kFracW, kTie);
  const float o[3] = {-6553.5f, -6553.5f, -6553.5f};  // x 5 = -32767.5: key 0
  const float p[3] = {6553.5f, 6553.45f, 6553.55f};  // keys 65535 (32767.5, 32767.25, 32767.75)
  drv.push(make_cfg(5.0f, o, 0), make_pt(p));
  ASSERT_TRUE(drv.run()) << "timeout";
  drv.expect_equal("corner to corner");
  const auto& v = drv.rtl_voxels();
  ASSERT_EQ(v.size(), 3u * 65535u + 1u);
  EXPECT_EQ(v.front().key, (omu::Key{0, 0, 0}));
  EXPECT_TRUE(v.back().hit);
  EXPECT_EQ(v.back().key, (omu::Key{65535, 65535, 65535}));
  octomap::KeyRay kr;
  EXPECT_GT(v.size(), kr.sizeMax()) << "longer than OctoMap's KeyRay";
  std::printf("[ray] corner to corner: %zu voxels in %llu busy cycles (OctoMap's KeyRay: %zu keys)\n", v.size(),
              (unsigned long long)drv.busy_cycles(), kr.sizeMax());
}

TEST_F(RayCasterTest, ResetInTheMiddleOfARay) {
  const uint64_t seed = omu::tb::seed(77);
  {
    Driver drv(dut, patterns::none(), seed, kFracW, kTie);
    const float o[3] = {0.1f, 0.2f, 0.3f}, p[3] = {80.0f, -40.0f, 20.0f};
    drv.push(make_cfg(5, o, 0), make_pt(p));
    drv.run(200);  // stops in the middle of the walk
    EXPECT_FALSE(dut->idle_o);
  }
  // A new driver resets the DUT; everything afterwards must be exact again.
  Driver drv(dut, patterns::both_random(20, 20), seed, kFracW, kTie);
  EXPECT_TRUE(dut->idle_o);
  EXPECT_FALSE(dut->vox_valid_o);
  rt::Rng rng(seed);
  for (int i = 0; i < 50; ++i) {
    float o[3], p[3], mr;
    rt::make_ray(rt::Cat::kRandom, rng, 5.0f, o, p, &mr);
    drv.push(make_cfg(5, o, mr), make_pt(p));
  }
  ASSERT_TRUE(drv.run());
  drv.expect_equal("after reset");
}

// The synchronous clear (omu_top's soft reset) in the middle of a walk, of the square root and
// of the divisions of a truncated ray: one cycle of clr_i returns the ray caster to its reset
// state (no asynchronous reset in between), and every later ray is exact again.
TEST_F(RayCasterTest, ClearInTheMiddleOfARay) {
  const uint64_t seed = omu::tb::seed(78);
  struct Phase {
    const char* what;
    float mr;
    unsigned cycles;  // cycles to run before the clear
  };
  const Phase phases[] = {{"walk", 0, 200}, {"sqrt", 2, 12}, {"div", 2, 45}};
  rt::Rng rng(seed);
  bool reset = true;
  for (const Phase& ph : phases) {
    {
      Driver drv(dut, patterns::none(), seed, kFracW, kTie, reset);
      reset = false;
      const float o[3] = {0.1f, 0.2f, 0.3f}, p[3] = {80.0f, -40.0f, 20.0f};
      drv.push(make_cfg(5, o, ph.mr), make_pt(p));
      drv.run(ph.cycles);
      EXPECT_FALSE(dut->idle_o) << ph.what;
    }
    dut->clr_i = 1;
    dut.tick();
    dut->clr_i = 0;
    dut.eval();
    EXPECT_TRUE(dut->idle_o) << ph.what;
    EXPECT_FALSE(dut->vox_valid_o) << ph.what;
    Driver drv(dut, patterns::both_random(20, 20), seed, kFracW, kTie, false);
    for (int i = 0; i < 30; ++i) {
      float o[3], p[3], mr;
      rt::make_ray(i % 3 ? rt::Cat::kRandom : rt::Cat::kMaxRange, rng, 5.0f, o, p, &mr);
      drv.push(make_cfg(5, o, mr), make_pt(p));
    }
    ASSERT_TRUE(drv.run());
    drv.expect_equal(std::string("after a clear in the ") + ph.what);
  }
}

// ---------------------------------------------------------------------------------------------
// Throughput and per-point cost
// ---------------------------------------------------------------------------------------------
TEST_F(RayCasterTest, ThroughputLongRays) {
  Driver drv(dut, patterns::none(), 5, kFracW, kTie);
  rt::Rng rng(5);
  for (int i = 0; i < 40; ++i) {
    float o[3], d[3];
    for (float& x : o) x = rt::uni(rng, -20, 20);
    rt::random_dir(rng, d);
    const float len = rt::uni(rng, 60, 100);
    const float p[3] = {o[0] + d[0] * len, o[1] + d[1] * len, o[2] + d[2] * len};
    drv.push(make_cfg(5, o, 0), make_pt(p));
  }
  const uint64_t c0 = dut.cycle();
  ASSERT_TRUE(drv.run());
  const uint64_t cycles = dut.cycle() - c0;
  drv.expect_equal("throughput");
  const double cpv = double(cycles) / double(drv.voxels());
  std::printf("[ray] throughput: %llu voxels (40 rays of 60-100 m at 0.2 m) in %llu cycles: %.4f cycles/voxel\n",
              (unsigned long long)drv.voxels(), (unsigned long long)cycles, cpv);
  EXPECT_LT(cpv, 1.01);
}

TEST_F(RayCasterTest, ThroughputTruncatedRays) {
  // Max range 30 m at 0.2 m: truncated rays of >= 150 voxels; the square root and divisions of
  // the next ray hide behind the walk of the current one.
  Driver drv(dut, patterns::none(), 6, kFracW, kTie);
  rt::Rng rng(6);
  for (int i = 0; i < 40; ++i) {
    float o[3], d[3];
    for (float& x : o) x = rt::uni(rng, -20, 20);
    rt::random_dir(rng, d);
    const float len = rt::uni(rng, 40, 100);
    const float p[3] = {o[0] + d[0] * len, o[1] + d[1] * len, o[2] + d[2] * len};
    drv.push(make_cfg(5, o, 30), make_pt(p));
  }
  const uint64_t c0 = dut.cycle();
  ASSERT_TRUE(drv.run());
  const uint64_t cycles = dut.cycle() - c0;
  drv.expect_equal("truncated throughput");
  EXPECT_EQ(drv.model_counters().truncated, 40u);
  const double cpv = double(cycles) / double(drv.voxels());
  std::printf("[ray] truncated: %llu voxels (40 rays cut at 30 m) in %llu cycles: %.4f cycles/voxel\n",
              (unsigned long long)drv.voxels(), (unsigned long long)cycles, cpv);
  EXPECT_LT(cpv, 1.05);
}

TEST_F(RayCasterTest, PerPointCost) {
  // Back-to-back points whose rays are empty (origin key == end key): the front end sets the
  // rate. Without max range, with a max range not reached, and truncated.
  struct Kind {
    const char* name;
    float mr;
    float len;
  };
  const Kind kinds[] = {{"no max range", 0.0f, 0.05f}, {"max range, inside", 30.0f, 0.05f},
                        {"max range, truncated", 0.01f, 0.05f}};
  for (const Kind& k : kinds) {
    Driver drv(dut, patterns::none(), 7, kFracW, kTie);
    const int n = 200;
    for (int i = 0; i < n; ++i) {
      const float o[3] = {0.01f, 0.01f, 0.01f}, p[3] = {0.01f + k.len, 0.01f, 0.01f};
      drv.push(make_cfg(5, o, k.mr), make_pt(p));
    }
    const uint64_t c0 = dut.cycle();
    ASSERT_TRUE(drv.run());
    drv.expect_equal(k.name);
    std::printf("[ray] per point (%s): %.2f cycles/point\n", k.name, double(dut.cycle() - c0 - 3) / n);
  }
  // Latency of one isolated ray: point accepted -> first voxel valid.
  for (const Kind& k : kinds) {
    Driver drv(dut, patterns::none(), 8, kFracW, kTie);
    const float o[3] = {0.1f, 0.1f, 0.1f}, p[3] = {2.1f, 0.1f, 0.1f};
    const float mr = k.mr == 0.01f ? 1.0f : k.mr;  // truncated at 1 m: voxels to see
    drv.push(make_cfg(5, o, mr), make_pt(p));
    dut->pt_valid_i = 1;
    dut->cfg_scale_i = f32_bits(5.0f);
    for (int i = 0; i < 3; ++i) dut->pt_i[i] = f32_bits(p[i]);
    dut->cfg_origin_x_i = dut->cfg_origin_y_i = dut->cfg_origin_z_i = f32_bits(0.1f);
    dut->cfg_max_range_i = f32_bits(mr);
    dut->vox_ready_i = 1;
    dut.eval();
    ASSERT_TRUE(dut->pt_ready_o);
    dut.tick();
    dut->pt_valid_i = 0;
    unsigned lat = 1;
    while (!dut->vox_valid_o && lat < 200) {
      dut.tick();
      ++lat;
    }
    std::printf("[ray] latency (%s): point accepted -> first voxel valid after %u cycles\n", k.name, lat);
    if (k.mr == 0.0f) EXPECT_LE(lat, 8u);
  }
}

// ---------------------------------------------------------------------------------------------
// Real data: the first points of the embedded scan (sensor at the voxel corner 0,0,0)
// ---------------------------------------------------------------------------------------------
TEST_F(RayCasterTest, ScanDatPrefixMatchesModel) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto scans = omu::ref::load_scan_dat(dat);
  Driver drv(dut, patterns::both_random(10, 10), 9, kFracW, kTie);
  const auto& s = scans.front();
  const float o[3] = {s.origin.x(), s.origin.y(), s.origin.z()};
  const size_t n = std::min<size_t>(s.points.size(), 1500);
  for (size_t i = 0; i < n; ++i) {
    const float p[3] = {s.points[i].x(), s.points[i].y(), s.points[i].z()};
    drv.push(make_cfg(5, o, (i % 2) ? 10.0f : 0.0f), make_pt(p));
  }
  ASSERT_TRUE(drv.run());
  drv.expect_equal("scan.dat prefix");
  std::printf("[ray] scan.dat: %zu points, %llu voxels, RTL == model\n", n, (unsigned long long)drv.voxels());
}

// Cycles per voxel on the real scans, sink always ready, points back to back.
uint64_t scan_run(omu::Dut<Vomu_ray_caster>& dut, const std::vector<omu::ref::Scan>& scans, float scale, float mr,
                  size_t max_points, const char* label) {
  Driver drv(dut, patterns::none(), 10, kFracW, kTie);
  size_t n = 0;
  for (const auto& s : scans) {
    const float o[3] = {s.origin.x(), s.origin.y(), s.origin.z()};
    for (size_t i = 0; i < s.points.size() && n < max_points; ++i, ++n) {
      const float p[3] = {s.points[i].x(), s.points[i].y(), s.points[i].z()};
      drv.push(make_cfg(scale, o, mr), make_pt(p));
    }
  }
  const uint64_t c0 = dut.cycle();
  EXPECT_TRUE(drv.run());
  const uint64_t cycles = dut.cycle() - c0;
  drv.expect_equal(label);
  std::printf("[ray] %s: %zu points, %llu voxels, %llu cycles: %.3f cycles/voxel, %.1f cycles/point\n", label, n,
              (unsigned long long)drv.voxels(), (unsigned long long)cycles, double(cycles) / double(drv.voxels()),
              double(cycles) / double(n));
  return cycles;
}

// OMU_RAY_FULL=1: every point of every scan (a bench: minutes), else the first 4000 points.
TEST_F(RayCasterTest, RealScanThroughput) {
  const char* full_env = std::getenv("OMU_RAY_FULL");
  const bool full = full_env && *full_env && std::string(full_env) != "0";
  const size_t lim = full ? ~size_t(0) : 4000;
  const size_t scans = full ? 0 : 1;
  OMU_REQUIRE_DATA(fdat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto dat = omu::ref::load_scan_dat(fdat);
  scan_run(dut, dat, 5.0f, 0.0f, lim, "scan.dat 0.2 m");
  scan_run(dut, dat, 10.0f, 0.0f, lim, "scan.dat 0.1 m");
  OMU_REQUIRE_DATA(f3, omu::tb::DataSet::kShared, "3dtk_dat/3dtk_dat_3scans_registered.graph");
  scan_run(dut, omu::ref::load_graph(f3, scans), 5.0f, 30.0f, lim, "3dtk 0.2 m mr30");
  OMU_REQUIRE_DATA(f7, omu::tb::DataSet::kShared, "7scenes_tsdf_fusion/7scenes_10frames_sub4.graph");
  scan_run(dut, omu::ref::load_graph(f7, scans), 20.0f, 0.0f, lim, "7scenes 0.05 m");
}

}  // namespace
