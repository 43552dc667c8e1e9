#include "io/read_point_cloud.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_off_points.h>
#include <CGAL/IO/read_ply_points.h>
#include <CGAL/IO/read_xyz_points.h>
#include <CGAL/property_map.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include "core/input_error.hpp"
#include "io/ply_header.hpp"
#include "io/text_records.hpp"

namespace mlslice {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using PointWithNormal = std::pair<Point, Vector>;
using PointMap = CGAL::First_of_pair_property_map<PointWithNormal>;
using NormalMap = CGAL::Second_of_pair_property_map<PointWithNormal>;

// CGAL's readers print their own diagnostics on std::cerr; ours replace them. std::cerr is
// one per process, so while it is redirected no other thread may use it or redirect it:
// the guard holds a process-wide lock (batch jobs read their inputs one at a time; the
// reading is a small part of a job).
std::mutex& cerr_mutex() {
  static std::mutex m;
  return m;
}

class SilenceCerr {
 public:
  SilenceCerr() : lock_(cerr_mutex()), old_(std::cerr.rdbuf(sink_.rdbuf())) {}
  ~SilenceCerr() { std::cerr.rdbuf(old_); }

 private:
  std::lock_guard<std::mutex> lock_;
  std::ostringstream sink_;
  std::streambuf* old_;
};

std::string read_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw InputError(path + ": no such file");
  if (fs::is_directory(st)) throw InputError(path + ": is a directory, expected a point-cloud file");
  if (!fs::is_regular_file(st)) throw InputError(path + ": not a regular file, expected a point-cloud file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be opened for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  std::string bytes = buffer.str();
  if (bytes.empty()) throw InputError(path + ": file is empty, expected a point cloud");
  return bytes;
}

bool has_normal_properties(const PlyElement& v) {
  return v.index_of("nx") >= 0 && v.index_of("ny") >= 0 && v.index_of("nz") >= 0;
}

// Checks that the data promised by the header is there, before CGAL reads it.
void check_ply_data(const std::string& bytes, const PlyHeader& header, const std::string& path) {
  std::uint64_t skip_records = 0;
  std::uint64_t offset = header.data_offset;
  bool offset_known = true;
  const PlyElement* vertex = header.vertex();
  for (const PlyElement& e : header.elements) {
    if (&e == vertex) break;
    skip_records += e.count;
    if (e.fixed_size() && offset_known)
      offset += e.count * e.record_size();
    else
      offset_known = false;
  }
  const std::uint64_t available = bytes.size() > offset ? bytes.size() - offset : 0;
  if (header.encoding == PlyEncoding::Ascii) {
    scan_ascii_ply_vertices(bytes, header.data_offset, header.header_lines + 1, skip_records, vertex->count,
                            vertex->properties.size(), path);
    return;
  }
  if (!vertex->fixed_size()) return;  // list properties in vertices: CGAL checks as it reads
  if (!offset_known) return;
  const std::uint64_t record = vertex->record_size();
  if (vertex->count > available / record)
    throw InputError(path + ": the header promises " + std::to_string(vertex->count) + " vertices (" +
                     std::to_string(record) + " bytes each), the file holds " + std::to_string(available / record));
}

void to_cloud(const std::vector<PointWithNormal>& in, bool normals, PointCloud& cloud) {
  cloud.points.resize(in.size());
  if (normals) cloud.normals.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Point& p = in[i].first;
    cloud.points[i] = Eigen::Vector3d(p.x(), p.y(), p.z());
    if (normals) {
      const Vector& n = in[i].second;
      cloud.normals[i] = Eigen::Vector3d(n.x(), n.y(), n.z());
    }
  }
}

}  // namespace

ReadPointsResult read_point_cloud(const std::string& path, std::optional<PointFormat> format) {
  ReadPointsResult result;
  const std::string bytes = read_file(path);
  result.format = format ? *format : format_from_path(path);

  std::uint64_t expected = 0;
  bool normals = false;
  switch (result.format) {
    case PointFormat::Ply: {
      const PlyHeader header = parse_ply_header(bytes, path);
      check_ply_data(bytes, header, path);
      expected = header.vertex()->count;
      normals = has_normal_properties(*header.vertex());
      break;
    }
    case PointFormat::Xyz:
    case PointFormat::Pwn: {
      const TextScan scan = scan_xyz(bytes, path, result.format == PointFormat::Pwn);
      expected = scan.points;
      normals = scan.normals;
      break;
    }
    case PointFormat::Off: {
      const TextScan scan = scan_off(bytes, path);
      expected = scan.points;
      normals = scan.normals;
      break;
    }
  }
  if (expected == 0) throw InputError(path + ": no points, expected a point cloud");

  std::vector<PointWithNormal> points;
  std::istringstream in(bytes, std::ios::in | std::ios::binary);
  bool ok = false;
  {
    SilenceCerr quiet;
    auto with_normals = CGAL::parameters::point_map(PointMap()).normal_map(NormalMap());
    auto points_only = CGAL::parameters::point_map(PointMap());
    switch (result.format) {
      case PointFormat::Ply:
        ok = normals ? CGAL::IO::read_PLY(in, std::back_inserter(points), with_normals)
                     : CGAL::IO::read_PLY(in, std::back_inserter(points), points_only);
        break;
      case PointFormat::Xyz:
      case PointFormat::Pwn:
        ok = normals ? CGAL::IO::read_XYZ(in, std::back_inserter(points), with_normals)
                     : CGAL::IO::read_XYZ(in, std::back_inserter(points), points_only);
        break;
      case PointFormat::Off:
        ok = normals ? CGAL::IO::read_OFF(in, std::back_inserter(points), with_normals)
                     : CGAL::IO::read_OFF(in, std::back_inserter(points), points_only);
        break;
    }
  }
  if (!ok)
    throw InputError(path + ": CGAL could not read the " + format_name(result.format) +
                     " data (is the file of that format?)");
  if (points.size() != expected)
    throw InputError(path + ": read " + std::to_string(points.size()) + " points, the file declares " +
                     std::to_string(expected));
  to_cloud(points, normals, result.cloud);
  result.normals_in_file = normals;
  return result;
}

}  // namespace mlslice
