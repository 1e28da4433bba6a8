// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// omu-sim: streams point clouds (or direct voxel updates) through the verilated OMU (omu_top,
// driven only through omu::Driver over AXI4-Lite), checks the map against OctoMap, exports it
// and reports cycles. Usage: omu-sim --help; docs/user-guide.md.
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Vomu_top.h"
#include "omu/io/map_export.h"
#include "omu/ref/octomap_ref.h"
#include "omu/io/readers.h"
#include "omu/check/sim_report.h"
#include "omu/sim/sim_session.h"

#ifndef OMU_PARAM_ROWS
#error "OMU_PARAM_ROWS (the Rows omu_top was verilated with, omu_verilate PARAMS) must be defined"
#endif
#ifndef OMU_SIM_DEFAULT_INPUT
#error "OMU_SIM_DEFAULT_INPUT (path of the embedded data/scan.dat.bz2) must be defined"
#endif

namespace {

constexpr unsigned kBuiltRows = OMU_PARAM_ROWS;
// omu-sim-fast: the same program on the speed build of the RTL (no assertions, no waveforms).
#ifdef OMU_SIM_FAST_BUILD
constexpr bool kFastBuild = true;
#else
constexpr bool kFastBuild = false;
#endif
constexpr const char* kFastExe = "omu-sim-fast";
constexpr int kExitOk = 0, kExitMismatch = 1, kExitUsage = 2;

// The synopsis printed with a usage error (--help is generated from the flags, add_flags()).
const char* kUsage =
    "usage: omu-sim [INPUT] [--res 0.2] [--max-range M] [--mode ray] [--pes 8] [--rows N]\n"
    "               [--check none|final|scan] [--bt OUT.bt] [--ot OUT.ot] [--json REPORT.json]\n"
    "               [--updates FILE] [--trace OUT.fst [--trace-cycles A:B | --trace-at EVENT[@PE]]\n"
    "               [--trace-span N]] [--clock-ghz 1.0] [--scans A:B] [--fast] [-q]\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string input;
  bool input_given = false;
  double res = 0.2;
  double max_range = -1.0;
  std::string mode = "ray";
  unsigned pes = 8;
  std::optional<unsigned long> rows;
  std::string check = "final";
  std::string bt, ot, json, updates;
  double clock_ghz = 1.0;
  std::string scans_text;
  omu::ScanRange scans;
  bool quiet = false;
  std::string trace;            // FST path
  uint64_t trace_first = 0, trace_last = 20000;  // window [first, last)
  bool trace_cycles_given = false;
  std::string trace_at;         // "prune", "prune@5", ...
  int trace_event = -1;         // omu::events::Kind
  int trace_pe = -1;            // -1: any PE
  uint64_t trace_span = 200;
  bool fast = false;            // run omu-sim-fast
};

// The flags as given, before check_values() turns them into Options.
struct Flags {
  CLI::Option* input_opt = nullptr;
  unsigned long rows = 0;
  std::string trace_cycles;
  CLI::Option* rows_opt = nullptr;
  CLI::Option* trace_cycles_opt = nullptr;
};

// Numbers must be finite (CLI11 reads "inf" and "nan" as doubles).
const CLI::Validator kFinite(
    [](std::string& v) {
      double d = 0;
      return CLI::detail::lexical_cast(v, d) && std::isfinite(d) ? std::string() : "expects a finite number, got \"" + v + "\"";
    },
    "", "FINITE");

// Counts are decimal digits (CLI11 would wrap "-5" into an unsigned 64-bit value).
const CLI::Validator kCount(
    [](std::string& v) {
      return !v.empty() && v.size() <= 18 && v.find_first_not_of("0123456789") == std::string::npos
                 ? std::string()
                 : "expects a non-negative integer, got \"" + v + "\"";
    },
    "", "COUNT");

