#include "core/polygon_crossing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace mlslice {

namespace {

double orient(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
  return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
}

bool on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
  return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
         r.y() <= std::max(p.y(), q.y());
}

bool segments_meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) || (o3 == 0 && on_segment(c, d, a)) ||
         (o4 == 0 && on_segment(c, d, b));
}

struct Edge {
  std::uint32_t polygon, index;
};

}  // namespace

bool polygons_cross(const std::vector<std::vector<Eigen::Vector2d>>& polygons) {
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  double length = 0.0;
  std::size_t edges = 0;
  for (const auto& p : polygons)
    for (std::size_t i = 0; i < p.size(); ++i) {
      lo = lo.cwiseMin(p[i]);
      hi = hi.cwiseMax(p[i]);
      length += (p[(i + 1) % p.size()] - p[i]).norm();
      ++edges;
    }
  if (edges < 2) return false;
  // Cells about twice the mean edge length, at most 2048 a side.
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  const double cell = std::max(2.0 * length / static_cast<double>(edges), extent / 2048.0) + 1e-300;
  std::unordered_map<std::uint64_t, std::vector<Edge>> grid;
  auto key = [](std::int64_t i, std::int64_t j) {
    return (static_cast<std::uint64_t>(i) << 32) ^ static_cast<std::uint64_t>(j & 0xffffffff);
  };
  for (std::uint32_t k = 0; k < polygons.size(); ++k) {
    const auto& p = polygons[k];
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector2d a = p[i], b = p[(i + 1) % p.size()];
      const auto i0 = static_cast<std::int64_t>(std::floor((std::min(a.x(), b.x()) - lo.x()) / cell));
      const auto i1 = static_cast<std::int64_t>(std::floor((std::max(a.x(), b.x()) - lo.x()) / cell));
      const auto j0 = static_cast<std::int64_t>(std::floor((std::min(a.y(), b.y()) - lo.y()) / cell));
      const auto j1 = static_cast<std::int64_t>(std::floor((std::max(a.y(), b.y()) - lo.y()) / cell));
      for (std::int64_t x = i0; x <= i1; ++x)
        for (std::int64_t y = j0; y <= j1; ++y) grid[key(x, y)].push_back({k, i});
    }
  }
  for (const auto& [cellkey, list] : grid)
    for (std::size_t s = 0; s < list.size(); ++s)
      for (std::size_t t = s + 1; t < list.size(); ++t) {
        const Edge e = list[s], f = list[t];
        const auto& p = polygons[e.polygon];
        const auto& q = polygons[f.polygon];
        if (e.polygon == f.polygon) {
          const std::size_t n = p.size();
          const std::size_t gap = (e.index > f.index ? e.index - f.index : f.index - e.index);
          if (gap <= 1 || gap == n - 1) continue;  // adjacent edges share a vertex
        }
        if (segments_meet(p[e.index], p[(e.index + 1) % p.size()], q[f.index], q[(f.index + 1) % q.size()]))
          return true;
      }
  return false;
}

}  // namespace mlslice
