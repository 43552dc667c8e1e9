#pragma once
// FDM toolpaths for every layer: perimeters (their overhangs: toolpath/overhangs.hpp), bridges
// (toolpath/bridges.hpp), solid and sparse infill, skirt, in print order.
// Option names follow PrusaSlicer's (apps/ maps --perimeters etc. onto these fields).
#include "core/print_path.hpp"
#include "toolpath/bridges.hpp"
#include "toolpath/infill.hpp"
#include "toolpath/polygon_set.hpp"
#include "toolpath/seam.hpp"

namespace mlslice {

struct FdmToolpathSettings {
  int perimeters = 2;
  double extrusion_width = 0.45;  // mm
  bool external_perimeters_first = false;
  SeamPosition seam_position = SeamPosition::Aligned;  // PrusaSlicer's default
  FillPattern fill_pattern = FillPattern::Rectilinear;
  double fill_density = 0.2;  // 0..1
  double fill_angle = 45.0;   // degrees
  int top_solid_layers = 3;
  int bottom_solid_layers = 3;
  // PrusaSlicer's ensure_vertical_shell_thickness (2.5's default: off): the solid layers by
  // toolpath/vertical_shells.hpp instead of toolpath/solid_layers.hpp.
  bool ensure_vertical_shell_thickness = false;
  double infill_overlap = 0.25;  // of the bead spacing: infill reaches into the innermost perimeter
  int skirts = 1;
  double skirt_distance = 6.0;  // mm from the first layer's outline
  BridgeSettings bridges;
  // PrusaSlicer's overhangs (default on): the parts of perimeter loops over air
  // (toolpath/overhangs.hpp) as overhang perimeters with the bridging flow; never on the
  // first layer. Independent of bridges.enabled (no command-line switch sets that).
  bool overhangs = true;
  unsigned threads = 0;
};

struct FdmLayerInput {
  double z = 0.0;       // top of the layer on the bed
  double height = 0.2;  // thickness
  ExPolygons region;    // in bed coordinates
  // The object (separate part) of each island of `region`, for G-code object labels; empty:
  // none. A layer prints its objects one after the other (each object's islands
  // nearest-next), so that each object is one block of the layer's G-code.
  std::vector<int> island_object;
};

struct FdmStats {
  double thin_area = 0.0;  // mm², summed over layers: too narrow for one perimeter
  int thin_layers = 0;
};

std::vector<PrintLayer> plan_fdm_toolpaths(const std::vector<FdmLayerInput>& layers,
                                           const FdmToolpathSettings& settings, FdmStats* stats = nullptr);

}  // namespace mlslice
