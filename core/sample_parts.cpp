#include "core/sample_parts.hpp"

#include "core/union_find.hpp"

namespace mlslice {

std::size_t count_sample_parts(const MlsSurface& surface, double radius) {
  const PointCloud& cloud = surface.cloud();
  UnionFind parts(cloud.size());
  std::vector<std::uint32_t> nb;
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    surface.neighbours(cloud.points[i], nb);
    for (std::uint32_t j : nb)
      if (j > i && (cloud.points[j] - cloud.points[i]).squaredNorm() <= r2) parts.join(i, j);
  }
  return parts.sets();
}

}  // namespace mlslice
