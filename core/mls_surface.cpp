#include "core/mls_surface.hpp"

#include <atomic>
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

namespace {
std::atomic<std::uint64_t> next_surface_id{1};
}  // namespace

MlsSurface::MlsSurface(const PointCloud& cloud, const SpatialIndex& index, const MlsKernel& kernel)
    : cloud_(cloud), index_(index), kernel_(kernel), id_(next_surface_id++) {
  if (!(kernel.h > 0.0)) throw std::invalid_argument("MlsSurface: h must be positive");
  if (!(kernel.taper_start_factor > 0.0 && kernel.cutoff_factor > kernel.taper_start_factor))
    throw std::invalid_argument("MlsSurface: the taper must end after it starts");
  if (cloud.normals.size() != cloud.points.size())
    throw std::invalid_argument("MlsSurface: the cloud needs one normal per point");
}

void MlsSurface::neighbours(const Eigen::Vector3d& x, std::vector<std::uint32_t>& out) const {
  index_.radius_search(x, kernel_.cutoff(), out);
}

const std::vector<std::uint32_t>& MlsSurface::neighbours_near(const Eigen::Vector3d& x) const {
  struct Reused {
    std::uint64_t surface = 0;  // 0: none yet
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    std::vector<std::uint32_t> samples;
  };
  thread_local Reused list;
  const double margin = kReuseMargin * kernel_.h;
  if (!index_.fixed_order()) {
    index_.radius_search(x, kernel_.cutoff(), list.samples);
    list.surface = 0;
    return list.samples;
  }
  if (list.surface != id_ || !((x - list.centre).squaredNorm() <= margin * margin)) {
    index_.radius_search(x, kernel_.cutoff() + margin, list.samples);
    list.surface = id_;
    list.centre = x;
  }
  return list.samples;
}

MlsSample MlsSurface::evaluate(const Eigen::Vector3d& x, MlsOrder order) const {
  return evaluate_mls<double>(x, neighbours_near(x), cloud_.points, cloud_.normals, kernel_, order);
}

}  // namespace mlslice
