// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The float32 units (rtl/fp/) and the ray caster's fixed-point key conversion on their own,
// each verilated as its own top (verif/fp/CMakeLists.txt builds this file once per unit,
// OMU_RAY_UNIT selects it), against the C++ model's functions (omu::sf::*,
// omu::ray_to_fixed) and, for the float operations, the host FPU too: random operands of
// every class (normal, subnormal, zero, Inf, NaN, near overflow/underflow, close exponents),
// bit for bit (any NaN counts as equal to any NaN). The combinational units have an enable
// (en_i, operand isolation): tied to 1 for the checks, and with en_i = 0 their outputs must
// be 0 whatever the operands.
// Replay with the OMU_SEED printed in the output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "omu/sim/dut.h"
#include "omu/model/ray_model.h"
#include "ray_gen.h"
#include "tb.h"

#define OMU_UNIT_FADD 1
#define OMU_UNIT_FMUL 2
#define OMU_UNIT_FDIV 3
#define OMU_UNIT_FSQRT 4
#define OMU_UNIT_F2FIX 5
#define OMU_UNIT_FLESQ 6

#if OMU_RAY_UNIT == OMU_UNIT_FADD
#include "Vomu_fp_add.h"
using V = Vomu_fp_add;
#elif OMU_RAY_UNIT == OMU_UNIT_FMUL
#include "Vomu_fp_mul.h"
using V = Vomu_fp_mul;
#elif OMU_RAY_UNIT == OMU_UNIT_FDIV
#include "Vomu_fp_div.h"
using V = Vomu_fp_div;
#elif OMU_RAY_UNIT == OMU_UNIT_FSQRT
#include "Vomu_fp_sqrt.h"
using V = Vomu_fp_sqrt;
#elif OMU_RAY_UNIT == OMU_UNIT_F2FIX
#include "Vomu_ray_f2fix.h"
using V = Vomu_ray_f2fix;
#elif OMU_RAY_UNIT == OMU_UNIT_FLESQ
#include "Vomu_fp_le_sq.h"
using V = Vomu_fp_le_sq;
#else
#error "OMU_RAY_UNIT not set"
#endif

namespace sf = omu::sf;
using omu::f32_bits;
using omu::f32_from_bits;
using omu::raytest::near_f32;
using omu::raytest::rand_f32;

namespace {

// The combinational units have no clock: a bare context and model instead of omu::Dut (which
// a coverage build's counts are written from, as a Dut's are: omu/sim/dut.h).
struct Comb {
  Comb() : ctx(std::make_unique<VerilatedContext>()), model(std::make_unique<V>(ctx.get(), "TOP")) {}
  ~Comb() {
    model->final();
#if VM_COVERAGE
    ctx->coveragep()->write(omu::coverage_file_name().c_str());
#endif
  }
  V* operator->() { return model.get(); }
  void eval() { model->eval(); }
  std::unique_ptr<VerilatedContext> ctx;
  std::unique_ptr<V> model;
};

bool same(uint32_t a, uint32_t b) { return (sf::is_nan(a) && sf::is_nan(b)) || a == b; }

struct Counter {
  uint64_t n = 0, bad = 0;
  void check(bool ok, const std::string& what) {
    ++n;
    if (!ok && bad++ < 10) ADD_FAILURE() << what;
  }
};

std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "%08x", v);
  return b;
}