// The flags; CLI11 generates --help from them, reads --flag value and --flag=value, and names
// the flag in its errors.
void add_flags(CLI::App& app, Options& o, Flags& f) {
  app.description(
      "Streams a point cloud through the verilated OMU accelerator (omu_top, driven through the host\n"
      "driver over AXI4-Lite), checks the map against OctoMap and reports simulated cycles.");
  app.footer("Exit status: 0 success, 1 mismatch against OctoMap / refused updates / hardware error /\n"
             "RTL assertion failure / AXI4-Lite protocol error, 2 bad usage or bad input.");
  app.get_formatter()->column_width(24);
  f.input_opt = app.add_option("INPUT", o.input,
                               ".graph (OctoMap ScanGraph), .pcd, .ply (one scan), .txt/.list\n"
                               "(lines 'path x y z qw qx qy qz'), .dat/.dat.bz2 (OctoMap scan.dat\n"
                               "text). Default: the embedded OctoMap scan.dat\n"
                               "(" OMU_SIM_DEFAULT_INPUT ").")
                    ->type_name("FILE");
  app.add_option("--res", o.res, "voxel size in m (1/R must be exact in float32: 0.2, 0.1,\n0.05 ...).")
      ->type_name("R")->check(kFinite)->capture_default_str();
  app.add_option("--max-range", o.max_range,
                 "sensor range in m: longer rays are truncated and mark no hit.\nDefault: none.")
      ->type_name("M")->check(kFinite);
  app.add_option("--mode", o.mode, "update semantics: ray (OctoMap insertRay per point). Only ray\nis implemented.")
      ->type_name("MODE")->capture_default_str();
  app.add_option("--pes", o.pes, "processing elements; the RTL has 8.")
      ->type_name("N")->check(kCount)->capture_default_str();
  f.rows_opt = app.add_option("--rows", f.rows,
                              "rows per bank; must equal the built value (rebuild:\ncmake -DOMU_SIM_ROWS=N).")
                   ->type_name("N")->check(kCount);
  app.add_option("--check", o.check,
                 "none | final (compare with OctoMap at the end) | scan (after\neach scan).")
      ->type_name("C")->capture_default_str();
  app.add_option("--bt", o.bt, "write the accelerator's map as OctoMap .bt (max-likelihood).")->type_name("OUT.bt");
  app.add_option("--ot", o.ot, "write the accelerator's map as OctoMap .ot (exact log-odds).")->type_name("OUT.ot");
  app.add_option("--json", o.json, "write the report as JSON.")->type_name("FILE");
  app.add_option("--updates", o.updates, "direct voxel updates, one 'kx ky kz hit|miss' per line,\ninstead of INPUT.")
      ->type_name("FILE");
  app.add_option("--trace", o.trace, "write an FST waveform of a window of cycles (GTKWave:\nverif/waves/*.gtkw).")
      ->type_name("OUT.fst");
  f.trace_cycles_opt = app.add_option("--trace-cycles", f.trace_cycles,
                                      "the window: cycles A..B-1 (rising edges since reset).\nDefault 0:20000.")
                           ->type_name("A:B");
  app.add_option("--trace-at", o.trace_at,
                 "the window around the first prune, expand, create or refuse (of\n"
                 "PE 0-7 if given): a first pass finds its cycle, the run itself\ntraces it.")
      ->type_name("EVENT[@PE]");
  app.add_option("--trace-span", o.trace_span, "cycles before and after the --trace-at event.")
      ->type_name("N")->check(kCount)->capture_default_str();
  app.add_option("--clock-ghz", o.clock_ghz, "clock for the time and frame-rate figures.")
      ->type_name("F")->check(kFinite)->capture_default_str();
  app.add_option("--scans", o.scans_text, "only scans A..B-1 (0-based; 'A:', ':B' and 'A' work too).")
      ->type_name("A:B");
  app.add_flag("--fast", o.fast,
               "run the speed build (omu-sim-fast, next to omu-sim): the same RTL\n"
               "verilated without assertions and waveform support; same cycles\n"
               "and map, RTL assertions not evaluated, no --trace.")
      ->disable_flag_override();
  app.add_flag("-q,--quiet", o.quiet, "no progress display.");
}

// "A:B" -> [A, B), both required, A < B.
void parse_cycle_window(const std::string& v, uint64_t* a, uint64_t* b) {
  const size_t c = v.find(':');
  auto num = [&](const std::string& t) {
    if (t.empty() || t.size() > 15 || t.find_first_not_of("0123456789") != std::string::npos)
      throw UsageError(fmt::format("--trace-cycles \"{}\": expected A:B (cycle numbers)", v));
    return std::stoull(t);
  };
  if (c == std::string::npos) throw UsageError(fmt::format("--trace-cycles \"{}\": expected A:B (cycle numbers)", v));
  *a = num(v.substr(0, c));
  *b = num(v.substr(c + 1));
  if (*a >= *b) throw UsageError(fmt::format("--trace-cycles \"{}\": the window A:B needs A < B", v));
}

