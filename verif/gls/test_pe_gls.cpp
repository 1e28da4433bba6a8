// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Gate-level simulation of omu_pe: the RTL PE and the generic netlist of make synth's generic
// flow (scripts/gls_netlist.sh) side by side in omu_pe_gls (verif/gls/omu_pe_gls.sv), on the
// same inputs; every output compared at every rising edge inside the simulation (a difference
// is an $error naming the cycle, the output and both values, and fails the test through
// PeDriver's per-cycle error check). The driver talks to the netlist: its handshakes, its
// responses, and at the end its counters, allocator and every node word against the
// bit-exact PeModel.
//
// Stimulus (one seed, omu::tb::seed()): a window of the real-scan stream (the embedded
// scan.dat, ray semantics at 0.2 m, the updates in the first-level octant of the sensor
// origin, the start of the window drawn from the seed) under random source idles and sink
// stalls, with queries and node-word readbacks mixed in, one OpClear and err_clear pulses;
// then a dense 8x8x8 block (prunes, no-ops, expansions); then sparse keys until the memory
// is full (refused updates, overflow_o); then a soft reset (clr_i) in the middle of an update
// and more updates.
//
// PlantedGateIsCaught: the same stimulus through a netlist with one gate complemented
// (scripts/gls_netlist.sh --plant, the net in verif/gls/CMakeLists.txt) must make the
// comparison report a difference.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <string>
#include <vector>

#include "Vomu_pe_gls.h"
#include "Vomu_pe_gls_planted.h"
#include "gls_sram.h"
#include "omu/ref/octomap_ref.h"
#include "omu/sim/events.h"
#include "pe_driver.h"

using omu::Key;
using omu::ref::VoxelUpdate;
using omu::tb::PeDriver;

