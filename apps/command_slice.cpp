// mlslice slice: topologically checked layers as CLI (contours or hatches), SLC, SVG, G-code, PNG (folder/zip)
// and toolpath SVG previews, one input (-o) or a batch (--output-dir, --jobs); JSON reports; exit 0-3.
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "apps/analysis_options.hpp"
#include "apps/command_line.hpp"
#include "apps/fdm_options.hpp"
#include "apps/input_options.hpp"
#include "apps/output_names.hpp"
#include "apps/progress.hpp"
#include "apps/resin_options.hpp"
#include "apps/timer.hpp"
#include "core/input_error.hpp"
#include "core/parallel_for.hpp"
#include "core/sample_parts.hpp"
#include "core/slicer.hpp"
#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"
#include "io/number_text.hpp"
#include "io/render_thumbnail.hpp"
#include "io/sha256.hpp"
#include "io/write_gcode.hpp"
#include "io/write_layers.hpp"
#include "io/write_png_layers.hpp"
#include "io/write_sl1.hpp"
#include "io/write_toolpath_svg.hpp"
#include "toolpath/hatching.hpp"
#include "toolpath/layer_regions.hpp"

namespace mlslice {

namespace po = boost::program_options;

namespace {

std::vector<double> parse_planes(const std::string& text) {
  std::vector<double> z;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(v))
      throw InputError("--planes: '" + item + "' is not a number, expected z1,z2,...");
    z.push_back(v);
  }
  if (z.empty()) throw InputError("--planes: expected z1,z2,...");
  std::sort(z.begin(), z.end());
  return z;
}

// Makes `folder` and its parents as `mkdir -p` would; an error naming the option only when
// it cannot be made (a file in the way, no permission).
void make_folder(const std::string& folder, const std::string& option) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder))
    throw InputError(folder + ": cannot create the " + option + " folder" +
                     (ec ? " (" + ec.message() + ")" : std::string(" (a file is in the way)")));
}

// A loaded profile's start_gcode and end_gcode (PrusaSlicer's: the G-code itself) are the
// templates unless --start-gcode / --end-gcode name files; its keys serve their
// placeholders. Checked now, before any slicing: a placeholder or expression the
// templates cannot take is an error naming the profile.
void use_profile_templates(FdmOptions& fdm, const LoadedProfile& profile) {
  GcodeSettings& g = fdm.gcode;
  g.profile_values = profile.values;
  if (fdm.start_gcode_file.empty() && !profile.start_gcode_from.empty()) g.start_gcode = profile.start_gcode;
  if (fdm.end_gcode_file.empty() && !profile.end_gcode_from.empty()) g.end_gcode = profile.end_gcode;
  g.before_layer_gcode = profile.before_layer_gcode;
  g.layer_gcode = profile.layer_gcode;
  const auto values = template_values(g, 0, 0.0);  // the print's own values are not known yet
  const std::pair<std::string, std::string> templates[] = {
      {g.start_gcode.empty() ? kDefaultStartGcode : g.start_gcode,
       fdm.start_gcode_file.empty() ? profile.start_gcode_from + ": start_gcode" : fdm.start_gcode_file},
      {g.end_gcode.empty() ? kDefaultEndGcode : g.end_gcode,
       fdm.end_gcode_file.empty() ? profile.end_gcode_from + ": end_gcode" : fdm.end_gcode_file},
      {g.before_layer_gcode, profile.before_layer_gcode_from + ": before_layer_gcode"},
      {g.layer_gcode, profile.layer_gcode_from + ": layer_gcode"}};
  for (std::size_t t = 0; t < std::size(templates); ++t) {
    const auto& [text, source] = templates[t];
    const bool per_layer = t >= 2;  // these see layer_num and layer_z, the start and end ones do not
    try {
      expand_template(text, per_layer ? layer_template_values(values, 0, 0.0) : values);
    } catch (const std::invalid_argument& e) {
      throw InputError((source.rfind(": ", 0) == 0 ? "the default template" : source) + ", " + e.what());
    }
  }
}

// The G-code file; a template fault only the print's own values reveal (a branch on
// max_layer_z) is bad input, as the checks before slicing make it.
GcodeSummary write_gcode_checked(const std::string& path, const std::vector<PrintLayer>& print, const GcodeSettings& g) {
  try {
    return write_gcode_file(path, print, g);
  } catch (const std::invalid_argument& e) {
    throw InputError(path + ": the G-code templates (start, end or per layer), " + e.what());
  }
}

// One warning naming the PrusaSlicer settings the profiles held that mlslice does not
// implement (none: no warning).
std::vector<std::string> ignored_settings_warning(const LoadedProfile& profile) {
  if (profile.ignored.empty()) return {};
  const bool programs = std::find(profile.ignored.begin(), profile.ignored.end(), "post_process") != profile.ignored.end();
  std::string w = std::to_string(profile.ignored.size()) +
                  " PrusaSlicer setting(s) in the profiles are not implemented and were ignored" +
                  (programs ? " (post_process among them: a profile runs no program)" : "") + ":";
  for (std::size_t i = 0; i < profile.ignored.size(); ++i) w += (i ? ", " : " ") + profile.ignored[i];
  return {w};
}