// The values and their combinations (throws UsageError naming the flag).
void check_values(Options& o, const Flags& f) {
  o.input_given = f.input_opt->count() > 0;
  if (f.rows_opt->count()) o.rows = f.rows;
  if (f.trace_cycles_opt->count()) {
    parse_cycle_window(f.trace_cycles, &o.trace_first, &o.trace_last);
    o.trace_cycles_given = true;
  }
  if (!o.trace_at.empty()) {
    const size_t at = o.trace_at.find('@');
    const std::string ev = o.trace_at.substr(0, at);
    const char* names[] = {"prune", "expand", "create", "refuse"};
    for (int k = 0; k < 4; ++k)
      if (ev == names[k]) o.trace_event = k;
    if (o.trace_event < 0)
      throw UsageError(fmt::format("--trace-at \"{}\": expected prune, expand, create or refuse, optionally @PE", o.trace_at));
    if (at != std::string::npos) {
      const std::string pe = o.trace_at.substr(at + 1);
      if (pe.size() != 1 || pe[0] < '0' || pe[0] > '7')
        throw UsageError(fmt::format("--trace-at \"{}\": the PE after @ must be 0-7", o.trace_at));
      o.trace_pe = pe[0] - '0';
    }
  }
  if (!o.scans_text.empty()) {
    try {
      o.scans = omu::parse_scan_range(o.scans_text);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--scans: ") + e.what());
    }
  }
  if (o.mode == "scan")
    throw UsageError(
        "--mode scan: scan semantics (OctoMap insertPointCloud: per-scan dedup, occupied wins) is not implemented "
        "in the hardware yet; use --mode ray (OctoMap insertRay per point)");
  if (o.mode != "ray") throw UsageError(fmt::format("--mode \"{}\": unknown mode (only \"ray\" is implemented)", o.mode));
  if (o.pes != 8)
    throw UsageError(fmt::format("--pes {}: the RTL has 8 processing elements (one per first-level octant); only "
                                 "--pes 8 is supported",
                                 o.pes));
  if (o.rows && *o.rows != kBuiltRows)
    throw UsageError(fmt::format("--rows {}: this omu-sim was built with {} rows per bank (omu_top -GRows={}, a "
                                 "compile-time parameter); rebuild with: cmake -DOMU_SIM_ROWS={} -S . -B build && "
                                 "cmake --build build --target omu-sim",
                                 *o.rows, kBuiltRows, kBuiltRows, *o.rows));
  if (o.check != "none" && o.check != "final" && o.check != "scan")
    throw UsageError(fmt::format("--check \"{}\": expected none, final or scan", o.check));
  if (!(o.res > 0)) throw UsageError(fmt::format("--res {}: must be > 0", o.res));
  if (static_cast<double>(static_cast<float>(1.0 / o.res)) != 1.0 / o.res)
    throw UsageError(fmt::format("--res {}: 1/res = {} is not exact in float32; the accelerator's key conversion "
                                 "equals OctoMap's only then (use e.g. 0.2, 0.1, 0.05, 0.08)",
                                 o.res, 1.0 / o.res));
  if (!(o.clock_ghz > 0)) throw UsageError(fmt::format("--clock-ghz {}: must be > 0", o.clock_ghz));
  if (!o.updates.empty() && o.input_given)
    throw UsageError("--updates replaces INPUT: give either an INPUT file or --updates FILE");
  if (!o.updates.empty() && !o.scans_text.empty()) throw UsageError("--scans selects scans of INPUT, not of --updates");
  if (!o.input_given) o.input = OMU_SIM_DEFAULT_INPUT;
  if (o.trace.empty() && (o.trace_cycles_given || !o.trace_at.empty()))
    throw UsageError("--trace-cycles and --trace-at choose the window of --trace OUT.fst: give --trace too");
  if (o.trace_cycles_given && !o.trace_at.empty()) throw UsageError("give either --trace-cycles or --trace-at, not both");
  if (!o.trace.empty() && (o.fast || kFastBuild))
    throw UsageError(fmt::format("--trace: {} has no waveform support (verilated without --trace-fst); run omu-sim "
                                 "without --fast to trace",
                                 kFastBuild ? kFastExe : "--fast"));
}

// omu-sim --fast: the same arguments without --fast, run by omu-sim-fast from this
// executable's directory (exec: its output and exit status are the run's). Returns only if
// that fails.
int exec_fast_build(int argc, char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string exe = ((ec ? std::filesystem::path(argv[0]) : self).parent_path() / kFastExe).string();
  std::vector<char*> args{const_cast<char*>(exe.c_str())};
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--fast") != 0) args.push_back(argv[i]);
  args.push_back(nullptr);
  std::fflush(stdout);
  ::execv(exe.c_str(), args.data());
  std::fprintf(stderr,
               "omu-sim: error: --fast runs %s, which cannot be started (%s); build it with: cmake --build build "
               "--target omu-sim-fast\n",
               exe.c_str(), std::strerror(errno));
  return kExitUsage;
}

// Opens each output once before the (long) run, so that a bad path fails at once.
void check_writable(const std::string& flag, const std::string& path) {
  if (path.empty()) return;
  std::ofstream f(path, std::ios::app);
  if (!f) throw InputError(fmt::format("{} {}: cannot open for writing ({})", flag, path, std::strerror(errno)));
}

// With -q, the libraries' own chatter on stderr (OctoMap's "reading 1 nodes from binary
// file...", PCL's messages) is silenced while they run; omu-sim's own errors still print (the
// scope ends before the handler runs).
class QuietStderr {
 public:
  explicit QuietStderr(bool on) {
    if (!on) return;
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int fd = ::open("/dev/null", O_WRONLY);
    if (saved_ < 0 || fd < 0 || ::dup2(fd, STDERR_FILENO) < 0) restore();
    if (fd >= 0) ::close(fd);
  }
  ~QuietStderr() { restore(); }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    saved_ = -1;
  }
  int saved_ = -1;
};

