#include "toolpath/path_order.hpp"

#include <algorithm>
#include <limits>

namespace mlslice {

Eigen::Vector2d path_end(const ExtrusionPath& p) { return p.closed ? p.points.front() : p.points.back(); }

void order_nearest_next(std::vector<ExtrusionPath>& paths, Eigen::Vector2d& position, bool rotate_loops) {
  std::vector<ExtrusionPath> out;
  out.reserve(paths.size());
  std::vector<bool> used(paths.size(), false);
  for (std::size_t n = 0; n < paths.size(); ++n) {
    std::size_t best = 0, best_vertex = 0;
    bool reverse = false;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (used[i] || paths[i].points.empty()) continue;
      const auto& pts = paths[i].points;
      if (paths[i].closed) {
        for (std::size_t v = 0; v < (rotate_loops ? pts.size() : 1); ++v) {
          const double d = (pts[v] - position).squaredNorm();
          if (d < best_d) best_d = d, best = i, best_vertex = v, reverse = false;
        }
      } else {
        const double d0 = (pts.front() - position).squaredNorm(), d1 = (pts.back() - position).squaredNorm();
        if (d0 < best_d) best_d = d0, best = i, best_vertex = 0, reverse = false;
        if (d1 < best_d) best_d = d1, best = i, best_vertex = 0, reverse = true;
      }
    }
    if (!(best_d < std::numeric_limits<double>::infinity())) break;
    used[best] = true;
    ExtrusionPath p = std::move(paths[best]);
    if (p.closed)
      std::rotate(p.points.begin(), p.points.begin() + static_cast<std::ptrdiff_t>(best_vertex), p.points.end());
    else if (reverse)
      std::reverse(p.points.begin(), p.points.end());
    position = path_end(p);
    out.push_back(std::move(p));
  }
  paths = std::move(out);
}

}  // namespace mlslice
