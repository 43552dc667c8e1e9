#pragma once
// G-code for FDM printers (Marlin, RepRap, Klipper) from planned toolpaths, with
// PrusaSlicer's comments (;LAYER_CHANGE, ;Z:, ;HEIGHT:, ;TYPE:, ;WIDTH:) and footer
// (filament used, estimated printing time) so that viewers and print-farm tools read it.
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/print_path.hpp"
#include "io/gcode_cooling.hpp"
#include "io/gcode_fan.hpp"
#include "io/gcode_time_estimate.hpp"
#include "io/render_thumbnail.hpp"

namespace mlslice {

// Marlin: PrusaSlicer's "marlin" (legacy: M204 S sets the print and travel acceleration);
// Marlin2: its "marlin2" (M204 P for the print one, as for RepRap).
enum class GcodeFlavor { Marlin, Marlin2, RepRap, Klipper };
GcodeFlavor parse_gcode_flavor(const std::string& name);  // throws std::invalid_argument
const char* to_string(GcodeFlavor f);

// PrusaSlicer 2.5's built-in machine limits, normal mode (feed rates x, y 500, z 12,
// e 120 mm/s; accelerations x, y 9000, z 500, e 10000, extruding, retracting and travel
// 1500 mm/s²; jerk x, y 10, z 0.2, e 2.5 mm/s).
MachineLimits prusaslicer_default_limits();

struct GcodeSettings {
  GcodeFlavor flavor = GcodeFlavor::Marlin;
  bool relative_e = false;  // M83; else M82 with G92 E0 at every layer
  double filament_diameter = 1.75;
  double extrusion_multiplier = 1.0;
  double temperature = 210.0, bed_temperature = 60.0;  // °C
  double retract_length = 0.8;                         // mm of filament
  double retract_speed = 35.0;                         // mm/s
  double retract_lift = 0.0;                           // mm (z hop on retracted travels)
  double retract_before_travel = 2.0;                  // mm: shorter travels do not retract
  double travel_speed = 130.0, perimeter_speed = 45.0, external_perimeter_speed = 25.0;
  double infill_speed = 80.0, solid_infill_speed = 20.0, top_solid_infill_speed = 15.0;
  // mm/s, bridge infill and overhang perimeters (PrusaSlicer's bridge_speed); never slowed by the cooling (as in
  // PrusaSlicer, whose cooling adjusts only the other extrusions).
  double bridge_speed = 60.0;
  double first_layer_speed = 30.0;  // mm/s, every extrusion of layer 1 whatever its role (PrusaSlicer's)
  // > 0: layer 1's extrusions run at this fraction of their role's speed instead
  // (PrusaSlicer's first_layer_speed as a percentage, "it will scale the default speeds").
  double first_layer_speed_fraction = 0.0;
  FanSettings fan;  // the part-cooling fan per layer (io/gcode_fan.hpp)
  // PrusaSlicer 2.5's per-feature accelerations, mm/s² (0: not set). With
  // default_acceleration > 0: M204 before every extrusion path with its feature's (the
  // first layer's, else the perimeters', the bridges', the infill's where not 0, else the
  // default) and the default again after the path, each only where it changes, so that
  // travels run at the default; M204 S for marlin and klipper, M204 P (the print one only,
  // travels keep theirs) for marlin2 and reprap. default_acceleration 0: no M204 at all.
  double default_acceleration = 0, perimeter_acceleration = 0, infill_acceleration = 0;
  double bridge_acceleration = 0, first_layer_acceleration = 0;
  double first_layer_height = 0.2, layer_height = 0.2, nozzle_diameter = 0.4;
  double bed_x = 200.0, bed_y = 200.0;  // for the park move and placeholders
  std::string start_gcode, end_gcode;   // templates; empty: the defaults below
  // PrusaSlicer's per-layer templates (empty: none): before each layer's Z move and after
  // it, with layer_num (0-based) and layer_z (mm) beside the other values.
  std::string before_layer_gcode, layer_gcode;
  // A loaded profile's keys (PrusaSlicer's names), for its templates' placeholders after
  // mlslice's own values.
  std::vector<std::pair<std::string, std::string>> profile_values;
  // The time model (footer, M73 progress, cooling). Defaults: PrusaSlicer's built-in
  // machine limits (normal mode), which it uses for a printer profile that sets none.
  MachineLimits limits = prusaslicer_default_limits();
  CoolingSettings cooling;
  // PNG thumbnails in the header as PrusaSlicer writes them (`; thumbnail begin W x H LEN`,
  // base64 lines of 78 characters), for printer screens and print hosts.
  std::vector<RgbaImage> thumbnails;
  // Object labels (PrusaSlicer's gcode_label_objects): ExtrusionPath::object indexes
  // object_names. Marlin and RepRap: "; printing object" comments and M486; Klipper:
  // EXCLUDE_OBJECT_DEFINE in the header, EXCLUDE_OBJECT_START / _END around each object.
  bool label_objects = false;
  std::vector<std::string> object_names;
  // Written as "; key = value" comments in the header.
  std::vector<std::pair<std::string, std::string>> settings;
  std::string version = "0.1.0";
};

// The default templates (placeholders in braces, see docs/gcode.md).
extern const char* const kDefaultStartGcode;
extern const char* const kDefaultEndGcode;

// The start or end template with PrusaSlicer's placeholders, expressions and {if} blocks
// evaluated (io/gcode_macro.hpp), ending in a newline; throws std::invalid_argument naming
// the line and the fault.
std::string expand_template(const std::string& text, const std::vector<std::pair<std::string, std::string>>& values);

// The values the templates see: mlslice's (temperature, first_layer_temperature,
// bed_temperature, first_layer_bed_temperature, first_layer_height, layer_height,
// nozzle_diameter, filament_diameter, bed_x, bed_y, total_layer_count, prime_e), then the
// profile's, then the print's own (max_layer_z: the top layer's z, mm; initial_tool 0,
// has_wipe_tower 0) and PrusaSlicer's defaults of z_offset (0) and max_print_height (200).
std::vector<std::pair<std::string, std::string>> template_values(const GcodeSettings& g, std::size_t layer_count,
                                                                 double max_layer_z);

// The values a per-layer template sees: `values` with PrusaSlicer's layer_num (0-based)
// and layer_z (mm) first.
std::vector<std::pair<std::string, std::string>> layer_template_values(
    const std::vector<std::pair<std::string, std::string>>& values, std::size_t layer, double z);

// E per mm of path: the rounded-rectangle bead of PrusaSlicer, A = h (w − h (1 − π/4)),
// times the multiplier over the filament's cross-section.
double extrusion_per_mm(double width, double height, double filament_diameter, double multiplier);

// E per mm of a path on a layer `height` thick: its bead (the rounded rectangle, or a round
// thread of diameter `width`: A = π w² / 4, PrusaSlicer's thick bridges) times its
// flow_ratio and the multiplier, over the filament's cross-section.
double path_extrusion_per_mm(const ExtrusionPath& path, double height, double filament_diameter, double multiplier);

struct GcodeSummary {
  double filament_mm = 0.0;  // net filament pushed (retractions cancel)
  double filament_cm3 = 0.0;
  double time_s = 0.0;  // the planner model: acceleration, jerk, cooling slow-down
  std::size_t layers = 0, slowed_layers = 0;  // slowed: by the cooling rule
};

std::string format_duration(double seconds);  // "1h 2m 3s", PrusaSlicer's words

GcodeSummary write_gcode(std::ostream& out, const std::vector<PrintLayer>& layers, const GcodeSettings& settings);

// Written to a temporary name and renamed when complete.
GcodeSummary write_gcode_file(const std::string& path, const std::vector<PrintLayer>& layers,
                              const GcodeSettings& settings);

}  // namespace mlslice
