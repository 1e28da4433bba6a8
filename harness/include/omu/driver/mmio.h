// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Memory-mapped AXI4-Lite access for OMU on a real board: the same omu::Driver that programs
// the verilated top programs the hardware through omu::MmioAxiLite.
//
//   omu::MmioRegion   an mmap()ed register window that it owns: a UIO device (/dev/uioN, map
//                     K, size from sysfs) or a physical address range of /dev/mem. Any file
//                     that supports mmap works the same way, which is how the unit tests run
//                     it against a fake mapping (verif/host/test_mmio.cpp).
//   omu::MmioAxiLite  omu::AxiLiteBus over such a window: 32-bit volatile loads and stores,
//                     byte stores for partial strobes.
//
// Responses: a CPU load or store cannot see RRESP/BRESP. OMU's slave answers SLVERR only for
// unmapped, unaligned or read-only accesses; on most SoCs such a response becomes an external
// abort (SIGBUS) rather than a value. MmioAxiLite therefore refuses every access the slave
// would refuse before it reaches the bus (outside the window, unaligned: std::out_of_range /
// std::invalid_argument) and reports OKAY for the rest; the slave's sticky ERR.axi_error bit
// (omu::Driver::errors()) still records any illegal access that another master made.
// Back-pressure needs nothing: a store to POINT_Z/VOX_Z/QUERY_Z while the command FIFO is
// full is held by the slave (no B response), so the CPU's store simply takes longer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "omu/driver/axil.h"

namespace omu {

class MmioRegion {
 public:
  // Maps [offset, offset + size) of the file at path (read/write, shared). offset need not be
  // page aligned. Throws std::runtime_error naming the path and the system error.
  MmioRegion(const std::string& path, uint64_t offset, size_t size);
  // /dev/uioN: map `map_index` of the device, its size read from
  // <sysfs>/class/uio/uioN/maps/map<K>/size (UIO selects map K with mmap offset K * page size).
  static MmioRegion open_uio(const std::string& dev, unsigned map_index = 0,
                             const std::string& sysfs = "/sys");
  // A physical address range through /dev/mem (needs root or CAP_SYS_RAWIO; O_SYNC, uncached).
  static MmioRegion open_dev_mem(uint64_t phys_base, size_t size, const std::string& path = "/dev/mem");

  ~MmioRegion();
  MmioRegion(MmioRegion&& o) noexcept;
  MmioRegion& operator=(MmioRegion&& o) noexcept;
  MmioRegion(const MmioRegion&) = delete;
  MmioRegion& operator=(const MmioRegion&) = delete;

  volatile void* base() const { return base_; }
  size_t size() const { return size_; }
  const std::string& path() const { return path_; }

 private:
  MmioRegion(const std::string& path, uint64_t offset, size_t size, int extra_open_flags);
  void release();

  std::string path_;
  int fd_ = -1;
  void* map_ = nullptr;  // page-aligned mapping
  size_t map_len_ = 0;
  volatile uint8_t* base_ = nullptr;  // map_ + (offset % page)
  size_t size_ = 0;
};

class MmioAxiLite : public AxiLiteBus {
 public:
  // A window the caller keeps alive (base must be 4-byte aligned).
  MmioAxiLite(volatile void* base, size_t size);
  // Owns the region.
  explicit MmioAxiLite(MmioRegion region);

  uint32_t read32(uint32_t addr) override;
  void write32(uint32_t addr, uint32_t data, uint8_t strb = 0xF) override;
  AxiResp last_resp() const override { return AxiResp::kOkay; }

  size_t size() const { return size_; }
  uint64_t reads() const { return reads_; }
  uint64_t writes() const { return writes_; }

 private:
  volatile uint32_t* word(uint32_t addr) const;

  std::optional<MmioRegion> region_;
  volatile uint8_t* base_ = nullptr;
  size_t size_ = 0;
  uint64_t reads_ = 0, writes_ = 0;
};

}  // namespace omu
