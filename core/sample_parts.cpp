#include "core/sample_parts.hpp"

#include "core/union_find.hpp"

#include <cmath>

namespace mlslice {

namespace {

UnionFind join_neighbours(const MlsSurface& surface, double radius, std::vector<std::uint32_t>* support = nullptr) {
  const PointCloud& cloud = surface.cloud();
  UnionFind parts(cloud.size());
  std::vector<std::uint32_t> nb;
  const double r2 = radius * radius;
  if (support) support->assign(cloud.size(), 0);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    surface.neighbours(cloud.points[i], nb);
    if (support) (*support)[i] = nb.empty() ? 0 : static_cast<std::uint32_t>(nb.size() - 1);  // less the sample itself
    for (std::uint32_t j : nb)
      if (j > i && (cloud.points[j] - cloud.points[i]).squaredNorm() <= r2) parts.join(i, j);
  }
  return parts;
}

}  // namespace

std::size_t count_sample_parts(const MlsSurface& surface, double radius) {
  return join_neighbours(surface, radius).sets();
}

std::vector<std::uint32_t> label_sample_parts(const MlsSurface& surface, double radius) {
  std::vector<std::uint32_t> unused;
  return label_sample_parts(surface, radius, unused);
}

std::vector<std::uint32_t> label_sample_parts(const MlsSurface& surface, double radius,
                                              std::vector<std::uint32_t>& support) {
  UnionFind parts = join_neighbours(surface, radius, &support);
  const std::size_t n = surface.cloud().size();
  std::vector<std::uint32_t> label(n), of_root(n, UINT32_MAX);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t& l = of_root[parts.find(i)];
    if (l == UINT32_MAX) l = next++;
    label[i] = l;
  }
  return label;
}

int nearest_sample_part(const MlsSurface& surface, const std::vector<std::uint32_t>& labels,
                        const Eigen::Vector3d& x) {
  std::vector<std::uint32_t> nb;
  surface.neighbours(x, nb);
  int best = -1;
  double best_d = INFINITY;
  for (std::uint32_t j : nb)
    if (const double d = (surface.cloud().points[j] - x).squaredNorm(); d < best_d)
      best_d = d, best = static_cast<int>(labels[j]);
  return best;
}

}  // namespace mlslice
