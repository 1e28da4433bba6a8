// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu::Dut<Model>: the one simulation harness every OMU testbench uses.
//
// It owns the Verilator context and model, drives clk_i/rst_ni, optionally writes an FST
// trace named after the run (env OMU_TRACE=1, or trace=true; the name defaults to
// omu::run_defaults().name, which omu_tb sets to the running test's), counts cycles, and turns
// assertion failures ($error/$fatal under --assert) into a queryable error() and
// error_count(). Verilator's random initial state is seeded from the run seed
// (omu::run_defaults().rand_seed, omu/sim/run.h), so a run seed replays the initial state too.
//
// A model verilated without --trace-fst (the fast build of omu-sim, omu_verilate FAST) has no
// waveform support: tracing() is false and start_trace() throws.
//
// Coverage builds (cmake -DOMU_COVERAGE=ON, make coverage, docs/coverage.md): Verilator defines
// VM_COVERAGE=1 for the sources of a target verilated with --coverage, and the destructor then
// writes this Dut's line, toggle and cover-point counts to a file of its own,
// $OMU_COVERAGE_DIR/<executable>-<pid>-<n>.dat (default directory ./coverage), which
// scripts/coverage.sh merges. Other builds compile none of it.
//
// Timing convention: a testbench sets inputs, may call eval() to settle combinational
// outputs (e.g. a ready that depends on valid), then calls tick(). tick() produces one
// rising edge at which the flops sample the inputs; after tick() the outputs show the
// state after that edge.
#pragma once

#include <verilated.h>
#if VM_TRACE_FST
#include <verilated_fst_c.h>
#endif

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "omu/sim/events.h"
#include "omu/sim/run.h"

#if VM_COVERAGE
#include <unistd.h>
#include <verilated_cov.h>
#endif

namespace omu {

#if VM_COVERAGE
// The coverage file of the next Dut of this process: <dir>/<executable>-<pid>-<n>.dat, where n
// counts the Duts of the process (one test process may build several).
inline std::string coverage_file_name() {
  static unsigned n = 0;
  std::filesystem::path dir = "coverage";
  if (const char* d = std::getenv("OMU_COVERAGE_DIR"); d && *d) dir = d;
  std::error_code ec;
  std::string exe = std::filesystem::read_symlink("/proc/self/exe", ec).filename().string();
  if (ec || exe.empty()) exe = "sim";
  std::filesystem::create_directories(dir);
  return (dir / (exe + "-" + std::to_string(::getpid()) + "-" + std::to_string(n++) + ".dat")).string();
}
#endif

template <class Model>
class Dut {
 public:
  explicit Dut(std::string name = run_defaults().name, bool trace = trace_requested())
      : name_(std::move(name)), ctx_(std::make_unique<VerilatedContext>()),
        seed_(run_defaults().rand_seed) {
    ctx_->fatalOnError(false);  // assertion failures set gotError() instead of abort()
    ctx_->randReset(2);         // randomise uninitialised state (reset bugs show up)
    // Re-seeds Verilator's (thread-local) random stream: the model built next, and every
    // --x-assign unique value it draws later, follow this seed only.
    ctx_->randSeed(verilator_seed(seed_));
    ctx_->traceEverOn(true);    // so that start_trace() works at any time
    model_ = std::make_unique<Model>(ctx_.get(), "TOP");
    if (trace) open_trace();
    events::bind_cycle_counter(&cycle_);
    model_->clk_i = 0;
    model_->rst_ni = 1;
    model_->eval();
  }

  Dut(const Dut&) = delete;
  Dut& operator=(const Dut&) = delete;

  ~Dut() {
    events::bind_cycle_counter(nullptr);
    model_->final();
    stop_trace();
#if VM_COVERAGE
    ctx_->coveragep()->write(coverage_file_name().c_str());
#endif
  }

  Model* operator->() { return model_.get(); }
  Model& model() { return *model_; }
  VerilatedContext& context() { return *ctx_; }

  // Settle combinational logic with the current inputs.
  void eval() { model_->eval(); }

