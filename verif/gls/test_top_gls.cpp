// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Gate-level simulation of omu_top: the RTL omu_top and the generic netlist of make synth's
// generic flow of omu_top (scripts/gls_netlist.sh) side by side in omu_top_gls
// (verif/gls/omu_top_gls.sv); every AXI4-Lite output compared at every rising edge (a
// difference is an $error: the harness counts it as an RTL assertion failure). The host
// driver talks to the netlist over AXI4-Lite (omu::SimSession), with the AccelModel and
// OctoMap mirroring it: points of the embedded scan.dat, then the counters against the model
// and the map against OctoMap (every leaf queried, the tree read back).
//
// Not in ctest (the netlist takes Yosys about 10 minutes, docs/verification.md): make gls-top.
// OMU_GLS_TOP_POINTS: points to stream (default 64), spread over the whole scan.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "Vomu_top_gls.h"
#include "gls_sram.h"
#include "omu/ref/octomap_ref.h"
#include "omu/sim/sim_session.h"
#include "tb.h"

namespace {

// omu_top's default Rows: the netlist is synthesized at the default parameters.
constexpr unsigned kRows = 4096;

size_t points_wanted() {
  const char* v = std::getenv("OMU_GLS_TOP_POINTS");
  return v && *v ? std::strtoull(v, nullptr, 0) : size_t{64};
}

TEST(TopGls, ScanDatPointsMatchRtlModelAndOctomap) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const uint64_t seed = omu::tb::seed();
  const auto scans = omu::ref::load_scan_dat(dat);
  ASSERT_FALSE(scans.empty());
  const auto& scan = scans.front();
  const size_t n = std::min(points_wanted(), scan.points.size());
  ASSERT_GT(n, 0u);
  const size_t stride = scan.points.size() / n;
  omu::Dice dice(seed);
  const size_t first = dice.below(stride);

  omu::gls::set_sram_seed(seed);
  omu::MapConfig cfg;
  cfg.resolution = 0.2;
  omu::SimSession<Vomu_top_gls> s(kRows, cfg, omu::AxiLiteTiming{}, seed);
  // 72 SRAMs per side (8 PEs x (8 banks + the prune stack)), each initialised once.
  EXPECT_EQ(omu::gls::sram_instances().size(), 144u);
  const auto t0 = std::chrono::steady_clock::now();

  s.set_origin(scan.origin.x(), scan.origin.y(), scan.origin.z());
  s.begin_scan();
  for (size_t i = 0; i < n; ++i) {
    const auto& p = scan.points[first + i * stride];
    s.point(p.x(), p.y(), p.z());
  }
  s.end_scan();
  s.drv().wait_idle();
  const auto c = s.drv().counters();
  const omu::CounterCheck cc = s.check_counters();
  EXPECT_TRUE(cc.ok()) << cc.mismatches << " of " << cc.compared << " counters differ";
  const omu::MapCheck mc = s.check_map();
  EXPECT_TRUE(mc.ok()) << mc.summary();
  s.dut().tick();  // the outputs after the last edge, compared at one more edge
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  auto& dut = s.dut();
  EXPECT_EQ(dut->gls_cycles_o, dut.cycle()) << "the comparison did not run at every edge";
  EXPECT_EQ(dut->gls_mismatches_o, 0u) << omu::tb::replay();
  const omu::HarnessErrors e = s.harness_errors();
  EXPECT_TRUE(e.ok()) << "the simulation failed: " << e.summary() << "\n  replay: " << omu::tb::replay();
  std::printf("[gls] omu_top, scan.dat %zu points (every %zu-th from %zu) at 0.2 m: %llu rays, %llu voxel "
              "updates; %llu counters equal the model; %s\n",
              n, stride, first, (unsigned long long)c.rays, (unsigned long long)c.voxel_updates,
              (unsigned long long)cc.compared, mc.summary().c_str());
  std::printf("[gls] %llu cycles, 8 AXI4-Lite outputs of omu_top compared at every edge: %llu cycles differ; "
              "%.1f s (%.0f cycles/s)\n",
              (unsigned long long)dut->gls_cycles_o, (unsigned long long)dut->gls_mismatches_o, secs,
              double(dut->gls_cycles_o) / secs);
}

}  // namespace