// Progress: a bar on a terminal (stderr), plain lines otherwise, nothing with -q.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1) {}

  void begin(size_t scan, size_t scans, size_t points, const char* unit = "points") {
    unit_ = unit;
    scan_ = scan;
    scans_ = scans;
    points_ = points;
    t0_ = last_ = Clock::now();
  }

  void point(size_t done, uint64_t cycles) {
    if (quiet_ || (done & 63) != 0) return;
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (tty_ && since >= 0.1) {
      last_ = now;
      draw(done, cycles);
    } else if (!tty_ && since >= 10.0) {
      last_ = now;
      std::fprintf(stderr, "omu-sim: %s %zu/%zu: %zu/%zu %s (%.0f %%), %.2f Mcycles, %.0f s\n", what(), scan_ + 1,
                   scans_, done, points_, unit_, 100.0 * double(done) / double(points_ ? points_ : 1),
                   double(cycles) / 1e6, elapsed());
    }
  }

  void end(uint64_t updates, uint64_t cycles) {
    if (quiet_) return;
    if (tty_) {
      draw(points_, cycles);
      std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "omu-sim: %s %zu/%zu: %zu %s, %llu voxel updates, %llu cycles, %.1f s\n", what(),
                   scan_ + 1, scans_, points_, unit_, (unsigned long long)updates, (unsigned long long)cycles,
                   elapsed());
    }
    std::fflush(stderr);
  }

  void message(const std::string& m) {
    if (quiet_) return;
    std::fprintf(stderr, "omu-sim: %s\n", m.c_str());
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  void draw(size_t done, uint64_t cycles) {
    constexpr int kWidth = 30;
    const double f = points_ ? double(done) / double(points_) : 1.0;
    const int fill = static_cast<int>(f * kWidth);
    std::string bar(static_cast<size_t>(fill), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r  %s %zu/%zu [%s] %3.0f %%  %zu/%zu %s  %.2f Mcycles  %.0f s ", what(), scan_ + 1, scans_,
                 bar.c_str(), 100.0 * f, done, points_, unit_, double(cycles) / 1e6, elapsed());
    std::fflush(stderr);
  }

  const char* what() const { return std::strcmp(unit_, "points") == 0 ? "scan" : "batch"; }

  bool quiet_, tty_;
  const char* unit_ = "points";
  size_t scan_ = 0, scans_ = 0, points_ = 0;
  Clock::time_point t0_, last_;
};

using Session = omu::SimSession<Vomu_top>;

// Adds one check (counters, back door, front door) to the report; returns the map check.
omu::MapCheck run_check(Session& s, omu::SimReport& r) {
  const omu::CounterCheck cc = s.check_counters();
  omu::MapCheck mc = s.check_map();
  ++r.checks_run;
  r.voxels_compared += mc.queried;
  r.leaves_compared += mc.leaves_compared;
  r.query_mismatches += mc.query_mismatches;
  r.structure_mismatches += mc.structure_mismatches;
  r.value_mismatches += mc.value_mismatches;
  r.count_mismatches += mc.count_mismatches;
  r.counter_mismatches += cc.mismatches;
  r.mismatches += mc.mismatches() + cc.mismatches;
  r.octomap_nodes = mc.ref_nodes;
  r.octomap_leaves = mc.ref_leaves;
  const std::string tag = r.checks_run > 1 || r.check == "scan" ? fmt::format("[check {}] ", r.checks_run) : "";
  for (const auto& n : cc.notes)
    if (r.first_mismatches.size() < omu::kMaxNotes) r.first_mismatches.push_back(tag + "counter " + n);
  for (const auto& n : mc.notes)
    if (r.first_mismatches.size() < omu::kMaxNotes) r.first_mismatches.push_back(tag + n);
  return mc;
}

// OctoMap with its own ray casting and float defaults, point by point in the same order.
std::unique_ptr<omu::ref::Reference> octomap_own(const std::vector<omu::PointScan>& scans, double res,
                                                 double max_range) {
  auto ref = std::make_unique<omu::ref::Reference>(omu::ref::Reference::octomap_defaults(res));
  constexpr size_t kChunk = 4096;  // bounded memory for the update list
  for (const omu::PointScan& s : scans) {
    for (size_t b = 0; b < s.points.size(); b += kChunk) {
      omu::ref::Scan rs;
      rs.origin = octomap::point3d(s.origin[0], s.origin[1], s.origin[2]);
      for (size_t i = b; i < s.points.size() && i < b + kChunk; ++i)
        rs.points.push_back(s.points[i][0], s.points[i][1], s.points[i][2]);
      ref->apply(omu::ref::ray_updates({rs}, res, max_range, -1, 0));
    }
  }
  return ref;
}

struct Drive {
  omu::HwCounters acc{};  // sums of per-scan deltas
  double sim_wall = 0;    // host seconds spent simulating the scans
  std::optional<omu::MapCheck> last_check;
  bool stopped = false;   // stop() ended the run
};