// The printer an archive is for: .sl1s is the SL1S's, .sl1 the SL1's (PrusaSlicer names
// them so), which --printer-model may not contradict; both in one run is an error.
std::string resin_model_of_outputs(const std::vector<std::vector<std::string>>& job_outputs, const std::string& model,
                                   bool model_defaulted) {
  bool sl1 = false, sl1s = false;
  for (const auto& outs : job_outputs)
    for (const std::string& o : outs) {
      const std::string ext = std::filesystem::path(o).extension().string();
      sl1 |= ext == ".sl1", sl1s |= ext == ".sl1s";
    }
  if (sl1 && sl1s) throw InputError("-o: .sl1 is the SL1's archive and .sl1s the SL1S's; one printer a run");
  const std::string by_extension = sl1s ? "SL1S" : "SL1";
  if (model_defaulted) return by_extension;
  if (model != by_extension && (model == "SL1" || model == "SL1S"))
    throw InputError("--printer-model " + model + ": the " + model + "'s archive is ." +
                     (model == "SL1" ? "sl1" : "sl1s") + ", not ." + (sl1s ? "sl1s" : "sl1"));
  return model;
}

// config.ini's fileCreationTimestamp: SOURCE_DATE_EPOCH when set (reproducible runs, the
// convention of reproducible builds), else now; UTC.
std::string archive_timestamp() {
  std::time_t t = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    char* end = nullptr;
    const long long v = std::strtoll(epoch, &end, 10);
    if (end == epoch || *end != '\0' || v < 0)
      throw InputError(std::string("SOURCE_DATE_EPOCH: '") + epoch + "', expected seconds since 1970");
    t = static_cast<std::time_t>(v);
  }
  std::tm utc{};
  gmtime_r(&t, &utc);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d at %H:%M:%S UTC", &utc);
  return buf;
}

// G-code objects: every separate part of the cloud (its samples' parts, neighbours within
// kSamplePartsRadius h) is one, named <input stem>_<k> in Klipper's alphabet
// ([A-Za-z0-9_]); each island takes the part of the sample nearest to its outline.
std::vector<std::string> label_objects(std::vector<FdmLayerInput>& fl, const std::vector<Layer>& layers,
                                       const MlsSurface& surface, const Eigen::Vector2d& shift,
                                       const std::string& file) {
  const std::vector<std::uint32_t> part = label_sample_parts(surface, kSamplePartsRadius * surface.h());
  std::uint32_t parts = 0;
  for (std::uint32_t p : part) parts = std::max(parts, p + 1);
  for (std::size_t k = 0; k < fl.size(); ++k)
    for (const ExPolygon& island : fl[k].region) {
      const Eigen::Vector2d q = island.outer.front() - shift;  // back to the cloud's frame
      fl[k].island_object.push_back(nearest_sample_part(surface, part, {q.x(), q.y(), layers[k].z_sliced}));
    }
  std::string stem = std::filesystem::path(file).stem().string();
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  std::vector<std::string> names;
  for (std::uint32_t p = 0; p < parts; ++p) names.push_back(stem + "_" + std::to_string(p + 1));
  return names;
}

// The resin archive: the layers on the display, thumbnails of the part, the archive.
ResinSummary write_resin_archive(const std::string& path, const std::vector<Layer>& layers,
                                 const std::vector<ResinLayer>& shown, const ResinOptions& resin, unsigned threads) {
  std::vector<RgbaImage> thumbnails;
  for (const auto& [w, h] : {std::pair{400, 400}, std::pair{800, 480}})  // PrusaSlicer's SL1 profiles' sizes
    thumbnails.push_back({w, h, render_thumbnail(layers, w, h)});
  return write_sl1(path, shown, resin.printer, resin.job, thumbnails, {}, threads);
}

void write_report(const std::string& path, const PreparedInput& in, const MorseAnalysis& a,
                  const std::vector<Layer>& layers, const StageTimes& timing, const SliceOptions& so,
                  const std::vector<std::string>& outputs,
                  const std::vector<std::pair<std::string, std::string>>& settings,
                  const std::vector<std::string>& warnings) {
  AtomicFile file(path);
  JsonWriter j(file.stream());
  j.begin_object();
  j.field("mlslice_version", MLSLICE_VERSION);
  j.field("file", in.path);
  j.key("settings").begin_object();
  for (const auto& [k, v] : settings) j.field(k, v);
  j.end_object();
  j.key("outputs").begin_array();
  for (const std::string& o : outputs) {
    std::uintmax_t size = 0;
    const std::string sum = sha256_file(o, &size);
    j.begin_object();
    j.field("path", o).field("bytes", static_cast<long long>(size)).field("sha256", sum);
    j.end_object();
  }
  j.end_array();
  j.field("warnings", warnings);
  j.key("mls").begin_object();
  j.field("points", in.cloud.size()).field("h", in.h).field("average_spacing", in.average_spacing);
  j.field("h_automatic", in.h_automatic).field("noise_sigma", in.noise_sigma).field("fit_spread", in.fit_spread);
  j.field("cutoff", in.surface->kernel().cutoff()).field("normals", in.normals_estimated ? "estimated" : "file");
  j.end_object();
  write_stray_json(j, in);
  write_cut_json(j, in);
  j.field("chord_tol", so.march.chord_tol).field("bias_correction", so.bias_correction);
  j.field("euler_characteristic", a.euler_characteristic).field("genus", a.genus);
  j.key("critical_points").begin_array();
  for (const CriticalPoint& e : a.entities.entities) {
    j.begin_object();
    j.field("id", e.id).field("type", to_string(e.type)).field("z", e.height).field("position", e.position);
    j.field("degenerate", e.degenerate).field("delta_contours", e.delta_contours);
    j.end_object();
  }
  j.end_array();
  std::size_t mismatches = 0;
  j.key("layers").begin_array();
  for (const Layer& l : layers) {
    mismatches += l.status == LayerStatus::Mismatch;
    j.begin_object();
    j.field("z", l.z).field("z_sliced", l.z_sliced).field("saddles", l.saddles);
    j.field("contours", l.contours.size()).field("zeta", l.zeta);
    j.field("vertices", l.vertices).field("status", to_string(l.status)).field("bias_shift", l.bias_shift);
    if (!l.warnings.empty()) j.field("warnings", l.warnings);
    j.end_object();
  }
  j.end_array();
  j.field("mismatched_layers", mismatches);
  j.field("analysis_checks_failed", a.failures);
  j.field("timing_s", timing);
  j.end_object();
  file.commit();
}

}  // namespace

