#pragma once
// Whether any two edges of a set of closed polygons cross (proper crossings, and touching
// of non-adjacent edges): a polygon that self-intersects, or two that cut each other.
// Edges are bucketed in a uniform grid, so the cost is near-linear in the vertex count.
#include <Eigen/Core>
#include <vector>

namespace mlslice {

// Polygons are closed, first vertex not repeated.
bool polygons_cross(const std::vector<std::vector<Eigen::Vector2d>>& polygons);

}  // namespace mlslice