// The whole workload through the session, with the counter reads and checks around each scan.
// Both passes of --trace-at run this same code, so their bus traffic, and with it every cycle,
// is the same. stop(), if given, is asked after every point / update; true ends the run there.
Drive drive_workload(Session& sess, const Options& o, const std::vector<omu::PointScan>& scans,
                     const std::vector<omu::KeyUpdate>& updates, Progress& progress, omu::SimReport& r,
                     const std::function<bool()>& stop) {
  using Clock = std::chrono::steady_clock;
  Drive d;
  omu::HwCounters& acc = d.acc;  // sums of per-scan deltas
  auto add_delta = [&](const omu::HwCounters& a, const omu::HwCounters& b, uint64_t cyc) {
    acc.cycles += cyc;
    acc.points_accepted += b.points_accepted - a.points_accepted;
    acc.points_rejected += b.points_rejected - a.points_rejected;
    acc.rays += b.rays - a.rays;
    acc.voxel_updates += b.voxel_updates - a.voxel_updates;
    for (unsigned p = 0; p < omu::kNumPes; ++p) {
      auto& d = acc.pe[p];
      d.updates += b.pe[p].updates - a.pe[p].updates;
      d.noops += b.pe[p].noops - a.pe[p].noops;
      d.prunes += b.pe[p].prunes - a.pe[p].prunes;
      d.expands += b.pe[p].expands - a.pe[p].expands;
      d.refused += b.pe[p].refused - a.pe[p].refused;
      d.busy += b.pe[p].busy - a.pe[p].busy;
      d.stall += b.pe[p].stall - a.pe[p].stall;
      d.rd_words += b.pe[p].rd_words - a.pe[p].rd_words;
      d.wr_words += b.pe[p].wr_words - a.pe[p].wr_words;
    }
  };
  auto scan_stats = [](const omu::HwCounters& a, const omu::HwCounters& b, uint64_t cyc) {
    omu::ScanStats st;
    st.rays = b.rays - a.rays;
    st.voxel_updates = b.voxel_updates - a.voxel_updates;
    st.cycles = cyc;
    for (unsigned p = 0; p < omu::kNumPes; ++p) st.pe_busy_cycles.push_back(b.pe[p].busy - a.pe[p].busy);
    return st;
  };
  omu::Driver& drv = sess.drv();
  auto cycles_now = [&] { return drv.bus().read64(omu::regs::kCyclesLo); };
  // One batch (a scan, or all of --updates): the counters and CYCLES around it, before() (the
  // origin, CTRL.begin_scan), item(i) for each element, after(). False: stop() ended the run.
  auto batch = [&](size_t index, size_t count, size_t n, const char* unit, uint64_t points,
                   const std::function<void()>& before, const std::function<void(size_t)>& item,
                   const std::function<void()>& after) {
    const omu::HwCounters c0 = drv.counters();
    const auto w0 = Clock::now();
    progress.begin(index, count, n, unit);
    const uint64_t cyc0 = cycles_now();
    if (before) before();
    for (size_t i = 0; i < n; ++i) {
      item(i);
      progress.point(i + 1, sess.dut().cycle() - cyc0);
      if (stop && stop()) return false;
    }
    if (after) after();
    drv.wait_idle();
    const uint64_t cyc1 = cycles_now();
    d.sim_wall += std::chrono::duration<double>(Clock::now() - w0).count();
    const omu::HwCounters c1 = drv.counters();
    add_delta(c0, c1, cyc1 - cyc0);
    r.per_scan.push_back(scan_stats(c0, c1, cyc1 - cyc0));
    r.per_scan.back().points = points;
    progress.end(c1.voxel_updates - c0.voxel_updates, cyc1 - cyc0);
    return true;
  };
  if (!updates.empty()) {
    const bool done = batch(
        0, 1, updates.size(), "updates", 0, {}, [&](size_t i) { sess.voxel(updates[i].key, updates[i].hit); }, {});
    if (!done) return d.stopped = true, d;
    r.direct_updates = updates.size();
    if (o.check != "none") d.last_check = run_check(sess, r);
    return d;
  }
  for (size_t si = 0; si < scans.size(); ++si) {
    const omu::PointScan& s = scans[si];
    // SimSession::scan(), with the stop test after each point.
    const bool done = batch(
        si, scans.size(), s.points.size(), "points", s.points.size(),
        [&] {
          sess.set_origin(s.origin[0], s.origin[1], s.origin[2]);
          sess.begin_scan();
        },
        [&](size_t i) { sess.point(s.points[i][0], s.points[i][1], s.points[i][2]); }, [&] { sess.end_scan(); });
    if (!done) return d.stopped = true, d;
    if (o.check == "scan" || (o.check == "final" && si + 1 == scans.size())) {
      if (o.check == "scan") progress.message(fmt::format("checking scan {} against OctoMap", si + 1));
      d.last_check = run_check(sess, r);
    }
  }
  return d;
}

bool event_matches(const omu::events::Event& e, const Options& o) {
  return static_cast<int>(e.kind) == o.trace_event && (o.trace_pe < 0 || e.pe == o.trace_pe);
}

// --trace-at, first pass: the same run (same reset, same bus traffic, so the same cycles)
// without a trace, stopped at the first matching event.
std::optional<omu::events::Event> find_first_event(const Options& o, const omu::MapConfig& cfg,
                                                   const std::vector<omu::PointScan>& scans,
                                                   const std::vector<omu::KeyUpdate>& updates) {
  omu::events::clear();
  omu::events::set_record(true);
  Session sess(kBuiltRows, cfg, {}, 1, "omu-sim");
  Progress quiet(true);
  omu::SimReport scratch;
  size_t seen = 0;
  std::optional<omu::events::Event> hit;
  auto found = [&] {
    const auto& log = omu::events::log();
    for (; seen < log.size() && !hit; ++seen)
      if (event_matches(log[seen], o)) hit = log[seen];
    return hit.has_value();
  };
  drive_workload(sess, o, scans, updates, quiet, scratch, found);
  found();
  return hit;
}

