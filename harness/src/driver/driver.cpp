// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "omu/driver/driver.h"

#include <cstring>

#include "omu/driver/omu_regs.h"
#include "omu/model/ray_model.h"

namespace omu {

namespace r = regs;

namespace {
uint32_t fbits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}
}  // namespace

bool HwErrors::point_nan() const { return raw & r::kErrPointNanMask; }
bool HwErrors::point_range() const { return raw & r::kErrPointRangeMask; }
bool HwErrors::overflow() const { return raw & r::kErrOverflowMask; }
bool HwErrors::axi_error() const { return raw & r::kErrAxiErrorMask; }
bool HwErrors::write_while_busy() const { return raw & r::kErrWriteWhileBusyMask; }
bool HwErrors::push_timeout() const { return raw & r::kErrPushTimeoutMask; }
std::string HwErrors::to_string() const {
  std::string s;
  auto add = [&](bool b, const char* n) {
    if (!b) return;
    if (!s.empty()) s += ",";
    s += n;
  };
  add(point_nan(), "point_nan");
  add(point_range(), "point_range");
  add(overflow(), "overflow");
  add(axi_error(), "axi_error");
  add(write_while_busy(), "write_while_busy");
  add(push_timeout(), "push_timeout");
  return s.empty() ? "none" : s;
}

Driver::Driver(AxiLiteBus& bus) : bus_(bus) {
  const uint32_t id = rd(r::kId, "ID");
  if (id != r::kIdReset)
    throw DriverError("not an OMU: ID reads 0x" + std::to_string(id) + " (expected 0x4f4d5531)");
  info_.version = rd(r::kVersion, "VERSION");
  const uint32_t p = rd(r::kParams, "PARAMS");
  info_.num_pes = (p & r::kParamsNumPesMask) >> r::kParamsNumPesShift;
  info_.tree_depth = (p & r::kParamsTreeDepthMask) >> r::kParamsTreeDepthShift;
  info_.logodds_frac = (p & r::kParamsLogoddsFracMask) >> r::kParamsLogoddsFracShift;
  info_.rows = rd(r::kRows, "ROWS");
  const uint32_t q = rd(r::kQueues, "QUEUES");
  info_.cmd_fifo_depth = (q & r::kQueuesCmdFifoDepthMask) >> r::kQueuesCmdFifoDepthShift;
  info_.pe_queue_depth = (q & r::kQueuesPeQueueDepthMask) >> r::kQueuesPeQueueDepthShift;
  if (info_.num_pes != kNumPes || info_.tree_depth != kTreeDepth ||
      info_.logodds_frac != unsigned(kLogOddsFrac))
    throw DriverError("unsupported OMU build: " + std::to_string(info_.num_pes) + " PEs, depth " +
                      std::to_string(info_.tree_depth) + ", " + std::to_string(info_.logodds_frac) +
                      " fractional bits");
}

uint32_t Driver::rd(uint32_t addr, const char* what) {
  const uint32_t v = bus_.read32(addr);
  if (bus_.last_resp() != AxiResp::kOkay)
    throw DriverError(std::string("read of ") + what + " answered " + omu::to_string(bus_.last_resp()));
  return v;
}

uint64_t Driver::rd64(uint32_t addr, const char* what) {
  AxiResp resp;
  const uint64_t v = bus_.read64(addr, &resp);
  if (resp != AxiResp::kOkay)
    throw DriverError(std::string("read of ") + what + " answered " + omu::to_string(resp));
  return v;
}

void Driver::wr(uint32_t addr, uint32_t data, const char* what) {
  bus_.write32(addr, data);
  if (bus_.last_resp() != AxiResp::kOkay)
    throw DriverError(std::string("write of ") + what + " answered " + omu::to_string(bus_.last_resp()));
}

// A push (POINT_Z, VOX_Z, QUERY_Z, RB_ROW) holds its write response while the command FIFO is
// full; one that waits PUSH_TIMEOUT cycles is dropped and answered SLVERR (ERR.push_timeout).
void Driver::push(uint32_t addr, uint32_t data, const char* what) {
  bus_.write32(addr, data);
  if (bus_.last_resp() == AxiResp::kOkay) return;
  const AxiResp resp = bus_.last_resp();
  if (errors().push_timeout())
    throw PushTimeoutError(std::string("write of ") + what + " timed out: it waited PUSH_TIMEOUT (" +
                           std::to_string(rd(r::kPushTimeout, "PUSH_TIMEOUT")) +
                           ") cycles for room in the command FIFO and was dropped; the datapath is not "
                           "draining. Driver::soft_reset() recovers (the map is cleared)");
  throw DriverError(std::string("write of ") + what + " answered " + omu::to_string(resp));
}