  // Every output of the model is a flip-flop (no combinational path from an input to an
  // output): then the eval before the rising edge is skipped unless tracing. The edge's own
  // eval settles the new inputs first (Verilator's input-combinational region) before the
  // flops sample, and no output changes with the inputs, so every cycle, output and
  // assertion is the same; one eval fewer per cycle. omu::SimSession sets it for omu_top
  // (its outputs are omu_axil_slave's flops: Regs.NoCombinationalPathFromInputsToOutputs).
  void set_registered_outputs(bool on) { registered_outputs_ = on; }
  bool registered_outputs() const { return registered_outputs_; }

  // One clock cycle: inputs are sampled at the rising edge.
  void tick() {
    if (!registered_outputs_ || tracing()) {
      model_->eval();
      dump();
    }
    model_->clk_i = 1;
    model_->eval();
    ++cycle_;
    ctx_->timeInc(kHalfPeriod);
    dump();
    model_->clk_i = 0;
    model_->eval();
    ctx_->timeInc(kHalfPeriod);
  }

  void ticks(uint64_t n) {
    for (uint64_t i = 0; i < n; ++i) tick();
  }

  // Asynchronous active-low reset held for `cycles` rising edges.
  void reset(unsigned cycles = 2) {
    model_->rst_ni = 0;
    model_->eval();
    ticks(cycles);
    model_->rst_ni = 1;
    model_->eval();
  }

  // Start an FST trace into `path` now (e.g. for a cycle window); a trace already open is
  // closed first. stop_trace() closes it. The constructor's trace (OMU_TRACE=1) uses this.
  void start_trace(const std::string& path) {
#if VM_TRACE_FST
    stop_trace();
    const std::filesystem::path p(path);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    trace_path_ = path;
    fst_ = std::make_unique<VerilatedFstC>();
    model_->trace(fst_.get(), 99);
    fst_->open(trace_path_.c_str());
#else
    throw std::runtime_error("no waveform of " + path + ": this model was verilated without --trace-fst");
#endif
  }
  void stop_trace() {
#if VM_TRACE_FST
    if (!fst_) return;
    fst_->close();
    fst_.reset();
    std::printf("[omu] trace written: gtkwave %s\n", trace_path_.c_str());
#endif
  }
#if VM_TRACE_FST
  bool tracing() const { return fst_ != nullptr; }
#else
  bool tracing() const { return false; }
#endif
  const std::string& trace_path() const { return trace_path_; }

  uint64_t cycle() const { return cycle_; }
  // True once any assertion or $error fired.
  bool error() const { return ctx_->gotError(); }
  // How many assertion failures / $error calls so far.
  uint64_t error_count() const { return static_cast<uint64_t>(ctx_->errorCount()); }
  // The run seed of this Dut and the Verilator randSeed derived from it.
  uint64_t seed() const { return seed_; }
  int verilator_rand_seed() const { return ctx_->randSeed(); }
  const std::string& name() const { return name_; }

 private:
  static constexpr uint64_t kHalfPeriod = 5;  // 10 time units per cycle
  bool registered_outputs_ = false;

  static bool trace_requested() {
    const char* v = std::getenv("OMU_TRACE");
    return v && *v && std::string(v) != "0";
  }

  void open_trace() {
    std::filesystem::path dir = "traces";
    if (const char* d = std::getenv("OMU_TRACE_DIR")) dir = d;
    std::string file = name_;
    for (char& c : file)
      if (c == '/' || c == ' ' || c == ':') c = '_';
    start_trace((dir / (file + ".fst")).string());
  }

  void dump() {
#if VM_TRACE_FST
    if (fst_) fst_->dump(ctx_->time());
#endif
  }

  std::string name_;
  std::unique_ptr<VerilatedContext> ctx_;
  uint64_t seed_;
  std::unique_ptr<Model> model_;
#if VM_TRACE_FST
  std::unique_ptr<VerilatedFstC> fst_;
#endif
  std::string trace_path_;
  uint64_t cycle_ = 0;
};

}  // namespace omu
