#pragma once
// Where each layer must be solid, as PrusaSlicer finds it: within `top` layers of a top
// surface or `bottom` layers of a bottom surface, by differencing a layer's region with
// the intersection of the regions above (below) it.
#include "toolpath/polygon_set.hpp"

namespace mlslice {

struct SolidMask {
  ExPolygons top_surface;  // exposed from above: R_k − R_{k+1} (printed as top solid infill)
  ExPolygons solid;        // every part within the solid layers, the top surface included
};

// regions[k]: layer k's region (bottom first). Past the last (first) layer counts as empty.
std::vector<SolidMask> solid_masks(const std::vector<ExPolygons>& regions, int top, int bottom);

}  // namespace mlslice
