// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::MmioRegion / omu::MmioAxiLite (omu/driver/mmio.h) against fake mappings: an ordinary file
// stands in for /dev/uioN or /dev/mem (mmap MAP_SHARED of a file behaves like a device
// window for loads and stores), a temporary directory for sysfs. The host driver runs over
// it unchanged.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "omu/driver/driver.h"
#include "omu/driver/mmio.h"
#include "omu/driver/omu_regs.h"
#include "sim_test_util.h"

namespace {

namespace r = omu::regs;
using omu::test::read_file;
using omu::test::TempDir;
using omu::test::write_file;

// A zero-filled "device" file of `bytes` bytes.
std::string make_device(const TempDir& d, const std::string& name, size_t bytes) {
  const std::string p = d.path(name);
  write_file(p, std::string(bytes, '\0'));
  return p;
}

uint32_t file_word(const std::string& path, size_t off) {
  const std::string s = read_file(path);
  uint32_t v = 0;
  EXPECT_LE(off + 4, s.size());
  if (off + 4 <= s.size()) std::memcpy(&v, s.data() + off, 4);
  return v;
}

TEST(Mmio, WordsReachTheMappedFile) {
  TempDir d;
  const std::string dev = make_device(d, "dev", 8192);
  omu::MmioAxiLite bus(omu::MmioRegion(dev, 0, 4096));
  EXPECT_EQ(bus.size(), 4096u);
  bus.write32(0x000, 0x4f4d5531);
  bus.write32(0xffc, 0xdeadbeef);
  EXPECT_EQ(bus.read32(0x000), 0x4f4d5531u);
  EXPECT_EQ(bus.read32(0xffc), 0xdeadbeefu);
  EXPECT_EQ(bus.last_resp(), omu::AxiResp::kOkay);
  EXPECT_EQ(bus.reads(), 2u);
  EXPECT_EQ(bus.writes(), 2u);
  EXPECT_EQ(file_word(dev, 0x000), 0x4f4d5531u);
  EXPECT_EQ(file_word(dev, 0xffc), 0xdeadbeefu);
  EXPECT_EQ(file_word(dev, 0x1000), 0u) << "a store outside the window reached the file";
}

TEST(Mmio, OffsetThatIsNotPageAligned) {
  TempDir d;
  const std::string dev = make_device(d, "dev", 3 * 4096);
  omu::MmioAxiLite bus(omu::MmioRegion(dev, 0x1010, 0x100));
  bus.write32(0x0, 0x11223344);
  bus.write32(0xfc, 0x55667788);
  EXPECT_EQ(file_word(dev, 0x1010), 0x11223344u);
  EXPECT_EQ(file_word(dev, 0x110c), 0x55667788u);
  EXPECT_THROW(bus.read32(0x100), std::out_of_range);
}

TEST(Mmio, ByteStrobesWriteOnlyTheirLanes) {
  TempDir d;
  const std::string dev = make_device(d, "dev", 4096);
  omu::MmioAxiLite bus(omu::MmioRegion(dev, 0, 4096));
  bus.write32(0x10, 0xaabbccdd);
  bus.write32(0x10, 0x11223344, 0x5);  // lanes 0 and 2
  EXPECT_EQ(bus.read32(0x10), 0xaa22cc44u);
  bus.write32(0x10, 0x99000000, 0x8);
  EXPECT_EQ(bus.read32(0x10), 0x9922cc44u);
  bus.write32(0x10, 0xffffffff, 0x0);  // no lane: nothing changes
  EXPECT_EQ(bus.read32(0x10), 0x9922cc44u);
}

TEST(Mmio, AccessesTheSlaveWouldRefuseNeverReachTheBus) {
  TempDir d;
  const std::string dev = make_device(d, "dev", 4096);
  omu::MmioAxiLite bus(omu::MmioRegion(dev, 0, 4096));
  EXPECT_THROW(bus.read32(0x1000), std::out_of_range);
  EXPECT_THROW(bus.write32(0xffe, 1), std::invalid_argument);
  EXPECT_THROW(bus.read32(0x2), std::invalid_argument);
  EXPECT_THROW(bus.write32(0xfffffffc, 1), std::out_of_range);
  EXPECT_EQ(bus.reads() + bus.writes(), 0u);
  EXPECT_EQ(read_file(dev), std::string(4096, '\0'));
}

TEST(Mmio, UioDeviceSizedFromSysfs) {
  TempDir d;
  const size_t page = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
  const std::string dev = make_device(d, "uio3", 2 * page);
  std::filesystem::create_directories(d.path("sys/class/uio/uio3/maps/map0"));
  std::filesystem::create_directories(d.path("sys/class/uio/uio3/maps/map1"));
  write_file(d.path("sys/class/uio/uio3/maps/map0/size"), "0x1000\n");
  write_file(d.path("sys/class/uio/uio3/maps/map1/size"), "0x20\n");
  {
    omu::MmioAxiLite bus(omu::MmioRegion::open_uio(dev, 0, d.path("sys")));
    EXPECT_EQ(bus.size(), 0x1000u);
    bus.write32(0x8, 0x01020304);
  }
  EXPECT_EQ(file_word(dev, 0x8), 0x01020304u);
  {
    // Map 1 sits at mmap offset 1 page (the UIO convention).
    omu::MmioAxiLite bus(omu::MmioRegion::open_uio(dev, 1, d.path("sys")));
    EXPECT_EQ(bus.size(), 0x20u);
    bus.write32(0x1c, 0xcafef00d);
    EXPECT_THROW(bus.read32(0x20), std::out_of_range);
  }
  EXPECT_EQ(file_word(dev, page + 0x1c), 0xcafef00du);
}

TEST(Mmio, ClearErrors) {
  TempDir d;
  const std::string dev = make_device(d, "uio0", 4096);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("(no exception)");
  };
  // No such device file.
  EXPECT_NE(message([&] { omu::MmioRegion(d.path("missing"), 0, 4096); }).find(d.path("missing")), std::string::npos);
  // No sysfs entry: names the file it looked for.
  EXPECT_NE(message([&] { omu::MmioRegion::open_uio(dev, 0, d.path("sys")); }).find("maps/map0/size"),
            std::string::npos);
  // Not a UIO name.
  EXPECT_NE(message([&] { omu::MmioRegion::open_uio(d.path("dev"), 0, d.path("sys")); }).find("not a UIO device"),
            std::string::npos);
  // A malformed size.
  std::filesystem::create_directories(d.path("sys/class/uio/uio0/maps/map0"));
  write_file(d.path("sys/class/uio/uio0/maps/map0/size"), "lots\n");
  EXPECT_NE(message([&] { omu::MmioRegion::open_uio(dev, 0, d.path("sys")); }).find("expected a size"),
            std::string::npos);
  // Zero size, empty window.
  EXPECT_THROW(omu::MmioRegion(dev, 0, 0), std::invalid_argument);
  EXPECT_THROW(omu::MmioAxiLite(nullptr, 4096), std::invalid_argument);
}