TEST(OMU_RAY_UNIT_SUITE, MatchesModelAndHost) {
  const uint64_t seed = omu::tb::seed(0x0517);
  omu::raytest::Rng r(seed);
#if OMU_RAY_UNIT == OMU_UNIT_FDIV || OMU_RAY_UNIT == OMU_UNIT_FSQRT
  omu::Dut<V> dut;
#else
  Comb dut;
#endif
  Counter c;
#if OMU_RAY_UNIT == OMU_UNIT_FADD || OMU_RAY_UNIT == OMU_UNIT_FMUL
  dut->en_i = 1;
  for (int i = 0; i < 1000000; ++i) {
    const uint32_t a = rand_f32(r), b = (i & 1) ? near_f32(r, a) : rand_f32(r);
    dut->a_i = a;
    dut->b_i = b;
    dut.eval();
    const uint32_t got = dut->y_o;
    volatile float fa = f32_from_bits(a), fb = f32_from_bits(b);
#if OMU_RAY_UNIT == OMU_UNIT_FADD
    const uint32_t model = sf::add(a, b), host = f32_bits(fa + fb);
#else
    const uint32_t model = sf::mul(a, b), host = f32_bits(fa * fb);
#endif
    c.check(same(got, model) && same(got, host),
            "a=" + hex(a) + " b=" + hex(b) + " rtl " + hex(got) + " model " + hex(model) + " host " + hex(host));
  }
#elif OMU_RAY_UNIT == OMU_UNIT_FDIV || OMU_RAY_UNIT == OMU_UNIT_FSQRT
  dut->start_i = 0;
  dut->clr_i = 0;
  dut.reset();
  for (int i = 0; i < 150000; ++i) {
    const uint32_t a = rand_f32(r), b = (i & 1) ? near_f32(r, a) : rand_f32(r);
    dut->a_i = a;
#if OMU_RAY_UNIT == OMU_UNIT_FDIV
    dut->b_i = b;
#endif
    dut->start_i = 1;
    dut.tick();
    dut->start_i = 0;
    // Scramble the operands: the unit must have latched them.
    dut->a_i = uint32_t(r());
#if OMU_RAY_UNIT == OMU_UNIT_FDIV
    dut->b_i = uint32_t(r());
#endif
    unsigned cycles = 1;
    while (dut->busy_o && cycles < 100) {
      dut.tick();
      ++cycles;
    }
    const uint32_t got = dut->y_o;
    volatile float fa = f32_from_bits(a), fb = f32_from_bits(b);
#if OMU_RAY_UNIT == OMU_UNIT_FDIV
    const uint32_t model = sf::div(a, b), host = f32_bits(fa / fb);
#else
    (void)fb;
    const uint32_t model = sf::sqrt(a), host = f32_bits(static_cast<float>(std::sqrt(static_cast<double>(fa))));
#endif
    c.check(cycles <= 30 && same(got, model) && same(got, host),
            "a=" + hex(a) + " b=" + hex(b) + " rtl " + hex(got) + " model " + hex(model) + " host " + hex(host) +
                " cycles " + std::to_string(cycles));
  }
  EXPECT_FALSE(dut.error());
#elif OMU_RAY_UNIT == OMU_UNIT_F2FIX
  const float scales[] = {5.0f, 10.0f, 20.0f, 12.5f, 0.001f, 1e6f};
  dut->en_i = 1;
  for (int i = 0; i < 1000000; ++i) {
    uint32_t cc = rand_f32(r);
    uint32_t s = f32_bits(scales[r() % 6]);
    if (i % 3 == 0) cc = f32_bits(std::uniform_real_distribution<float>(-7000.0f, 7000.0f)(r));
    if (i % 7 == 0) s = rand_f32(r);
    dut->c_i = cc;
    dut->scale_i = s;
    dut.eval();
    int64_t fx = 0;
    const bool ok = omu::ray_to_fixed(cc, s, omu::kRayFracW, &fx);
    const uint64_t mask = (uint64_t(1) << (17 + omu::kRayFracW)) - 1;
    bool eq = bool(dut->ok_o) == ok;
    if (ok) eq = eq && (uint64_t(dut->fix_o) == (uint64_t(fx) & mask)) && dut->key_o == omu::ray_fixed_key(fx, omu::kRayFracW);
    c.check(eq, "c=" + hex(cc) + " scale=" + hex(s) + " rtl ok " + std::to_string(dut->ok_o) + " model ok " +
                    std::to_string(ok));
  }
#elif OMU_RAY_UNIT == OMU_UNIT_FLESQ
  dut->en_i = 1;
  for (int i = 0; i < 1000000; ++i) {
    uint32_t m = rand_f32(r) & 0x7fffffffu;
    if (!sf::is_finite(m) || m == 0) m = 0x41f00000u;
    uint32_t s = (i & 1) ? near_f32(r, f32_bits(f32_from_bits(m) * f32_from_bits(m))) & 0x7fffffffu
                         : rand_f32(r) & 0x7fffffffu;
    dut->s_i = s;
    dut->m_i = m;
    dut.eval();
    const bool model = sf::le_square(s, m);
    const bool host = std::sqrt(double(f32_from_bits(s))) <= double(f32_from_bits(m));
    c.check(bool(dut->le_o) == model && model == host, "s=" + hex(s) + " m=" + hex(m));
  }
#endif
  std::printf("[ray] unit %d: %llu operations, %llu mismatches\n", OMU_RAY_UNIT, (unsigned long long)c.n,
              (unsigned long long)c.bad);
  EXPECT_EQ(c.bad, 0u);
}

