// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The one translation unit that includes PCL (PCD and PLY through pcl::PCDReader/PLYReader,
// conversions to pcl::PointCloud). Everything else uses the PCL-free omu/io/readers.h.
#include <fmt/format.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>

#include "omu/io/readers.h"
#include "omu/io/readers_pcl.h"

namespace omu {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: {}", path, what));
}

uint64_t checked_size(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(path, fmt::format("cannot open ({})", std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) fail(path, "not a regular file");
  if (st.st_size == 0) fail(path, "empty file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) fail(path, fmt::format("cannot open ({})", std::strerror(errno)));
  return static_cast<uint64_t>(st.st_size);
}

// PCL prints its own diagnostics (errors to stderr); keep its errors, drop the harmless
// warnings (e.g. loadPLYFile's "property ... not handled").
void quiet_pcl() {
  static const bool once = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
    return true;
  }();
  (void)once;
}

bool has_field(const pcl::PCLPointCloud2& c, const char* name) {
  for (const auto& f : c.fields)
    if (f.name == name) return true;
  return false;
}

// x, y, z present; the cloud converted to PointXYZ.
PointScan to_scan(const std::string& path, const pcl::PCLPointCloud2& blob, const Eigen::Vector4f& origin,
                  const char* what) {
  for (const char* n : {"x", "y", "z"})
    if (!has_field(blob, n)) fail(path, fmt::format("malformed {}: no '{}' field (need x, y and z)", what, n));
  const uint64_t n = uint64_t(blob.width) * blob.height;
  if (n == 0) fail(path, fmt::format("empty {}: no points", what));
  if (blob.data.size() < n * blob.point_step)
    fail(path, fmt::format("truncated {}: {} points need {} bytes of data, got {}", what, n, n * blob.point_step,
                           blob.data.size()));
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(blob, cloud);
  if (cloud.size() != n) fail(path, fmt::format("{}: converted {} of {} points", what, cloud.size(), n));
  PointScan s;
  s.source = path;
  s.points.reserve(cloud.size());
  for (const auto& p : cloud) s.points.push_back({p.x, p.y, p.z});
  s.origin = {origin[0], origin[1], origin[2]};
  return s;
}

// ASCII data rows (PCD points, PLY vertices): `rows` lines of `values` numbers each (nan and
// inf allowed: such points pass through to the accelerator, which rejects them). Blank lines
// are skipped; lines beyond `rows` are left to the caller (PLY: other elements follow).
void check_ascii_rows(const std::string& path, std::istream& in, size_t line_no, uint64_t rows, uint64_t values,
                      const char* what, const char* row_name, bool extra_allowed = false) {
  std::string line;
  uint64_t seen = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (seen == rows) {
      if (extra_allowed) return;
      fail(path, fmt::format("malformed {}: line {}: more data lines than the {} {}s the header declares", what,
                             line_no, rows, row_name));
    }
    std::istringstream is(line);
    std::string tok;
    uint64_t k = 0;
    while (is >> tok) {
      char* end = nullptr;
      std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0')
        fail(path, fmt::format("malformed {}: line {}: \"{}\" is not a number (in \"{}\")", what, line_no, tok,
                               line.substr(0, 80)));
      ++k;
    }
    if (k != values)
      fail(path, fmt::format("malformed {}: line {}: {} values, the header declares {} per {} (\"{}\")", what,
                             line_no, k, values, row_name, line.substr(0, 80)));
    ++seen;
  }
  if (seen < rows)
    fail(path, fmt::format("truncated {}: {} of the {} {}s the header declares", what, seen, rows, row_name));
}

