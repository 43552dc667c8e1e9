#include "apps/fdm_options.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "io/number_text.hpp"

namespace mlslice {

namespace po = boost::program_options;

namespace {

// PrusaSlicer's machine-limit keys (without "machine_"), in the order of MachineLimits.
constexpr const char* kMachineLimitKeys[] = {
    "max-acceleration-extruding", "max-acceleration-retracting", "max-acceleration-travel", "max-acceleration-x",
    "max-acceleration-y",         "max-acceleration-z",          "max-acceleration-e",      "max-feedrate-x",
    "max-feedrate-y",             "max-feedrate-z",              "max-feedrate-e",          "max-jerk-x",
    "max-jerk-y",                 "max-jerk-z",                  "max-jerk-e",              "min-extruding-rate",
    "min-travel-rate"};

}  // namespace

po::options_description fdm_options_description(FdmOptions& o) {
  po::options_description d("FDM options (G-code output; PrusaSlicer's names)");
  FdmToolpathSettings& t = o.toolpath;
  GcodeSettings& g = o.gcode;
  d.add_options()("first-layer-height", po::value(&o.first_layer_height)->default_value(0.2), "mm")(
      "perimeters", po::value(&t.perimeters)->default_value(2), "perimeter loops")(
      "extrusion-width", po::value(&t.extrusion_width)->default_value(0.45), "mm")(
      "nozzle-diameter", po::value(&g.nozzle_diameter)->default_value(0.4), "mm")(
      "filament-diameter", po::value(&g.filament_diameter)->default_value(1.75), "mm")(
      "extrusion-multiplier", po::value(&g.extrusion_multiplier)->default_value(1.0), "flow factor")(
      "fill-density", po::value(&o.fill_density)->default_value("20%"), "sparse infill: 20% or 0.2")(
      "fill-pattern", po::value(&o.fill_pattern)->default_value("rectilinear"),
      "rectilinear, grid, concentric, gyroid or cubic")(
      "fill-angle", po::value(&t.fill_angle)->default_value(45.0),
      "degrees (rectilinear turns 90° each layer; gyroid turns by this - 45°)")(
      "top-solid-layers", po::value(&t.top_solid_layers)->default_value(3), "solid layers under a top surface")(
      "bottom-solid-layers", po::value(&t.bottom_solid_layers)->default_value(3), "solid layers over a bottom")(
      "ensure-vertical-shell-thickness",
      po::value(&t.ensure_vertical_shell_thickness)->default_value(false)->implicit_value(true),
      "solid infill where a sloped wall leaves the shell thinner than the solid layers (PrusaSlicer 2.5's "
      "default: 0)")("external-perimeters-first", po::bool_switch(&t.external_perimeters_first),
                     "print the outer loop first")(
      "seam-position", po::value(&o.seam_position)->default_value("aligned"),
      "where loops start: aligned (concave corners, else the rear), nearest, rear or random")(
      "infill-overlap", po::value(&t.infill_overlap)->default_value(0.25), "of the width, into the perimeters")(
      "skirts", po::value(&t.skirts)->default_value(1), "skirt loops around the first layer")(
      "skirt-distance", po::value(&t.skirt_distance)->default_value(6.0), "mm from the part")(
      "temperature", po::value(&g.temperature)->default_value(210.0), "hotend, °C")(
      "bed-temperature", po::value(&g.bed_temperature)->default_value(60.0), "°C")(
      "fan-speed", po::value(&o.fan_speed)->default_value(100.0),
      "percent, from layer 2 on (0: no fan commands); the default of --min-fan-speed and --max-fan-speed")(
      "fan-always-on", po::value(&g.fan.fan_always_on)->default_value(true)->implicit_value(true),
      "the fan at --min-fan-speed on every layer after the first ones (PrusaSlicer's; 0: only short layers)")(
      "min-fan-speed", po::value(&o.min_fan_speed), "percent: the fan on layers longer than --fan-below-layer-time")(
      "max-fan-speed", po::value(&o.max_fan_speed),
      "percent: the fan on layers shorter than --slowdown-below-layer-time")(
      "fan-below-layer-time", po::value(&g.fan.fan_below_layer_time)->default_value(60.0),
      "s: shorter layers get more fan, up to --max-fan-speed")(
      "disable-fan-first-layers", po::value(&g.fan.disable_fan_first_layers)->default_value(1), "layers without fan")(
      "full-fan-speed-layer", po::value(&g.fan.full_fan_speed_layer)->default_value(0),
      "the fan ramps up to full speed by this layer (0: no ramp)")(
      "retract-length", po::value(&g.retract_length)->default_value(0.8), "mm")(
      "retract-speed", po::value(&g.retract_speed)->default_value(35.0), "mm/s")(
      "retract-lift", po::value(&g.retract_lift)->default_value(0.0), "mm, z hop on retracted travels")(
      "retract-before-travel", po::value(&g.retract_before_travel)->default_value(2.0), "mm, shorter travels keep")(
      "travel-speed", po::value(&g.travel_speed)->default_value(130.0), "mm/s")(
      "perimeter-speed", po::value(&g.perimeter_speed)->default_value(45.0), "mm/s")(
      "external-perimeter-speed", po::value(&o.external_perimeter_speed)->default_value("25"),
      "mm/s, or a percentage of --perimeter-speed (50%)")("infill-speed",
                                                          po::value(&g.infill_speed)->default_value(80.0), "mm/s")(
      "solid-infill-speed", po::value(&o.solid_infill_speed)->default_value("20"),
      "mm/s, or a percentage of --infill-speed")("top-solid-infill-speed",
                                                 po::value(&o.top_solid_infill_speed)->default_value("15"),
                                                 "mm/s, or a percentage of --solid-infill-speed")(
      "first-layer-speed", po::value(&o.first_layer_speed)->default_value("30"),
      "mm/s for every first-layer extrusion, or a percentage of each feature's speed")(
      "bridge-speed", po::value(&g.bridge_speed)->default_value(60.0), "mm/s, bridge infill (never slowed by cooling)")(
      "bridge-flow-ratio", po::value(&t.bridges.flow_ratio)->default_value(1.0),
      "flow factor of bridges (more than 0, at most 2)")(
      "bridge-fan-speed", po::value(&g.fan.bridge_fan_speed)->default_value(100.0),
      "percent: the fan while printing bridges, where faster than the layer's")(
      "bridge-angle", po::value(&t.bridges.angle_deg)->default_value(0.0),
      "degrees: the direction of every bridge's lines (0: the best anchored, found per bridge; 180 for 0°)")(
      "thick-bridges", po::value(&t.bridges.thick)->default_value(true)->implicit_value(true),
      "bridges as round threads of the nozzle's diameter (PrusaSlicer's; 0: flat beads of the extrusion width)")(
      "overhangs", po::value(&t.overhangs)->default_value(true)->implicit_value(true),
      "perimeters over air (the nozzle not wholly over the layer below) at the bridge flow, speed and fan "
      "(PrusaSlicer's; 0: plain perimeters)")(
      "default-acceleration", po::value(&g.default_acceleration)->default_value(0.0),
      "mm/s²: M204 after each feature's own and for travels (0: no M204 at all)")(
      "perimeter-acceleration", po::value(&g.perimeter_acceleration)->default_value(0.0),
      "mm/s², perimeters (0: the default)")("infill-acceleration",
                                            po::value(&g.infill_acceleration)->default_value(0.0),
                                            "mm/s², infill of every kind (0: the default)")(
      "bridge-acceleration", po::value(&g.bridge_acceleration)->default_value(0.0), "mm/s², bridges (0: the default)")(
      "first-layer-acceleration", po::value(&g.first_layer_acceleration)->default_value(0.0),
      "mm/s², everything on the first layer (0: by feature)")(
      "gcode-flavor", po::value(&o.gcode_flavor)->default_value("marlin"), "marlin, marlin2, reprap or klipper")(
      "use-relative-e-distances", po::bool_switch(&g.relative_e), "M83 relative E")(
      "start-gcode", po::value(&o.start_gcode_file), "start template file ({temperature} ...)")(
      "end-gcode", po::value(&o.end_gcode_file), "end template file")(
      "bed-shape", po::value(&o.bed_shape)->default_value("0x0,200x0,200x200,0x200"), "bed corners, mm")(
      "center", po::value(&o.center), "X,Y of the part on the bed (default: the bed's centre)")(
      "preview-layers", po::value(&o.preview_layers), "layers (1-based: 1,5,10 or all) for the .svg preview")(
      "thumbnails", po::value(&o.thumbnails), "PNG previews in the G-code header, WxH,WxH (e.g. 16x16,220x124)")(
      "gcode-label-objects", po::bool_switch(&g.label_objects),
      "label each separate part as an object (M486 / Klipper EXCLUDE_OBJECT) so a host can cancel it")(
      "cooling", po::value(&g.cooling.cooling)->default_value(true)->implicit_value(true),
      "slow down layers shorter than the time below (--cooling=0: off)")(
      "slowdown-below-layer-time", po::value(&g.cooling.slowdown_below_layer_time)->default_value(5.0),
      "s: a faster layer is slowed down")("min-print-speed", po::value(&g.cooling.min_print_speed)->default_value(10.0),
                                          "mm/s: the slowest it gets");
  // Machine limits: PrusaSlicer's keys, "normal,silent" values (the normal one is used).
  o.machine_limits.clear();
  for (const char* key : kMachineLimitKeys) o.machine_limits.emplace_back(key, std::nan(""));
  for (auto& [key, value] : o.machine_limits)
    d.add_options()(("machine-" + key).c_str(), po::value(&value),
                    "machine limit (mm/s, mm/s²; PrusaSlicer's default if not given)");
  return d;
}

namespace {

double parse_number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw InputError("--" + option + ": expected a number, got '" + text + "'");
  return v;
}

// A speed in mm/s, or PrusaSlicer's "NN%" of `base` (mm/s). Throws InputError naming the
// option and the value.
double speed_or_percent(const std::string& option, const std::string& value, double base) {
  std::string v = value;
  const bool percent = !v.empty() && v.back() == '%';
  if (percent) v.pop_back();
  const double x = parse_number(option, v);
  if (!(x > 0))
    throw InputError("--" + option + ": '" + value + "', expected a positive speed in mm/s or a percentage");
  return percent ? x / 100.0 * base : x;
}

// The speeds PrusaSlicer lets be percentages of others, resolved in its order (the top
// solid infill's base is the solid infill's resolved speed).
void resolve_speeds(FdmOptions& o) {
  GcodeSettings& g = o.gcode;
  g.external_perimeter_speed =
      speed_or_percent("external-perimeter-speed", o.external_perimeter_speed, g.perimeter_speed);
  g.solid_infill_speed = speed_or_percent("solid-infill-speed", o.solid_infill_speed, g.infill_speed);
  g.top_solid_infill_speed = speed_or_percent("top-solid-infill-speed", o.top_solid_infill_speed, g.solid_infill_speed);
  const bool percent = !o.first_layer_speed.empty() && o.first_layer_speed.back() == '%';
  g.first_layer_speed_fraction = percent ? speed_or_percent("first-layer-speed", o.first_layer_speed, 1.0) : 0.0;
  g.first_layer_speed = percent ? g.first_layer_speed : speed_or_percent("first-layer-speed", o.first_layer_speed, 1.0);
}

// The bridges' settings (PrusaSlicer's ranges): a positive speed, a flow ratio in (0, 2], an
// angle of 0 (automatic) or more degrees; their threads follow the nozzle.
void resolve_bridges(FdmOptions& o) {
  BridgeSettings& b = o.toolpath.bridges;
  if (!(o.gcode.bridge_speed > 0))
    throw InputError("--bridge-speed: expected a positive speed in mm/s, got " + shortest(o.gcode.bridge_speed));
  if (!(b.flow_ratio > 0 && b.flow_ratio <= 2))
    throw InputError("--bridge-flow-ratio: expected more than 0 and at most 2, got " + shortest(b.flow_ratio));
  if (!(b.angle_deg >= 0 && std::isfinite(b.angle_deg)))
    throw InputError("--bridge-angle: expected 0 (automatic) or a direction of more than 0 degrees, got " +
                     shortest(b.angle_deg));
  b.nozzle_diameter = o.gcode.nozzle_diameter;
}

// PrusaSlicer's per-feature accelerations: 0 (not set) or more mm/s² each.
void check_accelerations(const GcodeSettings& g) {
  const std::pair<const char*, double> given[] = {{"default-acceleration", g.default_acceleration},
                                                  {"perimeter-acceleration", g.perimeter_acceleration},
                                                  {"infill-acceleration", g.infill_acceleration},
                                                  {"bridge-acceleration", g.bridge_acceleration},
                                                  {"first-layer-acceleration", g.first_layer_acceleration}};
  for (const auto& [name, value] : given)
    if (!(value >= 0 && std::isfinite(value)))
      throw InputError(std::string("--") + name + ": expected 0 (unchanged) or more mm/s², got " + shortest(value));
}

// The fan's settings: --min-fan-speed and --max-fan-speed default to --fan-speed, which
// at 0 turns the fan commands off; each percentage 0-100, the layer counts 0 or more.
void resolve_fan(FdmOptions& o) {
  FanSettings& f = o.gcode.fan;
  auto percent = [](const char* name, double v) {
    if (!(v >= 0 && v <= 100))
      throw InputError(std::string("--") + name + ": " + std::to_string(v) + ", expected 0 to 100 (percent)");
    return v;
  };
  percent("fan-speed", o.fan_speed);
  percent("bridge-fan-speed", f.bridge_fan_speed);
  f.enabled = o.fan_speed > 0;
  f.min_fan_speed = percent("min-fan-speed", std::isnan(o.min_fan_speed) ? o.fan_speed : o.min_fan_speed);
  f.max_fan_speed = percent("max-fan-speed", std::isnan(o.max_fan_speed) ? o.fan_speed : o.max_fan_speed);
  if (f.disable_fan_first_layers < 0 || f.full_fan_speed_layer < 0)
    throw InputError("--disable-fan-first-layers, --full-fan-speed-layer: expected 0 or more layers");
  if (!(f.fan_below_layer_time >= 0)) throw InputError("--fan-below-layer-time: expected 0 or more s");
}

std::string read_file(const std::string& option, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the --" + option + " file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void require_positive(const char* name, double v) {
  if (!(v > 0)) throw InputError(std::string("--") + name + ": expected a positive number, got " + std::to_string(v));
}

// "16x16,220x124" (PrusaSlicer's `thumbnails`; sizes 1 to 1024 pixels a side).
std::vector<std::pair<int, int>> parse_thumbnail_sizes(const std::string& text) {
  std::vector<std::pair<int, int>> sizes;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    item.erase(std::remove(item.begin(), item.end(), ' '), item.end());
    const auto x = item.find('x');
    const double w = x == std::string::npos ? 0 : parse_number("thumbnails", item.substr(0, x));
    const double h = x == std::string::npos ? 0 : parse_number("thumbnails", item.substr(x + 1));
    if (!(w >= 1 && w <= 1024 && h >= 1 && h <= 1024 && w == std::floor(w) && h == std::floor(h)))
      throw InputError("--thumbnails: '" + item + "', expected WxH with 1 to 1024 pixels a side (e.g. 220x124)");
    sizes.emplace_back(static_cast<int>(w), static_cast<int>(h));
  }
  return sizes;
}

// The normal-mode value of each machine limit given; the others keep PrusaSlicer's default.
void finish_machine_limits(FdmOptions& o) {
  MachineLimits& m = o.gcode.limits;
  double* fields[] = {&m.max_acceleration_extruding, &m.max_acceleration_retracting, &m.max_acceleration_travel,
                      &m.max_acceleration_x,         &m.max_acceleration_y,          &m.max_acceleration_z,
                      &m.max_acceleration_e,         &m.max_feedrate_x,              &m.max_feedrate_y,
                      &m.max_feedrate_z,             &m.max_feedrate_e,              &m.max_jerk_x,
                      &m.max_jerk_y,                 &m.max_jerk_z,                  &m.max_jerk_e,
                      &m.min_extruding_rate,         &m.min_travel_rate};
  static_assert(sizeof fields / sizeof fields[0] == sizeof kMachineLimitKeys / sizeof kMachineLimitKeys[0]);
  for (std::size_t i = 0; i < o.machine_limits.size(); ++i) {
    const auto& [key, value] = o.machine_limits[i];
    if (std::isnan(value)) continue;
    if (!(value >= 0 && std::isfinite(value)))
      throw InputError("--machine-" + key + ": expected 0 or more, got " + shortest(value));
    *fields[i] = value;
  }
  // Marlin (legacy) has no travel acceleration of its own: PrusaSlicer times travels with
  // the extruding one.
  if (o.gcode_flavor == "marlin") m.max_acceleration_travel = m.max_acceleration_extruding;  // not marlin2
}

}  // namespace

