// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::Driver: the host driver of the OMU accelerator, written against the abstract
// AxiLiteBus (omu/driver/axil.h), so the same code programs the verilated top in tests and the
// memory-mapped hardware on a board. Register offsets come from the generated
// omu/driver/omu_regs.h (docs/registers.md).
//
// Errors: every AXI access that answers SLVERR/DECERR throws DriverError naming the register;
// polling loops have a bound and throw on timeout.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "omu/driver/axil.h"
#include "omu/model/core_model.h"
#include "omu/model/pe_model.h"

namespace omu {

class DriverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// A push waited PUSH_TIMEOUT cycles for room in the command FIFO and was dropped (ERR.push_timeout):
// the datapath is not draining. Driver::soft_reset() recovers.
class PushTimeoutError : public DriverError {
 public:
  using DriverError::DriverError;
};

struct HwInfo {
  uint32_t version = 0;       // major << 16 | minor << 8 | patch
  unsigned num_pes = 0;
  unsigned rows = 0;          // rows per bank of each PE
  unsigned tree_depth = 0;
  unsigned logodds_frac = 0;
  unsigned cmd_fifo_depth = 0;
  unsigned pe_queue_depth = 0;
};

struct MapConfig {
  double resolution = 0.2;  // metres; 1/resolution must be exact in float32 (0.2, 0.1, 0.05 ...)
  double max_range = -1.0;  // metres, <= 0: no limit
  PeParams params = default_params();
};

struct PeHwCounters {
  uint64_t updates = 0, noops = 0, prunes = 0, expands = 0, refused = 0, busy = 0, stall = 0;
  uint64_t rd_words = 0, wr_words = 0;  // PE_RD_WORDS, PE_WR_WORDS: bank traffic
  uint32_t rows_used = 0, rows_hwm = 0;
};

struct HwCounters {
  uint64_t cycles = 0, points_accepted = 0, points_rejected = 0, rays = 0, voxel_updates = 0;
  std::array<PeHwCounters, kNumPes> pe{};
};

// ERR bits (w1c), see docs/registers.md.
struct HwErrors {
  uint32_t raw = 0;
  bool point_nan() const;
  bool point_range() const;
  bool overflow() const;
  bool axi_error() const;
  bool write_while_busy() const;
  bool push_timeout() const;
  std::string to_string() const;
};

class Driver {
 public:
  // Checks the ID register and reads the build parameters; throws DriverError if the device
  // is not an OMU.
  explicit Driver(AxiLiteBus& bus);

  const HwInfo& info() const { return info_; }
  const MapConfig& config() const { return cfg_; }

  // Resolution, max range and log-odds parameters. Throws if 1/resolution is not exactly
  // representable in float32 (the key conversion is exact only then).
  void configure(const MapConfig& cfg);
  void set_origin(float x, float y, float z);

  // One point (world frame, metres): POINT_X, POINT_Y, then POINT_Z pushes it. Blocks (the
  // AXI write is held) while the command FIFO is full, at most PUSH_TIMEOUT cycles: then the
  // point is dropped and PushTimeoutError thrown (as by every push: VOX_Z, QUERY_Z, RB_ROW).
  void push_point(float x, float y, float z);
  // A scan: origin, then every point; CTRL.begin_scan / end_scan around it.
  void insert_scan(const std::vector<std::array<float, 3>>& points, const std::array<float, 3>& origin);
  // A direct voxel update (bypasses the ray caster).
  void voxel_update(const Key& k, bool hit);

  QueryResult query(const Key& k);
  // The voxel that holds a point (world frame, metres), keyed exactly as the ray caster keys
  // points (floor(c / resolution) + 32768 from the float32 coordinate, OctoMap's coordToKey).
  // Throws DriverError if the point is NaN/Inf or outside the 2^16-voxel map.
  Key point_key(float x, float y, float z) const;
  QueryResult query_point(float x, float y, float z) { return query(point_key(x, y, z)); }
  // Node word of one PE (row 0 bank 0 is the PE root, valid when pe_root_valid bit set).
  uint64_t read_word(unsigned pe, uint32_t row, unsigned bank);
  std::array<bool, kNumPes> pe_root_valid();

  // Waits until the datapath has drained (STATUS.busy clear: every command written so far is
  // done and its updates are in the map), also inside an open scan; throws DriverError after
  // max_polls STATUS reads.
  void wait_idle(uint64_t max_polls = 100000000);
  bool idle();  // STATUS.idle: not busy and no scan open
  bool busy();  // STATUS.busy

  HwCounters counters();
  HwErrors errors();
  void clear_errors(uint32_t mask = 0xffffffffu);

  void clear_map();
  // CTRL.soft_reset: aborts everything in flight and clears the map (docs/registers.md). The
  // recovery from a datapath that does not drain: wait_idle() throws after its polls, a push
  // throws PushTimeoutError after PUSH_TIMEOUT cycles, and the write channel is free for this.
  void soft_reset();
  // PUSH_TIMEOUT: the longest a push may hold the write channel (cycles; 0: forever).
  void set_push_timeout(uint32_t cycles);

  // Walks the whole map through the readback window (OctoMap's node counts, leaves).
  TreeStats walk_map(const std::function<void(const Leaf&)>& on_leaf = {});

  AxiLiteBus& bus() { return bus_; }

 private:
  uint32_t rd(uint32_t addr, const char* what);
  uint64_t rd64(uint32_t addr, const char* what);
  void wr(uint32_t addr, uint32_t data, const char* what);
  void push(uint32_t addr, uint32_t data, const char* what);  // PushTimeoutError on a timed-out push

  AxiLiteBus& bus_;
  HwInfo info_;
  MapConfig cfg_;
};

}  // namespace omu
