#include "core/height_function.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace mlslice {

void HeightFunction::frame(Eigen::Vector3d& u, Eigen::Vector3d& v) const {
  const Eigen::Vector3d a = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = (a - a.dot(d) * d).normalized();
  v = d.cross(u);
}

}  // namespace mlslice
