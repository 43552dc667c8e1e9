#pragma once
// Perimeter loops by inward offsets, as PrusaSlicer makes them: the first (external) loop's
// centre line half a width inside the contour, each next one a bead spacing further in.
// Beads of the rounded-rectangle model (io/write_gcode.hpp) overlap: neighbouring centre
// lines are s = w − h (1 − π/4) apart for the material to fill the area exactly.
#include <string>

#include "toolpath/polygon_set.hpp"

namespace mlslice {

struct PerimeterLoop {
  Polygon points;  // outer loops counter-clockwise, loops around holes clockwise
  int index = 0;   // 0 = external perimeter
  bool hole = false;
};

struct Perimeters {
  std::vector<PerimeterLoop> loops;
  ExPolygons inner;  // inside the last loop by half a spacing (for infill)
  // Parts of the region too narrow for a loop (no centre line half a width in): their
  // area, in mm², and where they are.
  double thin_area = 0.0;
  std::vector<Eigen::Vector2d> thin_at;
};

Perimeters make_perimeters(const ExPolygons& region, int count, double width, double spacing);

// s = w − h (1 − π/4): the distance between neighbouring bead centre lines.
double bead_spacing(double width, double height);

}  // namespace mlslice
