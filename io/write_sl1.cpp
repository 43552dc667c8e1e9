#include "io/write_sl1.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/parallel_for.hpp"
#include "core/rasterize.hpp"
#include "io/encode_png.hpp"
#include "io/number_text.hpp"
#include "io/write_zip.hpp"

namespace mlslice {

namespace {

// The printer's time to move the platform, per mm of layer (s/mm): PrusaSlicer's model of
// the SL1's z motion, measured in its archives (docs/sls.md).
constexpr double kLiftSecondsPerMm = 5.0;
// Seconds a slow or high-viscosity tilt adds beyond the profile's tilt time (the same
// measurement: slow tilt on a fast material +1 s, slow material +3 s, high viscosity +3.5 s).
constexpr double kSlowTiltExtra = 1.0, kSlowMaterialExtra = 3.0, kHighViscosityExtra = 3.5;
// Layers printed at the initial exposure before the fade starts (the printer's rule).
constexpr std::size_t kInitialLayers = 3;

std::string fixed6(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%f", v);
  return buf;
}

int exp_user_profile(ResinSpeed s) { return s == ResinSpeed::Fast ? 0 : s == ResinSpeed::Slow ? 1 : 2; }

const char* to_string(ResinSpeed s) {
  return s == ResinSpeed::Fast ? "fast" : s == ResinSpeed::Slow ? "slow" : "high_viscosity";
}

double tilt_time(bool slow_layer, const ResinPrinter& p, ResinSpeed speed) {
  switch (speed) {
    case ResinSpeed::Fast:
      return slow_layer ? p.slow_tilt_time + kSlowTiltExtra : p.fast_tilt_time;
    case ResinSpeed::Slow:
      return p.slow_tilt_time + kSlowMaterialExtra;
    case ResinSpeed::HighViscosity:
      return p.high_viscosity_tilt_time + kHighViscosityExtra;
  }
  return p.fast_tilt_time;
}

std::string key_values(const std::map<std::string, std::string>& keys) {
  std::string text;
  for (const auto& [k, v] : keys) text += k + " = " + v + "\n";
  return text;
}

std::string config_ini(const ResinSummary& s, const ResinPrinter& p, const ResinJob& job) {
  std::map<std::string, std::string> keys = {  // std::map: sorted as PrusaSlicer writes them
      {"action", "print"},
      {"expTime", shortest(job.exposure_time)},
      {"expTimeFirst", shortest(job.initial_exposure_time)},
      {"expUserProfile", std::to_string(exp_user_profile(job.speed))},
      {"fileCreationTimestamp", job.timestamp},
      {"hollow", "0"},
      {"jobDir", s.job_dir},
      {"layerHeight", shortest(job.layer_height)},
      {"materialName", job.sla_material_settings_id},
      {"numFade", std::to_string(job.faded_layers)},
      {"numFast", std::to_string(s.fast_layers)},
      {"numSlow", std::to_string(s.slow_layers)},
      {"printProfile", job.sla_print_settings_id},
      {"printTime", fixed6(s.print_time_s)},
      {"printerModel", p.printer_model},
      {"printerProfile", p.printer_settings_id},
      {"printerVariant", p.printer_variant},
      {"prusaSlicerVersion", "mlslice-" + job.version},
      {"usedMaterial", fixed6(s.used_material_ml)},
  };
  return key_values(keys);
}

std::string settings_ini(const ResinPrinter& p, const ResinJob& job,
                         const std::vector<std::pair<std::string, std::string>>& extra) {
  std::map<std::string, std::string> keys = {
      {"area_fill", shortest(p.area_fill)},
      {"display_height", shortest(p.display_height)},
      {"display_mirror_x", p.mirror_x ? "1" : "0"},
      {"display_mirror_y", p.mirror_y ? "1" : "0"},
      {"display_orientation", p.portrait ? "portrait" : "landscape"},
      {"display_pixels_x", std::to_string(p.display_pixels_x)},
      {"display_pixels_y", std::to_string(p.display_pixels_y)},
      {"display_width", shortest(p.display_width)},
      {"elefant_foot_compensation", shortest(p.elefant_foot_compensation)},
      {"exposure_time", shortest(job.exposure_time)},
      {"faded_layers", std::to_string(job.faded_layers)},
      {"fast_tilt_time", shortest(p.fast_tilt_time)},
      {"gamma_correction", shortest(p.gamma_correction)},
      {"high_viscosity_tilt_time", shortest(p.high_viscosity_tilt_time)},
      {"initial_exposure_time", shortest(job.initial_exposure_time)},
      {"initial_layer_height", shortest(job.initial_layer_height)},
      {"layer_height", shortest(job.layer_height)},
      {"material_print_speed", to_string(job.speed)},
      {"max_print_height", shortest(p.max_print_height)},
      {"printer_model", p.printer_model},
      {"printer_settings_id", p.printer_settings_id},
      {"printer_technology", "SLA"},
      {"printer_variant", p.printer_variant},
      {"slow_tilt_time", shortest(p.slow_tilt_time)},
      {"sla_material_settings_id", job.sla_material_settings_id},
      {"sla_print_settings_id", job.sla_print_settings_id},
  };
  for (const auto& [k, v] : extra) keys.emplace(k, v);  // the archive's own values win
  return key_values(keys);
}

}  // namespace

std::vector<double> resin_exposures(const ResinJob& job, std::size_t layers) {
  std::vector<double> t(layers, job.exposure_time);
  // The fade in the printer's own arithmetic (doubles, a running value), so that printTime
  // is the printer's to the microsecond: f drops by `delta` while it exceeds the normal time.
  const double delta = (job.initial_exposure_time - job.exposure_time) / (std::max(0, job.faded_layers) + 1);
  double f = job.initial_exposure_time;
  for (std::size_t i = 0; i < layers; ++i) {
    if (i < kInitialLayers) {
      t[i] = job.initial_exposure_time;
    } else if (f > job.exposure_time) {
      f -= delta;
      t[i] = f;
    }
  }
  return t;
}

ResinSummary summarize_resin_print(const std::vector<ResinLayer>& layers, const ResinPrinter& p, const ResinJob& job) {
  ResinSummary s;
  const std::vector<double> exposure = resin_exposures(job, layers.size());
  const double fast_limit = p.display_width * p.display_height * p.area_fill / 100.0;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const bool slow = layers[i].area > fast_limit;
    (slow ? s.slow_layers : s.fast_layers)++;
    s.used_material_ml += layers[i].area * layers[i].thickness / 1000.0;
    s.print_time_s += exposure[i] + kLiftSecondsPerMm * layers[i].thickness + tilt_time(slow, p, job.speed);
  }
  return s;
}

