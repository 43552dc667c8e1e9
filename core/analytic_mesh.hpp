#pragma once
// Triangle meshes of some analytic fixtures (the same sizes as analytic_shape.cpp), so that
// a mesh slicer (PrusaSlicer) can slice the very model that `mlslice sample` samples.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/analytic_shape.hpp"

namespace mlslice {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;  // counter-clockwise seen from outside
};

// Sphere, flat torus, box and box with a hole; `segments` around each circle. Throws
// std::invalid_argument for the other shapes.
TriangleMesh mesh_shape(ShapeKind kind, int segments = 256);

// Σ of the signed tetrahedron volumes (> 0 for a closed, outward-oriented mesh).
double mesh_volume(const TriangleMesh& mesh);

}  // namespace mlslice