namespace {

// omu_pe's default Rows: the netlist is synthesized at the default parameters (what make
// synth reports); omu_pe_gls's port widths check it.
constexpr unsigned kRows = 4096;
constexpr double kRes = 0.2;
// Updates of the real-scan window: OMU_GLS_WINDOW from the environment (longer runs), else
// the CMake default, which is the CI budget of the test (docs/verification.md).
size_t window_size() {
  const char* v = std::getenv("OMU_GLS_WINDOW");
  return v && *v ? std::strtoull(v, nullptr, 0) : size_t{OMU_GLS_WINDOW};
}

// The updates of scan.dat in ray semantics at 0.2 m that fall into the first-level octant of
// the sensor origin (the first update of a ray is the origin's voxel): every ray starts in it,
// so every part of the scan has updates there.
std::vector<VoxelUpdate> scan_octant_stream(const std::string& dat, int* octant) {
  const auto all = omu::ref::ray_updates(omu::ref::load_scan_dat(dat), kRes, -1, -1, 0);
  *octant = all.empty() ? 0 : int(omu::child_index(all.front().key, 0));
  std::vector<VoxelUpdate> ups;
  for (const auto& u : all)
    if (int(omu::child_index(u.key, 0)) == *octant) ups.push_back(u);
  return ups;
}

Key random_key_in(omu::Dice& d, int octant) {
  return Key{static_cast<uint16_t>((octant & 1) << 15 | (d.bits() & 0x7fff)),
             static_cast<uint16_t>(((octant >> 1) & 1) << 15 | (d.bits() & 0x7fff)),
             static_cast<uint16_t>(((octant >> 2) & 1) << 15 | (d.bits() & 0x7fff))};
}

// What one run of the stimulus did (printed by the test).
struct RunSummary {
  size_t window = 0, start = 0, stream = 0, clear_at = 0, more = 0;
  uint64_t scan_updates = 0, scan_prunes = 0, scan_expands = 0, scan_rows = 0;
  uint64_t queries = 0, reads = 0, reads_checked = 0;
  uint64_t block_prunes = 0, block_expands = 0, sparse = 0, refused = 0;
  bool block_cleared = false;  // an OpClear before the block (the window filled the memory)
};

// The stimulus of the test (file comment), from `seed`, through `dut` (its netlist side),
// with the checks against PeModel. Returns early when a check failed fatally or the
// comparison found a difference (which the driver has reported).
template <class M>
void run_stimulus(omu::Dut<M>& dut, uint64_t seed, const std::vector<VoxelUpdate>& ups, int octant,
                  RunSummary* r) {
  const std::string replay = omu::tb::replay(seed);
  omu::Dice dice(seed);
  const size_t window = std::min(window_size(), ups.size() - 1);
  ASSERT_GT(window, 0u);
  const size_t start = dice.below(ups.size() - window);
  const omu::Pattern pat{"BothRandom", omu::Gate::percent(25), omu::Gate::percent(50)};
  PeDriver<M> pe(dut, kRows, pat, seed ^ 0x9e3779b9);
  pe.set_replay(replay);
  auto stop = [&] { return ::testing::Test::HasFatalFailure() || dut->gls_mismatches_o != 0; };
  r->window = window;
  r->start = start;
  r->stream = ups.size();

  // 1. The real-scan window, with queries, readbacks, one OpClear and err_clear pulses.
  std::deque<Key> recent;
  r->clear_at = window / 4 + dice.below(window / 4 + 1);
  for (size_t i = 0; i < window; ++i) {
    const VoxelUpdate& u = ups[start + i];
    pe.update(u.key, u.hit);
    recent.push_back(u.key);
    if (recent.size() > 256) recent.pop_front();
    if (dice.chance(1, 48)) {  // a voxel of the last 256 updates
      pe.query(recent[dice.below(recent.size())]);
      ++r->queries;
    }
    if (dice.chance(1, 256)) {  // anywhere in the octant (mostly unknown)
      pe.query(random_key_in(dice, octant));
      ++r->queries;
    }
    if (dice.chance(1, 192)) {  // any word of the memory, written or not
      const uint32_t row = static_cast<uint32_t>(dice.below(kRows));
      const unsigned bank = static_cast<unsigned>(dice.below(omu::kNumBanks));
      const uint64_t w = pe.read_word(row, bank);
      ++r->reads;
      if (pe.model().row_live(row)) {
        EXPECT_EQ(w, pe.model().word(row, bank)) << "row " << row << " bank " << bank << "; " << replay;
        ++r->reads_checked;
      }
    }
    if (dice.chance(1, 1024)) pe.pulse_err_clear();
    if (i == r->clear_at) pe.clear_map();
    if (stop()) return;
  }
  r->scan_updates = dut->cnt_updates_o;
  r->scan_prunes = dut->cnt_prunes_o;
  r->scan_expands = dut->cnt_expands_o;
  r->scan_rows = dut->rows_hwm_o;

  // 2. A dense 8^3 block beside the window's last voxel (a window of the ray stream seldom
  //    covers all 8 siblings of a node, so it seldom prunes): every voxel hit until the clamp
  //    (prunes cascading over three levels, then no-ops on the pruned node), then misses at
  //    random voxels inside (expansions).
  // A long window can leave the memory (nearly) full; the block needs about 90 new rows.
  r->block_cleared = dut->rows_used_o + 256 > kRows;
  if (r->block_cleared) pe.clear_map();
  const Key last = ups[start + window - 1].key;
  const Key base{static_cast<uint16_t>(last.x & ~7u), static_cast<uint16_t>(last.y & ~7u),
                 static_cast<uint16_t>(last.z & ~7u)};
  auto in_block = [&](unsigned i) {
    return Key{static_cast<uint16_t>(base.x + (i & 7)), static_cast<uint16_t>(base.y + ((i >> 3) & 7)),
               static_cast<uint16_t>(base.z + (i >> 6))};
  };
  for (int pass = 0; pass < 6; ++pass)
    for (unsigned i = 0; i < 512; ++i) {
      pe.update(in_block(i), true);
      if (stop()) return;
    }
  pe.query(in_block(0));
  for (int i = 0; i < 64; ++i) {
    pe.update(in_block(static_cast<unsigned>(dice.below(512))), false);
    if (i % 8 == 0) pe.query(in_block(static_cast<unsigned>(dice.below(512))));
    if (stop()) return;
  }
  pe.expect_memory_equal();
  if (stop()) return;
  r->block_prunes = dut->cnt_prunes_o - r->scan_prunes;
  r->block_expands = dut->cnt_expands_o - r->scan_expands;
  EXPECT_GE(r->block_prunes, 73u) << "the block did not prune fully; " << replay;  // 64 + 8 + 1
  EXPECT_GT(r->block_expands, 0u) << replay;
  EXPECT_GT(dut->cnt_noops_o, 0u) << replay;

  // 3. Sparse keys until the memory is full: refused updates, overflow_o, refusal events
  //    (4 refusals in this part; a long window may have had refusals of its own).
  const uint64_t refused_before = dut->cnt_refused_o;
  while (dut->cnt_refused_o < refused_before + 4 && r->sparse < 4 * kRows) {
    pe.update(random_key_in(dice, octant), dice.chance(1, 2));
    ++r->sparse;
    if (stop()) return;
  }
  pe.expect_memory_equal();
  if (stop()) return;
  EXPECT_GE(dut->cnt_refused_o, refused_before + 4) << replay;  // one more may be in flight
  EXPECT_TRUE(dut->overflow_o) << replay;
  r->refused = dut->cnt_refused_o - refused_before;
  pe.pulse_err_clear();
  EXPECT_FALSE(dut->overflow_o) << replay;

  // 4. A soft reset while an update is walking, then more of the scan (compared with the
  //    RTL only: PeModel has no soft reset).
  //    The updates after the window, from the stream's start again if the window ends it.
  r->more = 2000;
  for (size_t i = 0; i < r->more; ++i) {
    const VoxelUpdate& u = ups[(start + window + i) % ups.size()];
    pe.update(u.key, u.hit);
    if (i == 10) {
      dut->clr_i = 1;
      pe.cycle();
      dut->clr_i = 0;
    }
    if (stop()) return;
  }
  pe.drain();
  pe.cycle();  // the outputs after the last edge, compared at one more edge
}

TEST(PeGls, RealScanStreamMatchesRtlAndModel) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const uint64_t seed = omu::tb::seed();
  const std::string replay = omu::tb::replay(seed);
  int octant = 0;
  const std::vector<VoxelUpdate> ups = scan_octant_stream(dat, &octant);

