#pragma once
// Fixed-radius search on a uniform grid whose cells are about the query radius, with the
// points stored sorted by cell. For the MLS workload (one fixed radius, queries that move
// in small steps) this beats a kd-tree; see docs/performance.md for the measurement.
#include <vector>

#include "core/spatial_index.hpp"

namespace mlslice {

class UniformGridIndex final : public SpatialIndex {
 public:
  // `cell` is the intended query radius; the grid may use larger cells to stay below
  // about 2^24 cells in all.
  UniformGridIndex(const std::vector<Eigen::Vector3d>& points, double cell);

  void radius_search(const Eigen::Vector3d& centre, double radius, std::vector<std::uint32_t>& out) const override;
  // The points come in the order of the cell-sorted array (rows of cells by z then y, each
  // row's cells contiguous), whatever the query.
  bool fixed_order() const override { return true; }

  double cell_size() const { return cell_; }

 private:
  std::size_t cell_of(const Eigen::Vector3d& p) const;

  Eigen::Vector3d origin_;
  double cell_ = 1.0;
  long nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::uint32_t> start_;     // CSR offsets, one per cell plus one
  std::vector<Eigen::Vector3d> sorted_;  // points in cell order
  std::vector<std::uint32_t> original_;  // their indices in the input
};

}  // namespace mlslice