// The host driver over the fake window: it identifies the device from the ID/PARAMS/ROWS
// words a real OMU would hold, and configure() stores every configuration register at its
// address from the generated register map.
TEST(Mmio, DriverRunsOverTheMapping) {
  TempDir d;
  const std::string dev = make_device(d, "dev", 4096);
  omu::MmioAxiLite bus(omu::MmioRegion(dev, 0, 4096));
  bus.write32(r::kId, r::kIdReset);
  bus.write32(r::kVersion, r::kVersionReset);
  bus.write32(r::kParams, (8u << r::kParamsNumPesShift) | (16u << r::kParamsTreeDepthShift) |
                              (12u << r::kParamsLogoddsFracShift));
  bus.write32(r::kRows, 4096);
  bus.write32(r::kQueues, (16u << r::kQueuesCmdFifoDepthShift) | (8u << r::kQueuesPeQueueDepthShift));
  omu::Driver drv(bus);
  EXPECT_EQ(drv.info().num_pes, 8u);
  EXPECT_EQ(drv.info().rows, 4096u);
  EXPECT_EQ(drv.info().cmd_fifo_depth, 16u);
  EXPECT_EQ(drv.info().pe_queue_depth, 8u);
  omu::MapConfig cfg;
  cfg.resolution = 0.1;
  cfg.max_range = 5.0;
  drv.configure(cfg);
  float scale = 0, range = 0;
  const uint32_t s = file_word(dev, r::kResScale), m = file_word(dev, r::kMaxRange);
  std::memcpy(&scale, &s, 4);
  std::memcpy(&range, &m, 4);
  EXPECT_EQ(scale, 10.0f);
  EXPECT_EQ(range, 5.0f);
  EXPECT_EQ(file_word(dev, r::kHit), uint32_t(uint16_t(cfg.params.hit)));
  EXPECT_EQ(file_word(dev, r::kOccThres), uint32_t(uint16_t(cfg.params.occ_thres)));

  bus.write32(r::kId, 0x12345678);
  EXPECT_THROW(omu::Driver{bus}, omu::DriverError);
}

}  // namespace
