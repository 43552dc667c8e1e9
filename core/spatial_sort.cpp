#include "core/spatial_sort.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace mlslice {

void spatial_sort(PointCloud& cloud, double cell) {
  if (cloud.size() < 2 || !(cell > 0)) return;
  const BoundingBox box = bounding_box(cloud.points);
  const Eigen::Vector3d ext = box.extent();
  // Keep the key in 63 bits: at most 2^21 cells per axis.
  const double c = std::max(cell, ext.maxCoeff() / 2097151.0);
  const std::uint64_t nx = static_cast<std::uint64_t>(ext.x() / c) + 1;
  const std::uint64_t ny = static_cast<std::uint64_t>(ext.y() / c) + 1;
  std::vector<std::uint64_t> key(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d d = (cloud.points[i] - box.min) / c;
    key[i] = (static_cast<std::uint64_t>(d.z()) * ny + static_cast<std::uint64_t>(d.y())) * nx +
             static_cast<std::uint64_t>(d.x());
  }
  std::vector<std::size_t> order(cloud.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  auto permute = [&](std::vector<Eigen::Vector3d>& v) {
    if (v.empty()) return;
    std::vector<Eigen::Vector3d> out(v.size());
    for (std::size_t i = 0; i < order.size(); ++i) out[i] = v[order[i]];
    v.swap(out);
  };
  permute(cloud.points);
  permute(cloud.normals);
}

}  // namespace mlslice
