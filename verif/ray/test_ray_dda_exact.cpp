// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu_ray_dda_exact (the walker of OctoMap's computeRayKeys, rtl/ray/omu_ray_dda_exact.sv)
// against its model omu::exact::ray_keys (which test_ray_exact holds equal to OctoMap): the
// set-up's results come from omu::exact::setup, the general double adder on the slow_* port
// is emulated here with omu::dp::add and a random latency. Bit-exact voxel streams under a
// matrix of source idles x sink stalls, with steps forced onto the general adder (the port's
// fast flag held low), rays over the KeyRay limit, reset in the middle of a ray, the first
// points of scan.dat, and the throughput: n misses + 1 cycles per ray.
// Replay with the OMU_SEED printed; OMU_TRACE=1 writes an FST.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>

#include "Vomu_ray_dda_exact.h"
#include "Vomu_ray_dda_exact___024root.h"
#include "omu/model/ray_exact.h"
#include "omu/model/ray_model.h"
#include "omu/ref/octomap_ref.h"
#include "omu/sim/dut.h"
#include "ray_gen.h"
#include "ray_gen_exact.h"
#include "data.h"
#include "tb.h"

using omu::Key;
using omu::f32_bits;
namespace dp = omu::dp;
namespace ex = omu::exact;
namespace gen = omu::raytest::exact_gen;
using omu::raytest::Rng;
using Dut = omu::Dut<Vomu_ray_dda_exact>;