// ---- input ---------------------------------------------------------------------------------
// The scans or the voxel updates, with the outputs opened once first (a bad path fails before
// the long run). False: the error is printed (exit status 2).
struct Workload {
  std::vector<omu::PointScan> scans;
  std::vector<omu::KeyUpdate> updates;
  size_t total_points = 0;
};

bool read_input(const Options& o, omu::SimReport& r, Workload& w, Progress& progress) {
  try {
    QuietStderr quiet(o.quiet);
    check_writable("--ot", o.ot);
    check_writable("--bt", o.bt);
    check_writable("--json", o.json);
    check_writable("--trace", o.trace);
    if (!o.updates.empty()) {
      w.updates = omu::read_voxel_updates(o.updates);
      r.format = "updates";
      r.scan_range = "-";
      r.scans_in_file = 0;
    } else {
      size_t total = 0;
      w.scans = omu::read_scans(o.input, o.scans, &total);
      r.format = omu::format_name(omu::input_format(o.input));
      r.scans_in_file = total;
      const size_t last = std::min(total, o.scans.last);
      r.scan_range = fmt::format("{}:{}", o.scans.first, last);
    }
  } catch (const std::runtime_error& e) {  // InputError, reader errors
    std::fprintf(stderr, "omu-sim: error: %s\n", e.what());
    return false;
  }
  for (const auto& s : w.scans) w.total_points += s.points.size();
  if (!w.updates.empty())
    progress.message(fmt::format("{}: {} direct voxel updates", o.updates, w.updates.size()));
  else
    progress.message(fmt::format("{} ({}): {} scan{} ({} in the file), {} points", o.input, r.format, w.scans.size(),
                                 w.scans.size() == 1 ? "" : "s", r.scans_in_file, w.total_points));
  return true;
}

// ---- the trace window ------------------------------------------------------------------------
// --trace-cycles as given, or --trace-at's window around the event the first pass finds. False:
// no such event (printed; exit status 2).
bool choose_trace_window(const Options& o, const omu::MapConfig& cfg, const Workload& w, omu::SimReport& r,
                         Progress& progress) {
  if (!o.trace.empty()) {
    r.trace_path = o.trace;
    r.trace_first = o.trace_first;
    r.trace_last = o.trace_last;
  }
  if (o.trace_event < 0) return true;
  progress.message(fmt::format("--trace-at {}: first pass, looking for the event", o.trace_at));
  const auto e = find_first_event(o, cfg, w.scans, w.updates);
  if (!e) {
    std::fprintf(stderr, "omu-sim: error: --trace-at %s: no such event in this input (%s)\n", o.trace_at.c_str(),
                 r.input.c_str());
    return false;
  }
  r.trace_event = omu::events::to_string(*e);
  r.trace_first = e->cycle > o.trace_span ? e->cycle - o.trace_span : 0;
  r.trace_last = e->cycle + o.trace_span + 1;
  progress.message(fmt::format("--trace-at {}: {}; tracing cycles {}..{}", o.trace_at, r.trace_event, r.trace_first,
                               r.trace_last - 1));
  return true;
}

// Traces the window [r.trace_first, r.trace_last) of the session's simulation.
void arm_trace(Session& sess, const std::string& path, omu::SimReport& r) {
  // The window: the hook runs once per cycle, before the rising edge of cycle dut().cycle().
  auto& dut = sess.dut();
  const uint64_t first = r.trace_first, last = r.trace_last;
  sess.bus().set_tick_hook([&dut, first, last, path] {
    const uint64_t c = dut.cycle();
    if (c == first && !dut.tracing()) dut.start_trace(path);
    if (c == last && dut.tracing()) dut.stop_trace();
  });
  if (first <= dut.cycle()) {  // the window starts during reset and set-up: trace from now
    r.trace_first = dut.cycle();
    dut.start_trace(path);
  }
}

