#include "apps/resin_options.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/input_error.hpp"
#include "io/number_text.hpp"
#include "toolpath/layer_regions.hpp"
#include "toolpath/polygon_ops.hpp"

namespace mlslice {

namespace po = boost::program_options;

namespace {

// Facts of PrusaSlicer 2.5's bundled profiles (/usr/share/PrusaSlicer/profiles/
// PrusaResearch.ini, "Original Prusa SL1" and "Original Prusa SL1S SPEED" with the
// built-in defaults of the keys they leave out), as resolved in the archives it writes.
ResinPrinter sl1_printer() { return ResinPrinter{}; }  // the struct's defaults are the SL1's

ResinPrinter sl1s_printer() {
  ResinPrinter p;
  p.printer_settings_id = "Original Prusa SL1S SPEED";
  p.printer_model = "SL1S";
  p.display_pixels_x = 2560;
  p.display_pixels_y = 1620;
  p.display_width = 128.0;
  p.display_height = 81.0;
  p.fast_tilt_time = 2.5;
  p.slow_tilt_time = 5.0;
  p.area_fill = 45.0;
  p.elefant_foot_compensation = 0.2;
  return p;
}

// The bundled print and material ("Prusa Orange Tough") presets by layer height.
struct ResinPreset {
  const char* model;
  double layer_height;
  const char* print;
  const char* material;
  double exposure, initial_exposure;
};
constexpr ResinPreset kPresets[] = {
    {"SL1", 0.025, "0.025 UltraDetail", "Prusa Orange Tough @0.025", 6, 35},
    {"SL1", 0.035, "0.035 Detail", "Prusa Orange Tough @0.035", 6, 35},
    {"SL1", 0.05, "0.05 Normal", "Prusa Orange Tough @0.05", 7.5, 35},
    {"SL1", 0.1, "0.1 Fast", "Prusa Orange Tough @0.1", 13, 45},
    {"SL1S", 0.025, "0.025 UltraDetail @SL1S", "Prusa Orange Tough @0.025 SL1S", 1.8, 25},
    {"SL1S", 0.05, "0.05 Normal @SL1S", "Prusa Orange Tough @0.05 SL1S", 2, 25},
    {"SL1S", 0.1, "0.1 Fast @SL1S", "Prusa Orange Tough @0.1 SL1S", 2.6, 25},
};
// The layer heights PrusaSlicer allows the SL1 and SL1S (mm).
constexpr double kMinResinLayer = 0.025, kMaxResinLayer = 0.1;
// Exposure limits of both printers' profiles (s): the firmware refuses others.
constexpr double kMinExposure = 1, kMaxExposure = 120, kMinInitialExposure = 1, kMaxInitialExposure = 300;
// Layer heights within this of a preset's are that preset's (mm; rounding of typed values).
constexpr double kSameHeight = 1e-9;
// The smallest island kept on a layer (mm): below a tenth of a display pixel.
constexpr double kMinIslandWidth = 0.005;

}  // namespace

po::options_description resin_options_description(ResinOptions& o) {
  po::options_description d("Resin options (.sl1/.sl1s output; PrusaSlicer's names, docs/sls.md)");
  d.add_options()("printer-model", po::value(&o.printer_model)->default_value("SL1"), "SL1 or SL1S")(
      "exposure-time", po::value<double>()->notifier([&o](double v) { o.exposure_time = v; }),
      "s a layer (default: the Prusa Orange Tough preset for the layer height)")(
      "initial-exposure-time", po::value<double>()->notifier([&o](double v) { o.initial_exposure_time = v; }),
      "s for the first layers")(
      "faded-layers", po::value<int>()->notifier([&o](int v) { o.faded_layers = v; }),
      "layers fading from the initial to the normal exposure (default 10)")(
      "initial-layer-height", po::value<double>()->notifier([&o](double v) { o.initial_layer_height = v; }),
      "mm, the first layer (default: the layer height)")(
      "gamma-correction", po::value<double>()->notifier([&o](double v) { o.gamma_correction = v; }),
      "edge pixels 255 coverage^gamma (default 1; 0: no anti-aliasing)")(
      "elefant-foot-compensation", po::value<double>()->notifier([&o](double v) { o.elefant_foot_compensation = v; }),
      "mm the first layer shrinks, fading over the faded layers (default: SL1 0, SL1S 0.2)");
  return d;
}

void finish_resin_options(ResinOptions& o, const po::variables_map& vm, double layer_height) {
  if (o.printer_model != "SL1" && o.printer_model != "SL1S")
    throw InputError("--printer-model: '" + o.printer_model + "', expected SL1 or SL1S");
  o.printer = o.printer_model == "SL1" ? sl1_printer() : sl1s_printer();
  if (vm.count("layer-height") && vm["layer-height"].defaulted()) layer_height = 0.05;  // the presets' "Normal"
  if (!(layer_height >= kMinResinLayer - kSameHeight && layer_height <= kMaxResinLayer + kSameHeight))
    throw InputError("--layer-height: " + shortest(layer_height) + " mm, expected 0.025 to 0.1 mm for the " +
                     o.printer_model);
  ResinJob& job = o.job;
  job.layer_height = layer_height;
  const ResinPreset* preset = nullptr;
  for (const ResinPreset& p : kPresets)
    if (o.printer_model == p.model && std::abs(p.layer_height - layer_height) < kSameHeight) preset = &p;
  if (preset) {
    job.sla_print_settings_id = preset->print;
    job.sla_material_settings_id = preset->material;
    job.exposure_time = preset->exposure;
    job.initial_exposure_time = preset->initial_exposure;
  } else if (!o.exposure_time || !o.initial_exposure_time) {
    throw InputError("--layer-height: " + shortest(layer_height) + " mm has no bundled " + o.printer_model +
                     " material preset (0.025, " + (o.printer_model == "SL1" ? "0.035, " : "") +
                     "0.05, 0.1 mm); give --exposure-time and --initial-exposure-time");
  } else {
    job.sla_print_settings_id = shortest(layer_height) + " custom";
    job.sla_material_settings_id = "custom @" + shortest(layer_height);
  }
  if (o.exposure_time) job.exposure_time = *o.exposure_time;
  if (o.initial_exposure_time) job.initial_exposure_time = *o.initial_exposure_time;
  if (!(job.exposure_time >= kMinExposure && job.exposure_time <= kMaxExposure))
    throw InputError("--exposure-time: " + shortest(job.exposure_time) + " s, expected 1 to 120 s");
  if (!(job.initial_exposure_time >= kMinInitialExposure && job.initial_exposure_time <= kMaxInitialExposure))
    throw InputError("--initial-exposure-time: " + shortest(job.initial_exposure_time) + " s, expected 1 to 300 s");
  job.faded_layers = o.faded_layers.value_or(10);
  if (job.faded_layers < 3 || job.faded_layers > 20)
    throw InputError("--faded-layers: " + std::to_string(job.faded_layers) + ", expected 3 to 20");
  job.initial_layer_height = o.initial_layer_height.value_or(layer_height);
  if (!(job.initial_layer_height >= kMinResinLayer - kSameHeight && job.initial_layer_height <= 0.2 + kSameHeight))
    throw InputError("--initial-layer-height: " + shortest(job.initial_layer_height) +
                     " mm, expected 0.025 to 0.2 mm");
  if (o.gamma_correction) o.printer.gamma_correction = *o.gamma_correction;
  if (!(o.printer.gamma_correction >= 0 && o.printer.gamma_correction <= 4))
    throw InputError("--gamma-correction: " + shortest(o.printer.gamma_correction) + ", expected 0 to 4");
  if (o.elefant_foot_compensation) o.printer.elefant_foot_compensation = *o.elefant_foot_compensation;
  if (!(o.printer.elefant_foot_compensation >= 0 && o.printer.elefant_foot_compensation <= 1))
    throw InputError("--elefant-foot-compensation: " + shortest(o.printer.elefant_foot_compensation) +
                     " mm, expected 0 to 1 mm");
}

std::vector<double> resin_plane_heights(double z0, double z1, const ResinJob& job) {
  std::vector<double> z;
  // A layer is printed when its top is within the part (PrusaSlicer drops a partial top
  // layer), to 10 µm: the MLS surface's extreme critical points lie that much inside the
  // samples' flat faces (measured: 3e-5 mm on the sampled box with a hole, 5.6e-3 mm on
  // the tunnelled cube of the corpus, each of which lost its last layer without it).
  constexpr double kTopSlack = 0.01;
  for (std::size_t i = 0;; ++i) {
    const double top = job.initial_layer_height + i * job.layer_height;
    if (top > z1 - z0 + kTopSlack) break;
    z.push_back(z0 + (i == 0 ? 0.5 * job.initial_layer_height : top - 0.5 * job.layer_height));
  }
  return z;
}

namespace {

std::string one_decimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// Inward offset of layer i by elephant-foot compensation (mm).
double foot_offset(std::size_t i, const ResinOptions& o) {
  const int faded = o.job.faded_layers;
  if (o.printer.elefant_foot_compensation <= 0 || static_cast<int>(i) >= faded - 1) return 0.0;
  return o.printer.elefant_foot_compensation * (1.0 - static_cast<double>(i) / (faded - 1));
}

}  // namespace

std::vector<ResinLayer> resin_layers(const std::vector<Layer>& layers, const BoundingBox& b, const ResinOptions& o,
                                     const std::string& what) {
  const ResinPrinter& p = o.printer;
  const double w = b.max.x() - b.min.x(), d = b.max.y() - b.min.y();
  if (w > p.display_width || d > p.display_height)
    throw InputError(what + ": the part (" + one_decimal(w) + " x " + one_decimal(d) + " mm) does not fit the " +
                     p.printer_model + "'s display (" + shortest(p.display_width) + " x " +
                     shortest(p.display_height) + " mm)");
  const double height = layers.empty() ? 0.0
                                       : o.job.initial_layer_height + (layers.size() - 1) * o.job.layer_height;
  if (height > p.max_print_height)
    throw InputError(what + ": the part is " + one_decimal(height) + " mm tall, the " + p.printer_model + " prints " +
                     shortest(p.max_print_height) + " mm");
  // PrusaSlicer's placement: the bounding box's centre at the display's centre.
  const Eigen::Vector2d shift(0.5 * p.display_width - 0.5 * (b.min.x() + b.max.x()),
                              0.5 * p.display_height - 0.5 * (b.min.y() + b.max.y()));
  std::vector<ResinLayer> out(layers.size());
  for (std::size_t i = 0; i < layers.size(); ++i) {
    ExPolygons region = layer_regions(layers[i], kMinIslandWidth, shift).regions;
    // Departure from PrusaSlicer: a plain mitred offset; its compensation also keeps parts
    // narrower than elefant_foot_min_width from closing.
    if (const double inward = foot_offset(i, o); inward > 0) region = offset(region, -inward, JoinType::Miter);
    out[i].thickness = i == 0 ? o.job.initial_layer_height : o.job.layer_height;
    out[i].polygons = boundaries(region);
    out[i].area = area(region);
  }
  return out;
}

}  // namespace mlslice