int run_slice(const Args& args) {
  InputOptions input;
  std::string planes, report, cli_format = "ascii", output_dir, output_name = "{stem}.{ext}", progress;
  std::vector<std::string> files, outputs, formats;
  std::string filename_format;
  unsigned jobs = 1;
  bool quiet = false;
  double layer_height = 0.1, chord_tol = 0.005, cli_units = 1.0;
  double z_origin = 0;
  bool strict = false, stamp = false, no_bias_correction = false;
  po::options_description options("Options");
  options.add_options()("input", po::value(&files)->required(), "point clouds (.ply .xyz .pwn .off)")(
      "output,o", po::value(&outputs),
      "layer file: .cli, .slc, .svg, .gcode, .sl1 or .sl1s (repeat for several; one input)")(
      "output-dir", po::value(&output_dir), "batch: write every input's outputs into DIR")(
      "output-name", po::value(&output_name)->default_value("{stem}.{ext}"),
      "batch: file name pattern ({stem}: input name without extension, {ext}: format)")(
      "output-format,f", po::value(&formats), "batch: cli, slc, svg, gcode, sl1 or sl1s (repeat for several)")(
      "output-filename-format", po::value(&filename_format),
      "batch: PrusaSlicer's file name format ([input_filename_base], {layer_height}, any setting), "
      "instead of --output-name")(
      "jobs", po::value(&jobs)->default_value(1), "batch: inputs sliced at the same time")(
      "quiet,q", po::bool_switch(&quiet), "print errors only (and no progress)")(
      "progress", po::value(&progress)->default_value("auto"),
      "progress on stderr: auto (a bar on a terminal), bar, json (one object a line) or none")(
      "layer-height", po::value(&layer_height)->default_value(0.1),
      "layer thickness H, mm; planes at z0 + (k + 1/2) H")("z-origin", po::value(&z_origin),
                                                           "z0 (default: the lowest point of the surface)")(
      "planes", po::value(&planes), "explicit plane heights z1,z2,... instead of --layer-height")(
      "chord-tol", po::value(&chord_tol)->default_value(0.005), "chord error of the contours, mm")(
      "no-bias-correction", po::bool_switch(&no_bias_correction),
      "keep the MLS zero set: do not move vertices onto the sampled surface (docs/slicing.md)")(
      "strict", po::bool_switch(&strict), "a layer whose contour count differs from ζ(z) is an error (exit 3)")(
      "cli-format", po::value(&cli_format)->default_value("ascii"), "CLI encoding: ascii or binary")(
      "cli-units", po::value(&cli_units)->default_value(1.0), "CLI $$UNITS: mm per coordinate unit")(
      "stamp", po::bool_switch(&stamp), "write the date into the CLI header ($$DATE)")(
      "report", po::value(&report),
      "JSON report: layers, ζ, critical points, timing (a file; in batch mode a folder: one per job + summary.json)");
  AnalysisOptions analysis;
  options.add(analysis_options_description(analysis));
  options.add(input_options_description(input));
  std::vector<std::string> profiles;
  std::string save_profile;
  options.add_options()("load", po::value(&profiles)->composing(),
                        "INI profile (repeatable; later files win, the command line wins over all)")(
      "save", po::value(&save_profile), "write the effective settings as an INI profile (for --load)");
  FdmOptions fdm;
  options.add(fdm_options_description(fdm));
  HatchSettings hatch;
  std::string hatch_pattern = "lines", scan_order = "contours-first", png_dir_shared;
  double pixel_size = 0.05;
  po::options_description sls("SLS/SLM/SLA options (CLI hatches, PNG layers; docs/sls.md)");
  sls.add_options()("contour-offset", po::value(&hatch.contour_offset)->default_value(0.0),
                    "beam compensation: contours moved inward, mm (half the spot size)")(
      "contours", po::value(&hatch.contours)->default_value(0), "extra contour passes inside the first")(
      "contour-spacing", po::value(&hatch.contour_spacing)->default_value(0.1), "mm between contour passes")(
      "hatch-spacing", po::value(&hatch.hatch_spacing)->default_value(0.0), "mm between hatch vectors (0: none)")(
      "hatch-angle", po::value(&hatch.hatch_angle)->default_value(0.0), "degrees, first layer")(
      "hatch-rotation", po::value(&hatch.hatch_rotation)->default_value(67.0), "degrees added per layer")(
      "hatch-offset", po::value(&hatch.hatch_offset)->default_value(0.0), "mm from the innermost contour")(
      "hatch-pattern", po::value(&hatch_pattern)->default_value("lines"), "lines, stripes or checkerboard")(
      "stripe-width", po::value(&hatch.stripe_width)->default_value(5.0), "mm (stripes)")(
      "stripe-overlap", po::value(&hatch.stripe_overlap)->default_value(0.1), "mm (stripes)")(
      "island-size", po::value(&hatch.island_size)->default_value(5.0), "mm (checkerboard)")(
      "island-overlap", po::value(&hatch.island_overlap)->default_value(0.1), "mm (checkerboard)")(
      "island-seed", po::value(&hatch.seed)->default_value(1), "seed of the islands' shuffled order")(
      "scan-order", po::value(&scan_order)->default_value("contours-first"), "contours-first or hatches-first")(
      "png-layers", po::value(&png_dir_shared), "write one 8-bit PNG per layer and a manifest into this folder, or into one zip if it ends in .zip (resin/DLP)")(
      "pixel-size", po::value(&pixel_size)->default_value(0.05), "mm per pixel of --png-layers");
  options.add(sls);
  ResinOptions resin;
  options.add(resin_options_description(resin));
  po::positional_options_description positional;
  positional.add("input", -1);
  LoadedProfile profile;
  po::variables_map vm;
  if (!parse_command(args,
                     "mlslice slice INPUT -o OUT.cli [-o OUT.slc -o OUT.svg -o OUT.gcode] [options]\n"
                     "       mlslice slice A.ply B.ply ... --output-dir DIR -f cli [-f gcode ...] [--jobs N] [options]",
                     "Slices the MLS surface of a point cloud into layers with the topology of the surface:\n"
                     "seeds from the enhanced Reeb graph, contours marched along plane ∩ surface, the count\n"
                     "of every layer checked against ζ(z).\n\n"
                     "Exit status: 0 all done; 1 bad input or usage (in a batch, the other inputs are still\n"
                     "sliced); 2 internal error; 3 a topology check failed under --strict.",
                     options, positional, vm, &profile))
    return 0;
  if (!(layer_height > 0)) throw InputError("--layer-height: expected a positive thickness in mm");
  if (!(chord_tol > 0)) throw InputError("--chord-tol: expected a positive length in mm");
  const TopologyRoute route = topology_route(analysis);
  if (!(cli_units > 0)) throw InputError("--cli-units: expected a positive number of mm per unit");
  if (cli_format != "ascii" && cli_format != "binary")
    throw InputError("--cli-format: '" + cli_format + "', expected ascii or binary");
  // Jobs: one input with -o files, or many with --output-dir, -f and --output-name.
  std::vector<std::vector<std::string>> job_outputs;
  if (!outputs.empty()) {
    if (files.size() > 1) throw InputError("-o names the outputs of one input; for several use --output-dir and -f");
    if (!output_dir.empty() || !formats.empty()) throw InputError("-o: not with --output-dir or -f");
    job_outputs.push_back(outputs);
  } else {
    if (output_dir.empty() || formats.empty())
      throw InputError("expected -o FILE, or --output-dir DIR with -f FORMAT (cli, slc, svg, gcode, sl1, sl1s)");
    for (const std::string& f : formats)
      if (f != "cli" && f != "slc" && f != "svg" && f != "gcode" && f != "sl1" && f != "sl1s")
        throw InputError("-f: unknown format '" + f + "', expected cli, slc, svg, gcode, sl1 or sl1s");
    if (output_name.find("{ext}") == std::string::npos && formats.size() > 1)
      throw InputError("--output-name: '" + output_name + "' has no {ext}, so the formats would overwrite each other");
    for (const std::string& in : files) {
      std::vector<std::string> outs;
      for (const std::string& f : formats)
        outs.push_back((std::filesystem::path(output_dir) / expand_output_name(output_name, in, f)).string());
      job_outputs.push_back(outs);
    }
  }
  if (!(jobs >= 1)) throw InputError("--jobs: expected 1 or more");
  bool gcode = false, resin_archive = false;
  for (const auto& outs : job_outputs)
    for (const std::string& o : outs) {
      const std::string ext = std::filesystem::path(o).extension().string();
      if (ext != ".cli" && ext != ".slc" && ext != ".svg" && ext != ".gcode" && ext != ".sl1" && ext != ".sl1s")
        throw InputError(o + ": unknown layer format '" + ext + "', expected .cli, .slc, .svg, .gcode, .sl1 or .sl1s");
      gcode |= ext == ".gcode";
      resin_archive |= ext == ".sl1" || ext == ".sl1s";
    }
  if (gcode && resin_archive)
    throw InputError("-o: G-code and a resin archive have different layers; slice them in two runs");
  const bool batch = outputs.empty();
  Progress meter(parse_progress_mode(progress, quiet));
  std::vector<double> explicit_planes;
  if (!planes.empty()) explicit_planes = parse_planes(planes);
  try {
    hatch.pattern = parse_hatch_pattern(hatch_pattern);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (scan_order != "contours-first" && scan_order != "hatches-first")
    throw InputError("--scan-order: '" + scan_order + "', expected contours-first or hatches-first");
  hatch.hatches_first = scan_order == "hatches-first";
  if (hatch.contour_offset < 0 || hatch.contours < 0 || hatch.hatch_spacing < 0 || hatch.hatch_offset < 0)
    throw InputError("--contour-offset, --contours, --hatch-spacing, --hatch-offset: expected 0 or more");
  if (hatch.contours > 0 && !(hatch.contour_spacing > 0))
    throw InputError("--contour-spacing: expected a positive number of mm");
  if (!(hatch.stripe_width > 0) || !(hatch.island_size > 0) || hatch.stripe_overlap < 0 || hatch.island_overlap < 0)
    throw InputError("--stripe-width, --island-size: expected positive mm; overlaps 0 or more");
  if (!png_dir_shared.empty() && !(pixel_size > 0)) throw InputError("--pixel-size: expected a positive number of mm");
  const bool scan_paths = hatch.hatch_spacing > 0 || hatch.contour_offset > 0 || hatch.contours > 0;
  if (gcode) {
    if (!explicit_planes.empty())
      throw InputError("--planes: not with G-code output, whose layers follow --layer-height");
    finish_fdm_options(fdm, layer_height);
    fdm.gcode.version = MLSLICE_VERSION;
    use_profile_templates(fdm, profile);
  }
  if (resin_archive) {
    if (!explicit_planes.empty())
      throw InputError("--planes: not with a resin archive, whose layers follow --layer-height");
    resin.printer_model = resin_model_of_outputs(job_outputs, resin.printer_model, vm["printer-model"].defaulted());
    finish_resin_options(resin, vm, layer_height);
    // A loaded PrusaSlicer configuration names its presets: config.ini says those names.
    for (const auto& [key, value] : profile.values) {
      if (key == "printer_settings_id") resin.printer.printer_settings_id = value;
      if (key == "sla_print_settings_id") resin.job.sla_print_settings_id = value;
      if (key == "sla_material_settings_id") resin.job.sla_material_settings_id = value;
    }
    resin.job.version = MLSLICE_VERSION;
    resin.job.timestamp = archive_timestamp();
  }
  // Every setting that shapes the output, defaults included (as PrusaSlicer writes them);
  // not the run's own (threads, files), so that the bytes do not depend on them.
  std::vector<std::pair<std::string, std::string>> settings;
  {
    const po::options_description resin_only = resin_options_description(resin);
    for (const auto& [name, value] : vm) {
      if (!resin_archive && resin_only.find_nothrow(name, false)) continue;  // not this print's
      if (name == "input" || name == "output" || name == "load" || name == "help" || name == "threads" ||
          name == "report" || name == "stamp" || name == "preview-layers" || name == "png-layers" ||
          name == "output-dir" || name == "output-name" || name == "output-filename-format" || name == "jobs" || name == "quiet" || name == "save" ||
          name == "progress")
        continue;
      std::ostringstream v;
      const auto& any = value.value();
      if (any.type() == typeid(double))
        v << shortest(boost::any_cast<double>(any));  // exact: a saved profile reloads the same
      else if (any.type() == typeid(int))
        v << boost::any_cast<int>(any);
      else if (any.type() == typeid(unsigned))
        v << boost::any_cast<unsigned>(any);
      else if (any.type() == typeid(bool))
        v << (boost::any_cast<bool>(any) ? 1 : 0);
      else if (any.type() == typeid(std::string))
        v << boost::any_cast<std::string>(any);
      else
        continue;
      settings.emplace_back(name, v.str());
    }
    if (resin_archive) {  // the values in effect: the preset's where no option gave one
      for (auto& [name, value] : settings)
        if (name == "layer-height") value = shortest(resin.job.layer_height);
      settings.erase(std::remove_if(settings.begin(), settings.end(),
                                    [&](const auto& kv) { return resin_only.find_nothrow(kv.first, false); }),
                     settings.end());
      const ResinJob& j = resin.job;
      const Settings effective = {{"printer-model", resin.printer.printer_model},
                                  {"exposure-time", shortest(j.exposure_time)},
                                  {"initial-exposure-time", shortest(j.initial_exposure_time)},
                                  {"faded-layers", std::to_string(j.faded_layers)},
                                  {"initial-layer-height", shortest(j.initial_layer_height)},
                                  {"gamma-correction", shortest(resin.printer.gamma_correction)},
                                  {"elefant-foot-compensation", shortest(resin.printer.elefant_foot_compensation)}};
      settings.insert(settings.end(), effective.begin(), effective.end());
      std::sort(settings.begin(), settings.end());
    }
    fdm.gcode.settings = settings;
  }
  // A profile's output_filename_format is not used: PrusaSlicer's always holds {print_time},
  // known only once the print is planned; --output-filename-format on the command line is.
  if (std::find(args.begin(), args.end(), "--output-filename-format") == args.end() &&
      std::none_of(args.begin(), args.end(), [](const std::string& a) { return a.rfind("--output-filename-format=", 0) == 0; }))
  {
    if (!filename_format.empty()) profile.ignored.push_back("output_filename_format");
    filename_format.clear();
  }
  const std::vector<std::string> profile_warnings = ignored_settings_warning(profile);
  for (const std::string& w : profile_warnings) std::cerr << "warning: " << w << "\n";
  if (!filename_format.empty()) {  // the names need the settings: made now
    if (!batch) throw InputError("--output-filename-format: names batch outputs (--output-dir -f); -o names the file");
    Settings values = settings;  // mlslice's settings, then the profiles' keys ({printer_model} ...)
    values.insert(values.end(), profile.values.begin(), profile.values.end());
    for (std::size_t k = 0; k < files.size(); ++k)
      for (std::size_t i = 0; i < formats.size(); ++i)
        job_outputs[k][i] = (std::filesystem::path(output_dir) /
                             expand_output_filename_format(filename_format, files[k], formats[i], values))
                                .string();
  }
  if (batch) make_folder(output_dir, "--output-dir");  // once every name is known to be good
  if (!save_profile.empty()) {
    AtomicFile f(save_profile);
    f.stream() << "# mlslice " << MLSLICE_VERSION << ": the settings of a run (mlslice slice --load this file)\n";
    for (const auto& [k, v] : settings) {
      std::string key = k;
      std::replace(key.begin(), key.end(), '-', '_');
      f.stream() << key << " = " << v << "\n";
    }
    f.commit();
  }

  // One job: an input and its outputs; what it prints goes to `out` and `err`.
  const FdmOptions& fdm_shared = fdm;
  auto run_job = [&](const std::string& file, const std::vector<std::string>& outputs, const std::string& report,
                     unsigned threads, std::ostream& out, std::ostream& err) -> int {
    FdmOptions fdm = fdm_shared;  // each job its own copy (threads)
    fdm.toolpath.threads = threads;
    InputOptions job_input = input;
    job_input.threads = threads;
    // Batch: P/<stem>/ per input, or P/<stem>.zip for a P ending in .zip.
    std::string png_dir = png_dir_shared;
    if (batch && !png_dir_shared.empty()) {
      const std::filesystem::path shared(png_dir_shared), stem = std::filesystem::path(file).stem();
      png_dir = shared.extension() == ".zip" ? (shared.parent_path() / shared.stem() / stem).string() + ".zip"
                                             : (shared / stem).string();
    }
    std::vector<std::string> warnings_seen = profile_warnings;  // also in the report
    auto warn = [&](const std::string& w) {
      err << "warning: " << w << "\n";
      warnings_seen.push_back(w);
    };
    Timer total, t;
    const std::string job = std::filesystem::path(file).filename().string();
    meter.update(job, "reading");
    PreparedInput in = prepare_input(file, job_input);
    if (!in.size_warning.empty()) {
      if (strict) throw InputError(file + ": " + in.size_warning + " (--strict)");
      warn(file + ": " + in.size_warning);
    }
    for (const std::string& w : stray_warnings(in)) warn(file + ": " + w);
    if (!describe_cut(in).empty()) err << describe_cut(in) << "\n";
    if (!cut_warning(in).empty()) warn(file + ": " + cut_warning(in));
    require_closed(in);
    meter.update(job, "analysis");
    StageTimes timing = in.timing;
    MorseOptions mo;
    mo.route = route;
    mo.threads = threads;
    const MorseAnalysis a = analyse_morse(*in.surface, mo);
    timing.insert(timing.end(), a.timing.begin(), a.timing.end());
    t.lap();
    for (const auto& f : a.failures) warn("analysis check failed: " + f);
    if (strict && !a.failures.empty()) {  // no slicing for a stack known to be wrong
      err << "error: " << file << ": " << a.failures.size()
          << " analysis check(s) failed (--strict), no layer file written\n";
      return 3;
    }
    double zmin = 0, zmax = 0;
    if (const HeightRange range = surface_height_range(a); range.valid) {
      // The surface's lowest and highest points, within the samples' heights: a stray
      // sheet of the MLS zero set beyond every sample (seen 12 mm under the chamfered
      // block, docs/real-parts.md) is not part of the print.
      const BoundingBox samples = bounding_box(in.cloud.points);
      zmin = std::max(range.low, samples.min.z());
      zmax = std::min(range.high, samples.max.z());
    }
    // --cut: the print starts at the cut; below it lies the cap and the band where the
    // surface rounds the cap's edge (core/planar_cut.hpp).
    if (in.cut && in.cut->status == CutStatus::Ok) zmin = std::max(zmin, in.cut->z);
    double z0 = vm.count("z-origin") ? z_origin : zmin;
    if (in.cut && in.cut->status == CutStatus::Ok && z0 < in.cut->z) {
      // Below the cut lie the cap and the band where the surface rounds its edge.
      if (vm.count("z-origin"))
        warn(file + ": --z-origin " + shortest(z_origin) + " lies below the cut (z = " + shortest(in.cut->z) +
             " mm); the layers start at the cut");
      z0 = in.cut->z;
    }
    // G-code: a first layer of --first-layer-height, then --layer-height; each plane at the
    // middle of its layer (as PrusaSlicer slices).
    std::vector<double> print_top, print_height;
    std::vector<double> heights;
    if (gcode) {
      for (double bottom = 0.0;;) {
        const double hk = print_top.empty() ? fdm.first_layer_height : layer_height;
        if (!(z0 + bottom + 0.5 * hk < zmax)) break;  // the plane must cut the part
        heights.push_back(z0 + bottom + 0.5 * hk);
        print_top.push_back(bottom + hk);
        print_height.push_back(hk);
        bottom += hk;
      }
    } else if (resin_archive) {
      heights = resin_plane_heights(z0, zmax, resin.job);
    } else {
      heights = !explicit_planes.empty() ? explicit_planes : layer_heights(zmin, zmax, layer_height, z0);
      if (!explicit_planes.empty() && in.cut && in.cut->status == CutStatus::Ok) {
        const std::size_t before = heights.size();
        heights.erase(std::remove_if(heights.begin(), heights.end(), [&](double z) { return z < in.cut->z; }),
                      heights.end());
        if (heights.size() < before)
          warn(file + ": " + std::to_string(before - heights.size()) +
               " plane(s) of --planes lie below the cut (z = " + shortest(in.cut->z) + " mm) and are not sliced");
      }
    }
    std::vector<std::size_t> preview;  // checked before the slicing, which takes the time
    if (!fdm.preview_layers.empty()) preview = parse_preview_layers(fdm.preview_layers, heights.size());
    SliceOptions so;
    so.progress = [&](std::size_t done, std::size_t n) { meter.update(job, "slicing", done, n); };
    so.march.chord_tol = chord_tol;
    so.bias_correction = !no_bias_correction;
    so.threads = threads;
    const std::vector<Layer> layers = slice_layers(*in.surface, a, HeightFunction{}, heights, so);
    timing.emplace_back("slice", t.lap());
    std::size_t mismatches = 0, uncovered = 0, vertices = 0, contours = 0;
    for (const Layer& l : layers) {
      mismatches += l.status == LayerStatus::Mismatch;
      uncovered += l.status == LayerStatus::Uncovered;
      vertices += l.vertices;
      contours += l.contours.size();
      if (l.status == LayerStatus::Mismatch || l.status == LayerStatus::Uncovered)
        for (const auto& w : l.warnings) warn(w);
    }
    if (strict && mismatches > 0) {
      err << "error: " << file << ": " << mismatches << " layer(s) differ from ζ(z) (--strict), no layer file written\n";
      return 3;
    }
    if (strict && uncovered > 0) {
      err << "error: " << file << ": " << uncovered
          << " layer(s) leave out samples near them, a feature lost (--strict), no layer file written\n";
      return 3;
    }
    CliOptions co;
    co.binary = cli_format == "binary";
    co.units = cli_units;
    co.stamp = stamp;
    std::vector<PrintLayer> print;
    GcodeSummary gsum;
    ResinSummary rsum;
    if (gcode) {
      // Placement: the part's lowest point at z = 0, its bounding box centred on --center.
      const BoundingBox b = layers_bounds(layers);
      const Eigen::Vector2d size(b.max.x() - b.min.x(), b.max.y() - b.min.y());
      const Eigen::Vector2d shift(fdm.center_x - 0.5 * (b.min.x() + b.max.x()),
                                  fdm.center_y - 0.5 * (b.min.y() + b.max.y()));
      const double bed_w = fdm.bed_max_x - fdm.bed_min_x, bed_d = fdm.bed_max_y - fdm.bed_min_y;
      auto mm = [](double v) {
        std::ostringstream o;
        o.setf(std::ios::fixed);
        o.precision(1);
        o << v;
        return o.str();
      };
      if (b.min.x() + shift.x() < fdm.bed_min_x || b.max.x() + shift.x() > fdm.bed_max_x ||
          b.min.y() + shift.y() < fdm.bed_min_y || b.max.y() + shift.y() > fdm.bed_max_y)
        throw InputError(file + ": the part (" + mm(size.x()) + " x " + mm(size.y()) + " mm) placed at " +
                         mm(fdm.center_x) + "," + mm(fdm.center_y) + " does not fit the bed (" + mm(bed_w) + " x " +
                         mm(bed_d) + " mm)");
      std::vector<FdmLayerInput> fl(layers.size());
      int slivers = 0;
      for (std::size_t k = 0; k < layers.size(); ++k) {
        LayerRegions r = layer_regions(layers[k], fdm.toolpath.extrusion_width, shift);
        slivers += r.slivers_dropped;
        fl[k] = {print_top[k], print_height[k], std::move(r.regions), {}};
      }
      if (fdm.gcode.label_objects)
        fdm.gcode.object_names = label_objects(fl, layers, *in.surface, shift, file);
      for (const auto& [w, h] : fdm.thumbnail_sizes) fdm.gcode.thumbnails.push_back({w, h, render_thumbnail(layers, w, h)});
      FdmStats stats;
      meter.update(job, "toolpaths");
      print = plan_fdm_toolpaths(fl, fdm.toolpath, &stats);
      timing.emplace_back("toolpaths", t.lap());
      for (const PrintLayer& l : print)
        for (const std::string& w : l.warnings) warn(w);
      if (slivers > 0) warn(std::to_string(slivers) + " sliver(s) smaller than the extrusion width dropped");
    }
    // Powder-bed scan paths: compensated contours and hatches, layer by layer in parallel.
    std::vector<ScanLayer> scans;
    if (scan_paths) {
      meter.update(job, "hatching");
      scans.resize(layers.size());
      std::vector<HatchStats> hs(layers.size());
      parallel_for(layers.size(), threads, [&](std::size_t k) {
        scans[k] = hatch_layer(layer_regions(layers[k], 0.01).regions, layers[k].z, static_cast<int>(k), hatch, &hs[k]);
      });
      const double secs = t.lap();
      timing.emplace_back("hatching", secs);
      double scan = 0, jump = 0;
      std::size_t n = 0;
      for (std::size_t k = 0; k < layers.size(); ++k)
        scan += hs[k].scan_length, jump += hs[k].jump_length, n += scans[k].hatches.size();
      out << "hatching: " << n << " vectors, scan " << std::fixed << std::setprecision(1) << scan << " mm, jump "
          << jump << " mm, " << std::setprecision(2) << 1000.0 * secs / std::max<std::size_t>(1, layers.size())
          << " ms a layer\n"
          << std::defaultfloat << std::setprecision(6);
    }
    if (!png_dir.empty()) {
      const PixelGrid g = write_png_layers(png_dir, layers, pixel_size);
      out << "PNG layers: " << layers.size() << " images of " << g.width << " x " << g.height << " pixels ("
          << pixel_size << " mm) in " << png_dir << "\n";
    }
    // The resin layers on the display before any file is written: a part that does not fit
    // fails here, leaving no other output behind.
    std::vector<ResinLayer> shown;
    if (resin_archive) shown = resin_layers(layers, bounding_box(in.cloud.points), resin, file);
    meter.update(job, "writing");
    for (const std::string& o : outputs) {
      const std::string ext = std::filesystem::path(o).extension().string();
      if (ext == ".cli" && scan_paths)
        write_cli(o, scans, co);
      else if (ext == ".cli")
        write_cli(o, layers, co);
      else if (ext == ".slc")
        write_slc(o, layers, !explicit_planes.empty() ? 0.0 : resin_archive ? resin.job.layer_height : layer_height);
      else if (ext == ".gcode")
        gsum = write_gcode_checked(o, print, fdm.gcode);
      else if (ext == ".sl1" || ext == ".sl1s")
        rsum = write_resin_archive(o, layers, shown, resin, threads);
      else if (!preview.empty())
        write_toolpath_svg(o, print, preview);
      else
        write_svg(o, layers);
    }
    timing.emplace_back("write", t.lap());
    timing.emplace_back("total", total.seconds());
    if (!report.empty()) write_report(report, in, a, layers, timing, so, outputs, settings, warnings_seen);
    out << file << ": " << layers.size() << " layers, " << contours << " contours, " << vertices << " vertices, "
        << mismatches << " layer(s) differing from ζ(z); genus " << a.genus << "\n";
    if (gcode)
      out << "G-code: " << gsum.layers << " layers, filament " << std::fixed << std::setprecision(2) << gsum.filament_mm
          << " mm (" << gsum.filament_cm3 << " cm3), estimated printing time " << format_duration(gsum.time_s) << "\n";
    if (resin_archive)
      out << resin.printer.printer_model << " archive: " << layers.size() << " layers of " << std::defaultfloat
          << resin.job.layer_height << " mm (" << rsum.fast_layers << " fast, " << rsum.slow_layers
          << " slow tilt), resin " << std::fixed << std::setprecision(2) << rsum.used_material_ml
          << " ml, estimated printing time " << format_duration(rsum.print_time_s) << "\n";
    return 0;
  };

  if (!batch) {
    std::ostringstream out, err;
    int status = 0;
    try {
      status = run_job(files.front(), job_outputs.front(), report, input.threads, out, err);
    } catch (...) {
      meter.finish();
      std::cerr << err.str();
      throw;
    }
    meter.finish();
    std::cerr << err.str();
    if (!quiet) std::cout << out.str();
    return status;
  }
  // Batch: `jobs` inputs at a time, each with its share of the threads; a bad input is
  // reported and the others go on. Messages are printed in input order.
  if (!report.empty()) make_folder(report, "--report");
  // P.zip in a batch is P/<stem>.zip: P/ is ours to make (a folder P/ gets P/<stem>/, made
  // by the PNG writer).
  if (!png_dir_shared.empty() && std::filesystem::path(png_dir_shared).extension() == ".zip") {
    const std::filesystem::path shared(png_dir_shared);
    make_folder((shared.parent_path() / shared.stem()).string(), "--png-layers");
  }
  const unsigned cores = input.threads ? input.threads : std::max(1u, std::thread::hardware_concurrency());
  const unsigned per_job = std::max(1u, cores / std::min<unsigned>(jobs, static_cast<unsigned>(files.size())));
  struct JobResult {
    int status = 0;
    std::string out, err, error;
  };
  std::vector<JobResult> results(files.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t k; (k = next++) < files.size();) {
      std::ostringstream out, err;
      JobResult& r = results[k];
      const std::string job_report =
          report.empty()
              ? ""
              : (std::filesystem::path(report) / (std::filesystem::path(files[k]).stem().string() + ".json")).string();
      try {
        r.status = run_job(files[k], job_outputs[k], job_report, per_job, out, err);
      } catch (const InputError& e) {
        r.status = 1;
        r.error = e.what();
      } catch (const std::exception& e) {
        r.status = 2;
        r.error = std::string("internal error: ") + e.what();
      }
      r.out = out.str();
      r.err = err.str();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned j = 1; j < std::min<unsigned>(jobs, static_cast<unsigned>(files.size())); ++j)
    pool.emplace_back(worker);
  worker();
  for (std::thread& th : pool) th.join();
  meter.finish();
  int status = 0;
  for (const JobResult& r : results) {
    std::cerr << r.err;
    if (!r.error.empty()) std::cerr << "error: " << r.error << "\n";
    if (!quiet) std::cout << r.out;
    // The worst wins: internal error 2, bad input 1, topology 3 only if nothing worse.
    if (r.status == 2 || (r.status == 1 && status != 2) || (r.status == 3 && status == 0)) status = r.status;
  }
  if (!report.empty()) {
    AtomicFile f((std::filesystem::path(report) / "summary.json").string());
    JsonWriter j(f.stream());
    j.begin_object();
    j.field("version", MLSLICE_VERSION).field("exit_status", status);
    j.key("jobs").begin_array();
    for (std::size_t k = 0; k < files.size(); ++k) {
      j.begin_object();
      j.field("input", files[k]);
      j.field("status", results[k].status == 0 ? "done" : results[k].status == 3 ? "topology" : "failed");
      j.field("exit_status", results[k].status);
      if (!results[k].error.empty()) j.field("error", results[k].error);
      j.field("outputs", job_outputs[k]);
      if (results[k].status != 1 && results[k].status != 2)
        j.field("report", (std::filesystem::path(std::filesystem::path(files[k]).stem().string() + ".json")).string());
      j.end_object();
    }
    j.end_array();
    j.end_object();
    f.commit();
  }
  return status;
}

}  // namespace mlslice
