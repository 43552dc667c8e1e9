#pragma once
// The plain data of a powder-bed or resin layer as a CLI file carries it: closed scan
// contours (outer, hole) and hatch segments, in scan order. toolpath/ makes it (beam
// compensation, hatching); io/ writes and reads it.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace mlslice {

struct ScanPolyline {
  int dir = 1;                          // CLI: 1 counter-clockwise (outer), 0 clockwise (hole), 2 open
  std::vector<Eigen::Vector2d> points;  // closed ones: first point not repeated
};

using HatchSegment = std::array<Eigen::Vector2d, 2>;

struct ScanLayer {
  double z = 0.0;  // mm
  std::vector<ScanPolyline> polylines;
  std::vector<HatchSegment> hatches;  // in scan order
  bool hatches_first = false;         // scan order: hatches before the contours
};

}  // namespace mlslice
