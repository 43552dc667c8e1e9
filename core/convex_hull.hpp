#pragma once
// The convex hull of points in the plane (Andrew's monotone chain): the skirt around a first
// layer, a G-code object's outline for a print host.
#include <Eigen/Core>
#include <vector>

namespace mlslice {

// Counter-clockwise, no collinear points, the first vertex not repeated; fewer than three
// distinct points come back as they are (sorted, duplicates removed).
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

}  // namespace mlslice
