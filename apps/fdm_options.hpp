#pragma once
// The FDM options of `mlslice slice ... -o part.gcode`, named as PrusaSlicer names them so
// that a user can carry settings over (also from an INI profile: --load).
#include <boost/program_options.hpp>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "io/write_gcode.hpp"
#include "toolpath/fdm_toolpaths.hpp"

namespace mlslice {

struct FdmOptions {
  FdmToolpathSettings toolpath;
  GcodeSettings gcode;
  double first_layer_height = 0.2;
  std::string fill_density = "20%";
  // mm/s, or PrusaSlicer's percentage of another speed (finish_fdm_options): external
  // perimeters of perimeter-speed, solid infill of infill-speed, top solid infill of
  // solid-infill-speed, the first layer of each role's own speed.
  std::string external_perimeter_speed = "25", solid_infill_speed = "20", top_solid_infill_speed = "15";
  std::string first_layer_speed = "30";
  // --fan-speed (percent; 0: no fan commands) and PrusaSlicer's fan keys; min and max
  // default to --fan-speed (NaN: not given).
  double fan_speed = 100.0;
  double min_fan_speed = NAN, max_fan_speed = NAN;
  std::string fill_pattern = "rectilinear";
  std::string seam_position = "aligned";
  std::string gcode_flavor = "marlin";
  std::string start_gcode_file, end_gcode_file;
  std::string bed_shape = "0x0,200x0,200x200,0x200";
  std::string center;          // "X,Y"; default the bed's centre
  std::string preview_layers;  // "1,5,10" or "all"
  std::string thumbnails;      // "16x16,220x124" (PrusaSlicer's `thumbnails`)
  // PrusaSlicer's machine limits by key without the machine_ prefix (a profile's
  // "1250,1250", normal and silent mode, gives the first); NaN: PrusaSlicer's default.
  std::vector<std::pair<std::string, double>> machine_limits;
  // Filled by finish():
  std::vector<std::pair<int, int>> thumbnail_sizes;
  double bed_min_x = 0, bed_min_y = 0, bed_max_x = 200, bed_max_y = 200;
  double center_x = 100, center_y = 100;
};

boost::program_options::options_description fdm_options_description(FdmOptions& o);

// Checks and converts the parsed strings (density "20%" or "0.2", pattern, flavor, bed
// shape, centre, template files); throws InputError naming the option and the value.
void finish_fdm_options(FdmOptions& o, double layer_height);

// Layer numbers (1-based) from "1,5,10" or "all".
std::vector<std::size_t> parse_preview_layers(const std::string& text, std::size_t layer_count);

}  // namespace mlslice
