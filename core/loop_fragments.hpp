// Level-set loops of the combinatorial surface that are beads of a longer loop rather than
// contours of their own (docs/slicing.md, step 2). Where the part is thinner than the grid
// resolves (a knife edge's last millimetres, a thin wedge between two faces) the grid cuts
// its outline into short loops alongside the longer one; the MLS surface merges features
// closer than about h, so a separate contour that near is not the MLS surface's either.
//
// Input: the loops of one plane (core/combinatorial_topology.hpp, LevelLoop: points in mm,
// length in mm), the MLS support h (mm) and the grid cell side (mm). Output: the loops
// with the fragments left out, in their order.
#pragma once

#include <vector>

#include "core/combinatorial_topology.hpp"

namespace mlslice {

// A loop shorter than kFragmentLength h with a point within kFragmentReach grid cells of a
// longer loop is a fragment, whether or not that longer loop is one itself: of a chain of
// beads, only those with no longer loop within reach stay. Both values were chosen on the
// real-part corpus, the loops alone against the meshes' counts (docs/slicing.md, step 2):
// beads lie within the grid's zigzag about the zero set (a cell or so) of the loop they
// break from, and are a few h long at most.
constexpr double kFragmentLength = 8.0;
constexpr double kFragmentReach = 1.5;

void drop_fragments(std::vector<LevelLoop>& loops, double h, double cell);

}  // namespace mlslice
