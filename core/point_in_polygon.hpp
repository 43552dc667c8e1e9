#pragma once
// Whether q lies inside a closed polygon (first vertex not repeated): the even-odd rule by
// a horizontal ray. Shared by the slicer's nesting, toolpath/ and the layer-file statistics.
#include <Eigen/Core>
#include <vector>

namespace mlslice {

inline bool point_in_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  bool in = false;
  if (poly.empty()) return false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

}  // namespace mlslice
