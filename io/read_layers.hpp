#pragma once
// Readers for CLI (ASCII and binary, short and long forms) and SLC layer files, ours or
// another writer's. Every count is checked against the bytes left before it is used.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace mlslice {

struct FilePolyline {
  int id = 0;
  int dir = 2;  // CLI: 0 clockwise (hole), 1 counter-clockwise (outer), 2 open; SLC: from the area sign
  std::vector<Eigen::Vector2d> points;  // as in the file (closed ones repeat the first point)
};

struct FileLayer {
  double z = 0.0;  // mm
  std::vector<FilePolyline> polylines;
  std::size_t hatches = 0;
  std::vector<std::array<Eigen::Vector2d, 2>> hatch_segments;  // start, end (mm)
};

struct LayerFile {
  std::string format;  // "cli-ascii", "cli-binary", "slc"
  double units = 1.0;  // mm per coordinate unit (coordinates below are converted to mm)
  std::vector<FileLayer> layers;
};

// Throws InputError naming the file and what is wrong.
LayerFile read_layer_file(const std::string& path);

}  // namespace mlslice