  omu::events::set_record(false);
  omu::gls::set_sram_seed(seed);
  omu::Dut<Vomu_pe_gls> dut;
  // 9 SRAMs per side (8 banks and the prune stack), each initialised once.
  EXPECT_EQ(omu::gls::sram_instances().size(), 18u);
  const auto t0 = std::chrono::steady_clock::now();
  RunSummary r;
  run_stimulus(dut, seed, ups, octant, &r);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  omu::events::set_record(true);
  if (::testing::Test::HasFatalFailure()) return;
  // The comparison ran at every rising edge and found nothing.
  EXPECT_EQ(dut->gls_cycles_o, dut.cycle()) << "the comparison did not run at every edge; " << replay;
  EXPECT_EQ(dut->gls_mismatches_o, 0u) << replay;
  EXPECT_EQ(dut.error_count(), 0u) << replay;

  std::printf(
      "[gls] scan.dat 0.2 m octant %d: %zu updates from %zu of %zu (OpClear after %zu): %llu updates, "
      "%llu prunes, %llu expansions, %llu rows high-water; %llu queries, %llu readbacks (%llu checked "
      "against the model); the 8^3 block%s: %llu prunes, %llu expansions; %llu sparse updates to a "
      "full memory (%llu refused); %zu updates around a soft reset\n",
      octant, r.window, r.start, r.stream, r.clear_at + 1, (unsigned long long)r.scan_updates,
      (unsigned long long)r.scan_prunes, (unsigned long long)r.scan_expands, (unsigned long long)r.scan_rows,
      (unsigned long long)r.queries, (unsigned long long)r.reads, (unsigned long long)r.reads_checked,
      r.block_cleared ? " (after an OpClear: the memory was full)" : "", (unsigned long long)r.block_prunes, (unsigned long long)r.block_expands, (unsigned long long)r.sparse,
      (unsigned long long)r.refused, r.more);
  std::printf("[gls] %llu cycles, 18 outputs of omu_pe compared at every edge: %llu cycles differ; %.1f s (%.0f cycles/s)\n",
              (unsigned long long)dut->gls_cycles_o, (unsigned long long)dut->gls_mismatches_o, secs,
              double(dut->gls_cycles_o) / secs);
}

// The planted bug: the same stimulus through the netlist with one gate complemented must make
// the comparison report a difference, and the driver fail on it (its failures are intercepted
// here and counted, so this test passes only if they happen).
TEST(PeGls, PlantedGateIsCaught) {
  OMU_REQUIRE_DATA(dat, omu::tb::DataSet::kRepo, "scan.dat.bz2");
  const uint64_t seed = omu::tb::seed();
  int octant = 0;
  const std::vector<VoxelUpdate> ups = scan_octant_stream(dat, &octant);

  omu::events::set_record(false);
  omu::gls::set_sram_seed(seed);
  omu::Dut<Vomu_pe_gls_planted> dut;
  RunSummary r;
  ::testing::TestPartResultArray failures;
  testing::internal::CaptureStdout();
  {
    ::testing::ScopedFakeTestPartResultReporter intercept(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
    try {
      run_stimulus(dut, seed, ups, octant, &r);
    } catch (const std::exception& e) {  // the driver throws after an RTL error in a handshake
      std::printf("[gls] stimulus stopped: %s\n", e.what());
    }
  }
  std::fflush(stdout);
  const std::string out = testing::internal::GetCapturedStdout();
  omu::events::set_record(true);
  std::printf("%s", out.c_str());
  EXPECT_GT(dut->gls_mismatches_o, 0u) << "the planted gate (" << OMU_GLS_PLANT << ") was not caught";
  EXPECT_TRUE(dut.error());
  EXPECT_NE(out.find("[gls] cycle "), std::string::npos) << out;
  EXPECT_NE(out.find(" differs: rtl 0x"), std::string::npos) << out;
  ASSERT_GT(failures.size(), 0) << "the driver did not fail on the difference";
  EXPECT_NE(std::string(failures.GetTestPartResult(0).message()).find("assertion failed in the RTL"),
            std::string::npos)
      << failures.GetTestPartResult(0).message();
  std::printf("[gls] planted gate (%s): caught, %d driver failure(s) intercepted, %llu cycles simulated\n",
              OMU_GLS_PLANT, failures.size(), (unsigned long long)dut->gls_cycles_o);
}

}  // namespace
