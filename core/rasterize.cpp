#include "core/rasterize.hpp"

#include <algorithm>
#include <cmath>

namespace mlslice {

std::vector<std::uint8_t> rasterize_even_odd(const std::vector<std::vector<Eigen::Vector2d>>& polygons,
                                             const PixelGrid& g) {
  std::vector<std::uint8_t> image(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 0);
  std::vector<double> xs;
  for (int row = 0; row < g.height; ++row) {
    // Image row 0 is the top: its centre is the highest.
    const double y = g.y0 + (g.height - row - 0.5) * g.pixel;
    xs.clear();
    for (const auto& poly : polygons)
      for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
        const Eigen::Vector2d& a = poly[i];
        const Eigen::Vector2d& b = poly[(i + 1) % n];
        if ((a.y() > y) != (b.y() > y)) xs.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
      }
    std::sort(xs.begin(), xs.end());
    std::uint8_t* line = image.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(g.width);
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Columns whose centre x0 + (c + 1/2) p lies in [xs[k], xs[k+1]).
      const int c0 = std::max(0, static_cast<int>(std::ceil((xs[k] - g.x0) / g.pixel - 0.5)));
      const int c1 = std::min(g.width, static_cast<int>(std::ceil((xs[k + 1] - g.x0) / g.pixel - 0.5)));
      for (int c = c0; c < c1; ++c) line[c] = 255;
    }
  }
  return image;
}

}  // namespace mlslice
