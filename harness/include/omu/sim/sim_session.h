// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::SimSession<Model>: a verilated OMU top (Model = Vomu_top) driven only through
// omu::Driver over omu::VerilatedAxiLite, with an omu::Mirror (bit-exact AccelModel + OctoMap
// on the model's keys) applying every command too. omu-sim and the system tests are built on
// it; the checks themselves are omu/check/sim_check.h (no Verilator, no GoogleTest).
//
// Include after the verilated model's header (e.g. "Vomu_top.h"); link omu_vsim, omu_check
// and omu_driver. dut() gives the simulation itself (traces, per-cycle work via
// bus().set_tick_hook()).
//
// Besides the checks, the session watches the simulation itself: RTL assertion failures
// (Verilator's $error count; the Dut keeps simulating) and the AXI4-Lite protocol errors the
// bus model saw on the slave's responses. harness_errors() reports both; every user fails its
// run when they are not zero (the system tests' TopHarness in its destructor, omu-sim with
// exit status 1).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "omu/driver/axil.h"
#include "omu/driver/driver.h"
#include "omu/sim/dut.h"
#include "omu/driver/omu_regs.h"
#include "omu/io/readers.h"
#include "omu/check/sim_check.h"

namespace omu {

// What went wrong in the simulation apart from the checks' verdicts.
struct HarnessErrors {
  uint64_t assertions = 0;          // RTL assertion failures ($error calls)
  uint64_t protocol = 0;            // AXI4-Lite protocol errors seen by the bus model
  std::string first_protocol;       // the first of those, with its cycle

  bool ok() const { return assertions == 0 && protocol == 0; }
  // "" when ok(), else one line naming both counts.
  std::string summary() const {
    if (ok()) return "";
    std::string s;
    if (assertions)
      s += std::to_string(assertions) + " RTL assertion failure(s) (the simulator printed which above)";
    if (protocol) {
      if (!s.empty()) s += "; ";
      s += std::to_string(protocol) + " AXI4-Lite protocol error(s) seen by the bus model (first: " + first_protocol + ")";
    }
    return s;
  }
};

template <class Model>
class SimSession {
 public:
  // rows: the Rows parameter the model was verilated with (the Mirror's memory size). The
  // model is reset, the Driver checks the ID and the map is configured with cfg.
  SimSession(unsigned rows, const MapConfig& cfg = {}, AxiLiteTiming timing = {}, uint64_t seed = 1,
             std::string name = run_defaults().name)
      : dut_(std::move(name)), bus_(dut_, kAddrBits, timing, seed), mirror_(rows, cfg) {
    // omu_top's outputs are all flops of its AXI4-Lite slave: one eval per edge suffices.
    dut_.set_registered_outputs(true);
    dut_.reset();
    drv_ = std::make_unique<Driver>(bus_);
    drv_->configure(cfg);
  }

  void configure(const MapConfig& cfg) {
    drv_->configure(cfg);
    mirror_.configure(cfg);
  }

  // Moves the sensor origin once the previous points are done (the ray caster samples it):
  // Driver::wait_idle() waits for STATUS.busy to fall, so this works inside an open scan too.
  void set_origin(float x, float y, float z) {
    drv_->wait_idle();
    drv_->set_origin(x, y, z);
    mirror_.set_origin(x, y, z);
  }

  // One point through the hardware and the mirror.
  RayResult point(float x, float y, float z) {
    drv_->push_point(x, y, z);
    return mirror_.point(x, y, z);
  }

  // A whole scan: origin, CTRL.begin_scan, every point, CTRL.end_scan. on_point(i), if given,
  // runs after point i was pushed (progress display).
  template <class OnPoint>
  void scan(const PointScan& s, OnPoint&& on_point) {
    set_origin(s.origin[0], s.origin[1], s.origin[2]);
    begin_scan();
    for (size_t i = 0; i < s.points.size(); ++i) {
      point(s.points[i][0], s.points[i][1], s.points[i][2]);
      on_point(i);
    }
    end_scan();
  }
  void scan(const PointScan& s) {
    scan(s, [](size_t) {});
  }

  void begin_scan() { ctrl(regs::kCtrlBeginScanMask, "CTRL.begin_scan"); }
  void end_scan() { ctrl(regs::kCtrlEndScanMask, "CTRL.end_scan"); }

  void voxel(const Key& k, bool hit) {
    drv_->voxel_update(k, hit);
    mirror_.voxel(k, hit);
  }

  void clear_map() {
    drv_->clear_map();
    mirror_.clear_map();
  }

  // Checks (omu/check/sim_check.h); each waits until the accelerator is idle.
  CounterCheck check_counters() {
    drv_->wait_idle();
    return omu::check_counters(drv_->counters(), mirror_);
  }
  MemoryCheck check_memory() { return omu::check_memory(*drv_, mirror_.model()); }
  MapCheck check_map(const MapCheckOptions& opt = {}) { return omu::check_map(*drv_, mirror_, opt); }

  // The simulation's own failures so far (see the top of this file).
  HarnessErrors harness_errors() const {
    HarnessErrors e;
    e.assertions = dut_.error_count();
    if (e.assertions == 0 && dut_.error()) e.assertions = 1;  // an error that was not counted ($stop)
    e.protocol = bus_.protocol_errors();
    e.first_protocol = bus_.first_protocol_error();
    return e;
  }

  Dut<Model>& dut() { return dut_; }
  VerilatedAxiLite<Model>& bus() { return bus_; }
  Driver& drv() { return *drv_; }
  Mirror& mirror() { return mirror_; }
  const MapConfig& config() const { return mirror_.config(); }

  static constexpr unsigned kAddrBits = 12;  // omu_top's s_axil_*addr width (4 KiB)

 private:
  void ctrl(uint32_t mask, const char* what) {
    bus_.write32(regs::kCtrl, mask);
    if (bus_.last_resp() != AxiResp::kOkay)
      throw DriverError(std::string("write of ") + what + " answered " + omu::to_string(bus_.last_resp()));
  }

  Dut<Model> dut_;
  VerilatedAxiLite<Model> bus_;
  std::unique_ptr<Driver> drv_;
  Mirror mirror_;
};

}  // namespace omu

