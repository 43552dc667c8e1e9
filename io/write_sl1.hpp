#pragma once
// The resin archive Prusa SL1/SL1S printers print and UVtools reads (.sl1, .sl1s), laid out
// as PrusaSlicer 2.5 writes it (docs/sls.md, "Resin archives"): config.ini for the
// firmware, prusaslicer.ini with the settings, one 8-bit greyscale PNG a layer at the
// display's full resolution (<jobDir>00000.png from 0, anti-aliased from each pixel's exact
// coverage, gamma-corrected), and RGBA thumbnails under thumbnail/.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "io/render_thumbnail.hpp"

namespace mlslice {

enum class ResinSpeed { Fast, Slow, HighViscosity };  // PrusaSlicer's material_print_speed

// A resin printer: its display and tilt, PrusaSlicer's keys and units.
struct ResinPrinter {
  std::string printer_settings_id = "Original Prusa SL1";  // config.ini's printerProfile
  std::string printer_model = "SL1";  // the firmware refuses an archive made for another model
  std::string printer_variant = "default";
  int display_pixels_x = 2560, display_pixels_y = 1440;
  double display_width = 120.96, display_height = 68.04;  // mm, along display x and y
  bool portrait = true;  // display_orientation: the image is pixels_y wide, pixels_x tall
  bool mirror_x = true, mirror_y = false;  // flip the image's columns, rows
  double gamma_correction = 1.0;  // pixel = 255 coverage^gamma; 0: no anti-aliasing (50 % threshold)
  double fast_tilt_time = 5.0, slow_tilt_time = 8.0, high_viscosity_tilt_time = 10.0;  // s
  double area_fill = 50.0;  // %: a layer covering more of the display is printed with the slow tilt
  double elefant_foot_compensation = 0.0;  // mm (applied by the caller: ResinLayer holds the result)
  double max_print_height = 150.0;         // mm
};

// What is printed with it: the print and material settings.
struct ResinJob {
  std::string sla_print_settings_id = "0.05 Normal";                   // printProfile
  std::string sla_material_settings_id = "Prusa Orange Tough @0.05";  // materialName
  double exposure_time = 7.5, initial_exposure_time = 35.0;           // s
  int faded_layers = 10;  // layers over which the exposure fades from initial to normal
  double layer_height = 0.05, initial_layer_height = 0.05;  // mm
  ResinSpeed speed = ResinSpeed::Fast;
  std::string timestamp;  // "YYYY-MM-DD at HH:MM:SS UTC" (config.ini's fileCreationTimestamp)
  std::string version;    // the writer, for config.ini's prusaSlicerVersion key
};

// One layer as the display shows it: polygons in display millimetres (x in [0,
// display_width], y in [0, display_height]), closed, any orientation (even-odd fill).
struct ResinLayer {
  double thickness = 0.05;  // mm
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  double area = 0.0;  // mm², for the material used and the tilt choice
};

// What config.ini says of the print.
struct ResinSummary {
  double print_time_s = 0.0, used_material_ml = 0.0;
  int fast_layers = 0, slow_layers = 0;
  std::string job_dir;
};

// Exposure of layer `index` (s): the initial exposure for three layers, then fading by
// (initial − normal)/(faded_layers + 1) a layer to the normal one, as the printer does.
std::vector<double> resin_exposures(const ResinJob& job, std::size_t layers);

// The statistics of config.ini: usedMaterial = Σ area × thickness, printTime = Σ exposure
// + 5 s/mm × thickness + tilt (fast or slow by area_fill, or by the material's speed).
ResinSummary summarize_resin_print(const std::vector<ResinLayer>& layers, const ResinPrinter& printer,
                                   const ResinJob& job);

// The layer's 8-bit image, image_width × image_height (row-major, top row first).
std::vector<std::uint8_t> render_resin_layer(const ResinLayer& layer, const ResinPrinter& printer);
int resin_image_width(const ResinPrinter& printer);
int resin_image_height(const ResinPrinter& printer);

// `extra_settings` go into prusaslicer.ini beside the archive's own keys (sorted, as
// PrusaSlicer writes it). jobDir is the file name without its extension. Written
// atomically (io/write_zip.hpp); layers are rendered on `threads` threads (0: all cores).
// Throws InputError naming the path.
ResinSummary write_sl1(const std::string& path, const std::vector<ResinLayer>& layers, const ResinPrinter& printer,
                       const ResinJob& job, const std::vector<RgbaImage>& thumbnails,
                       const std::vector<std::pair<std::string, std::string>>& extra_settings, unsigned threads);

}  // namespace mlslice
