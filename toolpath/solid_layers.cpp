#include "toolpath/solid_layers.hpp"

#include "toolpath/polygon_ops.hpp"

namespace mlslice {

namespace {

// PrusaSlicer's margin in discover_horizontal_shells, in solid infill widths: a solid part
// narrower than twice this is grown by it ("make sure the new internal solid is wide enough").
constexpr double kNarrowShellWidths = 3.0;
// The opening grows back this much more than it shrank, so that rounding on Clipper's grid
// leaves no sliver along a wide part's edge to be taken for a narrow part (PrusaSlicer's
// ClipperSafetyOffset, for the same reason).
constexpr double kOpeningSafety = 1e-4;  // mm
// PrusaSlicer's opening of the top and bottom surfaces in detect_surfaces_type, in
// extrusion widths (its external perimeter width / 10: "collapse very narrow parts").
// PrusaSlicer 2.5 opens them with opening_ex's default join and limit, jtMiter at
// DefaultMiterLimit 3 (ClipperUtils.hpp), so offset()'s mitred joins match it; its limit 5
// is for the horizontal shells' opening only (kNarrowShellMiterLimit).
constexpr double kSurfaceOpening = 0.1;
// PrusaSlicer's miter limit in discover_horizontal_shells' opening: "a higher miterLimit
// here to handle areas with acute angles", whose corners the default limit would cut off
// and grow again on every further layer.
constexpr double kNarrowShellMiterLimit = 5.0;

}  // namespace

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

ExPolygons exposed_surface(const ExPolygons& region, const ExPolygons& neighbour, double width) {
  return opening(difference(region, neighbour), kSurfaceOpening * width);
}

ExPolygons drop_thin_shells(const ExPolygons& solid, const ExPolygons& own, double width) {
  const ExPolygons shares = difference(solid, own);
  if (shares.empty()) return solid;
  // Opened by one width with the horizontal shells' miter limit, as PrusaSlicer opens them.
  ExPolygons kept = offset_miter(offset_miter(shares, -width, kNarrowShellMiterLimit), width + kOpeningSafety,
                                 kNarrowShellMiterLimit);
  kept = intersection(kept, shares);
  const ExPolygons mine = intersection(solid, own);
  kept.insert(kept.end(), mine.begin(), mine.end());
  return union_regions(kept);
}

ExPolygons widen_narrow_solid(const ExPolygons& solid, const ExPolygons& fill_area, double width) {
  if (solid.empty()) return solid;
  const double margin = kNarrowShellWidths * width;
  const ExPolygons wide = offset_miter(offset_miter(solid, -margin, kNarrowShellMiterLimit), margin + kOpeningSafety,
                                       kNarrowShellMiterLimit);
  const ExPolygons narrow = difference(solid, wide);
  if (narrow.empty()) return solid;
  ExPolygons both = solid;
  const ExPolygons grown = intersection(offset(narrow, margin, JoinType::Miter), fill_area);
  both.insert(both.end(), grown.begin(), grown.end());
  return union_regions(both);
}

}  // namespace mlslice
