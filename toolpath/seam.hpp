#pragma once
// Where a perimeter loop starts and ends: its seam (PrusaSlicer's seam_position). Every
// rule looks at one layer only, so layers stay independent (parallel, and the same output
// for any thread count).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace mlslice {

enum class SeamPosition {
  Aligned,  // the sharpest concave corner (where a seam hides), else as Rear
  Nearest,  // the vertex nearest the nozzle (the shortest travel)
  Rear,     // the vertex nearest a point far behind the part (`rear`): the back, centred
  Random,   // a vertex drawn from a hash of the layer and the loop (seeded, reproducible)
};

SeamPosition parse_seam_position(const std::string& name);  // throws std::invalid_argument
const char* to_string(SeamPosition p);

// The index of the loop's start vertex. Loops run with the material on their left (outer
// loops counter-clockwise, loops around holes clockwise), so a concave corner, seen from
// outside the print, is a right turn. A corner is measured over `corner_window` mm of the
// loop on either side (scanned corners are rounded over about h: no single vertex turns
// much); Aligned takes the sharpest right turn of more than 30°.
// `rear`: one point for the whole print (rear_reference), so that rear seams line up from
// layer to layer even along a flat back face.
std::size_t seam_vertex(const std::vector<Eigen::Vector2d>& loop, SeamPosition rule, const Eigen::Vector2d& nozzle,
                        const Eigen::Vector2d& rear, std::uint64_t salt, double corner_window = 1.0);

// A point behind the part, centred on it: (centre x, max y + the larger extent), from the
// bounding box of every layer's paths' points.
Eigen::Vector2d rear_reference(const Eigen::Vector2d& min, const Eigen::Vector2d& max);

}  // namespace mlslice
