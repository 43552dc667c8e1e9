#pragma once
// The resin options of `mlslice slice ... -o part.sl1` (PrusaSlicer's SLA key names, so an
// INI with them loads): the printer preset (--printer-model SL1 or SL1S, with the display
// and tilt facts of PrusaSlicer 2.5's bundled profiles), the print and material (exposure
// from the bundled material preset for the layer height, or given), and the layers as
// the display shows them.
#include <boost/program_options.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/slicer.hpp"
#include "io/write_sl1.hpp"

namespace mlslice {

struct ResinOptions {
  std::string printer_model = "SL1";
  std::optional<double> exposure_time, initial_exposure_time, initial_layer_height;
  std::optional<int> faded_layers;
  std::optional<double> gamma_correction, elefant_foot_compensation;
  // Filled by finish_resin_options:
  ResinPrinter printer;
  ResinJob job;
};

boost::program_options::options_description resin_options_description(ResinOptions& o);

// The preset of --printer-model, the material preset for `layer_height` (or the exposure
// options), and the given overrides; throws InputError naming the option, the value and
// what is allowed (layer heights 0.025–0.1 mm; a height without a bundled material needs
// --exposure-time and --initial-exposure-time).
void finish_resin_options(ResinOptions& o, const boost::program_options::variables_map& vm, double layer_height);

// Plane heights (mm) for a part from z0 to z1: layer i's top at z0 + ilh + i lh, sliced at
// the middle of its layer, as many layers as fit whole (PrusaSlicer's rule).
std::vector<double> resin_plane_heights(double z0, double z1, const ResinJob& job);

// The sliced layers on the display: the part's bounding box (`part`, the samples' box, as
// PrusaSlicer centres the mesh's) centred on the display,
// elephant-foot compensation shrinking the first faded layers (d (1 − i/(faded − 1)),
// mitred corners). Throws InputError naming `what` if the part does not fit the display
// or is taller than the printer's max_print_height.
std::vector<ResinLayer> resin_layers(const std::vector<Layer>& layers, const BoundingBox& part, const ResinOptions& o,
                                     const std::string& what);

}  // namespace mlslice
