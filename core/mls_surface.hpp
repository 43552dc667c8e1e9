#pragma once
// The MLS surface of a point cloud: the zero set of g (Eq. 2), prepared with its
// neighbour search. Holds references: the cloud and the index must outlive it.
#include <cstdint>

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

  // Samples that include every one within the cutoff of x, in the index's order: with an
  // index of fixed order (SpatialIndex::fixed_order), the list of a search kReuseMargin h
  // wider made at a point within kReuseMargin h of x, reused (the samples beyond the
  // cutoff weigh nothing, so evaluate_mls gives the same sums, bit for bit); otherwise a
  // search at x. Valid until this thread's next call.
  const std::vector<std::uint32_t>& neighbours_near(const Eigen::Vector3d& x) const;

  const MlsKernel& kernel() const { return kernel_; }
  double h() const { return kernel_.h; }
  const PointCloud& cloud() const { return cloud_; }
  const SpatialIndex& index() const { return index_; }

 private:
  const PointCloud& cloud_;
  const SpatialIndex& index_;
  MlsKernel kernel_;
  std::uint64_t id_;  // tells this surface's reused neighbour lists from another's
};

// How far from the point of its search a neighbour list is reused, in h: the marching's
// Newton steps and next vertices mostly lie within it, and a search this much wider lists
// about (3.5 / 3)² = 1.36 times the samples on a surface.
constexpr double kReuseMargin = 0.5;

}  // namespace mlslice
