#pragma once
// SpatialIndex implemented with CGAL's kd-tree and Fuzzy_sphere range query.
#include <memory>
#include <vector>

#include "core/spatial_index.hpp"

namespace mlslice {

class CgalKdTreeIndex final : public SpatialIndex {
 public:
  explicit CgalKdTreeIndex(const std::vector<Eigen::Vector3d>& points);
  ~CgalKdTreeIndex() override;
  CgalKdTreeIndex(const CgalKdTreeIndex&) = delete;
  CgalKdTreeIndex& operator=(const CgalKdTreeIndex&) = delete;

  void radius_search(const Eigen::Vector3d& centre, double radius, std::vector<std::uint32_t>& out) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mlslice