// PCL's PCD header reader accepts text that is not a PCD header at all, and PCDReader::read
// then crashes on it (PCL 1.13: SIGSEGV on "garbage\n1 2 3\n"). So the header lines are
// checked first: known keywords only, the required ones present, consistent counts. The data
// itself is left to PCL.
void check_pcd_header(const std::string& path, uint64_t file_size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, fmt::format("cannot open ({})", std::strerror(errno)));
  std::string line;
  size_t line_no = 0, nfields = 0;
  std::map<std::string, std::vector<std::string>> kv;
  bool data = false;
  while (!data && line_no < 200 && std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream is(line);
    std::string key;
    if (!(is >> key) || key[0] == '#') continue;
    static const std::set<std::string> known = {"VERSION", "FIELDS", "SIZE",      "TYPE", "COUNT",
                                                "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    if (!known.count(key))
      fail(path, fmt::format("malformed PCD header: line {} (\"{}\") is not a PCD header line (expected VERSION, "
                             "FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA)",
                             line_no, line.substr(0, 60)));
    std::vector<std::string> vals;
    std::string v;
    while (is >> v) vals.push_back(v);
    if (vals.empty()) fail(path, fmt::format("malformed PCD header: line {}: {} has no value", line_no, key));
    kv[key] = vals;
    data = key == "DATA";
  }
  for (const char* k : {"FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT", "POINTS", "DATA"})
    if (!kv.count(k)) fail(path, fmt::format("malformed PCD header: no {} line{}", k, data ? "" : " before DATA"));
  nfields = kv["FIELDS"].size();
  for (const char* k : {"SIZE", "TYPE", "COUNT"})
    if (kv.count(k) && kv[k].size() != nfields)
      fail(path, fmt::format("malformed PCD header: {} has {} entries, FIELDS has {}", k, kv[k].size(), nfields));
  const std::string& d = kv["DATA"][0];
  if (d != "ascii" && d != "binary" && d != "binary_compressed")
    fail(path, fmt::format("malformed PCD header: DATA \"{}\" (expected ascii, binary or binary_compressed)", d));
  auto count = [&](const char* k) {
    const std::string& t = kv[k][0];
    if (t.empty() || t.size() > 10 || t.find_first_not_of("0123456789") != std::string::npos)
      fail(path, fmt::format("malformed PCD header: {} \"{}\" is not a count", k, t));
    return std::stoull(t);
  };
  const uint64_t w = count("WIDTH"), h = count("HEIGHT"), n = count("POINTS");
  if (w * h != n) fail(path, fmt::format("malformed PCD header: WIDTH x HEIGHT = {} x {} but POINTS {}", w, h, n));
  // PCL allocates POINTS x point size before it reads any data: the count must fit the file.
  uint64_t point_bytes = 0, values = 0;
  for (size_t i = 0; i < nfields; ++i) {
    const uint64_t c = kv.count("COUNT") ? std::strtoull(kv["COUNT"][i].c_str(), nullptr, 10) : 1;
    const uint64_t sz = std::strtoull(kv["SIZE"][i].c_str(), nullptr, 10);
    if (c == 0 || c > 4096 || (sz != 1 && sz != 2 && sz != 4 && sz != 8))
      fail(path, fmt::format("malformed PCD header: field {} has SIZE {} COUNT {}", kv["FIELDS"][i],
                             kv["SIZE"][i], kv.count("COUNT") ? kv["COUNT"][i] : std::string("1")));
    point_bytes += c * sz;
    values += c;
  }
  const uint64_t min_bytes = d == "ascii" ? 2 * values : d == "binary" ? point_bytes : 1;
  const uint64_t room = d == "binary_compressed" ? 256 * file_size : file_size;  // LZF ratio bound
  if (n > room / min_bytes)
    fail(path, fmt::format("truncated or malformed PCD: the header declares {} points, which need at least {} bytes, "
                           "the file has {}",
                           n, n * min_bytes, file_size));
  // PCL's ASCII reader turns a bad token into 0 and a short line into 0 0 0 without an error:
  // check the data lines here.
  if (d == "ascii") check_ascii_rows(path, in, line_no, n, values, "PCD", "point");
}

// The same guard for PLY: PCL's PLYReader allocates the declared vertex count up front.
uint64_t check_ply_header(const std::string& path, uint64_t file_size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, fmt::format("cannot open ({})", std::strerror(errno)));
  std::string line, format;
  uint64_t vertices = 0, point_bytes = 0, props = 0;
  bool in_vertex = false, end = false, vertex_first = false, vertex_list = false, any_element = false;
  size_t line_no = 0;
  while (!end && line_no < 500 && std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream is(line);
    std::string key;
    if (!(is >> key)) continue;
    if (key == "format") {
      is >> format;
    } else if (key == "element") {
      std::string name, count;
      is >> name >> count;
      in_vertex = name == "vertex";
      if (!any_element) vertex_first = in_vertex;
      any_element = true;
      if (in_vertex) {
        if (count.empty() || count.size() > 12 || count.find_first_not_of("0123456789") != std::string::npos)
          fail(path, fmt::format("malformed PLY header: line {}: vertex count \"{}\"", line_no, count));
        vertices = std::stoull(count);
      }
    } else if (key == "property" && in_vertex) {
      std::string type;
      is >> type;
      if (type == "list") vertex_list = true;
      static const std::map<std::string, uint64_t> sizes = {
          {"char", 1},  {"uchar", 1},  {"int8", 1},  {"uint8", 1},   {"short", 2},   {"ushort", 2},
          {"int16", 2}, {"uint16", 2}, {"int", 4},   {"uint", 4},    {"int32", 4},   {"uint32", 4},
          {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
      const auto it = sizes.find(type);
      point_bytes += it == sizes.end() ? 1 : it->second;  // lists: at least their count byte
      ++props;
    } else if (key == "end_header") {
      end = true;
    }
  }
  if (!end) fail(path, "malformed or truncated PLY header: no end_header line");
  if (format.empty()) fail(path, "malformed PLY header: no format line");
  const uint64_t min_bytes = std::max<uint64_t>(1, format == "ascii" ? 2 * props : point_bytes);
  if (vertices > file_size / min_bytes)
    fail(path, fmt::format("truncated or malformed PLY: the header declares {} vertices, which need at least {} "
                           "bytes, the file has {}",
                           vertices, vertices * min_bytes, file_size));
  // PCL's ASCII PLY reader turns a bad token into NaN without an error: check the vertex rows
  // (when the vertices come first and have no list properties, as in point clouds).
  if (format == "ascii" && vertex_first && !vertex_list)
    check_ascii_rows(path, in, line_no, vertices, props, "PLY", "vertex", true);
  return vertices;
}

}  // namespace

