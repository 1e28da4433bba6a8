// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The PCL-free part of omu/io/readers.h: format dispatch, .graph and scan.dat through the OctoMap
// reference loaders (omu::ref), list files, --updates files. PCD and PLY: readers_pcl.cpp.
#include <fmt/format.h>
#include <octomap/octomap_types.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>

#include "omu/ref/octomap_ref.h"
#include "omu/io/readers.h"

namespace omu {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: {}", path, what));
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void check_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(path, fmt::format("cannot open ({})", std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) fail(path, "not a regular file");
  if (st.st_size == 0) fail(path, "empty file");
}

PointScan from_ref(const ref::Scan& s, std::string source) {
  PointScan p;
  p.source = std::move(source);
  p.points.reserve(s.points.size());
  for (const auto& q : s.points) p.points.push_back({q.x(), q.y(), q.z()});
  p.origin = {s.origin.x(), s.origin.y(), s.origin.z()};
  return p;
}

// Strict number parsing: the whole token must be the number.
bool parse_double(const std::string& tok, double* v) {
  if (tok.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *v = std::strtod(tok.c_str(), &end);
  return end && *end == '\0' && errno != ERANGE;
}

bool parse_key(const std::string& tok, uint16_t* k) {
  if (tok.empty() || tok.size() > 5) return false;
  for (char c : tok)
    if (c < '0' || c > '9') return false;
  const unsigned long v = std::strtoul(tok.c_str(), nullptr, 10);
  if (v > 65535) return false;
  *k = static_cast<uint16_t>(v);
  return true;
}

std::vector<std::string> split_ws(const std::string& line) {
  std::istringstream is(line);
  std::vector<std::string> t;
  std::string s;
  while (is >> s) t.push_back(s);
  return t;
}

// Lines of a text file, '\r' stripped. Throws on missing/empty.
std::vector<std::string> read_lines(const std::string& path) {
  check_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, fmt::format("cannot open ({})", std::strerror(errno)));
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  if (in.bad()) fail(path, "read error");
  return lines;
}

bool skip_line(const std::string& line) {
  const size_t i = line.find_first_not_of(" \t");
  return i == std::string::npos || line[i] == '#';
}

uint32_t graph_node_count(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  uint32_t n = 0;
  in.read(reinterpret_cast<char*>(&n), 4);
  return n;
}

void check_range(const std::string& path, const ScanRange& r, size_t total) {
  if (r.first >= total)
    fail(path, fmt::format("scan range {}:{} selects no scan: the file has {} scan{}", r.first,
                           r.last == std::numeric_limits<size_t>::max() ? std::string() : std::to_string(r.last),
                           total, total == 1 ? "" : "s"));
}

}  // namespace

InputFormat input_format(const std::string& path) {
  const std::string p = lower(path);
  if (ends_with(p, ".graph")) return InputFormat::kGraph;
  if (ends_with(p, ".pcd")) return InputFormat::kPcd;
  if (ends_with(p, ".ply")) return InputFormat::kPly;
  if (ends_with(p, ".txt") || ends_with(p, ".list")) return InputFormat::kList;
  if (ends_with(p, ".dat") || ends_with(p, ".bz2")) return InputFormat::kScanDat;
  return InputFormat::kUnknown;
}

const char* format_name(InputFormat f) {
  switch (f) {
    case InputFormat::kGraph: return "graph";
    case InputFormat::kPcd: return "pcd";
    case InputFormat::kPly: return "ply";
    case InputFormat::kList: return "list";
    case InputFormat::kScanDat: return "scan.dat";
    case InputFormat::kUnknown: break;
  }
  return "unknown";
}

