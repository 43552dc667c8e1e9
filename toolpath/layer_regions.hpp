#pragma once
// A slice layer's contours as regions: outer boundaries with their holes.
#include "core/slicer.hpp"
#include "toolpath/polygon_set.hpp"

namespace mlslice {

struct LayerRegions {
  ExPolygons regions;
  int slivers_dropped = 0;  // islands or holes of area below width²
  bool even_odd = false;    // the contours' orientations disagreed with their nesting
};

// Union of the layer's contours: nonzero fill when every contour's orientation agrees with
// its nesting (outer counter-clockwise, holes clockwise), even-odd otherwise. Islands and
// holes of area below `min_width`² are dropped as slivers. `shift` moves every point (bed
// placement).
LayerRegions layer_regions(const Layer& layer, double min_width, const Eigen::Vector2d& shift = {0, 0});

}  // namespace mlslice
