#include "core/mls_surface.hpp"

#include <stdexcept>

namespace mlslice {

BoundingBox bounding_box(const std::vector<Eigen::Vector3d>& points) {
  BoundingBox box;
  if (points.empty()) return box;
  box.min = box.max = points.front();
  for (const Eigen::Vector3d& p : points) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

MlsSurface::MlsSurface(const PointCloud& cloud, const SpatialIndex& index, double h)
    : MlsSurface(cloud, index, MlsKernel{h}) {}

MlsSurface::MlsSurface(const PointCloud& cloud, const SpatialIndex& index, const MlsKernel& kernel)
    : cloud_(cloud), index_(index), kernel_(kernel) {
  if (!(kernel.h > 0.0)) throw std::invalid_argument("MlsSurface: h must be positive");
  if (!(kernel.taper_start_factor > 0.0 && kernel.cutoff_factor > kernel.taper_start_factor))
    throw std::invalid_argument("MlsSurface: the taper must end after it starts");
  if (cloud.normals.size() != cloud.points.size())
    throw std::invalid_argument("MlsSurface: the cloud needs one normal per point");
}

void MlsSurface::neighbours(const Eigen::Vector3d& x, std::vector<std::uint32_t>& out) const {
  index_.radius_search(x, kernel_.cutoff(), out);
}

MlsSample MlsSurface::evaluate(const Eigen::Vector3d& x, MlsOrder order) const {
  thread_local std::vector<std::uint32_t> buffer;
  index_.radius_search(x, kernel_.cutoff(), buffer);
  return evaluate_mls<double>(x, buffer, cloud_.points, cloud_.normals, kernel_, order);
}

}  // namespace mlslice