ScanRange parse_scan_range(const std::string& text) {
  auto bad = [&](const char* why) {
    throw std::invalid_argument(fmt::format("bad scan range \"{}\": {} (expected A:B, A:, :B or A; 0-based, B "
                                            "exclusive)",
                                            text, why));
  };
  auto num = [&](const std::string& s, size_t* v) {
    if (s.empty() || s.size() > 18 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      bad("not a non-negative integer");
    *v = static_cast<size_t>(std::strtoull(s.c_str(), nullptr, 10));
  };
  ScanRange r;
  const size_t colon = text.find(':');
  if (colon == std::string::npos) {
    num(text, &r.first);
    r.last = r.first + 1;
    return r;
  }
  if (text.find(':', colon + 1) != std::string::npos) bad("more than one ':'");
  const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
  if (a.empty() && b.empty()) bad("empty");
  if (!a.empty()) num(a, &r.first);
  if (!b.empty()) num(b, &r.last);
  if (r.last <= r.first) bad("B must be greater than A");
  return r;
}

std::vector<PointScan> read_list(const std::string& path, const ScanRange& range, size_t* total_scans) {
  const std::vector<std::string> lines = read_lines(path);
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  struct Entry {
    size_t line;
    std::string file;
    double v[7];
  };
  std::vector<Entry> entries;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (skip_line(lines[i])) continue;
    const auto t = split_ws(lines[i]);
    const std::string where = fmt::format("{}:{}", path, i + 1);
    if (t.size() != 8)
      fail(where, fmt::format("expected \"path x y z qw qx qy qz\" (8 fields), got {} in \"{}\" (point text "
                              "files must be named *.dat)",
                              t.size(), lines[i]));
    Entry e;
    e.line = i + 1;
    for (int k = 0; k < 7; ++k)
      if (!parse_double(t[k + 1], &e.v[k]) || !std::isfinite(e.v[k]))
        fail(where, fmt::format("field {} (\"{}\") is not a finite number", k + 2, t[k + 1]));
    const double qn = std::sqrt(e.v[3] * e.v[3] + e.v[4] * e.v[4] + e.v[5] * e.v[5] + e.v[6] * e.v[6]);
    if (std::fabs(qn - 1.0) > 1e-3)
      fail(where, fmt::format("quaternion qw qx qy qz = {} {} {} {} is not a unit quaternion (norm {})", e.v[3],
                              e.v[4], e.v[5], e.v[6], qn));
    for (int k = 3; k < 7; ++k) e.v[k] /= qn;
    std::filesystem::path f(t[0]);
    e.file = (f.is_relative() ? dir / f : f).string();
    const InputFormat fmt_ = input_format(e.file);
    if (fmt_ != InputFormat::kPcd && fmt_ != InputFormat::kPly && fmt_ != InputFormat::kScanDat)
      fail(where, fmt::format("\"{}\": a list entry must be a .pcd, .ply or .dat[.bz2] file", t[0]));
    entries.push_back(e);
  }
  if (entries.empty()) fail(path, "empty list: no scan lines (format: \"path x y z qw qx qy qz\" per line)");
  if (total_scans) *total_scans = entries.size();
  check_range(path, range, entries.size());
  std::vector<PointScan> out;
  for (size_t i = range.first; i < entries.size() && i < range.last; ++i) {
    const Entry& e = entries[i];
    const std::string where = fmt::format("{}:{}", path, e.line);
    PointScan s;
    try {
      switch (input_format(e.file)) {
        case InputFormat::kPcd: s = read_pcd(e.file); break;
        case InputFormat::kPly: s = read_ply(e.file); break;
        default: s = from_ref(ref::load_scan_dat(e.file).at(0), e.file); break;
      }
    } catch (const std::runtime_error& err) {
      fail(where, err.what());
    }
    const octomap::pose6d pose(octomath::Vector3(float(e.v[0]), float(e.v[1]), float(e.v[2])),
                               octomath::Quaternion(float(e.v[3]), float(e.v[4]), float(e.v[5]), float(e.v[6])));
    for (auto& p : s.points) {
      const octomath::Vector3 w = pose.transform(octomath::Vector3(p[0], p[1], p[2]));
      p = {w.x(), w.y(), w.z()};
    }
    const octomath::Vector3 o = pose.transform(octomath::Vector3(s.origin[0], s.origin[1], s.origin[2]));
    s.origin = {o.x(), o.y(), o.z()};
    s.source = fmt::format("{} ({})", where, e.file);
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<PointScan> read_scans(const std::string& path, const ScanRange& range, size_t* total_scans) {
  std::vector<PointScan> out;
  switch (input_format(path)) {
    case InputFormat::kGraph: {
      const size_t limit = range.last == std::numeric_limits<size_t>::max() ? 0 : range.last;
      const auto scans = ref::load_graph(path, limit);  // checks the whole file
      const size_t total = graph_node_count(path);
      if (total_scans) *total_scans = total;
      check_range(path, range, total);
      for (size_t i = range.first; i < scans.size(); ++i)
        out.push_back(from_ref(scans[i], fmt::format("{} node {}", path, i)));
      return out;
    }
    case InputFormat::kList: return read_list(path, range, total_scans);
    case InputFormat::kPcd: out.push_back(read_pcd(path)); break;
    case InputFormat::kPly: out.push_back(read_ply(path)); break;
    case InputFormat::kScanDat: out.push_back(from_ref(ref::load_scan_dat(path).at(0), path)); break;
    case InputFormat::kUnknown:
      check_file(path);
      fail(path, "unknown input format: the name must end in .graph, .pcd, .ply, .txt/.list (scan list) or "
                 ".dat/.dat.bz2/.bz2 (scan.dat text)");
  }
  if (total_scans) *total_scans = 1;
  check_range(path, range, 1);
  return out;
}

std::vector<KeyUpdate> read_voxel_updates(const std::string& path) {
  const std::vector<std::string> lines = read_lines(path);
  std::vector<KeyUpdate> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (skip_line(lines[i])) continue;
    const auto t = split_ws(lines[i]);
    const std::string where = fmt::format("{}:{}", path, i + 1);
    if (t.size() != 4)
      fail(where, fmt::format("expected \"kx ky kz hit|miss\" (4 fields), got {} in \"{}\"", t.size(), lines[i]));
    KeyUpdate u;
    uint16_t* k[3] = {&u.key.x, &u.key.y, &u.key.z};
    for (int a = 0; a < 3; ++a)
      if (!parse_key(t[a], k[a]))
        fail(where, fmt::format("key {} (\"{}\") is not an integer in 0..65535", "xyz"[a], t[a]));
    if (t[3] == "hit") {
      u.hit = true;
    } else if (t[3] == "miss") {
      u.hit = false;
    } else {
      fail(where, fmt::format("expected \"hit\" or \"miss\", got \"{}\"", t[3]));
    }
    out.push_back(u);
  }
  if (out.empty()) fail(path, "no updates (only blank or comment lines; format: \"kx ky kz hit|miss\" per line)");
  return out;
}

}  // namespace omu
