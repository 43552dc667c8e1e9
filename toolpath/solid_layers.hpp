#pragma once
// Where each layer must be solid, as PrusaSlicer finds it: within `top` layers of a top
// surface or `bottom` layers of a bottom surface, by differencing a layer's region with
// the intersection of the regions above (below) it.
#include "toolpath/polygon_set.hpp"

namespace mlslice {

struct SolidMask {
  ExPolygons top_surface;  // exposed from above: R_k − R_{k+1}, mm (printed as top solid infill)
  ExPolygons solid;        // every part within the solid layers, the top surface included, mm
};

// Input: regions[k], layer k's region (mm, bottom first); `top` and `bottom`, the solid
// layer counts (0 or more; 0 leaves that side out, and top 0 leaves every top_surface
// empty). Past the last (first) layer counts as empty. Output: one mask per layer,
// result.size() == regions.size(), result[k] inside regions[k] (empty for an empty layer).
std::vector<SolidMask> solid_masks(const std::vector<ExPolygons>& regions, int top, int bottom);

// A layer's exposed surface as PrusaSlicer's detect_surfaces_type finds it: what of its
// `region` the `neighbour` layer's region (the one above for a top surface, below for a
// bottom one) does not cover, opened by a tenth of the extrusion width `width` (mm) so that
// the slivers the contours' wobble leaves between two layers are not taken for surfaces.
// Used for the bottoms over air (bridges) and the surfaces of the vertical shells.
ExPolygons exposed_surface(const ExPolygons& region, const ExPolygons& neighbour, double width);

// A layer's solid infill (`solid`, within its infill area `fill_area`, both in mm) with every
// part too narrow to fill well widened into the infill area, as PrusaSlicer's horizontal
// shells do: a part narrower than 2 × 3 solid widths (`width`, mm) grows by 3 widths, then is
// clipped to `fill_area`. On a sloped wall the solid layers' band along the wall is a thin
// sliver of the infill area; this makes it a band of about 3 lines. Wide parts are unchanged.
ExPolygons widen_narrow_solid(const ExPolygons& solid, const ExPolygons& fill_area, double width);

// A hollow part's solid infill (0 % infill density) as PrusaSlicer 2.5's
// discover_horizontal_shells keeps it: what a layer takes from a neighbour's top or bottom
// surface is dropped where narrower than 2 extrusion widths (`width`, mm: "probably just
// crossing a sloping wall and it's not wanted in a hollow print"); the layer's own bottom
// surface `own` (mm) is kept whole. `solid` in mm; the result is inside it.
ExPolygons drop_thin_shells(const ExPolygons& solid, const ExPolygons& own, double width);

}  // namespace mlslice