namespace {

// One prepared ray: the walker's inputs and the model's voxel stream.
struct Prepared {
  ex::Setup s;
  bool hit = false;
  bool force_slow = false;          // ray_fast_i held low, slow_fast_i low for a few answers
  std::vector<Key> expect_keys;     // misses
  bool expect_hit = false;
  bool over_limit = false;
};

// nullptr-equivalent (false) when the point is rejected (the walker never sees it).
bool prepare(const ex::Res& R, const float o[3], const float p[3], double mr, Prepared* out) {
  uint32_t ob[3], pb[3];
  for (int i = 0; i < 3; ++i) {
    ob[i] = f32_bits(o[i]);
    pb[i] = f32_bits(p[i]);
  }
  const ex::Cast c = ex::cast(R, ob, pb, ex::make_max_range(dp::bits(mr)), &out->expect_keys);
  if (c.status == ex::Status::kOutOfRange) return false;
  if (!ex::setup(R, ob, c.end, &out->s)) return false;
  out->hit = !c.truncated;
  out->expect_hit = c.hit;
  out->over_limit = c.status == ex::Status::kOverLimit;
  return true;
}

// Packs n fields of width w (LSB first) into a Verilator wide signal.
template <size_t N>
void set_wide(VlWide<N>& dst, const uint64_t* v, int n, int w) {
  for (size_t i = 0; i < N; ++i) dst[i] = 0;
  for (int f = 0; f < n; ++f)
    for (int b = 0; b < w; ++b)
      if ((v[f] >> b) & 1u) {
        const int bit = f * w + b;
        dst[bit / 32] |= 1u << (bit % 32);
      }
}

uint64_t pack_key(const uint16_t k[3]) { return uint64_t(k[0]) | (uint64_t(k[1]) << 16) | (uint64_t(k[2]) << 32); }
Key unpack_key(uint64_t v) {
  return Key{static_cast<uint16_t>(v), static_cast<uint16_t>(v >> 16), static_cast<uint16_t>(v >> 32)};
}

void drive_ray(Dut& d, const Prepared& r) {
  const ex::Setup& s = r.s;
  d->ray_origin_key_i = pack_key(s.ko);
  d->ray_end_key_i = pack_key(s.ke);
  uint64_t t0[3], t1[3], q[3], delta[3];
  uint8_t rnd = 0, stk = 0, fast = 0, step = 0, neg = 0;
  for (int i = 0; i < 3; ++i) {
    const ex::Axis& a = s.ax[i];
    t0[i] = dp::ord(a.step ? a.t0 : dp::kMax);
    t1[i] = dp::ord(a.step ? a.t1 : dp::kMax);
    q[i] = a.a.q;
    delta[i] = a.delta;
    rnd |= uint8_t(a.a.round) << i;
    stk |= uint8_t(a.a.sticky) << i;
    fast |= uint8_t(a.fast && !r.force_slow) << i;
    step |= uint8_t(a.step != 0) << i;
    neg |= uint8_t(a.step < 0) << i;
  }
  set_wide(d->ray_t0_i, t0, 3, 64);
  set_wide(d->ray_t1_i, t1, 3, 64);
  set_wide(d->ray_q_i, q, 3, 53);
  set_wide(d->ray_delta_i, delta, 3, 64);
  d->ray_round_i = rnd;
  d->ray_sticky_i = stk;
  d->ray_fast_i = fast;
  d->ray_step_i = step;
  d->ray_neg_i = neg;
  d->ray_len_i = dp::ord(dp::from_f32(s.len));
  d->ray_hit_i = r.hit;
}

using omu::Pattern;
namespace patterns = omu::patterns;

struct RunResult {
  uint64_t rays = 0, voxels = 0, mismatches = 0, over_limit = 0, slow = 0, cycles = 0;
  uint64_t t_steps = 0, t_mismatches = 0;  // tMax register changes checked / wrong
};

// The walker's tMax registers (ord form), axis i.
uint64_t rtl_t(Dut& d, int i) {
  const auto& w = d.model().rootp->omu_ray_dda_exact__DOT__t_q;
  return uint64_t(w[2 * i]) | (uint64_t(w[2 * i + 1]) << 32);
}
uint64_t unord(uint64_t o) { return (o >> 63) ? (o & ~dp::kSign) : ~o; }

// Streams `rays` through the walker and compares every voxel with the model.
RunResult run(Dut& d, const std::vector<Prepared>& rays, const Pattern& pat, Rng& rng, uint64_t max_cycles = 0) {
  RunResult res;
  omu::Throttle src(pat.src), sink(pat.sink);
  omu::Dice dice(rng());
  std::deque<std::pair<Key, bool>> expect;
  uint64_t expect_limit = 0;
  for (const Prepared& r : rays) {
    for (const Key& k : r.expect_keys) expect.push_back({k, false});
    if (r.expect_hit) expect.push_back({Key{r.s.ke[0], r.s.ke[1], r.s.ke[2]}, true});
    expect_limit += r.over_limit;
  }
  const uint64_t total = expect.size();
  size_t next = 0;
  bool offering = false;
  // general adder emulation
  unsigned slow_wait = 0;
  bool slow_busy = false;
  unsigned forced_left = 0;
  // tMax check: every change of an axis's register is one step: t1 on the first, then
  // fl(t + tDelta) (omu::dp, equal to the host FPU), or a new ray's t0.
  int active = -1;
  uint64_t prev_t[3] = {0, 0, 0};
  bool first[3] = {false, false, false};
  const uint64_t start = d.cycle();
  const uint64_t limit = max_cycles ? max_cycles : 20 * (total + 10 * rays.size()) + 1000;
  while ((next < rays.size() || !expect.empty() || !d->idle_o) && d.cycle() - start < limit) {
    // source
    if (!offering && next < rays.size() && !src.hold(dice)) {
      offering = true;
      drive_ray(d, rays[next]);
      forced_left = rays[next].force_slow ? 3 : 0;
    }
    d->ray_valid_i = offering;
    // sink
    d->vox_ready_i = !sink.hold(dice);
    // general adder: answers a held request after 1..4 cycles
    d->slow_ack_i = 0;
    d.eval();
    if (d->slow_req_o) {
      if (!slow_busy) {
        slow_busy = true;
        slow_wait = 1 + unsigned(rng() % 4);
      }
      if (--slow_wait == 0) {
        const uint64_t sum = dp::add(d->slow_t_o, d->slow_delta_o);
        const bool ok = ex::fast_ok(sum, d->slow_delta_o) && forced_left == 0;
        if (forced_left) --forced_left;
        const ex::Aligned a = ok ? ex::align(d->slow_delta_o, dp::exp_field(sum)) : ex::Aligned{};
        d->slow_ack_i = 1;
        d->slow_sum_i = sum;
        d->slow_fast_i = ok;
        d->slow_q_i = a.q;
        d->slow_round_i = a.round;
        d->slow_sticky_i = a.sticky;
        slow_busy = false;
        ++res.slow;
      }
    }
    d.eval();
    const bool took_ray = offering && d->ray_ready_o;
    const bool took_vox = d->vox_valid_o && d->vox_ready_i;
    if (took_vox) {
      const Key k = unpack_key(d->vox_key_o);
      const bool hit = d->vox_hit_o;
      if (expect.empty() || !(expect.front().first == k) || expect.front().second != hit) {
        if (res.mismatches < 5)
          std::printf("voxel %" PRIu64 ": rtl (%u,%u,%u) hit %d, model %s\n", res.voxels, k.x, k.y, k.z, hit,
                      expect.empty() ? "none" : (std::to_string(expect.front().first.x) + "," +
                                                 std::to_string(expect.front().first.y) + "," +
                                                 std::to_string(expect.front().first.z))
                                                    .c_str());
        ++res.mismatches;
      }
      if (!expect.empty()) expect.pop_front();
      ++res.voxels;
    }
    d.tick();
    res.over_limit += d->over_limit_o;
    if (active >= 0 && !took_ray) {
      const ex::Setup& s = rays[active].s;
      for (int i = 0; i < 3; ++i) {
        const uint64_t now = rtl_t(d, i);
        if (now == prev_t[i]) continue;
        const uint64_t want = first[i] ? dp::ord(s.ax[i].t1) : dp::ord(dp::add(unord(prev_t[i]), s.ax[i].delta));
        ++res.t_steps;
        if (now != want) {
          if (res.t_mismatches < 5)
            std::printf("tMax axis %d: rtl %016" PRIx64 " want %016" PRIx64 " (from %016" PRIx64 ")\n", i, now, want,
                        prev_t[i]);
          ++res.t_mismatches;
        }
        first[i] = false;
        prev_t[i] = now;
      }
    }
    if (took_ray) {
      active = static_cast<int>(next);
      for (int i = 0; i < 3; ++i) {
        prev_t[i] = rtl_t(d, i);
        first[i] = rays[next].s.ax[i].step != 0;
        const ex::Axis& a = rays[next].s.ax[i];
        if (prev_t[i] != dp::ord(a.step ? a.t0 : dp::kMax)) ++res.t_mismatches;
      }
      offering = false;
      ++next;
      ++res.rays;
    }
  }
  res.cycles = d.cycle() - start;
  EXPECT_EQ(res.voxels, total);
  EXPECT_TRUE(expect.empty()) << expect.size() << " voxels never came";
  EXPECT_EQ(res.over_limit, expect_limit);
  EXPECT_FALSE(d.error()) << "an assertion fired";
  EXPECT_EQ(res.t_mismatches, 0u) << "tMax steps differ from fl(tMax + tDelta)";
  EXPECT_GT(res.t_steps, 0u);
  return res;
}

std::vector<Prepared> random_rays(Rng& rng, size_t n, double force_share) {
  std::vector<Prepared> v;
  // the five of the issue, (float)(res/2) below res/2 (0.08), and dyadic ones (exact borders)
  const double resolutions[] = {0.05, 0.1, 0.15, 0.2, 0.3, 0.08, 0.25, 0.5};
  while (v.size() < n) {
    const double res = resolutions[rng() % std::size(resolutions)];
    const ex::Res R = ex::make_res(res);
    const gen::CatSpec& c = gen::kCats[rng() % std::size(gen::kCats)];
    if (c.cat == gen::Cat::kNearLimit) continue;
    float o[3], p[3];
    double mr;
    gen::make_ray(c.cat, rng, res, o, p, &mr);
    Prepared r;
    if (!prepare(R, o, p, mr, &r)) continue;
    r.force_slow = std::uniform_real_distribution<double>(0, 1)(rng) < force_share;
    v.push_back(std::move(r));
  }
  return v;
}

class DdaExactMatrix : public ::testing::TestWithParam<Pattern> {};

TEST_P(DdaExactMatrix, RandomRaysMatchModel) {
  const uint64_t seed = omu::tb::seed(0xdda0);
  Rng rng(seed);
  Dut d;
  d.reset();
  const auto rays = random_rays(rng, 600, 0.1);
  const RunResult r = run(d, rays, GetParam(), rng);
  std::printf("[dda-exact] %s: %" PRIu64 " rays, %" PRIu64 " voxels, %" PRIu64 " general adds, %" PRIu64
              " cycles, %" PRIu64 " mismatches; %" PRIu64 " tMax steps checked, %" PRIu64 " wrong\n",
              omu::describe(GetParam()).c_str(), r.rays, r.voxels, r.slow, r.cycles, r.mismatches, r.t_steps,
              r.t_mismatches);
  EXPECT_EQ(r.mismatches, 0u);
  EXPECT_GT(r.slow, 0u);
}

INSTANTIATE_TEST_SUITE_P(Handshake, DdaExactMatrix,
                         ::testing::ValuesIn(patterns::random_grid({0, 30, 80})),
                         [](const ::testing::TestParamInfo<Pattern>& i) { return i.param.name; });

// One voxel per cycle: with a source always ready and a sink always ready, a ray of n misses
// takes n + 1 cycles (the last one emits the hit), with no bubble between rays.
TEST(DdaExact, OneVoxelPerCycle) {
  Rng rng(omu::tb::seed(0xdda1));
  Dut d;
  d.reset();
  const auto rays = random_rays(rng, 800, 0.0);
  uint64_t want = 0;
  for (const Prepared& r : rays) want += r.expect_keys.size() + 1;
  const RunResult res = run(d, rays, patterns::none(), rng);
  std::printf("[dda-exact] %" PRIu64 " rays, %" PRIu64 " voxels in %" PRIu64 " cycles (sum of misses + 1: %" PRIu64
              ")\n", res.rays, res.voxels, res.cycles, want);
  EXPECT_EQ(res.mismatches, 0u);
  EXPECT_EQ(res.slow, 0u);  // no ray of these needs the general adder
  EXPECT_LE(res.cycles, want + 3);
  EXPECT_GE(res.cycles, want);
}

// Rays around OctoMap's KeyRay limit: stopped after 99,998 misses, no hit, over_limit_o.
TEST(DdaExact, KeyRayLimit) {
  Rng rng(omu::tb::seed(0xdda2));
  std::vector<Prepared> rays;
  for (double res : {0.05, 0.2, 0.3}) {
    const ex::Res R = ex::make_res(res);
    for (int k = 0; k < 4; ++k) {
      float o[3], p[3];
      double mr;
      gen::make_ray(gen::Cat::kNearLimit, rng, res, o, p, &mr);
      Prepared r;
      if (prepare(R, o, p, mr, &r)) rays.push_back(std::move(r));
    }
  }
  size_t over = 0;
  for (const Prepared& r : rays) over += r.over_limit;
  Dut d;
  d.reset();
  const RunResult res = run(d, rays, patterns::sink_stall(10), rng);
  std::printf("[dda-exact] %zu rays near the limit (%zu over it): %" PRIu64 " voxels, %" PRIu64 " mismatches\n",
              rays.size(), over, res.voxels, res.mismatches);
  EXPECT_EQ(res.mismatches, 0u);
  EXPECT_GT(over, 0u);
  EXPECT_LT(over, rays.size());
}

// Reset in the middle of a ray: the walker is idle afterwards and the next rays are exact.
TEST(DdaExact, ResetMidRay) {
  Rng rng(omu::tb::seed(0xdda3));
  Dut d;
  d.reset();
  auto rays = random_rays(rng, 40, 0.0);
  // start a long ray and cut it
  const ex::Res R = ex::make_res(0.05);
  const float o[3] = {1.1f, 2.2f, 3.3f}, p[3] = {60.0f, -40.0f, 20.0f};
  Prepared longray;
  ASSERT_TRUE(prepare(R, o, p, -1.0, &longray));
  drive_ray(d, longray);
  d->ray_valid_i = 1;
  d->vox_ready_i = 1;
  d.tick();
  d->ray_valid_i = 0;
  d.ticks(50);
  EXPECT_FALSE(d->idle_o);
  d.reset();
  EXPECT_TRUE(d->idle_o);
  const RunResult res = run(d, rays, patterns::both_random(30, 30), rng);
  EXPECT_EQ(res.mismatches, 0u);
}

// The first points of the real scan at 0.15 m (1/res not exact in float32).
TEST(DdaExact, ScanDatPoints) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const auto scans = omu::ref::load_scan_dat(dat);
  ASSERT_FALSE(scans.empty());
  Rng rng(omu::tb::seed(0xdda4));
  const ex::Res R = ex::make_res(0.15);
  std::vector<Prepared> rays;
  const auto& s = scans[0];
  const float o[3] = {s.origin.x(), s.origin.y(), s.origin.z()};
  for (size_t i = 0; i < s.points.size() && rays.size() < 3000; i += 7) {
    const float p[3] = {s.points[i].x(), s.points[i].y(), s.points[i].z()};
    Prepared r;
    if (prepare(R, o, p, -1.0, &r)) rays.push_back(std::move(r));
  }
  Dut d;
  d.reset();
  const RunResult res = run(d, rays, patterns::sink_stall(20), rng);
  std::printf("[dda-exact] scan.dat at 0.15 m: %" PRIu64 " rays, %" PRIu64 " voxels, %" PRIu64 " mismatches\n",
              res.rays, res.voxels, res.mismatches);
  EXPECT_EQ(res.mismatches, 0u);
}

}  // namespace