#if OMU_RAY_UNIT == OMU_UNIT_FLESQ
// m with a significand below sqrt(2) (m * m below 2 in the significand, the normalization
// step of the square) and s at m * m and its float neighbours, against the model and the host.
TEST(OMU_RAY_UNIT_SUITE, SquaresOfSmallSignificands) {
  Comb dut;
  dut->en_i = 1;
  Counter c;
  const float sigs[] = {1.0f, 1.0000001f, 1.1f, 1.25f, 1.3f, 1.4142f, 1.4143f, 1.5f, 1.99f};
  const int exps[] = {-60, -3, 0, 1, 5, 20, 60};
  for (float sig : sigs) {
    for (int e : exps) {
      const float mf = std::ldexp(sig, e);
      const uint32_t m = f32_bits(mf);
      const uint32_t sq = f32_bits(mf * mf);
      for (int d = -2; d <= 2; ++d) {
        const uint32_t s = uint32_t(int64_t(sq) + d);
        dut->s_i = s;
        dut->m_i = m;
        dut.eval();
        const bool model = sf::le_square(s, m);
        const bool host = std::sqrt(double(f32_from_bits(s))) <= double(f32_from_bits(m));
        c.check(bool(dut->le_o) == model && model == host, "s=" + hex(s) + " m=" + hex(m));
      }
    }
  }
  std::printf("[ray] unit %d: %llu squares, %llu mismatches\n", OMU_RAY_UNIT, (unsigned long long)c.n,
              (unsigned long long)c.bad);
  EXPECT_EQ(c.bad, 0u);
}
#endif

#if OMU_RAY_UNIT != OMU_UNIT_FDIV && OMU_RAY_UNIT != OMU_UNIT_FSQRT
// en_i = 0 (operand isolation): every output is 0 whatever the operands, and the unit works
// again as soon as it is enabled.
TEST(OMU_RAY_UNIT_SUITE, DisabledOutputsAreZero) {
  const uint64_t seed = omu::tb::seed(0x0e0a);
  omu::raytest::Rng r(seed);
  Comb dut;
  Counter c;
  for (int i = 0; i < 100000; ++i) {
    const uint32_t a = rand_f32(r), b = (i & 1) ? near_f32(r, a) : rand_f32(r);
#if OMU_RAY_UNIT == OMU_UNIT_FADD || OMU_RAY_UNIT == OMU_UNIT_FMUL
    dut->a_i = a;
    dut->b_i = b;
#elif OMU_RAY_UNIT == OMU_UNIT_F2FIX
    dut->c_i = a;
    dut->scale_i = b;
#else
    dut->s_i = a;
    dut->m_i = b;
#endif
    dut->en_i = 0;
    dut.eval();
#if OMU_RAY_UNIT == OMU_UNIT_FADD || OMU_RAY_UNIT == OMU_UNIT_FMUL
    c.check(dut->y_o == 0, "disabled: a=" + hex(a) + " b=" + hex(b) + " y " + hex(dut->y_o));
#elif OMU_RAY_UNIT == OMU_UNIT_F2FIX
    c.check(dut->ok_o == 0 && dut->fix_o == 0 && dut->key_o == 0, "disabled: c=" + hex(a) + " scale=" + hex(b));
#else
    c.check(dut->le_o == 0, "disabled: s=" + hex(a) + " m=" + hex(b));
#endif
    // Enabled again with the same operands: the result of the unit.
    dut->en_i = 1;
    dut.eval();
#if OMU_RAY_UNIT == OMU_UNIT_FADD
    c.check(same(dut->y_o, sf::add(a, b)), "enabled: a=" + hex(a) + " b=" + hex(b));
#elif OMU_RAY_UNIT == OMU_UNIT_FMUL
    c.check(same(dut->y_o, sf::mul(a, b)), "enabled: a=" + hex(a) + " b=" + hex(b));
#elif OMU_RAY_UNIT == OMU_UNIT_F2FIX
    int64_t fx = 0;
    const bool ok = omu::ray_to_fixed(a, b, omu::kRayFracW, &fx);
    const uint64_t mask = (uint64_t(1) << (17 + omu::kRayFracW)) - 1;
    bool eq = bool(dut->ok_o) == ok;
    if (ok) eq = eq && (uint64_t(dut->fix_o) == (uint64_t(fx) & mask)) && dut->key_o == omu::ray_fixed_key(fx, omu::kRayFracW);
    c.check(eq, "enabled: c=" + hex(a) + " scale=" + hex(b));
#else
    // le_square's domain: s >= 0, m finite and > 0 (MatchesModelAndHost draws from it).
    const uint32_t s = a & 0x7fffffffu, m = b & 0x7fffffffu;
    if (sf::is_finite(m) && m != 0) {
      dut->s_i = s;
      dut->m_i = m;
      dut.eval();
      c.check(bool(dut->le_o) == sf::le_square(s, m), "enabled: s=" + hex(s) + " m=" + hex(m));
    }
#endif
  }
  std::printf("[ray] unit %d: %llu disabled/enabled checks, %llu mismatches\n", OMU_RAY_UNIT,
              (unsigned long long)c.n, (unsigned long long)c.bad);
  EXPECT_EQ(c.bad, 0u);
}
#endif

