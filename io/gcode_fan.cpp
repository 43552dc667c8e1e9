#include "io/gcode_fan.hpp"

#include <algorithm>
#include <cmath>

namespace mlslice {

namespace {

int percent(double v) { return std::clamp(static_cast<int>(std::floor(v + 0.5)), 0, 100); }

}  // namespace

int layer_fan_speed(const FanSettings& fan, const CoolingSettings& cooling, std::size_t layer, double layer_time) {
  if (!fan.enabled) return 0;
  // A ramp up to full_fan_speed_layer needs a first layer without fan.
  const int first =
      fan.disable_fan_first_layers <= 0 && fan.full_fan_speed_layer > 0 ? 1 : fan.disable_fan_first_layers;
  const int id = static_cast<int>(layer);
  if (id < first) return 0;
  double speed = fan.fan_always_on ? fan.min_fan_speed : 0.0;
  const double slow = cooling.slowdown_below_layer_time, below = fan.fan_below_layer_time;
  if (cooling.cooling) {
    if (layer_time < slow) {
      speed = fan.max_fan_speed;  // a very short layer: full throttle
    } else if (layer_time < below) {
      const double t = (layer_time - slow) / (below - slow);
      speed = std::floor(t * fan.min_fan_speed + (1.0 - t) * fan.max_fan_speed + 0.5);
    }
  }
  int out = percent(speed);
  if (id + 1 < fan.full_fan_speed_layer) {
    const double factor = static_cast<double>(id + 1 - first) / static_cast<double>(fan.full_fan_speed_layer - first);
    out = percent(static_cast<double>(out) * factor);
  }
  return out;
}

}  // namespace mlslice