// ---- the map ---------------------------------------------------------------------------------
// The accelerator's tree (from the last check, or walked now), the .ot/.bt files, and OctoMap's
// own ray casting for the informational comparison. False: a file could not be written
// (printed; exit status 2).
bool export_map(const Options& o, const omu::MapConfig& cfg, const Workload& w, Drive& d, omu::Driver& drv,
                const omu::Mirror& mirror, omu::SimReport& r, Progress& progress) {
  std::vector<omu::Leaf> leaves;
  if (d.last_check && d.last_check->walked) {
    leaves = std::move(d.last_check->hw_leaves_list);
    r.nodes = d.last_check->hw_nodes;
    r.leaves = d.last_check->hw_leaves;
  } else {
    const omu::TreeStats st = drv.walk_map([&](const omu::Leaf& l) { leaves.push_back(l); });
    r.nodes = st.nodes;
    r.leaves = st.leaves;
  }
  if (mirror.has_insert_ray_tree() && !d.stopped) {
    progress.message("comparing with OctoMap's own insertRay per point");
    r.insert_ray = omu::check_insert_ray(mirror, leaves, r.nodes);
  } else if (o.check != "none") {
    r.insert_ray_not_run = w.scans.empty() ? "no rays (--updates)" : "the run was stopped early";
  }
  const auto hw_tree = omu::leaves_to_octree(leaves, o.res, cfg.params);
  try {
    QuietStderr quiet(o.quiet);
    if (!o.ot.empty()) omu::write_ot(*hw_tree, o.ot);
    if (!o.bt.empty()) omu::write_bt(*hw_tree, o.bt);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "omu-sim: error: %s\n", e.what());
    return false;
  }
  if (o.check != "none" && !w.scans.empty()) {
    progress.message("running OctoMap with its own ray casting (informational comparison)");
    const auto own = octomap_own(w.scans, o.res, o.max_range);
    const omu::ClassCompare cc = omu::compare_classes(*hw_tree, own->tree());
    r.own_done = true;
    r.own_nodes = own->size();
    r.own_leaves = own->leaves();
    r.own_acc_leaves = cc.a_leaves;
    r.own_acc_class_mismatches = cc.a_in_b_class_mismatches;
    r.own_acc_unknown = cc.a_unknown_in_b;
    r.own_ref_leaves = cc.b_leaves;
    r.own_ref_class_mismatches = cc.b_in_a_class_mismatches;
    r.own_ref_unknown = cc.b_unknown_in_a;
  }
  return true;
}

// ---- figures ---------------------------------------------------------------------------------
// The counters summed over the scans (acc), the rows at the end (fin), and the rates at the clock.
void fill_figures(const Options& o, const Workload& w, const omu::HwCounters& acc, const omu::HwCounters& fin,
                  omu::SimReport& r) {
  r.checked = o.check != "none";
  r.scans = w.scans.size();
  r.points = w.total_points;
  r.points_rejected = acc.points_rejected;
  r.rays = acc.rays;
  r.voxel_updates = acc.voxel_updates;
  r.cycles = acc.cycles;
  uint64_t busy_all = 0, updates_all = 0, rd_all = 0, wr_all = 0;
  r.cycles_per_update = acc.voxel_updates ? double(acc.cycles) / double(acc.voxel_updates) : 0.0;
  for (unsigned p = 0; p < omu::kNumPes; ++p) {
    const auto& d = acc.pe[p];
    r.pe_busy.push_back(acc.cycles ? 100.0 * double(d.busy) / double(acc.cycles) : 0.0);
    r.pe_updates.push_back(d.updates);
    r.pe_noops.push_back(d.noops);
    r.pe_prunes.push_back(d.prunes);
    r.pe_expands.push_back(d.expands);
    r.pe_refused.push_back(d.refused);
    r.pe_stall.push_back(d.stall);
    r.pe_cycles_per_update_per_pe.push_back(d.updates ? double(d.busy) / double(d.updates) : 0.0);
    r.pe_rd_words.push_back(d.rd_words);
    r.pe_wr_words.push_back(d.wr_words);
    busy_all += d.busy;
    updates_all += d.updates;
    rd_all += d.rd_words;
    wr_all += d.wr_words;
    r.rows_used.push_back(fin.pe[p].rows_hwm);
    r.rows_now.push_back(fin.pe[p].rows_used);
    r.prunes += d.prunes;
    r.expands += d.expands;
    r.noops += d.noops;
    r.refused += d.refused;
  }
  if (updates_all) {
    r.pe_cycles_per_update = double(busy_all) / double(updates_all);
    r.bank_rd_words_per_update = double(rd_all) / double(updates_all);
    r.bank_wr_words_per_update = double(wr_all) / double(updates_all);
  }
  r.time_s = double(acc.cycles) / (o.clock_ghz * 1e9);
  if (r.time_s > 0) {
    r.scans_per_s = double(r.scans) / r.time_s;
    r.frames_per_s_320x240 = double(r.points) / 76800.0 / r.time_s;
    r.updates_per_s = double(r.voxel_updates) / r.time_s;
  }
}

