#pragma once
// Reorders a cloud so that points close in space are close in memory (by cells of a
// uniform grid, in z, y, x order). MLS evaluation reads ~100 neighbours per query;
// with the input in scan or random order those reads miss the cache (docs/performance.md).
#include "core/point_cloud.hpp"

namespace mlslice {

// Stable within a cell; normals (if any) move with their points.
void spatial_sort(PointCloud& cloud, double cell);

}  // namespace mlslice
