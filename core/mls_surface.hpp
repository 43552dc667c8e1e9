#pragma once
// The MLS surface of a point cloud: the zero set of g (Eq. 2), prepared with its
// neighbour search. Holds references: the cloud and the index must outlive it.
#include "core/mls_evaluate.hpp"
#include "core/point_cloud.hpp"
#include "core/spatial_index.hpp"

namespace mlslice {

using MlsSample = MlsLocal<double>;

class MlsSurface {
 public:
  // Requires a cloud with unit normals and h > 0.
  MlsSurface(const PointCloud& cloud, const SpatialIndex& index, double h);
  // With a kernel of other taper factors (tests measure the taper's effect with it).
  MlsSurface(const PointCloud& cloud, const SpatialIndex& index, const MlsKernel& kernel);

  // Thread-safe: each thread keeps its own neighbour buffer.
  MlsSample evaluate(const Eigen::Vector3d& x, MlsOrder order) const;

  // The samples within the cutoff radius of x (what evaluate uses).
  void neighbours(const Eigen::Vector3d& x, std::vector<std::uint32_t>& out) const;

  const MlsKernel& kernel() const { return kernel_; }
  double h() const { return kernel_.h; }
  const PointCloud& cloud() const { return cloud_; }
  const SpatialIndex& index() const { return index_; }

 private:
  const PointCloud& cloud_;
  const SpatialIndex& index_;
  MlsKernel kernel_;
};

}  // namespace mlslice