// The verdict: exit status 1 for mismatches, refused updates, a fired assertion or an AXI4-Lite
// protocol error.
void decide_result(omu::SimReport& r) {
  std::vector<std::string> fails;
  if (r.mismatches) fails.push_back(fmt::format("{} mismatches against OctoMap", r.mismatches));
  if (r.insert_ray && r.insert_ray->done && !r.insert_ray->ok()) {
    const omu::InsertRayCheck& c = *r.insert_ray;
    fails.push_back(fmt::format("OctoMap's own insertRay: {} unexplained rays, {} unexplained map differences, {} "
                                "differing rays ({:.4f} %, cap {:.2f} %)",
                                c.rays.unexplained, c.unexplained_differences, c.rays.differing,
                                100.0 * c.differing_rate(), 100.0 * c.max_rate));
  }
  if (r.refused)
    fails.push_back(fmt::format("{} updates refused: a PE memory is full (PE_ROWS_HWM reached {} rows); rebuild with "
                                "more rows: cmake -DOMU_SIM_ROWS=<N>",
                                r.refused, kBuiltRows));
  if (r.assertion_error)
    fails.push_back(fmt::format("{} RTL assertion failure{} (the simulator printed which above)", r.assertion_failures,
                                r.assertion_failures == 1 ? "" : "s"));
  if (r.protocol_errors)
    fails.push_back(fmt::format("{} AXI4-Lite protocol error{} seen by the bus model (first: {})", r.protocol_errors,
                                r.protocol_errors == 1 ? "" : "s", r.first_protocol_error));
  if (!fails.empty()) {
    r.exit_code = kExitMismatch;
    r.result = "FAIL: " + fails[0];
    for (size_t i = 1; i < fails.size(); ++i) r.result += "; " + fails[i];
  } else {
    r.exit_code = kExitOk;
    r.result = r.checked ? "PASS: the accelerator's map equals OctoMap's" : "NOT CHECKED (--check none)";
  }
  if (!r.sim_assertions) r.result += " (fast build: RTL assertions not evaluated)";
}

// The text report on stdout and the JSON file; false: writing the JSON failed (printed).
bool write_reports(const Options& o, const omu::SimReport& r) {
  std::fputs(omu::format_text(r).c_str(), stdout);
  std::fflush(stdout);
  if (o.json.empty()) return true;
  std::ofstream j(o.json, std::ios::trunc);
  j << omu::format_json(r);
  if (!j.flush()) {
    std::fprintf(stderr, "omu-sim: error: %s: writing the JSON report failed\n", o.json.c_str());
    return false;
  }
  return true;
}

int run(const Options& o) {
  using Clock = std::chrono::steady_clock;
  const auto t_start = Clock::now();
  Progress progress(o.quiet);
  omu::SimReport r;
  r.input = o.updates.empty() ? o.input : o.updates;
  r.resolution = o.res;
  r.max_range = o.max_range;
  r.mode = o.mode;
  r.pes = o.pes;
  r.check = o.check;
  r.clock_ghz = o.clock_ghz;
  r.ot_path = o.ot;
  r.bt_path = o.bt;
  r.json_path = o.json;

  Workload w;
  if (!read_input(o, r, w, progress)) return kExitUsage;

  // ---- the accelerator -----------------------------------------------------------------------
  omu::MapConfig cfg;
  cfg.resolution = o.res;
  cfg.max_range = o.max_range;
  if (!choose_trace_window(o, cfg, w, r, progress)) return kExitUsage;
  omu::events::clear();
  Session sess(kBuiltRows, cfg, {}, 1, "omu-sim");
  omu::Driver& drv = sess.drv();
  // The end-to-end comparison with OctoMap's own insertRay (check_insert_ray) for point input.
  if (o.check != "none" && !w.scans.empty()) sess.mirror().keep_insert_ray_tree();
  if (!o.trace.empty()) arm_trace(sess, o.trace, r);
  r.rows = drv.info().rows;
  if (r.rows != kBuiltRows)
    throw omu::DriverError(fmt::format("ROWS reads {}, the build says {}", r.rows, kBuiltRows));

  Drive d = drive_workload(sess, o, w.scans, w.updates, progress, r, {});
  if (o.check == "final") progress.message("checked against OctoMap");
  if (sess.dut().tracing()) sess.dut().stop_trace();  // the window ran past the end
  if (!o.trace.empty()) {
    sess.bus().set_tick_hook({});
    r.trace_last = std::min<uint64_t>(r.trace_last, sess.dut().cycle());
  }
  const omu::HwCounters fin = drv.counters();
  if (!export_map(o, cfg, w, d, drv, sess.mirror(), r, progress)) return kExitUsage;

  fill_figures(o, w, d.acc, fin, r);
  r.hw_errors = drv.errors().to_string();
  const omu::HarnessErrors he = sess.harness_errors();
  r.assertion_error = he.assertions > 0;
  r.assertion_failures = he.assertions;
  r.protocol_errors = he.protocol;
  r.first_protocol_error = he.first_protocol;
  r.sim_wall_s = d.sim_wall;
  r.sim_build = kFastBuild ? "fast" : "checked";
  r.sim_assertions = !kFastBuild;
  decide_result(r);
  r.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return write_reports(o, r) ? r.exit_code : kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  Flags f;
  CLI::App app{"", "omu-sim"};
  add_flags(app, o, f);
  try {
    app.parse(argc, argv);
    check_values(o, f);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);  // the help on stdout, status 0
  } catch (const std::exception& e) {  // CLI::ParseError (CLI11's own exit codes are not used), UsageError
    std::fprintf(stderr, "omu-sim: error: %s\n%s(omu-sim --help for details)\n", e.what(), kUsage);
    return kExitUsage;
  }
  if (o.fast && !kFastBuild) return exec_fast_build(argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omu-sim: simulation failed: %s\n", e.what());
    return kExitMismatch;
  }
}