void Driver::set_push_timeout(uint32_t cycles) { wr(r::kPushTimeout, cycles, "PUSH_TIMEOUT"); }

void Driver::configure(const MapConfig& cfg) {
  if (!(cfg.resolution > 0))
    throw DriverError("resolution must be > 0, got " + std::to_string(cfg.resolution));
  const float scale = static_cast<float>(1.0 / cfg.resolution);
  if (static_cast<double>(scale) != 1.0 / cfg.resolution)
    throw DriverError("1/resolution = " + std::to_string(1.0 / cfg.resolution) +
                      " is not exact in float32; OMU's key conversion equals OctoMap's only then "
                      "(use e.g. 0.2, 0.1, 0.05, 0.08 m)");
  wr(r::kResScale, fbits(scale), "RES_SCALE");
  wr(r::kMaxRange, fbits(cfg.max_range > 0 ? static_cast<float>(cfg.max_range) : -1.0f), "MAX_RANGE");
  wr(r::kHit, uint16_t(cfg.params.hit), "HIT");
  wr(r::kMiss, uint16_t(cfg.params.miss), "MISS");
  wr(r::kClampMin, uint16_t(cfg.params.clamp_min), "CLAMP_MIN");
  wr(r::kClampMax, uint16_t(cfg.params.clamp_max), "CLAMP_MAX");
  wr(r::kOccThres, uint16_t(cfg.params.occ_thres), "OCC_THRES");
  cfg_ = cfg;
}

void Driver::set_origin(float x, float y, float z) {
  wr(r::kOriginX, fbits(x), "ORIGIN_X");
  wr(r::kOriginY, fbits(y), "ORIGIN_Y");
  wr(r::kOriginZ, fbits(z), "ORIGIN_Z");
}

void Driver::push_point(float x, float y, float z) {
  wr(r::kPointX, fbits(x), "POINT_X");
  wr(r::kPointY, fbits(y), "POINT_Y");
  push(r::kPointZ, fbits(z), "POINT_Z");
}

void Driver::insert_scan(const std::vector<std::array<float, 3>>& points, const std::array<float, 3>& origin) {
  // The ray caster samples the origin per point: wait until the previous scan's points are
  // done before moving the origin.
  wait_idle();
  set_origin(origin[0], origin[1], origin[2]);
  wr(r::kCtrl, r::kCtrlBeginScanMask, "CTRL.begin_scan");
  for (const auto& p : points) push_point(p[0], p[1], p[2]);
  wr(r::kCtrl, r::kCtrlEndScanMask, "CTRL.end_scan");
}

void Driver::voxel_update(const Key& k, bool hit) {
  wr(r::kVoxXy, uint32_t(k.x) | uint32_t(k.y) << 16, "VOX_XY");
  push(r::kVoxZ, uint32_t(k.z) | (hit ? 1u << r::kVoxZHitShift : 0u), "VOX_Z");
}

QueryResult Driver::query(const Key& k) {
  wr(r::kQueryXy, uint32_t(k.x) | uint32_t(k.y) << 16, "QUERY_XY");
  push(r::kQueryZ, k.z, "QUERY_Z");
  for (uint64_t i = 0; i < 10000000; ++i) {
    const uint32_t v = rd(r::kQueryResult, "QUERY_RESULT");
    if (v & r::kQueryResultDoneMask) {
      QueryResult q;
      q.status = static_cast<uint8_t>((v & r::kQueryResultStatusMask) >> r::kQueryResultStatusShift);
      q.depth = static_cast<uint8_t>((v & r::kQueryResultDepthMask) >> r::kQueryResultDepthShift);
      q.lo = static_cast<int16_t>(v & r::kQueryResultLogoddsMask);
      return q;
    }
  }
  throw DriverError("query timed out (QUERY_RESULT.done never set)");
}

