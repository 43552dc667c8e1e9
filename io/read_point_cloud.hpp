#pragma once
// Reads a point cloud with CGAL's point-set I/O (PLY ascii/binary, XYZ, PWN, OFF),
// after a scan that refuses bad files with a message naming the file and the line or
// record (CGAL's readers only say that they failed).
#include <optional>
#include <string>

#include "core/point_cloud.hpp"
#include "io/point_format.hpp"

namespace mlslice {

struct ReadPointsResult {
  PointCloud cloud;  // normals filled only when the file has them
  PointFormat format = PointFormat::Ply;
  bool normals_in_file = false;
};

// Throws InputError: missing file, directory, empty file, malformed header or line,
// header counts the data does not hold, non-finite values.
ReadPointsResult read_point_cloud(const std::string& path, std::optional<PointFormat> format = std::nullopt);

}  // namespace mlslice