int resin_image_width(const ResinPrinter& p) { return p.portrait ? p.display_pixels_y : p.display_pixels_x; }
int resin_image_height(const ResinPrinter& p) { return p.portrait ? p.display_pixels_x : p.display_pixels_y; }

std::vector<std::uint8_t> render_resin_layer(const ResinLayer& layer, const ResinPrinter& p) {
  const int w = resin_image_width(p), h = resin_image_height(p);
  const double pitch_x = p.display_width / p.display_pixels_x, pitch_y = p.display_height / p.display_pixels_y;
  // Display mm to the image's continuous (column, row), then to the y-up frame the
  // rasteriser takes (one unit a pixel): landscape shows x across and y up; portrait turns
  // the display a quarter, x running up the image from its bottom row; mirrors flip last.
  std::vector<std::vector<Eigen::Vector2d>> pixels;
  pixels.reserve(layer.polygons.size());
  for (const auto& poly : layer.polygons) {
    std::vector<Eigen::Vector2d> q;
    q.reserve(poly.size());
    for (const Eigen::Vector2d& d : poly) {
      double col = p.portrait ? (p.display_height - d.y()) / pitch_y : d.x() / pitch_x;
      double row = p.portrait ? (p.display_width - d.x()) / pitch_x : (p.display_height - d.y()) / pitch_y;
      if (p.mirror_x) col = w - col;
      if (p.mirror_y) row = h - row;
      q.emplace_back(col, h - row);
    }
    pixels.push_back(std::move(q));
  }
  PixelGrid grid;
  grid.pixel = 1.0;
  grid.width = w;
  grid.height = h;
  const std::vector<float> cover = rasterize_coverage(pixels, grid);
  std::vector<std::uint8_t> image(cover.size());
  const double gamma = p.gamma_correction;
  for (std::size_t i = 0; i < cover.size(); ++i)
    image[i] = gamma <= 0.0 ? (cover[i] >= 0.5f ? 255 : 0)
                            : static_cast<std::uint8_t>(std::lround(255.0 * std::pow(cover[i], gamma)));
  return image;
}

ResinSummary write_sl1(const std::string& path, const std::vector<ResinLayer>& layers, const ResinPrinter& printer,
                       const ResinJob& job, const std::vector<RgbaImage>& thumbnails,
                       const std::vector<std::pair<std::string, std::string>>& extra, unsigned threads) {
  ResinSummary s = summarize_resin_print(layers, printer, job);
  s.job_dir = std::filesystem::path(path).stem().string();
  std::vector<ZipEntry> entries(2 + layers.size());
  entries[0] = {"config.ini", config_ini(s, printer, job), true};
  entries[1] = {"prusaslicer.ini", settings_ini(printer, job, extra), true};
  std::vector<std::exception_ptr> failed(layers.size());  // rethrown here, not in a worker thread
  parallel_for(layers.size(), threads, [&](std::size_t k) {
    try {
      char name[16];
      std::snprintf(name, sizeof name, "%05zu.png", k);
      std::ostringstream png;
      encode_png(png, render_resin_layer(layers[k], printer), resin_image_width(printer),
                 resin_image_height(printer), path + ":" + s.job_dir + name);
      entries[2 + k] = {s.job_dir + name, png.str(), false};  // PNG data is deflated already
    } catch (...) {
      failed[k] = std::current_exception();
    }
  });
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  for (const RgbaImage& t : thumbnails) {
    const std::string name = "thumbnail/thumbnail" + std::to_string(t.width) + "x" + std::to_string(t.height) + ".png";
    std::ostringstream png;
    encode_png(png, t.pixels, t.width, t.height, path + ":" + name, PngColour::Rgba);
    entries.push_back({name, png.str(), false});
  }
  write_zip(path, entries);
  return s;
}

}  // namespace mlslice
