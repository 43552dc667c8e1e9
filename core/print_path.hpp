#pragma once
// The plain data of an FDM print: per layer, the extrusion paths in print order. toolpath/
// makes it from the contours, io/ writes it as G-code; neither includes the other.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mlslice {

// OverhangPerimeter: the parts of a perimeter loop over air (toolpath/overhangs.hpp).
enum class PathRole {
  ExternalPerimeter,
  Perimeter,
  OverhangPerimeter,
  SolidInfill,
  TopSolidInfill,
  InternalInfill,
  BridgeInfill,
  Skirt
};

// PrusaSlicer's ;TYPE: names (print-farm tools and G-code viewers read them).
const char* to_string(PathRole role);

struct ExtrusionPath {
  PathRole role = PathRole::Perimeter;
  std::vector<Eigen::Vector2d> points;  // bed coordinates, mm
  bool closed = false;                  // a loop: the last point connects back to the first
  double width = 0.45;                  // mm
  // The bead's cross-section: a rounded rectangle of `width` by the layer height
  // (PrusaSlicer's model), or a round thread of diameter `width` (PrusaSlicer's thick
  // bridges and overhang perimeters), times `flow_ratio` (PrusaSlicer's bridge_flow_ratio
  // on thin bridges).
  bool round_bead = false;
  double flow_ratio = 1.0;
  // The travel to this path's first point leaves the part (crosses a boundary of the
  // layer's region): the writer retracts (and lifts) before it.
  bool travel_leaves_part = true;
  int object = -1;  // the separate part it belongs to (G-code object labels); -1: none (the skirt)
};

struct PrintLayer {
  double z = 0.0;                    // top of the layer on the bed, mm (the nozzle height)
  double height = 0.2;               // layer thickness, mm
  std::vector<ExtrusionPath> paths;  // in print order
  std::vector<std::string> warnings;
};

}  // namespace mlslice
