#include "io/gcode_fan.hpp"

#include <algorithm>
#include <cmath>

namespace mlslice {

namespace {

int percent(double v) { return std::clamp(static_cast<int>(std::floor(v + 0.5)), 0, 100); }

// The first layer with fan on: a ramp up to full_fan_speed_layer needs a first layer without.
int first_fan_layer(const FanSettings& fan) {
  return fan.disable_fan_first_layers <= 0 && fan.full_fan_speed_layer > 0 ? 1 : fan.disable_fan_first_layers;
}

// The ramp from the first fan layer up to full_fan_speed_layer, on a percentage.
int ramped(const FanSettings& fan, int first, int id, double speed) {
  if (id + 1 >= fan.full_fan_speed_layer) return percent(speed);
  const double factor = static_cast<double>(id + 1 - first) / static_cast<double>(fan.full_fan_speed_layer - first);
  return percent(static_cast<double>(percent(speed)) * factor);
}

}  // namespace

int layer_fan_speed(const FanSettings& fan, const CoolingSettings& cooling, std::size_t layer, double layer_time) {
  if (!fan.enabled) return 0;
  const int first = first_fan_layer(fan);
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
  return ramped(fan, first, id, speed);
}

int bridge_fan_speed(const FanSettings& fan, std::size_t layer, int layer_speed) {
  if (!fan.enabled) return layer_speed;
  const int first = first_fan_layer(fan);
  const int id = static_cast<int>(layer);
  if (id < first) return layer_speed;
  return std::max(layer_speed, ramped(fan, first, id, fan.bridge_fan_speed));
}

}  // namespace mlslice
