#pragma once
// Fixed-radius neighbour search, the one query the MLS surface needs. core/ declares
// it; io/ implements it with CGAL's kd-tree (io/cgal_kd_tree_index.hpp) and core/
// offers a cell-sorted uniform grid (uniform_grid_index.hpp) for the same workload.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace mlslice {

class SpatialIndex {
 public:
  virtual ~SpatialIndex() = default;
  // Replaces `out` with the indices of all points p with |p - centre| <= radius, in an
  // order that depends only on the index and the query (so results are reproducible).
  // Must be safe to call from several threads at once.
  virtual void radius_search(const Eigen::Vector3d& centre, double radius, std::vector<std::uint32_t>& out) const = 0;
};

}  // namespace mlslice
