#pragma once
// Overhang perimeters as PrusaSlicer 2.5 finds them (PerimeterGenerator, `overhangs`): the
// parts of a perimeter loop's centre line outside the layer below's region grown by half
// the nozzle's diameter (where the whole nozzle is not over the lower layer) are over air.
// They are printed in place, in the same loop, with the bridging flow (toolpath/bridges.hpp)
// at the bridge speed and fan. Lengths in mm, bed coordinates.
#include <vector>

#include "toolpath/polygon_set.hpp"

namespace mlslice {

// What supports a layer's perimeters: `below` (the layer below's region) grown by half of
// `nozzle_diameter`.
ExPolygons overhang_support(const ExPolygons& below, double nozzle_diameter);

// One run of a loop: a stretch of its centre line wholly supported or wholly over air.
struct LoopRun {
  Polyline points;  // in the loop's direction; a run's last point is the next run's first
  bool overhang = false;
};

// A closed loop (first vertex not repeated) cut where it crosses the boundary of `support`,
// in the loop's order and direction from its first vertex back to it. One run (the whole
// loop, not closed again) where it never crosses; consecutive runs alternate between
// supported and overhang except at the loop's start (its first and last runs may agree).
std::vector<LoopRun> split_overhangs(const Polygon& loop, const ExPolygons& support);

}  // namespace mlslice