void finish_fdm_options(FdmOptions& o, double layer_height) {
  FdmToolpathSettings& t = o.toolpath;
  GcodeSettings& g = o.gcode;
  std::string d = o.fill_density;
  const bool percent = !d.empty() && d.back() == '%';
  if (percent) d.pop_back();
  t.fill_density = parse_number("fill-density", d) / (percent ? 100.0 : 1.0);
  if (!(t.fill_density >= 0 && t.fill_density <= 1))
    throw InputError("--fill-density: expected 0-100% or 0-1, got '" + o.fill_density + "'");
  try {
    t.fill_pattern = parse_fill_pattern(o.fill_pattern);
    t.seam_position = parse_seam_position(o.seam_position);
    g.flavor = parse_gcode_flavor(o.gcode_flavor);
  } catch (const std::invalid_argument& e) {
    // The value may be a loaded profile's (PrusaSlicer's gyroid, cubic ...): the command
    // line wins over it.
    throw InputError(std::string(e.what()) + " (an option on the command line overrides a profile's)");
  }
  require_positive("first-layer-height", o.first_layer_height);
  require_positive("extrusion-width", t.extrusion_width);
  require_positive("nozzle-diameter", g.nozzle_diameter);
  require_positive("filament-diameter", g.filament_diameter);
  require_positive("extrusion-multiplier", g.extrusion_multiplier);
  resolve_speeds(o);
  resolve_bridges(o);
  check_accelerations(g);
  for (double s : {g.travel_speed, g.perimeter_speed, g.external_perimeter_speed, g.infill_speed, g.solid_infill_speed,
                   g.top_solid_infill_speed, g.first_layer_speed, g.retract_speed})
    if (!(s > 0)) throw InputError("speeds must be positive (mm/s), got " + std::to_string(s));
  if (t.perimeters < 0 || t.top_solid_layers < 0 || t.bottom_solid_layers < 0 || t.skirts < 0)
    throw InputError("--perimeters, --top-solid-layers, --bottom-solid-layers, --skirts: expected 0 or more");
  if (o.first_layer_height > g.nozzle_diameter || layer_height > g.nozzle_diameter)
    throw InputError("--layer-height / --first-layer-height: at most the nozzle diameter (" +
                     std::to_string(g.nozzle_diameter) + " mm)");
  g.first_layer_height = o.first_layer_height;
  g.layer_height = layer_height;
  // Bed: "0x0,200x0,200x200,0x200" (PrusaSlicer) or "200x200".
  std::vector<std::pair<double, double>> corners;
  std::stringstream ss(o.bed_shape);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto x = item.find('x');
    if (x == std::string::npos) throw InputError("--bed-shape: expected points like 200x200, got '" + item + "'");
    corners.emplace_back(parse_number("bed-shape", item.substr(0, x)), parse_number("bed-shape", item.substr(x + 1)));
  }
  if (corners.size() == 1) corners.insert(corners.begin(), {0.0, 0.0});
  if (corners.size() < 2) throw InputError("--bed-shape: expected at least one point, got '" + o.bed_shape + "'");
  o.bed_min_x = o.bed_max_x = corners[0].first;
  o.bed_min_y = o.bed_max_y = corners[0].second;
  for (const auto& [x, y] : corners) {
    o.bed_min_x = std::min(o.bed_min_x, x), o.bed_max_x = std::max(o.bed_max_x, x);
    o.bed_min_y = std::min(o.bed_min_y, y), o.bed_max_y = std::max(o.bed_max_y, y);
  }
  if (!(o.bed_max_x > o.bed_min_x && o.bed_max_y > o.bed_min_y))
    throw InputError("--bed-shape: the bed has no area ('" + o.bed_shape + "')");
  g.bed_x = o.bed_max_x;
  g.bed_y = o.bed_max_y;
  o.center_x = 0.5 * (o.bed_min_x + o.bed_max_x);
  o.center_y = 0.5 * (o.bed_min_y + o.bed_max_y);
  if (!o.center.empty()) {
    const auto c = o.center.find(',');
    if (c == std::string::npos) throw InputError("--center: expected X,Y, got '" + o.center + "'");
    o.center_x = parse_number("center", o.center.substr(0, c));
    o.center_y = parse_number("center", o.center.substr(c + 1));
  }
  finish_machine_limits(o);
  o.thumbnail_sizes = parse_thumbnail_sizes(o.thumbnails);
  resolve_fan(o);
  if (g.cooling.slowdown_below_layer_time < 0 || !(g.cooling.min_print_speed > 0))
    throw InputError("--slowdown-below-layer-time: expected 0 or more s, --min-print-speed: a positive mm/s");
  if (!o.start_gcode_file.empty()) g.start_gcode = read_file("start-gcode", o.start_gcode_file);
  if (!o.end_gcode_file.empty()) g.end_gcode = read_file("end-gcode", o.end_gcode_file);
}

std::vector<std::size_t> parse_preview_layers(const std::string& text, std::size_t layer_count) {
  std::vector<std::size_t> out;
  if (text == "all") {
    for (std::size_t k = 1; k <= layer_count; ++k) out.push_back(k);
    return out;
  }
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const double v = parse_number("preview-layers", item);
    if (!(v >= 1 && v <= static_cast<double>(layer_count) && v == std::floor(v)))
      throw InputError("--preview-layers: layer " + item + " is not between 1 and " + std::to_string(layer_count));
    out.push_back(static_cast<std::size_t>(v));
  }
  return out;
}

}  // namespace mlslice
