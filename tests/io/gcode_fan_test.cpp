#include "io/gcode_fan.hpp"

#include <catch2/catch.hpp>

using namespace mlslice;

TEST_CASE("the fan by PrusaSlicer's rules: first layers off, always on at min, short layers up to max",
          "[io][gcode][fan]") {
  // PrusaSlicer's PETG profile: min 30 %, max 50 %, more fan below 20 s, none on the first 3.
  FanSettings f;
  f.fan_always_on = true;
  f.min_fan_speed = 30;
  f.max_fan_speed = 50;
  f.fan_below_layer_time = 20;
  f.disable_fan_first_layers = 3;
  CoolingSettings c;  // slow-down below 5 s
  CHECK(layer_fan_speed(f, c, 0, 100) == 0);
  CHECK(layer_fan_speed(f, c, 2, 1) == 0);
  CHECK(layer_fan_speed(f, c, 3, 100) == 30);       // a long layer: min
  CHECK(layer_fan_speed(f, c, 3, 20) == 30);        // at the threshold
  CHECK(layer_fan_speed(f, c, 3, 12.5) == 40);      // half way from 20 s to 5 s: (30 + 50) / 2
  CHECK(layer_fan_speed(f, c, 3, 5.0) == 30 + 20);  // at the slow-down time: max
  CHECK(layer_fan_speed(f, c, 3, 4.0) == 50);
  // Not always on: long layers without fan, short ones as before.
  f.fan_always_on = false;
  CHECK(layer_fan_speed(f, c, 10, 100) == 0);
  CHECK(layer_fan_speed(f, c, 10, 12.5) == 40);
  // Cooling off: no layer-time rule, only always-on's min.
  f.fan_always_on = true;
  c.cooling = false;
  CHECK(layer_fan_speed(f, c, 10, 1) == 30);
  // --fan-speed 0: nothing.
  f.enabled = false;
  CHECK(layer_fan_speed(f, c, 10, 1) == 0);
}

TEST_CASE("the fan ramps up to full_fan_speed_layer from the first layer with fan", "[io][gcode][fan]") {
  FanSettings f;                   // always on at 100 %
  f.disable_fan_first_layers = 0;  // a ramp forces the first layer off
  f.full_fan_speed_layer = 5;
  const CoolingSettings c;
  // Layer k (0-based) from 1 to 3: (k + 1 - 1) / (5 - 1) of 100 %; from layer 4 on, 100 %.
  CHECK(layer_fan_speed(f, c, 0, 100) == 0);
  CHECK(layer_fan_speed(f, c, 1, 100) == 25);
  CHECK(layer_fan_speed(f, c, 2, 100) == 50);
  CHECK(layer_fan_speed(f, c, 3, 100) == 75);
  CHECK(layer_fan_speed(f, c, 4, 100) == 100);
  CHECK(layer_fan_speed(f, c, 9, 100) == 100);
}

TEST_CASE("the bridge fan by PrusaSlicer's rules: from the first fan layer, ramped, only if faster",
          "[io][gcode][fan]") {
  // PrusaSlicer's PETG profile: min 30 %, max 50 %, none on the first 3, bridges at 100 %.
  FanSettings f;
  f.min_fan_speed = 30;
  f.max_fan_speed = 50;
  f.disable_fan_first_layers = 3;
  f.bridge_fan_speed = 100;
  CHECK(bridge_fan_speed(f, 2, 0) == 0);  // the first layers: no fan, not even for bridges
  CHECK(bridge_fan_speed(f, 3, 30) == 100);
  CHECK(bridge_fan_speed(f, 3, 50) == 100);
  // Never slower than the layer's fan: a 40 % bridge fan on a 50 % layer stays at 50.
  f.bridge_fan_speed = 40;
  CHECK(bridge_fan_speed(f, 3, 30) == 40);
  CHECK(bridge_fan_speed(f, 3, 50) == 50);
  // The ramp applies to it as to the layer's: layer 2 of a ramp from 1 to 5 gets 2/4.
  f.bridge_fan_speed = 100;
  f.disable_fan_first_layers = 1;
  f.full_fan_speed_layer = 5;
  CHECK(bridge_fan_speed(f, 2, 15) == 50);
  CHECK(bridge_fan_speed(f, 4, 30) == 100);
  // --fan-speed 0: no fan commands, bridges included.
  f.enabled = false;
  CHECK(bridge_fan_speed(f, 10, 0) == 0);
}
