#pragma once
// Slowing a short layer down so that it can cool, as PrusaSlicer's cooling does: a layer
// that would print faster than `slowdown_below_layer_time` has its extrusions slowed,
// the fastest first (a common speed cap), never below `min_print_speed`; travels keep
// their speed. Times come from the planner model of io/gcode_time_estimate.hpp.
#include <vector>

#include "io/gcode_time_estimate.hpp"

namespace mlslice {

struct CoolingSettings {
  bool cooling = true;                     // PrusaSlicer's `cooling`
  double slowdown_below_layer_time = 5.0;  // s (PrusaSlicer's default)
  double min_print_speed = 10.0;           // mm/s (PrusaSlicer's default)
};

// Lowers moves[i].feedrate where extrusion[i] so that the layer takes at least the
// slowdown time (or all extrusions run at min_print_speed if even that is too fast).
// Returns the layer's time after it (s).
double slow_down_layer(std::vector<PlannedMove>& moves, const std::vector<bool>& extrusion,
                       const CoolingSettings& cooling, const MachineLimits& limits);

}  // namespace mlslice
