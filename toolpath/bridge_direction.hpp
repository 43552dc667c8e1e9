#pragma once
// The direction of a bridge's lines, found as PrusaSlicer 2.5's BridgeDetector finds it: of
// a set of candidate directions, the one whose lines, laid across the bridge `spacing`
// apart, have the most length with both ends resting on the layer below.
//
// The anchors are the bridge grown by one spacing, intersected with the layer below; each
// candidate's lines are clipped to the bridge grown by half a spacing (so that an anchored
// line's ends lie inside the anchors, not on their edge) and a piece counts when both its
// ends are inside the anchors. Candidates: every 5° from 0° to 180°, the direction of every
// edge of the bridge and the chord of every stretch of the grown bridge's outline that lies
// on the layer below (which finds the best angle over a C-shaped support), duplicates
// within 1° dropped. The most anchored length wins, except that, walking down the
// candidates by anchored length, one within a spacing (mm of anchored length) of the
// current choice whose longest anchored line is shorter (the shorter span) replaces it: the
// window follows the choice, as in PrusaSlicer's BridgeDetector.
// Lengths in mm, angles in degrees counter-clockwise from +x, in [0, 180).
#include <optional>

#include "toolpath/polygon_set.hpp"

namespace mlslice {

struct BridgeCoverage {
  double anchored = 0.0;  // mm: the summed length of the lines anchored on both ends
  double longest = 0.0;   // mm: the longest of them
};

// The anchored lines of direction `angle_deg` over `bridge` (the area over air), with
// `below` the layer under it (all its islands).
BridgeCoverage bridge_coverage(const ExPolygons& bridge, const ExPolygons& below, double spacing, double angle_deg);

// The best direction; none when no candidate has an anchored line (the bridge rests on
// nothing, or on one side only along every direction).
std::optional<double> detect_bridge_direction(const ExPolygons& bridge, const ExPolygons& below, double spacing);

}  // namespace mlslice
