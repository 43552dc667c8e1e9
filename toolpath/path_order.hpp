#pragma once
// Nearest-next ordering: from the current position, always the path whose start (or, for
// an open path, either end; for a loop, any vertex) is closest.
#include "core/print_path.hpp"

namespace mlslice {

// Reorders `paths` in place, reversing open paths and rotating loops so that each starts
// where the previous one ended nearest; `position` is updated to the last path's end.
// rotate_loops = false: loops keep their start (a seam chosen already) and are picked by it.
void order_nearest_next(std::vector<ExtrusionPath>& paths, Eigen::Vector2d& position, bool rotate_loops = true);

// The point where a path ends (a loop ends where it starts).
Eigen::Vector2d path_end(const ExtrusionPath& p);

}  // namespace mlslice
