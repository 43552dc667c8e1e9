#pragma once
// Planar regions as toolpath/ sees them: polygons with holes, in mm. Outer boundaries run
// counter-clockwise, holes clockwise (the slicer's convention).
#include <Eigen/Core>
#include <vector>

namespace mlslice {

using Polygon = std::vector<Eigen::Vector2d>;   // closed, first vertex not repeated
using Polyline = std::vector<Eigen::Vector2d>;  // open

struct ExPolygon {
  Polygon outer;
  std::vector<Polygon> holes;
};
using ExPolygons = std::vector<ExPolygon>;

double area(const Polygon& p);      // signed, > 0 counter-clockwise
double area(const ExPolygon& p);    // outer minus holes
double area(const ExPolygons& ps);  // sum
double length(const Polyline& p);

// Every boundary (outers and holes) of a region set.
std::vector<Polygon> boundaries(const ExPolygons& ps);

// Whether q lies inside the region (inside the outer boundary and outside every hole).
bool contains(const ExPolygons& ps, const Eigen::Vector2d& q);

}  // namespace mlslice