#if OMU_RAY_UNIT == OMU_UNIT_FDIV || OMU_RAY_UNIT == OMU_UNIT_FSQRT
// clr_i in the middle of an operation: at the next edge the unit is in its reset state
// (busy_o low, y_o 0), and the next operation after it is exact again.
TEST(OMU_RAY_UNIT_SUITE, ClearWhileBusyReturnsToReset) {
  const uint64_t seed = omu::tb::seed(0x0c1e);
  omu::raytest::Rng r(seed);
  omu::Dut<V> dut;
  dut->start_i = 0;
  dut->clr_i = 0;
  dut.reset();
  for (int i = 0; i < 200; ++i) {
    // Finite, non-zero, positive operands keep the unit busy for its full iteration count.
    const uint32_t a = 0x3f800000u | (uint32_t(r()) & 0x007fffffu);
    const uint32_t b = 0x40000000u | (uint32_t(r()) & 0x007fffffu);
    dut->a_i = a;
#if OMU_RAY_UNIT == OMU_UNIT_FDIV
    dut->b_i = b;
#endif
    dut->start_i = 1;
    dut.tick();
    dut->start_i = 0;
    const unsigned wait = 1 + unsigned(r() % 20);
    for (unsigned k = 0; k < wait; ++k) dut.tick();
    ASSERT_TRUE(dut->busy_o) << "operation " << i << " finished before the clear (" << wait << " cycles)";
    dut->clr_i = 1;
    dut.tick();
    dut->clr_i = 0;
    EXPECT_FALSE(dut->busy_o) << "operation " << i;
    EXPECT_EQ(uint32_t(dut->y_o), 0u) << "operation " << i;
    // The next operation runs to its exact result.
    dut->a_i = b;
#if OMU_RAY_UNIT == OMU_UNIT_FDIV
    dut->b_i = a;
#endif
    dut->start_i = 1;
    dut.tick();
    dut->start_i = 0;
    unsigned cycles = 1;
    while (dut->busy_o && cycles < 100) {
      dut.tick();
      ++cycles;
    }
#if OMU_RAY_UNIT == OMU_UNIT_FDIV
    const uint32_t model = sf::div(b, a);
#else
    const uint32_t model = sf::sqrt(b);
#endif
    EXPECT_EQ(uint32_t(dut->y_o), model) << "a=" << hex(b) << " b=" << hex(a) << " after a clear";
  }
  EXPECT_FALSE(dut.error());
}
#endif

}  // namespace