PointScan read_pcd(const std::string& path) {
  quiet_pcl();
  const uint64_t size = checked_size(path);
  check_pcd_header(path, size);
  pcl::PCDReader reader;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  pcl::PCLPointCloud2 blob;
  if (reader.read(path, blob, origin, orientation, version) < 0)
    fail(path, "malformed or truncated PCD (pcl::PCDReader::read failed, see PCL's message above)");
  return to_scan(path, blob, origin, "PCD");
}

PointScan read_ply(const std::string& path) {
  quiet_pcl();
  const uint64_t size = checked_size(path);
  {
    // PLY magic first: PCL's parser reports little on a file that is not PLY at all.
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {0, 0, 0, 0};
    in.read(magic, 4);
    if (!in || std::memcmp(magic, "ply", 3) != 0 || (magic[3] != '\n' && magic[3] != '\r'))
      fail(path, "malformed PLY: the file does not start with the \"ply\" magic line");
  }
  const uint64_t vertices = check_ply_header(path, size);
  pcl::PLYReader reader;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  pcl::PCLPointCloud2 blob;
  if (reader.read(path, blob, origin, orientation, version) < 0)
    fail(path, "malformed or truncated PLY (pcl::PLYReader::read failed, see PCL's message above)");
  // PCL sizes the cloud from `obj_info num_cols/num_rows` when present (its own ASCII writer
  // puts the point count before dropping all-NaN points there), padding with zeros: the vertex
  // count of the header is what the file holds.
  if (uint64_t(blob.width) * blob.height > vertices && blob.data.size() >= vertices * blob.point_step) {
    blob.width = static_cast<uint32_t>(vertices);
    blob.height = 1;
    blob.row_step = blob.width * blob.point_step;
    blob.data.resize(vertices * blob.point_step);
  }
  return to_scan(path, blob, Eigen::Vector4f::Zero(), "PLY");
}

pcl::PointCloud<pcl::PointXYZ> to_pcl(const PointScan& scan) {
  pcl::PointCloud<pcl::PointXYZ> c;
  c.reserve(scan.points.size());
  for (const auto& p : scan.points) c.push_back(pcl::PointXYZ(p[0], p[1], p[2]));
  c.width = static_cast<uint32_t>(scan.points.size());
  c.height = 1;
  c.is_dense = std::all_of(scan.points.begin(), scan.points.end(), [](const std::array<float, 3>& p) {
    return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
  });
  c.sensor_origin_ = Eigen::Vector4f(scan.origin[0], scan.origin[1], scan.origin[2], 0.0f);
  c.sensor_orientation_ = Eigen::Quaternionf::Identity();
  return c;
}

PointScan from_pcl(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::string& source) {
  PointScan s;
  s.source = source;
  s.points.reserve(cloud.size());
  for (const auto& p : cloud) s.points.push_back({p.x, p.y, p.z});
  s.origin = {cloud.sensor_origin_[0], cloud.sensor_origin_[1], cloud.sensor_origin_[2]};
  return s;
}

std::vector<pcl::PointCloud<pcl::PointXYZ>> read_scans_pcl(const std::string& path, const ScanRange& range) {
  std::vector<pcl::PointCloud<pcl::PointXYZ>> out;
  for (const PointScan& s : read_scans(path, range)) out.push_back(to_pcl(s));
  return out;
}

void write_pcd(const std::string& path, const PointScan& scan, bool binary) {
  quiet_pcl();
  const pcl::PointCloud<pcl::PointXYZ> c = to_pcl(scan);
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(c, blob);
  pcl::PCDWriter w;
  const int r = binary ? w.writeBinary(path, blob, c.sensor_origin_, c.sensor_orientation_)
                       : w.writeASCII(path, blob, c.sensor_origin_, c.sensor_orientation_, 9);
  if (r < 0) fail(path, "cannot write PCD (pcl::PCDWriter failed)");
}

void write_ply(const std::string& path, const PointScan& scan, bool binary) {
  quiet_pcl();
  const pcl::PointCloud<pcl::PointXYZ> c = to_pcl(scan);
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(c, blob);
  pcl::PLYWriter w;
  // No camera element: PCL 1.13's PLYReader does not read it back (the origin of a .ply is 0 0 0).
  // PCL's ASCII PLY writer keeps 6 significant digits and drops points whose x, y and z are all
  // NaN (binary keeps everything exactly).
  const int r = binary ? w.writeBinary(path, blob, c.sensor_origin_, c.sensor_orientation_, false)
                       : w.writeASCII(path, blob, c.sensor_origin_, c.sensor_orientation_, 9, false);
  if (r < 0) fail(path, "cannot write PLY (pcl::PLYWriter failed)");
}

}  // namespace omu
