#include "toolpath/solid_layers.hpp"

#include "toolpath/polygon_ops.hpp"

namespace mlslice {

std::vector<SolidMask> solid_masks(const std::vector<ExPolygons>& regions, int top, int bottom) {
  const int n = static_cast<int>(regions.size());
  std::vector<SolidMask> out(regions.size());
  for (int k = 0; k < n; ++k) {
    const ExPolygons& r = regions[static_cast<std::size_t>(k)];
    if (r.empty()) continue;
    // Covered from above by every one of the next `top` layers.
    ExPolygons above = r;
    for (int j = k + 1; j <= k + top && !above.empty(); ++j)
      above = j < n ? intersection(above, regions[static_cast<std::size_t>(j)]) : ExPolygons{};
    ExPolygons below = r;
    for (int j = k - 1; j >= k - bottom && !below.empty(); --j)
      below = j >= 0 ? intersection(below, regions[static_cast<std::size_t>(j)]) : ExPolygons{};
    ExPolygons solid = top > 0 ? difference(r, above) : ExPolygons{};
    if (bottom > 0)
      solid = union_regions([&] {
        ExPolygons both = solid;
        const ExPolygons b = difference(r, below);
        both.insert(both.end(), b.begin(), b.end());
        return both;
      }());
    out[static_cast<std::size_t>(k)].solid = std::move(solid);
    out[static_cast<std::size_t>(k)].top_surface =
        top > 0 ? (k + 1 < n ? difference(r, regions[static_cast<std::size_t>(k + 1)]) : r) : ExPolygons{};
  }
  return out;
}

}  // namespace mlslice
