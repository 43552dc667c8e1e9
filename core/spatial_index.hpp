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
  // True if radius_search lists the points in one order the index fixes, whatever the
  // query: then a wider search, with the points beyond `radius` of another centre left
  // out, lists exactly what a search at that centre would, in the same order (MlsSurface
  // reuses one neighbour list for nearby queries on that ground).
  virtual bool fixed_order() const { return false; }
};

// Whether some point of `index` lies within `radius` of `centre` (thread-safe).
inline bool has_point_within(const SpatialIndex& index, const Eigen::Vector3d& centre, double radius) {
  thread_local std::vector<std::uint32_t> hits;
  index.radius_search(centre, radius, hits);
  return !hits.empty();
}

}  // namespace mlslice
