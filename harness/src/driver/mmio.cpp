// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/driver/mmio.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace omu {

namespace {

std::string sys_error(const std::string& what, const std::string& path) {
  return what + " " + path + ": " + std::strerror(errno);
}

std::string hex(uint64_t v) {
  char b[32];
  std::snprintf(b, sizeof b, "0x%llx", static_cast<unsigned long long>(v));
  return b;
}

}  // namespace

MmioRegion::MmioRegion(const std::string& path, uint64_t offset, size_t size) : MmioRegion(path, offset, size, 0) {}

MmioRegion::MmioRegion(const std::string& path, uint64_t offset, size_t size, int extra_open_flags) : path_(path) {
  if (size == 0) throw std::invalid_argument("MMIO window of " + path + ": size 0");
  fd_ = ::open(path.c_str(), O_RDWR | O_CLOEXEC | extra_open_flags);
  if (fd_ < 0) throw std::runtime_error(sys_error("cannot open", path));
  const uint64_t page = static_cast<uint64_t>(::sysconf(_SC_PAGESIZE));
  const uint64_t start = offset - offset % page;
  const uint64_t lead = offset - start;
  map_len_ = static_cast<size_t>((lead + size + page - 1) / page * page);
  map_ = ::mmap(nullptr, map_len_, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, static_cast<off_t>(start));
  if (map_ == MAP_FAILED) {
    map_ = nullptr;
    const std::string msg = sys_error("cannot mmap " + hex(size) + " bytes at offset " + hex(offset) + " of", path);
    release();
    throw std::runtime_error(msg);
  }
  base_ = static_cast<volatile uint8_t*>(map_) + lead;
  size_ = size;
}

MmioRegion MmioRegion::open_uio(const std::string& dev, unsigned map_index, const std::string& sysfs) {
  const size_t slash = dev.find_last_of('/');
  const std::string name = slash == std::string::npos ? dev : dev.substr(slash + 1);
  if (name.rfind("uio", 0) != 0)
    throw std::invalid_argument("open_uio: " + dev + " is not a UIO device (expected /dev/uioN)");
  const std::string size_file = sysfs + "/class/uio/" + name + "/maps/map" + std::to_string(map_index) + "/size";
  std::ifstream f(size_file);
  std::string text;
  if (!f || !(f >> text))
    throw std::runtime_error("cannot read the size of map " + std::to_string(map_index) + " of " + dev + " from " +
                             size_file + " (is the UIO driver bound, does the map exist?)");
  size_t used = 0;
  unsigned long long size = 0;
  try {
    size = std::stoull(text, &used, 0);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || size == 0)
    throw std::runtime_error(size_file + ": expected a size such as 0x1000, got \"" + text + "\"");
  const uint64_t page = static_cast<uint64_t>(::sysconf(_SC_PAGESIZE));
  return MmioRegion(dev, uint64_t(map_index) * page, static_cast<size_t>(size), 0);
}

MmioRegion MmioRegion::open_dev_mem(uint64_t phys_base, size_t size, const std::string& path) {
  return MmioRegion(path, phys_base, size, O_SYNC);
}

MmioRegion::~MmioRegion() { release(); }

MmioRegion::MmioRegion(MmioRegion&& o) noexcept
    : path_(std::move(o.path_)), fd_(std::exchange(o.fd_, -1)), map_(std::exchange(o.map_, nullptr)),
      map_len_(std::exchange(o.map_len_, 0)), base_(std::exchange(o.base_, nullptr)), size_(std::exchange(o.size_, 0)) {}

MmioRegion& MmioRegion::operator=(MmioRegion&& o) noexcept {
  if (this != &o) {
    release();
    path_ = std::move(o.path_);
    fd_ = std::exchange(o.fd_, -1);
    map_ = std::exchange(o.map_, nullptr);
    map_len_ = std::exchange(o.map_len_, 0);
    base_ = std::exchange(o.base_, nullptr);
    size_ = std::exchange(o.size_, 0);
  }
  return *this;
}

void MmioRegion::release() {
  if (map_) ::munmap(map_, map_len_);
  if (fd_ >= 0) ::close(fd_);
  map_ = nullptr;
  fd_ = -1;
  base_ = nullptr;
  size_ = 0;
}

MmioAxiLite::MmioAxiLite(volatile void* base, size_t size)
    : base_(static_cast<volatile uint8_t*>(base)), size_(size) {
  if (!base_ || size_ < 4) throw std::invalid_argument("MmioAxiLite: empty window");
  if (reinterpret_cast<uintptr_t>(base_) % 4 != 0) throw std::invalid_argument("MmioAxiLite: base not 4-byte aligned");
}

MmioAxiLite::MmioAxiLite(MmioRegion region) : MmioAxiLite(region.base(), region.size()) {
  region_.emplace(std::move(region));
}

volatile uint32_t* MmioAxiLite::word(uint32_t addr) const {
  if (addr % 4 != 0) throw std::invalid_argument("MMIO access to unaligned address " + hex(addr));
  if (uint64_t(addr) + 4 > size_)
    throw std::out_of_range("MMIO access to " + hex(addr) + " outside the " + hex(size_) + "-byte window");
  return reinterpret_cast<volatile uint32_t*>(base_ + addr);
}

uint32_t MmioAxiLite::read32(uint32_t addr) {
  volatile uint32_t* w = word(addr);
  ++reads_;
  return *w;
}

void MmioAxiLite::write32(uint32_t addr, uint32_t data, uint8_t strb) {
  volatile uint32_t* w = word(addr);
  ++writes_;
  if ((strb & 0xF) == 0xF) {
    *w = data;
    return;
  }
  // Partial strobes: one byte store per selected byte lane (little-endian lanes, as AXI).
  volatile uint8_t* b = reinterpret_cast<volatile uint8_t*>(w);
  for (unsigned i = 0; i < 4; ++i)
    if (strb & (1u << i)) b[i] = static_cast<uint8_t>(data >> (8 * i));
}

}  // namespace omu
