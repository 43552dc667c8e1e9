#pragma once
// The part-cooling fan per layer, by PrusaSlicer's rules (its cooling buffer, 2.5): off for
// the first `disable_fan_first_layers`; then `min_fan_speed` if `fan_always_on`, else off;
// a layer shorter than `fan_below_layer_time` (its time after the cooling slow-down) gets
// more, linearly up to `max_fan_speed` at `slowdown_below_layer_time` and below; from the
// first enabled layer up to `full_fan_speed_layer` the speed ramps up linearly. Bridges
// (bridge infill and overhang perimeters) run the fan at `bridge_fan_speed` (ramped the same way) where that is faster
// than the layer's, whatever `cooling` says. Speeds in percent, times in seconds, layers 0-based as PrusaSlicer counts
// them.
#include <cstddef>

#include "io/gcode_cooling.hpp"

namespace mlslice {

struct FanSettings {
  bool enabled = true;           // false: no fan commands at all (--fan-speed 0)
  bool fan_always_on = true;     // PrusaSlicer's keys; the defaults are --fan-speed 100's:
  double min_fan_speed = 100.0;  //   the fan at 100 % from the second layer on, whatever
  double max_fan_speed = 100.0;  //   the layer's time
  double fan_below_layer_time = 60.0;
  int disable_fan_first_layers = 1;
  int full_fan_speed_layer = 0;
  double bridge_fan_speed = 100.0;  // PrusaSlicer's: while printing bridge infill and overhang perimeters
};

// The fan speed (integer percent, 0-100) of layer `layer` (0-based) that takes
// `layer_time` s after the slow-down; `cooling` gives `cooling` (on/off) and
// `slowdown_below_layer_time`.
int layer_fan_speed(const FanSettings& fan, const CoolingSettings& cooling, std::size_t layer, double layer_time);

// The fan speed (integer percent) while printing the bridges of layer `layer`, whose fan
// runs at `layer_speed` (layer_fan_speed): bridge_fan_speed, ramped, from the first layer
// with fan on, if faster than `layer_speed`; else `layer_speed` (PrusaSlicer never slows
// the fan for a bridge).
int bridge_fan_speed(const FanSettings& fan, std::size_t layer, int layer_speed);

}  // namespace mlslice