Key Driver::point_key(float x, float y, float z) const {
  const uint32_t scale = fbits(static_cast<float>(1.0 / cfg_.resolution));
  const float c[3] = {x, y, z};
  uint16_t k[3];
  for (int i = 0; i < 3; ++i) {
    int64_t fixed = 0;
    if (!ray_to_fixed(fbits(c[i]), scale, kRayFracW, &fixed))
      throw DriverError("point (" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) +
                        ") is NaN/Inf or outside the map at resolution " + std::to_string(cfg_.resolution));
    k[i] = ray_fixed_key(fixed, kRayFracW);
  }
  return Key{k[0], k[1], k[2]};
}

uint64_t Driver::read_word(unsigned pe, uint32_t row, unsigned bank) {
  wr(r::kRbSel, (pe << r::kRbSelPeShift) | (bank << r::kRbSelBankShift), "RB_SEL");
  push(r::kRbRow, row, "RB_ROW");
  for (uint64_t i = 0; i < 10000000; ++i) {
    if (rd(r::kStatus, "STATUS") & r::kStatusRbDoneMask) {
      const uint64_t lo = rd(r::kRbDataLo, "RB_DATA_LO");
      const uint64_t hi = rd(r::kRbDataHi, "RB_DATA_HI");
      return hi << 32 | lo;
    }
  }
  throw DriverError("readback timed out (STATUS.rb_done never set)");
}

std::array<bool, kNumPes> Driver::pe_root_valid() {
  const uint32_t v = rd(r::kRoot, "ROOT");
  std::array<bool, kNumPes> out{};
  for (unsigned p = 0; p < kNumPes; ++p) out[p] = (v >> p) & 1;
  return out;
}

bool Driver::idle() { return rd(r::kStatus, "STATUS") & r::kStatusIdleMask; }
bool Driver::busy() { return rd(r::kStatus, "STATUS") & r::kStatusBusyMask; }

void Driver::wait_idle(uint64_t max_polls) {
  for (uint64_t i = 0; i < max_polls; ++i)
    if (!busy()) return;
  throw DriverError("accelerator still busy after " + std::to_string(max_polls) + " STATUS reads");
}

HwCounters Driver::counters() {
  HwCounters c;
  c.cycles = rd64(r::kCyclesLo, "CYCLES");
  c.points_accepted = rd64(r::kPointsAcceptedLo, "POINTS_ACCEPTED");
  c.points_rejected = rd64(r::kPointsRejectedLo, "POINTS_REJECTED");
  c.rays = rd64(r::kRaysLo, "RAYS");
  c.voxel_updates = rd64(r::kVoxelUpdatesLo, "VOXEL_UPDATES");
  for (unsigned p = 0; p < kNumPes; ++p) {
    auto& e = c.pe[p];
    e.updates = rd64(r::pe_updates_lo(p), "PE_UPDATES");
    e.noops = rd64(r::pe_noops_lo(p), "PE_NOOPS");
    e.prunes = rd64(r::pe_prunes_lo(p), "PE_PRUNES");
    e.expands = rd64(r::pe_expands_lo(p), "PE_EXPANDS");
    e.refused = rd64(r::pe_refused_lo(p), "PE_REFUSED");
    e.busy = rd64(r::pe_busy_lo(p), "PE_BUSY");
    e.stall = rd64(r::pe_stall_lo(p), "PE_STALL");
    e.rd_words = rd64(r::pe_rd_words_lo(p), "PE_RD_WORDS");
    e.wr_words = rd64(r::pe_wr_words_lo(p), "PE_WR_WORDS");
    e.rows_used = rd(r::pe_rows_used(p), "PE_ROWS_USED");
    e.rows_hwm = rd(r::pe_rows_hwm(p), "PE_ROWS_HWM");
  }
  return c;
}

HwErrors Driver::errors() { return HwErrors{rd(r::kErr, "ERR")}; }
void Driver::clear_errors(uint32_t mask) { wr(r::kErr, mask, "ERR"); }
void Driver::clear_map() { wr(r::kCtrl, r::kCtrlClearMapMask, "CTRL.clear_map"); }
void Driver::soft_reset() { wr(r::kCtrl, r::kCtrlSoftResetMask, "CTRL.soft_reset"); }

TreeStats Driver::walk_map(const std::function<void(const Leaf&)>& on_leaf) {
  wait_idle();
  return CoreModel::walk([this](unsigned pe, unsigned row, unsigned bank) { return read_word(pe, row, bank); },
                         pe_root_valid(), info_.rows, on_leaf);
}

}  // namespace omu
