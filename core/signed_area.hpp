#pragma once
// Signed area of a closed polygon (first vertex not repeated, or repeated: the closing edge
// then has zero length): > 0 counter-clockwise.
#include <Eigen/Core>
#include <vector>

namespace mlslice {

inline double signed_area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d& u = p[i];
    const Eigen::Vector2d& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

}  // namespace mlslice
