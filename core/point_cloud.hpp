#pragma once
// A point set with optional per-point normals (the input of the MLS surface).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace mlslice {

struct PointCloud {
  std::vector<Eigen::Vector3d> points;
  // Empty, or one unit normal per point (outward for a closed scan).
  std::vector<Eigen::Vector3d> normals;

  std::size_t size() const { return points.size(); }
  bool has_normals() const { return !normals.empty(); }
};

struct BoundingBox {
  Eigen::Vector3d min{Eigen::Vector3d::Constant(0.0)};
  Eigen::Vector3d max{Eigen::Vector3d::Constant(0.0)};
  Eigen::Vector3d extent() const { return max - min; }
  double diagonal() const { return extent().norm(); }
};

// Bounding box of a non-empty set of points.
BoundingBox bounding_box(const std::vector<Eigen::Vector3d>& points);

}  // namespace mlslice
